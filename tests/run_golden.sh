#!/usr/bin/env bash
# Runs one golden case: tests/golden/<subcommand>/<case>/ holds
#   cmd        one shell command line, run in the case folder with rotkit on PATH
#   stdin      optional standard input (otherwise stdin is /dev/null)
#   expout     expected standard output (byte for byte)
#   experr     optional expected standard error (byte for byte; absent means "must be empty")
#   expstatus  optional expected exit status (absent means 0)
set -u
bin=$1
case_dir=$2
cd "$case_dir" || exit 2
export PATH="$(dirname "$bin"):$PATH"
export NO_COLOR=1
unset ROTKIT_THREADS
stdin=/dev/null
[[ -f stdin ]] && stdin=stdin
out=$(mktemp)
err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
bash -c "$(cat cmd)" <"$stdin" >"$out" 2>"$err"
status=$?
want_status=0
[[ -f expstatus ]] && want_status=$(cat expstatus)
fail=0
if [[ $status != "$want_status" ]]; then
  echo "exit status $status, expected $want_status"
  fail=1
fi
if ! diff -u expout "$out"; then
  echo "stdout differs (above: - expected, + actual)"
  fail=1
fi
if [[ -f experr ]]; then
  if ! diff -u experr "$err"; then echo "stderr differs"; fail=1; fi
elif [[ -s $err ]]; then
  echo "unexpected stderr:"
  cat "$err"
  fail=1
fi
exit $fail
