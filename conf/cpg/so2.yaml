# SO(2) oscillator (eq. 1-5): W = [[diagonal, base+mi], [-(base+mi), diagonal]], b = bias.
# mi: 0.08 -> period ~51 updates (authors' code); the printed W (2.6) is mi=2.42.
name: so2
mi: 0.08
base: 0.18
diagonal: 1.4
bias: 0.01
