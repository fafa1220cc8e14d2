"""The examples run: the Dask batch on a small batch, the plot of the Table I plan."""

import re
import subprocess
import sys

import pytest

from conftest import PYTHON


def run(script, *args, cwd=None):
    return subprocess.run(
        [sys.executable, str(PYTHON / "examples" / script), *args],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=cwd,
        check=False,
    )


def test_dask_batch_small():
    pytest.importorskip("dask.distributed")
    r = run("dask_batch.py", "--missions", "4000", "--chunk", "500", "--bad", "0.1")
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert "4000 missions in 8 tasks on 2 workers x 1 threads" in out
    plans, input_errors, no_plan = map(int, re.search(r"(\d+) plans, (\d+) input errors, (\d+) without", out).groups())
    assert plans + input_errors + no_plan == 4000
    assert input_errors > 0 and no_plan > 0 and plans > 3000
    assert "missions/s end to end" in out
    assert "longest plan: Plan(tf=" in out


def test_dask_batch_in_process_matches_plan_many():
    """The tasks' answers equal plan_many's on the same seeds (run as a function)."""
    pytest.importorskip("dask.distributed")
    sys.path.insert(0, str(PYTHON / "examples"))
    try:
        import dask_batch
    finally:
        sys.path.pop(0)
    import quadplan
    from quadplan.testing import random_missions

    part = dask_batch.plan_chunk(3, 300, 0.1, 1)
    results = quadplan.plan_many(random_missions(300, seed=3, bad=0.1))
    assert part["plans"] == sum(isinstance(r, quadplan.Plan) for r in results)
    assert part["longest"] == max((r for r in results if isinstance(r, quadplan.Plan)), key=lambda p: p.tf)


def test_plot_plan(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "plan.png"
    r = run("plot_plan.py", "--degrees", "3/7", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "t_f = 7.5253 s" in r.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
