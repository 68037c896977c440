# S1: normal. Schema and defaults: cpgexp.schema.ScenarioConfig.
defaults:
  - /schema/scenario/normal@_here_
  - _self_
