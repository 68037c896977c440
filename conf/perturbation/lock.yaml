# perturbation.leg's hip2 and knee lock at perturbation.t_s (S3 mid-gait).
defaults:
  - /schema/perturbation/lock@_here_
  - _self_
name: lock
