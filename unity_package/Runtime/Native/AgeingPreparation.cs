// The ageing data every item of a species shares (ripe_ageing_prep_new): the surface metric of
// the species' base shape, the texel grid, the base texture and the ramps, at one texture size.
// Making each item's live manager or bake from it (ripe_ageing_new_from_prep,
// ripe_bake_new_from_prep) skips that work per item and gives the same bytes as making them from
// the preset (the native tests check the equality; tests/csharp checks it through these wrappers).

using System;
using Ripe.Native;

namespace Ripe
{
    /// <summary>A species' shared ageing preparation at Size × Size texels. Immutable: managers
    /// and bakes may be made from it on any thread at once; they stay valid after it is disposed.</summary>
    public sealed unsafe class AgeingPreparation : IDisposable
    {
        internal readonly AgeingPrepHandle Handle = new AgeingPrepHandle();

        /// <summary>Prepares <paramref name="preset"/>'s ageing at <paramref name="size"/>² texels.</summary>
        /// <exception cref="RipeException">InvalidArgument (size outside [8, 4096]), InvalidPreset, Limit, Geometry.</exception>
        public AgeingPreparation(Preset preset, int size)
        {
            if (preset == null) throw new ArgumentNullException("preset");
            if (size <= 0) throw new ArgumentOutOfRangeException("size", size, "a texture size is positive");
            RipeAgeingPrep handle;
            using (var use = preset.Handle.Use("Preset"))
                NativeCall.Check(NativeMethods.ripe_ageing_prep_new(new RipePreset { id = use.Id }, (uint)size, &handle));
            Handle.Adopt(handle.id);
            Size = size;
            PresetId = preset.Id;
            PresetHash = preset.Hash;
        }

        /// <summary>Texture edge in texels.</summary>
        public int Size { get; private set; }

        /// <summary>The id of the preset it was made from.</summary>
        public string PresetId { get; private set; }

        /// <summary>The content hash of the preset it was made from.</summary>
        public string PresetHash { get; private set; }

        /// <summary>Releases the native preparation (managers and bakes made from it stay valid).</summary>
        public void Dispose()
        {
            Handle.Dispose();
        }
    }

    internal sealed class AgeingPrepHandle : NativeHandle
    {
        protected override void Free(ulong id) { NativeMethods.ripe_ageing_prep_free(new RipeAgeingPrep { id = id }); }
    }
}
