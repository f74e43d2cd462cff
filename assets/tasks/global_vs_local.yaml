# Fig. 4 of the paper: two branches lead from start to the goal. The first step of branch a
# looks better (higher E*a), but its next skill c cannot run (E = 0 when its resource fails), so
# a local decision walks into a dead end while the global decision, weighting each arc entering
# skill k with 1 - E_k*a_k, takes branch b.
net: global_vs_local
goal: goal
places:
  - {name: start, skill: start_skill, tokens: 1}
  - {name: a, skill: skill_a}
  - {name: b, skill: skill_b}
  - {name: c, skill: skill_c}
  - {name: d, skill: skill_d}
  - goal
transitions:
  - {name: to_a, from: [start], to: [a], guard: leave}
  - {name: to_b, from: [start], to: [b], guard: leave}
  - {name: a_to_c, from: [a], to: [c], guard: leave}
  - {name: b_to_d, from: [b], to: [d], guard: leave}
  - {name: c_done, from: [c], to: [goal], guard: leave}
  - {name: d_done, from: [d], to: [goal], guard: leave}
