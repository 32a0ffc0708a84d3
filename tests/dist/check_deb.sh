#!/usr/bin/env bash
# CPack builds rotkit_VERSION_ARCH.deb: named rotkit, depending on nothing but the C and C++
# runtimes and libfmt (and the sanitizer runtimes in a -DROTKIT_SANITIZE=ON build), holding the
# binary, the man page and the completions; the binary unpacked from it runs. Skips (77) without
# dpkg-deb.
# Usage: check_deb.sh BUILD_DIR
set -u
build=$1
if ! command -v dpkg-deb >/dev/null; then
  echo "dpkg-deb is not installed: skipped"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$build" && cpack -G DEB -B "$tmp/out" >"$tmp/cpack.log" 2>&1) || {
  cat "$tmp/cpack.log"
  exit 1
}
deb=$(ls "$tmp"/out/rotkit_*.deb 2>/dev/null | head -1)
[[ -n $deb ]] || { echo "FAIL: no rotkit_*.deb"; cat "$tmp/cpack.log"; exit 1; }
fail=0
sanitizers='^$'
grep -q '^ROTKIT_SANITIZE:BOOL=ON' "$build/CMakeCache.txt" && sanitizers='^(libasan[0-9]+|libubsan[0-9]+)$'
[[ $(dpkg-deb -f "$deb" Package) == rotkit ]] || { echo "FAIL: package name"; fail=1; }
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for dep in ${depends//,/ }; do
  case $dep in
    libc6 | libstdc++6 | libgcc-s1 | libfmt9 | \(* | *\) | '>='* | '<<'*) ;;
    *) [[ $dep =~ $sanitizers ]] || { echo "FAIL: unexpected dependency '$dep'"; fail=1; } ;;
  esac
done
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/rotkit ./usr/share/man/man1/rotkit.1 \
  ./usr/share/bash-completion/completions/rotkit ./usr/share/zsh/site-functions/_rotkit \
  ./usr/share/fish/vendor_completions.d/rotkit.fish; do
  grep -qF -- " $f" <<<"$contents" || { echo "FAIL: $f is not in the package"; fail=1; }
done
dpkg-deb -x "$deb" "$tmp/root"
got=$("$tmp/root/usr/bin/rotkit" convert --from quat --to matrix -- -0.5,0.5,0.5,0.5)
[[ $got == 0,1,0,0,0,1,1,0,0 ]] || { echo "FAIL: the packaged rotkit printed '$got'"; fail=1; }
[[ $fail == 0 ]] && echo "$(basename "$deb"): ok"
exit $fail
