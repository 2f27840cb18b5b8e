// Ripe produce, Universal Render Pipeline (12, Unity 2021.3). Live (and frozen) ageing: the albedo
// and height maps the native AgeingManager writes. Baked ageing is "Ripe/URP/Produce Baked", the
// same code with RIPE_BAKED defined. Main light with shadows and additional lights per pixel,
// spherical harmonics; shadow caster and depth passes from URP's Lit shader.
Shader "Ripe/URP/Produce"
{
    Properties
    {
        _RipeAlbedo ("Albedo (live) / base (baked)", 2D) = "white" {}
        _RipeHeight ("Height (R16, 32768 = 0)", 2D) = "gray" {}
        _RipeHeightScaleMm ("Height full scale (mm)", Float) = 2
        _RipeBumpStrength ("Bump strength", Range(0, 4)) = 1
        _RipeStartDay ("Start day", Float) = 0
    }
    SubShader
    {
        Tags { "RenderType" = "Opaque" "RenderPipeline" = "UniversalPipeline" "Queue" = "Geometry" }
        Pass
        {
            Name "ForwardLit"
            Tags { "LightMode" = "UniversalForward" }
            HLSLPROGRAM
            #pragma vertex vert
            #pragma fragment frag
            #pragma multi_compile _ _MAIN_LIGHT_SHADOWS _MAIN_LIGHT_SHADOWS_CASCADE
            #pragma multi_compile _ _ADDITIONAL_LIGHTS
            #pragma multi_compile_fragment _ _SHADOWS_SOFT
            #include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Core.hlsl"
            #include "Packages/com.unity.render-pipelines.universal/ShaderLibrary/Lighting.hlsl"

            #define RIPE_TEX2D(name) TEXTURE2D(name); SAMPLER(sampler##name)
            #define RIPE_SAMPLE_POINT(name, uv) SAMPLE_TEXTURE2D_LOD(name, sampler##name, uv, 0)
            #include "RipeAgeing.hlsl"

            TEXTURE2D(_RipeAlbedo); SAMPLER(sampler_RipeAlbedo);
            TEXTURE2D(_RipeHeight); SAMPLER(sampler_RipeHeight);
            float _RipeSceneDay; // global, set once a frame by AgeingClock

            CBUFFER_START(UnityPerMaterial)
                float _RipeHeightScaleMm;
                float _RipeBumpStrength;
                float _RipeStartDay;
                float4 _RipeTime;
                float4 _RipeRampDays;
            CBUFFER_END

            struct Attributes
            {
                float4 positionOS : POSITION;
                float3 normalOS : NORMAL;
                float2 uv : TEXCOORD0;
            };

            struct Varyings
            {
                float4 positionCS : SV_POSITION;
                float2 uv : TEXCOORD0;
                float3 normalWS : TEXCOORD1;
                float3 positionWS : TEXCOORD2;
            };

            Varyings vert(Attributes v)
            {
                Varyings o;
                VertexPositionInputs p = GetVertexPositionInputs(v.positionOS.xyz);
                o.positionCS = p.positionCS;
                o.positionWS = p.positionWS;
                o.normalWS = TransformObjectToWorldNormal(v.normalOS);
                o.uv = v.uv;
                return o;
            }

            half4 frag(Varyings i) : SV_Target
            {
                float3 albedo;
                float heightUnits;
            #if defined(RIPE_BAKED)
                // The base map is linear (raw sRGB bytes); blend as the CPU does, then linearise.
                float3 base = SAMPLE_TEXTURE2D(_RipeAlbedo, sampler_RipeAlbedo, i.uv).rgb;
                float4 baked = RipeBakedTexel(i.uv, base, _RipeSceneDay + _RipeStartDay, _RipeTime, _RipeRampDays);
                albedo = SRGBToLinear(baked.rgb / 255.0);
                heightUnits = baked.w;
            #else
                albedo = SAMPLE_TEXTURE2D(_RipeAlbedo, sampler_RipeAlbedo, i.uv).rgb;
                heightUnits = RipeDecodeHeight(SAMPLE_TEXTURE2D(_RipeHeight, sampler_RipeHeight, i.uv).r);
            #endif
                float3 n = RipeBumpNormal(normalize(i.normalWS), i.positionWS, RipeHeightMetres(heightUnits, _RipeHeightScaleMm, _RipeBumpStrength));
                Light main = GetMainLight(TransformWorldToShadowCoord(i.positionWS));
                float3 light = main.color * saturate(dot(n, main.direction)) * main.shadowAttenuation * main.distanceAttenuation;
            #if defined(_ADDITIONAL_LIGHTS)
                uint count = GetAdditionalLightsCount();
                for (uint li = 0u; li < count; li++)
                {
                    Light l = GetAdditionalLight(li, i.positionWS);
                    light += l.color * saturate(dot(n, l.direction)) * l.distanceAttenuation * l.shadowAttenuation;
                }
            #endif
                light += SampleSH(n);
                return half4(albedo * light, 1);
            }
            ENDHLSL
        }
        UsePass "Universal Render Pipeline/Lit/ShadowCaster"
        UsePass "Universal Render Pipeline/Lit/DepthOnly"
    }
    Fallback "Hidden/Universal Render Pipeline/FallbackError"
}
