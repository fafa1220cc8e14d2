"""Shared fixtures: the repository's paths and the paper's missions."""

import pathlib

import pytest

import quadplan

REPO = pathlib.Path(__file__).resolve().parents[2]
PYTHON = REPO / "python"


def table_i(degrees="5/9", **limits):
    """The Table I mission as a dict, with `limits` overriding its limits."""
    m = {"degrees": degrees, "goal": {"x": [20.0], "y": [30.0], "z": [4.0]}}
    if limits:
        m["limits"] = limits
    return m


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def table_i_plan():
    return quadplan.plan(table_i())
