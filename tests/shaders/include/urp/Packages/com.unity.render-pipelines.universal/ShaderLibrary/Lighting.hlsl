// Test stand-in for com.unity.render-pipelines.universal ShaderLibrary/Lighting.hlsl with the
// files it includes that the Ripe shaders reach: RealtimeLights.hlsl (Light, GetMainLight,
// GetAdditionalLight, GetAdditionalLightsCount, the light loop), Clustering.hlsl (Forward+ /
// clustered iterator), AmbientOcclusion.hlsl (screen-space occlusion), GlobalIllumination.hlsl
// (SampleSH) and the vertex-lighting helper; URP 12.1, 14.0, 17.0, 17.1+.
//   LIGHT_LOOP_BEGIN / LIGHT_LOOP_END: absent in URP 12; from 14 a plain loop over lightCount,
//   or, with USE_FORWARD_PLUS (14 to 17.0) / USE_CLUSTER_LIGHT_LOOP (17.1+), a cluster walk that
//   reads `inputData.normalizedScreenSpaceUV` and `inputData.positionWS` from the caller's scope,
//   so a caller without an InputData named inputData fails to compile here as in Unity.
//   URP_FP_DIRECTIONAL_LIGHTS_COUNT: from 14.
#ifndef UNIVERSAL_LIGHTING_INCLUDED
#define UNIVERSAL_LIGHTING_INCLUDED

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"
#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Shadows.hlsl"

#if VERSION_GREATER_EQUAL(17, 1)
    #define RIPE_STANDIN_CLUSTERED USE_CLUSTER_LIGHT_LOOP
#elif VERSION_GREATER_EQUAL(14, 0)
    #define RIPE_STANDIN_CLUSTERED USE_FORWARD_PLUS
#else
    #define RIPE_STANDIN_CLUSTERED 0
#endif

// Light.hlsl / RealtimeLights.hlsl
struct Light
{
    half3 direction;
    half3 color;
#if VERSION_GREATER_EQUAL(14, 0)
    float distanceAttenuation;
#else
    half distanceAttenuation;
#endif
    half shadowAttenuation;
#if VERSION_GREATER_EQUAL(14, 0)
    uint layerMask;
#endif
};

// GetViewForwardDir is core SpaceTransforms; used by the cluster walk.
float3 GetViewForwardDir() { return -UNITY_MATRIX_V[2].xyz; }

#if VERSION_GREATER_EQUAL(14, 0)
// Clustering.hlsl
float4 _FPParams0;
float4 _FPParams1;
CBUFFER_START(urp_ZBinBuffer)
    float4 urp_ZBins[1024];
CBUFFER_END
CBUFFER_START(urp_TileBuffer)
    float4 urp_Tiles[4096];
CBUFFER_END
#define URP_FP_ZBIN_SCALE (_FPParams0.x)
#define URP_FP_ZBIN_OFFSET (_FPParams0.y)
#define URP_FP_PROBES_BEGIN ((uint)_FPParams0.z)
#define URP_FP_DIRECTIONAL_LIGHTS_COUNT ((uint)_FPParams0.w)
#define URP_FP_WORDS_PER_TILE ((uint)_FPParams1.z)

struct ClusterIterator
{
    uint tileOffset;
    uint zBinOffset;
    uint tileMask;
    uint entityIndexNextMax;
};

uint RipeStandInWord(float4 data[1024], uint index) { return asuint(data[index >> 2][index & 3]); }

ClusterIterator ClusterInit(float2 normalizedScreenSpaceUV, float3 positionWS, int headerIndex)
{
    ClusterIterator state = (ClusterIterator)0;
    uint2 tileId = uint2(normalizedScreenSpaceUV * _FPParams1.xy);
    state.tileOffset = (tileId.y * (uint)_FPParams1.x + tileId.x) * URP_FP_WORDS_PER_TILE;
    float viewZ = dot(GetViewForwardDir(), positionWS - GetCameraPositionWS());
    uint zBinBaseIndex = (uint)(log2(max(viewZ, 0.0001)) * URP_FP_ZBIN_SCALE + URP_FP_ZBIN_OFFSET) * (2 + URP_FP_WORDS_PER_TILE);
    state.zBinOffset = zBinBaseIndex + 2;
    uint header = RipeStandInWord(urp_ZBins, zBinBaseIndex + (uint)headerIndex);
    state.entityIndexNextMax = header;
    state.tileMask = asuint(urp_Tiles[state.tileOffset >> 2][state.tileOffset & 3]);
    return state;
}

bool ClusterNext(inout ClusterIterator it, out uint entityIndex)
{
    bool hasNext = it.tileMask != 0;
    uint bitIndex = firstbitlow(it.tileMask);
    it.tileMask ^= (1u << bitIndex);
    entityIndex = bitIndex + (it.entityIndexNextMax & 0xFFFF);
    return hasNext;
}
#endif

#if VERSION_GREATER_EQUAL(14, 0)
    #if RIPE_STANDIN_CLUSTERED
        #define LIGHT_LOOP_BEGIN(lightCount) { \
        uint lightIndex; \
        ClusterIterator _urp_internal_clusterIterator = ClusterInit(inputData.normalizedScreenSpaceUV, inputData.positionWS, 0); \
        [loop] while (ClusterNext(_urp_internal_clusterIterator, lightIndex)) { \
            lightIndex += URP_FP_DIRECTIONAL_LIGHTS_COUNT;
        #define LIGHT_LOOP_END } }
    #else
        #define LIGHT_LOOP_BEGIN(lightCount) \
        for (uint lightIndex = 0u; lightIndex < lightCount; ++lightIndex) {
        #define LIGHT_LOOP_END }
    #endif
#endif

float DistanceAttenuation(float distanceSqr, half2 distanceAttenuation)
{
    float lightAtten = rcp(distanceSqr);
    half factor = half(distanceSqr * distanceAttenuation.x);
    half smoothFactor = saturate(half(1.0) - factor * factor);
    smoothFactor = smoothFactor * smoothFactor;
    return lightAtten * smoothFactor;
}

half AngleAttenuation(half3 spotDirection, half3 lightDirection, half2 spotAttenuation)
{
    half SdotL = dot(spotDirection, lightDirection);
    half atten = saturate(SdotL * spotAttenuation.x + spotAttenuation.y);
    return atten * atten;
}

Light GetMainLight()
{
    Light light = (Light)0;
    light.direction = half3(_MainLightPosition.xyz);
    light.distanceAttenuation = unity_LightData.z;
    light.shadowAttenuation = 1.0;
    light.color = _MainLightColor.rgb;
#if VERSION_GREATER_EQUAL(14, 0)
    light.layerMask = _MainLightLayerMask;
#endif
    return light;
}

Light GetMainLight(float4 shadowCoord)
{
    Light light = GetMainLight();
    light.shadowAttenuation = MainLightRealtimeShadow(shadowCoord);
    return light;
}

Light GetMainLight(float4 shadowCoord, float3 positionWS, half4 shadowMask)
{
    Light light = GetMainLight();
    light.shadowAttenuation = MainLightShadow(shadowCoord, positionWS, shadowMask, half4(0, 0, 0, 0));
    return light;
}

Light GetAdditionalPerObjectLight(int perObjectLightIndex, float3 positionWS)
{
    float4 lightPositionWS = _AdditionalLightsPosition[perObjectLightIndex];
    half3 color = _AdditionalLightsColor[perObjectLightIndex].rgb;
    half4 distanceAndSpotAttenuation = _AdditionalLightsAttenuation[perObjectLightIndex];
    half4 spotDirection = _AdditionalLightsSpotDir[perObjectLightIndex];
    float3 lightVector = lightPositionWS.xyz - positionWS * lightPositionWS.w;
    float distanceSqr = max(dot(lightVector, lightVector), HALF_MIN);
    half3 lightDirection = half3(lightVector * rsqrt(distanceSqr));
    float attenuation = DistanceAttenuation(distanceSqr, distanceAndSpotAttenuation.xy) * AngleAttenuation(spotDirection.xyz, lightDirection, distanceAndSpotAttenuation.zw);
    Light light = (Light)0;
    light.direction = lightDirection;
    light.distanceAttenuation = attenuation;
    light.shadowAttenuation = 1.0;
    light.color = color;
    return light;
}

int GetPerObjectLightIndex(uint index)
{
    float4 tmp = unity_LightIndices[index / 4];
    return int(tmp[index % 4]);
}

Light GetAdditionalLight(uint i, float3 positionWS)
{
#if RIPE_STANDIN_CLUSTERED
    int lightIndex = i;
#else
    int lightIndex = GetPerObjectLightIndex(i);
#endif
    return GetAdditionalPerObjectLight(lightIndex, positionWS);
}

Light GetAdditionalLight(uint i, float3 positionWS, half4 shadowMask)
{
#if RIPE_STANDIN_CLUSTERED
    int lightIndex = i;
#else
    int lightIndex = GetPerObjectLightIndex(i);
#endif
    Light light = GetAdditionalPerObjectLight(lightIndex, positionWS);
    half4 occlusionProbeChannels = _AdditionalLightsOcclusionProbes[lightIndex];
    light.shadowAttenuation = AdditionalLightShadow(lightIndex, positionWS, light.direction, shadowMask, occlusionProbeChannels);
    return light;
}

int GetAdditionalLightsCount()
{
#if RIPE_STANDIN_CLUSTERED
    return 0;
#else
    return int(min(_AdditionalLightsCount.x, unity_LightData.y));
#endif
}

// AmbientOcclusion.hlsl (in Lighting.hlsl in URP 12)
TEXTURE2D_X(_ScreenSpaceOcclusionTexture);
SAMPLER(sampler_ScreenSpaceOcclusionTexture);
half4 _AmbientOcclusionParam;

struct AmbientOcclusionFactor
{
    half indirectAmbientOcclusion;
    half directAmbientOcclusion;
};

half SampleAmbientOcclusion(float2 normalizedScreenSpaceUV)
{
    float2 uv = normalizedScreenSpaceUV;
    return half(SAMPLE_TEXTURE2D_X(_ScreenSpaceOcclusionTexture, sampler_ScreenSpaceOcclusionTexture, uv).x);
}

AmbientOcclusionFactor GetScreenSpaceAmbientOcclusion(float2 normalizedScreenSpaceUV)
{
    AmbientOcclusionFactor aoFactor;
#if defined(_SCREEN_SPACE_OCCLUSION)
    float ssao = saturate(SampleAmbientOcclusion(normalizedScreenSpaceUV) + (1.0 - _AmbientOcclusionParam.x));
    aoFactor.indirectAmbientOcclusion = ssao;
    aoFactor.directAmbientOcclusion = lerp(half(1.0), ssao, _AmbientOcclusionParam.w);
#else
    aoFactor.directAmbientOcclusion = 1;
    aoFactor.indirectAmbientOcclusion = 1;
#endif
    return aoFactor;
}

// GlobalIllumination.hlsl / core EntityLighting.hlsl
half3 SampleSH(half3 normalWS)
{
    real4 n = real4(normalWS, 1.0);
    real3 x1, x2, x3;
    x1.r = dot(unity_SHAr, n);
    x1.g = dot(unity_SHAg, n);
    x1.b = dot(unity_SHAb, n);
    real4 vB = n.xyzz * n.yzzx;
    x2.r = dot(unity_SHBr, vB);
    x2.g = dot(unity_SHBg, vB);
    x2.b = dot(unity_SHBb, vB);
    real vC = n.x * n.x - n.y * n.y;
    x3 = unity_SHC.rgb * vC;
    return max(half3(0, 0, 0), x1 + x2 + x3);
}

half3 LightingLambert(half3 lightColor, half3 lightDir, half3 normal)
{
    half NdotL = saturate(dot(normal, lightDir));
    return lightColor * NdotL;
}

half3 VertexLighting(float3 positionWS, half3 normalWS)
{
    half3 vertexLightColor = half3(0.0, 0.0, 0.0);
#ifdef _ADDITIONAL_LIGHTS_VERTEX
    uint lightsCount = GetAdditionalLightsCount();
    for (uint lightIndex = 0u; lightIndex < lightsCount; ++lightIndex)
    {
        Light light = GetAdditionalLight(lightIndex, positionWS);
        half3 lightColor = light.color * light.distanceAttenuation;
        vertexLightColor += LightingLambert(lightColor, light.direction, normalWS);
    }
#endif
    return vertexLightColor;
}

#endif
