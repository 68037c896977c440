# PyBullet DIRECT. Schema and defaults: cpgexp.schema.SimConfig.
defaults:
  - /schema/sim/pybullet@_here_
  - _self_
