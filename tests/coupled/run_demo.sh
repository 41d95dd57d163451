#!/usr/bin/env bash
# Issue 6 (ctest coupled_demo, about 2.5 min on 2 cores): the coupled demo (configs/demo.yaml)
# runs its 20 ms, leaves the ParaView file and the plots, and check_demo.py holds its results
# (the chapter 6 keys, the lumen's figures against the solid's contraction) to what they must be.
# Usage: run_demo.sh ROOT BUILD [OUT]
set -eu
root=$1 build=$2 out=${3:-$(mktemp -d)}
export UROSIM_BUILD_DIR=$build
"$root/run" "$root/configs/demo.yaml" --out "$out/demo" >"$out/demo.log" 2>&1 ||
  { tail -5 "$out/demo.log"; exit 1; }
/usr/bin/python3 "$root/tools/plot_coupled.py" "$out/demo"
/usr/bin/python3 "$root/tests/coupled/check_demo.py" "$out/demo"
