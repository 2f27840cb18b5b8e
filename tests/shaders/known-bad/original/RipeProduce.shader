// Ripe produce, built-in render pipeline. Live (and frozen) ageing: the albedo and height maps the
// native AgeingManager writes (AgeingSurface uploads the changed rectangle). Baked ageing is
// "Ripe/Produce Baked", the same code with RIPE_BAKED defined.
// Forward base pass (main directional light + spherical harmonics) and the legacy shadow caster.
Shader "Ripe/Produce"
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
        Tags { "RenderType" = "Opaque" "Queue" = "Geometry" }
        Pass
        {
            Tags { "LightMode" = "ForwardBase" }
            CGPROGRAM
            #pragma vertex vert
            #pragma fragment frag
            #pragma multi_compile_fwdbase
            #pragma target 3.0
            #include "UnityCG.cginc"
            #include "Lighting.cginc"
            #include "AutoLight.cginc"

            #define RIPE_TEX2D(name) sampler2D name
            #define RIPE_SAMPLE_POINT(name, uv) tex2Dlod(name, float4(uv, 0, 0))
            #include "RipeAgeing.hlsl"

            sampler2D _RipeAlbedo;
            sampler2D _RipeHeight;
            float _RipeHeightScaleMm;
            float _RipeBumpStrength;
            float _RipeStartDay;
            float _RipeSceneDay;   // global, set once a frame by AgeingClock
            float4 _RipeTime;      // baked: start day, has departure map, end day, layer count
            float4 _RipeRampDays;  // baked: ramp length per layer

            struct v2f
            {
                float4 pos : SV_POSITION;
                float2 uv : TEXCOORD0;
                float3 normalWS : TEXCOORD1;
                float3 positionWS : TEXCOORD2;
                SHADOW_COORDS(3)
            };

            v2f vert(appdata_full v)
            {
                v2f o;
                o.pos = UnityObjectToClipPos(v.vertex);
                o.uv = v.texcoord.xy;
                o.normalWS = UnityObjectToWorldNormal(v.normal);
                o.positionWS = mul(unity_ObjectToWorld, v.vertex).xyz;
                TRANSFER_SHADOW(o);
                return o;
            }

            fixed4 frag(v2f i) : SV_Target
            {
                float3 albedo;
                float heightUnits;
            #if defined(RIPE_BAKED)
                // The base map is linear (raw sRGB bytes); blend as the CPU does, then linearise.
                float4 baked = RipeBakedTexel(i.uv, tex2D(_RipeAlbedo, i.uv).rgb, _RipeSceneDay + _RipeStartDay, _RipeTime, _RipeRampDays);
                albedo = baked.rgb / 255.0;
                #if !defined(UNITY_COLORSPACE_GAMMA)
                albedo = GammaToLinearSpace(albedo);
                #endif
                heightUnits = baked.w;
            #else
                albedo = tex2D(_RipeAlbedo, i.uv).rgb;
                heightUnits = RipeDecodeHeight(tex2D(_RipeHeight, i.uv).r);
            #endif
                float3 n = RipeBumpNormal(normalize(i.normalWS), i.positionWS, RipeHeightMetres(heightUnits, _RipeHeightScaleMm, _RipeBumpStrength));
                float ndotl = saturate(dot(n, _WorldSpaceLightPos0.xyz));
                float3 light = _LightColor0.rgb * ndotl * SHADOW_ATTENUATION(i) + ShadeSH9(float4(n, 1));
                return fixed4(albedo * light, 1);
            }
            ENDCG
        }
        UsePass "Legacy Shaders/VertexLit/SHADOWCASTER"
    }
    Fallback "Diffuse"
}
