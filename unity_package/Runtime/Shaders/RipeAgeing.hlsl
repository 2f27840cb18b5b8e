// Ripe ageing in a shader: the per-material inputs, the baked composite, the live height decode and
// the height bump, shared by the built-in and URP passes. Each pipeline's pass file defines
// RIPE_TEX2D(name), RIPE_SAMPLE(name, uv) and RIPE_SAMPLE_POINT(name, uv) before including this,
// and has CBUFFER_START / CBUFFER_END (HLSLSupport.cginc in the built-in pipeline, the render
// pipeline core's API headers in URP).
//
// Baked composite (the CPU's `ageing::composite::texel`, paper §III-B Fig. 6): from the base colour,
// smoothness (the base map's alpha) and relief (the base height map, bound to _RipeHeight in baked
// mode), for each p-system layer k in order, when the texel is covered at day t
// (arrival_k <= t < departure_k), read its maturation ramp at age t - arrival_k (nearest entry,
// floor(age / duration * (N - 1) + 0.5), the last entry for a ramp of length 0) and blend colour
// and height over what is below with the ramp's opacity times the texel's coverage of layer k
// (anti-aliased outlines, `Bake::coverage_map`): c += (c_k - c) * alpha_k * cov_k, and the smoothness
// likewise where the layer sets a roughness (its ramp row's blue = 1). The ramps are
// the library's RGBA8 tables, so colours are within 2 steps of 255 of the CPU composite. Blending
// happens on 0..255 sRGB values as on the CPU; the caller converts the result to linear for
// lighting in linear-space projects only (in gamma space the sRGB values are what lighting uses).
//
// Regions: the atlas's part regions age on their own (a stalk drying, sepals wilting), so the
// maps' four channels carry each region's own layers (AgeingBake.ShaderLayer): region 0 the skin
// (body and branch charts), 1 the stalks' rectangle [0.74, 0.86] x [0.80, 1], 2 the sepals'
// [0.88, 1] x [0.80, 1] (atlas.rs part_rect), decided by the centre of the texel the point-sampled
// maps read (RipeRegion), as AgeingBake.RegionOf decides it. Channel k of region r is the r-th
// region's k-th layer in preset order; layer order within a region is the CPU's.
//
// Maps: _RipeArrival / _RipeDeparture are RGBAHalf (or RGBAFloat), channel k = the day the layer
// of channel k covers / leaves the texel, >= 65000 = never; _RipeRamps is RGBAFloat, RAMP_LEN wide,
// 24 rows: row 8r + 2k = the colour (rgb 0..1) and opacity (a) of region r's layer k, row
// 8r + 2k + 1 = its height (r, height-map units), the smoothness it gives a covered texel (g, 0..1
// = 1 - roughness), whether it sets one (b, 0 or 1) and its ramp length in days (a: the part
// regions read it there; the skin's come from _RipeRampDays).
//
// Material: the albedo's alpha is the smoothness (1 - perceptual roughness; Unity's "Smoothness
// Source: Albedo Alpha"), live and baked; RipeSpecular turns it into a highlight (normalised
// Blinn-Phong, the exponent matched to a GGX lobe of that roughness, dielectric F0 = 0.04), the same
// lobe `ripe render` draws.
// _RipeCoverage is RGBA8 UNorm (linear), channel k = the coverage of channel k's layer
// (ripe_bake_copy_coverage_u8 / 255); unbound it is white: every covered texel covered whole.
// Without a departure map (time.y = 0) no texel ever leaves its layer.
//
// Live height map: R16 UNorm (32768 = no displacement) where the device samples R16; otherwise
// (SystemInfo.SupportsTextureFormat(R16) false, e.g. GLES3 devices without EXT_texture_norm16)
// RHalf, else RFloat, holding the same [0, 1] value (TileUpload.HeightFormat), so one decode
// serves every format and no variant is needed. RHalf keeps 11 bits near 0.5: steps of 32 units,
// 2 µm at the default 2 mm full scale.
//
// Hybrid items (baked base, live events): where the session mask (one RGBA8 texel per 32 × 32
// tile, red 1 = the tile holds a session tile) is set, the session overlay's albedo (RGBA8, raw
// sRGB bytes like the base) and height (the live height map's format) replace the baked composite:
// those tiles were composited on the CPU over the same bake with the session's bruises, at the
// simulation's last step. Unbound, the mask is black: no overlay.
//
// Bump: Mikkelsen, "Bump Mapping Unparametrized Surfaces on the GPU" (2010): the surface gradient
// of the height from screen-space derivatives; no tangent frame needed.
//
// SRP Batcher: every material property that is not a texture is in UnityPerMaterial, declared once
// here and so identical in every pass; per-item values (the start day, the bake's time axis) are
// set on the item's own material, never in a MaterialPropertyBlock. _RipeSceneDay is a global
// (Shader.SetGlobalFloat once a frame), not a material property.

#ifndef RIPE_AGEING_INCLUDED
#define RIPE_AGEING_INCLUDED

#define RIPE_MAX_LAYERS 4
#define RIPE_NEVER_DAY 65000.0

RIPE_TEX2D(_RipeAlbedo);
RIPE_TEX2D(_RipeHeight);
RIPE_TEX2D(_RipeArrival);
RIPE_TEX2D(_RipeDeparture);
RIPE_TEX2D(_RipeCoverage);
RIPE_TEX2D(_RipeRamps);
RIPE_TEX2D(_RipeSessionAlbedo);
RIPE_TEX2D(_RipeSessionHeight);
RIPE_TEX2D(_RipeSessionMask);

CBUFFER_START(UnityPerMaterial)
    float4 _RipeArrival_TexelSize;
    float4 _RipeRamps_TexelSize;
    float4 _RipeTime;      // baked: start day, 1 when a departure map is bound, end day, the skin's layer count
    float4 _RipeRampDays;  // baked: ramp length of each skin channel's layer in days
    float _RipeHeightScaleMm;
    float _RipeBumpStrength;
    float _RipeStartDay;
CBUFFER_END

float _RipeSceneDay; // global, set once a frame by AgeingClock

// The centre of the texel of the baked maps at uv, ((x + 0.5) / size, (y + 0.5) / size): the maps
// are read there, so their texel and its region (RipeRegion) are always the same one (a sampler
// snaps coordinates to sub-texel steps, so sampling at uv itself could fetch a neighbour near a
// texel edge, and that neighbour's channels would be read with the other region's ramps).
float2 RipeTexelCentre(float2 uv)
{
    float2 size = _RipeArrival_TexelSize.zw;
    return (min(floor(uv * size), size - 1.0) + 0.5) / size;
}

// The region (0 skin, 1 stalks, 2 sepals) of the texel whose centre is c, against the part
// rectangles, as AgeingBake.RegionOf decides it.
int RipeRegion(float2 c)
{
    if (c.y >= 0.80 && c.y <= 1.0)
    {
        if (c.x >= 0.74 && c.x <= 0.86) return 1;
        if (c.x >= 0.88 && c.x <= 1.0) return 2;
    }
    return 0;
}

// Composites one texel at day t. base: the base texture (0..1 sRGB colour, smoothness in a);
// baseHeight: the base relief in height-map units. Returns rgb in 0..255 (sRGB) and the height in
// height-map units (-32767..32767) in w; the smoothness (0..255) in smoothness.
// time: x = start day, y = 1 when a departure map is bound, z = end day, w = the skin's layer count.
// rampDays: the ramp length in days of each skin channel's layer (the part regions read theirs
// from the ramps' alpha).
float4 RipeBakedTexel(float2 uv, float4 base, float baseHeight, float t, float4 time, float4 rampDays, out float smoothness)
{
    t = clamp(t, time.x, time.z);
    float2 centre = RipeTexelCentre(uv);
    int region = RipeRegion(centre);
    float rowBase = 8.0 * region;
    float4 arrival = RIPE_SAMPLE_POINT(_RipeArrival, centre);
    float4 departure = RIPE_SAMPLE_POINT(_RipeDeparture, centre);
    float4 coverage = RIPE_SAMPLE_POINT(_RipeCoverage, centre);
    float3 c = base.rgb * 255.0;
    float s = base.a * 255.0;
    float h = baseHeight;
    float n = _RipeRamps_TexelSize.z; // ramp entries
    float rows = _RipeRamps_TexelSize.w;
    [unroll]
    for (int k = 0; k < RIPE_MAX_LAYERS; k++)
    {
        float a = arrival[k] >= RIPE_NEVER_DAY ? 3.0e38 : arrival[k];
        float d = (time.y == 0.0 || departure[k] >= RIPE_NEVER_DAY) ? 3.0e38 : departure[k];
        if ((region != 0 || k < (int)time.w) && a <= t && t < d)
        {
            float row = rowBase + 2.0 * k;
            float duration = region == 0 ? rampDays[k] : RIPE_SAMPLE_POINT(_RipeRamps, float2(0.5 / n, (row + 1.5) / rows)).a;
            float index = duration > 0.0 ? min(floor((t - a) / duration * (n - 1.0) + 0.5), n - 1.0) : n - 1.0;
            float u = (index + 0.5) / n;
            float4 e = RIPE_SAMPLE_POINT(_RipeRamps, float2(u, (row + 0.5) / rows));
            float4 eh = RIPE_SAMPLE_POINT(_RipeRamps, float2(u, (row + 1.5) / rows));
            float alpha = e.a * coverage[k];
            if (alpha > 0.0)
            {
                c += (e.rgb * 255.0 - c) * alpha;
                h += (eh.r - h) * alpha;
                s += (eh.g * 255.0 - s) * alpha * eh.b;
            }
        }
    }
    smoothness = s;
    return float4(c, h);
}

// The live height map's texel value (R16 UNorm, or the same [0, 1] value in RHalf / RFloat) in
// height-map units.
float RipeDecodeHeight(float encoded)
{
    return encoded * 65535.0 - 32768.0;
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
    float3 bumped = abs(det) * n - grad;
    // A degenerate screen footprint (det 0, no gradient) keeps the geometric normal.
    return dot(bumped, bumped) > 1.0e-30 ? normalize(bumped) : n;
}

// Height-map units to metres: full scale (32767 units) is _RipeHeightScaleMm millimetres.
float RipeHeightMetres(float units, float heightScaleMm, float strength)
{
    return units / 32767.0 * heightScaleMm * 0.001 * strength;
}

// The highlight of one light (direction l, towards it) seen from v on normal n, for a smoothness
// (1 - perceptual roughness r): normalised Blinn-Phong (e + 8) / 8pi * (n.h)^e * (n.l), e = 2 / r^4 - 2
// held to [4, 2048], times a dielectric's 4 % reflectance.
float RipeSpecular(float3 n, float3 v, float3 l, float smoothness)
{
    float r = clamp(1.0 - smoothness, 0.02, 1.0);
    float a = r * r;
    float e = clamp(2.0 / (a * a) - 2.0, 4.0, 2048.0);
    float3 h = normalize(l + v);
    return 0.04 * (e + 8.0) / (8.0 * 3.14159265) * pow(saturate(dot(n, h)), e) * saturate(dot(n, l));
}

// The item's surface at one fragment: albedo (0..1, in the colour space lighting uses), the
// smoothness (0..1) and the bumped unit world normal. RIPE_BAKED: composite the bake at the scene's day plus the item's
// start day; otherwise read the live albedo and height maps.
struct RipeSurface
{
    float3 albedo;
    float smoothness;
    float3 normalWS;
};

RipeSurface RipeSurfaceAt(float2 uv, float3 normalWS, float3 positionWS)
{
    RipeSurface s;
    float heightUnits;
#if defined(RIPE_BAKED)
    // The base map is linear (raw sRGB bytes); blend as the CPU does, then linearise where the
    // project lights in linear space.
    float smoothness;
    float4 baked = RipeBakedTexel(uv, RIPE_SAMPLE(_RipeAlbedo, uv), RipeDecodeHeight(RIPE_SAMPLE(_RipeHeight, uv).r),
        _RipeSceneDay + _RipeStartDay, _RipeTime, _RipeRampDays, smoothness);
    if (RIPE_SAMPLE_POINT(_RipeSessionMask, uv).r > 0.5)
    {
        // A session tile (hybrid): colour, smoothness (alpha) and height as the CPU composited them.
        float4 tile = RIPE_SAMPLE_POINT(_RipeSessionAlbedo, uv);
        baked.rgb = tile.rgb * 255.0;
        smoothness = tile.a * 255.0;
        baked.w = RipeDecodeHeight(RIPE_SAMPLE_POINT(_RipeSessionHeight, uv).r);
    }
    s.albedo = baked.rgb / 255.0;
    s.smoothness = smoothness / 255.0;
    #if !defined(UNITY_COLORSPACE_GAMMA)
    s.albedo = RIPE_SRGB_TO_LINEAR(s.albedo);
    #endif
    heightUnits = baked.w;
#else
    // The live albedo is an sRGB texture: the sampler linearises it in linear projects (never the
    // alpha, the smoothness).
    float4 live = RIPE_SAMPLE(_RipeAlbedo, uv);
    s.albedo = live.rgb;
    s.smoothness = live.a;
    heightUnits = RipeDecodeHeight(RIPE_SAMPLE(_RipeHeight, uv).r);
#endif
    s.normalWS = RipeBumpNormal(normalize(normalWS), positionWS, RipeHeightMetres(heightUnits, _RipeHeightScaleMm, _RipeBumpStrength));
    return s;
}

#endif
