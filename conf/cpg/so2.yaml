# SO(2) oscillator (eq. 1-5); the printed W (2.6) is mi=2.42. Schema: cpgexp.schema.SO2Config.
defaults:
  - /schema/cpg/so2@_here_
  - _self_

# Differs from the authors' config file (0.08); the paper does not pin MI and their code logs
# it per trial. A faster CPG (period 0.60 s against 0.73 s) moves PM's standing-load orbit
# offset off the authors' guard and its stall load above m g / 4, while PR still breaks the
# in-phase symmetry with the payload: MI 0.14 is the middle of the window (0.12-0.16) in
# which PM at 0.36 and PR at 0.64 both pass S1-S4 (docs/gait-emergence.md).
mi: 0.14
