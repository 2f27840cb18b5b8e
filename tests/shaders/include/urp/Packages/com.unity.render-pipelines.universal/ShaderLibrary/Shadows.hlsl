// Test stand-in for com.unity.render-pipelines.universal ShaderLibrary/Shadows.hlsl (URP 12.1,
// 14.0, 17.0, 17.1+): main-light shadows (cascades, screen-space: _MAIN_LIGHT_SHADOWS_SCREEN reads
// an eye-indexed screen texture, so a stereo fragment must set the eye index up first), additional
// light shadows, soft shadows (_SHADOWS_SOFT; _LOW/_MEDIUM/_HIGH from URP 15), the shadow caster
// bias. Function names and signatures as the originals.
#ifndef UNIVERSAL_SHADOWS_INCLUDED
#define UNIVERSAL_SHADOWS_INCLUDED

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"

#if defined(_MAIN_LIGHT_SHADOWS) || defined(_MAIN_LIGHT_SHADOWS_CASCADE) || defined(_MAIN_LIGHT_SHADOWS_SCREEN)
    #define MAIN_LIGHT_CALCULATE_SHADOWS
#endif
#if defined(_ADDITIONAL_LIGHT_SHADOWS)
    #define ADDITIONAL_LIGHT_CALCULATE_SHADOWS
#endif
#if defined(_SHADOWS_SOFT) || (VERSION_GREATER_EQUAL(15, 0) && (defined(_SHADOWS_SOFT_LOW) || defined(_SHADOWS_SOFT_MEDIUM) || defined(_SHADOWS_SOFT_HIGH)))
    #define RIPE_STANDIN_SOFT_SHADOWS 1
#endif

TEXTURE2D_SHADOW(_MainLightShadowmapTexture);
TEXTURE2D_SHADOW(_AdditionalLightsShadowmapTexture);
SAMPLER_CMP(sampler_LinearClampCompare);
TEXTURE2D_X(_ScreenSpaceShadowmapTexture);
SAMPLER(sampler_ScreenSpaceShadowmapTexture);

CBUFFER_START(LightShadows)
    float4x4 _MainLightWorldToShadow[MAX_SHADOW_CASCADES + 1];
    float4 _CascadeShadowSplitSpheres0;
    float4 _CascadeShadowSplitSpheres1;
    float4 _CascadeShadowSplitSpheres2;
    float4 _CascadeShadowSplitSpheres3;
    float4 _CascadeShadowSplitSphereRadii;
    half4 _MainLightShadowOffset0;
    half4 _MainLightShadowParams;
    float4 _MainLightShadowmapSize;
    half4 _AdditionalShadowParams[MAX_VISIBLE_LIGHTS];
    float4x4 _AdditionalLightsWorldToShadow[MAX_VISIBLE_LIGHTS];
CBUFFER_END

float4 _ShadowBias;

half ComputeCascadeIndex(float3 positionWS)
{
    float3 fromCenter0 = positionWS - _CascadeShadowSplitSpheres0.xyz;
    float3 fromCenter1 = positionWS - _CascadeShadowSplitSpheres1.xyz;
    float3 fromCenter2 = positionWS - _CascadeShadowSplitSpheres2.xyz;
    float3 fromCenter3 = positionWS - _CascadeShadowSplitSpheres3.xyz;
    float4 distances2 = float4(dot(fromCenter0, fromCenter0), dot(fromCenter1, fromCenter1), dot(fromCenter2, fromCenter2), dot(fromCenter3, fromCenter3));
    half4 weights = half4(distances2 < _CascadeShadowSplitSphereRadii);
    weights.yzw = saturate(weights.yzw - weights.xyz);
    return half(4.0) - dot(weights, half4(4, 3, 2, 1));
}

float4 TransformWorldToShadowCoord(float3 positionWS)
{
#ifdef _MAIN_LIGHT_SHADOWS_CASCADE
    half cascadeIndex = ComputeCascadeIndex(positionWS);
#else
    half cascadeIndex = half(0.0);
#endif
    float4 shadowCoord = mul(_MainLightWorldToShadow[cascadeIndex], float4(positionWS, 1.0));
    return float4(shadowCoord.xyz, 0);
}

float4 GetShadowCoord(VertexPositionInputs vertexInput)
{
#if defined(_MAIN_LIGHT_SHADOWS_SCREEN) && !defined(_SURFACE_TYPE_TRANSPARENT)
    return ComputeScreenPos(vertexInput.positionCS);
#else
    return TransformWorldToShadowCoord(vertexInput.positionWS);
#endif
}

half SampleScreenSpaceShadowmap(float4 shadowCoord)
{
    shadowCoord.xy /= max(0.00001, shadowCoord.w);
    return SAMPLE_TEXTURE2D_X(_ScreenSpaceShadowmapTexture, sampler_ScreenSpaceShadowmapTexture, shadowCoord.xy).x;
}

real SampleShadowmap(float4 shadowCoord, half4 shadowParams, bool isPerspectiveProjection, bool additional)
{
    if (isPerspectiveProjection)
        shadowCoord.xyz /= shadowCoord.w;
    real attenuation;
    real shadowStrength = shadowParams.x;
#if defined(RIPE_STANDIN_SOFT_SHADOWS)
    float2 o = _MainLightShadowOffset0.xy;
    real4 taps;
    if (additional)
    {
        taps.x = SAMPLE_TEXTURE2D_SHADOW(_AdditionalLightsShadowmapTexture, sampler_LinearClampCompare, shadowCoord.xyz + float3(o, 0));
        taps.y = SAMPLE_TEXTURE2D_SHADOW(_AdditionalLightsShadowmapTexture, sampler_LinearClampCompare, shadowCoord.xyz - float3(o, 0));
        taps.z = SAMPLE_TEXTURE2D_SHADOW(_AdditionalLightsShadowmapTexture, sampler_LinearClampCompare, shadowCoord.xyz + float3(o.x, -o.y, 0));
        taps.w = SAMPLE_TEXTURE2D_SHADOW(_AdditionalLightsShadowmapTexture, sampler_LinearClampCompare, shadowCoord.xyz + float3(-o.x, o.y, 0));
    }
    else
    {
        taps.x = SAMPLE_TEXTURE2D_SHADOW(_MainLightShadowmapTexture, sampler_LinearClampCompare, shadowCoord.xyz + float3(o, 0));
        taps.y = SAMPLE_TEXTURE2D_SHADOW(_MainLightShadowmapTexture, sampler_LinearClampCompare, shadowCoord.xyz - float3(o, 0));
        taps.z = SAMPLE_TEXTURE2D_SHADOW(_MainLightShadowmapTexture, sampler_LinearClampCompare, shadowCoord.xyz + float3(o.x, -o.y, 0));
        taps.w = SAMPLE_TEXTURE2D_SHADOW(_MainLightShadowmapTexture, sampler_LinearClampCompare, shadowCoord.xyz + float3(-o.x, o.y, 0));
    }
    attenuation = dot(taps, real(0.25));
#else
    if (additional)
        attenuation = SAMPLE_TEXTURE2D_SHADOW(_AdditionalLightsShadowmapTexture, sampler_LinearClampCompare, shadowCoord.xyz);
    else
        attenuation = SAMPLE_TEXTURE2D_SHADOW(_MainLightShadowmapTexture, sampler_LinearClampCompare, shadowCoord.xyz);
#endif
    attenuation = lerp(1.0, attenuation, shadowStrength);
    return (shadowCoord.z <= 0.0 || shadowCoord.z >= 1.0) ? 1.0 : attenuation;
}

half MainLightRealtimeShadow(float4 shadowCoord)
{
#if !defined(MAIN_LIGHT_CALCULATE_SHADOWS)
    return half(1.0);
#elif defined(_MAIN_LIGHT_SHADOWS_SCREEN) && !defined(_SURFACE_TYPE_TRANSPARENT)
    return SampleScreenSpaceShadowmap(shadowCoord);
#else
    return SampleShadowmap(shadowCoord, _MainLightShadowParams, false, false);
#endif
}

half MainLightShadow(float4 shadowCoord, float3 positionWS, half4 shadowMask, half4 occlusionProbeChannels)
{
    half realtimeShadow = MainLightRealtimeShadow(shadowCoord);
    return realtimeShadow;
}

half AdditionalLightRealtimeShadow(int lightIndex, float3 positionWS, half3 lightDirection)
{
#if defined(ADDITIONAL_LIGHT_CALCULATE_SHADOWS)
    half4 shadowParams = _AdditionalShadowParams[lightIndex];
    int shadowSliceIndex = int(shadowParams.w);
    if (shadowSliceIndex < 0)
        return 1.0;
    float4 shadowCoord = mul(_AdditionalLightsWorldToShadow[shadowSliceIndex], float4(positionWS, 1.0));
    return SampleShadowmap(shadowCoord, shadowParams, true, true);
#else
    return half(1.0);
#endif
}

half AdditionalLightShadow(int lightIndex, float3 positionWS, half3 lightDirection, half4 shadowMask, half4 occlusionProbeChannels)
{
    return AdditionalLightRealtimeShadow(lightIndex, positionWS, lightDirection);
}

float3 ApplyShadowBias(float3 positionWS, float3 normalWS, float3 lightDirection)
{
    float invNdotL = 1.0 - saturate(dot(lightDirection, normalWS));
    float scale = invNdotL * _ShadowBias.y;
    positionWS = lightDirection * _ShadowBias.xxx + positionWS;
    positionWS = normalWS * scale.xxx + positionWS;
    return positionWS;
}

#endif
