#!/usr/bin/env bash
# Round trip through the firmware-in-the-loop bench: C++ SerialLink and the
# Python driver (pyserial) in the same run. See docs/benchmarks.md.
# Usage: bench/robot/run_round_trip.sh [requests]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
N=${1:-5000}
BUILD=$ROOT/build/bench
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DHARMONAV_BUILD_BENCH=ON -DHARMONAV_BUILD_TESTS=OFF >/dev/null
cmake --build "$BUILD" --target bench_serial_link harmonav-fil -j2 >/dev/null
coproc FIL { exec "$BUILD/cpp/apps/harmonav-fil" --stay; }
read -r PTY <&"${FIL[0]}"
trap 'kill $FIL_PID 2>/dev/null || true' EXIT
echo "== C++ robot::SerialLink"
"$BUILD/bench/robot/bench_serial_link" "$PTY" "$N"
echo "== Python harmonav.robot.Robot (pyserial)"
"${HARMONAV_VENV:-$ROOT/.venv}/bin/python" "$ROOT/bench/robot/bench_python_driver.py" "$PTY" "$N"
