#!/usr/bin/env bash
# The Python package's tests: a virtual environment, `pip install ./python`, pytest.
#
#   python/run-tests.sh            # from anywhere; what .ci/run calls after the Rust tests
#
# Environment: PYTHON (default python3), QUADPLAN_VENV (default target/python-venv),
# CARGO_TARGET_DIR (default target/, shared with the Rust build so its dependencies are
# reused). Extra arguments go to pytest.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
cd "$repo"
venv="${QUADPLAN_VENV:-$repo/target/python-venv}"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$repo/target}"

if [ ! -x "$venv/bin/python" ]; then
    "${PYTHON:-python3}" -m venv "$venv"
fi
py="$venv/bin/python"
"$py" -m pip install --quiet --upgrade pip
"$py" -m pip install --quiet "maturin>=1.9.4,<2" numpy pytest "dask[distributed]" matplotlib
# The package as a user installs it (maturin builds the extension in release mode).
"$py" -m pip install --quiet --force-reinstall --no-deps ./python
"$py" -c 'import quadplan; print("quadplan", quadplan.__version__, "from", quadplan.__file__)'

cd "$repo/python"
status=0
# -P: not the source folder (python/quadplan has no compiled extension) but the installed
# package is imported, as a user gets it.
"$py" -P -m pytest tests -q "$@" || status=$?
# pytest: 0 all passed, 1 some failed, 2 interrupted, 3 internal error, 4 usage error,
# 5 no tests collected (a failure here: the suite must run).
if [ "$status" -ne 0 ]; then
    echo "python tests failed (pytest exit code $status)" >&2
    exit "$status"
fi
