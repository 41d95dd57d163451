#!/usr/bin/env bash
# Issue 6 (ctest coupled_ureter_segment, label long: about 2 min on 2 cores): the coupled
# ureter segment (tests/coupled/ureter_segment.yaml) runs its 10 ms under contraction A, and
# check_ureter_segment.py holds it to what a stable coupled run must show.
# Usage: run_ureter_segment.sh ROOT BUILD [OUT]
set -eu
root=$1 build=$2 out=${3:-$(mktemp -d)}
export UROSIM_BUILD_DIR=$build
"$root/run" "$root/tests/coupled/ureter_segment.yaml" --out "$out/segment" >"$out/segment.log" 2>&1 ||
  { tail -5 "$out/segment.log"; exit 1; }
/usr/bin/python3 "$root/tests/coupled/check_ureter_segment.py" "$out/segment"
