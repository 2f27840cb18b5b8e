// Stand-in (compile only): TextureImporter, TextureImporterPlatformSettings, the importer enums
// the baker sets (only the members used, with Unity's values). Checked against
// Unity-Technologies/UnityCsReference branches 2021.3, 2022.3, 6000.0 and 6000.3 (same signatures
// and enum values in all four); lines are 2021.3's.
using System;
using UnityEngine;

namespace UnityEditor
{
    // Editor/Mono/AssetPipeline/TextureImporterEnums.cs:36
    public enum TextureImporterFormat
    {
        // Editor/Mono/AssetPipeline/TextureImporterEnums.cs:38
        Automatic = -1,
        // Editor/Mono/AssetPipeline/TextureImporterEnums.cs:61
        DXT5 = 12,
        // Editor/Mono/AssetPipeline/TextureImporterEnums.cs:108
        BC7 = 25,
        // Editor/Mono/AssetPipeline/TextureImporterEnums.cs:151
        ASTC_6x6 = 50,
    }

    // Editor/Mono/AssetPipeline/TextureImporterEnums.cs:256
    public enum TextureImporterNPOTScale { None = 0, ToNearest = 1, ToLarger = 2, ToSmaller = 3 }

    // Editor/Mono/AssetPipeline/TextureImporterEnums.cs:278
    public enum TextureImporterAlphaSource { None = 0, FromInput = 1, FromGrayScale = 2 }

    // Editor/Mono/AssetPipeline/TextureImporterEnums.cs:298 (the current members; the obsolete aliases left out)
    public enum TextureImporterType
    {
        Default = 0, NormalMap = 1, GUI = 2, Sprite = 8, Cursor = 7, Cookie = 4, Lightmap = 6,
        SingleChannel = 10, Shadowmask = 11, DirectionalLightmap = 12,
    }

    // Editor/Mono/AssetPipeline/TextureImporterEnums.cs (public enum TextureImporterMipFilter: BoxFilter = 0, KaiserFilter = 1)
    public enum TextureImporterMipFilter { BoxFilter = 0, KaiserFilter = 1 }

    // Editor/Mono/AssetPipeline/TextureImporterEnums.cs:325
    public enum TextureImporterCompression { Uncompressed = 0, Compressed = 1, CompressedHQ = 2, CompressedLQ = 3 }

    // Editor/Mono/AssetPipeline/TextureImporterTypes.bindings.cs:563
    [Serializable]
    public sealed partial class TextureImporterPlatformSettings
    {
        // Editor/Mono/AssetPipeline/TextureImporterTypes.bindings.cs:591
        public string name { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporterTypes.bindings.cs:597
        public bool overridden { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporterTypes.bindings.cs:603
        public int maxTextureSize { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporterTypes.bindings.cs:615
        public TextureImporterFormat format { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporterTypes.bindings.cs:620
        public TextureImporterCompression textureCompression { get { throw new NotImplementedException(); } set { } }
    }

    // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:21
    public sealed partial class TextureImporter : AssetImporter
    {
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:41
        public int maxTextureSize { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:48
        public TextureImporterCompression textureCompression { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:49
        public TextureImporterAlphaSource alphaSource { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:184
        public void SetPlatformTextureSettings(TextureImporterPlatformSettings platformSettings) { throw new NotImplementedException(); }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:238
        public TextureImporterNPOTScale npotScale { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:241
        public bool isReadable { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:259
        public bool mipmapEnabled { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:264
        public bool sRGBTexture { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:273 ([NativeProperty("MipmapMode")] public extern TextureImporterMipFilter mipmapFilter { get; set; })
        public TextureImporterMipFilter mipmapFilter { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:325
        public FilterMode filterMode { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:328
        public TextureWrapMode wrapMode { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:346
        public bool alphaIsTransparency { get { throw new NotImplementedException(); } set { } }
        // Editor/Mono/AssetPipeline/TextureImporter.bindings.cs:419
        public TextureImporterType textureType { get { throw new NotImplementedException(); } set { } }
    }
}
