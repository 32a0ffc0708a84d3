#!/usr/bin/env bash
# Runs the examples that every subcommand's --help prints and compares their output with the
# help text. Convention of the "Examples:" section (src/cli/<subcommand>.cpp):
#   - it starts at the line "Examples:" and ends at the first empty or unindented line;
#   - a line indented by two spaces is a command, run with bash -o pipefail, rotkit on PATH;
#   - the lines below it indented by more (six spaces) are its expected standard output, with
#     that indentation removed; a note at the end of such a line, two or more spaces then
#     "(...)", explains the output and is not part of it;
#   - a command without output lines is run for its exit status only (it must be 0);
#   - a command that starts with "tail -f" follows a growing file and never ends: it runs for
#     two seconds, must still be running then and must have printed something by then (rows
#     come out as samples arrive).
# Each subcommand's examples run in a fresh folder holding the files of SAMPLES_DIR (e.g.
# trajectory_tum.txt, camera_times.txt), a link samples -> SAMPLES_DIR (for samples/...), and
# the files of FIXTURES_DIR/<subcommand>/ (keyframes.csv, points.csv, ...), which win.
# Every subcommand but help must have examples.
# Usage: check_help_examples.sh ROTKIT FIXTURES_DIR SAMPLES_DIR
set -u
bin=$1
fixtures=$(cd "$2" && pwd)
samples=$(cd "$3" && pwd)
export PATH="$(cd "$(dirname "$bin")" && pwd):$PATH"
export NO_COLOR=1
unset ROTKIT_THREADS
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
commands=$(rotkit __commands | awk -F'\t' '$1 == "command" && $2 != "help" { print $2 }')
if [[ -z $commands ]]; then echo "FAIL: rotkit __commands lists no subcommands"; exit 1; fi
fail=0
total=0
for sub in $commands; do
  dir=$tmp/run/$sub
  mkdir -p "$dir/.examples"
  find "$samples" -maxdepth 1 -type f ! -name '*.py' -exec cp {} "$dir/" \;
  ln -s "$samples" "$dir/samples"
  [[ -d $fixtures/$sub ]] && cp -R "$fixtures/$sub/." "$dir/"
  if ! rotkit "$sub" --help >"$tmp/$sub.help"; then
    echo "FAIL: rotkit $sub --help fails"
    fail=1
    continue
  fi
  # Splits the examples into .examples/N.cmd and .examples/N.out.
  awk -v dir="$dir/.examples" '
    /^Examples:$/ { inside = 1; next }
    inside && !/^  / { inside = 0 }
    !inside { next }
    /^  [^ ]/ { n++; print substr($0, 3) > (dir "/" n ".cmd"); printf "" > (dir "/" n ".out"); next }
    n {
      line = $0
      sub(/^      /, "", line)
      sub(/  +\([^()]*\)$/, "", line)
      print line >> (dir "/" n ".out")
    }
  ' "$tmp/$sub.help"
  count=$(find "$dir/.examples" -name '*.cmd' | wc -l)
  if [[ $count == 0 ]]; then
    echo "FAIL: rotkit $sub --help shows no examples"
    fail=1
    continue
  fi
  total=$((total + count))
  for ((i = 1; i <= count; i++)); do
    cmd=$(cat "$dir/.examples/$i.cmd")
    want=$dir/.examples/$i.out
    got=$tmp/got
    if [[ $cmd == "tail -f "* ]]; then
      (cd "$dir" && timeout 2 bash -o pipefail -c "$cmd" </dev/null >"$got" 2>"$tmp/err")
      status=$?
      if [[ $status != 124 || ! -s $got ]]; then
        echo "FAIL: rotkit $sub --help: '$cmd' (status $status, $(wc -l <"$got") lines" \
          "in two seconds; expected still running, with output)"
        cat "$tmp/err"
        fail=1
      fi
      continue
    fi
    (cd "$dir" && timeout 60 bash -o pipefail -c "$cmd" </dev/null >"$got" 2>"$tmp/err")
    status=$?
    if [[ $status != 0 ]]; then
      echo "FAIL: rotkit $sub --help: '$cmd' exits with status $status:"
      cat "$tmp/err"
      fail=1
      continue
    fi
    if [[ -s $want ]] && ! diff -u "$want" "$got" >"$tmp/diff"; then
      echo "FAIL: rotkit $sub --help: '$cmd' prints (+) not what the help shows (-):"
      cat "$tmp/diff"
      fail=1
    fi
  done
done
[[ $fail == 0 ]] && echo "$total --help examples: ok"
exit $fail
