#!/usr/bin/env bash
# `cmake --install` into a temporary prefix puts every file where it belongs, and the installed
# binary, man page and completions work from there.
# Usage: check_install.sh BUILD_DIR
set -u
build=$1
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >"$prefix/install.log" 2>&1 || {
  cat "$prefix/install.log"
  exit 1
}
fail=0
for f in bin/rotkit share/man/man1/rotkit.1 share/bash-completion/completions/rotkit \
  share/zsh/site-functions/_rotkit share/fish/vendor_completions.d/rotkit.fish; do
  [[ -f $prefix/$f ]] || { echo "FAIL: $f is not installed"; fail=1; }
done
[[ -x $prefix/bin/rotkit ]] || { echo "FAIL: bin/rotkit is not executable"; exit 1; }
got=$("$prefix/bin/rotkit" convert --from euler:ZYX --degrees --to quat 90 0 0)
[[ $got == 0.7071067811865476,0,0,0.7071067811865475 ]] || {
  echo "FAIL: the installed rotkit printed '$got'"
  fail=1
}
"$prefix/bin/rotkit" --version | grep -q '^rotkit [0-9]' || { echo "FAIL: --version"; fail=1; }
"$prefix/bin/rotkit" show quat=1,0,0,0 >/dev/null || { echo "FAIL: show"; fail=1; }
[[ $("$prefix/bin/rotkit" random 3 --seed 1 | wc -l) == 3 ]] || { echo "FAIL: random"; fail=1; }
bash -c "source '$prefix/share/bash-completion/completions/rotkit' && complete -p rotkit" \
  >/dev/null || { echo "FAIL: the installed bash completion does not load"; fail=1; }
if command -v man >/dev/null; then
  MANPATH="$prefix/share/man" man -w rotkit >/dev/null 2>&1 || {
    echo "FAIL: man does not find rotkit(1) under the prefix"
    fail=1
  }
fi
[[ $fail == 0 ]] && echo "install into $prefix: ok"
exit $fail
