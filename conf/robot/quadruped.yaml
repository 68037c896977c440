# Lilibot-like quadruped (urdf/quadruped.urdf) and its motor map θ = α o + β, radians.
# hip2 follows o1, knee follows o2; positive hip2/knee angles swing the segment backward.
name: quadruped
urdf: urdf/quadruped.urdf
hip1_rad: 0.0
front_hip2_gain: 0.3
front_hip2_offset: -0.5
front_knee_gain: -0.3
front_knee_offset: 1.1
hind_hip2_gain: 0.3
hind_hip2_offset: -0.5
hind_knee_gain: -0.3
hind_knee_offset: 1.1
max_torque_nm: 4.1        # XM430-W350 stall torque at 12 V
max_speed_rad_s: 4.8      # 46 rpm no-load
position_gain: 0.3        # PyBullet POSITION_CONTROL gains: the servo's compliance
velocity_gain: 1.0
foot_friction: 0.8
release_height_m: 0.01    # clearance of the lowest foot when dropped
