#!/usr/bin/env bash
# Same bytes on every build: runs the golden table (rust/ripe/tests/golden.rs) built with other
# CPU targets and opt-levels, each into its own target dir (target-cross-NAME/), and checks that
# meshoptimizer's C++ was compiled with -ffp-contract=off (.cargo/config.toml).
#
#   tests/determinism/cross-build.sh            # every build below
#   tests/determinism/cross-build.sh v3-O3 O0   # only those
#
# Builds (x86-64 Linux; each builds the library and its dependencies from scratch, several
# minutes on 2 cores, so this is not part of tests/run-all.sh):
#   x86-64-O3  rustc -C target-cpu=x86-64 (SSE2, no FMA), opt-level 3 (what a plain
#              `cargo test --release` builds on x86-64 Linux, so it is left out by default)
#   v3-O3      rustc -C target-cpu=x86-64-v3 and C++ -march=x86-64-v3 (AVX2 + FMA), opt-level 3
#   native-O1  rustc -C target-cpu=native and C++ -march=native, opt-level 1
#   x86-64-O0  rustc -C target-cpu=x86-64, opt-level 0 (Rust and C++)
#   control    as v3-O3 (and in its target dir) but C++ with -ffp-contract=fast (GCC's default): meshoptimizer may fuse
#              multiply-adds; this one is EXPECTED to drift, showing that the flag matters
#              (it passes only if the compiler found nothing to fuse on the path we use)
# The last line is `N passed, N failed` (the control counts as passed when it drifts).
set -uo pipefail
cd "$(dirname "$0")/../.."

all=(x86-64-O3 v3-O3 control native-O1 x86-64-O0)
want=("$@")
[ ${#want[@]} -eq 0 ] && want=(v3-O3 control native-O1 x86-64-O0)

passed=0
failed=0
for name in "${want[@]}"; do
    rustflags="" cxx="" opt=3 contract="-ffp-contract=off" expect=same
    case "$name" in
        x86-64-O3) rustflags="-C target-cpu=x86-64" ;;
        v3-O3) rustflags="-C target-cpu=x86-64-v3" cxx="-march=x86-64-v3" ;;
        native-O1) rustflags="-C target-cpu=native" cxx="-march=native" opt=1 ;;
        x86-64-O0) rustflags="-C target-cpu=x86-64" opt=0 ;;
        control)
            rustflags="-C target-cpu=x86-64-v3" cxx="-march=x86-64-v3"
            contract="-ffp-contract=fast" expect=drift
            ;;
        *) echo "unknown build $name (known: ${all[*]})" >&2; exit 2 ;;
    esac
    dir="target-cross-$name"
    # The control differs from v3-O3 in meshoptimizer's flags alone: share its build.
    [ "$name" = control ] && dir="target-cross-v3-O3"
    log="$dir/golden-$name.log"
    mkdir -p "$dir"
    echo "== $name: RUSTFLAGS='$rustflags' opt-level $opt CXXFLAGS='$cxx' HOST_CXXFLAGS='$contract'"
    start=$(date +%s)
    RUSTFLAGS="$rustflags" CXXFLAGS="$cxx" HOST_CXXFLAGS="$contract" CC_ENABLE_DEBUG_OUTPUT=1 \
        CARGO_PROFILE_RELEASE_OPT_LEVEL="$opt" \
        cargo test --release -p ripe --test golden --target-dir "$dir" >"$log" 2>&1
    rc=$?
    secs=$(($(date +%s) - start))
    # What cc ran for meshoptimizer: every compile line must carry the contract flag (and the
    # -march of this build, when there is one).
    out=$(ls -t "$dir"/release/build/meshopt-*/output 2>/dev/null | head -1)
    runs=$(grep -c '^running: .*simplifier.cpp' "$out" 2>/dev/null || true)
    with=$(grep '^running: .*simplifier.cpp' "$out" 2>/dev/null | grep -c -- "$contract" || true)
    march=yes
    if [ -n "$cxx" ] && ! grep '^running: .*simplifier.cpp' "$out" 2>/dev/null | grep -q -- "$cxx"; then
        march=no
    fi
    fpga=$(grep -c 'vfmadd' <(objdump -d "$dir"/release/build/meshopt-*/out/*simplifier.o 2>/dev/null) || true)
    summary=$(grep -E '^test result|drifted|new   |missing' "$log" | head -4)
    echo "   ${secs}s, exit $rc; meshoptimizer compiled with $contract: $with of $runs; -march: $march; FMA instructions in simplifier.o: ${fpga:-0}"
    echo "$summary" | sed 's/^/   /'
    ok=0
    if [ "$expect" = same ]; then
        [ $rc -eq 0 ] && [ "$runs" -gt 0 ] && [ "$with" = "$runs" ] && [ "$march" = yes ] && ok=1
    else
        [ $rc -ne 0 ] && grep -q 'drifted' "$log" && ok=1
    fi
    if [ $ok -eq 1 ]; then
        passed=$((passed + 1)); echo "   ok ($expect as expected)"
    else
        failed=$((failed + 1)); echo "   FAILED (expected: $expect; log $log)"
    fi
done
echo "cross-build: $passed passed, $failed failed"
[ $failed -eq 0 ]
