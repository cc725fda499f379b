"""At-fault attribution of collisions (nuPlan's rules) on hand-made contacts, and right of way from a SUMO net."""

import math

from riskplan.sim.collision import VehicleBox
from riskplan.sim.fault import RightOfWay, classify_collision
from riskplan.sim.scenario import load_scenario


def box(x, y, yaw, v, vid="o"):
    return VehicleBox(vid, x, y, yaw, v, 4.5, 1.8)


def test_rules_on_hand_made_contacts():
    ego = box(0.0, 0.0, 0.0, 5.0, "ego")
    # Ego standing: never at fault, whatever hit it.
    assert classify_collision(box(0.0, 0.0, 0.0, 0.0, "ego"), box(4.0, 0.0, math.pi, 5.0), True, True).kind == "ego_stopped"
    # A standing vehicle hit by the moving ego: at fault.
    verdict = classify_collision(ego, box(4.4, 0.0, 0.0, 0.0), False, False)
    assert verdict.kind == "other_stopped" and verdict.at_fault
    # The ego's front bumper into a moving car ahead: at fault.
    verdict = classify_collision(ego, box(4.4, 0.5, 0.0, 3.0), False, False)
    assert verdict.kind == "front" and verdict.at_fault
    # Hit from behind by a follower: not at fault.
    verdict = classify_collision(ego, box(-4.4, 0.3, 0.0, 8.0), False, False)
    assert verdict.kind == "rear" and not verdict.at_fault
    # A side hit (the other's nose into the ego's flank): at fault only inside a junction ahead of a priority car.
    flank = box(0.5, -2.5, math.pi / 2, 6.0)
    assert classify_collision(ego, flank, True, True) == classify_collision(ego, flank, True, True)
    assert classify_collision(ego, flank, True, True).kind == "lateral"
    assert classify_collision(ego, flank, True, True).at_fault
    assert not classify_collision(ego, flank, True, False).at_fault
    assert not classify_collision(ego, flank, False, True).at_fault


def test_right_of_way_of_the_left_turn_net():
    # North-south is the priority road: the oncoming car going straight (N2C -> C2S) has right of way over the ego
    # turning left from the south (S2C -> C2W); the ego has it over a car from the east going west.
    rules = RightOfWay(load_scenario("left_turn").net_path)
    ego = ("S2C", "C2W")
    assert rules.has_priority(("N2C", "C2S"), ego) and not rules.has_priority(ego, ("N2C", "C2S"))
    assert rules.has_priority(ego, ("E2C", "C2W")) and not rules.has_priority(("E2C", "C2W"), ego)
