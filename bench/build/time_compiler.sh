#!/usr/bin/env bash
# Compiler launcher that logs the wall time of every compilation (one line per
# object: seconds and output file) to $SPHS_COMPILE_LOG, for bench/build/measure.sh.
start=$(date +%s.%N)
"$@"
rc=$?
end=$(date +%s.%N)
out=""
prev=""
for a in "$@"; do
  [[ $prev == "-o" ]] && out=$a
  prev=$a
done
echo "$(awk "BEGIN { print $end - $start }") $out" >> "${SPHS_COMPILE_LOG:-/tmp/sphs_compile_times.log}"
exit $rc
