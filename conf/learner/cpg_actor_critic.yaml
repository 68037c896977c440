# CPG-actor-critic with the natural policy gradient (Makino et al. eq. 3-5) on robot=looper.
# Schema and defaults: cpgexp.schema.CpgActorCriticConfig.
defaults:
  - /schema/learner/cpg_actor_critic@_here_
  - _self_
