#!/usr/bin/env python3
"""Writes the package's four .shader files (unity_package/Runtime/Shaders) from one description.

The URP shaders carry one SubShader per URP version range (PackageRequirements), because the
keywords URP enables differ by version: Forward+ is `_FORWARD_PLUS` from URP 14 to 17.0 and
`_CLUSTER_LIGHT_LOOP` from 17.1; soft-shadow quality keywords exist from URP 15. Declaring a
keyword a version never enables would only add variants (and, for `_FORWARD_PLUS` on 17.1+, a
deprecation warning). The last SubShader has no pipeline tag: the unlit fallback for pipelines the
package does not support (HDRP, custom SRPs), built on UnityCG.cginc only.

  python3 tests/shaders/generate.py          write the files
  python3 tests/shaders/generate.py --check  exit 1 if a file differs from what would be written
"""
import os
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
OUT = os.path.join(ROOT, "unity_package", "Runtime", "Shaders")

def material_properties():
    """The item's material inputs: albedo with the smoothness in its alpha (1 - perceptual roughness,
    Unity's "Smoothness Source: Albedo Alpha"; live: the manager's albedo, baked: the base texture
    the composite starts from) and the height map (live: the manager's; baked: the skin's relief
    before ageing, from ripe_bake_copy_base_height). RipeAgeing.hlsl turns both into a bumped
    normal and a highlight."""
    return (
        '        _RipeAlbedo ("Albedo, smoothness in A (live) / base (baked)", 2D) = "white" {}\n'
        '        _RipeHeight ("Height (R16 / RHalf / RFloat, 0.5 = none; baked: base relief)", 2D) = "gray" {}\n'
    )


PROPERTIES = """    Properties
    {
""" + material_properties() + """        [HideInInspector] _RipeArrival ("Baked arrival days", 2D) = "white" {}
        [HideInInspector] _RipeDeparture ("Baked departure days", 2D) = "white" {}
        [HideInInspector] _RipeCoverage ("Baked coverage (RGBA8, layer k in channel k)", 2D) = "white" {}
        [HideInInspector] _RipeRamps ("Baked ramps", 2D) = "black" {}
        [HideInInspector] _RipeTime ("Baked time axis", Vector) = (0, 0, 0, 0)
        [HideInInspector] _RipeRampDays ("Baked ramp lengths", Vector) = (0, 0, 0, 0)
        [HideInInspector] _RipeSessionAlbedo ("Session tiles' albedo (hybrid)", 2D) = "white" {}
        [HideInInspector] _RipeSessionHeight ("Session tiles' height (hybrid)", 2D) = "gray" {}
        [HideInInspector] _RipeSessionMask ("Session tile mask (hybrid)", 2D) = "black" {}
        _RipeHeightScaleMm ("Height full scale (mm)", Float) = 2
        _RipeBumpStrength ("Bump strength", Range(0, 4)) = 1
        _RipeStartDay ("Start day", Float) = 0
    }
"""

# URP SubShaders: (PackageRequirements range, label, Forward+ pragma or None, soft-shadow set).
URP_RANGES = [
    ("[17.1,99.0)", "URP 17.1 and later (Unity 6.1+): clustered loop keyword _CLUSTER_LIGHT_LOOP",
     "#pragma multi_compile _ _CLUSTER_LIGHT_LOOP",
     "#pragma multi_compile_fragment _ _SHADOWS_SOFT _SHADOWS_SOFT_LOW _SHADOWS_SOFT_MEDIUM _SHADOWS_SOFT_HIGH"),
    ("[15.0,17.1)", "URP 15 to 17.0 (Unity 2023.1 to 6.0): Forward+ keyword _FORWARD_PLUS, soft-shadow quality",
     "#pragma multi_compile _ _FORWARD_PLUS",
     "#pragma multi_compile_fragment _ _SHADOWS_SOFT _SHADOWS_SOFT_LOW _SHADOWS_SOFT_MEDIUM _SHADOWS_SOFT_HIGH"),
    ("[14.0,15.0)", "URP 14 (Unity 2022.2/2022.3): Forward+ keyword _FORWARD_PLUS",
     "#pragma multi_compile _ _FORWARD_PLUS",
     "#pragma multi_compile_fragment _ _SHADOWS_SOFT"),
    ("[12.0,14.0)", "URP 12 and 13 (Unity 2021.2 to 2022.1): per-object additional lights only",
     None,
     "#pragma multi_compile_fragment _ _SHADOWS_SOFT"),
]


def program(lines, baked, pass_define, language="HLSL"):
    body = ["            %sPROGRAM" % language, "            #pragma target 3.5"]
    body += ["            " + l for l in lines]
    if baked:
        body.append("            #define RIPE_BAKED 1")
    body.append("            #define %s 1" % pass_define)
    body.append('            #include "%s"' % ("RipeProduceURP.hlsl" if language == "HLSL" else "RipeProduceBuiltin.cginc"))
    body.append("            END%s" % language)
    return "\n".join(body)


def urp_subshader(rng, label, fplus, soft, baked):
    common = ["#pragma multi_compile_instancing"]
    fwd = [
        "#pragma vertex RipeVertex",
        "#pragma fragment RipeForwardFragment",
        "#pragma multi_compile _ _MAIN_LIGHT_SHADOWS _MAIN_LIGHT_SHADOWS_CASCADE _MAIN_LIGHT_SHADOWS_SCREEN",
        "#pragma multi_compile _ _ADDITIONAL_LIGHTS_VERTEX _ADDITIONAL_LIGHTS",
    ]
    if fplus:
        fwd.append(fplus)
    fwd += [
        "#pragma multi_compile_fragment _ _ADDITIONAL_LIGHT_SHADOWS",
        soft,
        "#pragma multi_compile_fragment _ _SCREEN_SPACE_OCCLUSION",
        "#pragma multi_compile_fog",
    ] + common
    depth_mask = "ColorMask R" if rng != "[12.0,14.0)" else "ColorMask 0"
    shadow = ["#pragma vertex RipeVertex", "#pragma fragment RipeDepthFragment",
              "#pragma multi_compile_vertex _ _CASTING_PUNCTUAL_LIGHT_SHADOW"] + common
    depth = ["#pragma vertex RipeVertex", "#pragma fragment RipeDepthFragment"] + common
    normals = ["#pragma vertex RipeVertex", "#pragma fragment RipeDepthNormalsFragment",
               "#pragma multi_compile_fragment _ _GBUFFER_NORMALS_OCT"] + common
    return """    // %s
    SubShader
    {
        PackageRequirements { "com.unity.render-pipelines.universal": "%s" }
        Tags { "RenderType" = "Opaque" "RenderPipeline" = "UniversalPipeline" "Queue" = "Geometry" }
        Pass
        {
            Name "ForwardLit"
            Tags { "LightMode" = "UniversalForwardOnly" }
%s
        }
        Pass
        {
            Name "ShadowCaster"
            Tags { "LightMode" = "ShadowCaster" }
            ZWrite On
            ZTest LEqual
            ColorMask 0
%s
        }
        Pass
        {
            Name "DepthOnly"
            Tags { "LightMode" = "DepthOnly" }
            ZWrite On
            %s
%s
        }
        Pass
        {
            Name "DepthNormalsOnly"
            Tags { "LightMode" = "DepthNormalsOnly" }
            ZWrite On
%s
        }
    }
""" % (label, rng, program(fwd, baked, "RIPE_PASS_FORWARD"),
       program(shadow, baked, "RIPE_PASS_SHADOWCASTER"), depth_mask,
       program(depth, baked, "RIPE_PASS_DEPTHONLY"), program(normals, baked, "RIPE_PASS_DEPTHNORMALS"))


def unlit_subshader(baked):
    lines = ["#pragma vertex RipeVertex", "#pragma fragment RipeFragment", "#pragma multi_compile_instancing"]
    return """    // Any other pipeline (HDRP, a custom SRP): unlit, so the item is visibly there and visibly not lit.
    SubShader
    {
        Tags { "RenderType" = "Opaque" "Queue" = "Geometry" }
        Pass
        {
            Name "Unlit"
%s
        }
    }
""" % program(lines, baked, "RIPE_PASS_UNLIT", "CG")


def builtin_subshader(baked):
    base = ["#pragma vertex RipeVertex", "#pragma fragment RipeFragment",
            "#pragma multi_compile_fwdbase nolightmap nodynlightmap nodirlightmap",
            "#pragma multi_compile_fog", "#pragma multi_compile_instancing"]
    add = ["#pragma vertex RipeVertex", "#pragma fragment RipeFragment",
           "#pragma multi_compile_fwdadd_fullshadows",
           "#pragma multi_compile_fog", "#pragma multi_compile_instancing"]
    shadow = ["#pragma vertex RipeVertex", "#pragma fragment RipeFragment",
              "#pragma multi_compile_shadowcaster", "#pragma multi_compile_instancing"]
    return """    SubShader
    {
        Tags { "RenderType" = "Opaque" "Queue" = "Geometry" }
        Pass
        {
            Name "FORWARD"
            Tags { "LightMode" = "ForwardBase" }
%s
        }
        Pass
        {
            Name "FORWARD_DELTA"
            Tags { "LightMode" = "ForwardAdd" }
            Blend One One
            ZWrite Off
%s
        }
        Pass
        {
            Name "ShadowCaster"
            Tags { "LightMode" = "ShadowCaster" }
            ZWrite On
            ZTest LEqual
%s
        }
    }
""" % (program(base, baked, "RIPE_PASS_FORWARDBASE", "CG"),
       program(add, baked, "RIPE_PASS_FORWARDADD", "CG"),
       program(shadow, baked, "RIPE_PASS_SHADOWCASTER", "CG"))


HEADER = "// Generated by tests/shaders/generate.py from one description; edit that, then run it.\n"

SHADERS = {
    "RipeProduce.shader": ("Ripe/Produce", False, "builtin",
        "Ripe produce, built-in render pipeline, live (and frozen) ageing: the albedo and height maps the\n"
        "// native AgeingManager writes. Passes: RipeProduceBuiltin.cginc."),
    "RipeProduceBaked.shader": ("Ripe/Produce Baked", True, "builtin",
        "Ripe produce, built-in render pipeline, baked ageing: the arrival-time maps composited at the\n"
        "// item's day (_RipeSceneDay, global, plus the material's _RipeStartDay). Passes: RipeProduceBuiltin.cginc."),
    "RipeProduceURP.shader": ("Ripe/URP/Produce", False, "urp",
        "Ripe produce, Universal Render Pipeline 12 to 17, live (and frozen) ageing. Passes:\n"
        "// RipeProduceURP.hlsl; one SubShader per URP version range, then an unlit fallback."),
    "RipeProduceBakedURP.shader": ("Ripe/URP/Produce Baked", True, "urp",
        "Ripe produce, Universal Render Pipeline 12 to 17, baked ageing. Passes: RipeProduceURP.hlsl;\n"
        "// one SubShader per URP version range, then an unlit fallback."),
}


def render(name):
    shader_name, baked, kind, doc = SHADERS[name]
    text = HEADER + "// " + doc + "\n"
    text += 'Shader "%s"\n{\n' % shader_name + PROPERTIES
    if kind == "urp":
        for rng, label, fplus, soft in URP_RANGES:
            text += urp_subshader(rng, label, fplus, soft, baked)
        text += unlit_subshader(baked)
        text += "    Fallback Off\n}\n"
    else:
        text += builtin_subshader(baked)
        text += '    Fallback Off\n}\n'
    return text


def main():
    check = "--check" in sys.argv[1:]
    stale = []
    for name in sorted(SHADERS):
        path = os.path.join(OUT, name)
        text = render(name)
        old = open(path).read() if os.path.exists(path) else None
        if old != text:
            stale.append(name)
            if not check:
                with open(path, "w") as f:
                    f.write(text)
    if check and stale:
        print("out of date (run python3 tests/shaders/generate.py): " + ", ".join(stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
