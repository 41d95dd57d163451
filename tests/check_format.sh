#!/usr/bin/env bash
# The formatting is checked by the tests (STYLE rule 14): every C++ file of the tree must be as
# clang-format (the root .clang-format) leaves it.
set -u
root="$1"
cd "$root" || exit 2
command -v clang-format >/dev/null || { echo "clang-format not installed"; exit 2; }
files=$(find common solid fluid coupler tests -name '*.cpp' -o -name '*.hpp' | sort)
bad=0
for f in $files; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "not formatted: $f (run: clang-format -i $f)"; bad=$((bad + 1))
  fi
done
n=$(echo "$files" | wc -w)
echo "$((n - bad)) passed, $bad failed"
[ "$bad" -eq 0 ]
