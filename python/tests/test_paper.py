"""The paper's numbers (shared/paper-numbers.md), through the Python API."""

import pytest

import quadplan
from conftest import table_i


@pytest.mark.parametrize(
    "degrees, model, tf",
    [
        ("3/7", "hover", 7.5253),
        ("5/9", "hover", 6.9622),
        ("3/7", "small-angle", 7.4484),
        ("5/9", "small-angle", 6.8820),
    ],
)
def test_table_i(degrees, model, tf):
    m = table_i(degrees)
    m["model"] = model
    p = quadplan.plan(m)
    assert p.tf == pytest.approx(tf, abs=5e-5)
    assert p.to_dict()["degrees"] == degrees
    assert p.to_dict()["model"] == model
    # Minimal time: some rotor sits on a bound.
    b = p.binding
    assert b["constraint"] == "thrust"
    assert b["value"] == pytest.approx(b["bound"], abs=1e-9)


def test_table_i_5_9_binds_rotor_2_upper():
    b = quadplan.plan(table_i()).binding
    assert (b["rotor"], b["side"], b["bound"]) == (2, "upper", pytest.approx(0.9))


def test_v_b_margin_0_2():
    p = quadplan.plan(table_i(margin=0.2))
    assert p.tf == pytest.approx(7.7872, abs=5e-5)
    assert p.thrust_max.max() == pytest.approx(0.8, abs=1e-9)


def test_papers_6_67_without_rotor_2_upper_bound():
    p = quadplan.plan(table_i(ignore_upper=[2]))
    assert p.tf == pytest.approx(6.6744, abs=5e-5)
    assert p.to_dict()["thrust_upper"][1] is None


def test_v_c_energy():
    m = table_i(margin=0.2)
    # J at the paper's t_f, and at the unconstrained argmin of J.
    assert quadplan.evaluate(m, 7.39).energy == pytest.approx(11.3833, abs=5e-5)
    assert quadplan.evaluate(m, 5.9637).energy == pytest.approx(10.2393, abs=5e-5)
    # Constrained minimal energy (39): the minimal time, since J falls with t_f... up to its
    # unconstrained minimum at 5.96 s, which violates the bounds.
    m["objective"] = "energy"
    p = quadplan.plan(m)
    assert p.tf == pytest.approx(7.7872, abs=5e-5)
    assert p.energy == pytest.approx(quadplan.evaluate(m, p.tf).energy, rel=1e-12)


def test_v_d_xy_plane(repo):
    m = quadplan.load_mission(repo / "missions" / "v_d_xy_plane.toml")
    assert quadplan.plan(m).tf == pytest.approx(6.8155, abs=5e-5)


def test_hover_limit_0_3875():
    # (46): the largest loss that keeps hover, 1 - m g / (4 T_max), with margin 0.
    def mission(loss):
        return table_i(margin=0.0, loss=[0.0, 0.0, 0.0, loss])

    quadplan.plan(mission(0.3874))
    with pytest.raises(quadplan.NoPlanError) as e:
        quadplan.plan(mission(0.3876))
    assert e.value.reason == "hover_impossible"
    assert (e.value.field, e.value.index) == ("limits.loss", 3)
    assert "largest loss with this margin: 0.387500" in str(e.value)
