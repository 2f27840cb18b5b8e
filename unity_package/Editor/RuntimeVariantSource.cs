// Generation for the editor over the runtime's .NET layer: Preset.FromJson, ProduceMesh.Generate
// and ProduceMeshBuilder.Build for meshes; AgeingManager.Seek for an albedo at a day; AgeingBake for
// the baked maps (base, arrival and departure times, colour ramps) the baked-ageing shader reads;
// both are the item's own (AgeingPreparation with the item's LOD 0), as a runtime spawn makes them.
using System;
using System.Collections.Generic;
using Ripe.Layout;
using Unity.Collections.LowLevel.Unsafe;
using UnityEngine;

namespace Ripe.Editing
{
    /// <summary>The default <see cref="IVariantSource"/>.</summary>
    public sealed class RuntimeVariantSource : IVariantSource
    {
        // Loaded presets by content hash (a preset is immutable and thread-safe natively).
        readonly Dictionary<string, Preset> presets = new Dictionary<string, Preset>();

        /// <inheritdoc />
        public Mesh BuildMesh(PresetAsset preset, StimulusSpec stimulus, out string error)
        {
            try
            {
                var p = Load(preset, stimulus);
                using (var source = ProduceMesh.Generate(p, stimulus.Seed, stimulus.Deformity, 0))
                {
                    var mesh = ProduceMeshBuilder.Build(source);
                    mesh.name = BakePlanner.BaseName(stimulus);
                    mesh.hideFlags = HideFlags.DontSave;
                    error = null;
                    return mesh;
                }
            }
            catch (Exception e)
            {
                error = Describe(e);
                return null;
            }
        }

        /// <inheritdoc />
        public unsafe Texture2D BuildAlbedo(PresetAsset preset, StimulusSpec stimulus, float day, int size, out string error)
        {
            try
            {
                var p = Load(preset, stimulus);
                // The item's own base (its branch slots wear the body's skin where they join it),
                // read off its LOD 0, as a runtime spawn of the stimulus paints it.
                AgeingManager made;
                using (var source = ProduceMesh.Generate(p, stimulus.Seed, stimulus.Deformity, 0))
                using (var prep = new AgeingPreparation(p, size))
                    made = new AgeingManager(prep, source, stimulus.Seed);
                using (var manager = made)
                {
                    manager.Seek(day);
                    var tex = new Texture2D(size, size, TextureFormat.RGBA32, false, false);
                    tex.name = BakePlanner.BaseName(stimulus) + " day " + day.ToString("0.0", System.Globalization.CultureInfo.InvariantCulture);
                    tex.hideFlags = HideFlags.DontSave;
                    var pixels = tex.GetPixelData<byte>(0);
                    manager.CopyAlbedo((byte*)pixels.GetUnsafePtr(), pixels.Length);
                    tex.Apply(false);
                    error = null;
                    return tex;
                }
            }
            catch (Exception e)
            {
                error = Describe(e);
                return null;
            }
        }

        /// <inheritdoc />
        public unsafe BakedVariant Bake(PresetAsset preset, BakeJob job)
        {
            var stimulus = job.Stimulus;
            var p = Load(preset, stimulus);
            var v = new BakedVariant { PresetHash = stimulus.PresetHash, Seed = stimulus.Seed, Deformity = stimulus.Deformity, OutputVersion = RipeLibrary.OutputVersion };
            int size = job.TextureSize;
            AgeingBake made;
            using (var source = ProduceMesh.Generate(p, stimulus.Seed, stimulus.Deformity, 0))
            {
                v.Mesh = ProduceMeshBuilder.Build(source);
                bool lying;
                v.RestRotation = ProduceItem.ShelfRestRotationOf(source, out lying);
                v.LiesAlongBoard = lying;
                v.RestedBounds = ProduceItem.RotatedBounds(v.Mesh, v.RestRotation);
                // The item's own bake, read off LOD 0 (its branch slots wear the body's skin where
                // they join it), as AgeingSurface makes it for a spawned item.
                using (var prep = new AgeingPreparation(p, size))
                    made = AgeingBake.Create(prep, source, stimulus.Seed);
            }
            v.Mesh.name = BakePlanner.BaseName(stimulus);
            // The same textures, formats and parameters as AgeingSurface's baked mode, so a baked
            // variant drives the baked shader exactly as a live bake would.
            using (var bake = made)
            {
                v.Albedo = NewTexture(size, size, TextureFormat.RGBA32, v.Mesh.name + " base");
                var basePixels = v.Albedo.GetPixelData<byte>(0);
                bake.CopyBase((byte*)basePixels.GetUnsafePtr(), basePixels.Length);
                v.Albedo.Apply(false);
                if (job.ArrivalPath != null)
                {
                    v.Arrival = NewTexture(size, size, TextureFormat.RGBAHalf, v.Mesh.name + " arrival days");
                    var arrival = v.Arrival.GetPixelData<ushort>(0);
                    bake.CopyArrivalHalf((ushort*)arrival.GetUnsafePtr(), arrival.Length);
                    v.Arrival.filterMode = FilterMode.Point;
                    v.Arrival.Apply(false);
                    v.Departure = NewTexture(size, size, TextureFormat.RGBAHalf, v.Mesh.name + " departure days");
                    var departure = v.Departure.GetPixelData<ushort>(0);
                    bake.CopyDepartureHalf((ushort*)departure.GetUnsafePtr(), departure.Length);
                    v.Departure.filterMode = FilterMode.Point;
                    v.Departure.Apply(false);
                    v.Coverage = NewTexture(size, size, TextureFormat.RGBA32, v.Mesh.name + " coverage");
                    var coverage = v.Coverage.GetPixelData<byte>(0);
                    bake.CopyCoverageRgba8((byte*)coverage.GetUnsafePtr(), coverage.Length);
                    v.Coverage.filterMode = FilterMode.Point;
                    v.Coverage.Apply(false);
                    v.Ramps = NewTexture(bake.RampLength, AgeingBake.RampRows, TextureFormat.RGBAFloat, v.Mesh.name + " ramps");
                    var ramps = v.Ramps.GetPixelData<float>(0);
                    bake.CopyRampsTexture((float*)ramps.GetUnsafePtr(), ramps.Length);
                    v.Ramps.filterMode = FilterMode.Point;
                    v.Ramps.Apply(false);
                    // The relief with its mip chain at a power-of-two size, made as AgeingSurface's
                    // baked mode makes it (TileUpload.WriteStaticLevels), trilinear.
                    bool mips = MipFilter.LevelCount(size) > 1;
                    v.Relief = NewTexture(size, size, TextureFormat.R16, v.Mesh.name + " relief", mips);
                    var relief = new ushort[size * size];
                    fixed (ushort* r = relief) bake.CopyBaseHeight(r, relief.Length);
                    TileUpload.WriteHeightTexture(relief, v.Relief);
                    if (mips) TileUpload.WriteStaticLevels(null, relief, v.Relief);
                    v.Relief.Apply(false);
                }
                int layers = bake.ShaderSkinLayers;
                // y = 1: a departure map is bound (transitions show), as AgeingSurface's baked mode.
                v.Time = new Vector4(bake.StartDay, 1f, bake.EndDay, layers);
                float[] d = bake.ShaderSkinRampDays();
                v.RampDays = new Vector4(d[0], d[1], d[2], d[3]);
                v.HeightScaleMm = bake.HeightScaleMm;
            }
            return v;
        }

        Preset Load(PresetAsset asset, StimulusSpec stimulus)
        {
            if (asset == null)
                throw new InvalidOperationException("no preset asset with hash " + stimulus.PresetHash + " (preset \"" + stimulus.PresetId + "\")");
            if (!asset.IsValid)
                throw new InvalidOperationException("preset " + asset.name + " is invalid: see its inspector");
            if (asset.ContentHash != stimulus.PresetHash)
                throw new InvalidOperationException("preset " + asset.name + " has hash " + asset.ContentHash
                    + ", the stimulus was curated with " + stimulus.PresetHash + ": the preset was edited since");
            Preset p;
            if (presets.TryGetValue(asset.ContentHash, out p)) return p;
            p = Preset.FromJson(asset.Json);
            if (p.Hash != asset.ContentHash)
            {
                p.Dispose();
                throw new InvalidOperationException("preset " + asset.name + ": the native hash differs from the imported one (reimport the asset)");
            }
            presets.Add(asset.ContentHash, p);
            return p;
        }

        // Linear (raw values), clamped; no mip maps (the point-sampled maps; the base gets its
        // mips at import, BakedTextureImport) unless asked (the relief): as AgeingSurface makes them.
        static Texture2D NewTexture(int w, int h, TextureFormat format, string name, bool mips = false)
        {
            var t = new Texture2D(w, h, format, mips, true);
            t.name = name;
            t.wrapMode = TextureWrapMode.Clamp;
            t.filterMode = mips ? FilterMode.Trilinear : FilterMode.Bilinear;
            return t;
        }

        static string Describe(Exception e)
        {
            if (e is DllNotFoundException)
                return "native ripe library not built (Tools~/build-native.sh)";
            return e.Message;
        }
    }
}
