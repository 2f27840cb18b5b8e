#!/usr/bin/env bash
# C suite of the ripe C ABI: the header compiles as C99 and C++11 (included twice), and
# test_ripe.c, built with gcc -std=c99 -Wall -Wextra -Werror against bindings/ripe.h and linked
# to the release cdylib, runs clean under ASan + UBSan and under Valgrind (no errors, no definite
# or indirect leaks). bench_ripe.c is compiled (not run) so it keeps building.
# Last line: "N passed, N failed" (the C program's own checks plus one per build/run step).
set -u -o pipefail
cd "$(dirname "$0")/../.."
export RIPE_ROOT=${RIPE_ROOT:-$(pwd)}
# shellcheck source=../lib/require.sh
. tests/lib/require.sh

passed=0
failed=0
step() { # step NAME COMMAND...: one counted build/run step
  local name=$1
  shift
  if "$@"; then
    passed=$((passed + 1))
  else
    echo "FAIL: $name"
    failed=$((failed + 1))
  fi
}
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
  exit
}

lib_dir=$(ripe_lib_dir)
build=tests/build/c
mkdir -p "$build"
if [ ! -f "$lib_dir/libripe.so" ] || [ ! -f "$lib_dir/libripe.a" ]; then
  echo "building the release library"
  step "cargo build --release -p ripe-ffi" cargo build --release -p ripe-ffi --quiet
fi
if [ ! -f "$lib_dir/libripe.so" ]; then
  echo "FAIL: $lib_dir/libripe.so is missing"
  failed=$((failed + 1))
  finish
fi

version=$(sed -n '/^\[workspace.package\]/,/^\[/s/^version = "\(.*\)"/\1/p' Cargo.toml)

step "header as C99" gcc -std=c99 -pedantic -Wall -Wextra -Werror -Ibindings \
  -c tests/c/header_c99.c -o "$build/header_c99.o"
step "header as C++11" g++ -std=c++11 -pedantic -Wall -Wextra -Werror -Ibindings \
  tests/c/header_cpp.cpp -o "$build/header_cpp" -L"$lib_dir" -lripe -Wl,-rpath,"$lib_dir"
step "header as C++11 runs" "$build/header_cpp"
every_export_called() {
  local f missing=0
  for f in $(grep -oE '\bripe_[a-z0-9_]+\(' bindings/ripe.h | tr -d '(' | sort -u); do
    grep -q "\b$f(" tests/c/test_ripe.c || { echo "test_ripe.c never calls $f"; missing=1; }
  done
  [ "$missing" -eq 0 ]
}
step "test_ripe.c calls every function of ripe.h" every_export_called
# libripe.a holds meshoptimizer's C++: a C program links it with -lstdc++ (ripe.h and the README
# say so); without it the link fails, which is why they say so.
static_link() {
  gcc -std=c99 -Wall -Wextra -Werror -Ibindings tests/c/static_link.c -o "$build/static_link" \
    "$lib_dir/libripe.a" "$@" -lm -lpthread -ldl 2>"$build/static_link.err"
}
static_link_without_stdcxx_fails() { ! static_link; }
static_link_with_stdcxx_runs() { static_link -lstdc++ && "$build/static_link"; }
if [ -f "$lib_dir/libripe.a" ]; then
  step "static link without -lstdc++ fails" static_link_without_stdcxx_fails
  step "static link with -lstdc++ runs" static_link_with_stdcxx_runs
else
  echo "FAIL: $lib_dir/libripe.a is missing"
  failed=$((failed + 1))
fi
step "bench_ripe.c compiles" gcc -std=c99 -O2 -Wall -Wextra -Werror -Ibindings \
  tests/c/bench_ripe.c -o "$build/bench_ripe" -L"$lib_dir" -lripe -Wl,-rpath,"$lib_dir"
if ! gcc -std=c99 -Wall -Wextra -Werror -Ibindings -DRIPE_EXPECTED_VERSION="\"$version\"" \
  tests/c/test_ripe.c -o "$build/test_ripe" -pthread -L"$lib_dir" -lripe -lm -Wl,-rpath,"$lib_dir"; then
  echo "FAIL: test_ripe.c does not compile"
  failed=$((failed + 1))
  finish
fi
passed=$((passed + 1))

# The same program under AddressSanitizer and UBSan (the C side instrumented; Rust writes into
# C buffers through memcpy, which ASan checks) and under Valgrind (both sides: ASan sees none of
# the Rust side's own reads, so neither run covers the other). Both run at once on two cores: the
# Valgrind run (about 14 s of CPU, 20× the plain run) starts first, in the background.
have_valgrind=0
if require_apt valgrind valgrind; then
  have_valgrind=1
  log="$build/test_ripe.out"
  valgrind --quiet --leak-check=full --show-possibly-lost=no --errors-for-leak-kinds=definite,indirect \
    --error-exitcode=99 "$build/test_ripe" tests/c/aged_fruit.json >"$log" &
  valgrind_pid=$!
fi
asan_run() {
  gcc -std=c99 -Wall -Wextra -Werror -g -fsanitize=address,undefined -fno-omit-frame-pointer \
    -Ibindings -DRIPE_EXPECTED_VERSION="\"$version\"" tests/c/test_ripe.c -o "$build/test_ripe_asan" \
    -pthread -L"$lib_dir" -lripe -lm -Wl,-rpath,"$lib_dir" &&
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "$build/test_ripe_asan" tests/c/aged_fruit.json >"$build/test_ripe_asan.out" 2>&1 ||
    { tail -n 40 "$build/test_ripe_asan.out"; return 1; }
}
step "test_ripe under ASan and UBSan" asan_run

if [ "$have_valgrind" -eq 0 ]; then
  failed=$((failed + 1))
  finish
fi
wait "$valgrind_pid"
rc=$?
cat "$log"
line=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$log" | tail -n 1)
if [ -z "$line" ]; then
  echo "FAIL: test_ripe printed no result line (exit $rc)"
  failed=$((failed + 1))
  finish
fi
p=${line%% passed*}
f=${line#*, }
f=${f%% failed}
passed=$((passed + p))
failed=$((failed + f))
if [ "$rc" -eq 99 ]; then
  echo "FAIL: valgrind reported errors or leaks"
  failed=$((failed + 1))
elif [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
  echo "FAIL: test_ripe exited $rc"
  failed=$((failed + 1))
fi
finish
