#!/usr/bin/env python3
"""Unity .meta files for the native plug-ins present under Runtime/Plugins, and for their folders.

Import settings per binary (which editor and player loads it, for which CPU) follow where it
lies; the macOS library's CPU is read from the Mach-O header, so a thin build (what
build-native.sh makes on one Mac) is marked for its own CPU and a lipo'd universal build
(the CI workflow) for both. GUIDs are MD5("com.ripe.produce/" + path)[:32], the scheme of
tests/csharp/metas.py, so a path keeps its GUID on every machine.

  plugin_metas.py PACKAGE_DIR        write .meta files for exactly the binaries present
  plugin_metas.py PACKAGE_DIR --list print the binaries found, one per line
"""
import hashlib
import os
import struct
import sys

PACKAGE = "com.ripe.produce"
TAIL = "  userData: \n  assetBundleName: \n  assetBundleVariant: \n"

# Plug-in binaries: path → (editor OS, editor CPU, [(first, key, CPU, extra settings)]).
# The macOS CPU "detect" is replaced by what the binary holds.
PLUGINS = {
    "Runtime/Plugins/Linux/x86_64/libripe.so": ("Linux", "x86_64", [("Standalone", "Linux64", "x86_64", [])]),
    "Runtime/Plugins/Windows/x86_64/ripe.dll": ("Windows", "x86_64", [("Standalone", "Win64", "x86_64", [])]),
    "Runtime/Plugins/macOS/libripe.dylib": ("OSX", "detect", [("Standalone", "OSXUniversal", "detect", [])]),
    "Runtime/Plugins/Android/arm64-v8a/libripe.so": (None, None, [("Android", "Android", "ARM64", [])]),
    "Runtime/Plugins/iOS/libripe.a": (None, None, [("iPhone", "iOS", "AnyCPU", [("AddToEmbeddedBinaries", "false"), ("CompileFlags", ""), ("FrameworkDependencies", "")])]),
}

MACHO_CPU = {0x01000007: "x86_64", 0x0100000C: "ARM64"}


def guid(path):
    return hashlib.md5((PACKAGE + "/" + path).encode("utf-8")).hexdigest()


def macho_cpu(path):
    """AnyCPU for a universal (fat) Mach-O holding x86_64 and arm64, else the one CPU it holds."""
    with open(path, "rb") as f:
        head = f.read(4096)
    magic = struct.unpack(">I", head[:4])[0]
    if magic in (0xCAFEBABE, 0xCAFEBABF):
        n = struct.unpack(">I", head[4:8])[0]
        step = 20 if magic == 0xCAFEBABE else 32
        cpus = set(MACHO_CPU.get(struct.unpack(">I", head[8 + i * step:12 + i * step])[0]) for i in range(n))
        if cpus >= {"x86_64", "ARM64"}:
            return "AnyCPU"
        cpus.discard(None)
        if len(cpus) == 1:
            return cpus.pop()
        raise SystemExit("plugin_metas: %s is a universal binary without x86_64 and arm64" % path)
    little = struct.unpack("<I", head[:4])[0]
    if little == 0xFEEDFACF:
        cpu = MACHO_CPU.get(struct.unpack("<I", head[4:8])[0])
        if cpu:
            return cpu
    raise SystemExit("plugin_metas: %s is not a 64-bit Mach-O library of x86_64 or arm64" % path)


def plugin_meta(g, editor_os, editor_cpu, platforms):
    """A PluginImporter .meta enabling the library for the editor on editor_os (None: no editor)
    and for the listed (first, key, cpu, extra settings) platforms, excluding every other."""
    any_excludes = {
        "Editor": 0 if editor_os else 1,
        "Linux64": 1, "OSXUniversal": 1, "Win64": 1, "Android": 1, "iOS": 1, "WebGL": 1, "Win": 1,
    }
    for first, key, _, _ in platforms:
        any_excludes[key] = 0
    s = "fileFormatVersion: 2\nguid: %s\nPluginImporter:\n  externalObjects: {}\n  serializedVersion: 2\n" % g
    s += "  iconMap: {}\n  executionOrder: {}\n  defineConstraints: []\n  isPreloaded: 0\n  isOverridable: 1\n"
    s += "  isExplicitlyReferenced: 0\n  validateReferences: 1\n  platformData:\n"
    s += "  - first:\n      : Any\n    second:\n      enabled: 0\n      settings:\n"
    for k in sorted(any_excludes):
        s += "        Exclude %s: %d\n" % (k, any_excludes[k])
    s += "  - first:\n      Any: \n    second:\n      enabled: 0\n      settings: {}\n"
    s += "  - first:\n      Editor: Editor\n    second:\n      enabled: %d\n      settings:\n" % (1 if editor_os else 0)
    s += "        CPU: %s\n        DefaultValueInitialized: true\n        OS: %s\n" % (editor_cpu or "AnyCPU", editor_os or "AnyOS")
    for first, key, cpu, extra in platforms:
        s += "  - first:\n      %s: %s\n    second:\n      enabled: 1\n      settings:\n" % (first, key)
        s += "        CPU: %s\n" % cpu
        for k, v in extra:
            s += "        %s: %s\n" % (k, v)
    return s + TAIL


def folder_meta(rel):
    return "fileFormatVersion: 2\nguid: %s\nfolderAsset: yes\nDefaultImporter:\n  externalObjects: {}\n%s" % (guid(rel), TAIL)


def present(package):
    return [rel for rel in sorted(PLUGINS) if os.path.isfile(os.path.join(package, rel))]


def write(package):
    """Writes the .meta of every binary present and of every folder above it; removes plug-in
    .meta files (and folders) whose binary is absent. Returns the binaries found."""
    found = present(package)
    keep = set()
    for rel in found:
        editor_os, editor_cpu, platforms = PLUGINS[rel]
        if editor_cpu == "detect":
            cpu = macho_cpu(os.path.join(package, rel))
            editor_cpu = cpu
            platforms = [(f, k, cpu, e) for f, k, _, e in platforms]
        text = plugin_meta(guid(rel), editor_os, editor_cpu, platforms)
        with open(os.path.join(package, rel + ".meta"), "w") as f:
            f.write(text)
        keep.add(rel)
        d = os.path.dirname(rel)
        while d.startswith("Runtime/Plugins"):
            keep.add(d)
            with open(os.path.join(package, d + ".meta"), "w") as f:
                f.write(folder_meta(d))
            d = os.path.dirname(d)
    # Nothing else under Runtime/Plugins keeps a .meta.
    root = os.path.join(package, "Runtime", "Plugins")
    for dirpath, dirnames, filenames in os.walk(root, topdown=False):
        for f in filenames:
            full = os.path.join(dirpath, f)
            rel = os.path.relpath(full, package).replace(os.sep, "/")
            if f.endswith(".meta") and rel[:-5] not in keep:
                os.remove(full)
        if dirpath != root and not os.listdir(dirpath):
            os.rmdir(dirpath)
    if not found and os.path.isdir(root) and not os.listdir(root):
        os.rmdir(root)
        if os.path.exists(root + ".meta"):
            os.remove(root + ".meta")
    return found


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    package = sys.argv[1]
    if "--list" in sys.argv[2:]:
        for rel in present(package):
            print(rel)
    else:
        for rel in write(package):
            print("meta: " + rel)
