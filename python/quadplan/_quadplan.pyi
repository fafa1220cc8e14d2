"""Type stubs of the compiled module ``quadplan._quadplan`` (re-exported by ``quadplan``)."""

import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

#: The keys of ``Plan.sample``, as the columns of ``quadplan plan --samples``: t, x, x1..x4,
#: y, y1..y4, z, z1..z4, yaw, yaw1, yaw2, thrust1..thrust4, pitch, roll.
COLUMNS: List[str]

MissionLike = Union["Mission", Mapping[str, Any]]
"""A Mission, or a dict in the mission-file schema (the JSON form of the TOML file)."""

class Error(Exception):
    """Base class of the errors of quadplan. ``str(error)`` is the message of ``quadplan plan``."""

    field: Optional[str]
    """The mission field concerned ('limits.margin', 'goal.x', ...), if any."""
    index: Optional[int]
    """The index inside ``field`` (0-based rotor, derivative order), if any."""
    reason: Optional[str]
    """A stable code for the cause: 'malformed', 'too_many_entries', 'wrong_length',
    'rotor_number', 'invalid_input', 'too_many_derivatives' (InputError); 'hover_impossible',
    'boundary_violation', 'boundary_angle_violation', 'no_feasible_time', 'no_motion',
    'collective_thrust_not_positive', 'unsupported', 'not_converged', 'fixed_leg_violated'
    (NoPlanError); 'not_allowed' (InputError: a field the mission cannot take there)."""
    value: Optional[float]
    """The offending value, if the message names one."""
    leg: Optional[int]
    """For a mission with waypoints: the leg (1-based) that failed."""

class InputError(Error, ValueError):
    """A malformed mission or a value the planner refuses as input."""

class NoPlanError(Error, RuntimeError):
    """A well-formed mission without a plan (hover impossible, no feasible t_f, ...)."""

class Mission:
    """A planning problem in the mission-file schema; immutable, compares by value, pickles."""

    @overload
    def __init__(self, mission: MissionLike, /) -> None: ...
    @overload
    def __init__(self, /, **fields: Any) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any]) -> "Mission":
        """The mission of a dict in the mission-file schema; InputError if malformed."""
    @staticmethod
    def from_toml(text: str) -> "Mission":
        """Parse the text of a TOML mission file."""
    @staticmethod
    def from_json(text: str) -> "Mission":
        """Parse one JSON mission (a line of a ``quadplan plan --jsonl`` batch)."""
    @staticmethod
    def table_i(degrees: str = "5/9") -> "Mission":
        """The paper's Table I mission: (0, 0, 0) -> (20, 30, 4) at rest, margin 0.1."""
    @property
    def legs(self) -> int:
        """The number of legs: waypoints + 1."""
    def to_dict(self) -> Dict[str, Any]:
        """Every field written out; ``Mission.from_dict(m.to_dict()) == m``."""
    def to_toml(self) -> str:
        """The text of a TOML mission file."""
    def to_json(self) -> str:
        """One line of JSON; ValueError for NaN or infinities."""
    def __eq__(self, other: object) -> bool: ...
    def __reduce__(self) -> Tuple[Any, ...]: ...

class Plan:
    """A planned reference trajectory; immutable, compares by value, pickles."""

    @property
    def tf(self) -> float:
        """The duration t_f, s."""
    @property
    def energy(self) -> float:
        """The energy index J of (34) at t_f."""
    @property
    def mission(self) -> Mission:
        """The mission this plan answers."""
    @property
    def binding(self) -> Dict[str, Any]:
        """The constraint deciding t_f: constraint, rotor, side, time, value, bound."""
    @property
    def thrust_min(self) -> npt.NDArray[np.float64]:
        """Each rotor's smallest normalised thrust (23) over [0, t_f]: shape (4,)."""
    @property
    def thrust_max(self) -> npt.NDArray[np.float64]:
        """Each rotor's largest normalised thrust over [0, t_f]: shape (4,)."""
    @property
    def t_thrust_min(self) -> npt.NDArray[np.float64]:
        """When each minimum occurs, s: shape (4,)."""
    @property
    def t_thrust_max(self) -> npt.NDArray[np.float64]:
        """When each maximum occurs, s: shape (4,)."""
    @property
    def thrust_lower(self) -> npt.NDArray[np.float64]:
        """Each rotor's lower bound rho: shape (4,)."""
    @property
    def thrust_upper(self) -> npt.NDArray[np.float64]:
        """Each rotor's upper bound 1 - delta_i - rho (inf where left out): shape (4,)."""
    @property
    def segments(self) -> List[Dict[str, Any]]:
        """The polynomial pieces: t0, duration, x, y, z, yaw (coefficients in t - t0, lowest
        power first, numpy arrays), binding, thrust_min, thrust_max."""
    @overload
    def sample(self, t: float) -> Dict[str, np.float64]: ...
    @overload
    def sample(self, t: npt.ArrayLike) -> Dict[str, npt.NDArray[np.float64]]: ...
    def sample(self, t: Union[float, npt.ArrayLike]) -> Dict[str, Any]:
        """The trajectory at the times t (vectorised), keyed by ``COLUMNS``."""
    def to_dict(self) -> Dict[str, Any]:
        """The plan as ``quadplan plan --json`` prints it."""
    def __eq__(self, other: object) -> bool: ...
    def __reduce__(self) -> Tuple[Any, ...]: ...

def plan(mission: MissionLike) -> Plan:
    """Plan ``mission`` for its objective (GIL released); InputError / NoPlanError."""

def evaluate(mission: MissionLike, tf: float) -> Plan:
    """The plan at the duration ``tf``, bounds not enforced (the library's evaluate_at)."""

def plan_many(
    missions: Iterable[MissionLike], threads: Optional[int] = None
) -> List[Union[Plan, Error]]:
    """Plan a batch on ``threads`` threads (default every core), GIL released, in input
    order; a failing mission's InputError / NoPlanError is returned in its place."""

def load_mission(path: Union[str, os.PathLike[str]]) -> Mission:
    """Read a TOML mission file (JSON if the name ends in .json)."""
