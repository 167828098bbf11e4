#!/usr/bin/env bash
# Creates the benchmark's own virtual environment (build/bench-venv) with the peers
# pygmo and mealpy (optimisers) and opencv-python-headless (the vision benchmark's
# peer, also a runtime dependency of harmonav), and harmonav itself with its runtime
# dependencies; neither pygmo nor mealpy becomes a dependency of harmonav.
# Usage: bench/optim/setup-peers.sh
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
VENV=${HARMONAV_BENCH_VENV:-$ROOT/build/bench-venv}
[ -x "$VENV/bin/python" ] || python3 -m venv "$VENV"
"$VENV/bin/python" -m pip install -q --upgrade pip
"$VENV/bin/python" -m pip install -q pygmo mealpy opencv-python-headless numpy scikit-build-core pybind11 cmake ninja
"$VENV/bin/python" -m pip install -q --no-build-isolation "$ROOT" -Cbuild-dir="$ROOT/build/bench-py"
"$VENV/bin/python" -c "import pygmo, mealpy, cv2, harmonav; print('peers ready: pygmo', pygmo.__version__, '| mealpy', mealpy.__version__, '| opencv-python', cv2.__version__, '| harmonav', harmonav.__version__)"
