# What check_man_examples.sh and check_readme_examples.sh share (sourced by both): the setup and
# the run of one example against the output the document shows.

# start_example_check ROTKIT: rotkit first on PATH, no colour, ROTKIT_THREADS unset; sets tmp
# (removed at exit) and fail=0.
start_example_check() {
  PATH="$(cd "$(dirname "$1")" && pwd):$PATH"
  export PATH NO_COLOR=1
  unset ROTKIT_THREADS
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  fail=0
}

# run_example SOURCE_DIR COMMAND EXPECTED_FILE DOCUMENT: runs COMMAND with bash -o pipefail in
# SOURCE_DIR, stdin /dev/null, stderr to the test log. It must exit with status 0 (rotkit exits 0
# when head closes the pipe early) and print exactly EXPECTED_FILE; else fail=1, with the diff.
run_example() {
  if ! (cd "$1" && timeout 120 bash -o pipefail -c "$2" </dev/null >"$tmp/got"); then
    echo "FAIL: the example '$2' fails"
    fail=1
  fi
  if ! diff -u "$3" "$tmp/got" >"$tmp/diff"; then
    echo "FAIL: the example '$2' prints (+) not what $4 shows (-):"
    cat "$tmp/diff"
    fail=1
  fi
}
