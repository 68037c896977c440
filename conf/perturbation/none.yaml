# No timed perturbation. Schema: cpgexp.schema.PerturbationConfig.
defaults:
  - /schema/perturbation/none@_here_
  - _self_
