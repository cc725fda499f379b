# Dense variant of left_turn (the two paper scenarios alone are too easy to overfit): the same junction
# and ego, 7 vehicles instead of 3, oncoming traffic up to 14 m/s and a second wave that arrives while the ego waits.
description: ego from the south turns left (west) across a platoon of fast oncoming cars and two cars from each side
net: ../left_turn/left_turn.net.xml
ego:
  lane: S2C_0
  pos: -20.0
  speed: 6.0
  max_speed: 10.0
goal:
  lane: C2W_0
  distance: 8.0
time_limit: 30.0
behaviour:
  p_ignore_leader: 0.5
  p_ignore_right_of_way: 1.0
traffic:
  - name: oncoming     # from the north, fast, two close together
    count: 2
    routes:
      - {edges: [N2C, C2S], probability: 0.6}
      - {edges: [N2C, C2E], probability: 0.2}
      - {edges: [N2C, C2W], probability: 0.2}
    depart_time: [0.0, 0.5]
    depart_pos: [40.0, 52.0]
    spacing: [20.0, 30.0]
    speed: [10.5, 14.0]
  - name: oncoming_late  # a second wave from the north while the ego waits
    routes:
      - {edges: [N2C, C2S], probability: 0.7}
      - {edges: [N2C, C2W], probability: 0.3}
    depart_time: [2.5, 4.0]
    depart_pos: [0.0, 20.0]
    speed: [11.0, 14.0]
  - name: from_east
    count: 2
    routes:
      - {edges: [E2C, C2W], probability: 0.5}
      - {edges: [E2C, C2S], probability: 0.25}
      - {edges: [E2C, C2N], probability: 0.25}
    depart_time: [0.0, 1.0]
    depart_pos: [27.0, 42.0]
    spacing: [18.0, 25.0]
    speed: [7.0, 10.0]
  - name: from_west
    count: 2
    routes:
      - {edges: [W2C, C2E], probability: 0.5}
      - {edges: [W2C, C2N], probability: 0.25}
      - {edges: [W2C, C2S], probability: 0.25}
    depart_time: [0.0, 1.0]
    depart_pos: [25.0, 37.0]
    spacing: [15.0, 22.0]
    speed: [7.0, 10.0]
