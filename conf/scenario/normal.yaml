# S1: normal
name: normal
grf_noise_frac: 0.0
locked_leg: ""
payload_kg: 0.0
payload_offset_x_m: -0.1
