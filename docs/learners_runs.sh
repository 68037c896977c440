#!/bin/bash
# The runs behind docs/learners.md, one at a time, niced (from the repository root).
# Each is a plain `cpgexp train`; a finished run (summary.json present) is skipped.
set -u
R=${1:-results/learners}
t() { out=$1; shift; [ -f $out/summary.json ] && return; rm -rf $out; nice -n 10 cpgexp train --out $out "$@" > $out.log 2>&1; }
B="robot=biped3 learner=nnrl"
# the biped's schedule (the defaults): chosen on learner seeds 10-14, then run once on 0-4
mkdir -p $R/biped_torso_stable_seeds10to14 $R/biped_torso_stable
for s in 10 11 12 13 14; do t $R/biped_torso_stable_seeds10to14/seed$s $B seed=$s; done
for s in 0 1 2 3 4; do t $R/biped_torso_stable/seed$s $B seed=$s; done
# the earlier schedule (actor rate 0.1, σ 0.15 -> 0.02 over 150 episodes, no checks, no stop)
OLD="learner.actor_lr=0.1 learner.critic_warmup_episodes=0 learner.exploration_schedule=episodes learner.check_every=0 learner.stable_checks=0 learner.episodes=150"
mkdir -p $R/biped_torso $R/biped_survival $R/biped_gains $R/biped_torso_seeds5to9 $R/biped_torso_height $R/biped_survival_height
for s in 0 1 2 3 4; do t $R/biped_torso/seed$s $B $OLD seed=$s; done
for s in 0 1 2 3 4; do t $R/biped_gains/seed$s $B $OLD learner.learn_gains=true seed=$s; done
for s in 0 1 2 3 4; do t $R/biped_survival/seed$s $B $OLD learner.objective=survival seed=$s; done
for s in 5 6 7 8 9; do t $R/biped_torso_seeds5to9/seed$s $B $OLD seed=$s; done
for s in 0 1 2 3 4; do t $R/biped_survival_height/seed$s $B $OLD learner.objective=survival robot.strike_stance_rad=null seed=$s; done
for s in 0 1 2 3 4; do t $R/biped_torso_height/seed$s $B $OLD robot.strike_stance_rad=null seed=$s; done
# the looper, 40 episodes per learner seed (100 is the default and the reproduction's)
L="robot=looper learner=cpg_actor_critic learner.episodes=40 learner.evaluation_seeds=3"
CAMERA="robot.obs_noise_m=0.003 robot.obs_delay_steps=2 robot.camera_hz=10"
mkdir -p $R/looper_ideal $R/looper_camera
for s in 0 1 2 3 4; do t $R/looper_ideal/seed$s $L seed=$s; done
for s in 0 1 2 3 4; do t $R/looper_camera/seed$s $L $CAMERA seed=$s; done
for d in $R/*/; do cpgexp report $d > /dev/null; done
echo ALLDONE
