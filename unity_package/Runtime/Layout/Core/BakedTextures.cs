// What each baked map of a layout's bake is on the GPU: which maps are block-compressed at import
// (only the base albedo: the others hold exact values read with point sampling), with which format
// per platform, and what a stimulus then costs in GPU memory. The editor's importer settings
// (Editor/BakedTextureImport.cs) and the budget in Documentation~/performance.md come from here.
using System;

namespace Ripe.Layout
{
    /// <summary>The maps a layout's bake writes for one stimulus.</summary>
    public enum BakedMap
    {
        /// <summary>Base albedo (RGB colour, alpha the skin's smoothness).</summary>
        Base,
        /// <summary>Per-texel arrival days of the ageing layers (RGBAHalf, exact).</summary>
        Arrival,
        /// <summary>Per-texel departure days (RGBAHalf, exact).</summary>
        Departure,
        /// <summary>Per-texel layer coverage (RGBA8, exact).</summary>
        Coverage,
        /// <summary>Colour ramps (RGBAFloat, ramp length × 2 × 4 layers).</summary>
        Ramps,
        /// <summary>The skin's relief before ageing (R16 height, exact).</summary>
        Relief,
    }

    /// <summary>The build targets whose importer settings differ.</summary>
    public enum BakePlatform
    {
        /// <summary>Windows, macOS, Linux players (PC VR): BC formats.</summary>
        Desktop,
        /// <summary>Android (Quest and other standalone headsets): ASTC.</summary>
        Android,
        /// <summary>iOS: ASTC.</summary>
        IOS,
    }

    /// <summary>The GPU format a baked map has on a platform.</summary>
    public enum BakedFormat
    {
        /// <summary>Uncompressed 8-bit RGBA, 4 bytes a texel.</summary>
        Rgba8,
        /// <summary>Half-float RGBA, 8 bytes a texel.</summary>
        RgbaHalf,
        /// <summary>Float RGBA, 16 bytes a texel.</summary>
        RgbaFloat,
        /// <summary>16-bit unsigned normalised red, 2 bytes a texel.</summary>
        R16,
        /// <summary>BC7: 16 bytes per 4 × 4 block (1 byte a texel).</summary>
        Bc7,
        /// <summary>ASTC 6 × 6: 16 bytes per 6 × 6 block (about 0.44 bytes a texel).</summary>
        Astc6x6,
    }

    /// <summary>Formats and GPU memory of a layout's baked maps.</summary>
    public static class BakedTextures
    {
        /// <summary>
        /// The importer platform names of <see cref="BakePlatform"/>, in its order: the names
        /// <c>TextureImporterPlatformSettings.name</c> takes (Unity's <c>NamedBuildTarget</c>).
        /// </summary>
        public static readonly string[] ImporterPlatformNames = { "Standalone", "Android", "iPhone" };

        /// <summary>
        /// The format of <paramref name="map"/> on <paramref name="platform"/>: the base is BC7 on
        /// desktop and ASTC 6 × 6 on Android and iOS; every other map keeps its exact format
        /// (block compression would change the days and coverages the shader compares).
        /// </summary>
        public static BakedFormat FormatOf(BakedMap map, BakePlatform platform)
        {
            switch (map)
            {
                case BakedMap.Base: return platform == BakePlatform.Desktop ? BakedFormat.Bc7 : BakedFormat.Astc6x6;
                case BakedMap.Arrival:
                case BakedMap.Departure: return BakedFormat.RgbaHalf;
                case BakedMap.Coverage: return BakedFormat.Rgba8;
                case BakedMap.Ramps: return BakedFormat.RgbaFloat;
                case BakedMap.Relief: return BakedFormat.R16;
                default: throw new ArgumentOutOfRangeException(nameof(map), map, "not a baked map");
            }
        }

        /// <summary>Whether <paramref name="map"/> has a mip chain at a power-of-two size: the base
        /// (the importer's box filter) and the relief (TileUpload.WriteStaticLevels); never the
        /// point-sampled exact maps (a mip would blend days and coverages into values no texel holds).</summary>
        public static bool HasMips(BakedMap map)
        {
            return map == BakedMap.Base || map == BakedMap.Relief;
        }

        /// <summary>
        /// GPU bytes of a square <paramref name="size"/>² texture in <paramref name="format"/> with
        /// its whole mip chain when <paramref name="size"/> is a power of two (each level
        /// max(1, size >> k), block formats rounding each side up), else level 0 alone.
        /// </summary>
        public static long GpuBytesWithMips(BakedFormat format, int size)
        {
            if (size <= 0) throw new ArgumentOutOfRangeException(nameof(size), size, "must be positive");
            if ((size & (size - 1)) != 0) return GpuBytes(format, size, size);
            long bytes = 0;
            for (int s = size; ; s /= 2)
            {
                bytes += GpuBytes(format, s, s);
                if (s == 1) return bytes;
            }
        }

        /// <summary>Whether <paramref name="map"/> is block-compressed at import.</summary>
        public static bool IsCompressed(BakedMap map)
        {
            return map == BakedMap.Base;
        }

        /// <summary>
        /// GPU bytes of a <paramref name="width"/> × <paramref name="height"/> texture's level 0 in
        /// <paramref name="format"/>; block formats round each side up to whole blocks.
        /// </summary>
        public static long GpuBytes(BakedFormat format, int width, int height)
        {
            if (width <= 0) throw new ArgumentOutOfRangeException(nameof(width), width, "must be positive");
            if (height <= 0) throw new ArgumentOutOfRangeException(nameof(height), height, "must be positive");
            switch (format)
            {
                case BakedFormat.Rgba8: return 4L * width * height;
                case BakedFormat.RgbaHalf: return 8L * width * height;
                case BakedFormat.RgbaFloat: return 16L * width * height;
                case BakedFormat.R16: return 2L * width * height;
                case BakedFormat.Bc7: return 16L * Blocks(width, 4) * Blocks(height, 4);
                case BakedFormat.Astc6x6: return 16L * Blocks(width, 6) * Blocks(height, 6);
                default: throw new ArgumentOutOfRangeException(nameof(format), format, "not a baked format");
            }
        }

        /// <summary>
        /// GPU bytes of one baked stimulus on <paramref name="platform"/>: the base at
        /// <paramref name="size"/>² with its mips, and with <paramref name="bakeAgeing"/> the arrival,
        /// departure and coverage maps at the same size, the relief with its mips, plus the ramps
        /// (<paramref name="rampLength"/> × RampRows texels). The mesh is not counted.
        /// </summary>
        public static long GpuBytesPerStimulus(int size, bool bakeAgeing, int rampLength, BakePlatform platform)
        {
            long bytes = GpuBytesWithMips(FormatOf(BakedMap.Base, platform), size);
            if (!bakeAgeing) return bytes;
            bytes += GpuBytes(FormatOf(BakedMap.Arrival, platform), size, size);
            bytes += GpuBytes(FormatOf(BakedMap.Departure, platform), size, size);
            bytes += GpuBytes(FormatOf(BakedMap.Coverage, platform), size, size);
            bytes += GpuBytesWithMips(FormatOf(BakedMap.Relief, platform), size);
            bytes += GpuBytes(FormatOf(BakedMap.Ramps, platform), rampLength, RampRows);
            return bytes;
        }

        /// <summary>Rows of the ramps texture: 2 per channel, 4 channels, for each of the 3 atlas
        /// regions (skin, stalks, sepals): AgeingBake.RampRows.</summary>
        public const int RampRows = 24;

        static long Blocks(int texels, int block)
        {
            return (texels + block - 1) / block;
        }
    }
}
