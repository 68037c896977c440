# S2: Gaussian noise on the sensed GRF, σ = 20 % of a leg's maximum GRF (taken as mg/2).
defaults:
  - /schema/scenario/noise@_here_
  - _self_
name: noise
grf_noise_frac: 0.2
