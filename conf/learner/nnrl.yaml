# NNRL actor-critic (issue 7); schema: cpgexp.learning.nnrl.NnrlConfig.
name: nnrl
iterations: 150  # training episodes
quick_iterations: 6
quick_max_steps: 8  # walking steps per episode with --quick
hidden: 16  # hidden units of each perceptron
actor_lr: 0.1
critic_lr: 0.01
gamma: 0.9  # discount per walking step
exploration_std: 0.15  # σ of the actor's noise at the start (unit outputs)
exploration_std_final: 0.02  # σ at the last iteration (linear decay)
init_weight_scale: 0.1  # actor output-layer init scale: μ starts near 0
max_target_rad: 0.5  # |θ_d| bound
p_swing: 200.0  # N m / rad
k_swing: 20.0  # N m s / rad
p_torso: 500.0
k_torso: 60.0
torso_scale_rad: 0.8  # reward: 1 − (rms torso / this)²
fall_penalty: 2.0
eval_seeds: 5
eval_seed_offset: 1000  # evaluation seeds never seen in training
eval_models: [analytic, pybullet]
walk_steps: 20  # "walks": at least this many steps
