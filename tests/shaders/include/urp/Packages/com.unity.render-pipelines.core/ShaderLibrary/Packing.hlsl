// Test stand-in for com.unity.render-pipelines.core ShaderLibrary/Packing.hlsl (core 12.1 to
// 17.x): the octahedral normal packing URP's depth-normals passes use.
#ifndef UNITY_PACKING_INCLUDED
#define UNITY_PACKING_INCLUDED

// Octahedral encoding, output in [-1, 1].
float2 PackNormalOctQuadEncode(float3 n)
{
    n *= rcp(max(dot(abs(n), 1.0), 1e-6));
    float t = saturate(-n.z);
    return n.xy + float2(n.x >= 0.0 ? t : -t, n.y >= 0.0 ? t : -t);
}

// Two values in [0, 1] to three 8-bit channels (12 bits each).
float3 PackFloat2To888(float2 f)
{
    uint2 i = (uint2)(f * 4095.5);
    uint2 hi = i >> 8;
    uint2 lo = i & 255;
    uint3 cb = uint3(lo, hi.x | (hi.y << 4));
    return cb / 255.0;
}

#endif
