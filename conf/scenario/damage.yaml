# S3: the right-front leg's hip2 and knee locked at their offsets
name: damage
grf_noise_frac: 0.0
locked_leg: RF
payload_kg: 0.0
payload_offset_x_m: -0.1
