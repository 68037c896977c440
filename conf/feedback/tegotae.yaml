# Owaki's Tegotae rule on the CPG phase. Schema: cpgexp.schema.TegotaeConfig.
defaults:
  - /schema/feedback/tegotae@_here_
  - _self_
