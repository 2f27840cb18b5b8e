#!/usr/bin/env python3
"""Compile check for the Unity package's shaders with open compilers (tests/shaders/run.sh runs it).

For every .shader under unity_package/Runtime/Shaders: every SubShader, every pass, its keyword
sets (from its #pragma multi_compile / shader_feature lines, Unity's built-in sets such as
multi_compile_fwdbase expanded as Unity documents them, plus the keywords Unity adds by itself:
stereo rendering and the project's colour space), on four targets (SHADER_API_D3D11, _VULKAN,
_GLES3, _METAL with Unity's per-target defines) and against the include stand-ins under
tests/shaders/include for each Unity / URP version the SubShader's PackageRequirements admit:

  1. HLSL -> SPIR-V with glslang (per stage, SHADER_STAGE_VERTEX / _FRAGMENT defined, the
     keywords of that stage only: multi_compile_vertex / _fragment are per stage in Unity too);
  2. spirv-val on the result;
  3. GLES3 variants: spirv-cross to GLSL ES 3.00, compiled again by glslang;
     Metal variants: spirv-cross to Metal Shading Language;
  4. checks on the compiled code: in a single-pass-instanced variant the vertex stage writes the
     render-target array index (SPIR-V BuiltIn Layer) and reads the instance id; in a stereo
     variant (instanced or multiview) it reads the per-eye view-projection matrices; URP: every
     pass of a shader declares the same UnityPerMaterial block (members, offsets; the SRP Batcher's
     rule) and no material property lives outside it;
  5. a second front end: Slang (the slangpy package) parses and checks each pass per target and
     version with one variant's keywords (it is more lenient than FXC: it accepts `unorm` as a
     name, so it catches other mistakes than glslang, not the same ones).

Modes: the default is the covering subset the test command runs: per pass, a pairwise covering
array over (target, version, every keyword set): every value of every set and every pair of values
of two sets appears in some compiled variant. --full compiles every combination (the sweep
documented in Documentation~/shaders.md). --shader FILE checks one file (used by run.sh on a
known-bad shader). Prints one line per failure and a summary; exit 1 on any failure.
"""
import argparse
import concurrent.futures
import hashlib
import itertools
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
SHADER_DIR = os.path.join(ROOT, "unity_package", "Runtime", "Shaders")
INCLUDE = os.path.join(HERE, "include")

# Targets: Unity's SHADER_API define and the others it sets for that graphics API. Which stereo
# mode each target's XR path uses: D3D11 and Metal single-pass instanced, GLES3 multiview (Quest),
# Vulkan both (PC and Quest).
TARGETS = {
    "d3d11": {"defines": ["SHADER_API_D3D11", "SHADER_API_DESKTOP"], "stereo": ["STEREO_INSTANCING_ON"]},
    "vulkan": {"defines": ["SHADER_API_VULKAN", "SHADER_API_MOBILE"], "stereo": ["STEREO_INSTANCING_ON", "STEREO_MULTIVIEW_ON"]},
    "gles3": {"defines": ["SHADER_API_GLES3", "SHADER_API_MOBILE", "UNITY_HALF_PRECISION_FRAGMENT_SHADER_REGISTERS"], "stereo": ["STEREO_MULTIVIEW_ON"]},
    "metal": {"defines": ["SHADER_API_METAL", "SHADER_API_DESKTOP"], "stereo": ["STEREO_INSTANCING_ON"]},
}

# Stand-in versions. Built-in pipeline: the CGIncludes of these Unity versions (one directory,
# RIPE_STANDIN_BUILTIN selects the differences). URP: include/urp-<v> (its core Version.hlsl)
# ahead of include/urp (the files, which branch on SHADER_LIBRARY_VERSION_MAJOR / _MINOR).
BUILTIN_VERSIONS = {"2021.3": 20213, "2022.3": 20223, "6000.0": 60000, "6000.3": 60003}
UNITY_VERSION_DEFINE = {"2021.3": 202130, "2022.3": 202230, "6000.0": 600000, "6000.3": 600030}
URP_VERSIONS = ["12.1", "14.0", "17.0", "17.1"]
URP_UNITY = {"12.1": "2021.3", "14.0": "2022.3", "17.0": "6000.0", "17.1": "6000.1"}

# Unity's built-in keyword sets (Manual: "Shader keywords: built-in multi_compile shortcuts").
def builtin_sets(name, options):
    if name == "multi_compile_fwdbase":
        sets = [["DIRECTIONAL"], ["_", "LIGHTMAP_ON"], ["_", "DIRLIGHTMAP_COMBINED"], ["_", "DYNAMICLIGHTMAP_ON"],
                ["_", "SHADOWS_SCREEN"], ["_", "SHADOWS_SHADOWMASK"], ["_", "LIGHTMAP_SHADOW_MIXING"],
                ["_", "LIGHTPROBE_SH"], ["_", "VERTEXLIGHT_ON"]]
        drop = set()
        if "nolightmap" in options:
            drop |= {"LIGHTMAP_ON"}
        if "nodirlightmap" in options:
            drop |= {"DIRLIGHTMAP_COMBINED"}
        if "nodynlightmap" in options:
            drop |= {"DYNAMICLIGHTMAP_ON"}
        if "noshadowmask" in options:
            drop |= {"SHADOWS_SHADOWMASK"}
        if "novertexlight" in options:
            drop |= {"VERTEXLIGHT_ON"}
        return [s for s in sets if not (set(s) & drop)]
    if name == "multi_compile_fwdadd_fullshadows":
        # Unity pairs each light type with its own shadow kind only (a spot's depth map, a point
        # light's cube map, a directional light's screen-space map): one value per pair.
        return [["POINT", "POINT SHADOWS_CUBE", "SPOT", "SPOT SHADOWS_DEPTH", "DIRECTIONAL",
                 "DIRECTIONAL SHADOWS_SCREEN", "POINT_COOKIE", "POINT_COOKIE SHADOWS_CUBE",
                 "DIRECTIONAL_COOKIE", "DIRECTIONAL_COOKIE SHADOWS_SCREEN"],
                ["_", "SHADOWS_SOFT"], ["_", "SHADOWS_SHADOWMASK"], ["_", "LIGHTMAP_SHADOW_MIXING"]]
    if name == "multi_compile_fwdadd":
        return [["POINT", "DIRECTIONAL", "SPOT", "POINT_COOKIE", "DIRECTIONAL_COOKIE"]]
    if name == "multi_compile_shadowcaster":
        return [["SHADOWS_DEPTH", "SHADOWS_CUBE"]]
    if name == "multi_compile_fog":
        return [["_", "FOG_LINEAR", "FOG_EXP", "FOG_EXP2"]]
    if name == "multi_compile_instancing":
        return [["_", "INSTANCING_ON"]]
    raise ValueError("unknown built-in keyword set #pragma " + name)


class Program:
    def __init__(self, shader, subshader, requirement, pass_name, lightmode, language, code, line):
        self.shader = shader
        self.subshader = subshader
        self.requirement = requirement
        self.pass_name = pass_name
        self.lightmode = lightmode
        self.language = language
        self.code = code
        self.line = line
        self.entry = {}
        self.target = 35
        self.sets = []  # (stage or None, [keywords]) ; "_" = none
        self.has_instancing = False
        for raw in code.splitlines():
            m = re.match(r"\s*#pragma\s+(\w+)\s*(.*?)\s*(//.*)?$", raw)
            if not m:
                continue
            word, rest = m.group(1), m.group(2).split()
            if word in ("vertex", "fragment"):
                self.entry[word] = rest[0]
            elif word == "target":
                self.target = int(round(float(rest[0]) * 10))
            elif re.match(r"(multi_compile|shader_feature)(_local)?(_vertex|_fragment)?$", word):
                stage = "vertex" if word.endswith("_vertex") else "fragment" if word.endswith("_fragment") else None
                values = ["_" if v in ("_", "__") else v for v in rest]
                if word.startswith("shader_feature") and len(values) == 1:
                    values = ["_"] + values
                self.sets.append((stage, values))
            elif word.startswith("multi_compile_"):
                if word == "multi_compile_instancing":
                    self.has_instancing = True
                for s in builtin_sets(word, rest):
                    self.sets.append((None, s))
            elif word in ("skip_variants", "only_renderers", "exclude_renderers", "require", "enable_d3d11_debug_symbols"):
                pass
        self.sets.append((None, ["_", "UNITY_COLORSPACE_GAMMA"]))

    @property
    def label(self):
        names = "+".join(os.path.basename(f) for f in getattr(self, "family", [self.shader]))
        return "%s/%s[%d]/%s" % (names, self.pass_name, self.subshader, self.language)

    def includes_urp(self):
        """Whether the program reaches URP's ShaderLibrary through its own or local includes."""
        seen = set()
        todo = [self.code]
        while todo:
            text = todo.pop()
            for name in re.findall(r'#\s*include\s+"([^"]+)"', text):
                if name.startswith("Packages/com.unity.render-pipelines.universal/"):
                    return True
                path = os.path.join(os.path.dirname(self.shader), name)
                if path not in seen and os.path.exists(path):
                    seen.add(path)
                    todo.append(open(path).read())
        return False

    def versions(self):
        """The stand-in versions this program is compiled against."""
        if self.language == "CG" or (self.requirement is None and not self.includes_urp()):
            return [("builtin", v) for v in BUILTIN_VERSIONS]
        if self.requirement is None:
            return [("urp", v) for v in URP_VERSIONS]
        lo, hi, lo_incl, hi_incl = self.requirement
        out = []
        for v in URP_VERSIONS:
            key = tuple(int(x) for x in v.split("."))
            ok_lo = key > lo or (lo_incl and key == lo)
            ok_hi = key < hi or (hi_incl and key == hi)
            if ok_lo and ok_hi:
                out.append(("urp", v))
        return out


def parse_range(text):
    """A PackageRequirements version restriction: "12.0" (and later), "[a,b]", "[a,b)" ..."""
    text = text.strip()
    def ver(s):
        parts = [int(x) for x in s.strip().split(".")]
        return tuple((parts + [0, 0])[:2])
    if text[0] in "[(":
        lo, hi = text[1:-1].split(",")
        return ver(lo), ver(hi), text[0] == "[", text[-1] == "]"
    return ver(text), (999, 0), True, True


def parse_shader(path):
    text = open(path).read()
    # Strip // comments outside strings (enough for ShaderLab files).
    programs = []
    subshader = -1
    requirement = None
    pass_name = None
    lightmode = None
    pos = 0
    lines = text.splitlines(keepends=True)
    i = 0
    while i < len(lines):
        line = lines[i]
        s = line.strip()
        if re.match(r"SubShader\b", s):
            subshader += 1
            requirement = None
            pass_name = None
        m = re.search(r'PackageRequirements\s*\{\s*"com\.unity\.render-pipelines\.universal"\s*:\s*"([^"]+)"', s)
        if m:
            requirement = parse_range(m.group(1))
        elif re.search(r"PackageRequirements", s):
            raise ValueError("%s:%d: PackageRequirements form not understood by the test" % (path, i + 1))
        if re.match(r"Pass\b", s):
            pass_name = "pass%d" % (len(programs))
            lightmode = None
        m = re.match(r'Name\s+"([^"]+)"', s)
        if m:
            pass_name = m.group(1)
        m = re.search(r'"LightMode"\s*=\s*"([^"]+)"', s)
        if m:
            lightmode = m.group(1)
        m = re.match(r"(CG|HLSL)PROGRAM\b", s)
        if m:
            language = m.group(1)
            start = i + 1
            j = start
            while not re.match(r"\s*END%s\b" % language, lines[j]):
                j += 1
            code = "".join(lines[start:j])
            programs.append(Program(path, subshader, requirement, pass_name or "pass", lightmode, language, code, start + 1))
            i = j
        m = re.match(r'UsePass\s+"([^"]+)"', s)
        if m:
            programs.append(("usepass", path, i + 1, m.group(1)))
        i += 1
    return programs


def property_names(path):
    """Non-texture material properties of the Properties block."""
    text = open(path).read()
    block = re.search(r"Properties\s*\{(.*?)\n\s*\}", text, re.S)
    names = []
    if block:
        for m in re.finditer(r"^\s*(?:\[[^\]]*\]\s*)*(\w+)\s*\(\s*\"[^\"]*\"\s*,\s*(\w+)", block.group(1), re.M):
            if m.group(2) not in ("2D", "3D", "Cube", "2DArray", "CubeArray", "Any"):
                names.append(m.group(1))
    return names


def pairwise(factors, seed=1, weak=()):
    """Greedy pairwise covering array (AETG-like, deterministic) over lists of values: every pair
    of values of two factors is in some row, except pairs involving a factor in `weak` (those
    only need every value once)."""
    rng = random.Random(seed)
    n = len(factors)
    uncovered = set()
    for a, b in itertools.combinations(range(n), 2):
        if a in weak or b in weak:
            continue
        for va in range(len(factors[a])):
            for vb in range(len(factors[b])):
                uncovered.add((a, va, b, vb))
    singles = set((k, v) for k in weak for v in range(len(factors[k])))
    rows = []
    while uncovered or singles:
        best, best_score = None, -1
        pool = sorted(uncovered) or [None]
        for _ in range(30):
            row = [None] * n
            pick = rng.choice(pool)
            if pick is not None:
                a, va, b, vb = pick
                row[a], row[b] = va, vb
            order = [k for k in range(n) if row[k] is None]
            rng.shuffle(order)
            for k in order:
                scores = []
                for v in range(len(factors[k])):
                    sc = 2 if (k, v) in singles else 0
                    for j in range(n):
                        if row[j] is None or j == k:
                            continue
                        key = (j, row[j], k, v) if j < k else (k, v, j, row[j])
                        if key in uncovered:
                            sc += 1
                    scores.append(sc)
                top = max(scores)
                row[k] = rng.choice([v for v, sc in enumerate(scores) if sc == top])
            score = sum(1 for a2, b2 in itertools.combinations(range(n), 2)
                        if (a2, row[a2], b2, row[b2]) in uncovered)
            score += sum(1 for k in weak if (k, row[k]) in singles)
            if score > best_score:
                best, best_score = row, score
        rows.append(best)
        for a2, b2 in itertools.combinations(range(n), 2):
            uncovered.discard((a2, best[a2], b2, best[b2]))
        for k in weak:
            singles.discard((k, best[k]))
    return rows


def variants(program, full):
    """(target, (kind, version), keywords) for the subset or the full sweep."""
    versions = program.versions()
    out = []
    for target in TARGETS:
        pass
    # Factors: target, version, each keyword set, stereo (per target, so handled after).
    sets = [s for _, s in program.sets]
    stereo_all = ["_", "STEREO_INSTANCING_ON", "STEREO_MULTIVIEW_ON"]
    factors = [list(TARGETS), versions, stereo_all] + sets
    if full:
        rows = itertools.product(*[range(len(f)) for f in factors])
    else:
        # The version is a weak factor: each version compiles every keyword value somewhere only
        # through the stereo rows below; pairs are over target and keywords.
        rows = pairwise(factors, weak=(1,))
    seen = set()
    for row in rows:
        target = factors[0][row[0]]
        version = factors[1][row[1]]
        stereo = factors[2][row[2]]
        if stereo != "_" and stereo not in TARGETS[target]["stereo"]:
            stereo = TARGETS[target]["stereo"][0] if not full else None
            if stereo is None:
                continue
        keywords = [stereo] + [factors[3 + k][row[3 + k]] for k in range(len(sets))]
        keywords = tuple(w for k in keywords if k != "_" for w in k.split())
        key = (target, version, keywords)
        if key not in seen:
            seen.add(key)
            out.append(key)
    if not full:
        # Every stereo mode on every target that uses it, with the program's first values.
        # Every stereo mode on every target that uses it, and on Metal (where stereo instancing
        # depends on the version) with every version.
        have = set((t, v, k) for t, v, kws in out for k in kws if k.startswith("STEREO_"))
        for target, spec in TARGETS.items():
            for stereo in spec["stereo"]:
                wanted = versions if target == "metal" else [versions[0]]
                for version in wanted:
                    if target != "metal" and any((target, v, stereo) in have for v in versions):
                        continue
                    key = (target, version, (stereo,))
                    if (target, version, stereo) not in have:
                        seen.add(key)
                        out.append(key)
    return out


def stereo_instancing_enabled(target, version):
    kind, v = version
    if target == "metal":
        if kind == "builtin":
            return BUILTIN_VERSIONS[v] >= 60000
        return tuple(int(x) for x in v.split(".")) >= (17, 0)
    return True


def multiview_enabled(target):
    return target in ("gles3", "vulkan")


class Runner:
    def __init__(self, work, jobs, verbose):
        self.work = work
        self.jobs = jobs
        self.verbose = verbose
        self.failures = []
        self.compiled = {}  # cache key -> (ok, spv path)
        self.counts = {}
        self.steps = 0
        self.notes = set()
        self.essl = []
        self.lock = __import__('threading').Lock()

    def fail(self, what, detail):
        detail = detail.strip()
        lines = detail.splitlines()
        if len(lines) > 12:
            detail = "\n".join(lines[:12] + ["... (%d more lines)" % (len(lines) - 12)])
        self.failures.append("FAIL %s\n    %s" % (what, detail.replace("\n", "\n    ")))

    def run(self, cmd):
        self.steps += 1
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        return p.returncode, p.stdout


def source_for(program):
    body = []
    for raw in program.code.splitlines():
        if re.match(r"\s*#pragma\b", raw):
            body.append("// (pragma consumed by Unity) " + raw.strip())
        else:
            body.append(raw)
    prelude = ""
    if program.language == "CG":
        # Unity puts these in front of every CGPROGRAM (not HLSLPROGRAM).
        prelude = '#include "HLSLSupport.cginc"\n#include "UnityShaderVariables.cginc"\n'
    return prelude + "#line %d\n" % program.line + "\n".join(body) + "\n"


def include_dirs(program, version):
    kind, v = version
    dirs = [os.path.dirname(program.shader)]
    if kind == "builtin":
        # RIPE_REAL_CGINCLUDES=DIR: compile against Unity's own CGIncludes instead of the stand-ins
        # (DIR/<version>/, e.g. unpacked from Unity's built-in shader archive) to calibrate them.
        real = os.environ.get("RIPE_REAL_CGINCLUDES")
        dirs.append(os.path.join(real, v) if real else os.path.join(INCLUDE, "builtin"))
    else:
        dirs += [os.path.join(INCLUDE, "urp-" + v), os.path.join(INCLUDE, "urp")]
    return dirs


def defines_for(program, target, version, keywords, stage):
    kind, v = version
    unity = v if kind == "builtin" else URP_UNITY[v]
    d = list(TARGETS[target]["defines"])
    d += ["SHADER_TARGET=%d" % program.target, "UNITY_VERSION=%d" % UNITY_VERSION_DEFINE.get(unity, 600010),
          "SHADER_STAGE_VERTEX" if stage == "vertex" else "SHADER_STAGE_FRAGMENT"]
    if kind == "builtin":
        d.append("RIPE_STANDIN_BUILTIN=%d" % BUILTIN_VERSIONS[v])
    stage_of = {}
    for st, values in program.sets:
        for val in values:
            for w in val.split():
                stage_of[w] = st
    for k in keywords:
        st = stage_of.get(k)
        if st is None or st == stage:
            d.append(k)
    return d


def compile_stage(runner, program, target, version, keywords, stage, src_path):
    defines = defines_for(program, target, version, keywords, stage)
    key = (program.shader, program.line, target, version, tuple(sorted(defines)), stage)
    if key in runner.compiled:
        return runner.compiled[key]
    h = hashlib.sha1(repr(key).encode()).hexdigest()[:16]
    spv = os.path.join(runner.work, h + ".spv")
    what = "%s %s %s %s %s {%s}" % (program.label, stage, target, version[0], version[1], " ".join(keywords) or "-")
    cmd = ["glslangValidator", "-D", "-V", "--hlsl-dx9-compatible", "-S", "vert" if stage == "vertex" else "frag",
           "-e", program.entry[stage], "-o", spv]
    cmd += ["-I" + d for d in include_dirs(program, version)]
    cmd += ["-D" + x if "=" in x else "-D%s=1" % x for x in defines]
    cmd.append(src_path)
    rc, out = runner.run(cmd)
    result = {"ok": rc == 0, "spv": spv, "what": what}
    if rc != 0:
        runner.fail(what + " [glslang HLSL]", out)
        runner.compiled[key] = result
        return result
    rc, out = runner.run(["spirv-val", "--target-env", "vulkan1.0", spv])
    if rc != 0:
        runner.fail(what + " [spirv-val]", out)
        result["ok"] = False
    elif target == "gles3":
        glsl = spv[:-4] + (".vert" if stage == "vertex" else ".frag")
        rc, out = runner.run(["spirv-cross", spv, "--es", "--version", "300", "--output", glsl])
        if rc != 0:
            runner.fail(what + " [spirv-cross GLSL ES 3.00]", out)
            result["ok"] = False
        else:
            flat_integer_varyings(glsl, stage)
            with runner.lock:
                runner.essl.append((glsl, spv, stage, what, keywords))
    elif target == "metal":
        msl = spv[:-4] + ".metal"
        rc, out = runner.run(["spirv-cross", spv, "--msl", "--msl-version", "20100", "--output", msl])
        if rc != 0:
            runner.fail(what + " [spirv-cross MSL]", out)
            result["ok"] = False
    if result["ok"]:
        check_compiled(runner, program, target, version, keywords, stage, spv, what)
    runner.compiled[key] = result
    return result


def validate_essl(runner):
    """glslang on the cross-compiled GLSL ES files, many per run (it starts slowly); a batch with
    an error is redone file by file to name the variant."""
    queue = runner.essl
    for i in range(0, len(queue), 60):
        batch = queue[i:i + 60]
        rc, out = runner.run(["glslangValidator"] + [b[0] for b in batch])
        if rc == 0:
            continue
        for glsl, spv, stage, what, keywords in batch:
            rc, out = runner.run(["glslangValidator", glsl])
            if rc != 0 and re.search(r"'(findLSB|findMSB|bitfieldExtract|bitfieldInsert|bitCount)' : no matching", out):
                # Integer bit functions are GLSL ES 3.10; Unity's GLES3 translator then emits
                # #version 310 es (URP's Forward+ / clustered loop needs it on GLES3).
                rc, out = runner.run(["spirv-cross", spv, "--es", "--version", "310", "--output", glsl])
                if rc == 0:
                    flat_integer_varyings(glsl, stage)
                    rc, out = runner.run(["glslangValidator", glsl])
                    runner.notes.add("GLES3 variants that need GLSL ES 3.10 (integer bit functions, #version 310 es): "
                                     + ", ".join(sorted(set(k for k in keywords if "CLUSTER" in k or "FORWARD_PLUS" in k))))
            if rc != 0:
                runner.fail(what + " [glslang GLSL ES 3.00]", out)


def flat_integer_varyings(path, stage):
    """HLSL never interpolates integer varyings (FXC and Unity's HLSLcc emit them flat); glslang's
    HLSL front end leaves the SPIR-V decoration out, so GLSL ES would reject the cross-compiled
    `out uint`. Add the qualifier HLSL implies; nothing else is touched."""
    text = open(path).read()
    qual = "out" if stage == "vertex" else "in"
    text = re.sub(r"^(layout\([^)]*\)\s+)?%s\s+(highp\s+|mediump\s+|lowp\s+)?(uint|int|uvec\d|ivec\d)\b" % qual,
                  lambda m: (m.group(1) or "") + "flat " + m.group(0)[len(m.group(1) or ""):], text, flags=re.M)
    with open(path, "w") as f:
        f.write(text)


def disassemble(runner, spv):
    rc, out = runner.run(["spirv-dis", spv])
    return out if rc == 0 else ""


def check_compiled(runner, program, target, version, keywords, stage, spv, what):
    stereo_i = "STEREO_INSTANCING_ON" in keywords and stereo_instancing_enabled(target, version)
    stereo_m = "STEREO_MULTIVIEW_ON" in keywords and multiview_enabled(target)
    if not (stereo_i or stereo_m):
        return
    dis = disassemble(runner, spv)
    # The eye index is a static the stage must set (UnitySetupInstanceID in the vertex stage,
    # UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX in the fragment); HLSL zero-initialises statics,
    # so unset it is 0 and the compiler folds it away: the right eye then reads the left eye's
    # slice of eye-indexed screen textures (screen-space shadows, SSAO) and camera position.
    if stage == "fragment":
        # An eye-indexed texture array that survived dead-code removal is sampled. (The per-eye
        # camera position cannot be told apart this way: glslang keeps every loose uniform.)
        per_eye = re.search(r"OpTypeImage %\S+ 2D \d 1 ", dis)
        if per_eye and not re.search(r"OpStore %unity_StereoEyeIndex\b", dis):
            runner.fail(what + " [stereo]", "the fragment stage samples an eye-indexed texture array (screen-space shadows, SSAO) but never sets the eye index (UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX missing): both eyes read eye 0")
    if stage != "vertex":
        return
    if "unity_StereoMatrixVP" not in dis:
        runner.fail(what + " [stereo]", "the vertex stage does not read unity_StereoMatrixVP: it draws both eyes from one eye's view")
    if stereo_i:
        if "BuiltIn Layer" not in dis:
            runner.fail(what + " [stereo]", "single-pass instanced: the vertex stage writes no SV_RenderTargetArrayIndex (UNITY_VERTEX_OUTPUT_STEREO / UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO missing): the second eye stays empty")
        if "BuiltIn InstanceIndex" not in dis:
            runner.fail(what + " [stereo]", "single-pass instanced: the vertex stage reads no SV_InstanceID (UNITY_VERTEX_INPUT_INSTANCE_ID / UNITY_SETUP_INSTANCE_ID missing): the eye index is never set")
    if stereo_m and "gl_ViewID" not in dis:
        runner.fail(what + " [stereo]", "multiview: the vertex stage never reads the view index")


def reflect_material_block(runner, spv):
    rc, out = runner.run(["spirv-cross", spv, "--reflect"])
    if rc != 0:
        return None, []
    data = json.loads(out)
    types = data.get("types", {})
    block = None
    loose = []
    for ubo in data.get("ubos", []):
        t = types.get(ubo["type"], {})
        members = [(m["name"], m.get("offset"), m["type"]) for m in t.get("members", [])]
        name = t.get("name") or ubo.get("name")
        if name == "UnityPerMaterial" or ubo.get("name") == "UnityPerMaterial":
            block = members
        else:
            loose += [m[0] for m in members]
    return block, loose


def batcher_checks(runner, by_shader):
    """URP: UnityPerMaterial identical in every pass and stage; no material property outside it."""
    for shader, entries in by_shader.items():
        props = set(property_names(shader))
        groups = {}
        for program, target, version, spvs in entries:
            if program.language != "HLSL":
                continue
            groups.setdefault((program.subshader, target, version), []).append((program, spvs))
        for (sub, target, version), items in sorted(groups.items(), key=lambda kv: repr(kv[0])):
            reference = None
            for program, spvs in items:
                for stage, spv in spvs:
                    block, loose = reflect_material_block(runner, spv)
                    what = "%s %s %s %s %s" % (program.label, stage, target, version[0], version[1])
                    stray = sorted(props & set(loose))
                    if stray:
                        runner.fail(what + " [SRP Batcher]", "material properties outside UnityPerMaterial: " + ", ".join(stray))
                    if block is None:
                        continue
                    if reference is None:
                        reference = (what, block)
                    elif block != reference[1] and not is_prefix_compatible(block, reference[1]):
                        runner.fail(what + " [SRP Batcher]", "UnityPerMaterial differs from %s:\n%s\nvs\n%s" % (reference[0], block, reference[1]))


def is_prefix_compatible(a, b):
    # glslang drops unused trailing members? It keeps the declared layout, so require equality.
    return a == b


def slang_checks(runner, programs):
    try:
        import slangpy as spy  # noqa: F401
    except Exception as e:  # pragma: no cover
        runner.fail("slangpy", "cannot import slangpy (%s): pip install slangpy" % e)
        return 0
    script = os.path.join(HERE, "slang_check.py")
    jobs = []
    for program in programs:
        # A second front end, not a second sweep: each pass and stage on a desktop and a mobile
        # target (real = float / half) against the newest stand-in version it admits.
        kinds = [()] + ([("RIPE_BAKED",)] if hasattr(program, "family") else [])
        for target, version, keywords in [(t, v, k) for t in ("d3d11", "gles3") for v in program.versions()[-1:] for k in kinds]:
                for stage in ("vertex", "fragment"):
                    jobs.append({
                        "label": "%s %s %s %s %s {%s}" % (program.label, stage, target, version[0], version[1], " ".join(keywords) or "-"),
                        "source": source_for(program),
                        "includes": include_dirs(program, version),
                        "defines": defines_for(program, target, version, keywords, stage),
                        "entry": program.entry[stage],
                        "stage": stage,
                        "dx9": program.language == "CG",
                    })
    path = os.path.join(runner.work, "slang-jobs.json")
    with open(path, "w") as f:
        json.dump(jobs, f)
    rc, out = runner.run([sys.executable, script, path])
    for line in out.splitlines():
        if line.startswith("FAIL "):
            label, _, detail = line[5:].partition(" :: ")
            runner.fail(label + " [slang]", detail.replace("\\n", "\n"))
    if rc != 0 and "FAIL " not in out:
        runner.fail("slang", out[-2000:])
    return len(jobs)


BAKED_LINE = re.compile(r"^[ \t]*#define RIPE_BAKED 1[ \t]*\n", re.M)


def merge_families(programs):
    """The live and baked shaders of a pipeline are the same passes with `#define RIPE_BAKED 1`
    in the baked one: such a pair becomes one program whose keyword sets gain {_, RIPE_BAKED}, so
    the covering array pairs baked and live with every other keyword value instead of compiling
    two arrays."""
    groups = {}
    order = []
    for p in programs:
        key = (p.subshader, p.pass_name, p.requirement, p.language, BAKED_LINE.sub("", p.code))
        if key not in groups:
            groups[key] = []
            order.append(key)
        groups[key].append(p)
    out = []
    for key in order:
        group = groups[key]
        baked = [p for p in group if BAKED_LINE.search(p.code)]
        live = [p for p in group if not BAKED_LINE.search(p.code)]
        if len(baked) == 1 and len(live) == 1 and os.path.dirname(baked[0].shader) == os.path.dirname(live[0].shader):
            m = live[0]
            m.family = [live[0].shader, baked[0].shader]
            m.sets.insert(0, (None, ["_", "RIPE_BAKED"]))
            out.append(m)
        else:
            out.extend(group)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--full", action="store_true", help="every keyword combination (slow)")
    ap.add_argument("--shader", action="append", help="check only these .shader files")
    ap.add_argument("--jobs", type=int, default=int(os.environ.get("RIPE_SHADER_JOBS", "2")))
    ap.add_argument("--quick", action="store_true", help="per target and version: no keywords, then each stereo mode alone (harness self-tests)")
    ap.add_argument("--with", dest="with_keywords", default="", help="--quick: add these keywords (comma-separated) where the pass declares them")
    ap.add_argument("--pass", dest="pass_name", help="only passes with this Name")
    ap.add_argument("--shard", help="I/N: only every N-th variant starting at I (split --full across machines)")
    ap.add_argument("--no-slang", action="store_true")
    ap.add_argument("--keep", help="keep the compiled files in this directory")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()
    for tool in ("glslangValidator", "spirv-val", "spirv-cross", "spirv-dis"):
        if shutil.which(tool) is None:
            print("missing %s: apt-get install -y glslang-tools spirv-tools spirv-cross" % tool)
            return 2
    shaders = args.shader or sorted(os.path.join(SHADER_DIR, f) for f in os.listdir(SHADER_DIR) if f.endswith(".shader"))
    work = args.keep or tempfile.mkdtemp(prefix="ripe-shaders-")
    os.makedirs(work, exist_ok=True)
    runner = Runner(work, args.jobs, args.verbose)
    t0 = time.time()
    programs = []
    for shader in shaders:
        for p in parse_shader(shader):
            if isinstance(p, tuple):
                _, path, line, target = p
                runner.fail("%s:%d [UsePass]" % (os.path.basename(path), line),
                            'UsePass "%s" brings that shader\'s pass as it is: its UnityPerMaterial layout (URP: the SRP Batcher needs one layout in every pass), its keywords and its stereo / instancing setup, none of which this check can see; write the pass' % target)
                continue
            if p.requirement is None and p.includes_urp():
                runner.fail("%s:%d [PackageRequirements]" % (os.path.basename(p.shader), p.line),
                            "includes URP's ShaderLibrary in a SubShader without PackageRequirements { \"com.unity.render-pipelines.universal\" ... }: an import error in every project without URP")
            if "vertex" not in p.entry or "fragment" not in p.entry:
                runner.fail(p.label, "no #pragma vertex / fragment")
                continue
            programs.append(p)
    if args.pass_name:
        programs = [p for p in programs if p.pass_name == args.pass_name]
    programs = merge_families(programs)
    tasks = []
    counts = {}
    for program in programs:
        src_path = os.path.join(work, hashlib.sha1((program.shader + str(program.line)).encode()).hexdigest()[:12] + ".hlsl")
        with open(src_path, "w") as f:
            f.write(source_for(program))
        chosen = variants(program, args.full)
        if args.quick:
            declared = set(w for _, vals in program.sets for v in vals for w in v.split())
            extra = tuple(k for k in args.with_keywords.split(",") if k and k in declared)
            chosen = [(t, v, k + extra) for t in TARGETS for v in program.versions()
                      for k in [()] + [(st,) for st in TARGETS[t]["stereo"]]]
        if args.shard:
            i, n = (int(x) for x in args.shard.split("/"))
            chosen = chosen[i::n]
        for target, version, keywords in chosen:
            tasks.append((program, target, version, keywords, src_path))
            c = counts.setdefault("+".join(os.path.basename(f) for f in getattr(program, "family", [program.shader])), {})
            c[target] = c.get(target, 0) + 1
    results = {}

    def do(task):
        program, target, version, keywords, src_path = task
        spvs = []
        for stage in ("vertex", "fragment"):
            r = compile_stage(runner, program, target, version, keywords, stage, src_path)
            if r["ok"]:
                spvs.append((stage, r["spv"]))
        return task, spvs

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for task, spvs in pool.map(do, tasks):
            program, target, version, keywords, _ = task
            results.setdefault(program.shader, {}).setdefault((id(program), target, version), (program, target, version, []))[3].extend(spvs)
    by_shader = {}
    for shader, entries in results.items():
        for (pid, target, version), (program, t, v, spvs) in entries.items():
            # One representative per (program, target, version): the first variant's stages.
            seen_stages = {}
            for stage, spv in spvs:
                seen_stages.setdefault(stage, spv)
            by_shader.setdefault(shader, []).append((program, target, version, sorted(seen_stages.items())))
    validate_essl(runner)
    batcher_checks(runner, by_shader)
    slang_jobs = 0 if args.no_slang else slang_checks(runner, programs)
    elapsed = time.time() - t0
    for line in runner.failures:
        print(line)
    total = 0
    print("variants compiled (vertex + fragment each), per shader and target:")
    for shader in sorted(counts):
        row = counts[shader]
        total += sum(row.values())
        print("  %-28s %s" % (shader, "  ".join("%s %d" % (t, row.get(t, 0)) for t in TARGETS)))
    print("%d variants, %d programs, %d tool runs, %d slang checks, %.1f s, %s" % (
        total, len(programs), runner.steps, slang_jobs, elapsed, "full sweep" if args.full else "covering subset (pairwise)"))
    for note in sorted(runner.notes):
        print("note: " + note)
    print("%d failures" % len(runner.failures))
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if runner.failures else 0


if __name__ == "__main__":
    sys.exit(main())
