# Ghanbari et al., "Neural network reinforcement learning for walking control of a 3-link
# biped robot": its learning claims (Figs. 4-5 and the text), tested over learner seeds by
# `cpgexp reproduce biped`. The column names below are those `cpgexp train` writes today;
# this file is the only place they and the thresholds live (schema: conf/paper/pm_pr.yaml).
paper: biped
title: "Ghanbari et al., 3-link biped, neural actor-critic (Figs. 4-5)"
kind: training
runs:
  learn: {command: train, overrides: [robot=biped3, learner=nnrl], seeds: [0, 1, 2], done: summary.json}
tables:
  curve: "learn-seed*/learning_curve.csv"
  evaluation: "learn-seed*/evaluation.csv"
  summary: "learn-seed*/summary.json"
defaults: {trials: all, n: 3, alpha: 0.05}
claims:
  - id: b4_few_iterations
    figure: Fig. 4
    claim: "the reward approximately reaches its optimum in a few iterations (first episode that walks the full episode)"
    paper: "a few iterations (tested: median over seeds <= 20)"
    test: value
    table: summary
    metric: first_full_episode
    stat: median
    high: 20
  - id: b4_reward_rises
    figure: Fig. 4
    claim: "the return rises with learning (last 10 episodes above the first 10, pooled over seeds)"
    paper: "reward rises to its optimal value"
    test: compare
    table: curve
    metric: return
    a: {episode: {between: [141, 150]}}
    b: {episode: {between: [1, 10]}}
    direction: greater
    n: 10
  - id: b_walks_after
    figure: Sect. IV
    claim: "after learning the biped walks more steps than before (same evaluation starts)"
    paper: "stable walking after learning"
    test: compare
    table: evaluation
    metric: steps_walked
    a: {phase: after}
    b: {phase: before}
    direction: greater
    n: 5
  - id: b_no_falls_after
    figure: Sect. IV
    claim: "after learning the biped rarely falls (at most 20 % of evaluation episodes)"
    paper: "stable walking"
    test: rate
    table: evaluation
    select: {phase: after}
    column: fell
    max_rate: 0.2
    n: 5
  - id: b5_limit_cycle
    figure: Fig. 5
    claim: "the torso settles on a limit cycle: successive post-impact states converge (median step-to-step ratio < 1)"
    paper: "torso trajectory orbits in a limit cycle"
    test: value
    table: summary
    metric: poincare_analytic_median_ratio
    stat: median
    high: 1.0
figures:
  - {kind: curve, name: fig4_learning_curve, table: curve, x: episode, y: return, smooth: 10,
     title: "Fig. 4: return per episode, per learner seed"}
  - {kind: box, name: steps_walked, table: evaluation, metric: steps_walked, by: phase, hue: model,
     order: [before, after], title: "steps walked before and after learning"}
paper_values: {}
