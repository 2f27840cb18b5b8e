#!/usr/bin/env bash
# ASTC suite: the encoder in rust/ripe/src/export/astc.rs against Arm's reference codec
# (`astcenc`, Debian package astcenc, installed by require_apt).
#
# For every built-in species' day-0 base (RGB albedo, alpha = smoothness as the Unity layer holds
# it) and every footprint the encoder writes:
#   1. Arm's decoder (`astcenc -dl`) reads our blocks as our own decoder does: no channel of any
#      texel differs by more than 1 (the 16 → 8 bit rounding of the decoded value);
#   2. at 6x6, the footprint the Unity layer uses, the quality is near Arm's: our PSNR (RGBA) at
#      least that of Arm's `-fast` preset minus 2 dB (worst today: Fuji's red streaks over its
#      yellow-green ground, 1.6 dB under, where one partition cannot hold both colours; most
#      species are 1-6 dB above `-fast`). The other footprints' figures are printed; there
#      the encoder (one partition, bits-only ranges) is up to 5 dB under Arm's at 4x4, which is
#      why the package uses 6x6 only.
# Prints the figures; last line `N passed, N failed`.
set -u -o pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
. tests/lib/require.sh
work="$root/tests/build/astc"
target="${CARGO_TARGET_DIR:-$root/target}/release"
ripe="${RIPE_BIN:-$target/ripe}"
tool="$target/examples/astc_tool"

setup_failed() {
  echo "$1"
  echo "0 passed, 1 failed"
  exit 1
}

require_apt astcenc astcenc || setup_failed "astcenc (Arm's reference codec) is required"
cargo build --release -p ripe --example astc_tool >/dev/null 2>&1 || setup_failed "cargo build --example astc_tool failed"
if [ ! -x "$ripe" ]; then
  cargo build --release -p ripe-cli >/dev/null 2>&1 || setup_failed "cargo build -p ripe-cli failed"
fi

rm -rf "$work"
mkdir -p "$work"
passed=0
failed=0
check() { # name command...: counts the command's success
  local name=$1
  shift
  if "$@"; then
    passed=$((passed + 1))
  else
    echo "FAIL: $name"
    failed=$((failed + 1))
  fi
}

mapfile -t presets < <("$ripe" presets 2>/dev/null | cut -d' ' -f1)
[ "${#presets[@]}" -gt 0 ] || setup_failed "ripe presets listed nothing"
for preset in "${presets[@]}"; do
  dir="$work/$preset"
  if ! "$ripe" generate "$preset" --seed 2 --count 1 --size 128 --format obj --out "$dir" >/dev/null 2>&1; then
    echo "FAIL: ripe generate $preset"
    failed=$((failed + 1))
    continue
  fi
  albedo=$(find "$dir" -name '*_albedo.png' | head -n 1)
  rough=$(find "$dir" -name '*_roughness.png' | head -n 1)
  base="$dir/base.png"
  "$tool" smooth "$albedo" "$rough" "$base" || { failed=$((failed + 1)); continue; }
  for fp in 4x4 5x5 6x6 8x8; do
    "$tool" encode "$base" "$dir/ours_$fp.astc" "$fp" >/dev/null
    "$tool" decode "$dir/ours_$fp.astc" "$dir/ours_$fp.png"
    astcenc -dl "$dir/ours_$fp.astc" "$dir/arm_reads_ours_$fp.png" -silent >/dev/null 2>&1
    same=$("$tool" compare "$dir/ours_$fp.png" "$dir/arm_reads_ours_$fp.png" 2>&1)
    max=${same##*max_diff }
    check "$preset $fp: Arm's decoder reads our blocks differently ($same)" [ "${max:-999}" -le 1 ]
    astcenc -cl "$base" "$dir/arm_$fp.astc" "$fp" -fast -silent >/dev/null 2>&1
    astcenc -dl "$dir/arm_$fp.astc" "$dir/arm_$fp.png" -silent >/dev/null 2>&1
    ours=$("$tool" compare "$base" "$dir/ours_$fp.png" 2>&1 | sed -E 's/.*psnr_rgba ([0-9.]+).*/\1/')
    arm=$("$tool" compare "$base" "$dir/arm_$fp.png" 2>&1 | sed -E 's/.*psnr_rgba ([0-9.]+).*/\1/')
    echo "$preset $fp: PSNR (RGBA) ours $ours dB, astcenc -fast $arm dB"
    if [ "$fp" = 6x6 ]; then
      check "$preset $fp: ours $ours dB is more than 2 dB under astcenc -fast's $arm dB" \
        python3 -c "import sys; sys.exit(0 if float('$ours') >= float('$arm') - 2.0 else 1)"
    fi
  done
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
