"""Plan.sample: vectorised equals scalar, the columns of --samples, the plan's constraints."""

import numpy as np
import pytest

import quadplan
from conftest import table_i
from quadplan.testing import random_missions

EXPECTED = (
    ["t", "x", "x1", "x2", "x3", "x4", "y", "y1", "y2", "y3", "y4", "z", "z1", "z2", "z3", "z4"]
    + ["yaw", "yaw1", "yaw2", "thrust1", "thrust2", "thrust3", "thrust4", "pitch", "roll"]
)


def test_columns_are_the_samples_csv_header():
    assert quadplan.COLUMNS == EXPECTED
    s = quadplan.plan(table_i()).sample(np.array([0.0, 1.0]))
    assert list(s) == EXPECTED


def plans():
    ok = [r for r in quadplan.plan_many(random_missions(60, seed=7)) if isinstance(r, quadplan.Plan)]
    assert len(ok) > 40
    return [quadplan.plan(table_i()), quadplan.plan(table_i("3/7"))] + ok


@pytest.mark.parametrize("plan", plans(), ids=lambda p: f"tf={p.tf:.3f}")
def test_vectorised_equals_scalar(plan):
    t = np.linspace(0.0, plan.tf, 37)
    s = plan.sample(t)
    for i, ti in enumerate(t):
        one = plan.sample(float(ti))
        for name in EXPECTED:
            assert isinstance(one[name], np.floating)
            assert one[name] == s[name][i], (name, ti)


def test_shapes_follow_t(table_i_plan):
    t = np.linspace(0.0, table_i_plan.tf, 12).reshape(3, 4)
    s = table_i_plan.sample(t)
    assert all(v.shape == (3, 4) and v.dtype == np.float64 for v in s.values())
    flat = table_i_plan.sample(t.ravel())
    for name in EXPECTED:
        np.testing.assert_array_equal(s[name].ravel(), flat[name])
    # Lists, non-contiguous views and integer arrays are accepted.
    p = table_i_plan
    two = p.sample(np.array([0.0, 1.0]))["x"]
    np.testing.assert_array_equal(p.sample([0.0, 1.0])["x"], two)
    np.testing.assert_array_equal(p.sample(np.array([0, 1]))["x"], two)
    np.testing.assert_array_equal(p.sample(t[:, ::2])["x"], s["x"][:, ::2])
    assert p.sample(np.array([]))["x"].shape == (0,)


def test_ends_meet_the_boundary_states(table_i_plan):
    s = table_i_plan.sample(np.array([0.0, table_i_plan.tf]))
    for name, (a, b) in {"x": (0, 20), "y": (0, 30), "z": (0, 4), "yaw": (0, 0)}.items():
        assert s[name] == pytest.approx([a, b], abs=1e-9)
        assert s[name + "1"] == pytest.approx([0, 0], abs=1e-9)
    assert s["t"].tolist() == [0.0, table_i_plan.tf]


def test_thrusts_within_the_exact_extrema(table_i_plan):
    p = table_i_plan
    s = p.sample(np.linspace(0.0, p.tf, 20001))
    thrusts = np.stack([s[f"thrust{i}"] for i in range(1, 5)])
    assert np.all(thrusts.min(axis=1) >= p.thrust_min - 1e-12)
    assert np.all(thrusts.max(axis=1) <= p.thrust_max + 1e-12)
    # The dense sampling comes close to the exact extrema ...
    np.testing.assert_allclose(thrusts.max(axis=1), p.thrust_max, atol=1e-6)
    # ... which are within the bounds (47).
    assert np.all(p.thrust_max <= p.thrust_upper + 1e-12)
    assert np.all(p.thrust_min >= p.thrust_lower - 1e-12)
    # At the extrema's times the samples are the extrema.
    at = p.sample(p.t_thrust_max)
    np.testing.assert_allclose([at[f"thrust{i + 1}"][i] for i in range(4)], p.thrust_max, atol=1e-12)


def test_derivative_columns_are_derivatives(table_i_plan):
    p = table_i_plan
    t = np.linspace(0.5, p.tf - 0.5, 50)
    h = 1e-5
    a, b, s = p.sample(t - h), p.sample(t + h), p.sample(t)
    for out, orders in (("x", 4), ("y", 4), ("z", 4), ("yaw", 2)):
        names = [out] + [f"{out}{k}" for k in range(1, orders + 1)]
        for lo, hi in zip(names, names[1:]):
            np.testing.assert_allclose((b[lo] - a[lo]) / (2 * h), s[hi], rtol=1e-5, atol=1e-6)


def test_times_outside_are_clamped_and_nan_refused(table_i_plan):
    p = table_i_plan
    s = p.sample(np.array([-1.0, p.tf + 5.0]))
    assert s["t"].tolist() == [-1.0, p.tf + 5.0]
    assert s["x"] == pytest.approx([0.0, 20.0], abs=1e-9)
    with pytest.raises(quadplan.InputError) as e:
        p.sample(np.array([0.0, np.nan]))
    assert e.value.field == "t"
