#!/usr/bin/env bash
# The shader suite: the Unity package's shaders compiled with open compilers against the include
# stand-ins under tests/shaders/include (see tests/shaders/compile.py and Documentation~/shaders.md).
#
#   1. the .shader files are what tests/shaders/generate.py writes (one description, four files);
#   2. the harness fails where it must: the shaders as they were before issue 13 (a parameter named
#      `unorm`, reserved in HLSL) do not compile; with that renamed they compile but fail the stereo,
#      UsePass and PackageRequirements checks;
#   3. every shader: the covering subset (every keyword value on every target, every pair of
#      keyword values; every stand-in version), glslang + spirv-val + GLSL ES / MSL round trips +
#      the stereo and SRP Batcher checks, and Slang as a second front end.
# Needs glslang-tools, spirv-tools, spirv-cross (Debian) and slangpy (PyPI): installed when root,
# otherwise the exact command is printed and the suite fails.
# The full sweep (every keyword combination) is separate: python3 tests/shaders/compile.py --full
# Last line: `N passed, N failed`.
set -u -o pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
export RIPE_ROOT="$root"
. tests/lib/require.sh

passed=0
failed=0
ok() { echo "ok: $*"; passed=$((passed + 1)); }
bad() { echo "FAILED: $*"; failed=$((failed + 1)); }
finish() { echo "$passed passed, $failed failed"; [ "$failed" -eq 0 ]; exit $?; }

require_apt glslang-tools glslangValidator || { bad "glslang-tools (glslangValidator) is not installed"; finish; }
require_apt spirv-tools spirv-val || { bad "spirv-tools (spirv-val) is not installed"; finish; }
require_apt spirv-cross spirv-cross || { bad "spirv-cross is not installed"; finish; }
if ! python3 -c "import slangpy" >/dev/null 2>&1; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "installing slangpy (PyPI, the second front end)"
    python3 -m pip install -q slangpy >/dev/null 2>&1 || true
  fi
  python3 -c "import slangpy" >/dev/null 2>&1 || { bad "slangpy missing: run: python3 -m pip install slangpy"; finish; }
fi

py=tests/shaders/compile.py
# True when glslang's errors point at the line of known-bad/original/RipeAgeing.hlsl that names a
# parameter `unorm` (glslang says "')' : Expected" there: it parses unorm as a type modifier).
unorm_line() {
  local f=tests/shaders/known-bad/original/RipeAgeing.hlsl n
  n=$(grep -n 'float unorm)' "$f" | cut -d: -f1)
  [ -n "$n" ] && grep -q "RipeAgeing.hlsl:$n: " <<<"$1"
}
start=$(date +%s)

# 1. Generated files are current.
if out=$(python3 tests/shaders/generate.py --check 2>&1); then ok "shaders match tests/shaders/generate.py"; else echo "$out"; bad "shaders out of date"; fi

# 2. The harness catches the known-bad shaders.
out=$(python3 "$py" --quick --no-slang --shader tests/shaders/known-bad/original/RipeProduce.shader 2>&1)
if [ $? -ne 0 ] && unorm_line "$out" && grep -q "\[glslang HLSL\]" <<<"$out"; then
  ok "known bad: the original built-in shader (parameter named unorm) fails to compile on every target: $(grep -c '^FAIL' <<<"$out") failures"
else
  echo "$out" | tail -20; bad "known bad: the original built-in shader passed or failed for another reason"
fi
out=$(python3 "$py" --quick --no-slang --shader tests/shaders/known-bad/original/RipeProduceURP.shader 2>&1)
if [ $? -ne 0 ] && unorm_line "$out" && grep -q "\[PackageRequirements\]" <<<"$out" && grep -q "\[UsePass\]" <<<"$out"; then
  ok "known bad: the original URP shader fails (unorm, no PackageRequirements, UsePass of Lit)"
else
  echo "$out" | tail -20; bad "known bad: the original URP shader was not caught as expected"
fi
out=$(python3 "$py" --quick --no-slang --shader tests/shaders/known-bad/no-stereo/RipeProduce.shader --shader tests/shaders/known-bad/no-stereo/RipeProduceURP.shader 2>&1)
if [ $? -ne 0 ] && grep -q "\[stereo\]" <<<"$out" && ! grep -q "\[glslang HLSL\]" <<<"$out"; then
  ok "known bad: the original shaders with unorm renamed compile but fail the stereo checks ($(grep -c '\[stereo\]' <<<"$out") variants)"
else
  echo "$out" | tail -20; bad "known bad: the shaders without stereo support were not caught by the stereo checks"
fi

# The eye index must be set up in the fragment before eye-indexed screen textures are read: the
# package's URP shader with UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX taken out of its forward
# fragment must fail (screen-space shadows and SSAO in stereo variants).
tmp=$(mktemp -d)
cp unity_package/Runtime/Shaders/*.hlsl unity_package/Runtime/Shaders/*.cginc unity_package/Runtime/Shaders/RipeProduceURP.shader "$tmp/"
python3 - "$tmp/RipeProduceURP.hlsl" <<'PY'
import sys
p = sys.argv[1]
s = open(p).read()
i = s.index("half4 RipeForwardFragment")
j = s.index("UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX(input);", i)
open(p, "w").write(s[:j] + s[j + len("UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX(input);"):])
PY
out=$(python3 "$py" --quick --no-slang --pass ForwardLit --with _MAIN_LIGHT_SHADOWS_SCREEN,_SCREEN_SPACE_OCCLUSION --shader "$tmp/RipeProduceURP.shader" 2>&1)
if [ $? -ne 0 ] && grep -q "never sets the eye index" <<<"$out" && ! grep -q "\[glslang HLSL\]" <<<"$out"; then
  ok "known bad: a forward fragment without UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX fails the stereo check ($(grep -c 'never sets the eye index' <<<"$out") variants)"
else
  echo "$out" | tail -20; bad "known bad: the missing fragment eye-index setup was not caught"
fi
rm -rf "$tmp"

# 3. The package's shaders, the covering subset, per pipeline (the live and baked shader of a
# pipeline differ only by RIPE_BAKED, which the covering array treats as one more keyword).
jobs=$(nproc 2>/dev/null || echo 2)
sd=unity_package/Runtime/Shaders
for pair in "RipeProduce.shader RipeProduceBaked.shader" "RipeProduceURP.shader RipeProduceBakedURP.shader"; do
  set -- $pair
  name="$1 + $2"
  if out=$(python3 "$py" --jobs "$jobs" --shader "$sd/$1" --shader "$sd/$2" 2>&1); then
    ok "$name: $(grep -aE '^[0-9]+ variants' <<<"$out")"
  else
    grep -av '^  Ripe' <<<"$out" | head -80
    bad "$name: $(grep -aE '^[0-9]+ failures' <<<"$out")"
  fi
  grep -aE '^  Ripe|^note' <<<"$out" | sed 's/^/    /'
done
others=$(ls "$sd"/*.shader | grep -vE '/(RipeProduce|RipeProduceBaked|RipeProduceURP|RipeProduceBakedURP)\.shader$' || true)
for shader in $others; do
  if out=$(python3 "$py" --jobs "$jobs" --shader "$shader" 2>&1); then ok "$(basename "$shader"): $(grep -aE '^[0-9]+ variants' <<<"$out")"; else grep -av '^  Ripe' <<<"$out" | head -80; bad "$(basename "$shader")"; fi
done
echo "shader suite: $(( $(date +%s) - start )) s"
finish
