#!/usr/bin/env bash
# Regenerates configs/materials/ureter_fung.csv: builds the calibration tool and runs it
# (the comparison with thesis Table 3.4 goes to stdout). Build dir: $UROSIM_BUILD_DIR or ./build.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${UROSIM_BUILD_DIR:-$repo/build}"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" --target calibrate_ureter_fung
"$build/tests/calibrate_ureter_fung" "$repo/configs/materials/ureter_fung.csv"
