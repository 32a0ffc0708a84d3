#!/usr/bin/env bash
# The fish completion, tested in fish with `complete -C LINE`. Every subcommand and every option
# that `rotkit __commands` lists must complete. Skips (77) when fish is not installed.
# Usage: check_fish.sh ROTKIT COMPLETIONS_DIR
set -u
bin=$1
dir=$(cd "$2" && pwd)
if ! command -v fish >/dev/null; then
  echo "fish is not installed: skipped (apt-get install fish)"
  exit 77
fi
listing=$("$bin" __commands) || exit 1
# Runs every query in one fish: prints "QUERY<TAB>candidate" lines.
queries=()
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
  "rotkit convert --to " "rotkit convert --to=qua" "rotkit convert --format "
  "rotkit show --format " "rotkit show euler:ZYX:d" "rotkit help sh" "rotkit random 3 --seed ")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
touch "$tmp/poses.csv" "$tmp/poses.json"
queries+=("rotkit convert -i $tmp/po")
printf '%s\n' "${queries[@]}" >"$tmp/queries"
# shellcheck disable=SC2016
fish --no-config -c "source $dir/rotkit.fish; or exit 1
while read -l q
  for c in (complete -C \"\$q\")
    printf '%s\t%s\n' \"\$q\" (string split -f1 \t -- \$c)
  end
end <$tmp/queries" >"$tmp/got" || { echo "fish failed"; exit 1; }
fail=0
candidates() { awk -F'\t' -v q="$1" '$1 == q { print $2 }' "$tmp/got"; }
expect() {  # expect "WANT..." QUERY
  local w got
  got=$(candidates "$2")
  for w in $1; do
    grep -qxF -- "$w" <<<"$got" || { echo "FAIL: '$2' does not offer '$w': $(echo $got)"; fail=1; }
  done
}
exactly() {
  local got want
  got=$(candidates "$2" | sort | tr '\n' ' ')
  want=$(tr ' ' '\n' <<<"$1" | grep . | sort | tr '\n' ' ')
  [[ $got == "$want" ]] || { echo "FAIL: '$2' offers '$got', expected '$want'"; fail=1; }
}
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
exactly "--to=quat --to=quat:xyzw --to=quat:jpl --to=quat:jpl:wxyz" "rotkit convert --to=qua"
exactly "csv tsv ssv json jsonl text" "rotkit convert --format "
exactly "text json" "rotkit show --format "
exactly "euler:ZYX:deg=" "rotkit show euler:ZYX:d"
exactly "show" "rotkit help sh"
exactly "" "rotkit random 3 --seed "
exactly "$tmp/poses.csv $tmp/poses.json" "rotkit convert -i $tmp/po"
[[ $fail == 0 ]] && echo "fish completion: ok"
exit $fail
