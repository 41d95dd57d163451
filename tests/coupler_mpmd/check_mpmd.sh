#!/usr/bin/env bash
# The coupler over MPMD, launched as the executables are. Start-up: two programs find each
# other; a different scene, one program alone, or two of one role each fail with their one line
# and a non-zero status on every rank. Routing: 1-3 fluid ranks against 1-2 solid ranks, points
# crossing sub-domains; a point outside fails both. Nothing hangs (each launch: 30 s timeout).
# Usage: check_mpmd.sh MPIEXEC PARTNER_PROBE ROUTER_PROBE
set -u
mpiexec=$1 probe=$2 router=$3
launch=("$mpiexec" -q --oversubscribe --allow-run-as-root)
fails=0
expect() {  # expect NAME RC_WANTED(0|nonzero) PATTERN -- command...
  local name=$1 want=$2 pattern=$3
  shift 4
  local out rc
  out=$(timeout 30 "$@" 2>&1)
  rc=$?
  if [[ $rc -eq 124 ]]; then
    echo "FAIL $name: hung (killed after 30 s)"; fails=$((fails + 1)); return
  fi
  if [[ $want == 0 && $rc -ne 0 ]] || [[ $want != 0 && $rc -eq 0 ]]; then
    echo "FAIL $name: exit $rc"; echo "$out"; fails=$((fails + 1)); return
  fi
  if ! grep -qF -- "$pattern" <<<"$out"; then
    echo "FAIL $name: no '$pattern' in:"; echo "$out"; fails=$((fails + 1)); return
  fi
  echo "ok   $name"
}
expect "2 fluid ranks and 1 solid rank" 0 "solid: partner on 2 rank(s)" -- \
  "${launch[@]}" -np 2 "$probe" fluid 0123abcd : -np 1 "$probe" solid 0123abcd
expect "the fluid sees the solid's one rank" 0 "fluid: partner on 1 rank(s)" -- \
  "${launch[@]}" -np 2 "$probe" fluid 0123abcd : -np 1 "$probe" solid 0123abcd
expect "the solid launched first" 0 "fluid: partner on 1 rank(s)" -- \
  "${launch[@]}" -np 1 "$probe" solid 0123abcd : -np 2 "$probe" fluid 0123abcd
expect "different scenes" nonzero \
  "coupler: the fluid read scene 0123abcd, the solid scene 99999999: both must run the same" -- \
  "${launch[@]}" -np 2 "$probe" fluid 0123abcd : -np 1 "$probe" solid 99999999
expect "one program alone" nonzero "launched in a job of 1 program(s)" -- \
  "${launch[@]}" -np 2 "$probe" fluid 0123abcd
expect "two fluids" nonzero "both programs of the job run the fluid" -- \
  "${launch[@]}" -np 1 "$probe" fluid 0123abcd : -np 1 "$probe" fluid 0123abcd
for nf in 1 2 3; do
  for ns in 1 2; do
    expect "routing, $nf fluid / $ns solid ranks" 0 "solid: round 2: forces back in order: yes" -- \
      "${launch[@]}" -np $nf "$router" fluid : -np $ns "$router" solid
  done
done
expect "a point outside the fluid" nonzero "coupler: IB point 1 at (9, 0.11, 0.23) cm lies outside" -- \
  "${launch[@]}" -np 2 "$router" fluid : -np 2 "$router" solid outside
expect "the fluid fails with it" nonzero "fluid: error: coupler: the solid sent an IB point outside" -- \
  "${launch[@]}" -np 2 "$router" fluid : -np 2 "$router" solid outside
[[ $fails -eq 0 ]] && echo "all passed" || { echo "$fails failed"; exit 1; }
