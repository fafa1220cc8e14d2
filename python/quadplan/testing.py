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


def _state(r: random.Random, pos: float, moving: bool, kxy: int, kz: int) -> Dict[str, List[float]]:
    xy_scales = [pos, 2.0, 0.5, 0.4, 0.3]
    z_scales = [pos * 0.3, 0.8, 0.8]
    yaw_scales = [1.5, 0.4, 0.2]

    def sym(s: float) -> float:
        return r.uniform(-s, s)

    def flat(scales: List[float], k: int) -> List[float]:
        return [sym(scales[j]) for j in range(k + 1)] if moving else [sym(scales[0])]

    return {
        "x": flat(xy_scales, kxy),
        "y": flat(xy_scales, kxy),
        "z": flat(z_scales, kz),
        "yaw": flat(yaw_scales, kz),
    }


def random_mission(r: random.Random) -> Dict[str, Any]:
    """One random, well-formed mission dict drawn from ``r``."""
    degrees = "5/9" if r.random() < 0.5 else "3/7"
    kxy, kz = (4, 2) if degrees == "5/9" else (3, 1)
    mass = r.uniform(1.0, 3.0)
    gravity = 9.8 if r.random() < 0.5 else 9.81
    hover = r.uniform(0.3, 0.6)
    m: Dict[str, Any] = {
        "degrees": degrees,
        "horizon": r.uniform(30.0, 200.0),
        "vehicle": {
            "mass": mass,
            "arm": r.uniform(0.15, 0.35),
            "inertia": [r.uniform(0.5, 3.0), r.uniform(0.5, 3.0), r.uniform(0.8, 4.0)],
            "yaw_moment": r.uniform(0.5, 1.5),
            "thrust_max": mass * gravity / (4.0 * hover),
            "gravity": gravity,
        },
        "start": _state(r, 10.0, r.random() < 0.7, kxy, kz),
        "goal": _state(r, 30.0, r.random() < 0.3, kxy, kz),
        "limits": {
            "margin": r.uniform(0.0, 0.15),
            "loss": [r.uniform(0.0, 0.2) if r.random() < 0.4 else 0.0 for _ in range(4)],
        },
    }
    u = r.random()
    if u < 0.1:
        # Model (5): rest-to-rest-ish missions keep F1'' + g > 0.
        m["model"] = "small-angle"
    elif u < 0.2:
        m["objective"] = "energy"
    elif u < 0.25:
        m["objective"] = {"weighted": r.uniform(0.0, 1.0)}
    elif u < 0.3:
        m["limits"]["pitch_max"] = r.uniform(0.3, 0.6)
        m["limits"]["roll_max"] = r.uniform(0.3, 0.6)
    return m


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


def random_missions(n: int, seed: int = 0, bad: float = 0.0) -> List[Dict[str, Any]]:
    """``n`` random mission dicts from ``seed``; about a fraction ``bad`` of them bad.

    The same ``(n, seed, bad)`` always gives the same missions. A bad mission's kind is
    one of ``BAD_KINDS``, recorded in no field (the planner has to find out).
    """
    r = random.Random(seed)
    kinds = sorted(BAD_KINDS)
    out = []
    for _ in range(n):
        m = random_mission(r)
        if r.random() < bad:
            m = _spoil(m, r.choice(kinds), r)
        out.append(m)
    return out
