#!/usr/bin/env bash
# The coupled run over MPMD (issue 6), on the small tube (tests/coupled/small_tube.yaml):
#  - run's launch line (mpirun MPMD, srun --multi-prog) from the scene and --np-fluid;
#  - an implicit run: status ok, conservation every substep and window below 1e-10 (test 2),
#    6 substeps a window give 6 solid steps each (test 3), the same inputs again give
#    bit-identical series on both sides (test 4);
#  - the lumen's openings as `region: lumen` (the solid's end rings, fluid/solid_lumen.hpp) give
#    the discs' series bit for bit (the 16-gon holds the same face cells);
#  - blocks around the solid's lumen (fewer cells, ok), and a box too small for it refused;
#  - the wall shear stress of Poiseuille flow through the tube, and the lumen diagnostics there;
#  - a wall a tenth of the fluid's density: the explicit scheme's failure is reported as such,
#    the implicit scheme runs (test 4), and capped at one iteration it is reported as diverged;
#  - urine's viscosity: the explicit scheme fails, the explicit Robin scheme runs, converges in
#    the step and agrees with the implicit scheme; at 10 P it is refused (the Robin number);
#  - fluid on 1, 2 and 4 ranks, the solid on 1 and 2 threads: the same results (test 5);
#  - SIGKILL of either side: the other exits non-zero within 10 s naming its partner (test 6),
#    and run's summary says failed.
# Usage: check_coupled.sh ROOT BUILD MPIEXEC
set -u
root=$1 build=$2 mpiexec=$3
scene=$root/tests/coupled/small_tube.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export UROSIM_BUILD_DIR=$build
py=/usr/bin/python3
fails=0
fail() { echo "FAIL $1"; fails=$((fails + 1)); }
ok() { echo "ok   $1"; }
value() {  # value SUMMARY KEY.PATH
  "$py" -c 'import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
for k in sys.argv[2].split("."): d = d[k]
print(d)' "$1" "$2"
}

# 1. The launch lines.
line=$("$root/run" "$scene" --dry-run --np-fluid 2)
if [[ $line == *"-np 2 $build/fluid/fluid $scene : -np 1 $build/solid/solid $scene"* ]]; then
  ok "mpirun MPMD line"; else fail "mpirun MPMD line: $line"; fi
line=$("$root/run" "$scene" --dry-run --launcher srun --np-fluid 3)
if [[ $line == *"srun -n 4 --multi-prog"* && $line == *"0-2 $build/fluid/fluid $scene"* &&
      $line == *"3 $build/solid/solid $scene"* ]]; then
  ok "srun multi-prog line"; else fail "srun multi-prog line: $line"; fi

# 2. Implicit, twice: ok, conservative, bit for bit.
for run in a b; do
  timeout 300 "$root/run" "$scene" --out "$work/$run" --set coupling.substeps=6 \
    >"$work/$run.log" 2>&1 || { fail "implicit run $run: exit $?"; tail -5 "$work/$run.log"; }
done
s=$work/a/summary.yaml
if [[ -f $s && $(value "$s" status) == ok ]]; then ok "implicit run: status ok"; else
  fail "implicit run: no ok summary"; fi
for key in substep_force_mismatch window_impulse_mismatch spread_force_mismatch; do
  v=$(value "$s" conservation.$key 2>/dev/null || echo missing)
  if "$py" -c "import sys; sys.exit(0 if float('$v') < 1e-10 else 1)" 2>/dev/null; then
    ok "conservation $key = $v (< 1e-10)"; else fail "conservation $key = $v"; fi
done
# coupling.csv: a row per accepted window, which add up to the summary's figures.
if "$py" - "$work/a" <<'PYEOF'
import csv, sys, yaml
d = yaml.safe_load(open(sys.argv[1] + "/summary.yaml"))["coupling"]
rows = list(csv.DictReader(open(sys.argv[1] + "/coupling.csv")))
steps = sum(int(float(r["fluid_steps"])) for r in rows)
capped = sum(int(float(r["capped"])) for r in rows)
worst = max(float(r["residual"]) for r in rows)
print(f"coupling.csv: {len(rows)} windows, {steps} fluid steps, {capped} capped, worst {worst}")
sys.exit(0 if len(rows) == d["windows"] and steps == d["fluid_steps"] and
         capped == d["windows_at_iteration_cap"] and
         abs(worst - d["residual_max"]) <= 1e-12 * d["residual_max"] and
         [int(float(r["window"])) for r in rows] == list(range(len(rows))) else 1)
PYEOF
then ok "coupling.csv adds up to the summary's coupling figures"; else fail "coupling.csv"; fi
w=$(value "$s" coupling.windows) n=$(value "$s" coupling.solid_substeps) st=$(value "$s" steps.solid)
if [[ $w == 5 && $n == 30 && $st == 30 ]]; then ok "6 substeps x 5 windows = 30 solid steps";
else fail "substeps: windows $w, substeps $n, solid steps $st"; fi
if "$py" - "$work/a/coupled.xdmf" <<'PYEOF'
import sys, xml.etree.ElementTree as ET
domain = ET.parse(sys.argv[1]).getroot().find('Domain')
names = [g.get('Name') for g in domain.findall('Grid')]
sys.exit(0 if names == ['fields', 'solid_fields', 'solid_ib_points'] else 1)
PYEOF
then ok "coupled.xdmf: the fluid grid, the solid mesh and the IB points in one Domain"
else fail "coupled.xdmf"; fi
if cmp -s "$work/a/series.csv" "$work/b/series.csv" &&
   cmp -s "$work/a/solid_series.csv" "$work/b/solid_series.csv"; then
  ok "repeated run bit-identical (fluid and solid series)"; else fail "repeated run differs"; fi

# The openings from the solid's end rings: the same face cells as the discs.
sed -e 's#region: {disc: {centre: \[0, 0, 0\], radius: 0.1 cm}}#region: lumen#' \
    -e 's#region: {disc: {centre: \[0, 0, 0.4 cm\], radius: 0.1 cm}}#region: lumen#' \
    "$scene" >"$work/lumen.yaml"
if [[ $(grep -c "region: lumen" "$work/lumen.yaml") == 2 ]] &&
   timeout 300 "$root/run" "$work/lumen.yaml" --out "$work/lumen" --set coupling.substeps=6 \
     >"$work/lumen.log" 2>&1 &&
   cmp -s "$work/lumen/series.csv" "$work/a/series.csv" &&
   cmp -s "$work/lumen/solid_series.csv" "$work/a/solid_series.csv"; then
  ok "region: lumen from the solid's end rings: the discs' series bit for bit"
else fail "region: lumen"; tail -5 "$work/lumen.log"; fi

# The reduced domain from the solid's lumen: the blocks its points' kernels reach, fewer cells;
# a box that cannot hold the lumen is refused at start-up, naming the point.
timeout 300 "$root/run" "$scene" --out "$work/blocks" --set time.end=0.2ms \
  --set "fluid.grid.blocks={size: [2, 2, 2], around_walls: true}" >"$work/blocks.log" 2>&1
if [[ $(value "$work/blocks/summary.yaml" status) == ok &&
      $(value "$work/blocks/summary.yaml" resolution.fluid_cells) -lt 8000 ]]; then
  ok "blocks around the solid's lumen: $(value "$work/blocks/summary.yaml" resolution.fluid_cells) of 8000 cells"
else fail "blocks around the solid's lumen"; tail -5 "$work/blocks.log"; fi
timeout 60 "$root/run" "$work/lumen.yaml" --out "$work/narrow" --set "fluid.grid.upper=[0.05cm,0.2cm,0.4cm]" \
  >"$work/narrow.log" 2>&1
rc=$?
if [[ $rc -ne 0 && $rc -ne 124 ]] && grep -q "fluid.grid: the solid's IB point .* lies outside the box" "$work/narrow.log"; then
  ok "a box that cannot hold the lumen: refused at start-up (exit $rc)"
else fail "narrow box: exit $rc"; tail -3 "$work/narrow.log"; fi

# The wall shear stress from the fluid's forces at the points (solid/wall_shear_stress): 10 Ba
# across a stiff small tube (500 kPa, so it fills at once), steady Poiseuille by 1.2 ms; the
# middle half's axial shear against r dP / (2 L) = 1.25 dyn/cm2 within 15%, the rigid IB pipe's
# bound (tests/integration/ib_verification_test: the kernel's first-order error at 5 cells).
timeout 300 "$root/run" "$scene" --out "$work/wss" --set fluid.boundaries.z_hi.0.pressure=0Ba \
  --set solid.material.young=500kPa --set time.end=1.2ms --set "diagnostics=[lumen_flow]" \
  >"$work/wss.log" 2>&1
tau=$(value "$work/wss/summary.yaml" results.wall_shear_stress_middle_axial 2>/dev/null || echo 0)
if [[ -f $work/wss/wall_shear_stress.csv ]] &&
   "$py" -c "import sys; sys.exit(0 if abs(float(sys.argv[1]) / 1.25 - 1) < 0.15 else 1)" "$tau"; then
  ok "wall shear stress, Poiseuille: $tau dyn/cm2 against 1.25 (bound 15%)"
else fail "wall shear stress: $tau against 1.25"; tail -3 "$work/wss.log"; fi
# The lumen diagnostics on the solid's lumen (fluid/solid_lumen.hpp), same run: no urine moves
# backwards in the core; the sections carry one flow (measured 0.8% apart: the wall's slip
# leaks a little); the centre line's largest pressure gradient is dP / L = 25 dyn/cm3 within the
# same 15% (measured +12%, at 0.05 cm, where the inlet's truncated kernels still bend it).
if "$py" - "$work/wss/summary.yaml" <<'PYEOF'
import sys, yaml
r = yaml.safe_load(open(sys.argv[1]))['results']
lo, hi, g = r['lumen_flow_rate_min'], r['lumen_flow_rate_max'], r['lumen_pressure_gradient_max']
print('  reflux %g cm3, flow %.4g..%.4g cm3/s, gradient %.4g dyn/cm3' % (r['lumen_reflux_volume'], lo, hi, g))
sys.exit(0 if r['lumen_reflux_volume'] == 0 and lo > 0 and hi / lo - 1 < 0.02 and abs(g / 25 - 1) < 0.15 else 1)
PYEOF
then ok "lumen diagnostics on the solid's lumen, Poiseuille: no reflux, one flow, dP / L"
else fail "lumen diagnostics on the solid's lumen"; fi

# 3. A light wall: explicit fails and says why; implicit runs; capped at one iteration, the
# implicit iterations are reported as diverged (not taken).
light=(--set solid.material.density=0.1g/cm3 --set time.end=2ms)
timeout 300 "$root/run" "$scene" --out "$work/light_explicit" "${light[@]}" \
  --set "coupling={scheme: explicit, substeps: auto}" >"$work/le.log" 2>&1
rc=$?
if [[ $rc -ne 0 && $rc -ne 124 ]] && grep -q "added-mass instability" "$work/le.log" &&
   [[ $(value "$work/light_explicit/summary.yaml" status) == failed ]]; then
  ok "light wall, explicit: fails (exit $rc), reported as the added-mass instability"
else fail "light wall, explicit: exit $rc"; tail -5 "$work/le.log"; fi
timeout 300 "$root/run" "$scene" --out "$work/light_implicit" --set solid.material.density=0.1g/cm3 \
  >"$work/li.log" 2>&1 && [[ $(value "$work/light_implicit/summary.yaml" status) == ok ]] &&
  ok "light wall, implicit: runs" || { fail "light wall, implicit"; tail -5 "$work/li.log"; }
timeout 300 "$root/run" "$scene" --out "$work/light_capped" "${light[@]}" \
  --set coupling.max_iterations=1 >"$work/lc.log" 2>&1
rc=$?
if [[ $rc -ne 0 && $rc -ne 124 ]] && grep -q "implicit iterations diverged" "$work/lc.log" &&
   [[ $(value "$work/light_capped/summary.yaml" status) == failed ]]; then
  ok "light wall, implicit capped at 1 iteration: fails (exit $rc), reported as diverged"
else fail "light wall, implicit capped: exit $rc"; tail -5 "$work/lc.log"; fi

# 3b. The Robin condition (coupling.robin, explicit): urine's viscosity, the wall at the fluid's
# density, 2 ms. The plain explicit scheme fails there (the added mass); the Robin one runs,
# converges in the step (0.05 and 0.025 ms: measured 0.02% apart, bound 1%) to within 5% of the
# implicit scheme at 0.05 ms (measured 3.3%: the implicit's own tolerance and step, 2.4% between
# its 0.1 and 0.05 ms runs). At 10 P (Robin number 0.26) it is refused: the wall would leak.
urine=(--set fluid.viscosity=0.01P --set time.end=2ms)
timeout 300 "$root/run" "$scene" --out "$work/urine_plain" "${urine[@]}" \
  --set "coupling={scheme: explicit, substeps: auto}" >"$work/up.log" 2>&1
rc=$?
if [[ $rc -ne 0 && $rc -ne 124 ]] && grep -q "added-mass instability" "$work/up.log"; then
  ok "urine, explicit: fails (exit $rc), the added-mass instability"
else fail "urine, explicit: exit $rc"; tail -3 "$work/up.log"; fi
for dt in 0.05 0.025; do
  timeout 300 "$root/run" "$scene" --out "$work/robin_$dt" "${urine[@]}" --set time.fluid_dt=${dt}ms \
    --set "coupling={scheme: explicit, substeps: auto, robin: 1}" >"$work/robin_$dt.log" 2>&1 ||
    { fail "urine, explicit Robin at $dt ms"; tail -3 "$work/robin_$dt.log"; }
done
timeout 300 "$root/run" "$scene" --out "$work/urine_implicit" "${urine[@]}" \
  --set time.fluid_dt=0.05ms >"$work/ui.log" 2>&1 || { fail "urine, implicit"; tail -3 "$work/ui.log"; }
if "$py" - "$work/robin_0.05/summary.yaml" "$work/robin_0.025/summary.yaml" \
   "$work/urine_implicit/summary.yaml" <<'PYEOF'
import sys, yaml
mid = [yaml.safe_load(open(f))['results']['outer_radial_displacement_mid'] for f in sys.argv[1:]]
steps, implicit = abs(mid[0] / mid[1] - 1), abs(mid[1] / mid[2] - 1)
print('  mid displacement %.5e (0.05 ms) %.5e (0.025 ms), implicit %.5e: %.2f%%, %.2f%%'
      % (mid[0], mid[1], mid[2], 100 * steps, 100 * implicit))
sys.exit(0 if steps < 0.01 and implicit < 0.05 else 1)
PYEOF
then ok "urine, explicit Robin: converged in the step and within 5% of the implicit scheme"
else fail "urine, explicit Robin against the implicit scheme"; fi
timeout 300 "$root/run" "$scene" --out "$work/robin_viscous" \
  --set "coupling={scheme: explicit, substeps: auto, robin: 1}" >"$work/rv.log" 2>&1
rc=$?
if [[ $rc -ne 0 && $rc -ne 124 ]] && grep -q "Robin number 0.26" "$work/rv.log"; then
  ok "10 P, explicit Robin: refused (exit $rc), the Robin number named"
else fail "10 P, explicit Robin: exit $rc"; tail -3 "$work/rv.log"; fi

# 4. Ranks (test 5): fluid 1, 2, 4 with the solid on 1 and 2 threads give the same results to
# 1e-6 relative. The explicit scheme on a wall 20x the fluid's density (stable, and no
# iteration count that round-off could change) with the pressure at 1e-12 and the forcing at
# 1e-8: what remains is the solvers' tolerances. Compared: the flow's speed and energy, the
# wall's strain, stress and energy, the force on it (its components over its largest); not the
# residual-like figures (divergence, energy imbalance), which are round-off by design.
tight=(--set time.end=0.3ms --set "coupling={scheme: explicit, substeps: auto}"
       --set solid.material.density=20g/cm3 --set fluid.pressure_solver.tolerance=1e-12
       --set fluid.immersed_boundary.tolerance=1e-8 --set fluid.immersed_boundary.max_iterations=300)
for cfg in "1 1" "2 1" "4 1" "1 2" "4 2"; do
  read -r nf nt <<<"$cfg"
  timeout 300 "$root/run" "$scene" --out "$work/ranks_${nf}_$nt" --np-fluid "$nf" \
    --set fluid.ranks="$nf" --set solid.threads="$nt" "${tight[@]}" >"$work/ranks.log" 2>&1 ||
    { fail "ranks: fluid $nf, solid threads $nt: exit $?"; tail -3 "$work/ranks.log"; }
done
if out=$("$py" - "$work" <<'PYEOF'
import sys, yaml
work = sys.argv[1]
keys = ['max_velocity', 'kinetic_energy', 'kinetic_energy_final', 'max_equivalent_strain',
        'max_von_mises']
base = yaml.safe_load(open(f'{work}/ranks_1_1/summary.yaml'))['results']
worst = 0.0
for cfg in ['2_1', '4_1', '1_2', '4_2']:
    r = yaml.safe_load(open(f'{work}/ranks_{cfg}/summary.yaml'))['results']
    for k in keys:
        worst = max(worst, abs(r[k] - base[k]) / abs(base[k]))
    f = [base['force_on_wall_' + c] for c in 'xyz']
    scale = max(abs(v) for v in f)
    for c in 'xyz':
        worst = max(worst, abs(r['force_on_wall_' + c] - base['force_on_wall_' + c]) / scale)
print('%.2e' % worst)
sys.exit(0 if worst < 1e-6 else 1)
PYEOF
); then ok "ranks 1/2/4 x threads 1/2: largest relative difference $out (< 1e-6)"
else fail "ranks: largest relative difference $out"; fi

# 5. SIGKILL either side.
for victim in solid fluid; do
  other=fluid; [[ $victim == fluid ]] && other=solid
  out=$work/kill_$victim
  "$root/run" "$scene" --out "$out" --set time.end=1s >"$out.log" 2>&1 &
  job=$!
  for _ in $(seq 100); do [[ -f $out/series.csv && -f $out/solid_series.csv ]] && break; sleep 0.2; done
  sleep 1
  pid=$(pgrep -f "^$build/$victim/$victim $scene" | head -1)
  if [[ -z $pid ]]; then fail "kill $victim: no process"; kill "$job" 2>/dev/null; continue; fi
  t0=$(date +%s.%N)
  kill -9 "$pid"
  for _ in $(seq 150); do kill -0 "$job" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$job" 2>/dev/null; then
    fail "kill $victim: the $other still runs after 15 s"; pkill -9 -f "$scene" ; wait "$job"
    continue
  fi
  wait "$job"; rc=$?
  took=$("$py" -c "import time; print('%.1f' % (time.time() - $t0))")
  if [[ $rc -ne 0 ]] && grep -q "$other: error: stopped by the launcher: the partner program, the $victim" "$out.log" &&
     "$py" -c "import sys; sys.exit(0 if $took <= 10 else 1)" &&
     [[ $(value "$out/summary.yaml" status) == failed ]]; then
    ok "kill -9 $victim: the $other exits $rc after $took s naming it; summary failed"
  else fail "kill -9 $victim: exit $rc after $took s"; tail -5 "$out.log"; fi
done
[[ $fails -eq 0 ]] && echo "all passed" || { echo "$fails failed"; exit 1; }
