# Merge at a T-junction (paper §4): the ego starts parked 11 m before the junction on the minor road, waits for an
# aggressive vehicle on the main road, then turns right into the gap before the following vehicles.
description: ego parked on the minor road merges right into eastbound main-road traffic
net: merge.net.xml
ego:
  lane: S2C_0
  pos: -11.0          # front bumper 11 m before the junction
  speed: 0.0
  max_speed: 10.0
goal:
  lane: C2E_0
  distance: 8.0
time_limit: 25.0
behaviour:
  p_ignore_leader: 0.5
  p_ignore_right_of_way: 1.0
traffic:
  - name: aggressive   # fast, ignores everyone (the ego included) and right of way
    routes:
      - {edges: [W2C, C2E], probability: 1.0}
    depart_pos: [148.0, 162.0]  # 30-44 m before the junction
    speed: [12.5, 14.0]
    p_ignore_right_of_way: 1.0
    aggressive: true
  - name: main_flow    # the platoon behind it: the ego merges into one of its gaps
    count: 3
    routes:
      - {edges: [W2C, C2E], probability: 0.8}
      - {edges: [W2C, C2S], probability: 0.2}
    depart_pos: [100.0, 120.0]
    spacing: [18.0, 40.0]
    speed: [8.0, 10.0]
  - name: opposite     # westbound on the far lane
    count: 2
    routes:
      - {edges: [E2C, C2W], probability: 0.8}
      - {edges: [E2C, C2S], probability: 0.2}
    depart_pos: [40.0, 75.0]
    spacing: [25.0, 40.0]
    speed: [8.0, 11.0]
