// Ripe ageing in a shader: the baked composite and the height bump, shared by the built-in and URP
// shaders (each defines RIPE_TEX2D(name) and RIPE_SAMPLE_POINT(name, uv) before including this).
//
// Baked composite (the CPU's `ageing::composite::texel`, paper §III-B Fig. 6): from the base colour
// and zero height, for each p-system layer k in order, when the texel is covered at day t
// (arrival_k <= t < departure_k), read its maturation ramp at age t - arrival_k (nearest entry,
// floor(age / duration * (N - 1) + 0.5), the last entry for a ramp of length 0) and blend colour
// and height over what is below with the ramp's opacity: c += (c_k - c) * alpha_k. The ramps are
// the library's RGBA8 tables, so colours are within 2 steps of 255 of the CPU composite. Blending happens on 0..255 sRGB values as on the CPU; the
// caller converts the result to linear for lighting.
//
// Maps: _RipeArrival / _RipeDeparture are RGBAHalf (or RGBAFloat), channel k = the day layer k
// covers / leaves the texel, >= 65000 = never; _RipeRamps is RGBAFloat, RAMP_LEN wide, row 2k =
// layer k's colour (rgb 0..1) and opacity (a), row 2k + 1 = its height (r, height-map units).
// Without a departure map (time.y = 0) no texel ever leaves its layer.
//
// Bump: Mikkelsen, "Bump Mapping Unparametrized Surfaces on the GPU" (2010): the surface gradient
// of the height from screen-space derivatives; no tangent frame needed.

#ifndef RIPE_AGEING_INCLUDED
#define RIPE_AGEING_INCLUDED

#define RIPE_MAX_LAYERS 4

RIPE_TEX2D(_RipeArrival);
RIPE_TEX2D(_RipeDeparture);
RIPE_TEX2D(_RipeRamps);

float4 _RipeArrival_TexelSize;
float4 _RipeRamps_TexelSize;

#define RIPE_NEVER_DAY 65000.0

// Composites one texel at day t. base: 0..1 sRGB colour of the base texture. Returns rgb in 0..255
// (sRGB) and the height in height-map units (-32767..32767) in w.
// time: x = start day, y = 1 when a departure map is bound, z = end day, w = layer count.
// rampDays: each layer's ramp length in days.
float4 RipeBakedTexel(float2 uv, float3 base, float t, float4 time, float4 rampDays)
{
    t = clamp(t, time.x, time.z);
    float4 arrival = RIPE_SAMPLE_POINT(_RipeArrival, uv);
    float4 departure = RIPE_SAMPLE_POINT(_RipeDeparture, uv);
    float3 c = base * 255.0;
    float h = 0.0;
    float n = _RipeRamps_TexelSize.z; // ramp entries
    float rows = _RipeRamps_TexelSize.w;
    [unroll]
    for (int k = 0; k < RIPE_MAX_LAYERS; k++)
    {
        float a = arrival[k] >= RIPE_NEVER_DAY ? 3.0e38 : arrival[k];
        float d = (time.y == 0.0 || departure[k] >= RIPE_NEVER_DAY) ? 3.0e38 : departure[k];
        if (k < (int)time.w && a <= t && t < d)
        {
            float duration = rampDays[k];
            float index = duration > 0.0 ? min(floor((t - a) / duration * (n - 1.0) + 0.5), n - 1.0) : n - 1.0;
            float u = (index + 0.5) / n;
            float4 e = RIPE_SAMPLE_POINT(_RipeRamps, float2(u, (2.0 * k + 0.5) / rows));
            float eh = RIPE_SAMPLE_POINT(_RipeRamps, float2(u, (2.0 * k + 1.5) / rows)).r;
            if (e.a > 0.0)
            {
                c += (e.rgb * 255.0 - c) * e.a;
                h += (eh - h) * e.a;
            }
        }
    }
    return float4(c, h);
}

// The live height map (R16 UNorm, 32768 = no displacement) in height-map units.
float RipeDecodeHeight(float unorm)
{
    return unorm * 65535.0 - 32768.0;
}

// Perturbs the unit world normal n by a height field h (metres) over the surface at positionWS.
float3 RipeBumpNormal(float3 n, float3 positionWS, float h)
{
    float3 dpdx = ddx(positionWS);
    float3 dpdy = ddy(positionWS);
    float dhdx = ddx(h);
    float dhdy = ddy(h);
    float3 r1 = cross(dpdy, n);
    float3 r2 = cross(n, dpdx);
    float det = dot(dpdx, r1);
    float3 grad = sign(det) * (dhdx * r1 + dhdy * r2);
    return normalize(abs(det) * n - grad);
}

// Height-map units to metres: full scale (32767 units) is _RipeHeightScaleMm millimetres.
float RipeHeightMetres(float units, float heightScaleMm, float strength)
{
    return units / 32767.0 * heightScaleMm * 0.001 * strength;
}

#endif
