# CPG-actor-critic with the natural policy gradient (Makino et al. eq. 3-5) on robot=looper.
# Fields = cpgexp.learning.cpg_actor_critic.CpgActorCriticConfig.
name: cpg_actor_critic
episodes: 100
episode_s: 45.0
learning_rate: 1.0             # eta of eq. 4: theta += eta * w
noise_std: 0.1                 # std of epsilon_1..3 in eq. 5
discount: 0.99                 # gamma of the critic, per 50 ms control step (5 s horizon)
trace_decay: 0.0               # lambda of LSTD-Q(lambda)
basis_functions: 49            # 3 x 16 von Mises bumps on omega_i - omega_1, + a constant
basis_concentration: 3.0
ridge: 0.001                   # Tikhonov term of the least-squares solve, per sample
initial_theta: [0.0006, 0.0001, 0.0012, -0.0005, -0.0004, 0.0011]   # the paper's
initial_state_std: 0.1         # CPG neurons start at N(0, std^2), seeded per episode
evaluation_seeds: 10           # before and after, the same seeded starts
moving_average_episodes: 30    # the Fig. 3 line (figures only; the plateau uses the raw curve)
self_excitation: 1.1           # W^S of eq. 1 (the paper's); the period for omega_4 is measured from these
mutual_inhibition: 0.7         # W^I
time_constant_per_s: 4.0       # c
quick_overrides:               # --quick: applied before the user's overrides
  - learner.episodes=6
  - learner.episode_s=20
  - learner.evaluation_seeds=2
