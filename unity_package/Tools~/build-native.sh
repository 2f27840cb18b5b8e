#!/usr/bin/env bash
# Builds the native ripe library for this machine (or a named Rust target) and puts it at its
# plug-in path under the package's Runtime/Plugins/, with the .meta file (Unity's import settings)
# that Tools~/plugin_metas.py writes for it. Neither is committed (.gitignore); a release carries
# them in the tarball Tools~/pack.py makes.
#
#   unity_package/Tools~/build-native.sh                         the host (Linux x86_64, macOS, Windows x86_64)
#   unity_package/Tools~/build-native.sh universal-apple-darwin  macOS universal: aarch64 + x86_64 joined by lipo
#   unity_package/Tools~/build-native.sh aarch64-linux-android   Quest / Android arm64, 16 KB page aligned
#                                                               (needs the NDK linker set up for cargo, e.g. cargo-ndk)
#   unity_package/Tools~/build-native.sh aarch64-apple-ios       iOS static library (on a Mac)
#
# A plain host build on a Mac is thin (that Mac's CPU); its .meta says so (plugin_metas.py reads
# the Mach-O header), so Unity does not offer it to the other CPU. Tools~ ends in a tilde, so Unity
# does not import this folder.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
package=$(dirname "$here")
repo=$(dirname "$package")
target=${1:-}
cd "$repo"
target_dir=${CARGO_TARGET_DIR:-$repo/target}

build() { # target (empty: host) → prints the release folder
  if [ -n "$1" ]; then
    cargo build --release -p ripe-ffi --target "$1" >&2
    echo "$target_dir/$1/release"
  else
    cargo build --release -p ripe-ffi >&2
    echo "$target_dir/release"
  fi
}

plugins="$package/Runtime/Plugins"
case "${target:-$(uname -s)-$(uname -m)}" in
  Linux-x86_64|x86_64-unknown-linux-gnu) out=$(build "$target"); src=$out/libripe.so; dst=Linux/x86_64/libripe.so ;;
  Darwin-*|*-apple-darwin)               out=$(build "$target"); src=$out/libripe.dylib; dst=macOS/libripe.dylib ;;
  universal-apple-darwin)
    a=$(build aarch64-apple-darwin); x=$(build x86_64-apple-darwin)
    mkdir -p "$target_dir/universal-apple-darwin/release"
    src=$target_dir/universal-apple-darwin/release/libripe.dylib
    lipo -create "$a/libripe.dylib" "$x/libripe.dylib" -output "$src"
    dst=macOS/libripe.dylib ;;
  MINGW*-x86_64|MSYS*-x86_64|CYGWIN*-x86_64|x86_64-pc-windows-*) out=$(build "$target"); src=$out/ripe.dll; dst=Windows/x86_64/ripe.dll ;;
  aarch64-linux-android)
    # Android 15+ devices may use 16 KB memory pages: align the library's segments to 16 KB.
    export RUSTFLAGS="${RUSTFLAGS:-} -C link-arg=-Wl,-z,max-page-size=16384"
    out=$(build "$target"); src=$out/libripe.so; dst=Android/arm64-v8a/libripe.so ;;
  aarch64-apple-ios)                     out=$(build "$target"); src=$out/libripe.a; dst=iOS/libripe.a ;;
  *) echo "build-native.sh: no plug-in folder for ${target:-$(uname -s)-$(uname -m)}" >&2; exit 2 ;;
esac

mkdir -p "$(dirname "$plugins/$dst")"
cp "$src" "$plugins/$dst"
python3 "$here/plugin_metas.py" "$package" >/dev/null
echo "copied $src -> unity_package/Runtime/Plugins/$dst (with its .meta)"
