# MuJoCo (the `mujoco` package): the same robot (urdf/quadruped.urdf through MuJoCo's URDF
# compiler), servo, foot pads, GRF and protocol as sim=pybullet (docs/engines.md).
# Schema and defaults: cpgexp.schema.MujocoSimConfig.
defaults:
  - /schema/sim/mujoco@_here_
  - _self_
