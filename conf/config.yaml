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
metrics:                  # defaults in cpgexp/config.py MetricsConfig (docs/metrics.md)
  profile: authors        # authors | raw | printed
  convergence: std        # std (eq. 15, the authors' method 1) | distance (their method 2)
