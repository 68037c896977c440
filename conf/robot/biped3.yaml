# Planar 3-link biped (Ghanbari et al.); schema: cpgexp.robots.biped3.Biped3Config. SI units, rad.
name: biped3
model: analytic  # analytic | pybullet
urdf: urdf/biped3.urdf  # relative to the repository root
leg_length_m: 1.0  # r
leg_mass_kg: 5.0  # m, lumped at r/2
hip_mass_kg: 15.0  # M_H
torso_mass_kg: 10.0  # M_T
torso_length_m: 0.5  # l, hip to torso mass
leg_inertia_kgm2: 0.0  # about the leg's mass centre (0 = lumped, the paper)
torso_inertia_kgm2: 0.0
gravity_m_s2: 9.81
control_hz: 100.0  # torques are held between control updates
analytic_dt_s: 0.001  # RK4 step of the analytic model
pybullet_dt_s: 0.0005  # PyBullet time step (semi-implicit Euler: smaller)
torque_limit_nm: 150.0
init_stance_rad: -0.2  # post-impact start: θ1 = this, θ2 = −this
init_torso_rad: 0.0
init_stance_rate_rad_s: 1.2
init_swing_rate_rad_s: 0.0
init_torso_rate_rad_s: 0.0
init_jitter_rad: 0.03  # uniform ± on θ1 (θ2 mirrors it) and θ3, per seed
init_jitter_rad_s: 0.15  # uniform ± on each rate, per seed
max_steps: 30  # walking steps per episode
max_step_s: 2.0  # a step lasting longer counts as a fall (stalled)
strike_stance_rad: 0.2  # heel strike when θ1 reaches this; None: foot height
min_step_rad: 0.05  # heel strike needs θ1 > this and θ2 < −this
fall_torso_rad: 1.0  # |θ3| beyond this is a fall
fall_leg_rad: 1.2  # |θ1| beyond this is a fall (hip near the ground)
