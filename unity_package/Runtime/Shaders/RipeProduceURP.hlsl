// Ripe produce, Universal Render Pipeline passes (URP 12 / Unity 2021.3 to URP 17 / Unity 6), one
// file for every pass; the pass in RipeProduceURP.shader / RipeProduceBakedURP.shader says which with
// RIPE_PASS_FORWARD, RIPE_PASS_SHADOWCASTER, RIPE_PASS_DEPTHONLY or RIPE_PASS_DEPTHNORMALS, and
// RIPE_BAKED for baked ageing.
//
// Forward (LightMode UniversalForwardOnly: drawn by the Forward and Forward+ paths and, after the
// G-buffer, by the Deferred path, so one lighting model everywhere): Lambert diffuse from the main
// light (realtime, cascaded or screen-space shadows), additional lights per pixel (the per-object
// list, or Forward+'s clustered loop: LIGHT_LOOP_BEGIN with USE_FORWARD_PLUS in URP 14 to 17.0,
// USE_CLUSTER_LIGHT_LOOP from 17.1) or per vertex (VertexLighting), spherical harmonics, screen-space
// ambient occlusion and fog. Shadow caster, depth and depth-normals passes are this shader's own,
// so UnityPerMaterial is the same in every pass (SRP Batcher). Stereo: single-pass instanced and
// multiview through UnityInstancing's macros in every pass (instance id in, eye index out, eye
// index set up again in the fragment before screen-space textures are read).

#ifndef RIPE_PRODUCE_URP_INCLUDED
#define RIPE_PRODUCE_URP_INCLUDED

#include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"
#if defined(RIPE_PASS_FORWARD)
    #include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Lighting.hlsl"
#elif defined(RIPE_PASS_SHADOWCASTER)
    #include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Shadows.hlsl"
#endif

#define RIPE_TEX2D(name) TEXTURE2D(name); SAMPLER(sampler##name)
#define RIPE_SAMPLE(name, uv) SAMPLE_TEXTURE2D(name, sampler##name, uv)
#define RIPE_SAMPLE_POINT(name, uv) SAMPLE_TEXTURE2D_LOD(name, sampler##name, uv, 0)
#define RIPE_SRGB_TO_LINEAR(c) SRGBToLinear(c)
#include "RipeAgeing.hlsl"

// Forward+ / clustered light loop: USE_FORWARD_PLUS (URP 14 to 17.0, keyword _FORWARD_PLUS) was
// renamed USE_CLUSTER_LIGHT_LOOP in URP 17.1 (keyword _CLUSTER_LIGHT_LOOP); URP 12 has neither and
// no LIGHT_LOOP_BEGIN.
#if defined(USE_CLUSTER_LIGHT_LOOP)
    #define RIPE_CLUSTERED_LIGHTS USE_CLUSTER_LIGHT_LOOP
#elif defined(USE_FORWARD_PLUS)
    #define RIPE_CLUSTERED_LIGHTS USE_FORWARD_PLUS
#else
    #define RIPE_CLUSTERED_LIGHTS 0
#endif
#if !defined(LIGHT_LOOP_BEGIN)
    #define LIGHT_LOOP_BEGIN(lightCount) for (uint lightIndex = 0u; lightIndex < (uint)(lightCount); ++lightIndex) {
    #define LIGHT_LOOP_END }
#endif

// Screen-space main-light shadows are looked up at the fragment's screen position, which the vertex
// stage passes on (GetShadowCoord); cascades are chosen per fragment.
#if defined(RIPE_PASS_FORWARD) && defined(_MAIN_LIGHT_SHADOWS_SCREEN)
    #define RIPE_SHADOW_COORD_INTERPOLATOR 1
#endif

struct RipeAttributes
{
    float4 positionOS : POSITION;
    float3 normalOS : NORMAL;
    float2 uv : TEXCOORD0;
    UNITY_VERTEX_INPUT_INSTANCE_ID
};

struct RipeVaryings
{
    float4 positionCS : SV_POSITION;
    float2 uv : TEXCOORD0;
    float3 normalWS : TEXCOORD1;
    float3 positionWS : TEXCOORD2;
#if defined(RIPE_PASS_FORWARD)
    half4 fogAndVertexLight : TEXCOORD3; // x: fog factor, yzw: per-vertex additional lights
    #if defined(RIPE_SHADOW_COORD_INTERPOLATOR)
    float4 shadowCoord : TEXCOORD4;
    #endif
#endif
    UNITY_VERTEX_INPUT_INSTANCE_ID
    UNITY_VERTEX_OUTPUT_STEREO
};

#if defined(RIPE_PASS_SHADOWCASTER)
// Set by URP's shadow caster pass for the light being rendered (as in Lit's ShadowCasterPass.hlsl).
float3 _LightDirection;
float3 _LightPosition;

float4 RipeShadowPositionCS(float3 positionWS, float3 normalWS)
{
    #if defined(_CASTING_PUNCTUAL_LIGHT_SHADOW)
    float3 lightDirectionWS = normalize(_LightPosition - positionWS);
    #else
    float3 lightDirectionWS = _LightDirection;
    #endif
    float4 positionCS = TransformWorldToHClip(ApplyShadowBias(positionWS, normalWS, lightDirectionWS));
    #if UNITY_REVERSED_Z
    positionCS.z = min(positionCS.z, UNITY_NEAR_CLIP_VALUE);
    #else
    positionCS.z = max(positionCS.z, UNITY_NEAR_CLIP_VALUE);
    #endif
    return positionCS;
}
#endif

RipeVaryings RipeVertex(RipeAttributes input)
{
    RipeVaryings output = (RipeVaryings)0;
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_TRANSFER_INSTANCE_ID(input, output);
    UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(output);

    VertexPositionInputs position = GetVertexPositionInputs(input.positionOS.xyz);
    VertexNormalInputs normal = GetVertexNormalInputs(input.normalOS);
    output.positionWS = position.positionWS;
    output.normalWS = normal.normalWS;
    output.uv = input.uv;
#if defined(RIPE_PASS_SHADOWCASTER)
    output.positionCS = RipeShadowPositionCS(position.positionWS, normal.normalWS);
#else
    output.positionCS = position.positionCS;
#endif
#if defined(RIPE_PASS_FORWARD)
    half3 vertexLight = half3(0.0, 0.0, 0.0);
    #if defined(_ADDITIONAL_LIGHTS_VERTEX)
    vertexLight = VertexLighting(position.positionWS, normal.normalWS);
    #endif
    output.fogAndVertexLight = half4(ComputeFogFactor(position.positionCS.z), vertexLight);
    #if defined(RIPE_SHADOW_COORD_INTERPOLATOR)
    output.shadowCoord = GetShadowCoord(position);
    #endif
#endif
    return output;
}

#if defined(RIPE_PASS_FORWARD)
half3 RipeLambert(Light light, float3 normalWS)
{
    return light.color * (light.distanceAttenuation * light.shadowAttenuation * saturate(dot(normalWS, light.direction)));
}

// The light's highlight on the surface (RipeSpecular in RipeAgeing.hlsl), seen along viewWS.
half3 RipeHighlight(Light light, RipeSurface surface, float3 viewWS)
{
    return light.color * (light.distanceAttenuation * light.shadowAttenuation * RipeSpecular(surface.normalWS, viewWS, light.direction, surface.smoothness));
}

half4 RipeForwardFragment(RipeVaryings input) : SV_Target
{
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX(input);

    RipeSurface surface = RipeSurfaceAt(input.uv, input.normalWS, input.positionWS);

    // Named inputData: URP's LIGHT_LOOP_BEGIN reads inputData.normalizedScreenSpaceUV and
    // inputData.positionWS in Forward+.
    InputData inputData = (InputData)0;
    inputData.positionWS = input.positionWS;
    inputData.normalWS = surface.normalWS;
    inputData.viewDirectionWS = GetWorldSpaceNormalizeViewDir(input.positionWS);
    inputData.normalizedScreenSpaceUV = GetNormalizedScreenSpaceUV(input.positionCS);
    inputData.fogCoord = input.fogAndVertexLight.x;
#if defined(RIPE_SHADOW_COORD_INTERPOLATOR)
    inputData.shadowCoord = input.shadowCoord;
#else
    inputData.shadowCoord = TransformWorldToShadowCoord(input.positionWS);
#endif
    half4 shadowMask = half4(1.0, 1.0, 1.0, 1.0);

    half directOcclusion = 1.0;
    half indirectOcclusion = 1.0;
#if defined(_SCREEN_SPACE_OCCLUSION)
    AmbientOcclusionFactor ao = GetScreenSpaceAmbientOcclusion(inputData.normalizedScreenSpaceUV);
    directOcclusion = ao.directAmbientOcclusion;
    indirectOcclusion = ao.indirectAmbientOcclusion;
#endif

    Light mainLight = GetMainLight(inputData.shadowCoord, inputData.positionWS, shadowMask);
    half3 lighting = RipeLambert(mainLight, surface.normalWS) * directOcclusion;
    half3 highlights = RipeHighlight(mainLight, surface, inputData.viewDirectionWS) * directOcclusion;

#if defined(_ADDITIONAL_LIGHTS)
    uint lightsCount = GetAdditionalLightsCount();
    #if RIPE_CLUSTERED_LIGHTS
    // Forward+: directional additional lights come first, outside the clusters.
    for (uint lightIndex = 0u; lightIndex < min(URP_FP_DIRECTIONAL_LIGHTS_COUNT, MAX_VISIBLE_LIGHTS); lightIndex++)
    {
        Light light = GetAdditionalLight(lightIndex, inputData.positionWS, shadowMask);
        lighting += RipeLambert(light, surface.normalWS) * directOcclusion;
        highlights += RipeHighlight(light, surface, inputData.viewDirectionWS) * directOcclusion;
    }
    #endif
    LIGHT_LOOP_BEGIN(lightsCount)
        Light light = GetAdditionalLight(lightIndex, inputData.positionWS, shadowMask);
        lighting += RipeLambert(light, surface.normalWS) * directOcclusion;
        highlights += RipeHighlight(light, surface, inputData.viewDirectionWS) * directOcclusion;
    LIGHT_LOOP_END
#endif
#if defined(_ADDITIONAL_LIGHTS_VERTEX)
    lighting += input.fogAndVertexLight.yzw;
#endif
    lighting += SampleSH(surface.normalWS) * indirectOcclusion;

    half3 color = MixFog(half3(surface.albedo * lighting + highlights), inputData.fogCoord);
    return half4(color, 1.0);
}
#endif

#if defined(RIPE_PASS_SHADOWCASTER) || defined(RIPE_PASS_DEPTHONLY)
half4 RipeDepthFragment(RipeVaryings input) : SV_Target
{
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX(input);
    return half4(input.positionCS.z, 0.0, 0.0, 0.0);
}
#endif

#if defined(RIPE_PASS_DEPTHNORMALS)
// The camera normals texture (SSAO, decals, Deferred's forward-only objects): the bumped normal,
// octahedron-packed when the G-buffer uses accurate normals, as in URP's Lit DepthNormals pass.
half4 RipeDepthNormalsFragment(RipeVaryings input) : SV_Target
{
    UNITY_SETUP_INSTANCE_ID(input);
    UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX(input);
    RipeSurface surface = RipeSurfaceAt(input.uv, input.normalWS, input.positionWS);
    #if defined(_GBUFFER_NORMALS_OCT)
    float2 octNormalWS = PackNormalOctQuadEncode(surface.normalWS);
    float2 remappedOctNormalWS = saturate(octNormalWS * 0.5 + 0.5);
    return half4(PackFloat2To888(remappedOctNormalWS), 0.0);
    #else
    return half4(NormalizeNormalPerPixel(surface.normalWS), 0.0);
    #endif
}
#endif


#endif
