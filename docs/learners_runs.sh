#!/bin/bash
# The done-when runs, one at a time, niced.
cd /work/learn && . .venv/bin/activate
R=results/learners
t() { out=$1; shift; [ -f $out/summary.json ] && return; rm -rf $out; nice -n 10 cpgexp train --out $out "$@" > $out.log 2>&1; }
mkdir -p $R/biped_torso $R/looper_ideal $R/looper_camera $R/biped_survival $R/biped_gains $R/looper_sweep
for s in 0 1 2 3 4; do t $R/biped_torso/seed$s robot=biped3 learner=nnrl seed=$s; done
for s in 0 1 2 3 4; do t $R/looper_ideal/seed$s robot=looper learner=cpg_actor_critic learner.evaluation_seeds=5 seed=$s; done
for s in 0 1 2 3 4; do t $R/looper_camera/seed$s robot=looper learner=cpg_actor_critic learner.evaluation_seeds=5 robot.obs_noise_m=0.003 robot.obs_delay_steps=2 robot.camera_hz=10 seed=$s; done
for s in 0 1 2 3 4; do t $R/biped_survival/seed$s robot=biped3 learner=nnrl learner.objective=survival seed=$s; done
for s in 0 1 2 3 4; do t $R/biped_gains/seed$s robot=biped3 learner=nnrl learner.learn_gains=true seed=$s; done
for sig in 0.1 0.01 0.001; do for eta in 1 0.1 0.01; do
  t $R/looper_sweep/sigma${sig}_eta${eta} robot=looper learner=cpg_actor_critic learner.episodes=30 learner.evaluation_seeds=3 learner.noise_std=$sig learner.learning_rate=$eta seed=0
done; done
echo ALLDONE
