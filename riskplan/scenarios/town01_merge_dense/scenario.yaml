# Built by `riskplan scenario new` from town01_merge.net.xml, junction 26, manoeuvre merge.
# Conflict points (x, y; ego metres to it; approach with right of way over the ego):
#   1 -> 0: (345.6, -2.0), 43.4 m, priority
description: ego from 16 makes a merge (r) at junction 26 into 0; traffic from 1 approaches meets it
net: ../town01_merge/town01_merge.net.xml
ego: {lane: '16_0', pos: 5.63, speed: 6.0, max_speed: 10.0}
goal: {lane: '0_0', distance: 15.0}
time_limit: 25.0
behaviour: {p_ignore_leader: 0.5, p_ignore_right_of_way: 1.0}
traffic:
- name: from_1
  routes:
  - edges: ['1', '0']
    probability: 1.0
  depart_time: [1.85, 4.35]
  depart_pos: [156.55, 156.55]
  speed: [10.42, 13.89]
  depart_lane: best
  count: 6
  spacing: [18.0, 28.0]
