# Continuous phase modulation, eq. 6
name: pm
gain: 0.36
