"""Random missions, for tests, benchmarks and batch examples.

>>> from quadplan.testing import random_missions
>>> missions = random_missions(1000, seed=1, bad=0.05)   # list of dicts
>>> len(missions)
1000

The missions are dicts in the mission-file schema: both degree pairs, moving starts and
goals with derivatives up to what the degrees carry, random vehicles, margins, rotor losses
and yaw; some under the small-angle model (5), some for minimal energy (39) or the weighted
objective (40), some with pitch and roll bounds (32). With ``bad > 0`` about that fraction
is bad: malformed (unknown field, wrong type, list too long), refused as input (negative
mass, margin out of range, NaN) or without a plan (hover impossible, no feasible t_f within
a short horizon).
"""

from __future__ import annotations

import math
import random
from typing import Any, Dict, List

import numpy as np

__all__ = ["random_mission", "random_missions", "BAD_KINDS"]

#: The kinds of bad mission ``random_missions`` mixes in, and the exception each raises.
BAD_KINDS = {
    "unknown_field": "InputError",
    "wrong_type": "InputError",
    "too_many_entries": "InputError",
    "negative_mass": "InputError",
    "margin_out_of_range": "InputError",
    "nan": "InputError",
    "hover_impossible": "NoPlanError",
    "short_horizon": "NoPlanError",
}


def random_mission(r: random.Random, mix: bool = True) -> Dict[str, Any]:
    """One random, well-formed mission dict drawn from ``r`` (see ``random_missions``)."""
    return random_missions(1, seed=r.getrandbits(63), mix=mix)[0]


_XY = np.array([1.0, 2.0, 0.5, 0.4, 0.3])  # x, y derivative scales (position scale apart)
_Z = np.array([0.3, 0.8, 0.8])  # z scales (position: 0.3 of the x, y scale)
_YAW = np.array([1.5, 0.4, 0.2])


def _states(rng: np.random.Generator, n: int, pos: float, p_moving: float):
    """n random flat states as lists: positions within +-pos, derivatives for the moving."""
    moving = rng.random(n) < p_moving
    xy_scale = _XY.copy()
    xy_scale[0] = pos
    z_scale = _Z.copy()
    z_scale[0] = 0.3 * pos
    x = rng.uniform(-1.0, 1.0, (n, 5)) * xy_scale
    y = rng.uniform(-1.0, 1.0, (n, 5)) * xy_scale
    z = rng.uniform(-1.0, 1.0, (n, 3)) * z_scale
    yaw = rng.uniform(-1.0, 1.0, (n, 3)) * _YAW
    return moving.tolist(), x.tolist(), y.tolist(), z.tolist(), yaw.tolist()


def _spoil(m: Dict[str, Any], kind: str, r: random.Random) -> Dict[str, Any]:
    if kind == "unknown_field":
        m["vehicle"]["mas"] = 2.0
    elif kind == "wrong_type":
        m["goal"]["x"] = "twenty"
    elif kind == "too_many_entries":
        m["goal"]["z"] = [1.0, 0.0, 0.0, 0.0]
    elif kind == "negative_mass":
        m["vehicle"]["mass"] = -r.uniform(0.1, 2.0)
    elif kind == "margin_out_of_range":
        m["limits"]["margin"] = r.uniform(0.5, 2.0)
    elif kind == "nan":
        m["start"]["x"][0] = math.nan
    elif kind == "hover_impossible":
        m["limits"]["margin"] = 0.1
        m["limits"]["loss"][r.randrange(4)] = 0.9
    elif kind == "short_horizon":
        m["horizon"] = 0.01
        m["goal"]["x"] = [100.0]
        m.pop("model", None)
        m.pop("objective", None)
    return m


def random_missions(n: int, seed: int = 0, bad: float = 0.0, mix: bool = True) -> List[Dict[str, Any]]:
    """``n`` random mission dicts from ``seed``; about a fraction ``bad`` of them bad.

    Both degree pairs; moving starts (70 %) and goals (30 %) with derivatives up to what the
    degrees carry; random vehicles (hover thrust 0.3 to 0.6 of T_max), margins, losses, yaw
    and horizons (30 to 200 s). With ``mix`` (default) 10 % are under the small-angle model
    (5), 15 % minimal energy or weighted, 5 % with pitch and roll bounds; ``mix=False``: all
    hover model (6) at minimal time. The same arguments always give the same missions. A bad
    mission's kind is one of ``BAD_KINDS``, recorded in no field (the planner has to find
    out). Vectorised with numpy: about 3 us a mission.
    """
    rng = np.random.default_rng(seed)
    deg59 = (rng.random(n) < 0.5).tolist()
    mass = rng.uniform(1.0, 3.0, n)
    gravity = np.where(rng.random(n) < 0.5, 9.8, 9.81)
    hover = rng.uniform(0.3, 0.6, n)
    thrust_max = (mass * gravity / (4.0 * hover)).tolist()
    mass, gravity = mass.tolist(), gravity.tolist()
    arm = rng.uniform(0.15, 0.35, n).tolist()
    inertia = rng.uniform([0.5, 0.5, 0.8], [3.0, 3.0, 4.0], (n, 3)).tolist()
    yaw_moment = rng.uniform(0.5, 1.5, n).tolist()
    horizon = rng.uniform(30.0, 200.0, n).tolist()
    start = _states(rng, n, 10.0, 0.7)
    goal = _states(rng, n, 30.0, 0.3)
    margin = rng.uniform(0.0, 0.15, n).tolist()
    loss = np.where(rng.random((n, 4)) < 0.4, rng.uniform(0.0, 0.2, (n, 4)), 0.0).tolist()
    kind = (rng.random(n) if mix else np.ones(n)).tolist()
    extra = rng.uniform(0.0, 1.0, (n, 2)).tolist()
    spoil = (rng.random(n) < bad).tolist()
    kinds = sorted(BAD_KINDS)
    spoil_kind = rng.integers(0, len(kinds), n).tolist()
    r = random.Random(seed)

    def state(s, i, kxy, kz):
        moving, x, y, z, yaw = s
        if moving[i]:
            return {"x": x[i][: kxy + 1], "y": y[i][: kxy + 1], "z": z[i][: kz + 1], "yaw": yaw[i][: kz + 1]}
        return {"x": x[i][:1], "y": y[i][:1], "z": z[i][:1], "yaw": yaw[i][:1]}

    out = []
    for i in range(n):
        kxy, kz = (4, 2) if deg59[i] else (3, 1)
        m: Dict[str, Any] = {
            "degrees": "5/9" if deg59[i] else "3/7",
            "horizon": horizon[i],
            "vehicle": {
                "mass": mass[i],
                "arm": arm[i],
                "inertia": inertia[i],
                "yaw_moment": yaw_moment[i],
                "thrust_max": thrust_max[i],
                "gravity": gravity[i],
            },
            "start": state(start, i, kxy, kz),
            "goal": state(goal, i, kxy, kz),
            "limits": {"margin": margin[i], "loss": loss[i]},
        }
        u = kind[i]
        if u < 0.1:
            m["model"] = "small-angle"
        elif u < 0.2:
            m["objective"] = "energy"
        elif u < 0.25:
            m["objective"] = {"weighted": extra[i][0]}
        elif u < 0.3:
            m["limits"]["pitch_max"] = 0.3 + 0.3 * extra[i][0]
            m["limits"]["roll_max"] = 0.3 + 0.3 * extra[i][1]
        if spoil[i]:
            m = _spoil(m, kinds[spoil_kind[i]], r)
        out.append(m)
    return out
