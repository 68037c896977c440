# PyBullet DIRECT; control (CPG, feedback, motors) at control_hz, physics substeps below it.
name: pybullet
control_hz: 60.0
physics_substeps: 4       # 240 Hz physics
solver_iterations: 50
grf_every_substep: true   # false: one GRF sample per update (a force sensor read at control_hz)
hold_updates: 270         # n0: held in the air, CPGs in phase, then released
duration_s: 40.0          # after release
cpg_jitter: 0.02          # std of a seeded perturbation of each CPG's initial outputs
release_jitter_m: 0.0     # seeded extra drop height, uniform in [0, this]
