// Ripe produce, built-in render pipeline passes (Unity 2021.3 to 6), one file for every pass; the
// pass in RipeProduce.shader / RipeProduceBaked.shader says which with RIPE_PASS_FORWARDBASE,
// RIPE_PASS_FORWARDADD, RIPE_PASS_SHADOWCASTER or RIPE_PASS_UNLIT, and RIPE_BAKED for baked ageing.
//
// ForwardBase: the main directional light with its shadows, up to four per-vertex point lights
// (VERTEXLIGHT_ON, Shade4PointLights) and spherical harmonics; ForwardAdd: one more per-pixel light
// (point, spot, directional, cookies, shadows) added on top, as Unity's forward renderer draws one
// ForwardAdd per important light; fog in both. ShadowCaster: this shader's own (normal-offset bias),
// so it has the same stereo and instancing setup as the others. Lambert diffuse, as in the URP
// passes. Unlit: the fallback for render pipelines the package does not support (HDRP, custom SRPs):
// the item's colours unlit, using only UnityCG.cginc, which every Unity project has.
//
// Stereo: single-pass instanced and multiview through UnityInstancing.cginc's macros in every pass.

#ifndef RIPE_PRODUCE_BUILTIN_INCLUDED
#define RIPE_PRODUCE_BUILTIN_INCLUDED

#include "UnityCG.cginc"
#if defined(RIPE_PASS_FORWARDBASE) || defined(RIPE_PASS_FORWARDADD)
    #define RIPE_PASS_FORWARD 1
    #include "Lighting.cginc"
    #include "AutoLight.cginc"
#endif

#define RIPE_TEX2D(name) sampler2D name
#define RIPE_SAMPLE(name, uv) tex2D(name, uv)
#define RIPE_SAMPLE_POINT(name, uv) tex2Dlod(name, float4(uv, 0, 0))
#define RIPE_SRGB_TO_LINEAR(c) GammaToLinearSpace(c)
#include "RipeAgeing.hlsl"

// Field names follow Unity's macros: AutoLight's TRANSFER_SHADOW reads v.vertex and a.pos, the
// shadow caster macros read v.vertex and v.normal.
struct RipeAppdata
{
    float4 vertex : POSITION;
    float3 normal : NORMAL;
    float4 texcoord : TEXCOORD0;
    UNITY_VERTEX_INPUT_INSTANCE_ID
};

#if defined(RIPE_PASS_SHADOWCASTER)

struct RipeV2f
{
    V2F_SHADOW_CASTER;
    UNITY_VERTEX_INPUT_INSTANCE_ID
    UNITY_VERTEX_OUTPUT_STEREO
};

RipeV2f RipeVertex(RipeAppdata v)
{
    RipeV2f o;
    UNITY_SETUP_INSTANCE_ID(v);
    UNITY_INITIALIZE_OUTPUT(RipeV2f, o);
    UNITY_TRANSFER_INSTANCE_ID(v, o);
    UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(o);
    TRANSFER_SHADOW_CASTER_NORMALOFFSET(o)
    return o;
}

float4 RipeFragment(RipeV2f i) : SV_Target
{
    UNITY_SETUP_INSTANCE_ID(i);
    UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX(i);
    SHADOW_CASTER_FRAGMENT(i)
}

#else

struct RipeV2f
{
    UNITY_POSITION(pos);
    float2 uv : TEXCOORD0;
    float3 normalWS : TEXCOORD1;
    float3 positionWS : TEXCOORD2;
#if defined(RIPE_PASS_FORWARD)
    UNITY_LIGHTING_COORDS(3, 4)
    UNITY_FOG_COORDS(5)
    #if defined(RIPE_PASS_FORWARDBASE)
    half3 vertexLight : TEXCOORD6;
    #endif
#endif
    UNITY_VERTEX_INPUT_INSTANCE_ID
    UNITY_VERTEX_OUTPUT_STEREO
};

RipeV2f RipeVertex(RipeAppdata v)
{
    RipeV2f o;
    UNITY_SETUP_INSTANCE_ID(v);
    UNITY_INITIALIZE_OUTPUT(RipeV2f, o);
    UNITY_TRANSFER_INSTANCE_ID(v, o);
    UNITY_INITIALIZE_VERTEX_OUTPUT_STEREO(o);
    o.pos = UnityObjectToClipPos(v.vertex);
    o.uv = v.texcoord.xy;
    o.normalWS = UnityObjectToWorldNormal(v.normal);
    o.positionWS = mul(unity_ObjectToWorld, v.vertex).xyz;
#if defined(RIPE_PASS_FORWARD)
    UNITY_TRANSFER_LIGHTING(o, v.texcoord.xy); // the coordinate is only read with lightmaps (none here)
    UNITY_TRANSFER_FOG(o, o.pos);
    #if defined(RIPE_PASS_FORWARDBASE)
    o.vertexLight = half3(0.0, 0.0, 0.0);
        #if defined(VERTEXLIGHT_ON)
    o.vertexLight = Shade4PointLights(unity_4LightPosX0, unity_4LightPosY0, unity_4LightPosZ0,
        unity_LightColor[0].rgb, unity_LightColor[1].rgb, unity_LightColor[2].rgb, unity_LightColor[3].rgb,
        unity_4LightAtten0, o.positionWS, o.normalWS);
        #endif
    #endif
#endif
    return o;
}

fixed4 RipeFragment(RipeV2f i) : SV_Target
{
    UNITY_SETUP_INSTANCE_ID(i);
    UNITY_SETUP_STEREO_EYE_INDEX_POST_VERTEX(i);
    RipeSurface surface = RipeSurfaceAt(i.uv, i.normalWS, i.positionWS);
#if defined(RIPE_PASS_FORWARD)
    UNITY_LIGHT_ATTENUATION(attenuation, i, i.positionWS);
    #if defined(USING_DIRECTIONAL_LIGHT)
    float3 lightDirection = _WorldSpaceLightPos0.xyz;
    #else
    float3 lightDirection = normalize(UnityWorldSpaceLightDir(i.positionWS));
    #endif
    float3 light = _LightColor0.rgb * (saturate(dot(surface.normalWS, lightDirection)) * attenuation);
    float3 viewDirection = normalize(_WorldSpaceCameraPos.xyz - i.positionWS);
    float3 highlight = _LightColor0.rgb * (RipeSpecular(surface.normalWS, viewDirection, lightDirection, surface.smoothness) * attenuation);
    #if defined(RIPE_PASS_FORWARDBASE)
    light += ShadeSH9(float4(surface.normalWS, 1.0)) + i.vertexLight;
    #endif
    fixed4 color = fixed4(surface.albedo * light + highlight, 1.0);
    #if defined(RIPE_PASS_FORWARDADD)
    UNITY_APPLY_FOG_COLOR(i.fogCoord, color, fixed4(0, 0, 0, 0)); // added light fogs towards black
    #else
    UNITY_APPLY_FOG(i.fogCoord, color);
    #endif
    return color;
#else
    return fixed4(surface.albedo, 1.0);
#endif
}

#endif

#endif
