# Dense variant of `roundabout` (twice the vehicles, faster traffic): the same circulating pair, two
# cars from the east and four from the west, fastest speeds +1 m/s. Same net, ego and goal.
description: 'ego from the south enters the ring behind or ahead of circulating cars and leaves to the north (dense: twice
  the vehicles)'
net: ../roundabout/roundabout.net.xml
ego: {lane: S2RS_0, pos: -25.0, speed: 6.0, max_speed: 10.0}
goal: {lane: RN2N_0, distance: 15.0}
time_limit: 30.0
behaviour: {p_ignore_leader: 0.5, p_ignore_right_of_way: 1.0}
traffic:
- name: circulating
  routes:
  - edges: [RW2RS, RS2RE, RE2E]
    probability: 0.5
  - edges: [RW2RS, RS2RE, RE2RN, RN2N]
    probability: 0.3
  - edges: [RW2RS, RS2S]
    probability: 0.2
  depart_time: [0.0, 1.0]
  depart_pos: [2.0, 16.0]
  speed: [6.5, 9.3]
- name: circulating_behind
  routes:
  - edges: [RN2RW, RW2RS, RS2RE, RE2E]
    probability: 0.5
  - edges: [RN2RW, RW2RS, RS2RE, RE2RN, RN2N]
    probability: 0.3
  - edges: [RN2RW, RW2RS, RS2S]
    probability: 0.2
  depart_time: [0.0, 1.0]
  depart_pos: [0.0, 12.0]
  speed: [6.5, 9.3]
- name: from_east
  routes:
  - edges: [E2RE, RE2RN, RN2RW, RW2W]
    probability: 0.5
  - edges: [E2RE, RE2RN, RN2N]
    probability: 0.5
  depart_time: [0.0, 1.5]
  depart_pos: [30.0, 60.0]
  speed: [7.0, 11.0]
  count: 2
  spacing: [20.0, 30.0]
- name: from_west
  routes:
  - edges: [W2RW, RW2RS, RS2RE, RE2E]
    probability: 0.6
  - edges: [W2RW, RW2RS, RS2S]
    probability: 0.4
  depart_time: [0.0, 1.0]
  depart_pos: [70.0, 95.0]
  speed: [8.0, 12.0]
  count: 4
  spacing: [14.0, 22.0]
