#!/usr/bin/env bash
# Builds the C library with `make`, then installs it into a temporary
# prefix with `make install`, which must run no cargo and copy exactly the
# files `make` built; builds the memo's demo with pkg-config alone, shared
# and static, runs both and compares their output with the golden file;
# checks that every header is installed, the SONAME and the symbol
# versions. Run by .ci/run.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
# Where `make` builds: cargo's target directory (relative to the root).
target="${CARGO_TARGET_DIR:-target}"
case "$target" in /*) ;; *) target="$root/$target" ;; esac
rel="$target/release"
make -C "$root" -s
# Everything is built: make install only copies.
if make -C "$root" -n install PREFIX="$prefix" | grep -E '(^|[ /])cargo |-shared '; then
  echo "make install builds again after make"; exit 1
fi
make -C "$root" -s install PREFIX="$prefix"
version="$(sed -n 's/^version = "\(.*\)"/\1/p' "$root/Cargo.toml" | head -n 1)"
for f in "libjm.so.$version" libjm.a; do
  cmp "$rel/$f" "$prefix/lib/$f" || { echo "the installed $f is not the one make built"; exit 1; }
done
[ "$(readlink "$rel/libjm.so")" = "$(readlink "$prefix/lib/libjm.so")" ] &&
  [ "$(readlink "$rel/libjm.so.0")" = "$(readlink "$prefix/lib/libjm.so.0")" ] ||
  { echo "the installed links are not the ones make made"; exit 1; }
# Every committed header is installed, as committed.
for h in "$root"/include/*.h; do
  cmp "$h" "$prefix/include/$(basename "$h")" || { echo "$(basename "$h") is not installed as committed"; exit 1; }
done
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
so="$(readlink -f "$prefix/lib/libjm.so")"
readelf -d "$so" | grep -q 'SONAME.*\[libjm\.so\.0\]' || { echo "no SONAME libjm.so.0"; exit 1; }
objdump -T "$so" | grep -q 'JM_0.*jmCalcTrajectory' || { echo "jmCalcTrajectory is not versioned JM_0"; exit 1; }
objdump -T "$so" | grep -q 'JM_0.*hirdlsSafeFromState' || { echo "hirdlsSafeFromState is not versioned"; exit 1; }
objdump -T "$so" | grep -q 'JM_0.*jmOnlineUpdate' || { echo "jmOnlineUpdate is not versioned"; exit 1; }
objdump -T "$so" | grep -q 'JM_0.*jmLimitedTrajectory' || { echo "jmLimitedTrajectory is not versioned"; exit 1; }
if objdump -T "$so" | grep -q ' rust_\| _ZN'; then echo "Rust symbols exported"; exit 1; fi
cd "$tmp"
# Shared: pkg-config alone.
cc -std=c89 -pedantic -Wall -Werror "$root/c-tests/jmDemoProgram.c" $(pkg-config --cflags --libs jm) -o demo
LD_LIBRARY_PATH="$prefix/lib" ./demo
cmp jmDemoProgramOut.txt "$root/c-tests/expected/jmDemoProgramOut.txt"
LD_LIBRARY_PATH="$prefix/lib" ldd ./demo | grep -q "libjm.so.0 => $prefix/lib" || { echo "demo not linked to the installed libjm.so.0"; exit 1; }
rm -f jmDemoProgramOut.txt
# Static: the archive and the private libraries pkg-config names.
cc -std=c89 -pedantic -Wall -Werror "$root/c-tests/jmDemoProgram.c" $(pkg-config --cflags jm) \
  -Wl,-Bstatic -ljm -Wl,-Bdynamic -L"$(pkg-config --variable=libdir jm)" $(pkg-config --static --libs-only-l jm | sed 's/-ljm//') \
  -o demo-static
if ldd ./demo-static | grep -q libjm; then echo "demo-static links libjm.so"; exit 1; fi
./demo-static
cmp jmDemoProgramOut.txt "$root/c-tests/expected/jmDemoProgramOut.txt"
echo "install: the files make built, no rebuild; shared and static demos built with pkg-config match the golden file; SONAME libjm.so.0, symbols JM_0"
