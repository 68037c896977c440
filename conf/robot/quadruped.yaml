# Lilibot-like quadruped (urdf/quadruped.urdf) and its motor map θ = α o + β, radians.
# hip2 follows o1, knee follows o2; positive hip2/knee angles swing the segment backward.
# All four legs share one mapping (as in the authors' controller): the hind values follow
# the front ones unless overridden.
name: quadruped
urdf: urdf/quadruped.urdf
hip1_rad: 0.0
# Designed map (cpgexp.gait_design): stance centred at this CPG phase ψ = atan2(o1, o2), in
# degrees; null uses the explicit gains and offsets below instead. -135: the middle of the
# region where PM self-organises its trot-like gait (docs/gait-emergence.md).
stance_phase_deg: -135.0
stride_m: 0.047           # fore-aft foot travel
lift_m: 0.02              # foot lift (difference of depths, stance centre vs swing)
stance_depth_m: 0.134     # hip-to-foot depth at mid-stance
front_hip2_gain: -0.142
front_hip2_offset: 0.448
front_knee_gain: -0.11
front_knee_offset: -0.973
hind_hip2_gain: ${.front_hip2_gain}
hind_hip2_offset: ${.front_hip2_offset}
hind_knee_gain: ${.front_knee_gain}
hind_knee_offset: ${.front_knee_offset}
max_torque_nm: 4.1        # XM430-W350 stall torque at 12 V
max_speed_rad_s: 4.8      # 46 rpm no-load
servo_gain_per_s: 20.4    # servo stiffness: position-error correction rate, 1/s (PyBullet
                          # positionGain = this / physics rate; 0.085 at 240 Hz)
velocity_gain: 1.0
foot_friction: 1.2         # rubber foot on a hard floor
foot_stiffness_n_m: 10000.0 # a rubber foot pad (0 with 0 damping: PyBullet's rigid contact)
foot_damping_n_s_m: 150.0 # near critical for a leg's share of the body mass
grf_filter: 0.6           # GRF low-pass weight of the new sample, as the authors' controller
grf_sensing: normal       # normal: the contact normal force; magnitude: |force vector| (the authors)
release_height_m: 0.01    # clearance of the lowest foot when dropped
