// Import-time settings of a layout's baked base albedo: the baker writes it as a PNG, imports it,
// then sets its TextureImporter here and reimports it, so the texture samples as the baked shader
// expects (raw values, no sRGB conversion, alpha kept as the smoothness, a box-filtered mip chain,
// clamped, trilinear, not readable) and is block-compressed per platform: BC7 on desktop, ASTC 6x6 on
// Android and iOS (Ripe.Layout.BakedTextures). The settings live in the PNG's .meta, so a reimport keeps them.
// Not an AssetPostprocessor on purpose: a class with OnPreprocessTexture enters the texture
// importers' dependency hash (AssetPostprocessor.GetTexturePreProcessorsHashString), so installing
// or removing the package would reimport every texture of the user's project. The exact maps
// (arrival, departure, coverage, ramps) stay .asset textures in their own formats, never compressed.
using System;
using Ripe.Layout;
using UnityEditor;
using UnityEngine;

namespace Ripe.Editing
{
    /// <summary>The baked base albedo's importer settings.</summary>
    public static class BakedTextureImport
    {
        /// <summary>Sets <paramref name="importer"/> for a baked base albedo of <paramref name="size"/>² texels.</summary>
        public static void Configure(TextureImporter importer, int size)
        {
            if (importer == null) throw new ArgumentNullException(nameof(importer));
            int max = MaxTextureSize(size);
            importer.textureType = TextureImporterType.Default;
            importer.sRGBTexture = false;
            // The alpha is the skin's smoothness (the shaders read it): kept, never transparency.
            importer.alphaSource = TextureImporterAlphaSource.FromInput;
            importer.alphaIsTransparency = false;
            // Mips, box-filtered, so a far item neither shimmers nor sparkles. Unity filters the
            // values as stored: with sRGBTexture off that is the sRGB bytes themselves, not linear
            // light as the runtime's own chains (MipFilter) do; docs/performance.md gives the
            // difference measured on the shipped presets.
            importer.mipmapEnabled = true;
            importer.mipmapFilter = TextureImporterMipFilter.BoxFilter;
            importer.isReadable = false;
            importer.npotScale = TextureImporterNPOTScale.None;
            importer.wrapMode = TextureWrapMode.Clamp;
            importer.filterMode = FilterMode.Trilinear;
            importer.maxTextureSize = max;
            importer.textureCompression = TextureImporterCompression.Compressed;
            for (int i = 0; i < BakedTextures.ImporterPlatformNames.Length; i++)
            {
                var platform = (BakePlatform)i;
                var settings = new TextureImporterPlatformSettings();
                settings.name = BakedTextures.ImporterPlatformNames[i];
                settings.overridden = true;
                settings.maxTextureSize = max;
                settings.textureCompression = TextureImporterCompression.Compressed;
                settings.format = ImporterFormat(BakedTextures.FormatOf(BakedMap.Base, platform));
                importer.SetPlatformTextureSettings(settings);
            }
        }

        // The importer's size cap: the smallest of its choices (32 … 16384) that keeps the texture whole.
        static int MaxTextureSize(int size)
        {
            int max = 32;
            while (max < size && max < 16384) max *= 2;
            return max;
        }

        static TextureImporterFormat ImporterFormat(BakedFormat format)
        {
            switch (format)
            {
                case BakedFormat.Bc7: return TextureImporterFormat.BC7;
                case BakedFormat.Astc6x6: return TextureImporterFormat.ASTC_6x6;
                default: throw new ArgumentOutOfRangeException(nameof(format), format, "the base albedo is block-compressed");
            }
        }
    }
}
