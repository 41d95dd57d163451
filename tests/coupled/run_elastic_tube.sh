#!/usr/bin/env bash
# Issue 6, test 1 (ctest coupled_elastic_tube, label long: about 7 min on 2 cores): the solid
# alone under 10 Ba on its lumen, the coupled tube, then check_elastic_tube.py compares them.
# Usage: run_elastic_tube.sh ROOT BUILD [OUT]
set -eu
root=$1 build=$2 out=${3:-$(mktemp -d)}
export UROSIM_BUILD_DIR=$build
"$build/solid/solid" "$root/tests/coupled/tube_solid_alone.yaml" --out "$out/alone" >"$out/alone.log" 2>&1
"$root/run" "$root/configs/coupled_tube.yaml" --out "$out/coupled" >"$out/coupled.log" 2>&1
/usr/bin/python3 "$root/tests/coupled/check_elastic_tube.py" "$out/coupled" "$out/alone"
