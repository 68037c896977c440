# Lilibot-like quadruped (urdf/quadruped.urdf). Schema and defaults: cpgexp.schema.QuadrupedConfig.
defaults:
  - /schema/robot/quadruped@_here_
  - _self_

# all four legs share one mapping: the hind values follow the front ones unless overridden
hind_hip2_gain: ${.front_hip2_gain}
hind_hip2_offset: ${.front_hip2_offset}
hind_knee_gain: ${.front_knee_gain}
hind_knee_offset: ${.front_knee_offset}
