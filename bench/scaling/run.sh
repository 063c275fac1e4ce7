#!/usr/bin/env bash
# Strong scaling of the scheduler: runs every parameter file of params/scaling/ on 1 and
# 2 threads (or the thread counts given) and prints each run's `cost:` line and the
# speed-up of the time in steps against the first thread count. It measures and asserts
# nothing: timings on a shared machine vary. Needs a built sphs (the cubic and hoct4
# kernels): cmake --build build --target sphs.
#
#   bash bench/scaling/run.sh [THREADS ...]
#
# Environment: SPHS (the sphs binary), else SPHS_BUILD_DIR/bin/sphs (default build/).
# The runs write into a temporary folder, removed at the end.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
sphs=${SPHS:-${SPHS_BUILD_DIR:-$root/build}/bin/sphs}
threads=("$@")
[ ${#threads[@]} -gt 0 ] || threads=(1 2)
if [ ! -x "$sphs" ]; then
  echo "run.sh: no sphs at $sphs (cmake --build build --target sphs, or set SPHS)" >&2
  exit 1
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

for params in "$root"/params/scaling/*.yml; do
  name=$(basename "$params" .yml)
  echo "== $name"
  first=""
  for t in "${threads[@]}"; do
    folder="$scratch/$name.$t"
    mkdir -p "$folder"
    line=$(cd "$folder" && "$sphs" run "$params" --threads "$t" | grep '^cost: ')
    echo "threads $t: $line"
    # "... in W s of steps on T threads: ..."
    seconds=$(sed -E 's/.* in ([0-9.eE+-]+) s of steps .*/\1/' <<<"$line")
    if [ -z "$first" ]; then
      first=$seconds first_threads=$t
    else
      awk -v a="$first" -v b="$seconds" -v ta="$first_threads" -v tb="$t" 'BEGIN {
        printf "speed-up %s -> %s threads: %.2f (parallel efficiency %.0f%%)\n",
               ta, tb, a / b, 100 * a / b * ta / tb }'
    fi
  done
done
