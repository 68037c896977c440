# Sun et al. 2021, "A comparative study of adaptive interlimb coordination mechanisms for
# self-organized robot locomotion": every claim of Figs. 4, 5 and 7-11 and the text around
# them, and how `cpgexp reproduce pm-pr` tests it on our tables. This file is the only place
# these claims and their thresholds live; edit it and `cpgexp report DIR` re-judges a run
# without re-simulating. Tests (cpgexp/claims.py):
#   compare     A's metric less/greater than B's (`direction`): one-sided Mann-Whitney U, alpha
#   value       a statistic (`stat`: mean median std min max) lies in [low, high]
#   rate        the share of `column` (success) per group of `per` lies in [min_rate, max_rate]
#   extreme     the group of `per` with the min/max `stat` is `expect`
#   correlation Spearman's ρ of metric and other, negative (less) or positive (greater)
# `trials`: success (only trials that formed a gait, as the authors kept in Fig. 7-11),
# defined (trials the metric is defined on), all. `n`: trials needed per group, else
# untestable. Selectors: a value, a list, {between: [a, b]} or {outside: [a, b]}.
paper: pm-pr
title: "Sun et al. 2021, PM vs PR on a quadruped (Figs. 4, 5, 7-11)"
kind: studies
runs:  # one subfolder per study; trailing overrides of `cpgexp reproduce` apply to each
  fig4: {command: sweep, overrides: [study=pm_gain]}
  fig5: {command: sweep, overrides: [study=pr_threshold]}
  situations: {command: compare-pm-pr, overrides: [study=pm_vs_pr]}
quick: {trials: 2}  # --quick: 5 s trials, this many per grid point (smoke runs, CI)
tables:
  fig4: fig4/trials.csv
  fig5: fig5/trials.csv
  situations: situations/trials.csv
defaults: {trials: success, n: 5, alpha: 0.05}

claims:
  # ------------------------------------------------------------------ Fig. 4: PM, γ sweep
  - id: f4_range_all
    figure: Fig. 4
    claim: "PM forms a gait in all 15 trials for γ in [0.12, 0.36]"
    paper: "100 % for γ ∈ [0.12, 0.36]"
    test: rate
    table: fig4
    select: {feedback.gain: {between: [0.12, 0.36]}}
    per: feedback.gain
    min_rate: 1.0
    trials: all
    n: 15
  - id: f4_gamma0_fails
    figure: Fig. 4, Discussion
    claim: "γ = 0 never forms a gait (the feedback is too weak)"
    paper: "0 % at γ = 0"
    test: rate
    table: fig4
    select: {feedback.gain: 0}
    max_rate: 0.0
    trials: all
    n: 15
  - id: f4_outside_shown_fails
    figure: Fig. 4
    claim: "γ outside the values shown (0.04-0.4) never converges in any of 15 trials"
    paper: "0 % for γ ∉ [0.04, 0.4]"
    test: rate
    table: fig4
    select: {feedback.gain: {outside: [0.04, 0.4]}}
    per: feedback.gain
    max_rate: 0.0
    trials: all
    n: 15
  - id: f4_outside_discussion_fails
    figure: Discussion (Fig. 4)
    claim: "γ outside [0.12, 0.6] gives 0 % success (the Discussion's range; wider than Fig. 4's)"
    paper: "0 % for γ ∉ [0.12, 0.6]"
    test: rate
    table: fig4
    select: {feedback.gain: {outside: [0.12, 0.6]}}
    per: feedback.gain
    max_rate: 0.0
    trials: all
    n: 15
  - id: f4_best_gain
    figure: Fig. 4
    claim: "γ = 0.36 converges fastest (lowest mean T over successful trials)"
    paper: "best γ = 0.36"
    test: extreme
    table: fig4
    metric: convergence_time_s
    per: feedback.gain
    stat: mean
    extreme: min
    expect: 0.36
    n: 3
  - id: f4_T_at_best
    figure: Fig. 4
    claim: "at γ = 0.36 the mean convergence time is about 6 s"
    paper: "mean T ≈ 6 s (tested: [5, 7] s)"
    test: value
    table: fig4
    select: {feedback.gain: 0.36}
    metric: convergence_time_s
    stat: mean
    low: 5.0
    high: 7.0
  # ------------------------------------------------------------------ Fig. 5: PR, F_t sweep
  - id: f5_range_40
    figure: Fig. 5
    claim: "PR forms a gait in at least 40 % of trials for F_t in [0.09, 0.91]"
    paper: "≥ 40 % for F_t ∈ [0.09, 0.91]"
    test: rate
    table: fig5
    select: {feedback.threshold: {between: [0.09, 0.91]}}
    per: feedback.threshold
    min_rate: 0.4
    trials: all
    n: 15
  - id: f5_best_all
    figure: Fig. 5
    claim: "F_t = 0.64 forms a gait in all 15 trials"
    paper: "100 % at F_t = 0.64"
    test: rate
    table: fig5
    select: {feedback.threshold: 0.64}
    min_rate: 1.0
    trials: all
    n: 15
  - id: f5_ft0_fails
    figure: Discussion (Fig. 5)
    claim: "F_t = 0 never forms a gait (all four CPGs reset together)"
    paper: "0 % at F_t = 0"
    test: rate
    table: fig5
    select: {feedback.threshold: 0}
    max_rate: 0.0
    trials: all
    n: 15
  - id: f5_ft15_fails
    figure: Discussion (Fig. 5)
    claim: "F_t = 1.5 never forms a gait (the GRF never crosses the threshold)"
    paper: "0 % at F_t = 1.5"
    test: rate
    table: fig5
    select: {feedback.threshold: 1.5}
    max_rate: 0.0
    trials: all
    n: 15
  - id: f5_above_shown_fails
    figure: Fig. 5
    claim: "F_t above the values shown (> 1.0) never converges in any of 15 trials"
    paper: "0 % for F_t ∈ (1.0, 1.5]"
    test: rate
    table: fig5
    select: {feedback.threshold: {between: [1.01, 1.5]}}
    per: feedback.threshold
    max_rate: 0.0
    trials: all
    n: 15
  - id: f5_best_threshold
    figure: Fig. 5
    claim: "F_t = 0.64 converges fastest (lowest mean T over successful trials)"
    paper: "best F_t = 0.64"
    test: extreme
    table: fig5
    metric: convergence_time_s
    per: feedback.threshold
    stat: mean
    extreme: min
    expect: 0.64
    n: 3
  - id: f5_T_at_best
    figure: Fig. 5
    claim: "at F_t = 0.64 the mean convergence time is about a second"
    paper: "mean T ≈ 1 s (tested: [0.5, 1.5] s)"
    test: value
    table: fig5
    select: {feedback.threshold: 0.64}
    metric: convergence_time_s
    stat: mean
    low: 0.5
    high: 1.5
  # ------------------------------------------------------------------ Fig. 7: T in S1-S4
  - {id: f7_pm_T_S1, figure: Fig. 7, claim: "PM's mean T is below 3 s in S1", paper: "< 3 s", test: value, table: situations, select: {feedback: pm, scenario: normal}, metric: convergence_time_s, high: 3.0}
  - {id: f7_pm_T_S2, figure: Fig. 7, claim: "PM's mean T is below 3 s in S2", paper: "< 3 s", test: value, table: situations, select: {feedback: pm, scenario: noise}, metric: convergence_time_s, high: 3.0}
  - {id: f7_pm_T_S3, figure: Fig. 7, claim: "PM's mean T is below 3 s in S3", paper: "< 3 s", test: value, table: situations, select: {feedback: pm, scenario: damage}, metric: convergence_time_s, high: 3.0}
  - {id: f7_pm_T_S4, figure: Fig. 7, claim: "PM's mean T is below 3 s in S4", paper: "< 3 s", test: value, table: situations, select: {feedback: pm, scenario: load}, metric: convergence_time_s, high: 3.0}
  - {id: f7_pm_fastest_S3, figure: Fig. 7, claim: "PM converges fastest in S3 (lowest mean T)", paper: "best: S3", test: extreme, table: situations, select: {feedback: pm}, metric: convergence_time_s, per: scenario, expect: damage, extreme: min}
  - {id: f7_pm_spread_S2, figure: Fig. 7, claim: "PM's T varies most in S2", paper: "largest variance: S2", test: extreme, table: situations, select: {feedback: pm}, metric: convergence_time_s, per: scenario, stat: std, expect: noise, extreme: max}
  - {id: f7_pm_S2_slow_trials, figure: Fig. 7, claim: "some PM trials in S2 need more than 6 s", paper: "max T > 6 s", test: value, table: situations, select: {feedback: pm, scenario: noise}, metric: convergence_time_s, stat: max, low: 6.0}
  - {id: f7_pm_abnormal_faster, figure: Fig. 7, claim: "PM converges faster in S2-S4 than in S1 (GRF differences speed it up)", paper: "S2, S3, S4 faster than S1", test: compare, table: situations, metric: convergence_time_s, a: {feedback: pm, scenario: [noise, damage, load]}, b: {feedback: pm, scenario: normal}, direction: less}
  - {id: f7_pr_T_S1, figure: Fig. 7, claim: "PR's mean T is below 2 s in S1", paper: "< 2 s", test: value, table: situations, select: {feedback: pr, scenario: normal}, metric: convergence_time_s, high: 2.0}
  - {id: f7_pr_T_S3, figure: Fig. 7, claim: "PR's mean T is below 2 s in S3", paper: "< 2 s", test: value, table: situations, select: {feedback: pr, scenario: damage}, metric: convergence_time_s, high: 2.0}
  - {id: f7_pr_T_S4, figure: Fig. 7, claim: "PR's mean T is below 2 s in S4", paper: "< 2 s", test: value, table: situations, select: {feedback: pr, scenario: load}, metric: convergence_time_s, high: 2.0}
  - {id: f7_pr_subsecond_S1, figure: Fig. 7, claim: "in S1 some PR trials converge in under a second", paper: "min T < 1 s", test: value, table: situations, select: {feedback: pr, scenario: normal}, metric: convergence_time_s, stat: min, high: 1.0}
  - {id: f7_pr_subsecond_S2, figure: Fig. 7, claim: "in S2 some PR trials converge in under a second", paper: "min T < 1 s", test: value, table: situations, select: {feedback: pr, scenario: noise}, metric: convergence_time_s, stat: min, high: 1.0}
  - {id: f7_pr_subsecond_S3, figure: Fig. 7, claim: "in S3 some PR trials converge in under a second", paper: "min T < 1 s", test: value, table: situations, select: {feedback: pr, scenario: damage}, metric: convergence_time_s, stat: min, high: 1.0}
  - {id: f7_pr_subsecond_S4, figure: Fig. 7, claim: "in S4 some PR trials converge in under a second", paper: "min T < 1 s", test: value, table: situations, select: {feedback: pr, scenario: load}, metric: convergence_time_s, stat: min, high: 1.0}
  - {id: f7_pr_slowest_S2, figure: Fig. 7, claim: "PR converges slowest in S2 (largest mean T)", paper: "worst: S2", test: extreme, table: situations, select: {feedback: pr}, metric: convergence_time_s, per: scenario, expect: noise, extreme: max}
  - {id: f7_pr_spread_S2, figure: Fig. 7, claim: "PR's T varies most in S2", paper: "largest variance: S2", test: extreme, table: situations, select: {feedback: pr}, metric: convergence_time_s, per: scenario, stat: std, expect: noise, extreme: max}
  - {id: f7_pr_S2_slow_trials, figure: Fig. 7, claim: "some PR trials in S2 need more than 7 s", paper: "max T > 7 s", test: value, table: situations, select: {feedback: pr, scenario: noise}, metric: convergence_time_s, stat: max, low: 7.0}
  - {id: f7_noise_slows_pr, figure: Fig. 7, claim: "noise slows PR: T in S2 is longer than in S1", paper: "S2 worst for PR", test: compare, table: situations, metric: convergence_time_s, a: {feedback: pr, scenario: noise}, b: {feedback: pr, scenario: normal}, direction: greater}
  - {id: f7_pr_faster_S1, figure: Fig. 7, claim: "PR converges faster than PM in S1", paper: "PR faster except in S2", test: compare, table: situations, metric: convergence_time_s, a: {feedback: pr, scenario: normal}, b: {feedback: pm, scenario: normal}, direction: less}
  - {id: f7_pr_faster_S3, figure: Fig. 7, claim: "PR converges faster than PM in S3", paper: "PR faster except in S2", test: compare, table: situations, metric: convergence_time_s, a: {feedback: pr, scenario: damage}, b: {feedback: pm, scenario: damage}, direction: less}
  - {id: f7_pr_faster_S4, figure: Fig. 7, claim: "PR converges faster than PM in S4", paper: "PR faster except in S2", test: compare, table: situations, metric: convergence_time_s, a: {feedback: pr, scenario: load}, b: {feedback: pm, scenario: load}, direction: less}
  - {id: f7_pm_faster_S2, figure: Fig. 7, claim: "in S2 PM converges faster than PR", paper: "the exception: S2", test: compare, table: situations, metric: convergence_time_s, a: {feedback: pm, scenario: noise}, b: {feedback: pr, scenario: noise}, direction: less}
  # ------------------------------------------------------------------ Fig. 8: phase deviation φ^s (higher: steadier)
  - {id: f8_pm_steadiest_S1, figure: Fig. 8, claim: "PM is steadiest in S1 (largest mean φ^s)", paper: "greatest: S1", test: extreme, table: situations, select: {feedback: pm}, metric: phase_deviation, per: scenario, expect: normal, extreme: max}
  - {id: f8_pm_S1, figure: Fig. 8, claim: "PM's mean φ^s exceeds 1.5 in S1", paper: "> 1.5", test: value, table: situations, select: {feedback: pm, scenario: normal}, metric: phase_deviation, low: 1.5}
  - {id: f8_pm_S2, figure: Fig. 8, claim: "PM's mean φ^s exceeds 1.5 in S2", paper: "> 1.5", test: value, table: situations, select: {feedback: pm, scenario: noise}, metric: phase_deviation, low: 1.5}
  - {id: f8_pm_S3, figure: Fig. 8, claim: "PM's mean φ^s is below 1.5 in S3", paper: "< 1.5", test: value, table: situations, select: {feedback: pm, scenario: damage}, metric: phase_deviation, high: 1.5}
  - {id: f8_pm_S4, figure: Fig. 8, claim: "PM's mean φ^s is below 1.5 in S4", paper: "< 1.5", test: value, table: situations, select: {feedback: pm, scenario: load}, metric: phase_deviation, high: 1.5}
  - {id: f8_pr_S1, figure: Fig. 8, claim: "PR's mean φ^s is below 1.75 in S1", paper: "< 1.75", test: value, table: situations, select: {feedback: pr, scenario: normal}, metric: phase_deviation, high: 1.75}
  - {id: f8_pr_S2, figure: Fig. 8, claim: "PR's mean φ^s is below 1.75 in S2", paper: "< 1.75", test: value, table: situations, select: {feedback: pr, scenario: noise}, metric: phase_deviation, high: 1.75}
  - {id: f8_pr_S3, figure: Fig. 8, claim: "PR's mean φ^s exceeds 1.75 in S3", paper: "> 1.75", test: value, table: situations, select: {feedback: pr, scenario: damage}, metric: phase_deviation, low: 1.75}
  - {id: f8_pr_S4, figure: Fig. 8, claim: "PR's mean φ^s exceeds 1.75 in S4", paper: "> 1.75", test: value, table: situations, select: {feedback: pr, scenario: load}, metric: phase_deviation, low: 1.75}
  - {id: f8_noise_unsteadies_pr, figure: Fig. 8, claim: "noise makes PR less steady: φ^s drops in S2 against S1", paper: "large drop in S2", test: compare, table: situations, metric: phase_deviation, a: {feedback: pr, scenario: noise}, b: {feedback: pr, scenario: normal}, direction: less}
  - {id: f8_pm_steadier_S1, figure: Fig. 8, claim: "PM is steadier than PR in S1", paper: "PM > PR in S1, S2", test: compare, table: situations, metric: phase_deviation, a: {feedback: pm, scenario: normal}, b: {feedback: pr, scenario: normal}, direction: greater}
  - {id: f8_pm_steadier_S2, figure: Fig. 8, claim: "PM is steadier than PR in S2", paper: "PM > PR in S1, S2", test: compare, table: situations, metric: phase_deviation, a: {feedback: pm, scenario: noise}, b: {feedback: pr, scenario: noise}, direction: greater}
  - {id: f8_pr_steadier_S3, figure: Fig. 8, claim: "PR is steadier than PM in S3", paper: "PM < PR in S3, S4", test: compare, table: situations, metric: phase_deviation, a: {feedback: pr, scenario: damage}, b: {feedback: pm, scenario: damage}, direction: greater}
  - {id: f8_pr_steadier_S4, figure: Fig. 8, claim: "PR is steadier than PM in S4", paper: "PM < PR in S3, S4", test: compare, table: situations, metric: phase_deviation, a: {feedback: pr, scenario: load}, b: {feedback: pm, scenario: load}, direction: greater}
  # ------------------------------------------------------------------ Fig. 9: COT (lower: cheaper)
  - {id: f9_pm_cheapest_S1, figure: Fig. 9, claim: "PM is cheapest in S1 (lowest mean COT)", paper: "lowest: S1", test: extreme, table: situations, select: {feedback: pm}, metric: cot, per: scenario, expect: normal, extreme: min}
  - {id: f9_pm_dearest_S3, figure: Fig. 9, claim: "PM is dearest in S3 (highest mean COT)", paper: "highest: S3", test: extreme, table: situations, select: {feedback: pm}, metric: cot, per: scenario, expect: damage, extreme: max}
  - {id: f9_pm_S1, figure: Fig. 9, claim: "PM's mean COT is below 0.9 in S1", paper: "< 0.9", test: value, table: situations, select: {feedback: pm, scenario: normal}, metric: cot, high: 0.9}
  - {id: f9_pm_S2, figure: Fig. 9, claim: "PM's mean COT is below 0.9 in S2", paper: "< 0.9", test: value, table: situations, select: {feedback: pm, scenario: noise}, metric: cot, high: 0.9}
  - {id: f9_pm_S3, figure: Fig. 9, claim: "PM's mean COT exceeds 0.9 in S3", paper: "> 0.9", test: value, table: situations, select: {feedback: pm, scenario: damage}, metric: cot, low: 0.9}
  - {id: f9_pm_S4, figure: Fig. 9, claim: "PM's mean COT exceeds 0.9 in S4", paper: "> 0.9", test: value, table: situations, select: {feedback: pm, scenario: load}, metric: cot, low: 0.9}
  - {id: f9_pr_dearest_S2, figure: Fig. 9, claim: "PR is dearest in S2 (highest mean COT)", paper: "highest: S2", test: extreme, table: situations, select: {feedback: pr}, metric: cot, per: scenario, expect: noise, extreme: max}
  - {id: f9_pm_cheaper_S1, figure: Fig. 9, claim: "PM is cheaper than PR in S1", paper: "PM < PR in S1, S2", test: compare, table: situations, metric: cot, a: {feedback: pm, scenario: normal}, b: {feedback: pr, scenario: normal}, direction: less}
  - {id: f9_pm_cheaper_S2, figure: Fig. 9, claim: "PM is cheaper than PR in S2", paper: "PM < PR in S1, S2", test: compare, table: situations, metric: cot, a: {feedback: pm, scenario: noise}, b: {feedback: pr, scenario: noise}, direction: less}
  - {id: f9_pr_cheaper_S3, figure: Fig. 9, claim: "PR is cheaper than PM in S3", paper: "PM > PR in S3, S4", test: compare, table: situations, metric: cot, a: {feedback: pr, scenario: damage}, b: {feedback: pm, scenario: damage}, direction: less}
  - {id: f9_pr_cheaper_S4, figure: Fig. 9, claim: "PR is cheaper than PM in S4", paper: "PM > PR in S3, S4", test: compare, table: situations, metric: cot, a: {feedback: pr, scenario: load}, b: {feedback: pm, scenario: load}, direction: less}
  - {id: d_steady_is_cheap, figure: Discussion (Figs. 8-9), claim: "steadier gaits are cheaper: φ^s and COT correlate negatively", paper: "higher φ^s goes with lower COT", test: correlation, table: situations, metric: phase_deviation, other: cot, direction: less, n: 10}
  # ------------------------------------------------------------------ Fig. 10-11: GRF distribution per leg
  - {id: f10_pm_grf_asymmetric, figure: Fig. 10, claim: "under PM the legs' GRFs are less alike in S3-S4 than in S1-S2", paper: "symmetric S1-S2, asymmetric S3-S4", test: compare, table: situations, metric: {cv: [grf_RF, grf_RH, grf_LF, grf_LH]}, a: {feedback: pm, scenario: [damage, load]}, b: {feedback: pm, scenario: [normal, noise]}, direction: greater}
  - {id: f11_pr_grf_asymmetric, figure: Fig. 11, claim: "under PR the legs' GRFs are less alike in S3-S4 than in S1-S2", paper: "symmetric S1-S2, asymmetric S3-S4", test: compare, table: situations, metric: {cv: [grf_RF, grf_RH, grf_LF, grf_LH]}, a: {feedback: pr, scenario: [damage, load]}, b: {feedback: pr, scenario: [normal, noise]}, direction: greater}

figures:  # drawn from the tables only; the paper's values are drawn on them
  - {kind: sweep, name: fig4_pm_gain, table: fig4, x: feedback.gain, metric: convergence_time_s,
     title: "Fig. 4: PM, success and T against γ",
     shade: [{range: [0.12, 0.36], label: "paper: 100 % success"}, {range: [0.12, 0.6], label: "paper (Discussion): working range"}],
     points: [{x: 0.36, y: 6.0, label: "paper: mean T ≈ 6 s"}]}
  - {kind: sweep, name: fig5_pr_threshold, table: fig5, x: feedback.threshold, metric: convergence_time_s,
     title: "Fig. 5: PR, success and T against F_t",
     shade: [{range: [0.09, 0.91], label: "paper: ≥ 40 % success"}],
     points: [{x: 0.64, y: 1.0, label: "paper: 100 %, mean T ≈ 1 s"}]}
  - {kind: box, name: fig7_convergence_time, table: situations, metric: convergence_time_s, by: scenario, hue: feedback,
     order: [normal, noise, damage, load], title: "Fig. 7: convergence time T [s]"}
  - {kind: box, name: fig8_phase_deviation, table: situations, metric: phase_deviation, by: scenario, hue: feedback,
     order: [normal, noise, damage, load], title: "Fig. 8: phase deviation φ^s"}
  - {kind: box, name: fig9_cot, table: situations, metric: cot, by: scenario, hue: feedback,
     order: [normal, noise, damage, load], title: "Fig. 9: cost of transport"}
  - {kind: legs, name: fig10_grf_pm, table: situations, select: {feedback: pm}, by: scenario,
     order: [normal, noise, damage, load], columns: [grf_RF, grf_RH, grf_LF, grf_LH], title: "Fig. 10: GRF per leg under PM [N]"}
  - {kind: legs, name: fig11_grf_pr, table: situations, select: {feedback: pr}, by: scenario,
     order: [normal, noise, damage, load], columns: [grf_RF, grf_RH, grf_LF, grf_LH], title: "Fig. 11: GRF per leg under PR [N]"}
# The paper prints no medians for Figs. 7-9, only the bounds its text states (the `value`
# claims, drawn on the box plots). Medians read off the paper's figures can be added here as
# {figure name: {hue: {group: value}}}, e.g. fig7_convergence_time: {pm: {normal: 2.1}}.
paper_values: {}
