#!/usr/bin/env bash
# c-tests/run.sh [LIBDIR] -- the C regression suite for libjm.
#
# Builds every C program against the libjm in LIBDIR (default
# target/release, as `make` builds it; `cargo test` builds one in
# target/capi and passes that), runs each under valgrind with zero errors and zero leaks allowed,
# compares the demonstration's output byte for byte with the golden file,
# counts the heap blocks the generators take (jmFastestTime none, the table
# modes only their table),
# and checks that jmInclude.h and hirdls.h compile warning-free as C89, C11
# and C++.
# Ends with "N passed, N failed"; exits non-zero if anything failed.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
lib=$(cd "${1:-$root/target/release}" && pwd)
build="$here/build"
rm -rf "$build" && mkdir -p "$build"
inc="-I$root/include"
passed=0 failed=0
ok()   { passed=$((passed + 1)); echo "ok   $1"; }
fail() { failed=$((failed + 1)); echo "FAIL $1"; }
step() { local name=$1; shift; if "$@" >"$build/$name.log" 2>&1; then ok "$name"; else fail "$name"; sed 's/^/     /' "$build/$name.log" | tail -30; fi; }

[ -f "$lib/libjm.so" ] && [ -f "$lib/libjm.a" ] || { echo "no libjm.so/libjm.a in $lib (run make)"; exit 1; }
command -v valgrind >/dev/null || { echo "valgrind is not installed (apt-get install valgrind; .ci/run does)"; exit 1; }

# The header alone, as C89, C11 and C++.
printf '#include "jmInclude.h"\nint main(void) { struct jmPS *p = 0; enum jmCalc m = jmFastest; (void)p; (void)m; return (int)jmNoError; }\n' > "$build/header_only.c"
cp "$build/header_only.c" "$build/header_only.cpp"
step header-c89 gcc -std=c89 -pedantic -Wall -Wextra -Werror $inc -c "$build/header_only.c" -o "$build/h89.o"
step header-c11 gcc -std=c11 -Wall -Wextra -Werror $inc -c "$build/header_only.c" -o "$build/h11.o"
step header-c++ g++ -Wall -Wextra -Werror $inc -c "$build/header_only.cpp" -o "$build/hxx.o"
printf '#include "hirdls.h"\nint main(void) { HirdlsStatus s = hirdlsOk; HirdlsTable *t = 0; (void)s; (void)t; return 0; }\n' > "$build/hirdls_only.c"
cp "$build/hirdls_only.c" "$build/hirdls_only.cpp"
step hirdls-header-c89 gcc -std=c89 -pedantic -Wall -Wextra -Werror $inc -c "$build/hirdls_only.c" -o "$build/r89.o"
step hirdls-header-c11 gcc -std=c11 -Wall -Wextra -Werror $inc -c "$build/hirdls_only.c" -o "$build/r11.o"
step hirdls-header-c++ g++ -Wall -Wextra -Werror $inc -c "$build/hirdls_only.cpp" -o "$build/rxx.o"

printf '#include "jmShaper.h"\nint main(void) { enum jmShaperId s = jmsZVD; struct jmPS *p = 0; (void)s; (void)p; return JM_MAX_MODES - 4; }\n' > "$build/shaper_only.c"
cp "$build/shaper_only.c" "$build/shaper_only.cpp"
step shaper-header-c89 gcc -std=c89 -pedantic -Wall -Wextra -Werror $inc -c "$build/shaper_only.c" -o "$build/s89.o"
step shaper-header-c11 gcc -std=c11 -Wall -Wextra -Werror $inc -c "$build/shaper_only.c" -o "$build/s11.o"
step shaper-header-c++ g++ -Wall -Wextra -Werror $inc -c "$build/shaper_only.cpp" -o "$build/sxx.o"

# The programs: the memo's demo and the layout/loop tests are C89; the
# error and thread tests use POSIX (dup2, pthreads).
c89="gcc -std=c89 -pedantic -Wall -Wextra -Werror -g $inc"
posix="gcc -std=c99 -Wall -Wextra -Werror -g -pthread $inc"
step build-demo        $c89   "$here/jmDemoProgram.c" -L"$lib" -ljm -lm -o "$build/jmDemoProgram"
step build-demo-static $c89   "$here/jmDemoProgram.c" "$lib/libjm.a" -lpthread -ldl -lm -o "$build/jmDemoProgram-static"
step build-layout      $c89   "$here/test_layout.c" -L"$lib" -ljm -lm -o "$build/test_layout"
step build-loop        $c89   "$here/test_loop.c" -L"$lib" -ljm -lm -o "$build/test_loop"
step build-errors      $posix "$here/test_errors.c" -L"$lib" -ljm -lm -o "$build/test_errors"
step build-threads     $posix "$here/test_threads.c" -L"$lib" -ljm -lm -o "$build/test_threads"
step build-hirdls      $c89   "$here/test_hirdls.c" -L"$lib" -ljm -lm -o "$build/test_hirdls"
step build-multifault  $c89   "$here/test_multifault.c" -L"$lib" -ljm -lm -o "$build/test_multifault"
step build-shaper      $c89   "$here/test_shaper.c" -L"$lib" -ljm -lm -o "$build/test_shaper"
step build-alloc       $c89   "$here/test_alloc.c" -L"$lib" -ljm -lm -o "$build/test_alloc"

# The library's SONAME is libjm.so.0: the loader looks for that name.
ln -sf "$lib/libjm.so" "$build/libjm.so.0"
vg="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible"
export LD_LIBRARY_PATH="$build:$lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
for prog in jmDemoProgram jmDemoProgram-static; do
  rm -f "$build/jmDemoProgramOut.txt"
  step "run-$prog" bash -c "cd '$build' && $vg ./$prog"
  step "golden-$prog" cmp "$build/jmDemoProgramOut.txt" "$here/expected/jmDemoProgramOut.txt"
done
for t in test_layout test_errors test_loop test_threads test_hirdls test_multifault test_shaper test_alloc; do
  step "run-$t" bash -c "cd '$build' && $vg ./$t"
  grep -h "passed," "$build/run-$t.log" | sed 's/^/     /'
done
# Tables larger than a 683 MiB address space are hirdlsOutOfMemory, never
# an abort (outside valgrind, which needs more than that itself).
step run-test_hirdls-huge bash -c "ulimit -v 700000 && cd '$build' && ./test_hirdls huge"
grep -h "passed," "$build/run-test_hirdls-huge.log" | sed 's/^/     /'

# What the generators allocate: valgrind's count of heap blocks
# for 11 rounds of test_alloc less that for 1 round is 10 rounds' worth:
# nothing for the four jmFastestTime calls, and for jmFastest on two axes
# its table alone, three columns an axis and the struct (7 blocks).
allocs() {
  (cd "$build" && valgrind --error-exitcode=99 --leak-check=full ./test_alloc "$1" 2>&1) |
    sed -n 's/.*total heap usage: \([0-9,]*\) allocs.*/\1/p' | tr -d ,
}
alloc_rounds() {
  local one eleven
  one=$(allocs 1) && eleven=$(allocs 11) || return 1
  echo "heap blocks: $one for 1 round, $eleven for 11: $(( (eleven - one) / 10 )) a round"
  [ -n "$one" ] && [ -n "$eleven" ] && [ $((eleven - one)) -eq 70 ]
}
step alloc-per-round alloc_rounds
grep -h "heap blocks" "$build/alloc-per-round.log" | sed 's/^/     /'

echo "c-tests: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
