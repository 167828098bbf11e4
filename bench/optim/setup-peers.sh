#!/usr/bin/env bash
# Creates the benchmark's own virtual environment (build/bench-venv) with the peers
# pygmo and mealpy and with harmonav itself; none of them becomes a dependency of harmonav.
# Usage: bench/optim/setup-peers.sh
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
VENV=${HARMONAV_BENCH_VENV:-$ROOT/build/bench-venv}
[ -x "$VENV/bin/python" ] || python3 -m venv "$VENV"
"$VENV/bin/python" -m pip install -q --upgrade pip
"$VENV/bin/python" -m pip install -q pygmo mealpy numpy scikit-build-core pybind11 cmake ninja scipy matplotlib
"$VENV/bin/python" -m pip install -q --no-build-isolation --no-deps "$ROOT" -Cbuild-dir="$ROOT/build/bench-py"
"$VENV/bin/python" -c "import pygmo, mealpy, harmonav; print('peers ready: pygmo', pygmo.__version__, '| mealpy', mealpy.__version__, '| harmonav', harmonav.__version__)"
