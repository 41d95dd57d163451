#!/usr/bin/env bash
# urosim benchmarks (see tests/bench/README.md). Called by `./run bench [NAME]`.
#   tests/bench/run_bench.sh BUILD_DIR [NAME]   NAME empty = every benchmark
# Tables are printed and written to out/bench/<NAME>.md and .csv (out/ is git-ignored).
# Extra arguments after NAME go to the benchmark (solid: --quick, --meshes 0,1, --no-peer, --reps N;
# ureter: --reps N, --threads 1,2, --passage; fluid: --quick, --reps N, --no-peer, --sizes 64,128,192,
# --ranks 1,2, --peer-sizes 64,128, --tables 1,2,3,4; ib: --quick, --reps N, --tables 1,2,3,4,5,
# --domains DIR; fsi: --windows N, --resolutions thesis,coarse, --schemes explicit,implicit,robin,
# --variants multi_direct,conjugate_gradient, --np-fluid N).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
PY=/usr/bin/python3
OUT="${UROSIM_BENCH_OUT:-$ROOT/out/bench}"
NAMES=(solid ureter fluid ib fsi)

[ $# -ge 1 ] || { echo "usage: run_bench.sh BUILD_DIR [NAME]; names: ${NAMES[*]}" >&2; exit 2; }
BUILD="$(cd "$1" 2>/dev/null && pwd)" || { echo "run_bench: build dir '$1' not found" >&2; exit 2; }
NAME="${2:-}"
EXTRA=("${@:3}")

# Peers used only by benchmarks (never installed by ./run test): Debian packages.
install_peers() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "run_bench: installing ${missing[*]}" >&2
  local sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  if ! { $sudo apt-get update -qq &&
         DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
           "${missing[@]}" >&2; }; then
    echo "run_bench: could not install ${missing[*]}; peer figures will be missing" >&2
  fi
}

bench_solid() {
  [ -x "$BUILD/solid/solid" ] || { echo "run_bench: $BUILD/solid/solid missing; build: cmake --build $BUILD --target solid" >&2; exit 2; }
  # CalculiX peer: ccx, and gmsh for its mesh.
  install_peers calculix-ccx gmsh
  mkdir -p "$OUT"
  "$PY" "$HERE/solid_bench.py" --build "$BUILD" --out "$OUT" "${EXTRA[@]}"
}

bench_ureter() {
  [ -x "$BUILD/solid/solid" ] || { echo "run_bench: $BUILD/solid/solid missing; build: cmake --build $BUILD --target solid" >&2; exit 2; }
  mkdir -p "$OUT"
  "$PY" "$HERE/ureter_bench.py" --build "$BUILD" --out "$OUT" "${EXTRA[@]}"
}

bench_fluid() {
  [ -x "$BUILD/fluid/fluid" ] || { echo "run_bench: $BUILD/fluid/fluid missing; build: cmake --build $BUILD --target fluid" >&2; exit 2; }
  # OpenFOAM peer (icoFoam), unless --no-peer; if it cannot be installed the bench skips it.
  local a want=1
  for a in "${EXTRA[@]}"; do [ "$a" = "--no-peer" ] && want=0; done
  [ "$want" = 1 ] && install_peers openfoam
  mkdir -p "$OUT"
  "$PY" "$HERE/fluid_bench.py" --build "$BUILD" --out "$OUT" "${EXTRA[@]}"
}

bench_ib() {
  [ -x "$BUILD/fluid/fluid" ] || { echo "run_bench: $BUILD/fluid/fluid missing; build: cmake --build $BUILD --target fluid" >&2; exit 2; }
  mkdir -p "$OUT"
  "$PY" "$HERE/ib_bench.py" --build "$BUILD" --out "$OUT" "${EXTRA[@]}"
}

bench_fsi() {
  [ -x "$BUILD/fluid/fluid" ] && [ -x "$BUILD/solid/solid" ] || { echo "run_bench: $BUILD/fluid/fluid or solid/solid missing; build: cmake --build $BUILD" >&2; exit 2; }
  mkdir -p "$OUT"
  "$PY" "$HERE/fsi_bench.py" --build "$BUILD" --out "$OUT" "${EXTRA[@]}"
}

case "$NAME" in
  "") for n in "${NAMES[@]}"; do "bench_$n"; done ;;
  solid) bench_solid ;;
  ureter) bench_ureter ;;
  fluid) bench_fluid ;;
  ib) bench_ib ;;
  fsi) bench_fsi ;;
  *) echo "run_bench: unknown benchmark '$NAME'; accepted: ${NAMES[*]} (or none for all)" >&2; exit 2 ;;
esac
