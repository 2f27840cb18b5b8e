// Test stand-in for Unity's built-in CGIncludes/AutoLight.cginc with the parts of
// UnityShadowLibrary.cginc it reaches (2021.3.45f1 to 6000.3.22f1): light and shadow coordinates
// and attenuation for the forward passes, per light type (DIRECTIONAL, POINT, SPOT, POINT_COOKIE,
// DIRECTIONAL_COOKIE) and shadow kind (SHADOWS_SCREEN, SHADOWS_DEPTH, SHADOWS_CUBE, with
// SHADOWS_SHADOWMASK). Same macro names, the same fields and names they touch (`v.vertex`,
// `a.pos`, `a._ShadowCoord`, `a._LightCoord`) and the same locals UNITY_LIGHT_ATTENUATION declares
// (`lightCoord`, `shadow`), so a shader that collides with them here collides in Unity. The
// half-precision-register path (UNITY_HALF_PRECISION_FRAGMENT_SHADER_REGISTERS, which the test
// defines for GLES3) reads the interpolated coordinates, as the original does.
#ifndef AUTOLIGHT_INCLUDED
#define AUTOLIGHT_INCLUDED

#include "HLSLSupport.cginc"

#define unityShadowCoord float
#define unityShadowCoord2 float2
#define unityShadowCoord3 float3
#define unityShadowCoord4 float4
#define unityShadowCoord4x4 float4x4

#if !defined(POINT) && !defined(SPOT) && !defined(DIRECTIONAL) && !defined(POINT_COOKIE) && !defined(DIRECTIONAL_COOKIE)
    #define DIRECTIONAL 1
#endif

// UnityShadowLibrary.cginc (reduced): shadow map lookups and the baked-shadow fade.
#if defined(SHADOWS_DEPTH) || defined(SHADOWS_SCREEN)
UNITY_DECLARE_SHADOWMAP(_ShadowMapTextureDepth);
#endif
#if defined(SHADOWS_CUBE)
UNITY_DECLARE_TEXCUBE(_ShadowMapTextureCube);
#endif
half UnitySampleShadowmap(float4 shadowCoord)
{
#if defined(SHADOWS_DEPTH) || defined(SHADOWS_SCREEN)
    half shadow = UNITY_SAMPLE_SHADOW_PROJ(_ShadowMapTextureDepth, shadowCoord);
    return lerp(_LightShadowData.r, 1.0f, shadow);
#else
    return 1.0;
#endif
}
half UnitySampleShadowmap(float3 vec)
{
#if defined(SHADOWS_CUBE)
    float mydist = length(vec) * _LightPositionRange.w;
    return UNITY_SAMPLE_TEXCUBE(_ShadowMapTextureCube, vec).r < mydist ? _LightShadowData.r : 1.0;
#else
    return 1.0;
#endif
}

#if defined(SHADOWS_SCREEN)
    UNITY_DECLARE_SCREENSPACE_SHADOWMAP(_ShadowMapTexture);
    #define TRANSFER_SHADOW(a) a._ShadowCoord = ComputeScreenPos(a.pos);
    inline fixed unitySampleShadow(unityShadowCoord4 shadowCoord)
    {
        return UNITY_SAMPLE_SCREEN_SHADOW(_ShadowMapTexture, shadowCoord);
    }
    #define SHADOW_COORDS(idx1) unityShadowCoord4 _ShadowCoord : TEXCOORD##idx1;
    #define SHADOW_ATTENUATION(a) unitySampleShadow(a._ShadowCoord)
#endif

half UnityComputeForwardShadows(float2 lightmapUV, float3 worldPos, float4 screenPos)
{
    float zDist = dot(_WorldSpaceCameraPos - worldPos, unity_MatrixV[2].xyz);
    half fade = saturate(zDist * _LightShadowData.z + _LightShadowData.w);
    half realtime = 1.0f;
#if defined(SHADOWS_SCREEN)
    realtime = unitySampleShadow(screenPos);
#endif
#if defined(SHADOWS_DEPTH) && defined(SPOT)
    #if !defined(UNITY_HALF_PRECISION_FRAGMENT_SHADER_REGISTERS)
    unityShadowCoord4 spotShadowCoord = mul(unity_WorldToShadow[0], unityShadowCoord4(worldPos, 1));
    #else
    unityShadowCoord4 spotShadowCoord = screenPos;
    #endif
    realtime = UnitySampleShadowmap(spotShadowCoord);
#endif
#if defined(SHADOWS_CUBE)
    realtime = UnitySampleShadowmap(worldPos - _LightPositionRange.xyz);
#endif
    return min(saturate(realtime + fade), 1.0h);
}

#if defined(UNITY_HALF_PRECISION_FRAGMENT_SHADER_REGISTERS)
    #define UNITY_READ_SHADOW_COORDS(input) READ_SHADOW_COORDS(input)
#else
    #define UNITY_READ_SHADOW_COORDS(input) 0
#endif

#if defined(SHADOWS_DEPTH) && defined(SPOT)
    #define SHADOW_COORDS(idx1) unityShadowCoord4 _ShadowCoord : TEXCOORD##idx1;
    #define TRANSFER_SHADOW(a) a._ShadowCoord = mul(unity_WorldToShadow[0], mul(unity_ObjectToWorld, v.vertex));
    #define SHADOW_ATTENUATION(a) UnitySampleShadowmap(a._ShadowCoord)
#endif
#if defined(SHADOWS_CUBE)
    #define SHADOW_COORDS(idx1) unityShadowCoord3 _ShadowCoord : TEXCOORD##idx1;
    #define TRANSFER_SHADOW(a) a._ShadowCoord.xyz = mul(unity_ObjectToWorld, v.vertex).xyz - _LightPositionRange.xyz;
    #define SHADOW_ATTENUATION(a) UnitySampleShadowmap(a._ShadowCoord)
    #define READ_SHADOW_COORDS(a) unityShadowCoord4(a._ShadowCoord.xyz, 1.0)
#endif
#if !defined(SHADOWS_SCREEN) && !defined(SHADOWS_DEPTH) && !defined(SHADOWS_CUBE)
    #define SHADOW_COORDS(idx1)
    #define TRANSFER_SHADOW(a)
    #define SHADOW_ATTENUATION(a) 1.0
    #define READ_SHADOW_COORDS(a) 0
#else
    #ifndef READ_SHADOW_COORDS
        #define READ_SHADOW_COORDS(a) a._ShadowCoord
    #endif
#endif

#if defined(SHADOWS_SCREEN) && !defined(LIGHTMAP_ON)
    #if defined(SHADOWS_SHADOWMASK)
        float4 unity_LightmapST;
        #define UNITY_SHADOW_COORDS(idx1) unityShadowCoord4 _ShadowCoord : TEXCOORD##idx1;
        #define UNITY_TRANSFER_SHADOW(a, coord) {a._ShadowCoord.xy = coord * unity_LightmapST.xy + unity_LightmapST.zw; a._ShadowCoord.zw = ComputeScreenPos(a.pos).xy;}
        #define UNITY_SHADOW_ATTENUATION(a, worldPos) UnityComputeForwardShadows(a._ShadowCoord.xy, worldPos, float4(a._ShadowCoord.zw, 0.0, a.pos.w));
    #else
        #define UNITY_SHADOW_COORDS(idx1) SHADOW_COORDS(idx1)
        #define UNITY_TRANSFER_SHADOW(a, coord) TRANSFER_SHADOW(a)
        #define UNITY_SHADOW_ATTENUATION(a, worldPos) UnityComputeForwardShadows(0, worldPos, a._ShadowCoord)
    #endif
#else
    #define UNITY_SHADOW_COORDS(idx1) unityShadowCoord4 _ShadowCoord : TEXCOORD##idx1;
    #if defined(SHADOWS_SHADOWMASK)
        float4 unity_LightmapST;
        #define UNITY_TRANSFER_SHADOW(a, coord) a._ShadowCoord.xy = coord.xy * unity_LightmapST.xy + unity_LightmapST.zw;
        #if defined(SHADOWS_DEPTH) || defined(SHADOWS_SCREEN) || defined(SHADOWS_CUBE)
            #define UNITY_SHADOW_ATTENUATION(a, worldPos) UnityComputeForwardShadows(a._ShadowCoord.xy, worldPos, UNITY_READ_SHADOW_COORDS(a))
        #else
            #define UNITY_SHADOW_ATTENUATION(a, worldPos) UnityComputeForwardShadows(a._ShadowCoord.xy, 0, 0)
        #endif
    #else
        #if !defined(UNITY_HALF_PRECISION_FRAGMENT_SHADER_REGISTERS)
            #define UNITY_TRANSFER_SHADOW(a, coord)
        #else
            #define UNITY_TRANSFER_SHADOW(a, coord) TRANSFER_SHADOW(a)
        #endif
        #if defined(SHADOWS_DEPTH) || defined(SHADOWS_SCREEN) || defined(SHADOWS_CUBE)
            #define UNITY_SHADOW_ATTENUATION(a, worldPos) UnityComputeForwardShadows(0, worldPos, UNITY_READ_SHADOW_COORDS(a))
        #else
            #define UNITY_SHADOW_ATTENUATION(a, worldPos) UnityComputeForwardShadows(0, 0, 0)
        #endif
    #endif
#endif

#if defined(UNITY_HALF_PRECISION_FRAGMENT_SHADER_REGISTERS)
    #define RIPE_STANDIN_LIGHT_COORD(input, expr) input._LightCoord
#else
    #define RIPE_STANDIN_LIGHT_COORD(input, expr) expr
#endif

#ifdef POINT
sampler2D _LightTexture0;
unityShadowCoord4x4 unity_WorldToLight;
    #define DECLARE_LIGHT_COORDS(idx) unityShadowCoord3 _LightCoord : TEXCOORD##idx;
    #define COMPUTE_LIGHT_COORDS(a) a._LightCoord = mul(unity_WorldToLight, mul(unity_ObjectToWorld, v.vertex)).xyz;
    #define UNITY_LIGHT_ATTENUATION(destName, input, worldPos) \
        unityShadowCoord3 lightCoord = mul(unity_WorldToLight, unityShadowCoord4(worldPos, 1)).xyz; \
        fixed shadow = UNITY_SHADOW_ATTENUATION(input, worldPos); \
        fixed destName = tex2D(_LightTexture0, dot(lightCoord, lightCoord).rr).r * shadow;
#endif
#ifdef SPOT
sampler2D _LightTexture0;
unityShadowCoord4x4 unity_WorldToLight;
sampler2D _LightTextureB0;
inline fixed UnitySpotCookie(unityShadowCoord4 LightCoord) { return tex2D(_LightTexture0, LightCoord.xy / LightCoord.w + 0.5).w; }
inline fixed UnitySpotAttenuate(unityShadowCoord3 LightCoord) { return tex2D(_LightTextureB0, dot(LightCoord, LightCoord).xx).r; }
    #define DECLARE_LIGHT_COORDS(idx) unityShadowCoord4 _LightCoord : TEXCOORD##idx;
    #define COMPUTE_LIGHT_COORDS(a) a._LightCoord = mul(unity_WorldToLight, mul(unity_ObjectToWorld, v.vertex));
    #define UNITY_LIGHT_ATTENUATION(destName, input, worldPos) \
        unityShadowCoord4 lightCoord = RIPE_STANDIN_LIGHT_COORD(input, mul(unity_WorldToLight, unityShadowCoord4(worldPos, 1))); \
        fixed shadow = UNITY_SHADOW_ATTENUATION(input, worldPos); \
        fixed destName = (lightCoord.z > 0) * UnitySpotCookie(lightCoord) * UnitySpotAttenuate(lightCoord.xyz) * shadow;
#endif
#ifdef DIRECTIONAL
    #define DECLARE_LIGHT_COORDS(idx)
    #define COMPUTE_LIGHT_COORDS(a)
    #define UNITY_LIGHT_ATTENUATION(destName, input, worldPos) fixed destName = UNITY_SHADOW_ATTENUATION(input, worldPos);
#endif
#ifdef POINT_COOKIE
samplerCUBE _LightTexture0;
unityShadowCoord4x4 unity_WorldToLight;
sampler2D _LightTextureB0;
    #define DECLARE_LIGHT_COORDS(idx) unityShadowCoord3 _LightCoord : TEXCOORD##idx;
    #define COMPUTE_LIGHT_COORDS(a) a._LightCoord = mul(unity_WorldToLight, mul(unity_ObjectToWorld, v.vertex)).xyz;
    #define UNITY_LIGHT_ATTENUATION(destName, input, worldPos) \
        unityShadowCoord3 lightCoord = RIPE_STANDIN_LIGHT_COORD(input, mul(unity_WorldToLight, unityShadowCoord4(worldPos, 1)).xyz); \
        fixed shadow = UNITY_SHADOW_ATTENUATION(input, worldPos); \
        fixed destName = tex2D(_LightTextureB0, dot(lightCoord, lightCoord).rr).r * texCUBE(_LightTexture0, lightCoord).w * shadow;
#endif
#ifdef DIRECTIONAL_COOKIE
sampler2D _LightTexture0;
unityShadowCoord4x4 unity_WorldToLight;
    #define DECLARE_LIGHT_COORDS(idx) unityShadowCoord2 _LightCoord : TEXCOORD##idx;
    #define COMPUTE_LIGHT_COORDS(a) a._LightCoord = mul(unity_WorldToLight, mul(unity_ObjectToWorld, v.vertex)).xy;
    #define UNITY_LIGHT_ATTENUATION(destName, input, worldPos) \
        unityShadowCoord2 lightCoord = RIPE_STANDIN_LIGHT_COORD(input, mul(unity_WorldToLight, unityShadowCoord4(worldPos, 1)).xy); \
        fixed shadow = UNITY_SHADOW_ATTENUATION(input, worldPos); \
        fixed destName = tex2D(_LightTexture0, lightCoord).w * shadow;
#endif

#define UNITY_LIGHTING_COORDS(idx1, idx2) DECLARE_LIGHT_COORDS(idx1) UNITY_SHADOW_COORDS(idx2)
#define UNITY_TRANSFER_LIGHTING(a, coord) COMPUTE_LIGHT_COORDS(a) UNITY_TRANSFER_SHADOW(a, coord)

#endif
