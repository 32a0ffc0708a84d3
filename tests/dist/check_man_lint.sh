#!/usr/bin/env bash
# The man page renders without a single warning in groff (-ww: all warnings) and mandoc
# (-T lint, style messages included). Skips (77) when neither is installed.
# Usage: check_man_lint.sh MANPAGE
set -u
man=$1
ran=0 fail=0
if command -v groff >/dev/null; then
  ran=1
  out=$(groff -man -ww -z "$man" 2>&1)
  if [[ -n $out ]]; then echo "groff -man -ww -z:"; echo "$out"; fail=1; fi
else
  echo "groff is not installed (apt-get install groff)"
fi
if command -v mandoc >/dev/null; then
  ran=1
  out=$(mandoc -T lint "$man" 2>&1)
  if [[ -n $out ]]; then echo "mandoc -T lint:"; echo "$out"; fail=1; fi
else
  echo "mandoc is not installed (apt-get install mandoc)"
fi
if [[ $ran == 0 ]]; then echo "skipped"; exit 77; fi
[[ $fail == 0 ]] && echo "man page: clean"
exit $fail
