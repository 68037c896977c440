# cpgexp: one experiment = one choice per group + overrides (`cpgexp show-config` prints it).
# Every field and its default is in cpgexp/schema.py; the group files hold what differs.
defaults:
  - robot: quadruped
  - cpg: so2
  - feedback: pm
  - scenario: normal
  - perturbation: none
  - terrain: flat
  - sim: pybullet
  - learner: none
  - /schema/metrics@metrics
  - _self_

seed: 0
