#!/usr/bin/env bash
# Redo the golden file: run listing 2 (as printed, in double precision) under PC-BASIC.
#   tests/golden/make_listing2.sh   -> rewrites tests/golden/listing2_pcbasic.txt and listing2_ramp_pcbasic.txt
# Needs pcbasic (pip install pcbasic; tested with PC-BASIC 2.0.8). Takes a few seconds.
set -euo pipefail
cd "$(dirname "$0")"
raw=$(mktemp)
trap 'rm -f "$raw"' EXIT
# -n: no window, a filter; --quit=True: leave when the program stops (here at "Out of DATA");
# --output: PC-BASIC writes the screen output to this file; stdin closed.
# listing2.bas: the listing with its own road; listing2_ramp.bas: the same program with the
# DATA of ramp_road.csv (the car is disturbed from the first step, so the copied history matters)
for name in listing2 listing2_ramp; do
  pcbasic "$name.bas" -n --quit=True --output="$raw" </dev/null
  # normalise line ends: CR LF -> LF, drop the 0xFF byte PC-BASIC appends to its error line
  LC_ALL=C tr -d '\r\377' <"$raw" >"${name}_pcbasic.txt"
  echo "wrote $(wc -l <"${name}_pcbasic.txt") lines to tests/golden/${name}_pcbasic.txt"
done
