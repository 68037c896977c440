# NNRL actor-critic on robot=biped3. Schema and defaults: cpgexp.schema.NnrlConfig.
defaults:
  - /schema/learner/nnrl@_here_
  - _self_
