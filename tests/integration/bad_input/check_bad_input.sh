#!/usr/bin/env bash
# Every scene in the directory is bad input. Each must make the executable exit with status 2,
# print one line "...: error: ..." containing the text of the scene's "# expect:" comment, and
# leave a summary.yaml with status: failed and that error. The first argument is the command
# (split on spaces: "mpirun -np 2 fluid" for the fluid).
set -u
solid="$1"; dir="$2"; out="$3"
fail=0; n=0
for scene in "$dir"/*.yaml; do
  n=$((n + 1))
  name=$(basename "$scene" .yaml)
  expect=$(sed -n 's/^# expect: //p' "$scene")
  rm -rf "$out/$name"; mkdir -p "$out/$name"
  # shellcheck disable=SC2086
  timeout 60 $solid "$scene" --out "$out/$name" > /dev/null 2> "$out/$name/stderr.txt"
  status=$?
  errors=$(grep -c "error:" "$out/$name/stderr.txt")
  line=$(grep "error:" "$out/$name/stderr.txt" | head -1)
  problem=""
  [ "$status" -eq 2 ] || problem="exit status $status, expected 2"
  [ "$errors" -eq 1 ] || problem="$problem; $errors error lines, expected 1"
  [[ "$line" == *"$expect"* ]] || problem="$problem; message lacks '$expect'"
  grep -q "^status: failed" "$out/$name/summary.yaml" 2>/dev/null || problem="$problem; summary.yaml does not say failed"
  if [ -n "$problem" ]; then
    echo "FAIL $name: $problem"; echo "     $line"; fail=$((fail + 1))
  else
    echo "ok   $name: $line"
  fi
done
echo "$((n - fail)) passed, $fail failed"
[ "$fail" -eq 0 ]
