#!/usr/bin/env bash
# Runs every example of README.md and compares its output with the README. Convention:
#   - examples are in ```sh fenced blocks; in such a block a line that starts with "$ " is a
#     command, and the lines after it, up to the next "$ " line or the closing ```, are its
#     expected standard output, exactly (use "| head -N" in the command to show the first
#     lines of a long output);
#   - a command line that ends with a backslash goes on on the next line (shell continuation);
#   - commands run one by one with bash -o pipefail in the source directory (for samples/),
#     rotkit first on PATH, stdin /dev/null; they write no files (pipes only); stderr goes to
#     the test log, and a command must exit with status 0 (put "| head" where it closes the
#     pipe of rotkit, which exits 0 then, not of a tool that would fail on a closed pipe);
#   - blocks that are not run: the Quick start (between <!-- quickstart:begin --> and
#     <!-- quickstart:end -->, which .ci/run runs), and a ```sh block right after a line
#     <!-- not run: REASON --> (commands that install, build or take long). Any other ```sh
#     block without a "$ " command is an error, so that no example goes unchecked.
# Usage: check_readme_examples.sh ROTKIT README SOURCE_DIR
set -u
# shellcheck source-path=SCRIPTDIR source=example_checks.sh
source "$(dirname "$0")/example_checks.sh"
readme=$2
src=$3
start_example_check "$1"
mkdir "$tmp/ex"
# Splits the examples into $tmp/ex/N.cmd and N.out; a line "BAD <line>" on stdout for each
# unmarked block without a command.
awk -v dir="$tmp/ex" '
  /<!-- quickstart:begin -->/ { quick = 1 }
  /<!-- quickstart:end -->/ { quick = 0 }
  !inside && /^```sh[[:space:]]*$/ {
    inside = 1; skip = quick || notrun; cmds = 0; start = NR; cont = 0; notrun = 0; next
  }
  !inside && /^<!-- not run: .*-->[[:space:]]*$/ { notrun = 1; next }
  !inside && /^```/ { inside = 2; next }
  !inside { if ($0 !~ /^[[:space:]]*$/) notrun = 0; next }
  inside && /^```[[:space:]]*$/ {
    if (inside == 1 && !skip && cmds == 0) print "BAD " start
    inside = 0; next
  }
  inside != 1 || skip { next }
  cont { print $0 >> (dir "/" n ".cmd"); cont = /\\$/; next }
  /^\$ / {
    n++; cmds++
    print substr($0, 3) > (dir "/" n ".cmd"); printf "" > (dir "/" n ".out")
    cont = /\\$/; next
  }
  cmds { print $0 >> (dir "/" n ".out"); next }
  { print "BAD " start; skip = 1 }
' "$readme" >"$tmp/bad"
while read -r _ line; do
  echo "FAIL: $readme:$line: a \`\`\`sh block with text that is not a \"\$ \" command or its output;"
  echo "      write examples as \"\$ COMMAND\" then the output, or put <!-- not run: REASON --> before it"
  fail=1
done <"$tmp/bad"
count=$(find "$tmp/ex" -name '*.cmd' | wc -l)
if [[ $count == 0 ]]; then echo "FAIL: no examples in $readme"; exit 1; fi
for ((i = 1; i <= count; i++)); do
  run_example "$src" "$(cat "$tmp/ex/$i.cmd")" "$tmp/ex/$i.out" "README.md"
done
[[ $fail == 0 ]] && echo "$count README examples: ok"
exit $fail
