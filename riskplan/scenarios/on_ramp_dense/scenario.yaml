# Dense variant of `on_ramp` (at least twice the vehicles, faster traffic): every group doubled, its
# fastest speed +1 m/s. Same net, ego and goal.
description: 'ego from the on-ramp changes from the ending acceleration lane into a gap of a main-road platoon (dense: twice
  the vehicles)'
net: ../on_ramp/on_ramp.net.xml
ego: {lane: R2B_0, pos: -70.0, speed: 10.0, max_speed: 15.0}
goal: {lane: C2D_0, distance: 20.0}
time_limit: 30.0
behaviour: {p_ignore_leader: 0.5, p_ignore_right_of_way: 1.0}
traffic:
- name: right_lane
  count: 6
  routes:
  - edges: [A2B, B2C, C2D]
  depart_time: [0.0, 1.0]
  depart_pos: [190.0, 235.0]
  spacing: [22.0, 34.0]
  speed: [12.0, 16.0]
  depart_lane: '0'
- name: left_lane
  count: 4
  routes:
  - edges: [A2B, B2C, C2D]
  depart_time: [0.0, 1.0]
  depart_pos: [170.0, 240.0]
  spacing: [25.0, 40.0]
  speed: [14.0, 17.5]
  depart_lane: '1'
