#!/usr/bin/env bash
# The zsh completion, tested in zsh: loads _rotkit from fpath under compinit in an interactive
# zsh on a pseudo-terminal (zpty), types command lines followed by TAB and records what the
# completion offers (compadd is wrapped to log its matches). Every subcommand and every option
# that `rotkit __commands` lists must complete. Skips (77) when zsh is not installed.
# Usage: check_zsh.sh ROTKIT COMPLETIONS_DIR
set -u
# shellcheck source-path=SCRIPTDIR source=completion_checks.sh
source "$(dirname "$0")/completion_checks.sh"
start_completion_check zsh "$1" "$2"
candidates_sort=-u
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
check_common_completions
expect "euler:ZYX:deg" "rotkit show euler:ZYX:d"
expect "poses.csv poses.json" "rotkit convert -i $tmp/po"
finish_completion_check
