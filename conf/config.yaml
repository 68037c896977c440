# cpgexp: one experiment = one choice per group + overrides (`cpgexp show-config` prints it).
defaults:
  - robot: quadruped
  - cpg: so2
  - feedback: pm
  - scenario: normal
  - sim: pybullet
  - learner: none
  - _self_

seed: 0
metrics:
  window: 50              # N of eq. 12-13, updates
  threshold: 0.7          # φ_t^std of eq. 15
  printed_std: false      # true: eq. 13 as printed, (1/N)·sqrt(Σ...)
  target_gait: trot       # trot | pace | bound | pronk
  success_tolerance_rad: 0.6
  last_s: 5.0             # the phase differences are averaged over the last seconds
