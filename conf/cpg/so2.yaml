# SO(2) oscillator (eq. 1-5); the printed W (2.6) is mi=2.42. Schema: cpgexp.schema.SO2Config.
defaults:
  - /schema/cpg/so2@_here_
  - _self_
