# Paper Fig. 7-11: PM against PR in the situations S1-S4 (normal, noise, damage, load), each
# mechanism at its configured value (conf/feedback/pm.yaml, pr.yaml); `cpgexp compare-pm-pr`.
overrides: ["feedback=pm,pr", "scenario=normal,noise,damage,load"]
trials: 15
