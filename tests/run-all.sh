#!/usr/bin/env bash
# The one test command: formatting, lints, every Rust test, then every suite under tests/*/run.sh
# (C programs against the built library, bindings freshness, glTF validation, C# on Mono...).
#
# Each suite prints a last line `N passed, N failed`; this script sums them and prints the total
# as its own closing line. It exits non-zero when anything failed.
#
#   tests/run-all.sh            everything
#   RIPE_SUITES="c csharp" tests/run-all.sh   only those suites (after the cargo steps)
set -u -o pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
export RIPE_ROOT="$root"
export CARGO_TERM_COLOR=${CARGO_TERM_COLOR:-never}

# Every cargo step and suite prints its wall time as `step <name>: N s`, and the run its total
# (`step total: N s`): the test command must stay under 15 minutes on 2 cores.
run_start=$SECONDS
step_time() { # name, start (SECONDS)
  echo "step $1: $((SECONDS - $2)) s"
}

cargo_failed=0
run_cargo() { # name, command...
  local name=$1 t0=$SECONDS
  shift
  echo "==> $*"
  if ! "$@"; then
    echo "FAILED: $*"
    cargo_failed=$((cargo_failed + 1))
  fi
  step_time "$name" "$t0"
}

run_cargo fmt cargo fmt --all --check
run_cargo clippy cargo clippy --workspace --all-targets --release -- -D warnings
# The C, C# and validator suites need the release library (ripe-ffi's cdylib and staticlib) and
# the CLI. Built with --all-targets, so with the tests' feature set: dev-dependencies (cbindgen,
# tempfile...) turn on features of shared dependencies (bitflags' std, proc-macro2 as a target
# library...), and a plain `cargo build --workspace` after the tests resolved them without,
# rebuilding ripe, meshopt's C++, image, png and the CLI (71 s of a clean run). With the same
# features this step compiles every test and example once, and the tests below only run them.
run_cargo build cargo build --workspace --release --all-targets

# The Rust tests. `cargo test` runs its test binaries one after another, and the slow ones hold a
# single long test (shape_malform's deformity levels on every preset, golden, commands), so one
# core idles through most of them. The binaries `cargo build` just made run RIPE_TEST_JOBS at a
# time (default: the core count), each in its package's directory as cargo runs it, each one's
# output printed whole when it ends with its time (`step test <binary>: N s`); then the doc tests.
run_rust_tests() {
  local t0=$SECONDS dir list
  dir=$(mktemp -d)
  list="$dir/list"
  echo "==> cargo test --workspace --release --no-fail-fast (test binaries ${RIPE_TEST_JOBS:-$(nproc)} at a time)"
  if ! cargo test --workspace --release --no-run --message-format=json-render-diagnostics 2>"$dir/build.log" |
    RIPE_TEST_LIST_DIR=$dir python3 -c '
import json, os, sys
rebuilt = []
for line in sys.stdin:
    try:
        m = json.loads(line)
    except ValueError:
        continue
    if m.get("reason") != "compiler-artifact":
        continue
    if not m["fresh"]:
        rebuilt.append(m["target"]["name"] + " (" + ",".join(m["target"]["kind"]) + ")")
    if m.get("executable") and m["profile"]["test"]:
        name = m["target"]["name"] + "-" + m["target"]["kind"][0]
        print(os.path.dirname(m["manifest_path"]), name, m["executable"], sep="\t")
with open(os.path.join(os.environ["RIPE_TEST_LIST_DIR"], "rebuilt"), "w") as f:
    f.write("\n".join(rebuilt))
' >"$list" || [ ! -s "$list" ]; then
    cat "$dir/build.log"
    echo "FAILED: cargo test --no-run"
    cargo_failed=$((cargo_failed + 1))
    rm -rf "$dir"
    return
  fi
  # The build step made every test with the same features: a unit compiled again here is the
  # waste that step exists to avoid (a feature set that differs between the two), named.
  if [ -s "$dir/rebuilt" ]; then
    echo "FAILED: cargo test compiled again what the build step had made: $(tr '\n' ' ' <"$dir/rebuilt")"
    cargo_failed=$((cargo_failed + 1))
  fi
  # One binary: run it in its package's directory, keep its output, exit status and seconds,
  # in files named after the executable (cargo's hashed file name: unique, where two packages'
  # test targets may share a name). A binary still running after RIPE_TEST_TIMEOUT seconds
  # (default 900) is stopped and fails, with the output it had printed.
  export RIPE_TEST_DIR=$dir RIPE_TEST_TIMEOUT=${RIPE_TEST_TIMEOUT:-900}
  # shellcheck disable=SC2016
  tr '\t' '\n' <"$list" | xargs -d '\n' -n 3 -P "${RIPE_TEST_JOBS:-$(nproc)}" bash -c '
    s=$SECONDS key=$(basename "$2")
    (cd "$0" && timeout "$RIPE_TEST_TIMEOUT" "$2") >"$RIPE_TEST_DIR/$key.out" 2>&1
    echo "$? $((SECONDS - s))" >"$RIPE_TEST_DIR/$key.rc"'
  local name exe pkg rc secs key
  while IFS=$'\t' read -r pkg name exe; do
    key=$(basename "$exe")
    echo "     Running $name ($exe)"
    cat "$dir/$key.out" 2>/dev/null
    read -r rc secs <"$dir/$key.rc" 2>/dev/null || { rc=1; secs=0; }
    if [ "$rc" -eq 124 ]; then
      echo "FAILED: test binary $name ran past ${RIPE_TEST_TIMEOUT} s and was stopped"
    fi
    echo "step test $name: $secs s"
    if [ "$rc" -ne 0 ]; then
      echo "FAILED: test binary $name (exit $rc)"
      cargo_failed=$((cargo_failed + 1))
    fi
  done <"$list"
  rm -rf "$dir"
  echo "==> cargo test --workspace --release --doc"
  cargo test --workspace --release --doc || { echo "FAILED: doc tests"; cargo_failed=$((cargo_failed + 1)); }
  step_time test "$t0"
}
run_rust_tests

passed=0
failed=0
for suite in tests/*/run.sh; do
  name=$(basename "$(dirname "$suite")")
  if [ -n "${RIPE_SUITES:-}" ] && ! [[ " $RIPE_SUITES " == *" $name "* ]]; then
    continue
  fi
  echo "==> suite $name"
  log=$(mktemp)
  t0=$SECONDS
  bash "$suite" 2>&1 | tee "$log"
  rc=${PIPESTATUS[0]}
  step_time "suite $name" "$t0"
  line=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$log" | tail -n 1)
  rm -f "$log"
  if [ -z "$line" ]; then
    echo "suite $name: no result line (exit $rc): counted as 1 failed"
    failed=$((failed + 1))
    continue
  fi
  p=${line%% passed*}
  f=${line#*, }
  f=${f%% failed}
  passed=$((passed + p))
  failed=$((failed + f))
  if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
    echo "suite $name: exit $rc with no failed test: counted as 1 failed"
    failed=$((failed + 1))
  fi
done

step_time total "$run_start"
if [ "$cargo_failed" -ne 0 ]; then
  echo "cargo steps failed: $cargo_failed"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$cargo_failed" -eq 0 ]
