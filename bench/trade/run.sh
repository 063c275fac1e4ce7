#!/bin/bash
# Regenerates the speed/accuracy report: builds what it needs, runs the
# grid (resumable: bench/trade/results/trade.csv rows are kept), the glass pairing
# runs, the loop throughput benchmark and the vectoriser report, then writes the
# plots and docs/trade.md. Extra arguments go to trade.py (e.g. --quick,
# --problems sod_1d, --report, --fresh to re-measure the stored grid too).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${SPHS_BUILD_DIR:-$root/build}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSPHS_VALIDATION_RUNS=OFF
fi
cmake --build "$build" -j2 --target sphs sphs_validate bench_loops
exec /usr/bin/python3 "$root/bench/trade/trade.py" --build "$build" "$@"
