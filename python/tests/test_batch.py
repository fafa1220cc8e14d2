"""plan_many: the same answers as plan, one by one, in input order, bad missions mixed in."""

import pytest

import quadplan
from quadplan.testing import random_missions


def same(a, b):
    """The same Plan, or the same error (class, message, attributes)."""
    if isinstance(a, quadplan.Plan):
        return a == b
    return (
        type(a) is type(b)
        and str(a) == str(b)
        and (a.field, a.index, a.reason) == (b.field, b.index, b.reason)
    )


def one_by_one(missions):
    out = []
    for m in missions:
        try:
            out.append(quadplan.plan(m))
        except quadplan.Error as e:
            out.append(e)
    return out


@pytest.fixture(scope="module")
def missions():
    return random_missions(1000, seed=2026, bad=0.1)


def test_plan_many_equals_plan_in_order(missions):
    expected = one_by_one(missions)
    got = quadplan.plan_many(missions)
    assert len(got) == len(missions)
    assert all(same(a, b) for a, b in zip(got, expected))
    # The batch mixes plans and both error classes.
    kinds = {type(r) for r in got}
    assert kinds == {quadplan.Plan, quadplan.InputError, quadplan.NoPlanError}
    assert sum(isinstance(r, quadplan.Error) for r in got) > 50
    # Each plan answers its own mission: order kept.
    for m, r in zip(missions, got):
        if isinstance(r, quadplan.Plan):
            assert r.mission == quadplan.Mission(m)


@pytest.mark.parametrize("threads", [1, 2, 3, 8])
def test_thread_counts_agree(missions, threads):
    base = quadplan.plan_many(missions[:300], threads=1)
    got = quadplan.plan_many(missions[:300], threads=threads)
    assert all(same(a, b) for a, b in zip(got, base))


def test_any_iterable_and_mission_objects(missions):
    objects = [quadplan.Mission(m) for m in missions[:200] if _well_formed(m)]
    a = quadplan.plan_many(objects)
    b = quadplan.plan_many(m.to_dict() for m in objects)
    assert all(same(x, y) for x, y in zip(a, b))
    assert len(a) == len(b) == len(objects)


def _well_formed(m):
    try:
        quadplan.Mission(m)
        return True
    except quadplan.InputError:
        return False


def test_empty_and_bad_arguments():
    assert quadplan.plan_many([]) == []
    with pytest.raises(ValueError):
        quadplan.plan_many([], threads=0)
    with pytest.raises(TypeError):
        quadplan.plan_many(5)
    # Items that are not missions are errors in their place.
    r = quadplan.plan_many([None, {"goal": {"x": [1.0]}}])
    assert isinstance(r[0], quadplan.InputError) and isinstance(r[1], quadplan.Plan)


def test_gil_is_released():
    """Another Python thread runs while plan_many plans (it would not, were the GIL held)."""
    import threading

    inside = threading.Event()
    stop = threading.Event()
    ticks = []

    def tick():
        while not stop.is_set():
            if inside.is_set():
                ticks.append(1)
            stop.wait(0.0005)

    missions = [quadplan.Mission(m) for m in random_missions(5000, seed=3)] * 8
    t = threading.Thread(target=tick)
    t.start()
    try:
        inside.set()
        quadplan.plan_many(missions, threads=1)
        inside.clear()
    finally:
        stop.set()
        t.join()
    # Planning 40 000 missions takes some 0.1 s: hundreds of ticks without the GIL, at most
    # one or two with it.
    assert len(ticks) > 5


def test_an_iterable_that_raises_stops_the_call():
    def missions():
        yield {"goal": {"x": [1.0]}}
        raise KeyError("broken source")

    with pytest.raises(KeyError):
        quadplan.plan_many(missions())
