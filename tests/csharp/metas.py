#!/usr/bin/env python3
"""Unity .meta files of the runtime package's files, with stable GUIDs.

Each GUID is the first 32 hex digits of MD5("com.ripe.produce/" + path inside the package), so
the same path always gets the same GUID on every machine and branch (Unity only needs GUIDs to be
unique and stable). Importer settings follow the asset's type; native plug-ins get their platform
settings from unity_package/Tools~/plugin_metas.py (written with the binaries, never in git).

  metas.py --write   create or refresh the .meta files this engineer owns
  metas.py --check   exit 1 listing every missing or stale one (run by tests/csharp/run.sh)
"""
import hashlib
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "unity_package")
PACKAGE = "com.ripe.produce"

# Paths (inside the package) owned by other engineers: their .meta files are theirs too.
NOT_MINE = ("Editor", "Samples~", "Documentation~", "Runtime/Layout", "Tests/Editor", "Tools~")

# Runtime/Plugins is not in git: the native binaries and their .meta files (import settings per
# platform) are written by Tools~/build-native.sh and Tools~/pack.py for the binaries present
# (Tools~/plugin_metas.py), so git never holds a .meta without its asset.
GENERATED = ("Runtime/Plugins",)


def guid(path):
    return hashlib.md5((PACKAGE + "/" + path).encode("utf-8")).hexdigest()


TAIL = "  userData: \n  assetBundleName: \n  assetBundleVariant: \n"


def meta_for(path, is_dir):
    g = guid(path)
    head = "fileFormatVersion: 2\nguid: %s\n" % g
    if is_dir:
        return head + "folderAsset: yes\nDefaultImporter:\n  externalObjects: {}\n" + TAIL
    ext = os.path.splitext(path)[1]
    if ext == ".cs":
        return head + ("MonoImporter:\n  externalObjects: {}\n  serializedVersion: 2\n  defaultReferences: []\n"
                       "  executionOrder: 0\n  icon: {instanceID: 0}\n") + TAIL
    if ext == ".asmdef":
        return head + "AssemblyDefinitionImporter:\n  externalObjects: {}\n" + TAIL
    if ext == ".shader":
        return head + "ShaderImporter:\n  externalObjects: {}\n  defaultTextures: []\n  nonModifiableTextures: []\n" + TAIL
    if ext in (".hlsl", ".cginc"):
        return head + "ShaderIncludeImporter:\n  externalObjects: {}\n" + TAIL
    if path == "package.json":
        return head + "PackageManifestImporter:\n  externalObjects: {}\n" + TAIL
    if ext == ".mat":
        return head + "NativeFormatImporter:\n  externalObjects: {}\n  mainObjectFileID: 2100000\n" + TAIL
    if ext == ".xml":
        return head + "TextScriptImporter:\n  externalObjects: {}\n" + TAIL
    if ext in (".md", ".json", ".txt"):
        return head + "TextScriptImporter:\n  externalObjects: {}\n" + TAIL
    return head + "DefaultImporter:\n  externalObjects: {}\n" + TAIL


def mine(rel):
    return not any(rel == p or rel.startswith(p + "/") for p in NOT_MINE + GENERATED)


def wanted():
    """(path, is_dir) of every asset that needs a .meta from this engineer."""
    out = []
    for dirpath, dirnames, filenames in os.walk(ROOT):
        rel_dir = os.path.relpath(dirpath, ROOT).replace(os.sep, "/")
        rel_dir = "" if rel_dir == "." else rel_dir
        dirnames[:] = sorted(d for d in dirnames if not d.endswith("~") and not d.startswith("."))
        for d in dirnames:
            rel = (rel_dir + "/" + d).lstrip("/")
            if mine(rel):
                out.append((rel, True))
        for f in sorted(filenames):
            rel = (rel_dir + "/" + f).lstrip("/")
            if f.endswith(".meta") or f.startswith(".") or not mine(rel):
                continue
            out.append((rel, False))
    return out


def main():
    mode = sys.argv[1] if len(sys.argv) > 1 else "--check"
    bad = []
    for rel, is_dir in wanted():
        meta = os.path.join(ROOT, rel + ".meta")
        text = meta_for(rel, is_dir)
        current = open(meta).read() if os.path.exists(meta) else None
        if current == text:
            continue
        if mode == "--write":
            os.makedirs(os.path.dirname(meta), exist_ok=True)
            with open(meta, "w") as f:
                f.write(text)
        else:
            bad.append(rel + ".meta" + (" is missing" if current is None else " is stale"))
    # Orphans: a .meta of mine whose asset is gone (and is no plug-in slot).
    wanted_set = set(p for p, _ in wanted())
    for dirpath, _, filenames in os.walk(ROOT):
        for f in filenames:
            if not f.endswith(".meta"):
                continue
            rel = os.path.relpath(os.path.join(dirpath, f[:-5]), ROOT).replace(os.sep, "/")
            if mine(rel) and "~" not in rel and rel not in wanted_set:
                bad.append(rel + ".meta has no asset")
            elif any(rel == p or rel.startswith(p + "/") for p in GENERATED) and not os.path.exists(os.path.join(ROOT, rel)):
                bad.append(rel + ".meta has no asset")
    for b in bad:
        print("meta: " + b)
    if mode == "--check" and bad:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
