// Test stand-in for com.unity.render-pipelines.universal ShaderLibrary/Input.hlsl with
// UnityInput.hlsl and core SpaceTransforms.hlsl (URP 12.1, 14.0, 17.0, 17.1+): InputData, the
// light constants, the engine's per-draw and per-camera values (UnityPerDraw, as the SRP Batcher
// expects), stereo matrices and eye index, and the object/world/clip transforms.
#ifndef UNIVERSAL_INPUT_INCLUDED
#define UNIVERSAL_INPUT_INCLUDED

#if defined(SHADER_API_MOBILE) || defined(SHADER_API_GLES3)
    #define MAX_VISIBLE_LIGHTS 32
#else
    #define MAX_VISIBLE_LIGHTS 256
#endif
#define MAX_SHADOW_CASCADES 4

struct InputData
{
    float3 positionWS;
#if VERSION_GREATER_EQUAL(14, 0)
    float4 positionCS;
#endif
    float3 normalWS;
    half3 viewDirectionWS;
    float4 shadowCoord;
    half fogCoord;
    half3 vertexLighting;
    half3 bakedGI;
    float2 normalizedScreenSpaceUV;
    half4 shadowMask;
    half3x3 tangentToWorld;
};

// UnityInput.hlsl: which stereo path (Metal stereo instancing from 17.0 in this stand-in), the
// stereo matrices and the eye index, then UnityInstancing.hlsl (Input.hlsl's order).
#if defined(STEREO_INSTANCING_ON) && (defined(SHADER_API_D3D11) || defined(SHADER_API_GLES3) || defined(SHADER_API_VULKAN) || (defined(SHADER_API_METAL) && VERSION_GREATER_EQUAL(17, 0)))
    #define UNITY_STEREO_INSTANCING_ENABLED
#endif
#if defined(STEREO_MULTIVIEW_ON) && (defined(SHADER_API_GLES3) || defined(SHADER_API_VULKAN))
    #define UNITY_STEREO_MULTIVIEW_ENABLED
#endif
#if defined(UNITY_STEREO_INSTANCING_ENABLED) || defined(UNITY_STEREO_MULTIVIEW_ENABLED)
    #define USING_STEREO_MATRICES
#endif
#if defined(USING_STEREO_MATRICES)
    #define glstate_matrix_projection unity_StereoMatrixP[unity_StereoEyeIndex]
    #define unity_MatrixV unity_StereoMatrixV[unity_StereoEyeIndex]
    #define unity_MatrixVP unity_StereoMatrixVP[unity_StereoEyeIndex]
    #define _WorldSpaceCameraPos unity_StereoWorldSpaceCameraPos[unity_StereoEyeIndex]
#endif
#if defined(UNITY_STEREO_MULTIVIEW_ENABLED) && defined(SHADER_STAGE_VERTEX)
    #define UNITY_DECLARE_MULTIVIEW(number_of_views) CBUFFER_START(OVR_multiview) uint gl_ViewID; uint numViews_##number_of_views; CBUFFER_END
    #define UNITY_VIEWID gl_ViewID
    #define unity_StereoEyeIndex UNITY_VIEWID
    UNITY_DECLARE_MULTIVIEW(2);
#elif defined(UNITY_STEREO_INSTANCING_ENABLED) || defined(UNITY_STEREO_MULTIVIEW_ENABLED)
    static uint unity_StereoEyeIndex;
#endif
#include "Packages/com.unity.render-pipelines.core/ShaderLibrary/UnityInstancing.hlsl"

float4 _Time;
#if !defined(USING_STEREO_MATRICES)
float3 _WorldSpaceCameraPos;
#endif
float4 _ProjectionParams;
float4 _ScreenParams;
float4 _ScaledScreenParams;
float4 _ZBufferParams;
float4 unity_OrthoParams;

CBUFFER_START(UnityPerDraw)
    float4x4 unity_ObjectToWorld;
    float4x4 unity_WorldToObject;
    float4 unity_LODFade;
    real4 unity_WorldTransformParams;
#if VERSION_GREATER_EQUAL(14, 0)
    float4 unity_RenderingLayer;
#endif
    real4 unity_LightData;
    real4 unity_LightIndices[2];
    float4 unity_ProbesOcclusion;
    real4 unity_SpecCube0_HDR;
    float4 unity_LightmapST;
    float4 unity_DynamicLightmapST;
    real4 unity_SHAr;
    real4 unity_SHAg;
    real4 unity_SHAb;
    real4 unity_SHBr;
    real4 unity_SHBg;
    real4 unity_SHBb;
    real4 unity_SHC;
CBUFFER_END

#if defined(USING_STEREO_MATRICES)
CBUFFER_START(UnityStereoViewBuffer)
    float4x4 unity_StereoMatrixP[2];
    float4x4 unity_StereoMatrixV[2];
    float4x4 unity_StereoMatrixVP[2];
    float3 unity_StereoWorldSpaceCameraPos[2];
CBUFFER_END
#endif


#if !defined(USING_STEREO_MATRICES)
float4x4 glstate_matrix_projection;
float4x4 unity_MatrixV;
float4x4 unity_MatrixVP;
#endif

CBUFFER_START(UnityFog)
    float4 unity_FogParams;
    real4 unity_FogColor;
CBUFFER_END

// Lights (Input.hlsl, the constant-buffer path).
float4 _MainLightPosition;
half4 _MainLightColor;
#if VERSION_GREATER_EQUAL(14, 0)
uint _MainLightLayerMask;
#endif
half4 _AdditionalLightsCount;
CBUFFER_START(AdditionalLights)
    float4 _AdditionalLightsPosition[MAX_VISIBLE_LIGHTS];
    half4 _AdditionalLightsColor[MAX_VISIBLE_LIGHTS];
    half4 _AdditionalLightsAttenuation[MAX_VISIBLE_LIGHTS];
    half4 _AdditionalLightsSpotDir[MAX_VISIBLE_LIGHTS];
    half4 _AdditionalLightsOcclusionProbes[MAX_VISIBLE_LIGHTS];
CBUFFER_END

// SpaceTransforms.hlsl
#define UNITY_MATRIX_M unity_ObjectToWorld
#define UNITY_MATRIX_I_M unity_WorldToObject
#define UNITY_MATRIX_V unity_MatrixV
#define UNITY_MATRIX_VP unity_MatrixVP
#define UNITY_MATRIX_P glstate_matrix_projection
#if defined(UNITY_INSTANCING_ENABLED)
    #undef UNITY_MATRIX_M
    #undef UNITY_MATRIX_I_M
    #define UNITY_MATRIX_M unity_ObjectToWorldArray[unity_InstanceID]
    #define UNITY_MATRIX_I_M unity_WorldToObjectArray[unity_InstanceID]
#endif

float3 TransformObjectToWorld(float3 positionOS) { return mul(UNITY_MATRIX_M, float4(positionOS, 1.0)).xyz; }
float3 TransformWorldToView(float3 positionWS) { return mul(UNITY_MATRIX_V, float4(positionWS, 1.0)).xyz; }
float4 TransformWorldToHClip(float3 positionWS) { return mul(UNITY_MATRIX_VP, float4(positionWS, 1.0)); }
float3 TransformObjectToWorldNormal(float3 normalOS, bool doNormalize = true)
{
    float3 normalWS = mul(normalOS, (float3x3)UNITY_MATRIX_I_M);
    if (doNormalize)
        return normalize(normalWS);
    return normalWS;
}

#endif
