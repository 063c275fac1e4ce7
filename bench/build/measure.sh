#!/usr/bin/env bash
# Build times of a source tree on this machine (run it on an otherwise idle machine; the
# figures of two trees are comparable only when measured back to back):
#   clean     configure + build everything (tests, benchmarks), -j${SPHS_JOBS:-2}
#   scheme    after touching one scheme header (default physics/hydro/sphs/sphs_scheme.hpp):
#             everything, then the sphs executable alone
#   kernel    after touching one kernel header (default physics/kernels/cubic.hpp)
# and the slowest translation units of the clean build.
#   usage: bash bench/build/measure.sh [SOURCE_DIR] [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
src=$(cd "${1:-$here/../..}" && pwd)
build=${2:-/tmp/sphs_build_times}
jobs=${SPHS_JOBS:-2}
log=$build/compile_times.log
rm -rf "$build"
mkdir -p "$build"
export SPHS_COMPILE_LOG=$log

seconds() { local t0=$(date +%s.%N); "$@" > /dev/null; awk "BEGIN { printf \"%.0f\", $(date +%s.%N) - $t0 }"; }

clean=$(seconds bash -c "cmake -S '$src' -B '$build' -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER_LAUNCHER='$here/time_compiler.sh' && cmake --build '$build' -j$jobs")
echo "clean build of everything: $clean s"
sort -rn "$log" | head -12 | awk '{ printf "  %6.1f s  %s\n", $1, $2 }'
awk '{ s += $1; n += 1 } END { printf "  %d units, %.0f s of compilation\n", n, s }' "$log"

touch_and_build() {
  local file=$1
  touch "$src/$file"
  local all=$(seconds cmake --build "$build" -j$jobs)
  touch "$src/$file"
  local exe=$(seconds cmake --build "$build" -j$jobs --target sphs)
  echo "after touching $file: everything $all s, the sphs executable $exe s"
}
touch_and_build "${SPHS_SCHEME_HEADER:-physics/hydro/sphs/sphs_scheme.hpp}"
touch_and_build "${SPHS_KERNEL_HEADER:-physics/kernels/cubic.hpp}"
