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

        /// <summary>Layers the shaders composite (RIPE_MAX_LAYERS in RipeAgeing.hlsl); a preset with
        /// more p-systems shows its first four in baked shader mode (the CPU composite shows all).</summary>
        public const int MaxShaderLayers = 4;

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

        /// <summary>Coverage for the shaders' RGBA32 (linear, point-sampled) texture: channel k = layer
        /// k's coverage, 255 for channels past LayerCount (those layers never cover a texel).</summary>
        public void CopyCoverageRgba8(byte* destination, int capacity)
        {
            int texels = Size * Size;
            if (capacity < 4 * texels) throw new ArgumentException("the destination holds " + capacity + " bytes, " + (4 * texels) + " are needed", "capacity");
            var layer = new byte[texels];
            fixed (byte* l = layer)
            {
                for (int k = 0; k < MaxShaderLayers; k++)
                {
                    if (k < LayerCount) CopyCoverage(k, l, texels);
                    for (int i = 0; i < texels; i++) destination[4 * i + k] = k < LayerCount ? l[i] : (byte)255;
                }
            }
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
            var layer = new float[texels];
            fixed (float* l = layer)
            {
                for (int k = 0; k < MaxShaderLayers; k++)
                {
                    bool on = k < LayerCount;
                    if (on)
                    {
                        if (departure) CopyDepartureDays(k, l, texels);
                        else CopyArrivalDays(k, l, texels);
                    }
                    for (int i = 0; i < texels; i++)
                    {
                        float day = on && l[i] < NeverDay ? l[i] : NeverDay;
                        if (days != null) days[4 * i + k] = day;
                        else halves[4 * i + k] = HalfFloat.FromSingle(day);
                    }
                }
            }
        }

        /// <summary>The shaders' ramp texture: RGBAFloat, RampLength wide, 2 × MaxShaderLayers rows;
        /// row 2k = layer k's colour (0–1) and opacity, row 2k + 1 = its height in r, the smoothness
        /// it gives (1 − roughness) in g and 1 in b when it sets one (0: the gloss stays).</summary>
        public void CopyRampsTexture(float* destination, int capacity)
        {
            int width = RampLength;
            int needed = width * 2 * MaxShaderLayers * 4;
            if (capacity < needed) throw new ArgumentException("the destination holds " + capacity + " floats, " + needed + " are needed", "capacity");
            var ramp = new float[5 * width];
            fixed (float* r = ramp)
            {
                for (int k = 0; k < MaxShaderLayers; k++)
                {
                    if (k < LayerCount) CopyRamp(k, r, ramp.Length);
                    float* colour = destination + (2 * k) * width * 4;
                    float* height = destination + (2 * k + 1) * width * 4;
                    for (int i = 0; i < width; i++)
                    {
                        bool on = k < LayerCount;
                        colour[4 * i + 0] = on ? r[5 * i + 0] / 255f : 0f;
                        colour[4 * i + 1] = on ? r[5 * i + 1] / 255f : 0f;
                        colour[4 * i + 2] = on ? r[5 * i + 2] / 255f : 0f;
                        colour[4 * i + 3] = on ? r[5 * i + 3] : 0f;
                        bool gloss = on && _rampRoughness[k] >= 0f;
                        height[4 * i + 0] = on ? r[5 * i + 4] : 0f;
                        height[4 * i + 1] = gloss ? 1f - _rampRoughness[k] : 0f;
                        height[4 * i + 2] = gloss ? 1f : 0f;
                        height[4 * i + 3] = 0f;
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
