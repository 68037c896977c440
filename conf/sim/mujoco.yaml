# MuJoCo (the `mujoco` package): the same robot (urdf/quadruped.urdf through MuJoCo's URDF
# compiler), servo, foot pads, GRF and protocol as sim=pybullet (docs/engines.md).
name: mujoco
control_hz: 60.0
physics_substeps: 4         # 240 Hz physics
solver_iterations: 50       # cap of MuJoCo's Newton solver (it converges in a few)
grf_every_substep: true     # false: one GRF sample per update, and one mj_step call per update
hold_updates: 270           # n0: held in the air, CPGs in phase, then released
duration_s: 40.0            # after release
cpg_jitter: 0.02            # std of a seeded perturbation of each CPG's initial outputs
release_jitter_m: 0.0       # seeded extra drop height, uniform in [0, this]
servo_speed_rate_per_s: 240.0  # 1/s the servo removes a speed error at (PyBullet: within one step)
foot_contacts_only: true    # PyBullet's trials touch the floor with the feet only
