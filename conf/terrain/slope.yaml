# Uphill at terrain.slope_deg.
defaults:
  - /schema/terrain/slope@_here_
  - _self_
name: slope
slope_deg: 5.0
