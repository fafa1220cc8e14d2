"""Mission: the mission-file schema from dicts, keywords, TOML and JSON; Plan.to_dict is
what `quadplan plan --json` prints."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import quadplan
from conftest import REPO, table_i


def test_dict_keywords_and_table_i_agree():
    a = quadplan.Mission(table_i("3/7"))
    b = quadplan.Mission(degrees="3/7", goal={"x": [20], "y": [30], "z": [4]})
    c = quadplan.Mission.table_i("3/7")
    assert a == b == c
    assert a != quadplan.Mission.table_i("5/9")
    assert quadplan.Mission(a) == a
    with pytest.raises(quadplan.InputError):
        quadplan.Mission(table_i(), degrees="3/7")
    with pytest.raises(quadplan.InputError):
        quadplan.Mission()  # the goal is required


def test_to_dict_writes_every_field_and_round_trips():
    m = quadplan.Mission(
        {
            "degrees": "5/9",
            "objective": {"weighted": 0.25},
            "goal": {"x": [20.0, 1.0], "y": [30.0], "z": [4.0]},
            "limits": {"loss": [0, 0, 0, 0.25], "pitch_max": 0.4, "ignore_upper": [2]},
        }
    )
    d = m.to_dict()
    assert d["objective"] == {"weighted": 0.25}
    assert d["goal"]["x"] == [20.0, 1.0]
    assert d["vehicle"] == {
        "mass": 2.0, "arm": 0.2, "inertia": [1.25, 1.25, 2.5],
        "yaw_moment": 1.0, "thrust_max": 8.0, "gravity": 9.8,
    }
    assert d["limits"]["ignore_upper"] == [2] and d["limits"]["pitch_max"] == 0.4
    assert d["horizon"] == 1000.0 and d["model"] == "hover"
    assert quadplan.Mission.from_dict(d) == m
    assert quadplan.Mission.from_dict(json.loads(m.to_json())) == m
    assert repr(m).startswith("Mission({")


def test_tuples_ints_and_mappings_are_accepted():
    from types import MappingProxyType

    a = quadplan.Mission({"goal": {"x": (20, 0), "y": [30], "z": [4]}})
    assert a == quadplan.Mission.table_i()
    assert quadplan.Mission(MappingProxyType(table_i())) == a
    # numpy arrays and scalars
    b = quadplan.Mission({"goal": {"x": np.array([20.0, 0.0]), "y": [np.float32(30.0)], "z": (np.int64(4),)}})
    assert b == a


@pytest.mark.parametrize("name", sorted(p.name for p in (REPO / "missions").glob("*.toml")))
def test_load_mission_reads_the_example_files(name):
    path = REPO / "missions" / name
    m = quadplan.load_mission(path)
    assert m == quadplan.Mission.from_toml(path.read_text())
    assert m == quadplan.load_mission(str(path))


def test_load_mission_reads_json(tmp_path):
    p = tmp_path / "m.json"
    p.write_text(json.dumps(table_i()))
    assert quadplan.load_mission(p) == quadplan.Mission.table_i()


def test_plan_to_dict_keys_and_arrays(table_i_plan):
    d = table_i_plan.to_dict()
    keys = ["tf", "energy", "thrust_min", "thrust_max", "t_thrust_min", "t_thrust_max"]
    keys += ["thrust_lower", "thrust_upper", "binding", "objective", "degrees", "model"]
    assert set(keys) <= set(d)
    assert d["tf"] == table_i_plan.tf and d["energy"] == table_i_plan.energy
    assert d["binding"] == table_i_plan.binding
    for k in ("thrust_min", "thrust_max", "t_thrust_min", "t_thrust_max", "thrust_lower", "thrust_upper"):
        arr = getattr(table_i_plan, k)
        assert isinstance(arr, np.ndarray) and arr.shape == (4,) and arr.dtype == np.float64
        assert arr.tolist() == d[k]
    assert json.loads(json.dumps(d)) == d


def cli():
    """The `quadplan` binary: $QUADPLAN_BIN, or the newest built in the repository's target/
    (CI: the one `cargo test --workspace` built just before)."""
    env = os.environ.get("QUADPLAN_BIN")
    if env:
        return env
    built = [REPO / "target" / p / "quadplan" for p in ("release", "debug")]
    built = [p for p in built if p.exists()]
    return str(max(built, key=lambda p: p.stat().st_mtime)) if built else None


@pytest.mark.parametrize("name", ["table_i_5_9.toml", "table_i_3_7.toml", "moving_start.toml", "fault_replan.toml", "v_a_waypoints.toml"])
def test_plan_to_dict_is_the_cli_json(name):
    binary = cli()
    if binary is None:
        pytest.skip("no quadplan binary (cargo build); set QUADPLAN_BIN")
    path = REPO / "missions" / name
    out = subprocess.run([binary, "plan", str(path), "--json"], capture_output=True, text=True, check=True)
    assert quadplan.plan(quadplan.load_mission(path)).to_dict() == json.loads(out.stdout)
