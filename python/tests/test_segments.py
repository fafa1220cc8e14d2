"""Segments (coefficients in t - t0) and multi-leg missions through waypoints."""

import pickle

import numpy as np
import pytest

import quadplan
from conftest import REPO, table_i

WAYPOINTS = {
    "waypoints": [
        {"x": [5.0], "y": [5.0], "z": [5.0]},
        {"x": [10.0, 1.0], "y": [0.0], "z": [5.0], "duration": 9.0},
    ],
    "goal": {"x": [0.0], "y": [0.0], "z": [0.0]},
}


def evaluate_segment(seg, t):
    """Each flat output of a segment at route times t (numpy, not the library)."""
    return {k: np.polynomial.polynomial.polyval(t - seg["t0"], seg[k]) for k in ("x", "y", "z", "yaw")}


def test_one_leg_has_one_segment(table_i_plan):
    (seg,) = table_i_plan.segments
    assert seg["t0"] == 0.0 and seg["duration"] == table_i_plan.tf
    assert all(isinstance(seg[k], np.ndarray) for k in ("x", "y", "z", "yaw", "thrust_min", "thrust_max"))
    assert len(seg["x"]) == 10 and len(seg["z"]) == 6  # degrees 9 and 5
    np.testing.assert_array_equal(seg["thrust_max"], table_i_plan.thrust_max)
    assert seg["binding"] == table_i_plan.binding
    t = np.linspace(0.0, table_i_plan.tf, 101)
    s = table_i_plan.sample(t)
    for k, v in evaluate_segment(seg, t).items():
        np.testing.assert_allclose(v, s[k], rtol=1e-12, atol=1e-9)


def test_segments_are_the_json_segments(table_i_plan):
    d = table_i_plan.to_dict()["segments"]
    for a, b in zip(table_i_plan.segments, d):
        assert a["x"].tolist() == b["x"] and a["t0"] == b["t0"] and a["binding"] == b["binding"]


def test_waypoints_plan_leg_by_leg():
    m = quadplan.Mission(WAYPOINTS)
    assert m.legs == 3
    p = quadplan.plan(m)
    segs = p.segments
    assert len(segs) == 3
    assert segs[1]["duration"] == 9.0  # the fixed leg keeps its duration
    ends = np.cumsum([s["duration"] for s in segs])
    assert p.tf == pytest.approx(ends[-1], rel=1e-15)
    np.testing.assert_allclose([s["t0"] for s in segs[1:]], ends[:-1], rtol=1e-15)
    # Each leg starts where the last one ended (the waypoint), position and velocity.
    s = p.sample(ends[:-1])
    np.testing.assert_allclose(s["x"], [5.0, 10.0], atol=1e-9)
    np.testing.assert_allclose(s["x1"], [0.0, 1.0], atol=1e-9)
    # Samples follow the leg's polynomial inside each leg.
    for seg in segs:
        t = np.linspace(seg["t0"], seg["t0"] + seg["duration"], 41)[1:-1]
        got = p.sample(t)
        for k, v in evaluate_segment(seg, t).items():
            np.testing.assert_allclose(v, got[k], rtol=1e-11, atol=1e-9)
    # The bounds hold over the whole route.
    t = np.linspace(0.0, p.tf, 20001)
    s = p.sample(t)
    for i in range(4):
        assert s[f"thrust{i + 1}"].max() <= p.thrust_upper[i] + 1e-9
        assert s[f"thrust{i + 1}"].min() >= p.thrust_lower[i] - 1e-9


def test_the_example_waypoint_mission(repo):
    m = quadplan.load_mission(repo / "missions" / "v_a_waypoints.toml")
    p = quadplan.plan(m)
    assert len(p.segments) == 3 and m.legs == 3
    assert "legs=3" in repr(p)
    assert quadplan.Mission.from_dict(m.to_dict()) == m
    assert quadplan.Mission.from_toml(m.to_toml()) == m
    q = pickle.loads(pickle.dumps(p))
    assert q == p and q.to_dict() == p.to_dict()


def test_leg_failures_name_the_leg():
    bad = {**WAYPOINTS, "waypoints": [dict(WAYPOINTS["waypoints"][0]), dict(WAYPOINTS["waypoints"][1])]}
    bad["waypoints"][1]["duration"] = 1.0  # far too short for 5 m with a stop
    with pytest.raises(quadplan.NoPlanError) as e:
        quadplan.plan(bad)
    assert (e.value.reason, e.value.leg, e.value.field) == ("fixed_leg_violated", 2, "waypoints[1].duration")
    assert str(e.value).startswith("leg 2 (waypoint 1 -> waypoint 2): duration = 1 s violates")

    bad["waypoints"][1]["duration"] = None
    bad["waypoints"][1]["z"] = [5.0, 0.0, -30.0]  # thrust below its bound at the waypoint
    with pytest.raises(quadplan.NoPlanError) as e:
        quadplan.plan(bad)
    assert e.value.leg == 2 and e.value.reason == "boundary_violation"

    with pytest.raises(quadplan.InputError) as e:
        quadplan.plan({**WAYPOINTS, "start": {"duration": 2.0}})
    assert (e.value.field, e.value.reason) == ("start.duration", "not_allowed")


def test_evaluate_is_one_leg():
    with pytest.raises(quadplan.InputError) as e:
        quadplan.evaluate(WAYPOINTS, 5.0)
    assert e.value.field == "waypoints"
    p = quadplan.evaluate(table_i(), 5.0)  # violates the bounds: returned as it is
    assert p.tf == 5.0 and p.thrust_max.max() > 0.9


def test_plan_many_with_waypoints():
    missions = [WAYPOINTS, table_i(), {"goal": {}}]
    r = quadplan.plan_many(missions)
    assert r[0] == quadplan.plan(WAYPOINTS) and r[1] == quadplan.plan(table_i())
    assert isinstance(r[2], quadplan.NoPlanError)
