#!/bin/bash
# The runs behind docs/learners.md, one at a time, niced (from the repository root).
# Each is a plain `cpgexp train`; a finished run (summary.json present) is skipped.
set -u
R=${1:-results/learners}
t() { out=$1; shift; [ -f $out/summary.json ] && return; rm -rf $out; nice -n 10 cpgexp train --out $out "$@" > $out.log 2>&1; }
mkdir -p $R/biped_torso $R/looper_ideal $R/looper_camera $R/biped_survival $R/biped_gains $R/looper_sweep
for s in 0 1 2 3 4; do t $R/biped_torso/seed$s robot=biped3 learner=nnrl seed=$s; done
L="robot=looper learner=cpg_actor_critic learner.episodes=40 learner.evaluation_seeds=3"
CAMERA="robot.obs_noise_m=0.003 robot.obs_delay_steps=2 robot.camera_hz=10"
for s in 0 1 2 3 4; do t $R/looper_ideal/seed$s $L seed=$s; done
for s in 0 1 2 3 4; do t $R/looper_camera/seed$s $L $CAMERA seed=$s; done
for s in 0 1 2 3 4; do t $R/biped_gains/seed$s robot=biped3 learner=nnrl learner.learn_gains=true seed=$s; done
for s in 0 1 2 3 4; do t $R/biped_survival/seed$s robot=biped3 learner=nnrl learner.objective=survival seed=$s; done
# five more learner seeds of the default, run afterwards to see whether 3 of 5 is typical
mkdir -p $R/biped_torso_seeds5to9
for s in 5 6 7 8 9; do t $R/biped_torso_seeds5to9/seed$s robot=biped3 learner=nnrl seed=$s; done
# the same two objectives with the earlier heel-strike trigger (swing foot down to ground level)
mkdir -p $R/biped_torso_height $R/biped_survival_height
for s in 0 1 2 3 4; do t $R/biped_survival_height/seed$s robot=biped3 learner=nnrl learner.objective=survival robot.strike_stance_rad=null seed=$s; done
for s in 0 1 2 3 4; do t $R/biped_torso_height/seed$s robot=biped3 learner=nnrl robot.strike_stance_rad=null seed=$s; done
# σ and η of the looper (the sweep command runs quadruped trials only, so a loop of trainings)
for sig in 0.1 0.01; do for eta in 1 0.1 0.01; do
  t $R/looper_sweep/sigma${sig}_eta${eta} $L learner.episodes=20 learner.evaluation_seeds=2 \
    learner.noise_std=$sig learner.learning_rate=$eta seed=0
done; done
for d in $R/*/; do cpgexp report $d > /dev/null; done
echo ALLDONE
