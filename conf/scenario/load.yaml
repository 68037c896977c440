# S4: a 0.6 kg payload on the body, near the hind legs
name: load
grf_noise_frac: 0.0
locked_leg: ""
payload_kg: 0.6
payload_offset_x_m: -0.1
