# Paper Fig. 5: PR convergence time and success rate against the threshold factor F_t (17 values).
overrides: [feedback=pr, "feedback.threshold=0,0.09,0.18,0.27,0.36,0.45,0.55,0.64,0.73,0.82,0.91,1.0,1.1,1.2,1.3,1.4,1.5"]
trials: 15
