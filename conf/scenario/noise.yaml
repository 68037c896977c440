# S2: Gaussian noise on the sensed GRF, σ = 20 % of a leg's maximum GRF (taken as mg/2)
name: noise
grf_noise_frac: 0.2
locked_leg: ""
payload_kg: 0.0
payload_offset_x_m: -0.1
