# Open loop: no feedback.
defaults:
  - /schema/feedback/none@_here_
  - _self_
