# Unprotected left turn at a 4-way junction without traffic lights (paper §4: the ego yields to a fast vehicle,
# then enters so that a second one gives way). North-south is the priority road; traffic ignores right of way.
description: ego from the south turns left (west) across three vehicles arriving together
net: left_turn.net.xml
ego:
  lane: S2C_0
  pos: -20.0          # front bumper 20 m before the stop line, approaching at 6 m/s
  speed: 6.0
  max_speed: 10.0
goal:
  lane: C2W_0
  distance: 8.0
time_limit: 20.0
behaviour:
  p_ignore_leader: 0.5
  p_ignore_right_of_way: 1.0
traffic:
  - name: oncoming     # from the north, fast
    routes:
      - {edges: [N2C, C2S], probability: 0.6}
      - {edges: [N2C, C2E], probability: 0.2}
      - {edges: [N2C, C2W], probability: 0.2}
    depart_time: [0.0, 0.5]
    depart_pos: [37.0, 50.0]   # 22-35 m before the junction: arrives before the ego can cross
    speed: [10.5, 13.5]
  - name: from_east
    routes:
      - {edges: [E2C, C2W], probability: 0.5}
      - {edges: [E2C, C2S], probability: 0.25}
      - {edges: [E2C, C2N], probability: 0.25}
    depart_time: [0.0, 1.0]
    depart_pos: [27.0, 42.0]   # 30-45 m before the junction
    speed: [7.0, 10.0]
  - name: from_west
    routes:
      - {edges: [W2C, C2E], probability: 0.5}
      - {edges: [W2C, C2N], probability: 0.25}
      - {edges: [W2C, C2S], probability: 0.25}
    depart_time: [0.0, 1.0]
    depart_pos: [17.0, 37.0]   # 35-55 m before the junction
    speed: [7.0, 10.0]
