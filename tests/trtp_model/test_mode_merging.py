"""Near-duplicate TRTP modes are merged into the more probable one, and the kept ones ranked by summed mass."""

from __future__ import annotations

import numpy as np
import pytest

from riskplan.prediction.trtp.mode_merging import merge_near_duplicates


def _straight(y: float) -> np.ndarray:
    """12 poses 2 m apart along x at lateral offset y (yaw column 0)."""
    return np.stack([2.0 * np.arange(1, 13), np.full(12, y), np.zeros(12)], axis=1)


def test_copies_within_the_radius_join_the_more_probable_mode_and_the_sums_rank():
    # Probabilities 0.35 (y = 10), 0.25 (y = 0), 0.2 (y = 1.5: 1.5 m from y = 0 everywhere), 0.2 (y = 5). With a 2 m
    # radius the y = 1.5 copy joins y = 0 (0.45), which now ranks first; y = 5 (5 m away) stays.
    traj = np.stack([_straight(10.0), _straight(0.0), _straight(1.5), _straight(5.0)])
    kept, p = merge_near_duplicates(traj, np.array([0.35, 0.25, 0.2, 0.2]), radius=2.0)
    assert p == pytest.approx([0.45, 0.35, 0.2])
    assert kept[:, 0, 1] == pytest.approx([0.0, 10.0, 5.0])
    # The largest pointwise distance decides: a mode that leaves the kept one by 3 m at its last pose is kept.
    late = _straight(0.0)
    late[-1, 1] = 3.0
    kept, p = merge_near_duplicates(np.stack([_straight(0.0), late]), np.array([0.6, 0.4]), radius=2.0)
    assert len(kept) == 2 and p == pytest.approx([0.6, 0.4])


def test_a_copy_joins_the_nearest_kept_mode():
    # y = 0 (0.4) and y = 3 (0.35) both kept; y = 2.2 (0.25) is within 2.5 m of both, nearest y = 3 (0.8 m): 0.6.
    traj = np.stack([_straight(0.0), _straight(3.0), _straight(2.2)])
    kept, p = merge_near_duplicates(traj, np.array([0.4, 0.35, 0.25]), radius=2.5)
    assert p == pytest.approx([0.6, 0.4]) and kept[:, 0, 1] == pytest.approx([3.0, 0.0])
