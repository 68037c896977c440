# Makino et al., "Adaptive control of a looper-like robot based on the CPG-actor-critic
# method": its learning claims (Figs. 3-4 and the text), tested over learner seeds by
# `cpgexp reproduce looper`. The column names below are those `cpgexp train` writes today;
# this file is the only place they and the thresholds live (schema: conf/paper/pm_pr.yaml).
paper: looper
title: "Makino et al., looper-like robot, CPG-actor-critic (Figs. 3-4)"
kind: training
runs:
  learn: {command: train, overrides: [robot=looper, learner=cpg_actor_critic], seeds: [0, 1, 2], done: params.json}
tables:
  curve: "learn-seed*/learning_curve.csv"
  evaluation: "learn-seed*/evaluation.csv"
  summary: "learn-seed*/summary.json"
defaults: {trials: all, n: 3, alpha: 0.05}
claims:
  - id: l3_reward_rises
    figure: Fig. 3
    claim: "the average reward per episode rises with learning (episodes 91-100 above 1-10, pooled over seeds)"
    paper: "learning curve rises, then plateaus"
    test: compare
    table: curve
    metric: mean_reward
    a: {episode: {between: [91, 100]}}
    b: {episode: {between: [1, 10]}}
    direction: greater
    n: 10
  - id: l3_fast
    figure: Fig. 3
    claim: "appropriate control is reached after about 10 episodes (smoothed reward at 90 % of its plateau)"
    paper: "about 10 episodes (tested: median over seeds <= 20)"
    test: value
    table: summary
    metric: episode_90pct_plateau
    stat: median
    high: 20
  - id: l4_faster_after
    figure: Fig. 4
    claim: "after 100 episodes the robot moves forward much farther than before learning (same starts)"
    paper: "after learning much faster forward"
    test: compare
    table: evaluation
    metric: distance_m
    a: {phase: after}
    b: {phase: before}
    direction: greater
    n: 10
  - id: l4_forward_after
    figure: Fig. 4
    claim: "after learning the robot moves forward (median distance of an evaluation episode > 0)"
    paper: "moves forward"
    test: value
    table: evaluation
    select: {phase: after}
    metric: distance_m
    stat: median
    low: 0.0
    n: 10
figures:
  - {kind: curve, name: fig3_learning_curve, table: curve, x: episode, y: mean_reward, smooth: 30,
     title: "Fig. 3: average reward per episode, per learner seed"}
  - {kind: box, name: fig4_distance, table: evaluation, metric: distance_m, by: phase, order: [before, after],
     title: "Fig. 4: distance of an evaluation episode before and after learning [m]"}
beside:  # shown as tables: our value per learner seed beside the paper's
  - title: "θ after learning (the paper: after 100 episodes)"
    table: summary
    columns: [theta_learned_1, theta_learned_2, theta_learned_3, theta_learned_4, theta_learned_5, theta_learned_6]
    paper: [0.0007, -0.0064, -0.0027, -0.0011, -0.0102, 0.0017]
paper_values: {}
