#!/usr/bin/env bash
# Runs every example of the man page and compares its output with the page. In .EX/.EE
# blocks, a line "$ COMMAND" is run with bash in the source directory (rotkit on PATH) and the
# lines after it, up to the next "$ " or .EE, are its expected standard output
# (example_checks.sh).
# Usage: check_man_examples.sh ROTKIT MANPAGE SOURCE_DIR
set -u
# shellcheck source-path=SCRIPTDIR source=example_checks.sh
source "$(dirname "$0")/example_checks.sh"
man=$2
src=$3
start_example_check "$1"
# Splits the examples into $tmp/N.cmd and $tmp/N.out, roff escapes undone.
awk -v dir="$tmp" '
  function plain(s) { gsub(/\\-/, "-", s); gsub(/\\&/, "", s); gsub(/\\e/, "\\", s); return s }
  /^\.EX/ { inside = 1; next }
  /^\.EE/ { inside = 0; next }
  inside && /^\$ / { n++; print plain(substr($0, 3)) > (dir "/" n ".cmd"); printf "" > (dir "/" n ".out"); next }
  inside && n { print plain($0) >> (dir "/" n ".out") }
' "$man"
count=$(ls "$tmp"/*.cmd 2>/dev/null | wc -l)
if [[ $count == 0 ]]; then echo "FAIL: no examples in $man"; exit 1; fi
for cmd in "$tmp"/*.cmd; do
  run_example "$src" "$(cat "$cmd")" "${cmd%.cmd}.out" "the man page"
done
[[ $fail == 0 ]] && echo "$count man page examples: ok"
exit $fail
