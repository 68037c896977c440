# A seeded heightfield: peak terrain.amplitude_m, cosines of terrain.wavelength_m.
defaults:
  - /schema/terrain/rough@_here_
  - _self_
name: rough
amplitude_m: 0.005
