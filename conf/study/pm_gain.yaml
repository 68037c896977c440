# Paper Fig. 4: PM convergence time and success rate against the feedback gain γ.
overrides: [feedback=pm, "feedback.gain=range(0,1.02,0.04)"]
trials: 15
