"""Reference path: arc-length parameterisation, errors, and CasADi interpolants matching numpy."""

import casadi as ca
import numpy as np
import pytest

from riskplan.maps.reference_path import ReferencePath


def test_circle_arc_length_and_heading():
    r = 20.0
    ang = np.linspace(0, np.pi / 2, 60)
    pts = np.stack([r * np.sin(ang), r - r * np.cos(ang)], axis=1)  # quarter circle starting along +x, turning left
    ref = ReferencePath.from_polyline(pts, extension=10.0)
    assert ref.length == pytest.approx(r * np.pi / 2, rel=0.01)
    X, Y, phi = ref.evaluate(ref.length / 2)
    assert np.hypot(X, Y - r) == pytest.approx(r, abs=0.1)  # still on the circle
    assert phi == pytest.approx(np.pi / 4, abs=0.03)
    # Past the end the table continues straight along the final heading.
    X2, Y2, phi2 = ref.evaluate(ref.length + 5.0)
    assert phi2 == pytest.approx(np.pi / 2, abs=0.05) and X2 == pytest.approx(r, abs=0.15)


def test_errors_sign_convention():
    ref = ReferencePath.from_polyline(np.array([[0.0, 0.0], [100.0, 0.0]]))
    # A point 1 m left of the path and 2 m behind the reference point theta=10.
    ec, el = ref.errors(8.0, 1.0, 10.0)
    assert ec == pytest.approx(1.0, abs=1e-6)  # e_c = sin(phi) dX - cos(phi) dY = -(0 - 1)
    assert el == pytest.approx(2.0, abs=1e-6)  # e_l = cos(phi) dX + sin(phi) dY = 10 - 8
    assert ref.project(8.0, 1.0) == pytest.approx(8.0, abs=0.5)


def test_casadi_interpolants_match_numpy():
    ang = np.linspace(0, np.pi, 80)
    ref = ReferencePath.from_polyline(np.stack([30 * np.cos(ang), 30 * np.sin(ang)], axis=1))
    fx, fy, fphi = ref.casadi_interpolants
    th = ca.SX.sym("th")
    f = ca.Function("f", [th], [ca.vertcat(fx(th), fy(th), fphi(th))])
    for t in np.linspace(1.0, ref.length - 1.0, 7):
        assert np.allclose(np.array(f(t)).ravel(), ref.evaluate(t), atol=0.02)


def test_project_is_the_nearest_table_point_within_the_window():
    t = np.linspace(0.0, 2 * np.pi, 80)
    ref = ReferencePath.from_polyline(np.stack([30 * np.cos(t), 20 * np.sin(2 * t)], axis=1))  # crosses itself
    rng = np.random.default_rng(0)
    for x, y, guess in zip(rng.uniform(-40, 40, 200), rng.uniform(-30, 30, 200), rng.uniform(-30, 250, 200)):
        d2 = np.sum((ref.xy - [x, y]) ** 2, axis=1)
        assert ref.project(x, y) == ref.theta[np.argmin(d2)]
        near = np.abs(ref.theta - guess) <= 20.0
        expected = ref.theta[np.flatnonzero(near)[np.argmin(d2[near])]] if near.any() else ref.theta[np.argmin(d2)]
        assert ref.project(x, y, theta_guess=guess) == expected


def test_polyline_projection_is_shapely_s_bit_for_bit():
    from shapely.geometry import LineString, Point

    from riskplan.maps.reference_path import project_on_polyline

    rng = np.random.default_rng(5)
    for trial in range(3000):
        xy = np.cumsum(rng.normal(size=(int(rng.integers(2, 7)), 2)) * rng.choice([0.01, 0.5, 3.0]), axis=0)
        if trial % 50 == 0:
            xy[1] = xy[0]  # a degenerate segment
        x, y = xy[rng.integers(len(xy))] + rng.normal(size=2) * rng.choice([0.0, 0.1, 2.0])
        expected = LineString(xy).project(Point(x, y))
        assert project_on_polyline(xy[:, 0].copy(), xy[:, 1].copy(), float(x), float(y)) == expected
