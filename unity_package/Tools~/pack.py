#!/usr/bin/env python3
"""Packs the Unity package into a UPM tarball, com.ripe.produce-X.Y.Z.tgz (npm-pack layout: every
entry under `package/`), installable with Package Manager → Add package from tarball.

The package's files are taken as they are in git's working tree, minus Runtime/Plugins; then the
native libraries named on the command line (or, by default, the ones build-native.sh left under
Runtime/Plugins) are placed at their plug-in paths and their .meta files (and their folders') are
written by plugin_metas.py for exactly the binaries present. Entries are sorted, owned by 0:0 and
dated 0, so the same inputs give the same tarball bytes.

  pack.py [--out DIR] [--lib Runtime/Plugins/<platform>/<file>=PATH ...]
"""
import argparse
import gzip
import io
import json
import os
import shutil
import sys
import tarfile
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import plugin_metas  # noqa: E402

SKIP_DIRS = {"__pycache__", ".git"}


def copy_package(dest):
    for dirpath, dirnames, filenames in os.walk(PACKAGE):
        rel_dir = os.path.relpath(dirpath, PACKAGE).replace(os.sep, "/")
        rel_dir = "" if rel_dir == "." else rel_dir
        dirnames[:] = sorted(d for d in dirnames if d not in SKIP_DIRS and not d.startswith(".")
                             and (rel_dir + "/" + d).lstrip("/") != "Runtime/Plugins")
        for f in sorted(filenames):
            rel = (rel_dir + "/" + f).lstrip("/")
            if f.startswith(".") or rel == "Runtime/Plugins.meta" or f.endswith(".pyc"):
                continue
            os.makedirs(os.path.join(dest, rel_dir), exist_ok=True)
            shutil.copy2(os.path.join(dirpath, f), os.path.join(dest, rel))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=".", help="folder for the tarball (default: here)")
    ap.add_argument("--lib", action="append", default=[], help="Runtime/Plugins/<platform>/<file>=PATH of a built library")
    args = ap.parse_args()

    libs = {}
    for spec in args.lib:
        rel, _, path = spec.partition("=")
        if rel not in plugin_metas.PLUGINS:
            raise SystemExit("pack.py: %s is not a plug-in path; one of:\n  %s" % (rel, "\n  ".join(sorted(plugin_metas.PLUGINS))))
        if not os.path.isfile(path):
            raise SystemExit("pack.py: %s does not exist" % path)
        libs[rel] = path
    if not libs:
        for rel in plugin_metas.present(PACKAGE):
            libs[rel] = os.path.join(PACKAGE, rel)
    if not libs:
        raise SystemExit("pack.py: no native library: run Tools~/build-native.sh first or pass --lib")

    with open(os.path.join(PACKAGE, "package.json")) as f:
        manifest = json.load(f)
    name, version = manifest["name"], manifest["version"]

    stage = tempfile.mkdtemp(prefix="ripe-pack-")
    try:
        copy_package(stage)
        for rel, path in libs.items():
            os.makedirs(os.path.dirname(os.path.join(stage, rel)), exist_ok=True)
            shutil.copyfile(path, os.path.join(stage, rel))
        found = plugin_metas.write(stage)
        os.makedirs(args.out, exist_ok=True)
        out = os.path.join(args.out, "%s-%s.tgz" % (name, version))
        raw = io.BytesIO()
        with tarfile.open(fileobj=raw, mode="w", format=tarfile.PAX_FORMAT) as tar:
            entries = []
            for dirpath, dirnames, filenames in os.walk(stage):
                dirnames.sort()
                for f in sorted(filenames):
                    entries.append(os.path.relpath(os.path.join(dirpath, f), stage).replace(os.sep, "/"))
            for rel in sorted(entries):
                full = os.path.join(stage, rel)
                info = tar.gettarinfo(full, "package/" + rel)
                info.uid = info.gid = 0
                info.uname = info.gname = ""
                info.mtime = 0
                info.mode = 0o755 if os.access(full, os.X_OK) and rel.endswith((".sh", ".py")) else 0o644
                with open(full, "rb") as fh:
                    tar.addfile(info, fh)
        with open(out, "wb") as fo:
            with gzip.GzipFile(filename="", mode="wb", fileobj=fo, mtime=0) as gz:
                gz.write(raw.getvalue())
        print("packed %s (%d files, libraries: %s)" % (out, len(entries), ", ".join(found)))
    finally:
        shutil.rmtree(stage)


if __name__ == "__main__":
    main()
