#!/usr/bin/env bash
# The man page documents every subcommand and long option that the binary has (from
# `rotkit __commands`, i.e. the command table and CLI11's option lists), and every
# representation, modifier and Euler sequence. An option is documented when it appears in its
# subcommand's section (.SS NAME under .SH COMMANDS) or in .SH OPTIONS (the shared ones).
# Usage: check_man_coverage.sh ROTKIT MANPAGE
set -u
bin=$1
man=$2
listing=$("$bin" __commands) || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Plain text of each section: $tmp/SH-<name> and $tmp/SS-<sh>-<name>, fonts and escapes removed.
awk -v dir="$tmp" '
  function plain(s) {
    gsub(/\\f[BIRP]/, "", s); gsub(/\\f\(../, "", s); gsub(/\\-/, "-", s); gsub(/\\&/, "", s)
    gsub(/\\e/, "\\", s); gsub(/"/, "", s); return s
  }
  /^\.SH / { sh = plain(substr($0, 5)); ss = ""; next }
  /^\.SS / { ss = plain(substr($0, 5)); next }
  {
    line = plain($0) "\n"
    printf "%s", line >> (dir "/SH-" sh)
    if (ss != "") printf "%s", line >> (dir "/SS-" sh "-" ss)
  }' "$man"
fail=0
has_option() {  # FILE OPTION: the option as a whole word
  [[ -f $1 ]] && grep -qE -- "(^|[^-[:alnum:]])$2([^-[:alnum:]]|\$)" "$1"
}
while IFS=$'\t' read -r type a b c d _; do
  case $type in
    command)
      if [[ ! -f "$tmp/SS-COMMANDS-$a" ]]; then
        echo "FAIL: subcommand '$a' has no section in $man (add '.SS $a' under .SH COMMANDS; 'rotkit $a --help' has its options)"
        fail=1
      fi
      ;;
    option)
      [[ $c == - ]] && continue
      if [[ $a == - ]]; then
        has_option "$tmp/SH-OPTIONS" "$c" && continue
        echo "FAIL: option '$c' of rotkit is not in .SH OPTIONS of $man"
      else
        has_option "$tmp/SS-COMMANDS-$a" "$c" && continue
        has_option "$tmp/SH-OPTIONS" "$c" && continue
        echo "FAIL: option '$c' of 'rotkit $a' is neither in '.SS $a' nor in .SH OPTIONS of $man"
      fi
      fail=1
      ;;
    values)
      [[ $a == rep || $a == modifier ]] || continue
      for spelling in $b; do
        IFS=: read -ra parts <<<"$spelling"
        for p in "${parts[@]}"; do
          grep -qF -- "$p" "$tmp/SH-REPRESENTATIONS" && continue
          echo "FAIL: '$p' (of the representation '$spelling') is not in .SH REPRESENTATIONS of $man"
          fail=1
        done
      done
      ;;
  esac
done <<<"$listing"
for topic in active passive Hamilton JPL intrinsic extrinsic order "w \\\\(>= 0"; do
  grep -qi -- "$topic" "$tmp/SH-CONVENTIONS" || { echo "FAIL: .SH CONVENTIONS does not mention '$topic'"; fail=1; }
done
for section in "EXIT STATUS" ENVIRONMENT EXAMPLES; do
  [[ -f "$tmp/SH-$section" ]] || { echo "FAIL: no .SH $section"; fail=1; }
done
[[ $fail == 0 ]] && echo "man page documents every subcommand, option and representation"
exit $fail
