# Default SUMO traffic dataset for TRTP: `riskplan data build --source sumo --config configs/data_sumo.yaml
#   --out runs/data/sumo --seed 0`. Splits are by network: val/test networks are never trained on.
# CARLA towns are read from data/maps/carla (in the repository, CC-BY, see its README; paths are relative to the
# working directory: run from the repository root).
samples:
  stride: 2.0            # one window per target every 2 s (2 s history + 6 s future at 2 Hz)
  min_future_steps: 12   # full 6 s futures only (vehicles that leave the network mid-window are not targets)
traffic:
  step_length: 0.1
  warmup_s: 100
  slice_s: 40
  slices: 4
  depart_rate_per_km: 0.08
  route_edges: [6, 20]
runs_per_network: 1
scenario_networks: true  # + riskplan/scenarios/*/*.net.xml (training)
networks:
  # training networks
  - {name: grid3-prio, kind: grid, size: 3, length: 100, lanes: 1, junction_type: priority}
  - {name: grid4-tls, kind: grid, size: 4, length: 120, lanes: 2, junction_type: traffic_light}
  - {name: grid4-rbl, kind: grid, size: 4, length: 80, lanes: 1, junction_type: right_before_left, speed: 11.1}
  - {name: spider5-prio, kind: spider, size: 5, circles: 3, length: 70, lanes: 1, junction_type: priority}
  - {name: spider6-tls, kind: spider, size: 6, circles: 2, length: 100, lanes: 2, junction_type: traffic_light}
  - {name: rand-a, kind: rand, size: 40, length: 150, net_seed: 1, junction_type: priority}
  - {name: rand-b, kind: rand, size: 60, length: 120, net_seed: 2, lanes: 3, random_lanes: true, junction_type: traffic_light}
  - {name: rand-c, kind: rand, size: 30, length: 200, net_seed: 4, junction_type: right_before_left, speed: 16.7}
  - {name: Town01, kind: opendrive, path: data/maps/carla/Town01.xodr}
  - {name: Town04, kind: opendrive, path: data/maps/carla/Town04.xodr}
  - {name: Town06, kind: opendrive, path: data/maps/carla/Town06.xodr}
  # validation networks
  - {name: grid3-val, kind: grid, size: 3, length: 90, lanes: 2, junction_type: priority}
  - {name: rand-val, kind: rand, size: 40, length: 140, net_seed: 11, junction_type: traffic_light}
  - {name: spider5-val, kind: spider, size: 5, circles: 2, length: 90, lanes: 2, junction_type: right_before_left}
  # test networks
  - {name: grid5-test, kind: grid, size: 5, length: 110, lanes: 1, junction_type: traffic_light}
  - {name: spider4-test, kind: spider, size: 4, circles: 3, length: 90, lanes: 1, junction_type: right_before_left}
  - {name: rand-test, kind: rand, size: 50, length: 160, net_seed: 21, lanes: 2, random_lanes: true, junction_type: priority}
  - {name: Town02, kind: opendrive, path: data/maps/carla/Town02.xodr}
val_networks: [grid3-val, rand-val, spider5-val]
test_networks: [grid5-test, spider4-test, rand-test, Town02]
