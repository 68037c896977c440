# S3: the right-front leg's hip2 and knee locked at their offsets.
defaults:
  - /schema/scenario/damage@_here_
  - _self_
name: damage
locked_leg: RF
