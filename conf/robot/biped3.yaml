# Planar 3-link biped (urdf/biped3.urdf). Schema and defaults: cpgexp.schema.Biped3Config.
defaults:
  - /schema/robot/biped3@_here_
  - _self_
