# Looper-like robot (urdf/looper.urdf; Makino et al.): head, centre, tail on six passive wheels,
# prismatic body actuators of 13 cm + stroke between the links, pads under head and tail that
# press down to clamp that end. Fields = cpgexp.robots.looper.LooperConfig.
name: looper
link_mass_kg: 0.30             # head, centre, tail each (wheels and pads: 0.02 kg each, in the URDF)
body_stroke_m: 0.05            # each body actuator spans 0.13 m + stroke (0.18 m fully expanded)
body_force_n: 10.0
body_speed_mps: 0.1
pad_press_m: 0.02              # pad travel; 0.02 reaches 15 mm below the wheels' contact line
pad_force_n: 20.0
pad_speed_mps: 0.1
pad_friction: 1.0              # Bullet multiplies it with ground_friction
wheel_friction: 0.8            # grip for rolling (and against sliding sideways)
wheel_rolling_friction: 0.001
ground_friction: 1.0
initial_extension_jitter: 1.0  # start extension: half stroke ± jitter/2 of the stroke, seeded
control_hz: 20.0               # CPG, actor and actuator commands
physics_substeps: 8            # 160 Hz physics
episode_s: 45.0                # the world's time limit; learner.episode_s may not exceed it
obs_noise_m: 0.0               # camera: std of each measured position (0: exact)
obs_delay_steps: 0             # camera: control periods between a frame and its delivery
camera_hz: 0.0                 # camera frame rate; 0: a frame every control period
