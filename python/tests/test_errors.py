"""Each error class: InputError for malformed missions and refused values, NoPlanError for
well-formed missions without a plan; their attributes and messages."""

import math
import pickle

import pytest

import quadplan
from conftest import table_i


def test_hierarchy():
    assert issubclass(quadplan.InputError, quadplan.Error)
    assert issubclass(quadplan.InputError, ValueError)
    assert issubclass(quadplan.NoPlanError, quadplan.Error)
    assert issubclass(quadplan.NoPlanError, RuntimeError)
    assert issubclass(quadplan.Error, Exception)
    assert not issubclass(quadplan.InputError, RuntimeError)
    assert quadplan.InputError.__module__ == "quadplan"
    assert "field" in quadplan.Error.__doc__


def raises(mission, cls):
    with pytest.raises(cls) as e:
        quadplan.plan(mission)
    return e.value


@pytest.mark.parametrize(
    "change, field, reason, text",
    [
        (lambda m: m["goal"].update(x=20.0), "goal.x", "malformed", "goal.x: invalid type: floating point `20.0`, expected a sequence"),
        (lambda m: m["goal"].update(x="twenty"), "goal.x", "malformed", 'invalid type: string "twenty", expected a sequence'),
        (lambda m: m["goal"].update(x=["a"]), "goal.x[0]", "malformed", 'goal.x[0]: invalid type: string "a", expected f64'),
        (lambda m: m["goal"].update(x=[True]), "goal.x[0]", "malformed", "invalid type: boolean `true`, expected f64"),
        (lambda m: m.update(objective={"weighted": "a"}), "objective.weighted", "malformed", "expected f64"),
        (lambda m: m.update(objective="fast"), "objective", "malformed", "unknown variant `fast`"),
        (lambda m: m.update({3: 4}), None, "malformed", "malformed mission: dict keys must be strings, got int 3"),
        (lambda m: m.update(vehicle={"mas": 2.0}), "vehicle.mas", "malformed", "unknown field `mas`"),
        (lambda m: m.update(degrees="5/8"), "degrees", "malformed", "unknown variant `5/8`"),
        (lambda m: m.pop("goal"), None, "malformed", "missing field `goal`"),
        (lambda m: m["goal"].update(z=[1, 0, 0, 0]), "goal.z", "too_many_entries", "goal.z has 4 entries"),
        (lambda m: m.update(limits={"loss": [0.1]}), "limits.loss", "wrong_length", "must have 4 entries, got 1"),
        (lambda m: m.update(limits={"ignore_upper": [5]}), "limits.ignore_upper", "rotor_number", "numbered 1 to 4"),
    ],
)
def test_malformed_missions(change, field, reason, text):
    m = table_i()
    change(m)
    e = raises(m, quadplan.InputError)
    assert (e.field, e.reason) == (field, reason)
    assert text in str(e)


@pytest.mark.parametrize(
    "change, field, index, value",
    [
        (lambda m: m.update(vehicle={"mass": -1.0}), "vehicle.mass", None, -1.0),
        (lambda m: m.update(limits={"margin": 0.5}), "limits.margin", None, 0.5),
        (lambda m: m.update(start={"x": [math.nan]}), "start.x", 0, math.nan),
        (lambda m: m.update(horizon=math.inf), "horizon", None, math.inf),
    ],
)
def test_values_the_planner_refuses(change, field, index, value):
    m = table_i()
    change(m)
    e = raises(m, quadplan.InputError)
    assert (e.field, e.index, e.reason) == (field, index, "invalid_input")
    assert e.value == value or (math.isnan(value) and math.isnan(e.value))
    assert str(e).startswith(f"invalid {field}")
    assert "must be" in str(e)


def test_too_many_derivatives_under_3_7():
    m = table_i("3/7")
    m["start"] = {"x": [0.0, 0.0, 0.0, 0.0, 1.0]}
    e = raises(m, quadplan.InputError)
    assert (e.field, e.index, e.reason) == ("start.x", 4, "too_many_derivatives")


def test_not_a_dict():
    e = raises(42, quadplan.InputError)
    assert "must be a dict or a quadplan.Mission, got int" in str(e)


def test_no_plan_errors():
    e = raises(table_i(loss=[0.0, 0.0, 0.0, 0.9]), quadplan.NoPlanError)
    assert (e.reason, e.field, e.index, e.value) == ("hover_impossible", "limits.loss", 3, 0.9)
    assert str(e).startswith("hover impossible: rotor 4")

    m = table_i()
    m["horizon"] = 1.0
    e = raises(m, quadplan.NoPlanError)
    assert (e.reason, e.field, e.value) == ("no_feasible_time", "horizon", 1.0)
    assert "no feasible t_f up to the horizon 1 s" in str(e)

    e = raises({"goal": {}}, quadplan.NoPlanError)
    assert (e.reason, e.field) == ("no_motion", "goal")

    m = table_i()
    m["start"] = {"z": [0.0, 0.0, -20.0]}
    e = raises(m, quadplan.NoPlanError)
    assert (e.reason, e.field, e.index) == ("boundary_violation", "start", 0)


def test_errors_are_catchable_as_builtin_classes():
    with pytest.raises(ValueError):
        quadplan.plan(table_i(margin=-1.0))
    with pytest.raises(RuntimeError):
        quadplan.plan(table_i(loss=[0.9, 0.0, 0.0, 0.0]))


def test_evaluate_refuses_a_bad_tf():
    for tf in (0.0, -1.0, math.nan, math.inf):
        with pytest.raises(quadplan.InputError) as e:
            quadplan.evaluate(table_i(), tf)
        assert e.value.field == "tf"


def test_load_mission_errors(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[goal]\nx = [20.0]\n[vehicle]\nmas = 2.0\n")
    with pytest.raises(quadplan.InputError) as e:
        quadplan.load_mission(bad)
    assert str(e.value).startswith(f"{bad}: vehicle.mas (line 4, column 1): unknown field")
    with pytest.raises(FileNotFoundError):
        quadplan.load_mission(tmp_path / "missing.toml")


def test_errors_pickle():
    e = raises(table_i(loss=[0.0, 0.0, 0.0, 0.9]), quadplan.NoPlanError)
    f = pickle.loads(pickle.dumps(e))
    assert type(f) is quadplan.NoPlanError
    assert str(f) == str(e)
    assert (f.field, f.index, f.reason, f.value) == (e.field, e.index, e.reason, e.value)
