#!/usr/bin/env bash
# Runs every example of the man page and compares its output with the page. In .EX/.EE
# blocks, a line "$ COMMAND" is run with bash in the source directory (rotkit on PATH) and the
# lines after it, up to the next "$ " or .EE, are its expected standard output.
# Usage: check_man_examples.sh ROTKIT MANPAGE SOURCE_DIR
set -u
bin=$1
man=$2
src=$3
export PATH="$(cd "$(dirname "$bin")" && pwd):$PATH"
export NO_COLOR=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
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
fail=0
for cmd in "$tmp"/*.cmd; do
  want=${cmd%.cmd}.out
  # stderr goes to the test log; rotkit exits 0 when head closes the pipe early.
  if ! (cd "$src" && bash -o pipefail -c "$(cat "$cmd")" >"$tmp/got"); then
    echo "FAIL: the example '$(cat "$cmd")' fails"
    fail=1
  fi
  if ! diff -u "$want" "$tmp/got" >"$tmp/diff"; then
    echo "FAIL: the example '$(cat "$cmd")' prints (+) not what the man page shows (-):"
    cat "$tmp/diff"
    fail=1
  fi
done
[[ $fail == 0 ]] && echo "$count man page examples: ok"
exit $fail
