# `cpgexp tune` objective (schema: cpgexp.studies.tune_space.Objective): PM at γ = 0.36 and PR
# at F_t = 0.64 (the paper's values) in S1-S4, 15 independent trials per cell; the target
# holds where every cell reaches 12/15 by the authors' rule (`success`: converged, T < 20 s).
mechanisms:
  pm: [feedback=pm, feedback.gain=0.36]
  pr: [feedback=pr, feedback.threshold=0.64]
situations: [normal, noise, damage, load]  # run in this order: S1 first
trials: 15
target_successes: 12
success_column: success
# secondary terms (each in [0, 1], their weighted sum scaled to less than one success): the
# margin to the orbit-centre guard and the worst cell's share of load-phase trots
margin_weight: 0.5
trot_weight: 0.5
prune: true
startup_evaluations: 10
