#!/usr/bin/env bash
# The C# suite: the Unity package's .NET layer and tests on Mono, against the real native library.
#
#   1. package files: every .meta this package needs (tests/csharp/metas.py --check); the .NET
#      layer (Runtime/Native) has no UnityEngine reference.
#   2. compile the .NET layer (mcs -unsafe) with the generated P/Invoke declarations.
#   3. compile the UnityEngine stand-in (tests/unity_stub) and the whole Unity layer against it.
#   4. compile the NUnit tests (unity_package/Tests/Runtime) and run them with nunit-console,
#      LD_LIBRARY_PATH pointing at ${CARGO_TARGET_DIR:-target}/release/libripe.so.
#   4b. lifecycle tests (tests/csharp/lifecycle) against the behaving stand-in and the library;
#   4c. pack the UPM tarball (Tools~/pack.py), check it, load the library from it on Mono;
#   5. compile and run the budget benchmark (tests/csharp/bench): printed, not timed;
#   6. the spawn / live-upload benchmark (tests/csharp/bench-unity): printed, not timed.
# Last line: `N passed, N failed`: N passed counts NUnit tests only; a failed step or check (a
# compile, a grep, the tarball) counts as failed. Passing steps are listed and counted on the line
# before ("N checks ok"), not as test passes.
set -u -o pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
export RIPE_ROOT="$root"
. tests/lib/require.sh

passed=0
failed=0
checks=0
ok() { echo "ok: $*"; checks=$((checks + 1)); }
bad() { echo "FAILED: $*"; failed=$((failed + 1)); }
finish() { echo "$checks checks ok (steps and greps, not counted as tests)"; echo "$passed passed, $failed failed"; [ "$failed" -eq 0 ]; exit $?; }

require_apt mono-mcs mcs || { bad "mono-mcs (mcs) is not installed"; finish; }
require_apt nunit-console nunit-console || { bad "nunit-console is not installed"; finish; }
nunit_dll=$(ls /usr/lib/cli/nunit.framework-2.6*/nunit.framework.dll 2>/dev/null | head -n 1)
if [ -z "$nunit_dll" ]; then
  if [ "$(id -u)" -eq 0 ]; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends libnunit-cil-dev >/dev/null 2>&1
    nunit_dll=$(ls /usr/lib/cli/nunit.framework-2.6*/nunit.framework.dll 2>/dev/null | head -n 1)
  fi
  [ -n "$nunit_dll" ] || { bad "nunit.framework.dll missing: run as root: apt-get install -y libnunit-cil-dev"; finish; }
fi

libdir=$(ripe_lib_dir)
if [ ! -f "$libdir/libripe.so" ]; then
  echo "building the native library (cargo build --release -p ripe-ffi)"
  cargo build --release -p ripe-ffi >/dev/null 2>&1 || true
fi

pkg=unity_package
build=tests/build/csharp
rm -rf "$build"
mkdir -p "$build"

# 1. Package files.
if out=$(python3 tests/csharp/metas.py --check 2>&1); then ok ".meta files"; else echo "$out"; bad ".meta files (fix: python3 tests/csharp/metas.py --write)"; fi
if grep -rlE '^\s*using\s+UnityEngine|UnityEngine\.' "$pkg/Runtime/Native" --include='*.cs'; then
  bad "the .NET layer (Runtime/Native) must not reference UnityEngine (files above)"
else
  ok ".NET layer has no UnityEngine reference"
fi
if grep -q '"version": "0.1.0"' "$pkg/package.json" && grep -q 'PackageVersion = "0.1.0"' "$pkg/Runtime/Native/RipeLibrary.cs" && grep -q '## \[0.1.0\]' "$pkg/CHANGELOG.md"; then
  ok "package.json, RipeLibrary.PackageVersion and CHANGELOG.md agree on 0.1.0"
else
  bad "package version differs between package.json, RipeLibrary.cs and CHANGELOG.md"
fi

# The generated declarations use C# 9 (csbindgen's defaults, which Unity 2021.3 compiles):
# native-sized integers, which Mono's mcs (C# 7) spells System.IntPtr / System.UIntPtr (the same
# types), and unmanaged function pointers, which cross the ABI as plain pointers (System.IntPtr
# here; the .NET layer does not call the one function that takes one, ripe_mesh_generate_batch).
gen="$pkg/Runtime/Native/Generated/NativeMethods.g.cs"
if [ ! -f "$gen" ]; then
  bad "$gen is missing (the FFI branch generates it)"
  finish
fi
sed -E 's/\bnuint\b/System.UIntPtr/g; s/\bnint\b/System.IntPtr/g; s/delegate\* unmanaged\[Cdecl\]<[^>]*>/System.IntPtr/g' "$gen" > "$build/NativeMethods.mono.cs"
if grep -q "AllLods = 0x$(printf '%X' "$(sed -nE 's/^#define RIPE_ALL_LODS ([0-9]+).*/\1/p' bindings/ripe.h)")" "$pkg/Runtime/Native/ProduceMesh.cs"; then
  ok "ProduceMesh.AllLods equals RIPE_ALL_LODS of bindings/ripe.h"
else
  bad "ProduceMesh.AllLods differs from RIPE_ALL_LODS of bindings/ripe.h"
fi
mapfile -t dotnet_src < <(find "$pkg/Runtime/Native" -name '*.cs' ! -path '*/Generated/*' | sort)

# 2. The .NET layer.
if mcs -langversion:7.2 -nologo -unsafe -optimize+ -warnaserror+ -nowarn:1591,1691 -target:library -out:"$build/Ripe.Runtime.dll" \
    "${dotnet_src[@]}" "$build/NativeMethods.mono.cs"; then
  ok "compile .NET layer"
else
  bad "compile .NET layer"
  finish
fi

# 3. UnityEngine stand-in, then the Unity layer against it.
mapfile -t stub_src < <(find tests/unity_stub -name '*.cs' ! -path '*/UnityEditor/*' ! -path '*/XRI/*' | sort)
if mcs -langversion:7.2 -nologo -unsafe -target:library -out:"$build/UnityEngine.dll" "${stub_src[@]}"; then
  ok "compile UnityEngine stand-in"
  mapfile -t unity_src < <(find "$pkg/Runtime" -name '*.cs' ! -path '*/Generated/*' | sort)
  # RIPE_PHYSICS: the physics module is present (Ripe.Runtime.asmdef versionDefines).
  if mcs -langversion:7.2 -nologo -unsafe -target:library -define:RIPE_PHYSICS -nowarn:414,649,1691 -r:"$build/UnityEngine.dll" -out:"$build/Ripe.Runtime.Unity.dll" \
      "${unity_src[@]}" "$build/NativeMethods.mono.cs"; then
    ok "compile Unity layer against the stand-in"
  else
    bad "compile Unity layer against the stand-in"
  fi
else
  bad "compile UnityEngine stand-in"
fi
for shader in "Ripe/Produce" "Ripe/Produce Baked" "Ripe/URP/Produce" "Ripe/URP/Produce Baked"; do
  if grep -rqF "Shader \"$shader\"" "$pkg/Runtime/Shaders"; then ok "shader \"$shader\" exists"; else bad "shader \"$shader\" is missing from Runtime/Shaders"; fi
done

# The Resources materials (what keeps the shaders in a player) reference shaders of the package by GUID.
mat_bad=$(for m in "$pkg"/Runtime/Resources/Ripe/*.mat; do
  g=$(sed -n 's/.*m_Shader: {fileID: 4800000, guid: \([0-9a-f]\{32\}\), type: 3}.*/\1/p' "$m")
  grep -lq "^guid: ${g:-none}$" "$pkg"/Runtime/Shaders/*.shader.meta 2>/dev/null || echo "$m"
done)
if [ -z "$mat_bad" ] && ls "$pkg"/Runtime/Resources/Ripe/*.mat >/dev/null 2>&1; then
  ok "every Resources material references a shader of the package"
else
  echo "$mat_bad"; bad "Resources materials whose shader GUID is no shader's .meta (files above)"
fi

# 4. NUnit tests on Mono against the real library.
mapfile -t test_src < <(find "$pkg/Tests/Runtime" -name '*.cs' | sort)
cp "$nunit_dll" "$build/"
if mcs -langversion:7.2 -nologo -unsafe -target:library -r:"$build/Ripe.Runtime.dll" -r:"$build/nunit.framework.dll" \
    -out:"$build/Ripe.Tests.Runtime.dll" "${test_src[@]}"; then
  ok "compile tests"
  if [ -f "$libdir/libripe.so" ]; then
    (cd "$build" && LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
      nunit_bounded 600 TestResult.xml -nologo -labels -xml=TestResult.xml Ripe.Tests.Runtime.dll) | grep -vE '^\s*$' | tail -n 60
    if [ -f "$build/TestResult.xml" ]; then
      read -r total bad_count < <(python3 - "$build/TestResult.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
r = ET.parse(sys.argv[1]).getroot()
cases = r.iter("test-case")
total = failed = 0
for c in cases:
    if c.get("executed") != "True":
        continue
    total += 1
    if c.get("success") != "True":
        failed += 1
print(total, failed)
PY
)
      passed=$((passed + total - bad_count))
      failed=$((failed + bad_count))
      [ "$total" -gt 0 ] || bad "no NUnit test ran"
    else
      bad "nunit-console wrote no result"
    fi
  else
    bad "$libdir/libripe.so is missing (cargo build --release -p ripe-ffi)"
  fi
else
  bad "compile tests"
fi

# 4b. The Unity layer through Unity's lifecycle: the behaving stand-in (tests/unity_stub) and the
#     real library (tests/csharp/lifecycle: spawning, baking, live ageing and tile upload).
if [ -f "$build/Ripe.Runtime.Unity.dll" ] && [ -f "$libdir/libripe.so" ]; then
  mapfile -t life_src < <(find tests/csharp/lifecycle -name '*.cs' | sort)
  if mcs -langversion:7.2 -nologo -unsafe -target:library -r:"$build/UnityEngine.dll" -r:"$build/Ripe.Runtime.Unity.dll" -r:"$build/nunit.framework.dll" \
      -out:"$build/Ripe.Tests.Lifecycle.dll" "${life_src[@]}"; then
    ok "compile lifecycle tests"
    (cd "$build" && LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
      nunit_bounded 600 Lifecycle.xml -nologo -labels -noshadow -xml=Lifecycle.xml Ripe.Tests.Lifecycle.dll) | grep -vE '^\s*$' | tail -n 40
    if [ -f "$build/Lifecycle.xml" ]; then
      read -r total bad_count < <(python3 - "$build/Lifecycle.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
r = ET.parse(sys.argv[1]).getroot()
total = failed = 0
for c in r.iter("test-case"):
    if c.get("executed") != "True":
        continue
    total += 1
    if c.get("success") != "True":
        failed += 1
print(total, failed)
PY
)
      passed=$((passed + total - bad_count))
      failed=$((failed + bad_count))
      [ "$total" -gt 0 ] || bad "no lifecycle test ran"
    else
      bad "nunit-console wrote no lifecycle result"
    fi
  else
    bad "compile lifecycle tests"
  fi
else
  bad "lifecycle tests need the Unity layer and $libdir/libripe.so"
fi

# 4c. The installable package: Tools~/pack.py makes the UPM tarball with the library built here;
#     it is unpacked and checked (.meta ↔ asset, npm-pack layout), and the library is loaded from it.
pkgdir="$build/tarball"
rm -rf "$pkgdir"
mkdir -p "$pkgdir"
if [ -f "$libdir/libripe.so" ] && python3 "$pkg/Tools~/pack.py" --out "$pkgdir" --lib "Runtime/Plugins/Linux/x86_64/libripe.so=$libdir/libripe.so"; then
  ok "pack the UPM tarball"
  tgz=$(ls "$pkgdir"/com.ripe.produce-*.tgz)
  if python3 tests/csharp/package/check_tarball.py "$tgz" "$pkgdir/unpacked"; then ok "tarball: every .meta has its asset and every asset its .meta"; else bad "tarball contents"; fi
  plug="$root/$pkgdir/unpacked/package/Runtime/Plugins/Linux/x86_64"
  if mcs -langversion:7.2 -nologo -r:"$build/Ripe.Runtime.dll" -out:"$build/LoadFromPackage.exe" tests/csharp/package/LoadFromPackage.cs \
      && (cd "$build" && LD_LIBRARY_PATH="$plug" timeout 60 mono LoadFromPackage.exe "$plug"); then
    ok "the library loads from the unpacked package on Mono"
  else
    bad "the library loads from the unpacked package on Mono"
  fi
else
  bad "pack the UPM tarball (Tools~/pack.py)"
fi
# No .meta in git without its asset in git.
orphans=$(git ls-files "$pkg" | python3 -c 'import sys; s=set(l.strip() for l in sys.stdin); d=set(); [d.update("/".join(p.split("/")[:i]) for i in range(1, len(p.split("/")))) for p in s]; print("\n".join(sorted(m for m in s if m.endswith(".meta") and m[:-5] not in s and m[:-5] not in d)))')
if [ -z "$orphans" ]; then ok "git holds no .meta without its asset"; else echo "$orphans"; bad "orphan .meta files in git"; fi

# 5. The budget benchmark (printed, never a pass/fail on time).
if mcs -langversion:7.2 -nologo -unsafe -optimize+ -r:"$build/Ripe.Runtime.dll" -out:"$build/RipeBench.exe" tests/csharp/bench/*.cs "$pkg/Tests/Runtime/TestPresetData.cs"; then
  if (cd "$build" && LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" timeout 300 mono RipeBench.exe ${RIPE_BENCH_ARGS:-}); then
    ok "budget benchmark ran"
  else
    bad "budget benchmark"
  fi
else
  bad "compile budget benchmark"
fi

# 4d. The optional XR Interaction Toolkit hook (Runtime/XR, compiled in Unity only with XRI 2.x/3.x):
#     against a stand-in of the XRI members it uses, in both namespace layouts; then a grab seeds a bruise.
xri_ok=1
for flavour in 2 3; do
  defs="-define:RIPE_XRI"; [ "$flavour" = 3 ] && defs="-define:RIPE_XRI -define:RIPE_XRI3 -define:XRI3_NAMESPACES"
  mkdir -p "$build/xri$flavour"
  if mcs -langversion:7.2 -nologo -target:library $defs -r:"$build/UnityEngine.dll" -out:"$build/xri$flavour/Unity.XR.Interaction.Toolkit.dll" tests/unity_stub/XRI/*.cs; then
    mcs -langversion:7.2 -nologo -target:library $defs -r:"$build/UnityEngine.dll" -r:"$build/Ripe.Runtime.Unity.dll" -r:"$build/xri$flavour/Unity.XR.Interaction.Toolkit.dll" \
      -out:"$build/xri$flavour/Ripe.XR.dll" "$pkg/Runtime/XR/GrabBruise.cs" || xri_ok=0
  else
    xri_ok=0
  fi
done
if [ "$xri_ok" -eq 1 ]; then ok "Ripe.XR compiles against XRI 2.x and 3.x layouts"; else bad "Ripe.XR compiles against XRI 2.x and 3.x layouts"; fi
if [ "$xri_ok" -eq 1 ] && cp "$build/UnityEngine.dll" "$build/Ripe.Runtime.Unity.dll" "$build/xri2/" && \
   mcs -langversion:7.2 -nologo -r:"$build/xri2/UnityEngine.dll" -r:"$build/xri2/Ripe.Runtime.Unity.dll" -r:"$build/xri2/Unity.XR.Interaction.Toolkit.dll" -r:"$build/xri2/Ripe.XR.dll" \
     -out:"$build/xri2/GrabBruiseCheck.exe" tests/csharp/xri/GrabBruiseCheck.cs && \
   (cd "$build/xri2" && LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" timeout 60 mono GrabBruiseCheck.exe); then
  ok "an XRI grab seeds a bruise where the hand is"
else
  bad "an XRI grab seeds a bruise where the hand is"
fi

# 6. The spawning and live-upload benchmark through the stand-in (printed, never a pass/fail on time).
if [ -f "$build/Ripe.Runtime.Unity.dll" ] && mcs -langversion:7.2 -nologo -unsafe -optimize+ -r:"$build/UnityEngine.dll" -r:"$build/Ripe.Runtime.Unity.dll" \
    -out:"$build/RipeSpawnBench.exe" tests/csharp/bench-unity/*.cs; then
  if (cd "$build" && LD_LIBRARY_PATH="$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" timeout 600 mono RipeSpawnBench.exe ${RIPE_SPAWN_BENCH_ARGS:-200 256 90 1}); then
    ok "spawn benchmark ran"
  else
    bad "spawn benchmark"
  fi
else
  bad "compile spawn benchmark"
fi

finish
