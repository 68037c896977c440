# S4: a 0.6 kg payload on the body, near the hind legs.
defaults:
  - /schema/scenario/load@_here_
  - _self_
name: load
payload_kg: 0.6
