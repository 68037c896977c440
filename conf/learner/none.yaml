# No learning: the quadruped studies.
defaults:
  - /schema/learner/none@_here_
  - _self_
