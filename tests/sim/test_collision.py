"""Oriented-box collision check on hand-made boxes, against hand-worked separating-axis numbers."""

from __future__ import annotations

import numpy as np
import pytest

from riskplan.sim.collision import VehicleBox, boxes_collide, find_collision


def box(x: float, y: float, yaw: float = 0.0, length: float = 4.0, width: float = 2.0, v: float = 0.0, id: str = "b"):
    return VehicleBox(id, x, y, yaw, v, length, width)


def test_corners_of_a_box_turned_to_north():
    # A 4 x 2 box facing north (+y): front-left corner is at (-1, +2) from its centre.
    corners = box(10.0, 5.0, yaw=np.pi / 2).corners()
    np.testing.assert_allclose(corners, [[9, 7], [9, 3], [11, 3], [11, 7]], atol=1e-12)


def test_touching_boxes_collide_and_a_small_gap_does_not():
    a = box(0.0, 0.0)
    assert boxes_collide(a, box(4.0, 0.0))  # rear edge of one on the front edge of the other
    assert not boxes_collide(a, box(4.01, 0.0))
    assert boxes_collide(a, box(0.0, 2.0))  # side by side, sharing a long edge
    assert not boxes_collide(a, box(0.0, 2.01))


@pytest.mark.parametrize("d, expected", [(2.8, True), (3.0, False), (4.0, False)])
def test_box_rotated_45_degrees_separated_by_the_diagonal_axis(d, expected):
    # B (4 x 2, yaw 45 deg) at (d, d). On the axis n = (1, 1)/sqrt2, A's half-extent is (2 + 1)/sqrt2 = 2.121 and
    # B's is its half length 2, the centre distance sqrt2 * d: separated iff sqrt2 * d > 4.121, i.e. d > 2.914.
    # Their axis-aligned bounding boxes overlap for every d here (A: |x| <= 2, B: |x - d| <= 2.121).
    a, b = box(0.0, 0.0), box(d, d, yaw=np.pi / 4)
    assert boxes_collide(a, b) is expected
    assert boxes_collide(b, a) is expected


def test_contained_box_collides_and_the_overlap_centre_is_its_centre():
    big, small = box(0.0, 0.0, length=10.0, width=6.0, id="ego"), box(1.0, -0.5, yaw=0.3, length=2.0, width=1.0, v=3.0)
    hit = find_collision(big, [small])
    assert hit is not None and hit.other_id == "b"
    assert (hit.x, hit.y) == pytest.approx((1.0, -0.5), abs=1e-9)


def test_find_collision_picks_the_largest_overlap_and_reports_who_moved():
    ego = box(0.0, 0.0, v=0.0, id="ego")
    grazing = box(3.9, 0.0, v=5.0, id="grazing")  # overlaps 0.1 m x 2 m
    deep = box(0.0, 1.0, v=0.05, id="deep")  # overlaps 4 m x 1 m
    far = box(30.0, 0.0, v=9.0, id="far")
    hit = find_collision(ego, [grazing, far, deep])
    assert hit.other_id == "deep"
    assert (hit.x, hit.y) == pytest.approx((0.0, 0.5))
    assert not hit.ego_moving and not hit.other_moving  # 0.05 m/s is standing
    hit = find_collision(ego, [grazing, far])
    assert hit.other_id == "grazing" and hit.other_moving and hit.other_speed == 5.0
    assert find_collision(ego, [far]) is None
    assert find_collision(ego, []) is None


def test_box_gap_is_shapely_distance_on_random_boxes_and_a_hand_case():
    import shapely

    from riskplan.sim.collision import box_gap

    # Hand case: two 4 x 2 boxes side by side along x, centres 7 m apart -> 3 m between the facing edges.
    assert box_gap(box(0.0, 0.0).corners(), box(7.0, 0.0).corners()) == pytest.approx(3.0, abs=1e-12)
    # Corner to corner: the second box shifted 3 m up as well -> the gap is the (3, 1) diagonal.
    assert box_gap(box(0.0, 0.0).corners(), box(7.0, 3.0).corners()) == pytest.approx(np.hypot(3.0, 1.0), abs=1e-12)
    rng = np.random.default_rng(3)
    overlapping = 0
    for _ in range(2000):
        a, b = (box(*rng.normal(size=2) * 5, rng.uniform(-4, 4), rng.uniform(3, 6), rng.uniform(1.5, 2.2))
                for _ in range(2))
        expected = shapely.Polygon(a.corners()).distance(shapely.Polygon(b.corners()))
        overlapping += expected == 0.0
        assert box_gap(a.corners(), b.corners()) == pytest.approx(expected, abs=1e-9)
    assert overlapping > 100  # the overlap branch was exercised
