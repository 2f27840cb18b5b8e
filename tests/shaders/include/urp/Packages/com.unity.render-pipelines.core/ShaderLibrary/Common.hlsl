// Test stand-in for com.unity.render-pipelines.core ShaderLibrary/Common.hlsl with the per-API
// headers it includes (API/D3D11.hlsl, API/Vulkan.hlsl, API/GLES3.hlsl, API/Metal.hlsl) and
// Color.hlsl, for core 12.1 (2021.3), 14.0 (2022.3), 17.0 (6000.0) and 17.1+ (6000.1-6000.3):
// precision types, texture and sampler macros, constant buffers, clip-space conventions, sRGB.
// Same names and expansions as the originals for what the Ripe shaders reach.
#ifndef UNITY_COMMON_INCLUDED
#define UNITY_COMMON_INCLUDED

#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/Version.hlsl"

#if !defined(SHADER_API_D3D11) && !defined(SHADER_API_VULKAN) && !defined(SHADER_API_GLES3) && !defined(SHADER_API_METAL)
    #error unsupported shader api
#endif

// API headers: D3D11, Vulkan and Metal have reversed Z and UVs starting at the top; GLES3 neither.
#if defined(SHADER_API_D3D11) || defined(SHADER_API_VULKAN) || defined(SHADER_API_METAL)
    #define UNITY_UV_STARTS_AT_TOP 1
    #define UNITY_REVERSED_Z 1
    #define UNITY_NEAR_CLIP_VALUE (1.0)
    #define UNITY_RAW_FAR_CLIP_VALUE (0.0)
#else
    #define UNITY_UV_STARTS_AT_TOP 0
    #define UNITY_REVERSED_Z 0
    #define UNITY_NEAR_CLIP_VALUE (-1.0)
    #define UNITY_RAW_FAR_CLIP_VALUE (1.0)
#endif

#define CBUFFER_START(name) cbuffer name {
#define CBUFFER_END };

// real: half on mobile (min16float in Unity's FXC path), float elsewhere.
#if defined(SHADER_API_MOBILE) || defined(SHADER_API_SWITCH)
    #define REAL_IS_HALF 1
#else
    #define REAL_IS_HALF 0
#endif
#if REAL_IS_HALF
    #define real half
    #define real2 half2
    #define real3 half3
    #define real4 half4
    #define real3x3 half3x3
    #define real4x4 half4x4
#else
    #define real float
    #define real2 float2
    #define real3 float3
    #define real4 float4
    #define real3x3 float3x3
    #define real4x4 float4x4
#endif

#define HALF_MIN 6.103515625e-5
#define FLT_EPS 5.960464478e-8
#define FLT_MIN 1.175494351e-38
#define PI 3.14159265358979323846

#define TEXTURE2D(textureName) Texture2D textureName
#define TEXTURE2D_ARRAY(textureName) Texture2DArray textureName
#define TEXTURE2D_SHADOW(textureName) TEXTURE2D(textureName)
#define SAMPLER(samplerName) SamplerState samplerName
#define SAMPLER_CMP(samplerName) SamplerComparisonState samplerName
#define SAMPLE_TEXTURE2D(textureName, samplerName, coord2) textureName.Sample(samplerName, coord2)
#define SAMPLE_TEXTURE2D_LOD(textureName, samplerName, coord2, lod) textureName.SampleLevel(samplerName, coord2, lod)
#define SAMPLE_TEXTURE2D_ARRAY(textureName, samplerName, coord2, index) textureName.Sample(samplerName, float3(coord2, index))
#define SAMPLE_TEXTURE2D_ARRAY_LOD(textureName, samplerName, coord2, index, lod) textureName.SampleLevel(samplerName, float3(coord2, index), lod)
#define SAMPLE_TEXTURE2D_SHADOW(textureName, samplerName, coord3) textureName.SampleCmpLevelZero(samplerName, (coord3).xy, (coord3).z)

#define UNITY_BRANCH [branch]
#define UNITY_UNROLL [unroll]
#define UNITY_LOOP [loop]

// Color.hlsl
real3 SRGBToLinear(real3 c)
{
    real3 linearRGBLo = c / 12.92;
    real3 linearRGBHi = pow((c + 0.055) / 1.055, real3(2.4, 2.4, 2.4));
    return (c <= 0.04045) ? linearRGBLo : linearRGBHi;
}

real Pow4(real x) { return (x * x) * (x * x); }
float Sq(float x) { return x * x; }

#endif
