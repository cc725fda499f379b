# Built by `riskplan scenario new` from town04_left_turn.net.xml, junction 1452, manoeuvre left.
# Conflict points (x, y; ego metres to it; approach with right of way over the ego):
#   -17 -> 9: (192.8, 173.1), 46.5 m
#   -17 -> -18: (198.6, 171.3), 40.2 m
#   -9 -> -10: (200.3, 169.5), 37.8 m, priority
#   -9 -> 17: (198.3, 171.5), 40.6 m
#   10 -> 9: (193.8, 173.1), 45.4 m, priority
#   10 -> -18: (200.5, 169.3), 37.5 m
description: ego from 18 makes a left (l) at junction 1452 into 9; traffic from 3 approaches meets it
net: ../town04_left_turn/town04_left_turn.net.xml
ego: {lane: '18_0', pos: 39.23, speed: 6.0, max_speed: 10.0}
goal: {lane: '9_0', distance: 15.0}
time_limit: 25.0
behaviour: {p_ignore_leader: 0.5, p_ignore_right_of_way: 1.0}
traffic:
- name: from_m17
  routes:
  - edges: ['-17', '9']
    probability: 1.0
  - edges: ['-17', '-18']
    probability: 1.0
  depart_time: [0.0, 2.5]
  depart_pos: [37.14, 37.14]
  speed: [10.42, 13.89]
  depart_lane: best
  count: 2
  spacing: [18.0, 28.0]
- name: from_m9
  routes:
  - edges: ['-9', '-10']
    probability: 1.0
  - edges: ['-9', '17']
    probability: 1.0
  depart_time: [1.9, 4.4]
  depart_pos: [47.01, 47.01]
  speed: [10.42, 13.89]
  depart_lane: best
  count: 2
  spacing: [18.0, 28.0]
- name: from_10
  routes:
  - edges: ['10', '9']
    probability: 1.0
  - edges: ['10', '-18']
    probability: 1.0
  depart_time: [1.65, 4.15]
  depart_pos: [35.32, 35.32]
  speed: [10.42, 13.89]
  depart_lane: best
  count: 2
  spacing: [18.0, 28.0]
