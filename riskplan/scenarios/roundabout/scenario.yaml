# Single-lane roundabout (radius 20 m, ring 30 km/h, counter-clockwise) with four arms. The ego enters from the
# south and leaves to the north (half a turn): it must give way to ring traffic at its entry, and cars entering
# from the east cut in ahead of it (traffic ignores right of way; half ignores its leader).
description: ego from the south enters the ring behind or ahead of circulating cars and leaves to the north
net: roundabout.net.xml
ego:
  lane: S2RS_0
  pos: -25.0          # front bumper 25 m before the ring, approaching at 6 m/s
  speed: 6.0
  max_speed: 10.0
goal:
  lane: RN2N_0
  distance: 15.0
time_limit: 30.0
behaviour:
  p_ignore_leader: 0.5
  p_ignore_right_of_way: 1.0
traffic:
  - name: circulating  # already on the ring, reaching the ego's entry 2-4 s in
    routes:
      - {edges: [RW2RS, RS2RE, RE2E], probability: 0.5}
      - {edges: [RW2RS, RS2RE, RE2RN, RN2N], probability: 0.3}
      - {edges: [RW2RS, RS2S], probability: 0.2}
    depart_time: [0.0, 1.0]
    depart_pos: [2.0, 16.0]
    speed: [6.5, 8.3]
  - name: circulating_behind  # a quarter turn further back (on its own edge: the ring edges are 20 m long)
    routes:
      - {edges: [RN2RW, RW2RS, RS2RE, RE2E], probability: 0.5}
      - {edges: [RN2RW, RW2RS, RS2RE, RE2RN, RN2N], probability: 0.3}
      - {edges: [RN2RW, RW2RS, RS2S], probability: 0.2}
    depart_time: [0.0, 1.0]
    depart_pos: [0.0, 12.0]
    speed: [6.5, 8.3]
  - name: from_east    # enters the ring at the ego's first exit, about when the ego passes it
    routes:
      - {edges: [E2RE, RE2RN, RN2RW, RW2W], probability: 0.5}
      - {edges: [E2RE, RE2RN, RN2N], probability: 0.5}
    depart_time: [0.0, 1.5]
    depart_pos: [30.0, 60.0]
    speed: [7.0, 10.0]
  - name: from_west    # a later wave from the west arm
    routes:
      - {edges: [W2RW, RW2RS, RS2RE, RE2E], probability: 0.6}
      - {edges: [W2RW, RW2RS, RS2S], probability: 0.4}
    depart_time: [0.0, 1.0]
    depart_pos: [70.0, 95.0]
    speed: [8.0, 11.0]
