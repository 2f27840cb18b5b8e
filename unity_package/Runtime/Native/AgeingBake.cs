// Baked ageing (paper §III-B, recorded): one live run kept as per-texel arrival and departure
// times per p-system plus each p-system's maturation ramp, so the texture at day t is a pure
// function of t: composited here on the CPU, or by the package's shaders with no CPU work per
// frame. The texture packing for the shaders (RipeAgeing.hlsl) is done here, once per item.

using System;
using Ripe.Native;

namespace Ripe
{
    /// <summary>A recorded ageing run of one item.</summary>
    public sealed unsafe class AgeingBake : IDisposable
    {
        /// <summary>Same as MaxShaderLayers (the name the editor's baker uses).</summary>
        public const int MaxLayers = MaxShaderLayers;

        /// <summary>Same as RampLength (the name the editor's baker uses).</summary>
        public int RampSamples { get { return RampLength; } }

        /// <summary>Same as CopyRampsTexture (the name the editor's baker uses).</summary>
        public void CopyRamps(float* destination, int capacity) { CopyRampsTexture(destination, capacity); }

        /// <summary>A square bake given as width × height (the core's textures are square:
        /// <paramref name="width"/> must equal <paramref name="height"/>).</summary>
        public static AgeingBake Create(Preset preset, ulong seed, int width, int height)
        {
            if (width != height) throw new ArgumentException("ageing textures are square: width " + width + " and height " + height + " differ", "height");
            return Create(preset, seed, width);
        }

        /// <summary>Channels of the shaders' packed maps (RIPE_MAX_LAYERS in RipeAgeing.hlsl): each
        /// atlas region (<see cref="ShaderRegions"/>) composites up to four layers, the first four
        /// p-systems (in preset order) that ever cover a texel of that region; a region where more
        /// appear shows its first four in baked shader mode (the CPU composite shows all:
        /// <see cref="ShaderShowsEveryLayer"/>).</summary>
        public const int MaxShaderLayers = 4;

        /// <summary>Atlas regions whose texels carry their own layers in the maps' four channels:
        /// 0 the skin (body and branch charts), 1 the stalks' region, 2 the sepals' region (the
        /// part regions of the native atlas, <see cref="RegionOf"/>). The part p-systems (a stalk
        /// drying, sepals wilting) age only their region, so they ride in the channels the skin's
        /// layers use elsewhere and every shipped species shows all its layers.</summary>
        public const int ShaderRegions = 3;

        /// <summary>Rows of the shaders' ramp texture: 2 per channel of each region; channel k of
        /// region r uses rows 8 r + 2 k (colour, opacity) and 8 r + 2 k + 1 (height, smoothness,
        /// smoothness flag, ramp length in days).</summary>
        public const int RampRows = 2 * MaxShaderLayers * ShaderRegions;

        /// <summary>The shader region of texel (x, y) of a size² map: its centre
        /// ((x + 0.5) / size, (y + 0.5) / size) in the stalks' rectangle [0.74, 0.86] × [0.80, 1]
        /// (1), the sepals' [0.88, 1] × [0.80, 1] (2), else the skin (0) — the native atlas's
        /// part_rect, and RipeRegion in RipeAgeing.hlsl, in the same float arithmetic.</summary>
        public static int RegionOf(int x, int y, int size)
        {
            float u = (x + 0.5f) / size, v = (y + 0.5f) / size;
            if (v >= 0.80f && v <= 1f)
            {
                if (u >= 0.74f && u <= 0.86f) return 1;
                if (u >= 0.88f && u <= 1f) return 2;
            }
            return 0;
        }

        // Channel k of region r shows layer _channels[4 r + k] (-1: none); _dropped: layers that
        // cover texels of a region whose four channels were taken. Made at first use.
        int[] _channels;
        bool _dropped;
        int[] _droppedLayers;
        byte[] _regions; // the region of each texel, row-major

        void AssignChannels()
        {
            if (_channels != null) return;
            int n = Size * Size;
            var regions = new byte[n];
            for (int y = 0; y < Size; y++)
                for (int x = 0; x < Size; x++) regions[y * Size + x] = (byte)RegionOf(x, y, Size);
            var channels = new int[MaxShaderLayers * ShaderRegions];
            for (int i = 0; i < channels.Length; i++) channels[i] = -1;
            var used = new int[ShaderRegions];
            var layer = new float[n];
            bool dropped = false;
            var droppedLayers = new System.Collections.Generic.List<int>();
            fixed (float* l = layer)
            {
                for (int k = 0; k < LayerCount; k++)
                {
                    CopyArrivalDays(k, l, n);
                    var seen = new bool[ShaderRegions];
                    for (int i = 0; i < n; i++)
                        if (!float.IsPositiveInfinity(l[i])) seen[regions[i]] = true;
                    for (int r = 0; r < ShaderRegions; r++)
                    {
                        if (!seen[r]) continue;
                        if (used[r] < MaxShaderLayers) channels[MaxShaderLayers * r + used[r]++] = k;
                        else
                        {
                            dropped = true;
                            if (!droppedLayers.Contains(k)) droppedLayers.Add(k);
                        }
                    }
                }
            }
            _regions = regions;
            _dropped = dropped;
            _droppedLayers = droppedLayers.ToArray();
            _channels = channels;
        }

        /// <summary>The layer (p-system index) channel <paramref name="channel"/> of region
        /// <paramref name="region"/> shows in the shaders' maps, or -1.</summary>
        public int ShaderLayer(int region, int channel)
        {
            if (region < 0 || region >= ShaderRegions) throw new ArgumentOutOfRangeException("region", region, "regions are 0 to " + (ShaderRegions - 1));
            if (channel < 0 || channel >= MaxShaderLayers) throw new ArgumentOutOfRangeException("channel", channel, "channels are 0 to " + (MaxShaderLayers - 1));
            AssignChannels();
            return _channels[MaxShaderLayers * region + channel];
        }

        /// <summary>Whether the baked shaders composite every layer this bake ever shows (no region
        /// has more than four), so their composite equals the CPU's.</summary>
        public bool ShaderShowsEveryLayer
        {
            get { AssignChannels(); return !_dropped; }
        }

        /// <summary>The layers (bake layer indices, ascending: the preset's p-systems, then a
        /// recorded session's layers) that cover texels of a region whose
        /// four channels earlier layers took, so the baked shaders do not show them there (empty
        /// when <see cref="ShaderShowsEveryLayer"/>). A bruise recorded into a bake
        /// (<see cref="FromManager"/>) on a species with four skin p-systems is one.</summary>
        public int[] ShaderDroppedLayers()
        {
            AssignChannels();
            return (int[])_droppedLayers.Clone();
        }

        /// <summary>The skin's channel count (the shaders' time.w).</summary>
        public int ShaderSkinLayers
        {
            get
            {
                int c = 0;
                while (c < MaxShaderLayers && ShaderLayer(0, c) >= 0) c++;
                return c;
            }
        }

        /// <summary>The skin channels' ramp lengths in days (the shaders' _RipeRampDays; 1 for an
        /// unused channel); the part regions read theirs from the ramp texture.</summary>
        public float[] ShaderSkinRampDays()
        {
            var d = new float[MaxShaderLayers];
            for (int k = 0; k < MaxShaderLayers; k++)
            {
                int layer = ShaderLayer(0, k);
                d[k] = layer >= 0 ? RampDays(layer) : 1f;
            }
            return d;
        }

        /// <summary>Quantised time meaning "never" in the u16 maps.</summary>
        public const ushort Never = 65535;

        internal readonly BakeHandle Handle = new BakeHandle();

        private AgeingBake() { }

        /// <summary>Bakes item <paramref name="seed"/> of <paramref name="preset"/> at
        /// <paramref name="size"/>² texels (the whole run, once).</summary>
        public static AgeingBake Create(Preset preset, ulong seed, int size)
        {
            if (preset == null) throw new ArgumentNullException("preset");
            if (size <= 0) throw new ArgumentOutOfRangeException("size", size, "a texture size is positive");
            var bake = new AgeingBake();
            RipeBake handle;
            using (var use = preset.Handle.Use("Preset"))
                NativeCall.Check(NativeMethods.ripe_bake_new(new RipePreset { id = use.Id }, seed, (uint)size, &handle));
            bake.Handle.Adopt(handle.id);
            bake.ReadInfo();
            return bake;
        }

        /// <summary>Bakes item <paramref name="seed"/> from its species' shared preparation (the
        /// same bytes as <see cref="Create(Preset, ulong, int)"/> at the preparation's size).</summary>
        public static AgeingBake Create(AgeingPreparation prep, ulong seed)
        {
            if (prep == null) throw new ArgumentNullException("prep");
            var bake = new AgeingBake();
            RipeBake handle;
            using (var use = prep.Handle.Use("AgeingPreparation"))
                NativeCall.Check(NativeMethods.ripe_bake_new_from_prep(new RipeAgeingPrep { id = use.Id }, seed, &handle));
            bake.Handle.Adopt(handle.id);
            bake.ReadInfo();
            return bake;
        }

        /// <summary>Bakes item <paramref name="seed"/> from its species' shared preparation, as
        /// <see cref="Create(AgeingPreparation, ulong)"/> (the same bytes), reporting progress:
        /// <paramref name="progress"/>(done, total) is called on this thread (never on a native
        /// worker) with the simulation steps finished, first with done = 0 and last with done =
        /// total; returning false cancels, and the call throws OperationCanceledException soon
        /// after (within one step). An exception thrown by <paramref name="progress"/> cancels the
        /// bake and is rethrown here. A bake's time is nearly all in its steps (tens of milliseconds
        /// in all at 512², about 90 s at 4096² for 100 steps), so an editor can show a cancellable
        /// progress bar.</summary>
        public static AgeingBake Create(AgeingPreparation prep, ulong seed, Func<int, int, bool> progress)
        {
            if (prep == null) throw new ArgumentNullException("prep");
            if (progress == null) throw new ArgumentNullException("progress");
            var state = new ProgressState { Callback = progress };
            var pin = System.Runtime.InteropServices.GCHandle.Alloc(state);
            var bake = new AgeingBake();
            RipeBake handle;
            RipeStatus status;
            try
            {
                using (var use = prep.Handle.Use("AgeingPreparation"))
                    status = NativeMethods.ripe_bake_new_from_prep_with_progress(new RipeAgeingPrep { id = use.Id }, seed,
                        ProgressPointer, (void*)System.Runtime.InteropServices.GCHandle.ToIntPtr(pin), &handle);
            }
            finally
            {
                pin.Free();
            }
            if (state.Error != null)
                System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(state.Error).Throw();
            if (status == RipeStatus.Cancelled)
                throw new OperationCanceledException("the bake of item " + seed + " was cancelled by its progress callback");
            NativeCall.Check(status);
            bake.Handle.Adopt(handle.id);
            bake.ReadInfo();
            return bake;
        }

        /// <summary>Bakes one generated item, <paramref name="mesh"/> (its LOD 0), from its
        /// species' shared preparation (ripe_bake_new_for_item): where the item's spawned
        /// branches (a growth, a twin, a tomato's lobe, a carrot's fork) join its body, their
        /// slots of the base texture wear the body's skin at that place, and its spots land on
        /// its own skin only (so an item without a branch differs from
        /// <see cref="Create(AgeingPreparation, ulong)"/>'s bytes, a species' run with no mesh).
        /// The bake equals a live <see cref="AgeingManager(AgeingPreparation, ProduceMesh, ulong)"/>
        /// of the same item at the same time, byte for byte. <paramref name="mesh"/> may be
        /// disposed after.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="prep"/> or <paramref name="mesh"/> is null (named).</exception>
        /// <exception cref="ObjectDisposedException">The preparation or the mesh is disposed (named by its type).</exception>
        /// <exception cref="RipeException">InvalidArgument (a mesh of another preset than the
        /// preparation's, or not LOD 0), Limit.</exception>
        public static AgeingBake Create(AgeingPreparation prep, ProduceMesh mesh, ulong seed)
        {
            if (prep == null) throw new ArgumentNullException("prep");
            if (mesh == null) throw new ArgumentNullException("mesh");
            var bake = new AgeingBake();
            RipeBake handle;
            using (var use = prep.Handle.Use("AgeingPreparation"))
            using (var m = mesh.Handle.Use("ProduceMesh"))
                NativeCall.Check(NativeMethods.ripe_bake_new_for_item(new RipeAgeingPrep { id = use.Id },
                    new RipeMesh { id = m.Id }, seed, IntPtr.Zero, null, &handle));
            bake.Handle.Adopt(handle.id);
            bake.ReadInfo();
            return bake;
        }

        private sealed class ProgressState
        {
            public Func<int, int, bool> Callback;
            public Exception Error;
        }

        [System.Runtime.InteropServices.UnmanagedFunctionPointer(System.Runtime.InteropServices.CallingConvention.Cdecl)]
        private delegate byte NativeProgress(IntPtr userData, uint done, uint total);

        // Kept in a static field so the delegate outlives every native call that holds its pointer.
        private static readonly NativeProgress ProgressDelegate = OnProgress;
        private static readonly IntPtr ProgressPointer = System.Runtime.InteropServices.Marshal.GetFunctionPointerForDelegate(ProgressDelegate);

        [MonoPInvokeCallback(typeof(NativeProgress))]
        private static byte OnProgress(IntPtr userData, uint done, uint total)
        {
            var state = (ProgressState)System.Runtime.InteropServices.GCHandle.FromIntPtr(userData).Target;
            try
            {
                return state.Callback(checked((int)done), checked((int)total)) ? (byte)1 : (byte)0;
            }
            catch (Exception e)
            {
                // Never let an exception unwind into native code: keep it, cancel, rethrow above.
                state.Error = e;
                return 0;
            }
        }

        /// <summary>Bakes the run of a live manager, with the seeds (bruises) it was given so far.</summary>
        public static AgeingBake FromManager(AgeingManager manager)
        {
            if (manager == null) throw new ArgumentNullException("manager");
            var bake = new AgeingBake();
            RipeBake handle;
            using (var use = manager.Handle.Use("AgeingManager"))
                NativeCall.Check(NativeMethods.ripe_bake_from_ageing(new RipeAgeing { id = use.Id }, &handle));
            bake.Handle.Adopt(handle.id);
            bake.ReadInfo();
            return bake;
        }

        private void ReadInfo()
        {
            RipeAgeingInfo info;
            using (var use = Handle.Use("AgeingBake"))
                NativeCall.Check(NativeMethods.ripe_bake_info(new RipeBake { id = use.Id }, &info));
            Size = (int)info.size;
            LayerCount = (int)info.psystem_count;
            StartDay = info.start_days;
            EndDay = info.end_days;
            TimeStep = info.time_step_days;
            TimeQuantum = info.time_quantum_days;
            HeightScaleMm = info.height_scale_mm;
            // Each layer's ramp once: RGBA8 colour and opacity, heights in mm, and its length in days.
            _rampDays = new float[LayerCount];
            _rampRoughness = new float[LayerCount];
            _ramps = new float[LayerCount][];
            var rgba = new byte[4 * RampLength];
            var mm = new float[RampLength];
            for (int k = 0; k < LayerCount; k++)
            {
                float d;
                fixed (byte* c = rgba)
                fixed (float* h = mm)
                using (var use = Handle.Use("AgeingBake"))
                    NativeCall.Check(NativeMethods.ripe_bake_copy_ramp(new RipeBake { id = use.Id }, (uint)k, c, NativeCall.Size(rgba.Length), h, NativeCall.Size(mm.Length), &d));
                _rampDays[k] = d;
                float rough;
                using (var use = Handle.Use("AgeingBake"))
                    NativeCall.Check(NativeMethods.ripe_bake_ramp_roughness(new RipeBake { id = use.Id }, (uint)k, &rough));
                _rampRoughness[k] = rough;
                var table = new float[5 * RampLength];
                for (int i = 0; i < RampLength; i++)
                {
                    table[5 * i + 0] = rgba[4 * i];
                    table[5 * i + 1] = rgba[4 * i + 1];
                    table[5 * i + 2] = rgba[4 * i + 2];
                    table[5 * i + 3] = rgba[4 * i + 3] / 255f;
                    // Height-map units: full scale (32767) is HeightScaleMm millimetres.
                    table[5 * i + 4] = HeightScaleMm > 0 ? mm[i] / HeightScaleMm * 32767f : 0f;
                }
                _ramps[k] = table;
            }
        }

        private float[][] _ramps;
        private float[] _rampDays;
        private float[] _rampRoughness;

        /// <summary>Layer <paramref name="layer"/>'s perceptual roughness (0–1) on the texels it
        /// covers, blended as its colour; negative when the layer leaves the gloss as it is. The
        /// base roughness is in the base albedo's alpha, as smoothness (1 − roughness).</summary>
        public float RampRoughness(int layer)
        {
            if (Handle.IsClosed) throw new ObjectDisposedException("AgeingBake");
            if (layer < 0 || layer >= LayerCount) throw new ArgumentOutOfRangeException("layer", layer, "the bake has " + LayerCount + " layers");
            return _rampRoughness[layer];
        }

        /// <summary>Copies the skin's relief before any ageing (Size² values, the height map's
        /// encoding: 32768 = undisplaced): the baked shaders' _RipeHeight, where composites start.</summary>
        public void CopyBaseHeight(ushort* destination, int capacity)
        {
            using (var use = Handle.Use("AgeingBake"))
                NativeCall.Check(NativeMethods.ripe_bake_copy_base_height(new RipeBake { id = use.Id }, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Texture edge in texels.</summary>
        public int Size { get; private set; }
        /// <summary>P-system layers, bottom first.</summary>
        public int LayerCount { get; private set; }
        /// <summary>Entries of each maturation ramp: RIPE_RAMP_LEN of bindings/ripe.h, as the
        /// generated NativeMethods carries it.</summary>
        public const int RampEntries = (int)NativeMethods.RIPE_RAMP_LEN;

        /// <summary>Entries of each maturation ramp (RampEntries).</summary>
        public int RampLength { get { return RampEntries; } }
        /// <summary>Simulation start, in days.</summary>
        public float StartDay { get; private set; }
        /// <summary>Simulation end, in days.</summary>
        public float EndDay { get; private set; }
        /// <summary>The live simulation's fixed step, in days.</summary>
        public float TimeStep { get; private set; }
        /// <summary>Days per step of the quantised u16 maps.</summary>
        public float TimeQuantum { get; private set; }
        /// <summary>Millimetres of displacement at the height map's full scale.</summary>
        public float HeightScaleMm { get; private set; }

        /// <summary>Layer <paramref name="layer"/>'s ramp length in days (age at its last key).</summary>
        public float RampDays(int layer)
        {
            if (Handle.IsClosed) throw new ObjectDisposedException("AgeingBake");
            return _rampDays[layer];
        }

        /// <summary>The texture at <paramref name="day"/> (clamped to the run): albedo RGBA8 and
        /// height, the same bytes a live manager shows at that day.</summary>
        public void Composite(double day, byte* albedo, int albedoCapacity, ushort* height, int heightCapacity)
        {
            using (var use = Handle.Use("AgeingBake"))
                NativeCall.Check(NativeMethods.ripe_bake_composite(new RipeBake { id = use.Id }, (float)day,
                    albedo, NativeCall.Size(albedoCapacity), height, NativeCall.Size(heightCapacity), null, UIntPtr.Zero));
        }

        /// <summary>Composite into new arrays.</summary>
        public void Composite(double day, out byte[] albedo, out ushort[] height)
        {
            albedo = new byte[4 * Size * Size];
            height = new ushort[Size * Size];
            fixed (byte* a = albedo)
            fixed (ushort* h = height)
                Composite(day, a, albedo.Length, h, height.Length);
        }

        /// <summary>Copies the base texture (RGBA8, Size² texels).</summary>
        public void CopyBase(byte* destination, int capacity)
        {
            using (var use = Handle.Use("AgeingBake"))
                NativeCall.Check(NativeMethods.ripe_bake_copy_base_albedo(new RipeBake { id = use.Id }, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Copies layer <paramref name="layer"/>'s quantised arrival times (Size² values:
        /// round((t − StartDay) / TimeQuantum), Never = not covered).</summary>
        public void CopyArrival(int layer, ushort* destination, int capacity)
        {
            using (var use = Handle.Use("AgeingBake"))
                NativeCall.Check(NativeMethods.ripe_bake_copy_arrival_u16(new RipeBake { id = use.Id }, (uint)layer, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Copies layer <paramref name="layer"/>'s quantised departure times (Never = stays;
        /// filled with Never first, as CopyDepartureDays).</summary>
        public void CopyDeparture(int layer, ushort* destination, int capacity)
        {
            int n = Math.Min(capacity, Size * Size);
            for (int i = 0; i < n; i++) destination[i] = Never;
            using (var use = Handle.Use("AgeingBake"))
                NativeCall.Check(NativeMethods.ripe_bake_copy_departure_u16(new RipeBake { id = use.Id }, (uint)layer, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Copies layer <paramref name="layer"/>'s coverage (Size² bytes, 0–255): the share of
        /// each texel its region takes up, multiplying the ramp's opacity where the layer covers the
        /// texel (anti-aliased outlines). 255 everywhere for a layer that keeps no coverage map.</summary>
        public void CopyCoverage(int layer, byte* destination, int capacity)
        {
            using (var use = Handle.Use("AgeingBake"))
                NativeCall.Check(NativeMethods.ripe_bake_copy_coverage_u8(new RipeBake { id = use.Id }, (uint)layer, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Coverage for the shaders' RGBA32 (linear, point-sampled) texture: channel k of a
        /// texel = the coverage of the layer that channel shows in the texel's region
        /// (<see cref="ShaderLayer"/>), 255 for a channel that shows none.</summary>
        public void CopyCoverageRgba8(byte* destination, int capacity)
        {
            int texels = Size * Size;
            if (capacity < 4 * texels) throw new ArgumentException("the destination holds " + capacity + " bytes, " + (4 * texels) + " are needed", "capacity");
            AssignChannels();
            for (int i = 0; i < 4 * texels; i++) destination[i] = 255;
            var layer = new byte[texels];
            fixed (byte* l = layer)
            {
                for (int k = 0; k < LayerCount; k++)
                {
                    if (!ShownInShader(k)) continue;
                    CopyCoverage(k, l, texels);
                    for (int i = 0; i < texels; i++)
                    {
                        int c = ChannelOf(k, _regions[i]);
                        if (c >= 0) destination[4 * i + c] = l[i];
                    }
                }
            }
        }

        bool ShownInShader(int layer)
        {
            foreach (int l in _channels) if (l == layer) return true;
            return false;
        }

        // The channel that shows `layer` in `region`, or -1.
        int ChannelOf(int layer, int region)
        {
            int o = MaxShaderLayers * region;
            for (int c = 0; c < MaxShaderLayers; c++) if (_channels[o + c] == layer) return c;
            return -1;
        }

        /// <summary>Copies layer <paramref name="layer"/>'s ramp: RampLength entries of r, g, b
        /// (0–255), opacity (0–1) and height (height-map units) — 5 floats each — from the
        /// library's RGBA8 and millimetre tables.</summary>
        public void CopyRamp(int layer, float* destination, int capacity)
        {
            if (Handle.IsClosed) throw new ObjectDisposedException("AgeingBake");
            if (layer < 0 || layer >= LayerCount) throw new ArgumentOutOfRangeException("layer", layer, "the bake has " + LayerCount + " layers");
            float[] table = _ramps[layer];
            if (capacity < table.Length) throw new ArgumentException("the destination holds " + capacity + " floats, " + table.Length + " are needed", "capacity");
            for (int i = 0; i < table.Length; i++) destination[i] = table[i];
        }

        /// <summary>Copies layer <paramref name="layer"/>'s arrival days (Size² floats, +∞ = never).</summary>
        public void CopyArrivalDays(int layer, float* destination, int capacity)
        {
            using (var use = Handle.Use("AgeingBake"))
                NativeCall.Check(NativeMethods.ripe_bake_copy_arrival_f32(new RipeBake { id = use.Id }, (uint)layer, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Copies layer <paramref name="layer"/>'s departure days (Size² floats, +∞ = never).
        /// A p-system without a transition has no departure map in the library (which then
        /// writes nothing), so the destination is filled with +∞ first.</summary>
        public void CopyDepartureDays(int layer, float* destination, int capacity)
        {
            int n = Math.Min(capacity, Size * Size);
            for (int i = 0; i < n; i++) destination[i] = float.PositiveInfinity;
            using (var use = Handle.Use("AgeingBake"))
                NativeCall.Check(NativeMethods.ripe_bake_copy_departure_f32(new RipeBake { id = use.Id }, (uint)layer, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Arrival days for a float texture (RGBAFloat, 4 floats a texel): channel k = the
        /// day layer k covers the texel, <see cref="NeverDay"/> when never and for channels past
        /// LayerCount.</summary>
        public void CopyArrivalDays(float* destination, int capacity)
        {
            PackDays(destination, null, capacity, false);
        }

        /// <summary>Departure days (when layer k passes the texel to another p-system), packed as
        /// CopyArrivalDays.</summary>
        public void CopyDepartureDays(float* destination, int capacity)
        {
            PackDays(destination, null, capacity, true);
        }

        /// <summary>Arrival days for the shaders' RGBAHalf texture (half bits, 4 a texel);
        /// never = 65504 (HalfFloat.MaxBits). Half precision keeps days to 1/1024 of their
        /// power of two (about 0.01 day at day 10).</summary>
        public void CopyArrivalHalf(ushort* destination, int capacity)
        {
            PackDays(null, destination, capacity, false);
        }

        /// <summary>Departure days for the shaders' RGBAHalf texture.</summary>
        public void CopyDepartureHalf(ushort* destination, int capacity)
        {
            PackDays(null, destination, capacity, true);
        }

        /// <summary>"Never" in the float textures: a day no run reaches (the shader's test is
        /// day &gt;= 65000, which half precision can still represent).</summary>
        public const float NeverDay = 65504f;

        private void PackDays(float* days, ushort* halves, int capacity, bool departure)
        {
            int texels = Size * Size;
            if (capacity < 4 * texels) throw new ArgumentException("the destination holds " + capacity + " values, " + (4 * texels) + " are needed", "capacity");
            AssignChannels();
            ushort never = HalfFloat.FromSingle(NeverDay);
            for (int i = 0; i < 4 * texels; i++)
            {
                if (days != null) days[i] = NeverDay;
                else halves[i] = never;
            }
            var layer = new float[texels];
            fixed (float* l = layer)
            {
                for (int k = 0; k < LayerCount; k++)
                {
                    if (!ShownInShader(k)) continue;
                    if (departure) CopyDepartureDays(k, l, texels);
                    else CopyArrivalDays(k, l, texels);
                    for (int i = 0; i < texels; i++)
                    {
                        int c = ChannelOf(k, _regions[i]);
                        if (c < 0) continue;
                        float day = l[i] < NeverDay ? l[i] : NeverDay;
                        if (days != null) days[4 * i + c] = day;
                        else halves[4 * i + c] = HalfFloat.FromSingle(day);
                    }
                }
            }
        }

        /// <summary>The shaders' ramp texture: RGBAFloat, RampLength wide, <see cref="RampRows"/>
        /// rows; for channel k of region r (the layer <see cref="ShaderLayer"/> names), row 8 r + 2 k
        /// = the layer's colour (0–1) and opacity, row 8 r + 2 k + 1 = its height in r, the
        /// smoothness it gives (1 − roughness) in g and 1 in b when it sets one (0: the gloss
        /// stays), its ramp length in days in a (the part regions' shaders read it there). Rows of
        /// a channel that shows no layer are 0.</summary>
        public void CopyRampsTexture(float* destination, int capacity)
        {
            int width = RampLength;
            int needed = width * RampRows * 4;
            if (capacity < needed) throw new ArgumentException("the destination holds " + capacity + " floats, " + needed + " are needed", "capacity");
            AssignChannels();
            var ramp = new float[5 * width];
            fixed (float* r = ramp)
            {
                for (int slot = 0; slot < MaxShaderLayers * ShaderRegions; slot++)
                {
                    int k = _channels[slot];
                    bool on = k >= 0;
                    if (on) CopyRamp(k, r, ramp.Length);
                    float days = on ? RampDays(k) : 1f;
                    float* colour = destination + (2 * slot) * width * 4;
                    float* height = destination + (2 * slot + 1) * width * 4;
                    for (int i = 0; i < width; i++)
                    {
                        colour[4 * i + 0] = on ? r[5 * i + 0] / 255f : 0f;
                        colour[4 * i + 1] = on ? r[5 * i + 1] / 255f : 0f;
                        colour[4 * i + 2] = on ? r[5 * i + 2] / 255f : 0f;
                        colour[4 * i + 3] = on ? r[5 * i + 3] : 0f;
                        bool gloss = on && _rampRoughness[k] >= 0f;
                        height[4 * i + 0] = on ? r[5 * i + 4] : 0f;
                        height[4 * i + 1] = gloss ? 1f - _rampRoughness[k] : 0f;
                        height[4 * i + 2] = gloss ? 1f : 0f;
                        height[4 * i + 3] = days;
                    }
                }
            }
        }

        /// <summary>Releases the native bake.</summary>
        public void Dispose()
        {
            Handle.Dispose();
        }
    }

    internal sealed class BakeHandle : NativeHandle
    {
        protected override void Free(ulong id) { NativeMethods.ripe_bake_free(new RipeBake { id = id }); }
    }
}
