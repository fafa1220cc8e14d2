"""quadplan: flatness-based minimal-time trajectory planning for a quadrotor.

The planner of Chamseddine, Zhang, Rabbath, Join and Theilliol, "Flatness-Based Trajectory
Planning/Replanning for a Quadrotor UAV" (IEEE TAES 48(4), 2012), in Rust, with numpy in and
out::

    import quadplan
    plan = quadplan.plan({"goal": {"x": [20], "y": [30], "z": [4]}})
    plan.tf                       # 6.9622 s, the minimal time
    s = plan.sample(numpy.linspace(0, plan.tf, 100))
    s["x"], s["thrust2"]          # numpy arrays

Missions are dicts in the mission-file schema (the JSON form of the TOML files of
``quadplan plan``), or :class:`Mission` objects. :func:`plan_many` plans a batch on every
core; :mod:`quadplan.testing` makes random missions.
"""

from ._quadplan import (
    COLUMNS,
    Error,
    InputError,
    Mission,
    NoPlanError,
    Plan,
    __version__,
    evaluate,
    load_mission,
    plan,
    plan_many,
)

__all__ = [
    "COLUMNS",
    "Error",
    "InputError",
    "Mission",
    "NoPlanError",
    "Plan",
    "__version__",
    "evaluate",
    "load_mission",
    "plan",
    "plan_many",
]
