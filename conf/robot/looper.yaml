# Looper-like robot (urdf/looper.urdf; Makino et al.). Schema and defaults: cpgexp.schema.LooperConfig.
defaults:
  - /schema/robot/looper@_here_
  - _self_
