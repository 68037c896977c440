# Phase resetting, eq. 7-8: reset when the GRF rises through threshold·mg/4.
defaults:
  - /schema/feedback/pr@_here_
  - _self_
