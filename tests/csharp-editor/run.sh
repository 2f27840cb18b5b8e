#!/usr/bin/env bash
# Suite csharp-editor: the Unity package's editor side on Mono, without a Unity install.
#   1. the layout logic (unity_package/Runtime/Layout/Core) compiles with no UnityEngine at all;
#   2. the Unity stand-in (tests/unity_stub) compiles, then the whole Runtime, the Editor code and
#      the VirtualMarket sample compile against it (every API they use must exist there, and each
#      stand-in member names its source in Unity's C# reference);
#   3. NUnit runs the layout tests (unity_package/Tests/Editor) and the package coherence tests.
# Each compile step counts as one test. Last line: `N passed, N failed`.
set -u -o pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
export RIPE_ROOT="${RIPE_ROOT:-$root}"
# shellcheck source=../lib/require.sh
source tests/lib/require.sh

passed=0
failed=0
# `N passed` counts NUnit tests only; a passing step (a compile, a check) is counted on the line
# before the last ("N checks ok"), a failing one as failed.
checks=0
pass() { echo "ok: $1"; checks=$((checks + 1)); }
fail() { echo "FAILED: $1"; failed=$((failed + 1)); }
finish() {
  echo "$checks checks ok (steps, not counted as tests)"
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
  exit $?
}

ok=1
require_apt mono-mcs mcs || ok=0
require_apt nunit-console nunit-console || ok=0
nunit_dll=$(ls /usr/lib/cli/nunit.framework-2*/nunit.framework.dll 2>/dev/null | head -n 1)
if [ -z "$nunit_dll" ] && [ "$ok" -eq 1 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends libnunit-cil-dev >/dev/null 2>&1 || true
  else
    echo "missing nunit.framework.dll: run as root: apt-get install -y libnunit-cil-dev"
  fi
  nunit_dll=$(ls /usr/lib/cli/nunit.framework-2*/nunit.framework.dll 2>/dev/null | head -n 1)
fi
if [ "$ok" -eq 0 ] || [ -z "$nunit_dll" ]; then
  fail "toolchain (mcs, nunit-console, libnunit-cil-dev)"
  finish
fi

pkg=unity_package
out=tests/build/csharp-editor
rm -rf "$out"
mkdir -p "$out"
MCS=(mcs -nologo -langversion:7.2 -warnaserror+ -nowarn:1591,0618)

# Files under a folder, sorted, NUL-safe enough for our own tree (no spaces in package paths).
cs_under() { find "$@" -name '*.cs' -type f 2>/dev/null | LC_ALL=C sort; }

compile() { # name, output, then mcs arguments and sources
  local name=$1 dll=$2
  shift 2
  if "${MCS[@]}" -target:library -out:"$dll" "$@" >"$out/log.txt" 2>&1; then
    pass "$name"
    return 0
  fi
  sed -n '1,40p' "$out/log.txt"
  fail "$name"
  return 1
}

# 1. Layout logic, no UnityEngine.
mapfile -t core < <(cs_under "$pkg/Runtime/Layout/Core")
# SeedSequence derives its seeds with the runtime's SeedMix (plain C#: no UnityEngine, no native
# calls); both live in the Ripe.Runtime assembly in Unity.
compile "layout logic compiles without UnityEngine" "$out/Ripe.Layout.Core.dll" "${core[@]}" \
  "$pkg/Runtime/Native/SeedMix.cs"

# 2. The stand-in: the runtime's UnityEngine files plus the editor's Editor*.cs additions, then UnityEditor.
mapfile -t engine < <(cs_under tests/unity_stub -not -path 'tests/unity_stub/UnityEditor/*' -not -path 'tests/unity_stub/XRI/*')
engine_ok=0
compile "UnityEngine stand-in compiles" "$out/UnityEngine.dll" -unsafe "${engine[@]}" && engine_ok=1
editor_stub_ok=0
if [ "$engine_ok" -eq 1 ]; then
  mapfile -t editor_stub < <(cs_under tests/unity_stub/UnityEditor)
  compile "UnityEditor stand-in compiles" "$out/UnityEditor.dll" -r:"$out/UnityEngine.dll" "${editor_stub[@]}" && editor_stub_ok=1
else
  fail "UnityEditor stand-in compiles (needs UnityEngine)"
fi

runtime_ok=0
if [ "$engine_ok" -eq 1 ]; then
  mapfile -t runtime < <(cs_under "$pkg/Runtime" -not -path '*/Generated/*')
  # The generated P/Invoke declarations use C# 9 native-sized integers; Mono's mcs (C# 7) spells
  # them System.IntPtr / System.UIntPtr, the same types (as tests/csharp/run.sh does).
  gen="$pkg/Runtime/Native/Generated/NativeMethods.g.cs"
  if [ -f "$gen" ]; then
    sed -E 's/\bnuint\b/System.UIntPtr/g; s/\bnint\b/System.IntPtr/g' "$gen" >"$out/NativeMethods.mono.cs"
    runtime+=("$out/NativeMethods.mono.cs")
  fi
  # 649/414: fields Unity serialises are assigned by Unity, not by code.
  compile "Runtime (with Layout) compiles against the stand-in" "$out/Ripe.Runtime.dll" -unsafe -define:RIPE_PHYSICS -nowarn:414,649,1691 \
    -r:"$out/UnityEngine.dll" "${runtime[@]}" && runtime_ok=1
else
  fail "Runtime compiles (needs UnityEngine stand-in)"
fi

editor_ok=0
if [ "$runtime_ok" -eq 1 ] && [ "$editor_stub_ok" -eq 1 ]; then
  mapfile -t editor < <(cs_under "$pkg/Editor")
  compile "Editor compiles against the stand-in" "$out/Ripe.Editor.dll" -unsafe -nowarn:414,649 \
    -r:"$out/UnityEngine.dll" -r:"$out/UnityEditor.dll" -r:"$out/Ripe.Runtime.dll" "${editor[@]}" && editor_ok=1
else
  fail "Editor compiles (needs the Runtime and the stand-in)"
fi

mapfile -t sample < <(cs_under "$pkg/Samples~")
if [ "${#sample[@]}" -gt 0 ]; then
  if [ "$editor_ok" -eq 1 ]; then
    compile "Samples~ compile against the stand-in" "$out/Ripe.Samples.dll" -nowarn:414,649 \
      -r:"$out/UnityEngine.dll" -r:"$out/UnityEditor.dll" -r:"$out/Ripe.Runtime.dll" -r:"$out/Ripe.Editor.dll" "${sample[@]}"
  else
    fail "Samples~ compile (needs the Editor)"
  fi
fi

# 3. NUnit: layout tests against the Unity-free logic; coherence tests read the package files.
mapfile -t tests < <(cs_under "$pkg/Tests/Editor")
mapfile -t coherence < <(cs_under tests/csharp-editor -maxdepth 1)
mapfile -t native_tests < <(cs_under tests/csharp-editor/native)
run_nunit() { # name, dll
  local name=$1 dll=$2 xml="$out/$1.xml"
  (cd "$out" && nunit_bounded 300 "$name.xml" -nologo -noshadow -xml="$name.xml" "$(basename "$dll")") >"$out/$name.log" 2>&1
  if [ ! -f "$xml" ]; then
    sed -n '1,60p' "$out/$name.log"
    fail "$name: nunit-console produced no result"
    return
  fi
  grep -E '^(Tests run|  Not run)' "$out/$name.log"
  sed -n '/^Errors and Failures:/,$p' "$out/$name.log" | grep -vE '^at (System|\(wrapper)' | sed -n '1,80p'
  local total failures errors notrun
  total=$(sed -n 's/.*<test-results[^>]* total="\([0-9]*\)".*/\1/p' "$xml")
  failures=$(sed -n 's/.*<test-results[^>]* failures="\([0-9]*\)".*/\1/p' "$xml")
  errors=$(sed -n 's/.*<test-results[^>]* errors="\([0-9]*\)".*/\1/p' "$xml")
  notrun=$(sed -n 's/.*<test-results[^>]* not-run="\([0-9]*\)".*/\1/p' "$xml")
  local bad=$((failures + errors))
  echo "$name: $total run, $bad failed, $notrun not run"
  passed=$((passed + total - bad))
  failed=$((failed + bad + notrun))
}
if compile "layout tests compile" "$out/Ripe.Layout.Tests.dll" -r:"$out/Ripe.Layout.Core.dll" -r:"$nunit_dll" "${tests[@]}"; then
  run_nunit layout-tests "$out/Ripe.Layout.Tests.dll"
fi
cp "$nunit_dll" "$out/"
mapfile -t asset_tests < <(cs_under tests/csharp-editor/assets)
if [ "$runtime_ok" -eq 1 ]; then
  cp "$out/UnityEngine.dll" "$out/Ripe.Runtime.dll" "$out/" 2>/dev/null || true
  if compile "layout asset tests compile" "$out/Ripe.Layout.Assets.Tests.dll" -r:"$out/Ripe.Runtime.dll" -r:"$out/UnityEngine.dll" \
      -r:"$nunit_dll" "${asset_tests[@]}"; then
    run_nunit layout-assets "$out/Ripe.Layout.Assets.Tests.dll"
  fi
else
  fail "layout asset tests (need the Runtime)"
fi
if compile "coherence tests compile" "$out/Ripe.Package.Coherence.dll" -r:"$nunit_dll" "${coherence[@]}"; then
  export RIPE_PACKAGE="$root/$pkg"
  RIPE_RUNTIME_DLL=""
  [ "$runtime_ok" -eq 1 ] && RIPE_RUNTIME_DLL="$root/$out/Ripe.Runtime.dll"
  export RIPE_RUNTIME_DLL
  run_nunit coherence "$out/Ripe.Package.Coherence.dll"
fi

# 4. The importer's preset reader against the real native library and the shipped presets
#    (the .NET layer, the layout logic and NativePresetReader.cs; none of them touches UnityEngine).
libdir=$(ripe_lib_dir)
gen="$pkg/Runtime/Native/Generated/NativeMethods.g.cs"
if [ ! -f "$libdir/libripe.so" ]; then
  fail "native preset reader: $libdir/libripe.so is missing (cargo build --release -p ripe-ffi)"
elif [ ! -f "$gen" ]; then
  fail "native preset reader: $gen is missing"
else
  sed -E 's/\bnuint\b/System.UIntPtr/g; s/\bnint\b/System.IntPtr/g' "$gen" >"$out/NativeMethods.reader.cs"
  mapfile -t dotnet < <(cs_under "$pkg/Runtime/Native" -not -path '*/Generated/*')
  if compile "native preset reader compiles without UnityEngine" "$out/Ripe.Editor.Reader.Tests.dll" -unsafe \
      -r:"$nunit_dll" "${dotnet[@]}" "$out/NativeMethods.reader.cs" "${core[@]}" "$pkg/Editor/NativePresetReader.cs" "${native_tests[@]}"; then
    saved_ld=${LD_LIBRARY_PATH:-}
    export LD_LIBRARY_PATH="$libdir${saved_ld:+:$saved_ld}"
    run_nunit native-reader "$out/Ripe.Editor.Reader.Tests.dll"
    export LD_LIBRARY_PATH="$saved_ld"
  fi
fi

finish
