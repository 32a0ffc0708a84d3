#!/usr/bin/env bash
# The bash completion, tested in bash: sources the generated rotkit.bash and calls _rotkit with
# COMP_WORDS / COMP_CWORD split the way bash splits them (at ':' and '='). Every subcommand and
# every option that `rotkit __commands` lists must complete.
# Usage: check_bash.sh ROTKIT COMPLETIONS_DIR
set -u
bin=$1
dir=$(cd "$2" && pwd)
source "$dir/rotkit.bash" || exit 1
COMP_WORDBREAKS=$' \t\n"\'><=;|&(:'
fail=0
# complete WORD... : the words of the line, the last one being completed.
complete_words() {
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  _rotkit
  printf '%s\n' "${COMPREPLY[@]}"
}
# expect "WANT..." WORD... : each of WANT must be among the completions.
expect() {
  local want=$1 got w
  shift
  got=$(complete_words "$@")
  for w in $want; do
    if ! grep -qxF -- "$w" <<<"$got"; then
      echo "FAIL: '$*' does not offer '$w'; it offers: $(echo $got)"
      fail=1
    fi
  done
}
# exactly "WANT" WORD...
exactly() {
  local want=$1 got
  shift
  got=$(complete_words "$@" | sort | tr '\n' ' ')
  want=$(tr ' ' '\n' <<<"$want" | sort | tr '\n' ' ')
  if [[ $got != "$want" ]]; then
    echo "FAIL: '$*' offers '$got', expected '$want'"
    fail=1
  fi
}

listing=$("$bin" __commands) || exit 1
while IFS=$'\t' read -r type a b c _; do
  case $type in
    command)
      expect "$a" rotkit ''
      expect "$a" rotkit "${a:0:2}"
      expect "$a" rotkit help ''
      ;;
    option)
      [[ $a == - ]] && words=(rotkit) || words=(rotkit "$a")
      [[ $c != - ]] && expect "$c" "${words[@]}" --
      [[ $b != - ]] && expect "$b" "${words[@]}" -
      ;;
  esac
done <<<"$listing"

exactly "convert" rotkit conv
exactly "ZYX ZYX:deg ZYZ ZYZ:deg" rotkit convert --to euler : ZY
exactly "deg rad passive inv" rotkit convert --to euler : ZYX :
exactly "passive" rotkit convert -f euler : ZYX : deg : pa
exactly "quat quat:xyzw quat:jpl quat:jpl:wxyz" rotkit convert --from = qua
expect "quat matrix rotvec axis-angle mrp pose transform euler:XYZ euler:zyz:deg" rotkit convert --to ''
for seq in XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz; do
  expect "euler:$seq euler:$seq:deg" rotkit convert --to ''
done
exactly "csv tsv ssv json jsonl text" rotkit convert --format ''
exactly "json jsonl" rotkit convert -F js
exactly "auto csv semicolon tsv ssv json jsonl" rotkit convert --input-format ''
exactly "text json" rotkit show --format ''
exactly "deg=" rotkit show euler : ZYX : d
exactly "show" rotkit help sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
touch "$tmp/poses.csv" "$tmp/poses.json"
exactly "$tmp/poses.csv $tmp/poses.json" rotkit convert -i "$tmp/po"
exactly "$tmp/poses.csv" rotkit convert --input "$tmp/poses.c"
exactly "" rotkit random 3 --seed ''
[[ $fail == 0 ]] && echo "bash completion: ok"
exit $fail
