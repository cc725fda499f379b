"""Ground-floor geometry against hand-worked values and the formulas its callers used before it existed."""

from __future__ import annotations

import math

import numpy as np
import pytest

from riskplan.geometry import (box_corners, box_polygon, box_reach, frame_to_world, offset_along, world_to_frame,
                               wrap_angle)


def test_wrap_angle_hand_values():
    assert wrap_angle(0.0) == 0.0
    assert wrap_angle(np.pi) == pytest.approx(-np.pi)  # [-pi, pi): +pi maps to -pi
    assert wrap_angle(3 * np.pi / 2) == pytest.approx(-np.pi / 2)
    assert wrap_angle(-3 * np.pi / 2) == pytest.approx(np.pi / 2)
    assert wrap_angle(7.0) == pytest.approx(7.0 - 2 * np.pi)
    np.testing.assert_allclose(wrap_angle(np.array([0.1, 2 * np.pi + 0.1, -2 * np.pi + 0.1])), 0.1, atol=1e-12)


def test_wrap_angle_is_the_inline_formula_bit_for_bit():
    """The frame transforms used ``(a - b + pi) % (2 pi) - pi`` inline: same bits through ``wrap_angle``."""
    rng = np.random.default_rng(0)
    a, b = rng.uniform(-20, 20, 100_000), rng.uniform(-20, 20, 100_000)
    assert np.array_equal(wrap_angle(a - b), (a - b + np.pi) % (2 * np.pi) - np.pi)
    assert np.array_equal(wrap_angle(a + b), (a + b + np.pi) % (2 * np.pi) - np.pi)


def test_frame_transform_hand_case_and_round_trip():
    origin = np.array([1.0, 2.0, np.pi / 2])  # at (1, 2) facing +y: world +y is local +x, world -x is local +y
    local = world_to_frame(np.array([[1.0, 5.0, np.pi / 2], [-1.0, 2.0, np.pi]]), origin)
    np.testing.assert_allclose(local, [[3.0, 0.0, 0.0], [0.0, 2.0, np.pi / 2]], atol=1e-12)
    rng = np.random.default_rng(1)
    points = np.column_stack([rng.uniform(-100, 100, (50, 2)), rng.uniform(-np.pi, np.pi, 50)])
    pose = np.array([12.0, -7.0, 2.5])
    back = frame_to_world(world_to_frame(points, pose), pose)
    np.testing.assert_allclose(back[:, :2], points[:, :2], atol=1e-9)
    np.testing.assert_allclose(wrap_angle(back[:, 2] - points[:, 2]), 0.0, atol=1e-12)


def test_offset_along_hand_values():
    assert offset_along(1.0, 2.0, 0.0, 3.0) == pytest.approx((4.0, 2.0))
    assert offset_along(1.0, 2.0, np.pi / 2, -3.0) == pytest.approx((1.0, -1.0))


def test_box_corners_hand_worked():
    # A 4 x 2 box at (10, 5) facing +y: front at y = 7, left (west) at x = 9.
    corners = box_corners(10.0, 5.0, np.pi / 2, 4.0, 2.0)
    np.testing.assert_allclose(corners, [[9.0, 7.0], [9.0, 3.0], [11.0, 3.0], [11.0, 7.0]], atol=1e-12)
    assert box_polygon(10.0, 5.0, np.pi / 2, 4.0, 2.0).area == pytest.approx(8.0)
    assert box_reach(4.0, 2.0) == pytest.approx(math.sqrt(5.0))


def test_box_polygons_overlap_and_touch():
    a = box_polygon(0.0, 0.0, 0.0, 4.0, 2.0)
    assert a.intersects(box_polygon(4.0, 0.0, 0.0, 4.0, 2.0))  # front touches rear: contact
    assert not a.intersects(box_polygon(4.01, 0.0, 0.0, 4.0, 2.0))
    # A 2 x 2 square turned 45 deg: its corner points back along -x, sqrt(2) = 1.414 m from its centre.
    assert a.intersects(box_polygon(3.3, 0.0, np.pi / 4, 2.0, 2.0))  # corner at x = 1.886 < 2
    assert not a.intersects(box_polygon(3.5, 0.0, np.pi / 4, 2.0, 2.0))  # corner at x = 2.086 > 2


def test_offset_along_on_arrays_is_the_stacked_formula_bit_for_bit():
    """The safety layer shifted plan poses by ``xy + d * [cos, sin]``: the same bits through ``offset_along``."""
    rng = np.random.default_rng(2)
    xy, yaw = rng.uniform(-500, 500, (30, 40, 2)), rng.uniform(-7, 7, (30, 40))
    for d in rng.uniform(-3, 5, 50):
        stacked = xy + d * np.stack([np.cos(yaw), np.sin(yaw)], axis=-1)
        assert np.stack(offset_along(xy[..., 0], xy[..., 1], yaw, d), axis=-1).tobytes() == stacked.tobytes()


def test_frame_to_world_per_row_origins_give_each_rows_own_bits():
    """Origins broadcast per leading index (the predictor maps every agent's modes back at once): each row the
    same bits as its own ``[3]`` origin, the single-origin formula written out here, and a hand-worked case."""
    rng = np.random.default_rng(2)
    points = np.column_stack([rng.uniform(-50, 50, (300, 2)), rng.uniform(-4, 4, 300)]).reshape(30, 10, 3)
    origins = np.column_stack([rng.uniform(-1e3, 1e3, (30, 2)), rng.uniform(-np.pi, np.pi, 30)])
    batched = frame_to_world(points, origins[:, None, :])
    for k, (x0, y0, yaw) in enumerate(origins):
        c, s = np.cos(yaw), np.sin(yaw)
        p = points[k]
        expected = np.stack([x0 + c * p[:, 0] - s * p[:, 1], y0 + s * p[:, 0] + c * p[:, 1],
                             (p[:, 2] + yaw + np.pi) % (2 * np.pi) - np.pi], axis=1)
        assert np.array_equal(batched[k], expected)
        assert np.array_equal(batched[k], frame_to_world(p, origins[k]))
    hand = frame_to_world(np.array([[[3.0, 0.0, 0.0]], [[0.0, 2.0, np.pi / 2]]]),
                          np.array([[[1.0, 2.0, np.pi / 2]], [[0.0, 0.0, 0.0]]]))
    np.testing.assert_allclose(hand, [[[1.0, 5.0, -np.pi / 2 * 3 + 2 * np.pi]], [[0.0, 2.0, np.pi / 2]]], atol=1e-12)
