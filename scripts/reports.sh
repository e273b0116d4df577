#!/bin/bash
# SPDX-License-Identifier: GPL-2.0-only
# Every report of doc/ written again from the runs and measurements kept in data/ (nothing is
# run): the collision campaign's four, the trade, the validation, the performance. With a folder
# OUT: the reports go there instead, beside a copy of data/ (the test of their regeneration).
#   bash scripts/reports.sh [OUT]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
py=/usr/bin/python3
out=${1:-$top/doc}
if [ "$out" != "$top/doc" ]; then
    mkdir -p "$out"
    cp -r "$top"/data/. "$out"/
fi
rep() { if [ "$out" = "$top/doc" ]; then echo; else echo --report "$out/$1"; fi; }
$py "$top/scripts/campaign.py" --series A,B,sirono,beyond,accurate,errorbars,isolate,fracture,palpha --res quick --report-only $(rep results_quick.md)
$py "$top/scripts/campaign.py" --series A,B,sirono,accurate,errorbars,isolate,fracture,palpha --res paper --report-only $(rep results.md)
$py "$top/scripts/campaign.py" --series convergence,errorbars,isolate,fracture --res fine --report-only $(rep results_fine.md)
$py "$top/scripts/campaign.py" --series numerics --res quick --report "$out/results_numerics.md" --report-only
$py "$top/scripts/trade.py" --report-only $(rep trade.md)
$py "$top/scripts/validation.py" --report-only $(rep validation.md)
$py "$top/bench/performance/run.py" --report-only --report "$out/performance.md"
