#!/usr/bin/env bash
# The fish completion, tested in fish with `complete -C LINE`. Every subcommand and every option
# that `rotkit __commands` lists must complete. Skips (77) when fish is not installed.
# Usage: check_fish.sh ROTKIT COMPLETIONS_DIR
set -u
# shellcheck source-path=SCRIPTDIR source=completion_checks.sh
source "$(dirname "$0")/completion_checks.sh"
start_completion_check fish "$1" "$2"
queries+=("rotkit convert --to=qua" "rotkit random 3 --seed ")
# Runs every query in one fish: prints "QUERY<TAB>candidate" lines.
printf '%s\n' "${queries[@]}" >"$tmp/queries"
# shellcheck disable=SC2016
fish --no-config -c "source $dir/rotkit.fish; or exit 1
while read -l q
  for c in (complete -C \"\$q\")
    printf '%s\t%s\n' \"\$q\" (string split -f1 \t -- \$c)
  end
end <$tmp/queries" >"$tmp/got" || { echo "fish failed"; exit 1; }
check_common_completions
exactly "--to=quat --to=quat:xyzw --to=quat:jpl --to=quat:jpl:wxyz" "rotkit convert --to=qua"
exactly "euler:ZYX:deg=" "rotkit show euler:ZYX:d"
exactly "" "rotkit random 3 --seed "
exactly "$tmp/poses.csv $tmp/poses.json" "rotkit convert -i $tmp/po"
finish_completion_check
