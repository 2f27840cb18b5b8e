#!/usr/bin/env bash
# Source this from a suite: `require_apt <debian-package> <command-it-provides>`.
# Installs the package with apt when running as root and the command is missing; otherwise
# prints the exact command to run and returns 1 (the suite then reports its failure).
require_apt() {
  local pkg=$1 cmd=$2
  if command -v "$cmd" >/dev/null 2>&1; then
    return 0
  fi
  if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "installing $pkg (for $cmd)"
    if [ -z "${RIPE_APT_UPDATED:-}" ]; then
      DEBIAN_FRONTEND=noninteractive apt-get update -qq >/dev/null 2>&1 || true
      export RIPE_APT_UPDATED=1
    fi
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$pkg" >/dev/null 2>&1 || {
      echo "apt-get install $pkg failed"
      return 1
    }
    command -v "$cmd" >/dev/null 2>&1 && return 0
    echo "$pkg installed but $cmd is still missing"
    return 1
  fi
  echo "missing $cmd: run as root: apt-get install -y $pkg"
  return 1
}

# Path of the built release library (libripe.so) for suites that link against it.
ripe_lib_dir() {
  echo "${CARGO_TARGET_DIR:-$RIPE_ROOT/target}/release"
}

# nunit_bounded LIMIT_S XML ARGS...: runs `nunit-console ARGS...` in the current directory with a
# time limit, and returns its exit status (124 when the limit stopped it). NUnit 2.6 on Mono
# sometimes hangs at exit after its tests ran and its result was written (seen in a clean-clone CI
# run: the coherence tests finished in 0.2 s, then the process sat until its 300 s timeout). So
# once XML holds its closing </test-results>, the process has 10 s to exit and is then stopped
# with a line saying so; the result stands, since the callers read XML.
nunit_bounded() {
  local limit=$1 xml=$2
  shift 2
  rm -f "$xml"
  nunit-console "$@" &
  local pid=$! ticks=0 written=""
  while kill -0 "$pid" 2>/dev/null; do
    if [ -z "$written" ] && [ -f "$xml" ] && grep -q '</test-results>' "$xml" 2>/dev/null; then
      written=$ticks
    fi
    if [ -n "$written" ] && [ $((ticks - written)) -ge 20 ]; then
      echo "nunit-console wrote $xml but did not exit within 10 s: stopped (the NUnit 2.6 exit hang on Mono)" >&2
      kill "$pid" 2>/dev/null; sleep 1; kill -9 "$pid" 2>/dev/null
      wait "$pid" 2>/dev/null
      return 0
    fi
    if [ "$ticks" -ge $((limit * 2)) ]; then
      echo "nunit-console ran past ${limit} s: stopped" >&2
      kill "$pid" 2>/dev/null; sleep 1; kill -9 "$pid" 2>/dev/null
      wait "$pid" 2>/dev/null
      return 124
    fi
    sleep 0.5
    ticks=$((ticks + 1))
  done
  wait "$pid"
}
