// Test stand-in for com.unity.render-pipelines.universal ShaderLibrary/Core.hlsl (URP 12.1 /
// Unity 2021.3, 14.0 / 2022.3, 17.0 / 6000.0, 17.1+ / 6000.1-6000.3). Forward+ / clustered light
// loop keywords per version, as in the originals:
//   URP 12: none (a shader's _FORWARD_PLUS means nothing);
//   URP 14 to 17.0: _FORWARD_PLUS -> USE_FORWARD_PLUS 1 (else 0), forces _ADDITIONAL_LIGHTS and
//                   drops _ADDITIONAL_LIGHTS_VERTEX;
//   URP 17.1+: ForwardPlusKeyword.deprecated.hlsl first (_FORWARD_PLUS warns and turns into
//              _CLUSTER_LIGHT_LOOP), then _CLUSTER_LIGHT_LOOP -> USE_CLUSTER_LIGHT_LOOP 1 (else 0)
//              with the same forcing; USE_FORWARD_PLUS is no longer defined.
// Then the core library, Input.hlsl, the vertex input structs and ShaderVariablesFunctions.hlsl.
#ifndef UNIVERSAL_PIPELINE_CORE_INCLUDED
#define UNIVERSAL_PIPELINE_CORE_INCLUDED

#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/Version.hlsl"

#if VERSION_GREATER_EQUAL(17, 1)
    #include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/ForwardPlusKeyword.deprecated.hlsl"
    #if defined(_CLUSTER_LIGHT_LOOP)
        #define USE_CLUSTER_LIGHT_LOOP 1
    #else
        #define USE_CLUSTER_LIGHT_LOOP 0
    #endif
    #if USE_CLUSTER_LIGHT_LOOP
        #define _ADDITIONAL_LIGHTS 1
        #undef _ADDITIONAL_LIGHTS_VERTEX
    #endif
#elif VERSION_GREATER_EQUAL(14, 0)
    #if defined(_FORWARD_PLUS)
        #define _ADDITIONAL_LIGHTS 1
        #undef _ADDITIONAL_LIGHTS_VERTEX
        #define USE_FORWARD_PLUS 1
    #else
        #define USE_FORWARD_PLUS 0
    #endif
#endif

#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/Common.hlsl"
#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/Packing.hlsl"
#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Input.hlsl"

#if UNITY_REVERSED_Z
    #define UNITY_Z_0_FAR_FROM_CLIPSPACE(coord) max(((1.0 - (coord) / _ProjectionParams.y) * _ProjectionParams.z), 0)
#else
    #define UNITY_Z_0_FAR_FROM_CLIPSPACE(coord) max(((coord + _ProjectionParams.y) / (_ProjectionParams.z + _ProjectionParams.y)) * _ProjectionParams.z, 0)
#endif

// Stereo: screen-space textures are arrays indexed by the eye.
#if defined(UNITY_STEREO_INSTANCING_ENABLED) || defined(UNITY_STEREO_MULTIVIEW_ENABLED)
    #define SLICE_ARRAY_INDEX unity_StereoEyeIndex
    #define TEXTURE2D_X(textureName) TEXTURE2D_ARRAY(textureName)
    #define SAMPLE_TEXTURE2D_X(textureName, samplerName, coord2) SAMPLE_TEXTURE2D_ARRAY(textureName, samplerName, coord2, SLICE_ARRAY_INDEX)
    #define SAMPLE_TEXTURE2D_X_LOD(textureName, samplerName, coord2, lod) SAMPLE_TEXTURE2D_ARRAY_LOD(textureName, samplerName, coord2, SLICE_ARRAY_INDEX, lod)
#else
    #define SLICE_ARRAY_INDEX 0
    #define TEXTURE2D_X(textureName) TEXTURE2D(textureName)
    #define SAMPLE_TEXTURE2D_X(textureName, samplerName, coord2) SAMPLE_TEXTURE2D(textureName, samplerName, coord2)
    #define SAMPLE_TEXTURE2D_X_LOD(textureName, samplerName, coord2, lod) SAMPLE_TEXTURE2D_LOD(textureName, samplerName, coord2, lod)
#endif

struct VertexPositionInputs
{
    float3 positionWS;
    float3 positionVS;
    float4 positionCS;
    float4 positionNDC;
};

struct VertexNormalInputs
{
    real3 tangentWS;
    real3 bitangentWS;
    float3 normalWS;
};

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/ShaderVariablesFunctions.hlsl"

#endif
