evaluations: 11
complete: 0
target: every cell >= 12/15 (success)
region:
  points: 0
importances:
  cpg.mi: 0.9288275376938522
  robot.lift_m: 0.07117246230614786
best:
  evaluation: 1
  state: pruned
  target_met: false
  score: 0.7333333333333333
  cells_met: 7/8
  successes:
    pm/normal: 15
    pr/normal: 15
    pm/noise: 15
    pr/noise: 15
    pm/damage: 15
    pr/damage: 15
    pm/load: 15
    pr/load: 2
  overrides: cpg.mi=0.196787 robot.lift_m=0.00798383
  reproduce:
  - cpgexp sweep feedback=pm feedback.gain=0.36 scenario=normal,noise,damage,load
    cpg.mi=0.196787 robot.lift_m=0.00798383 --trials 15
  - cpgexp sweep feedback=pr feedback.threshold=0.64 scenario=normal,noise,damage,load
    cpg.mi=0.196787 robot.lift_m=0.00798383 --trials 15
