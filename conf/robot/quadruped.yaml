# Lilibot-like quadruped (urdf/quadruped.urdf) and its motor map θ = α o + β, radians.
# hip2 follows o1, knee follows o2; positive hip2/knee angles swing the segment backward.
# All four legs share one mapping (as in the authors' controller): the hind values follow
# the front ones unless overridden.
name: quadruped
urdf: urdf/quadruped.urdf
hip1_rad: 0.0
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
position_gain: 0.138      # PyBullet POSITION_CONTROL gains: the servo's compliance
velocity_gain: 1.0
foot_friction: 0.8
foot_stiffness_n_m: 0.0   # > 0 (with damping): a compliant foot pad; 0: PyBullet's rigid contact
foot_damping_n_s_m: 0.0
grf_filter: 1.0           # GRF low-pass weight of the new sample (authors' controller: 0.6)
release_height_m: 0.01    # clearance of the lowest foot when dropped
