# A Hopf oscillator with the SO(2) cycle's amplitude and period. Schema: cpgexp.schema.HopfConfig.
defaults:
  - /schema/cpg/hopf@_here_
  - _self_
