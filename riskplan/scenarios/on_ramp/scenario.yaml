# Multi-lane on-ramp merge: the ramp becomes the acceleration lane (lane 0) of a two-lane main road and ends 135 m
# after the merge point; the ego must change lanes into a gap of a main-road platoon (the reference moves over
# within 30 m around the acceleration lane's middle). Traffic ignores right of way; half ignores its leader.
description: ego from the on-ramp changes from the ending acceleration lane into a gap of a main-road platoon
net: on_ramp.net.xml
ego:
  lane: R2B_0
  pos: -70.0          # front bumper 70 m before the ramp joins the main road, at 10 m/s
  speed: 10.0
  max_speed: 15.0
goal:
  lane: C2D_0
  distance: 20.0
time_limit: 30.0
behaviour:
  p_ignore_leader: 0.5
  p_ignore_right_of_way: 1.0
traffic:
  - name: right_lane   # the platoon the ego must merge into
    count: 3
    routes:
      - {edges: [A2B, B2C, C2D]}
    depart_time: [0.0, 1.0]
    depart_pos: [150.0, 200.0]   # reaches the lane change 7-11 s in, with the ego
    spacing: [22.0, 34.0]
    speed: [12.0, 15.0]
    depart_lane: "0"
  - name: left_lane
    count: 2
    routes:
      - {edges: [A2B, B2C, C2D]}
    depart_time: [0.0, 1.0]
    depart_pos: [140.0, 210.0]
    spacing: [25.0, 40.0]
    speed: [14.0, 16.5]
    depart_lane: "1"
