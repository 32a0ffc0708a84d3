#!/usr/bin/env bash
# The zsh completion, tested in zsh: loads _rotkit from fpath under compinit in an interactive
# zsh on a pseudo-terminal (zpty), types command lines followed by TAB and records what the
# completion offers (compadd is wrapped to log its matches). Every subcommand and every option
# that `rotkit __commands` lists must complete. Skips (77) when zsh is not installed.
# Usage: check_zsh.sh ROTKIT COMPLETIONS_DIR
set -u
bin=$1
dir=$(cd "$2" && pwd)
if ! command -v zsh >/dev/null; then
  echo "zsh is not installed: skipped (apt-get install zsh)"
  exit 77
fi
listing=$("$bin" __commands) || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
touch "$tmp/poses.csv" "$tmp/poses.json"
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
  "rotkit convert --to " "rotkit convert --format " "rotkit show --format "
  "rotkit show euler:ZYX:d" "rotkit help sh" "rotkit convert -i $tmp/po")
printf '%s\n' "${queries[@]}" | awk '!seen[$0]++' >"$tmp/queries"

# The driver: one interactive zsh; for each query, type it and TAB, wait until the completion
# has run (a comppostfuncs hook logs a marker), then clear the line with ^U. The line editor stays
# active throughout (no command runs between queries), and auto_list is off because zle discards
# keys typed ahead while it prints a completion list.
cat >"$tmp/driver.zsh" <<'ZSH'
zmodload zsh/zpty || exit 1
dir=$1 log=$2 queries=$3 got=$4
: >| $log
zpty z zsh -f -i || exit 1
zpty -w z "PS1=''; bindkey -e; unsetopt auto_list auto_menu list_beep; setopt no_beep; fpath=($dir \$fpath); autoload -U compinit; compinit -u -D; zstyle ':completion:*' menu no; LISTMAX=100000; compadd() { local -a __h; builtin compadd -O __h \"\$@\"; print -rl -- \$__h >> $log; builtin compadd \"\$@\"; }; __rotkit_mark() { print -r -- __completed__ >> $log; comppostfuncs+=(__rotkit_mark); }; comppostfuncs=(__rotkit_mark); [[ \$_comps[rotkit] == _rotkit ]] && print -r -- __loaded__ >> $log; print -r -- __ready__ >> $log"
wait_for() {
  local i
  for i in {1..1200}; do
    grep -qx -- "$1" $log 2>/dev/null && return 0
    sleep 0.05
  done
  return 1
}
wait_for __ready__ || { print "zsh did not start"; exit 1; }
grep -qx __loaded__ $log || { print "compinit did not register _rotkit for rotkit"; exit 1; }
: >| $got
while IFS= read -r q; do
  : >| $log
  zpty -w -n z "$q"$'\t'
  if ! wait_for __completed__; then
    print -r -- "timeout on '$q'; the terminal shows:"
    local out='' chunk
    while zpty -r -t z chunk; do out+=$chunk; done
    print -r -- "${out//$'\e'\[[0-9;?]#[a-zA-Z]/}" | tail -40
    exit 1
  fi
  for h in ${(u)${(f)"$(<$log)"}:#__completed__}; do print -r -- "$q"$'\t'"$h" >> $got; done
  zpty -w -n z $'\C-e\C-u'
done < $queries
zpty -d z
ZSH
(cd "$tmp" && zsh -f "$tmp/driver.zsh" "$dir" "$tmp/log" "$tmp/queries" "$tmp/got") || exit 1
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
  got=$(candidates "$2" | sort -u | tr '\n' ' ')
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
exactly "csv tsv ssv json jsonl text" "rotkit convert --format "
exactly "text json" "rotkit show --format "
expect "euler:ZYX:deg" "rotkit show euler:ZYX:d"
exactly "show" "rotkit help sh"
expect "poses.csv poses.json" "rotkit convert -i $tmp/po"
[[ $fail == 0 ]] && echo "zsh completion: ok"
exit $fail
