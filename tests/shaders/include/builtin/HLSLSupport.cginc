// Test stand-in for Unity's built-in CGIncludes/HLSLSupport.cginc (built-in shaders 2021.3.45f1,
// 2022.3.62f1, 6000.0.81f1, 6000.3.22f1; checked against each). Unity includes it in every
// CGPROGRAM before the program's own text (tests/shaders/compile.py does the same). Only what the
// Ripe shaders reach is modelled, with Unity's names, conditions and expansions; nothing here is
// more lenient than the original. RIPE_STANDIN_BUILTIN (20213, 20223, 60000, 60003) is the version
// being modelled; Unity itself has no such define.
#ifndef HLSL_SUPPORT_INCLUDED
#define HLSL_SUPPORT_INCLUDED

#if defined(SHADER_API_GLCORE) || defined(SHADER_API_GLES3) || defined(SHADER_API_METAL) || defined(SHADER_API_VULKAN)
    #define UNITY_COMPILER_HLSL
    #define UNITY_COMPILER_HLSLCC
#elif defined(SHADER_API_D3D11)
    #define UNITY_COMPILER_HLSL
#endif

#if defined(STEREO_MULTIVIEW_ON) && (defined(SHADER_API_GLES3) || defined(SHADER_API_GLCORE) || defined(SHADER_API_VULKAN))
    #define UNITY_STEREO_MULTIVIEW_ENABLED
#endif

// 2021.3 and 2022.3: no stereo instancing on Metal; 6000.x adds SHADER_API_METAL.
#if RIPE_STANDIN_BUILTIN >= 60000
    #if (defined(SHADER_API_D3D11) || defined(SHADER_API_GLCORE) || defined(SHADER_API_GLES3) || defined(SHADER_API_VULKAN) || defined(SHADER_API_METAL)) && defined(STEREO_INSTANCING_ON)
        #define UNITY_STEREO_INSTANCING_ENABLED
    #endif
#else
    #if (defined(SHADER_API_D3D11) || defined(SHADER_API_GLCORE) || defined(SHADER_API_GLES3) || defined(SHADER_API_VULKAN)) && defined(STEREO_INSTANCING_ON)
        #define UNITY_STEREO_INSTANCING_ENABLED
    #endif
#endif

// fixed is half on mobile, float elsewhere (HLSLSupport "fixed" section).
#if defined(SHADER_API_MOBILE)
    #define fixed half
    #define fixed2 half2
    #define fixed3 half3
    #define fixed4 half4
    #define fixed4x4 half4x4
    #define fixed3x3 half3x3
#else
    #define fixed float
    #define fixed2 float2
    #define fixed3 float3
    #define fixed4 float4
    #define fixed4x4 float4x4
    #define fixed3x3 float3x3
#endif

// Constant buffers are real on D3D11 only; elsewhere the members are loose uniforms.
#if defined(SHADER_API_D3D11)
    #define CBUFFER_START(name) cbuffer name {
    #define CBUFFER_END };
#else
    #define CBUFFER_START(name)
    #define CBUFFER_END
#endif

#if defined(UNITY_STEREO_MULTIVIEW_ENABLED) || ((defined(UNITY_STEREO_INSTANCING_ENABLED)) && (defined(SHADER_API_GLCORE) || defined(SHADER_API_GLES3) || defined(SHADER_API_METAL)))
    #define GLOBAL_CBUFFER_START(name) cbuffer name {
    #define GLOBAL_CBUFFER_END }
#else
    #define GLOBAL_CBUFFER_START(name) CBUFFER_START(name)
    #define GLOBAL_CBUFFER_END CBUFFER_END
#endif

#if defined(UNITY_STEREO_MULTIVIEW_ENABLED) && defined(SHADER_STAGE_VERTEX)
    // OVR_multiview: the view index reaches the DX-style compiler as a cbuffer member.
    #define UNITY_DECLARE_MULTIVIEW(number_of_views) GLOBAL_CBUFFER_START(OVR_multiview) uint gl_ViewID; uint numViews_##number_of_views; GLOBAL_CBUFFER_END
    #define UNITY_VIEWID gl_ViewID
#endif

#define UNITY_POSITION(pos) float4 pos : SV_POSITION

#if defined(SHADER_API_D3D11) || defined(SHADER_API_METAL) || defined(SHADER_API_VULKAN)
    #define UNITY_UV_STARTS_AT_TOP 1
    #define UNITY_REVERSED_Z 1
#endif
#if defined(UNITY_REVERSED_Z)
    #define UNITY_NEAR_CLIP_VALUE (1.0)
#else
    #define UNITY_NEAR_CLIP_VALUE (-1.0)
#endif

#if defined(SHADER_API_GLES3)
    #define UNITY_USE_RGBA_FOR_POINT_SHADOWS
#endif

#if defined(UNITY_COMPILER_HLSL)
    #define UNITY_INITIALIZE_OUTPUT(type, name) name = (type)0;
#else
    #define UNITY_INITIALIZE_OUTPUT(type, name)
#endif

// Shadow map sampling (the part of the "shadow sampling" section the forward passes reach).
#define UNITY_DECLARE_SHADOWMAP(tex) Texture2D tex; SamplerComparisonState sampler##tex
#define UNITY_SAMPLE_SHADOW(tex, coord) tex.SampleCmpLevelZero(sampler##tex, (coord).xy, (coord).z)
#define UNITY_SAMPLE_SHADOW_PROJ(tex, coord) tex.SampleCmpLevelZero(sampler##tex, (coord).xy / (coord).w, (coord).z / (coord).w)
#define UNITY_DECLARE_TEXCUBE(tex) TextureCube tex; SamplerState sampler##tex
#define UNITY_SAMPLE_TEXCUBE(tex, coord) tex.Sample(sampler##tex, coord)
#define UNITY_DECLARE_SCREENSPACE_SHADOWMAP(tex) sampler2D tex
#define UNITY_SAMPLE_SCREEN_SHADOW(tex, uv) tex2Dproj(tex, UNITY_PROJ_COORD(uv)).r
#define UNITY_PROJ_COORD(a) a

#endif
