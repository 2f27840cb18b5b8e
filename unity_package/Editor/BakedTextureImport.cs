// Import-time settings of a layout's baked base albedo: the baker writes it as a PNG and announces
// the path; on its first import this postprocessor sets the TextureImporter so the texture samples
// as the baked shader expects (raw values, no sRGB conversion, no mip maps, clamped, bilinear, not
// readable) and is block-compressed per platform: BC7 on desktop, ASTC 6x6 on Android and iOS
// (Ripe.Layout.BakedTextures). Settings then live in the PNG's .meta, so a reimport keeps them and
// a user's later changes stand. The exact maps (arrival, departure, coverage, ramps) stay .asset
// textures in their own formats: they are never compressed.
using System;
using System.Collections.Generic;
using Ripe.Layout;
using UnityEditor;
using UnityEngine;

namespace Ripe.Editing
{
    /// <summary>Applies the baked base albedo's importer settings on its first import.</summary>
    public sealed class BakedTextureImport : AssetPostprocessor
    {
        // Paths the baker wrote and not yet imported, with their texture size.
        static readonly Dictionary<string, int> s_Pending = new Dictionary<string, int>(StringComparer.Ordinal);

        /// <summary>Announces that <paramref name="assetPath"/> (a PNG the baker just wrote, <paramref name="size"/> texels a side) gets the baked base settings when it is imported.</summary>
        public static void Expect(string assetPath, int size)
        {
            if (assetPath == null) throw new ArgumentNullException(nameof(assetPath));
            if (size <= 0) throw new ArgumentOutOfRangeException(nameof(size), size, "must be positive");
            s_Pending[assetPath] = size;
        }

        void OnPreprocessTexture()
        {
            int size;
            if (!s_Pending.TryGetValue(assetPath, out size)) return;
            s_Pending.Remove(assetPath);
            var importer = assetImporter as TextureImporter;
            if (importer == null) return;
            Configure(importer, size);
        }

        /// <summary>Sets <paramref name="importer"/> for a baked base albedo of <paramref name="size"/>² texels.</summary>
        public static void Configure(TextureImporter importer, int size)
        {
            if (importer == null) throw new ArgumentNullException(nameof(importer));
            int max = MaxTextureSize(size);
            importer.textureType = TextureImporterType.Default;
            importer.sRGBTexture = false;
            importer.alphaSource = TextureImporterAlphaSource.None;
            importer.alphaIsTransparency = false;
            importer.mipmapEnabled = false;
            importer.isReadable = false;
            importer.npotScale = TextureImporterNPOTScale.None;
            importer.wrapMode = TextureWrapMode.Clamp;
            importer.filterMode = FilterMode.Bilinear;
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
