# A flat floor. Schema: cpgexp.schema.TerrainConfig.
defaults:
  - /schema/terrain/flat@_here_
  - _self_
