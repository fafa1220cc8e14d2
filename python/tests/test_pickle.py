"""Mission and Plan pickle (exact round trips) and cross process boundaries."""

import multiprocessing
import pickle

import numpy as np
import pytest

import quadplan
from conftest import table_i
from quadplan.testing import random_missions


def test_mission_round_trips():
    for m in random_missions(200, seed=5):
        mission = quadplan.Mission(m)
        for protocol in range(2, pickle.HIGHEST_PROTOCOL + 1):
            assert pickle.loads(pickle.dumps(mission, protocol)) == mission
        assert quadplan.Mission.from_dict(mission.to_dict()) == mission
        assert quadplan.Mission.from_toml(mission.to_toml()) == mission
        assert quadplan.Mission.from_json(mission.to_json()) == mission


def test_plan_round_trips():
    results = quadplan.plan_many(random_missions(300, seed=6, bad=0.1))
    plans = [r for r in results if isinstance(r, quadplan.Plan)]
    assert len(plans) > 200
    t = np.linspace(0.0, 1.0, 11)
    for p in plans:
        q = pickle.loads(pickle.dumps(p))
        assert q == p
        assert q.to_dict() == p.to_dict()
        assert q.mission == p.mission
        np.testing.assert_array_equal(q.sample(t * p.tf)["thrust3"], p.sample(t * p.tf)["thrust3"])
    # Errors in a batch pickle too.
    errors = [r for r in results if isinstance(r, quadplan.Error)]
    assert errors
    for e in errors:
        f = pickle.loads(pickle.dumps(e))
        assert type(f) is type(e) and str(f) == str(e) and f.reason == e.reason


def test_corrupt_plan_state_is_refused():
    p = quadplan.plan(table_i())
    restore, (mission, state) = p.__reduce__()
    with pytest.raises(ValueError):
        restore(mission, state[:-1])


def _plan_tf(m):
    return quadplan.plan(m).tf


def _plan(m):
    return quadplan.plan(m)


def test_multiprocessing_pool():
    missions = [quadplan.Mission(table_i(d, margin=r)) for d in ("3/7", "5/9") for r in (0.1, 0.15, 0.2)]
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(2) as pool:
        tfs = pool.map(_plan_tf, missions)
        plans = pool.map(_plan, missions)
    assert tfs == [quadplan.plan(m).tf for m in missions]
    assert plans == [quadplan.plan(m) for m in missions]
    assert tfs[0] == pytest.approx(7.5253, abs=5e-5) and tfs[3] == pytest.approx(6.9622, abs=5e-5)
