#!/usr/bin/env bash
# The README's "Beyond one machine" recipes, run with GNU parallel on this machine, compared
# byte for byte with one rotkit process:
#   1. one big file (ROWS rows, default 200k; a header named in --columns) cut into blocks by
#      parallel --pipe --header 1 --keep-order, each block converted with --no-header, the
#      header written once; in every output format whose blocks join (all but json);
#   2. the same file without its header (--header-lines 0, --columns by index);
#   3. many files, one job each: parallel --sshlogin : rotkit integrate -i {} ">" {.}.q.csv.
# Exits 77 (skipped) when `parallel` is not installed.
# Usage: parallel_recipes.sh ROTKIT [ROWS]
set -euo pipefail
bin=$1
rows=${2:-200000}
if ! command -v parallel >/dev/null; then
  echo "SKIP: GNU parallel is not installed (Debian: apt-get install parallel)"
  exit 77
fi
export PATH="$(cd "$(dirname "$bin")" && pwd):$PATH"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
fail=0
# --block is small here (64M in the README) so that 200k rows (9 MB) make several blocks
# (fewer rows: smaller blocks).
block=2M
((rows >= 200000)) || block=256K
par() { parallel --will-cite -j 2 --keep-order --block "$block" "$@"; }

# ROWS rows: a 19-digit time in ns, a label, a unit quaternion (qw qx qy qz), two extra fields.
awk -v rows="$rows" 'BEGIN {
  print "t_ns,label,qw,qx,qy,qz,temp";
  for (i = 0; i < rows; i++) {
    a = i * 0.001; b = i * 0.0007; c = i * 0.0003;
    w = cos(a) * cos(b); x = sin(a) * cos(c); y = sin(b) * cos(a); z = sin(c) * sin(a) + 0.1;
    n = sqrt(w * w + x * x + y * y + z * z);
    printf "1700000%012d,cam%d,%.17g,%.17g,%.17g,%.17g,%.3f\n", i * 5000000, i % 3, w / n, x / n, y / n, z / n, 20 + i % 7;
  }
}' > big.csv
[[ $(wc -l < big.csv) -eq $((rows + 1)) ]] || { echo "FAIL: the generated file has not $rows rows"; exit 1; }

compare() {  # NAME: single.out and split.out must be the same bytes
  if cmp -s single.out split.out; then
    echo "ok: $1 ($(wc -l < single.out) lines)"
  else
    echo "FAIL: $1: the parallel recipe's output differs from one process's:"
    diff single.out split.out | head -5
    fail=1
  fi
}

# --pipe reads a stream (the README's recipe); --pipepart -a FILE, its faster form for a file.
for format in csv ssv jsonl text; do
  args=(convert --columns qw,qx,qy,qz --to euler:ZYX:deg -F "$format")
  rotkit "${args[@]}" < big.csv > single.out
  {
    # The output's header line once (JSON Lines have none), then the blocks without it.
    [[ $format == jsonl ]] || head -n 2 big.csv | rotkit "${args[@]}" | head -n 1
    if [[ $format == csv ]]; then
      par --pipe --header 1 rotkit "${args[@]}" --no-header < big.csv
    else
      par --pipepart -a big.csv --header 1 rotkit "${args[@]}" --no-header
    fi
  } > split.out
  compare "one file with a header, --columns by name, -F $format"
done

tail -n +2 big.csv > noheader.csv
args=(convert --header-lines 0 --columns 3-6 --to rotvec)
rotkit "${args[@]}" < noheader.csv > single.out
par --pipe rotkit "${args[@]}" < noheader.csv > split.out
compare "one file without a header"

# Many files, one job per file on the hosts of --sshlogin (here ':', the local machine).
mkdir logs
for k in 1 2 3; do
  awk -v k="$k" 'BEGIN { print "t,wx,wy,wz"; for (i = 0; i < 2000; i++) printf "%.2f,%.4f,0.01,%.4f\n", i * 0.01, k * 0.1, 0.002 * i }' > "logs/flight$k.csv"
done
parallel --will-cite --sshlogin : rotkit integrate -i {} ">" {.}.q.csv ::: logs/*.csv
for f in logs/flight?.csv; do
  rotkit integrate -i "$f" > single.out
  cp "${f%.csv}.q.csv" split.out
  compare "--sshlogin : on $f"
done
exit $fail
