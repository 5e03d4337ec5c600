#!/usr/bin/env bash
# c-tests/run.sh [LIBDIR] -- the C regression suite for libjm.
#
# Builds every C program against the libjm in LIBDIR (default
# target/release, as `make` builds it; `cargo test` builds one in
# target/capi and passes that), runs each under valgrind with zero errors and zero leaks allowed,
# compares the demonstration's output byte for byte with the golden file,
# counts the heap blocks the generators take (jmFastestTime none, the table
# modes only their table) and the online planner takes (jmOnlineUpdate
# none, jmOnlineNew one), builds and runs the control-loop and the
# limited-generator examples of docs/c.md, checks that every header compiles warning-free as C89, C11
# and C++, and builds a caller of string literals and of its own PI and
# MAXNAXES as C89 and as C++ (test_header).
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

printf '#include "jmOnline.h"\nint main(void) { struct jmOnline *o = 0; enum jmErrorCodes s = jmoNullError; (void)o; return (int)s - 49; }\n' > "$build/online_only.c"
cp "$build/online_only.c" "$build/online_only.cpp"
step online-header-c89 gcc -std=c89 -pedantic -Wall -Wextra -Werror $inc -c "$build/online_only.c" -o "$build/o89.o"
step online-header-c11 gcc -std=c11 -Wall -Wextra -Werror $inc -c "$build/online_only.c" -o "$build/o11.o"
step online-header-c++ g++ -Wall -Wextra -Werror $inc -c "$build/online_only.cpp" -o "$build/oxx.o"

printf '#include "jmLimited.h"\nint main(void) { enum jmSync y = jmSyncPhase; struct jmPS *p = 0; (void)p; return (int)y - 1 + (int)jmlSyncEnumError - 56; }\n' > "$build/limited_only.c"
cp "$build/limited_only.c" "$build/limited_only.cpp"
step limited-header-c89 gcc -std=c89 -pedantic -Wall -Wextra -Werror $inc -c "$build/limited_only.c" -o "$build/l89.o"
step limited-header-c11 gcc -std=c11 -Wall -Wextra -Werror $inc -c "$build/limited_only.c" -o "$build/l11.o"
step limited-header-c++ g++ -Wall -Wextra -Werror $inc -c "$build/limited_only.cpp" -o "$build/lxx.o"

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
step build-state       $c89   "$here/test_state.c" -L"$lib" -ljm -lm -o "$build/test_state"
step build-online      $c89   "$here/test_online.c" -L"$lib" -ljm -lm -o "$build/test_online"
step build-online-alloc $c89  "$here/test_online_alloc.c" -L"$lib" -ljm -lm -o "$build/test_online_alloc"
step build-limited     $c89   "$here/test_limited.c" -L"$lib" -ljm -lm -o "$build/test_limited"
# What the header promises a caller (test_header.c): string literals and
# const strings as labels without a diagnostic, in C89 with -Wwrite-strings
# (literals then are const) and in C++; JM_PI, JM_MAXNAXES and the guarded
# legacy PI and MAXNAXES, with test_header_pi.c, a caller that defines its
# own PI and MAXNAXES before the include, linked in.
step build-header      $c89 -Wwrite-strings "$here/test_header.c" "$here/test_header_pi.c" -L"$lib" -ljm -lm -o "$build/test_header"
step build-header-c++  g++ -Wall -Wextra -Werror -g $inc -x c++ "$here/test_header.c" "$here/test_header_pi.c" -x none \
                         -L"$lib" -ljm -lm -o "$build/test_header_cxx"
# The guide's control loop (docs/c.md, "A control loop"): its C block, and
# the output its sh block gives after "./loop   # ".
doc_loop() {
  awk '/^## A control loop/ { s = 1 } s && /^```c$/ { c = 1; next } c && /^```$/ { exit } c' \
    "$root/docs/c.md" > "$build/loop.c"
  [ -s "$build/loop.c" ] && $c89 "$build/loop.c" -L"$lib" -ljm -lm -o "$build/loop"
}
step build-doc-loop doc_loop
# The guide's limited generator (docs/c.md, "Jerk and position limits").
doc_limited() {
  awk '/^## Jerk and position limits/ { s = 1 } s && /^```c$/ { c = 1; next } c && /^```$/ { exit } c' \
    "$root/docs/c.md" > "$build/limited.c"
  [ -s "$build/limited.c" ] && $c89 "$build/limited.c" -L"$lib" -ljm -lm -o "$build/limited"
}
step build-doc-limited doc_limited

# The library's SONAME is libjm.so.0: the loader looks for that name.
ln -sf "$lib/libjm.so" "$build/libjm.so.0"
vg="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible"
export LD_LIBRARY_PATH="$build:$lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
for prog in jmDemoProgram jmDemoProgram-static; do
  rm -f "$build/jmDemoProgramOut.txt"
  step "run-$prog" bash -c "cd '$build' && $vg ./$prog"
  step "golden-$prog" cmp "$build/jmDemoProgramOut.txt" "$here/expected/jmDemoProgramOut.txt"
done
for t in test_layout test_errors test_loop test_threads test_hirdls test_multifault test_shaper test_alloc \
         test_state test_online test_online_alloc test_limited test_header test_header_cxx; do
  step "run-$t" bash -c "cd '$build' && $vg ./$t"
  grep -h "passed," "$build/run-$t.log" | sed 's/^/     /'
done
run_doc_loop() {
  local want got
  want=$(sed -n 's|^LD_LIBRARY_PATH=target/release ./loop *# ||p' "$root/docs/c.md")
  got=$(cd "$build" && $vg ./loop) || return 1
  echo "docs/c.md says: $want"
  echo "loop printed:   $got"
  [ -n "$want" ] && [ "$got" = "$want" ]
}
step run-doc-loop run_doc_loop
run_doc_limited() {
  local want got
  want=$(sed -n 's|^LD_LIBRARY_PATH=target/release ./limited *# ||p' "$root/docs/c.md")
  got=$(cd "$build" && $vg ./limited) || return 1
  echo "docs/c.md says: $want"
  echo "limited printed: $got"
  [ -n "$want" ] && [ "$got" = "$want" ]
}
step run-doc-limited run_doc_limited
# Tables larger than a 683 MiB address space are hirdlsOutOfMemory, never
# an abort (outside valgrind, which needs more than that itself).
step run-test_hirdls-huge bash -c "ulimit -v 700000 && cd '$build' && ./test_hirdls huge"
grep -h "passed," "$build/run-test_hirdls-huge.log" | sed 's/^/     /'

# What the generators allocate: valgrind's count of heap blocks
# for 11 rounds of test_alloc less that for 1 round is 10 rounds' worth:
# nothing for the four jmFastestTime calls, and for jmFastest on two axes
# its table alone, three columns an axis and the struct (7 blocks).
allocs() {
  local prog=$1; shift
  (cd "$build" && valgrind --error-exitcode=99 --leak-check=full "./$prog" "$@" 2>&1) |
    sed -n 's/.*total heap usage: \([0-9,]*\) allocs.*/\1/p' | tr -d ,
}
# alloc_rounds PROG BLOCKS [ARG]: PROG N [ARG] must take BLOCKS heap blocks
# a round, measured over 10 rounds (11 less 1).
alloc_rounds() {
  local prog=$1 want=$2 one eleven; shift 2
  one=$(allocs "$prog" 1 "$@") && eleven=$(allocs "$prog" 11 "$@") || return 1
  [ -n "$one" ] && [ -n "$eleven" ] || return 1
  echo "heap blocks: $one for 1 round, $eleven for 11: $(( (eleven - one) / 10 )) a round"
  [ $((eleven - one)) -eq $((10 * want)) ]
}
step alloc-per-round alloc_rounds test_alloc 7
grep -h "heap blocks" "$build/alloc-per-round.log" | sed 's/^/     /'
# The online planner: no block for 12,000 cycles of jmOnlineUpdate with
# their re-plans a round; a jmOnlineNew of two axes takes its blocks once
# (freed by jmOnlineFree): the planner, its list of axes, and each axis's
# plan history and impulses, 2 + 2*2.
step online-update-allocs alloc_rounds test_online_alloc 0
grep -h "heap blocks" "$build/online-update-allocs.log" | sed 's/^/     /'
step online-new-allocs alloc_rounds test_online_alloc 6 new
grep -h "heap blocks" "$build/online-new-allocs.log" | sed 's/^/     /'

echo "c-tests: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
