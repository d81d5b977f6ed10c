#!/usr/bin/env bash
# Redo the golden file: run listing 2 (as printed, in double precision) under PC-BASIC.
#   tests/golden/make_listing2.sh          -> rewrites tests/golden/listing2_pcbasic.txt
# Needs pcbasic (pip install pcbasic; tested with PC-BASIC 2.0.8). Takes a few seconds.
set -euo pipefail
cd "$(dirname "$0")"
raw=$(mktemp)
trap 'rm -f "$raw"' EXIT
# -n: no window, a filter; --quit=True: leave when the program stops (here at "Out of DATA");
# --output: PC-BASIC writes the screen output to this file; stdin closed.
pcbasic listing2.bas -n --quit=True --output="$raw" </dev/null
# normalise line ends: CR LF -> LF, drop the 0xFF byte PC-BASIC appends to its error line
LC_ALL=C tr -d '\r\377' <"$raw" >listing2_pcbasic.txt
echo "wrote $(wc -l <listing2_pcbasic.txt) lines to tests/golden/listing2_pcbasic.txt"
