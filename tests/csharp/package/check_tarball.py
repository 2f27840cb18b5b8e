#!/usr/bin/env python3
"""Checks a UPM tarball as Package Manager would read it, then unpacks it.

  check_tarball.py TARBALL DEST

- npm-pack layout: every entry under package/, package/package.json names com.ripe.produce at
  the version in the file name;
- every .meta has its asset and every asset Unity imports (outside `~` folders and hidden
  entries) has its .meta, folders included;
- every native binary under Runtime/Plugins has a PluginImporter .meta and every PluginImporter
  .meta its binary; at least the Linux x86_64 library is there.
Prints one line per problem and exits 1 on any.
"""
import json
import os
import re
import sys
import tarfile

tarball, dest = sys.argv[1], sys.argv[2]
problems = []
with tarfile.open(tarball, "r:gz") as tar:
    names = tar.getnames()
    for n in names:
        if not n.startswith("package/") or ".." in n.split("/"):
            problems.append("entry outside package/: " + n)
    tar.extractall(dest)
root = os.path.join(dest, "package")
manifest = json.load(open(os.path.join(root, "package.json")))
want = "%s-%s.tgz" % (manifest["name"], manifest["version"])
if os.path.basename(tarball) != want:
    problems.append("tarball is %s, package.json says %s" % (os.path.basename(tarball), want))

files = set(n[len("package/"):] for n in names if n.startswith("package/"))
dirs = set()
for f in files:
    d = os.path.dirname(f)
    while d:
        dirs.add(d)
        d = os.path.dirname(d)


def imported(rel):
    parts = rel.split("/")
    return not any(p.endswith("~") or p.startswith(".") for p in parts)


for f in sorted(files):
    if f.endswith(".meta"):
        asset = f[:-5]
        if asset not in files and asset not in dirs:
            problems.append(f + " has no asset")
    elif imported(f) and f + ".meta" not in files:
        problems.append(f + " has no .meta")
for d in sorted(dirs):
    if imported(d) and d + ".meta" not in files:
        problems.append(d + "/ has no .meta")

binaries = [f for f in files if f.startswith("Runtime/Plugins/") and not f.endswith(".meta")]
for b in binaries:
    meta = os.path.join(root, b + ".meta")
    if not os.path.exists(meta) or "PluginImporter:" not in open(meta).read():
        problems.append(b + " has no PluginImporter .meta")
for f in files:
    if f.startswith("Runtime/Plugins/") and f.endswith(".meta") and "PluginImporter:" in open(os.path.join(root, f)).read():
        if f[:-5] not in files:
            problems.append(f + " imports a binary the package lacks")
if "Runtime/Plugins/Linux/x86_64/libripe.so" not in files:
    problems.append("the Linux x86_64 library is missing")
guids = {}
for f in files:
    if f.endswith(".meta"):
        m = re.search(r"(?m)^guid: ([0-9a-f]{32})$", open(os.path.join(root, f)).read())
        if not m:
            problems.append(f + " has no guid")
        elif m.group(1) in guids:
            problems.append(f + " repeats the guid of " + guids[m.group(1)])
        else:
            guids[m.group(1)] = f
for p in problems:
    print("tarball: " + p)
print("tarball: %d files, %d binaries (%s), %d .meta files" % (len(files), len(binaries), ", ".join(sorted(binaries)), len(guids)))
sys.exit(1 if problems else 0)
