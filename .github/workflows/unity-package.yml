# Builds the native ripe library for every platform the Unity package ships, each on its own
# runner, with unity_package/Tools~/build-native.sh (macOS universal via lipo, Android arm64 with
# 16 KB page alignment), then packs them into one UPM tarball, com.ripe.produce-X.Y.Z.tgz, with
# Tools~/pack.py (npm-pack layout, a .meta for exactly the binaries present).
#
# It has never run: the repository's machine has no runners. Only the Linux x86_64 build and the
# packing are exercised, by tests/csharp/run.sh. See Documentation~/platforms.md.
name: unity-package

on:
  push:
    branches: [main]
    tags: ["v*"]
  pull_request:
  workflow_dispatch:

env:
  CARGO_TERM_COLOR: always

jobs:
  native:
    name: ${{ matrix.name }}
    runs-on: ${{ matrix.os }}
    strategy:
      fail-fast: false
      matrix:
        include:
          - { name: linux-x86_64,      os: ubuntu-22.04, build: "",                      targets: "",                                        plugin: Linux/x86_64/libripe.so,       test: true }
          - { name: windows-x86_64,    os: windows-2022, build: "x86_64-pc-windows-msvc", targets: "x86_64-pc-windows-msvc",                  plugin: Windows/x86_64/ripe.dll,       test: true }
          - { name: macos-universal,   os: macos-14,     build: universal-apple-darwin,   targets: "aarch64-apple-darwin x86_64-apple-darwin", plugin: macOS/libripe.dylib,           test: true }
          - { name: android-arm64-v8a, os: ubuntu-22.04, build: aarch64-linux-android,    targets: aarch64-linux-android,                     plugin: Android/arm64-v8a/libripe.so,  ndk: true }
          - { name: ios-arm64,         os: macos-14,     build: aarch64-apple-ios,        targets: aarch64-apple-ios,                         plugin: iOS/libripe.a }
    steps:
      - uses: actions/checkout@v4

      - name: Rust toolchain
        shell: bash
        run: |
          rustup toolchain install stable --profile minimal
          for t in ${{ matrix.targets }}; do rustup target add "$t"; done

      - name: Tests (host platforms)
        if: matrix.test
        shell: bash
        run: cargo test --release -p ripe -p ripe-ffi

      - name: Android NDK linker for cargo
        if: matrix.ndk
        shell: bash
        run: |
          ndk="$ANDROID_NDK_LATEST_HOME/toolchains/llvm/prebuilt/linux-x86_64/bin"
          echo "CARGO_TARGET_AARCH64_LINUX_ANDROID_LINKER=$ndk/aarch64-linux-android24-clang" >> "$GITHUB_ENV"
          echo "CC_aarch64_linux_android=$ndk/aarch64-linux-android24-clang" >> "$GITHUB_ENV"
          echo "AR_aarch64_linux_android=$ndk/llvm-ar" >> "$GITHUB_ENV"

      - name: Build and place at the plug-in path (with its .meta)
        shell: bash
        run: bash unity_package/Tools~/build-native.sh ${{ matrix.build }}

      - name: Check the Android library's 16 KB page alignment
        if: matrix.ndk
        shell: bash
        run: |
          "$ANDROID_NDK_LATEST_HOME/toolchains/llvm/prebuilt/linux-x86_64/bin/llvm-readelf" -lW \
            unity_package/Runtime/Plugins/Android/arm64-v8a/libripe.so | awk '$1 == "LOAD" { if ($NF != "0x4000") bad = 1 } END { exit bad }'

      - name: Check the macOS library is universal
        if: matrix.build == 'universal-apple-darwin'
        shell: bash
        run: lipo -archs unity_package/Runtime/Plugins/macOS/libripe.dylib | grep -q arm64 && lipo -archs unity_package/Runtime/Plugins/macOS/libripe.dylib | grep -q x86_64

      - uses: actions/upload-artifact@v4
        with:
          name: ripe-${{ matrix.name }}
          path: unity_package/Runtime/Plugins/${{ matrix.plugin }}
          if-no-files-found: error

  pack:
    needs: native
    runs-on: ubuntu-22.04
    steps:
      - uses: actions/checkout@v4
      - uses: actions/download-artifact@v4
        with:
          pattern: ripe-*
          path: libs
      - name: Pack the UPM tarball
        shell: bash
        run: |
          python3 unity_package/Tools~/pack.py --out dist \
            --lib Runtime/Plugins/Linux/x86_64/libripe.so=libs/ripe-linux-x86_64/libripe.so \
            --lib Runtime/Plugins/Windows/x86_64/ripe.dll=libs/ripe-windows-x86_64/ripe.dll \
            --lib Runtime/Plugins/macOS/libripe.dylib=libs/ripe-macos-universal/libripe.dylib \
            --lib Runtime/Plugins/Android/arm64-v8a/libripe.so=libs/ripe-android-arm64-v8a/libripe.so \
            --lib Runtime/Plugins/iOS/libripe.a=libs/ripe-ios-arm64/libripe.a
          python3 tests/csharp/package/check_tarball.py dist/com.ripe.produce-*.tgz unpacked
      - uses: actions/upload-artifact@v4
        with:
          name: com.ripe.produce
          path: dist/*.tgz
          if-no-files-found: error
