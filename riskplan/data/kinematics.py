"""One causal estimator of an agent's speed, acceleration and yaw rate, used by every data source and the closed loop.

The predictor's state rows are (x, y, yaw, v, a, yaw_rate). Positions, headings and (where a source measures it)
speed are observed; acceleration and yaw rate are estimated here, from past samples only, the same way at every
sampling rate: a backward difference over the last ``RATE_WINDOW_S`` seconds,

    a(t) = (v(t) - v(t - w)) / w,      yaw_rate(t) = wrap(yaw(t) - yaw(t - w)) / w,      w = RATE_WINDOW_S,

with ``t - w`` the latest sample at least ``w`` before ``t`` (0.5 s is a whole number of steps at nuScenes' 2 Hz,
the recordings' 10 Hz and the simulator's 20 Hz, so every source sees the same quantity; at 2 Hz it is the
nuScenes devkit's own backward difference). Early in a track, before ``w`` of past exists, the difference spans
what there is (0 at the first sample). The nuScenes devkit source, which has no measured speed, takes the devkit's
own distance over the previous annotation interval (the same window at 2 Hz). Nothing reads a later sample, so a training window's "now" row
carries exactly the information a running car has.
"""

from __future__ import annotations

import numpy as np

from riskplan.geometry import wrap_angle

RATE_WINDOW_S = 0.5
_TIME_TOL_S = 1e-6


def lookback_index(times: np.ndarray, window_s: float = RATE_WINDOW_S) -> np.ndarray:
    """For every sample ``i`` of increasing ``times [T]`` (s), the latest sample ``j <= i`` at least ``window_s``
    before it, or the first sample where the track is shorter than that; ``[T]`` ints."""
    j = np.searchsorted(times, times - window_s + _TIME_TOL_S, side="right") - 1
    return np.maximum(j, 0)


def backward_rate(times: np.ndarray, values: np.ndarray, window_s: float = RATE_WINDOW_S,
                  angle: bool = False) -> np.ndarray:
    """Causal rate of change ``[T]`` of ``values [T]`` over ``times [T]`` (s): ``(values[i] - values[j]) /
    (times[i] - times[j])`` with ``j = lookback_index``; angle differences wrapped to (-pi, pi]; 0 where ``j == i``."""
    times, values = np.asarray(times, dtype=float), np.asarray(values, dtype=float)
    if len(times) == 0:
        return np.zeros(0)
    j = lookback_index(times, window_s)
    diff = values - values[j]
    if angle:
        diff = wrap_angle(diff)
    span = times - times[j]
    return np.divide(diff, span, out=np.zeros(len(times)), where=span > 0)


def causal_rates(times: np.ndarray, yaw: np.ndarray, speed: np.ndarray,
                 window_s: float = RATE_WINDOW_S) -> tuple[np.ndarray, np.ndarray]:
    """``(acceleration [T] m/s^2, yaw_rate [T] rad/s)`` of one contiguous track from its past samples only."""
    return backward_rate(times, speed, window_s), backward_rate(times, yaw, window_s, angle=True)


def causal_rates_by_run(times: np.ndarray, yaw: np.ndarray, speed: np.ndarray, valid: np.ndarray,
                        window_s: float = RATE_WINDOW_S) -> tuple[np.ndarray, np.ndarray]:
    """``causal_rates`` over each contiguous run of ``valid [T]`` separately (a gap restarts the estimate); 0 on
    invalid samples."""
    accel, yaw_rate = np.zeros(len(times)), np.zeros(len(times))
    idx = np.flatnonzero(valid)
    for run in np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1) if len(idx) else []:
        accel[run], yaw_rate[run] = causal_rates(times[run], yaw[run], speed[run], window_s)
    return accel, yaw_rate
