# Pushes of perturbation.impulse_ns N·s on the body every interval_s from t_s.
defaults:
  - /schema/perturbation/push@_here_
  - _self_
name: push
t_s: 10.0
impulse_ns: 0.2
