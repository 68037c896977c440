# NNRL actor-critic on robot=biped3 (Ghanbari et al.); schema: cpgexp.learning.nnrl.NnrlConfig.
name: nnrl
episodes: 150  # training episodes (the paper's "iterations")
hidden: 16  # hidden units of each perceptron
actor_lr: 0.1
critic_lr: 0.01
gamma: 0.9  # discount per walking step
exploration_std: 0.15  # σ of the actor's noise at the start (unit outputs)
exploration_std_final: 0.02  # σ at the last episode (linear decay)
init_weight_scale: 0.1  # actor output-layer init scale: μ starts near 0
max_target_rad: 0.5  # |θ_d| bound
p_swing: 200.0  # N m / rad (nominal with learn_gains)
k_swing: 20.0  # N m s / rad
p_torso: 500.0
k_torso: 60.0
objective: torso  # torso | survival
torso_scale_rad: 0.8  # survival only: 1 − (rms torso / this)²
fall_penalty: 2.0
learn_gains: false  # the actor also sets the four gains each step
learn_targets: true  # with learn_gains: θ_d learned too, else fixed_targets_rad
fixed_targets_rad:
- -0.3
- 0.1
max_gain_factor: 3.0  # learned gains stay below this times nominal
evaluation_seeds: 5
eval_models:
- analytic
- pybullet
walk_steps: 30  # "walks": this many steps (capped by robot.max_steps), no fall
quick_overrides:
- learner.episodes=40
- learner.evaluation_seeds=3
- learner.eval_models=[analytic]
- robot.max_steps=10
