# What check_fish.sh and check_zsh.sh share (sourced by both): the setup, the queries that every
# subcommand and option of `rotkit __commands` must complete, and the checks of what the shell
# offered. Each script writes "QUERY<TAB>candidate" lines to $tmp/got in its own shell.

# start_completion_check SHELL ROTKIT COMPLETIONS_DIR: exits 77 (skipped) when SHELL is not
# installed; sets bin, dir, listing, tmp (removed at exit, holding poses.csv and poses.json) and
# queries (one for each subcommand and option, and those of check_common_completions).
start_completion_check() {
  shell=$1
  bin=$2
  dir=$(cd "$3" && pwd)
  if ! command -v "$shell" >/dev/null; then
    echo "$shell is not installed: skipped (apt-get install $shell)"
    exit 77
  fi
  listing=$("$bin" __commands) || exit 1
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  touch "$tmp/poses.csv" "$tmp/poses.json"
  queries=()
  local type a b c pre
  while IFS=$'\t' read -r type a b c _; do
    case $type in
      command) queries+=("rotkit " "rotkit ${a:0:2}" "rotkit help ") ;;
      option)
        [[ $a == - ]] && pre="rotkit " || pre="rotkit $a "
        [[ $c != - ]] && queries+=("$pre--")
        [[ $b != - ]] && queries+=("$pre-")
        ;;
    esac
  done <<<"$listing"
  queries+=("rotkit conv" "rotkit convert --to euler:ZY" "rotkit convert --to euler:ZYX:"
    "rotkit convert --to " "rotkit convert --format " "rotkit show --format "
    "rotkit show euler:ZYX:d" "rotkit help sh" "rotkit convert -i $tmp/po")
  fail=0
}

candidates() { awk -F'\t' -v q="$1" '$1 == q { print $2 }' "$tmp/got"; }
expect() {  # expect "WANT..." QUERY
  local w got
  got=$(candidates "$2")
  for w in $1; do
    grep -qxF -- "$w" <<<"$got" || { echo "FAIL: '$2' does not offer '$w': $(echo $got)"; fail=1; }
  done
}
# exactly "WANT..." QUERY: the candidates are exactly these. $candidates_sort is the sort option
# for the candidates (zsh logs a match once for each compadd call that adds it: -u).
exactly() {
  local got want
  got=$(candidates "$2" | sort ${candidates_sort:-} | tr '\n' ' ')
  want=$(tr ' ' '\n' <<<"$1" | grep . | sort | tr '\n' ' ')
  [[ $got == "$want" ]] || { echo "FAIL: '$2' offers '$got', expected '$want'"; fail=1; }
}

# Every subcommand and option completes; subcommand names, representations and formats.
check_common_completions() {
  local type a b c pre seq
  while IFS=$'\t' read -r type a b c _; do
    case $type in
      command) expect "$a" "rotkit "; expect "$a" "rotkit ${a:0:2}"; expect "$a" "rotkit help " ;;
      option)
        [[ $a == - ]] && pre="rotkit " || pre="rotkit $a "
        [[ $c != - ]] && expect "$c" "$pre--"
        [[ $b != - ]] && expect "$b" "$pre-"
        ;;
    esac
  done <<<"$listing"
  exactly "convert" "rotkit conv"
  exactly "euler:ZYX euler:ZYX:deg euler:ZYZ euler:ZYZ:deg" "rotkit convert --to euler:ZY"
  exactly "euler:ZYX:deg euler:ZYX:rad euler:ZYX:passive euler:ZYX:inv" "rotkit convert --to euler:ZYX:"
  for seq in XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz; do
    expect "euler:$seq euler:$seq:deg" "rotkit convert --to "
  done
  exactly "csv tsv ssv json jsonl text" "rotkit convert --format "
  exactly "text json" "rotkit show --format "
  exactly "show" "rotkit help sh"
}

finish_completion_check() {
  [[ $fail == 0 ]] && echo "$shell completion: ok"
  exit $fail
}
