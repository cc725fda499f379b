# Dense variant of merge: the same T-junction and parked ego, 12 vehicles instead of 6: a longer,
# tighter main-road platoon behind the aggressive car, a late second platoon and more westbound traffic.
description: ego parked on the minor road merges right into dense eastbound traffic
net: ../merge/merge.net.xml
ego:
  lane: S2C_0
  pos: -11.0
  speed: 0.0
  max_speed: 10.0
goal:
  lane: C2E_0
  distance: 8.0
time_limit: 35.0
behaviour:
  p_ignore_leader: 0.5
  p_ignore_right_of_way: 1.0
traffic:
  - name: aggressive
    routes:
      - {edges: [W2C, C2E], probability: 1.0}
    depart_pos: [148.0, 162.0]
    speed: [12.5, 14.0]
    p_ignore_right_of_way: 1.0
    aggressive: true
  - name: main_flow
    count: 5
    routes:
      - {edges: [W2C, C2E], probability: 0.8}
      - {edges: [W2C, C2S], probability: 0.2}
    depart_pos: [110.0, 125.0]
    spacing: [15.0, 25.0]
    speed: [8.0, 11.0]
  - name: main_late
    count: 2
    routes:
      - {edges: [W2C, C2E], probability: 0.8}
      - {edges: [W2C, C2S], probability: 0.2}
    depart_time: [5.0, 7.0]
    depart_pos: [60.0, 90.0]
    spacing: [18.0, 30.0]
    speed: [8.0, 11.0]
  - name: opposite
    count: 4
    routes:
      - {edges: [E2C, C2W], probability: 0.8}
      - {edges: [E2C, C2S], probability: 0.2}
    depart_pos: [80.0, 100.0]
    spacing: [15.0, 20.0]
    speed: [8.0, 11.0]
