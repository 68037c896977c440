# Ghanbari et al., "Neural network reinforcement learning for walking control of a 3-link
# biped robot": its learning claims (Figs. 4-5 and the text), each with the paper's
# sentence quoted, tested over learner seeds by `cpgexp reproduce biped`. The learner seeds
# are pre-registered here (0-4, written 2026-12-15 before the runs they judge; never change
# them after seeing results). The replicate is the learner seed (`unit: run`); a missing
# value (no full episode, no Poincaré ratio) is a failure. Fig. 4 plots the discounted
# reward, so the curve claim reads `discounted_return` (the undiscounted torso return
# scores a fall above a walk). Evaluations are those of the paper's model (analytic).
# Schema: conf/paper/pm_pr.yaml.
paper: biped
title: "Ghanbari et al., 3-link biped, neural actor-critic (Figs. 4-5)"
kind: training
runs:
  learn: {command: train, overrides: [robot=biped3, learner=nnrl], seeds: [0, 1, 2, 3, 4], done: summary.json}
tables:
  curve: "learn-seed*/learning_curve.csv"
  evaluation: "learn-seed*/evaluation.csv"
  summary: "learn-seed*/summary.json"
alpha: 0.05
defaults: {trials: all, n: 5, unit: run}
claims:
  - id: b4_few_iterations
    figure: Fig. 4
    claim: "the first episode that walks the full episode comes within 20 episodes (median over seeds; a seed that never does fails)"
    paper: "As can be clearly seen, the reward approximately reaches its optimal value in a few iterations."
    test: value
    table: summary
    metric: first_full_episode
    stat: median
    high: 20
  - id: b4_reward_rises
    figure: Fig. 4
    claim: "each seed's discounted return over its last 10 episodes is above that over its first 10 (per-seed means)"
    paper: "Fig. 4. Discounted reward in learning process."
    test: compare
    table: curve
    metric: discounted_return
    a: {episode: {last: 10}}
    b: {episode: {first: 10}}
    direction: greater
  - id: b_walks_after
    figure: Sect. IV
    claim: "after learning each seed's policy walks more steps per evaluation start than before learning (analytic model)"
    paper: "The results reveal the ability of the proposed neural network reinforcement learning method to control the stability of the robot's links after a few numbers of iterations."
    test: compare
    table: evaluation
    select: {model: analytic}
    metric: steps_walked
    a: {phase: after}
    b: {phase: before}
    direction: greater
  - id: b_no_falls_after
    figure: Sect. IV
    claim: "after learning each seed falls in at most 20 % of its evaluation starts (each seed's share significantly below 50 %; analytic model)"
    paper: "Results of the presented control method reveal its efficiency in stable walking control of the biped robot model as a nonlinear complex dynamic task."
    test: rate
    table: evaluation
    select: {phase: after, model: analytic}
    per: run
    groups: [learn-seed0, learn-seed1, learn-seed2, learn-seed3, learn-seed4]  # every pre-registered seed
    column: fell
    max_rate: 0.2
    null_rate: 0.5
  - id: b5_limit_cycle
    figure: Fig. 5
    claim: "successive post-impact states converge: the median over seeds of the step-to-step distance ratio is below 1"
    paper: "The results of our simulations also reveal that the trajectory of the proposed biped robot's torso orbits in a limit cycle in phase space as depicted in Fig. 5."
    test: value
    table: summary
    metric: poincare_analytic_median_ratio
    stat: median
    high: 1.0
figures:
  - {kind: curve, name: fig4_learning_curve, table: curve, x: episode, y: discounted_return, smooth: 10,
     title: "Fig. 4: discounted return per episode, per learner seed"}
  - {kind: box, name: steps_walked, table: evaluation, metric: steps_walked, by: phase, hue: model,
     order: [before, after], title: "steps walked before and after learning"}
paper_values: {}
