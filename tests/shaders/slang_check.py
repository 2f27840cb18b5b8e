#!/usr/bin/env python3
"""Second front end for the shader compile check: Slang (the slangpy package from PyPI) parses
and type-checks each job from compile.py (one pass, stage, target and stand-in version, with
that stage's defines), on a CPU device (no GPU needed). Prints `FAIL <label> :: <message>` per
failure and `slang: N checked` at the end.

Slang is more lenient than FXC in places (it accepts `unorm` as a parameter name), so it adds
checks of its own rather than repeating glslang's."""
import json
import os
import sys


# FXC compiles the built-in pipeline's DX9-style samplers (sampler2D, tex2D) in its backwards
# compatibility mode, glslang with --hlsl-dx9-compatible; Slang needs them spelled out.
DX9_PRELUDE = """
typealias sampler2D = Sampler2D<float4>;
typealias samplerCUBE = SamplerCube<float4>;
float4 tex2D(Sampler2D<float4> s, float2 uv) { return s.Sample(uv); }
float4 tex2Dlod(Sampler2D<float4> s, float4 uv) { return s.SampleLevel(uv.xy, uv.w); }
float4 tex2Dproj(Sampler2D<float4> s, float4 uv) { return s.Sample(uv.xy / uv.w); }
float4 texCUBE(SamplerCube<float4> s, float3 v) { return s.Sample(v); }
"""


def main():
    jobs = json.load(open(sys.argv[1]))
    import slangpy as spy
    device = None
    checked = 0
    sessions = {}
    for job in jobs:
        # One session per include path set (creating one loads Slang's core module: slow); the
        # job's defines go in front of its source.
        key = tuple(job["includes"])
        if key not in sessions:
            opts = spy.SlangCompilerOptions({"include_paths": job["includes"]})
            if device is None:
                device = spy.Device(type=spy.DeviceType.cpu, compiler_options=opts, enable_hot_reload=False)
            sessions[key] = device.create_slang_session(opts)
        session = sessions[key]
        prelude = ""
        for d in job["defines"]:
            name, _, value = d.partition("=")
            prelude += "#define %s %s\n" % (name, value or "1")
        # Loading a module parses and type-checks every function in it (entry points need no
        # attribute for that), which is what this second front end is for.
        try:
            source = prelude + (DX9_PRELUDE if job.get("dx9") else "") + job["source"]
            session.load_module_from_source("ripe_check_%d" % checked, source)
        except Exception as e:
            msg = str(e).strip().replace("\n", "\\n")
            print("FAIL %s :: %s" % (job["label"], msg[:3000]))
        checked += 1
    print("slang: %d checked" % checked)
    return 0


if __name__ == "__main__":
    sys.exit(main())
