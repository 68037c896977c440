# Steps of terrain.step_height_m every terrain.step_length_m ahead.
defaults:
  - /schema/terrain/steps@_here_
  - _self_
name: steps
step_height_m: 0.005
