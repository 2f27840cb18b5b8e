// Test stand-in for Unity's built-in CGIncludes/UnityShaderVariables.cginc (2021.3.45f1 to
// 6000.3.22f1): the engine's per-camera, per-light and per-draw values the Ripe shaders read, the
// stereo matrices and eye index, then UnityInstancing.cginc (as the original does at its end).
// Unity includes it in every CGPROGRAM after HLSLSupport.cginc.
#ifndef UNITY_SHADER_VARIABLES_INCLUDED
#define UNITY_SHADER_VARIABLES_INCLUDED

#include "HLSLSupport.cginc"

#if defined(DIRECTIONAL_COOKIE) || defined(DIRECTIONAL)
    #define USING_DIRECTIONAL_LIGHT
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

CBUFFER_START(UnityPerCamera)
    float4 _Time;
    #if !defined(USING_STEREO_MATRICES)
    float3 _WorldSpaceCameraPos;
    #endif
    float4 _ProjectionParams;
    float4 _ScreenParams;
    float4 _ZBufferParams;
CBUFFER_END

CBUFFER_START(UnityLighting)
    float4 _WorldSpaceLightPos0;
    float4 _LightPositionRange;
    float4 unity_4LightPosX0;
    float4 unity_4LightPosY0;
    float4 unity_4LightPosZ0;
    half4 unity_4LightAtten0;
    half4 unity_LightColor[8];
    half4 unity_SHAr;
    half4 unity_SHAg;
    half4 unity_SHAb;
    half4 unity_SHBr;
    half4 unity_SHBg;
    half4 unity_SHBb;
    half4 unity_SHC;
CBUFFER_END

CBUFFER_START(UnityShadows)
    float4 unity_LightShadowBias;
    float4x4 unity_WorldToShadow[4];
    half4 _LightShadowData;
CBUFFER_END

CBUFFER_START(UnityPerDraw)
    float4x4 unity_ObjectToWorld;
    float4x4 unity_WorldToObject;
    float4 unity_LODFade;
    float4 unity_WorldTransformParams;
CBUFFER_END

#if defined(USING_STEREO_MATRICES)
GLOBAL_CBUFFER_START(UnityStereoGlobals)
    float4x4 unity_StereoMatrixP[2];
    float4x4 unity_StereoMatrixV[2];
    float4x4 unity_StereoMatrixVP[2];
    float3 unity_StereoWorldSpaceCameraPos[2];
GLOBAL_CBUFFER_END
#endif

#if defined(UNITY_STEREO_MULTIVIEW_ENABLED) && defined(SHADER_STAGE_VERTEX)
    #define unity_StereoEyeIndex UNITY_VIEWID
    UNITY_DECLARE_MULTIVIEW(2);
#elif defined(UNITY_STEREO_INSTANCING_ENABLED) || defined(UNITY_STEREO_MULTIVIEW_ENABLED)
    static uint unity_StereoEyeIndex;
#endif

CBUFFER_START(UnityPerFrame)
    #if !defined(USING_STEREO_MATRICES)
    float4x4 glstate_matrix_projection;
    float4x4 unity_MatrixV;
    float4x4 unity_MatrixVP;
    #endif
    fixed4 unity_AmbientSky;
CBUFFER_END

CBUFFER_START(UnityFog)
    fixed4 unity_FogColor;
    float4 unity_FogParams; // x = density / sqrt(ln(2)), y = density / ln(2), z = -1/(end-start), w = end/(end-start)
CBUFFER_END

#include "UnityInstancing.cginc"

#endif
