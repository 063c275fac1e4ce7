#!/usr/bin/env bash
# Time to z = 0 of the Santa Barbara cluster with gas (examples/santa_barbara): the
# classic/cubic-48 and SPHS/HOCT4-442 runs, one after the other, on the given thread
# count, each reporting its wall time, steps and `cost:` line, with SWIFT's 17.8 minutes
# (2 x 32^3, minimal SPH with the cubic spline and 48 neighbours, 2 threads, on this
# machine) as the anchor; then the halo of each run (scripts/sphs_halo.py). It measures
# and asserts nothing: timings on a shared machine vary.
#
#   bash bench/cosmology/santa_barbara.sh [PARTICLES_PER_SIDE [THREADS [WORK_DIR]]]
#
# Defaults: 32, 2, a temporary folder (removed at the end unless WORK_DIR is given).
# Environment: SPHS (the sphs binary), else SPHS_BUILD_DIR/bin/sphs (default build/).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
sphs=${SPHS:-${SPHS_BUILD_DIR:-$root/build}/bin/sphs}
n=${1:-32}
threads=${2:-2}
if [ ! -x "$sphs" ]; then
  echo "santa_barbara.sh: no sphs at $sphs (cmake --build build --target sphs, or set SPHS)" >&2
  exit 1
fi
if [ -n "${3:-}" ]; then
  work=$3
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
# The mesh at twice the particle grid and the softenings at 1/25 of the mean separation
# (ε_phys about a quarter of it), as params.yml at 32^3.
mesh=$((2 * n))
soft=$(awk -v n="$n" 'BEGIN { printf "%.6g", 64.0 / n / 25.0 }')
phys=$(awk -v n="$n" 'BEGIN { printf "%.6g", 0.021 * 32.0 / n }')
common=(-P "Scene:particles_per_side=$n" -P "Gravity:mesh_side_length=$mesh"
        -P "Gravity:comoving_DM_softening=$soft" -P "Gravity:comoving_baryon_softening=$soft"
        -P "Gravity:max_physical_DM_softening=$phys" -P "Gravity:max_physical_baryon_softening=$phys")
declare -A schemes=(
  [classic]="-P SPH:scheme=classic -P SPH:kernel=cubic -P SPH:neighbours=48"
  [sphs]=""
)
for name in classic sphs; do
  folder="$work/$name"
  mkdir -p "$folder"
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  (cd "$folder" && "$sphs" run "$root/examples/santa_barbara/params.yml" --threads "$threads" \
     "${common[@]}" ${schemes[$name]} > run.log 2>&1)
  end=$(date +%s.%N)
  minutes=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", (b - a) / 60 }')
  echo "== $name: 2 x ${n}^3 on $threads threads to z = 0 in $minutes min (SWIFT at 2 x 32^3: 17.8 min)"
  grep -E '^[0-9]+ steps|^cost: ' "$folder/run.log"
  last=$(ls "$folder"/output/santa_barbara_*.hdf5 | tail -1)
  /usr/bin/python3 "$root/scripts/sphs_halo.py" "$last" | grep -E 'R_200 =|f_gas|T \(mass'
done
