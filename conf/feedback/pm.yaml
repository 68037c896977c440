# Continuous phase modulation, eq. 6. Schema: cpgexp.schema.PhaseModulationConfig.
defaults:
  - /schema/feedback/pm@_here_
  - _self_
