// The ageing of one item's texture, live or baked.
//
// Live: an AgeingManager (made from the species' shared preparation, RipeSession) steps the
// item's p-systems natively to the clock's day (seek when the day jumps or goes back); only the
// tiles that changed go to the GPU (TileUpload: staging tiles and Graphics.CopyTexture). The
// scheduler of the AgeingClock decides when, within its per-frame budget.
// Baked: the bake's arrival-time maps and ramps become textures once; the item's start day goes
// on the item's material once (MaterialBinding: no property block, so URP's SRP Batcher keeps
// working); the shader reads the scene's day from a global property the clock sets once a frame. No CPU work per item per frame, no native call per frame.
// Baked from assets: a layout's bake (BakedVariant) supplies those textures and values, made in
// the editor by the same native calls; the material values are the same and nothing is native.
// Hybrid: baked as above, plus what the session adds (bruises) on the clock's LiveShelfDriver:
// native worker threads composite the bruised tiles over the bake, and only those 32 × 32 tiles
// are uploaded into a session overlay (albedo, height, and a mask of one texel per tile) that the
// baked shader shows instead of its own composite where the mask is set.

using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using UnityEngine;

namespace Ripe
{
    /// <summary>Ages an item's albedo and height textures, live or baked.</summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("Ripe/Ageing Surface")]
    public sealed partial class AgeingSurface : MonoBehaviour, ILiveAgeingItem
    {
        /// <summary>Albedo texture property.</summary>
        public static readonly int AlbedoProperty = Shader.PropertyToID("_RipeAlbedo");
        /// <summary>Height texture property.</summary>
        public static readonly int HeightProperty = Shader.PropertyToID("_RipeHeight");
        /// <summary>Baked arrival-time texture property.</summary>
        public static readonly int ArrivalProperty = Shader.PropertyToID("_RipeArrival");
        /// <summary>Baked departure-time texture property.</summary>
        public static readonly int DepartureProperty = Shader.PropertyToID("_RipeDeparture");
        /// <summary>The baked shaders' coverage map (RGBA32, channel k = layer k's coverage).</summary>
        public static readonly int CoverageProperty = Shader.PropertyToID("_RipeCoverage");
        /// <summary>Baked time axis (start day, 1 when a departure map is bound else 0, end day, layer count).</summary>
        public static readonly int TimeProperty = Shader.PropertyToID("_RipeTime");
        /// <summary>Height map full scale in millimetres.</summary>
        public static readonly int HeightScaleProperty = Shader.PropertyToID("_RipeHeightScaleMm");
        /// <summary>Baked ramps texture property.</summary>
        public static readonly int RampProperty = Shader.PropertyToID("_RipeRamps");
        /// <summary>Baked per-layer ramp lengths in days (vector).</summary>
        public static readonly int RampDaysProperty = Shader.PropertyToID("_RipeRampDays");
        /// <summary>The item's start day, on the item's material (MaterialBinding).</summary>
        public static readonly int StartDayProperty = Shader.PropertyToID("_RipeStartDay");
        /// <summary>Hybrid mode: session tiles' albedo (RGBA32, raw sRGB bytes as the baked base).</summary>
        public static readonly int SessionAlbedoProperty = Shader.PropertyToID("_RipeSessionAlbedo");
        /// <summary>Hybrid mode: session tiles' height (the live height map's format and encoding).</summary>
        public static readonly int SessionHeightProperty = Shader.PropertyToID("_RipeSessionHeight");
        /// <summary>Hybrid mode: one texel per 32 × 32 tile, red 1 where the overlay holds a session tile.</summary>
        public static readonly int SessionMaskProperty = Shader.PropertyToID("_RipeSessionMask");

        /// <summary>Edge of a session tile in texels.</summary>
        public const int SessionTileEdge = 32;

        AgeingMode _mode;
        float _startDay;
        AgeingManager _manager;
        AgeingBake _bake;
        Texture2D _albedo, _height, _arrival, _departure, _coverage, _ramps;
        Texture2D _sessionAlbedo, _sessionHeight, _sessionMask;
        bool _shelfRegistered;
        Renderer[] _renderers;
        bool _texturesFromAssets; // a layout's baked textures: shared assets, never destroyed here
        double _shownDay = -1;
        LiveAgeingTracker _tracker;
        AgeingClock _clock;
        LiveMips _mips; // live albedo and height mip state; null without mips

        /// <summary>The mode the surface runs in.</summary>
        public AgeingMode Mode { get { return _mode; } }

        /// <summary>The simulated day the texture shows (live and frozen modes).</summary>
        public double ShownDay { get { return _shownDay; } }

        /// <summary>The albedo texture (live and frozen modes; base texture in baked mode).</summary>
        public Texture2D Albedo { get { return _albedo; } }

        /// <summary>Sets up textures for an item; called by ProduceItem.Build.</summary>
        public void Initialise(Preset preset, ulong seed, int size, float startDay, AgeingMode mode, Renderer[] renderers)
        {
            Initialise(preset, seed, size, startDay, mode, renderers, null);
        }

        /// <summary>As <see cref="Initialise(Preset, ulong, int, float, AgeingMode, Renderer[])"/>,
        /// with the item's native ageing object made beforehand (a spawner makes a shelf's on worker
        /// threads): an <see cref="AgeingManager"/> in live and frozen mode, an <see cref="AgeingBake"/>
        /// in baked mode, of this seed and size; the surface takes ownership. Null: made here.</summary>
        public void Initialise(Preset preset, ulong seed, int size, float startDay, AgeingMode mode, Renderer[] renderers, System.IDisposable premade)
        {
            Initialise(preset, seed, size, startDay, mode, renderers, premade, null);
        }

        /// <summary>As <see cref="Initialise(Preset, ulong, int, float, AgeingMode, Renderer[], System.IDisposable)"/>
        /// for the generated item <paramref name="item"/> (its LOD 0): an ageing object
        /// made here is the item's own (<see cref="AgeingBake.Create(AgeingPreparation, ProduceMesh, ulong)"/>,
        /// <see cref="AgeingManager(AgeingPreparation, ProduceMesh, ulong)"/>), whose spawned branches wear
        /// the body's skin where they join it and whose spots land on its own skin. Null: the species'
        /// run, as the overload without it. The caller keeps <paramref name="item"/>; it is read here
        /// only.</summary>
        public void Initialise(Preset preset, ulong seed, int size, float startDay, AgeingMode mode, Renderer[] renderers, System.IDisposable premade, ProduceMesh item)
        {
            // A spawn's bake may come with its base's ASTC blocks, encoded on the worker that made
            // it (BakeWithAstcBase): the surface takes the bake and only loads the blocks.
            byte[] astcBase = null;
            var withBase = premade as BakeWithAstcBase;
            if (withBase != null)
            {
                astcBase = withBase.AstcBase;
                premade = withBase.TakeBake();
            }
            // The surface owns premade on every path: one this mode cannot use (a bake handed to a
            // live surface) is disposed, and a failure releases whatever was set up.
            try
            {
                InitialiseOwned(preset, seed, size, startDay, mode, renderers, premade, astcBase, item);
            }
            catch
            {
                Release(); // frees premade too where it was kept
                if (premade != null) premade.Dispose(); // (Dispose is idempotent)
                throw;
            }
            if (premade != null && !ReferenceEquals(premade, _manager) && !ReferenceEquals(premade, _bake)) premade.Dispose();
        }

        // item: the generated item (its LOD 0) an ageing object made here is built for; null: the
        // species' run.
        unsafe void InitialiseOwned(Preset preset, ulong seed, int size, float startDay, AgeingMode mode, Renderer[] renderers, System.IDisposable premade, byte[] astcBase, ProduceMesh item)
        {
            Release();
            _mode = mode;
            _startDay = startDay;
            _renderers = renderers;
            if (mode == AgeingMode.Baked || mode == AgeingMode.Hybrid)
            {
                _bake = premade as AgeingBake ?? (item != null
                    ? AgeingBake.Create(RipeSession.Preparation(preset, size), item, seed)
                    : AgeingBake.Create(RipeSession.Preparation(preset, size), seed));
                // The shaders composite four layers a region: say so when this bake has more.
                if (!_bake.ShaderShowsEveryLayer)
                    Debug.LogWarning("Ripe: " + name + "'s bake covers some atlas region with more than four layers; layer(s) "
                        + string.Join(", ", System.Array.ConvertAll(_bake.ShaderDroppedLayers(), i => i.ToString())) + " are not shown by the baked shaders (layers from the preset's p-system count on are a recorded session's; live mode shows every layer)", this);
                // The base is kept as raw sRGB bytes (linear texture): the shader blends as the CPU does.
                // At a power-of-two size it has its whole mip chain, made as the live chains are
                // (TileUpload.WriteStaticLevels: the colour averaged in linear light), trilinear.
                bool mips = MipFilter.LevelCount(size) > 1;
                // The base never changes in baked mode: BC-compressed where the device samples BC
                // (desktop; a quarter of the memory; every mip level); else ASTC 6 × 6 by the
                // native encoder where the device samples ASTC (Android, iOS: 3.56 bits a texel,
                // every level; Unity's runtime Compress has no ASTC), its blocks encoded on a
                // spawn's worker when they come with the bake; and the CPU copies of every baked
                // map freed.
                if (astcBase != null && BaseIsRuntimeAstc(size))
                {
                    _albedo = NewTexture(size, size, TextureFormat.ASTC_6x6, true, "base", mips);
                    LoadBlocks(_albedo, astcBase, size);
                }
                else
                {
                    _albedo = NewTexture(size, size, TextureFormat.RGBA32, true, "base", mips);
                    NativeArray<byte> basePixels = _albedo.GetPixelData<byte>(0);
                    _bake.CopyBase((byte*)basePixels.GetUnsafePtr(), basePixels.Length);
                    if (mips) TileUpload.WriteStaticLevels(_albedo, null, null);
                    if (size % 4 == 0 && SystemInfo.SupportsTextureFormat(TextureFormat.DXT5)) _albedo.Compress(true);
                    else if (SystemInfo.SupportsTextureFormat(TextureFormat.ASTC_6x6)) ReplaceWithAstc(ref _albedo, size, mips);
                }
                _albedo.Apply(false, true);
                _arrival = NewTexture(size, size, TextureFormat.RGBAHalf, true, "arrival days");
                NativeArray<ushort> arrival = _arrival.GetPixelData<ushort>(0);
                _bake.CopyArrivalHalf((ushort*)arrival.GetUnsafePtr(), arrival.Length);
                _arrival.filterMode = FilterMode.Point;
                _arrival.Apply(false, true);
                _departure = NewTexture(size, size, TextureFormat.RGBAHalf, true, "departure days");
                NativeArray<ushort> departure = _departure.GetPixelData<ushort>(0);
                _bake.CopyDepartureHalf((ushort*)departure.GetUnsafePtr(), departure.Length);
                _departure.filterMode = FilterMode.Point;
                _departure.Apply(false, true);
                _coverage = NewTexture(size, size, TextureFormat.RGBA32, true, "coverage");
                NativeArray<byte> coverage = _coverage.GetPixelData<byte>(0);
                _bake.CopyCoverageRgba8((byte*)coverage.GetUnsafePtr(), coverage.Length);
                _coverage.filterMode = FilterMode.Point;
                _coverage.Apply(false, true);
                _ramps = NewTexture(_bake.RampLength, AgeingBake.RampRows, TextureFormat.RGBAFloat, true, "ramps");
                NativeArray<float> ramps = _ramps.GetPixelData<float>(0);
                _bake.CopyRampsTexture((float*)ramps.GetUnsafePtr(), ramps.Length);
                _ramps.filterMode = FilterMode.Point;
                _ramps.Apply(false, true);
                MaterialBinding.Baked(renderers, _albedo, _arrival, _departure, _coverage, _ramps,
                    new Vector4(_bake.StartDay, 1f, _bake.EndDay, _bake.ShaderSkinLayers),
                    RampDays(_bake), _bake.HeightScaleMm, startDay);
                BindBaseRelief(size, renderers);
                if (mode == AgeingMode.Hybrid) RegisterHybrid();
                return;
            }
            _manager = premade as AgeingManager ?? (item != null
                ? new AgeingManager(RipeSession.Preparation(preset, size), item, seed)
                : new AgeingManager(RipeSession.Preparation(preset, size), seed));
            if (_manager.Size != size)
                throw new System.ArgumentException("the premade manager is " + _manager.Size + "² texels, the item's texture " + size + "²", "premade");
            _tracker = new LiveAgeingTracker(startDay, _manager.StartDay, _manager.EndDay, _manager.TimeStep);
            // Live albedo (colour and smoothness) and height (the shader's normals) with full mip
            // chains at power-of-two sizes, trilinear: far items neither shimmer nor sparkle. The
            // uploads keep every level current (TileUpload, LiveMips).
            _mips = MipFilter.LevelCount(size) > 1 ? new LiveMips(size) : null;
            _albedo = NewTexture(size, size, TextureFormat.RGBA32, false, "albedo", _mips != null);
            _height = NewTexture(size, size, TileUpload.HeightFormat(), true, "height", _mips != null);
            MaterialBinding.Live(renderers, _albedo, _height, _manager.HeightScaleMm, startDay);
            // The first upload is the whole texture at the item's day (its start day when frozen).
            if (mode == AgeingMode.Live) Register();
            AgeingClock clock = _clock != null ? _clock : AgeingClock.Active;
            SeekAndUploadAll(mode == AgeingMode.Live && clock != null ? clock.Day : 0);
        }

        /// <summary>Sets up baked-mode ageing from a layout's baked textures (see
        /// <c>BakedVariant</c>): the same material values as <see cref="Initialise"/> sets in baked
        /// mode, with no native call. The textures are assets shared by every item of that
        /// stimulus; <see cref="Release"/> leaves them alone.</summary>
        public void InitialiseFromBake(BakedVariant bake, float startDay, Renderer[] renderers)
        {
            if (bake == null) throw new System.ArgumentNullException("bake");
            if (bake.Albedo == null || bake.Arrival == null || bake.Departure == null || bake.Coverage == null || bake.Ramps == null)
                throw new System.ArgumentException("the bake has no ageing maps (base, arrival, departure, coverage and ramps are all needed)", "bake");
            Release();
            _mode = AgeingMode.Baked;
            _startDay = startDay;
            _renderers = renderers;
            _texturesFromAssets = true;
            _albedo = bake.Albedo;
            _arrival = bake.Arrival;
            _departure = bake.Departure;
            _coverage = bake.Coverage;
            _ramps = bake.Ramps;
            MaterialBinding.Baked(renderers, _albedo, _arrival, _departure, _coverage, _ramps, bake.Time, bake.RampDays, bake.HeightScaleMm, startDay);
            if (bake.Relief != null) MaterialBinding.BakedRelief(renderers, bake.Relief);
        }

        /// <summary>Seeds the preset's bruise p-system at (u, v) with a radius in metres on the
        /// surface; false in baked or frozen mode (a bake is a fixed recording) and where (u, v) lies on no ageing chart (a stalk or sepal).</summary>
        public bool StartBruise(float u, float v, float radius)
        {
            if (_mode == AgeingMode.Hybrid)
                return _shelfRegistered && _clock != null && _clock.Shelves.Seed(this, u, v, radius);
            if (_mode != AgeingMode.Live || _manager == null) return false;
            try
            {
                _manager.SeedParticles(AgeingManager.BruisePSystem, u, v, radius);
            }
            catch (RipeException e)
            {
                // (u, v) on no ageing chart: a part (stalk, sepal) was squeezed, not the skin.
                if (e.Error != RipeError.InvalidArgument) throw;
                return false;
            }
            _tracker.Invalidate(); // show it at the next update
            return true;
        }

        int Jumps { get { return _clock != null ? _clock.Timeline.JumpCount : 0; } }

        /// <inheritdoc />
        public bool NeedsUpdate(double sceneDay)
        {
            return _manager != null && _tracker.NeedsUpdate(sceneDay, Jumps);
        }

        /// <inheritdoc />
        public void UpdateTo(double sceneDay)
        {
            bool seek;
            double argument;
            _tracker.Plan(sceneDay, Jumps, out seek, out argument);
            if (seek) _manager.Seek(argument);
            else _manager.Step(argument);
            _shownDay = _tracker.Day;
            UploadChanged();
        }

        /// <summary>Frees the native objects and textures.</summary>
        public void Release()
        {
            Unregister();
            UnregisterHybrid();
            _clock = null;
            if (_manager != null) { _manager.Dispose(); _manager = null; }
            if (_bake != null) { _bake.Dispose(); _bake = null; }
            if (_texturesFromAssets)
            {
                _albedo = _arrival = _departure = _coverage = _ramps = null;
                _texturesFromAssets = false;
            }
            DestroyTexture(ref _albedo);
            DestroyTexture(ref _height);
            DestroyTexture(ref _arrival);
            DestroyTexture(ref _departure);
            DestroyTexture(ref _coverage);
            DestroyTexture(ref _ramps);
            DestroyTexture(ref _sessionAlbedo);
            DestroyTexture(ref _sessionHeight);
            DestroyTexture(ref _sessionMask);
            _shownDay = -1;
            _tracker = null;
            _mips = null;
        }

        // The scene day a new surface first shows (Initialise): the active clock's day in live
        // mode, else 0 (a frozen item shows its start day).
        internal static double FirstSceneDay(AgeingMode mode)
        {
            AgeingClock clock = AgeingClock.Active;
            return mode == AgeingMode.Live && clock != null ? clock.Day : 0;
        }

        // Seeks a new manager to the day that a surface of this start day first shows at sceneDay,
        // as SeekAndUploadAll does (the same tracker arithmetic). A spawner's worker threads run it,
        // so the surface's own seek finds the manager there and runs no step on the main thread.
        // No Unity object is touched: any thread, for a manager no other thread uses.
        internal static void SeekToFirstDay(AgeingManager manager, float startDay, double sceneDay)
        {
            var tracker = new LiveAgeingTracker(startDay, manager.StartDay, manager.EndDay, manager.TimeStep);
            bool seek;
            double argument;
            tracker.Plan(sceneDay, 0, out seek, out argument);
            manager.Seek(tracker.Day);
        }

        unsafe void SeekAndUploadAll(double sceneDay)
        {
            bool seek;
            double day;
            _tracker.Plan(sceneDay, Jumps, out seek, out day);
            _manager.Seek(_tracker.Day);
            _shownDay = _tracker.Day;
            TileUpload.UploadAll(_manager, _albedo, _height, _mips);
            _manager.TakeChanged();
        }

        void UploadChanged()
        {
            // Only the tiles of the changed rectangles go to the GPU, one rectangle per atlas
            // chart (a bruise at a cap cut changes the band and the cap, not the atlas between).
            if (_changed == null || _changed.Length < _manager.MaxChangedRects) _changed = new PixelRect[_manager.MaxChangedRects];
            int n = _manager.TakeChangedRects(_changed);
            TileUpload.UploadRects(_manager, _changed, n, _albedo, _height, _mips);
        }

        PixelRect[] _changed; // made at the first upload, kept (no per-frame allocation)

        // Baked mode: the skin's relief before any ageing, which the baked composite starts from.
        unsafe void BindBaseRelief(int size, Renderer[] renderers)
        {
            var relief = new ushort[size * size];
            fixed (ushort* r = relief) _bake.CopyBaseHeight(r, relief.Length);
            // With its mip chain at a power-of-two size, as the base albedo (trilinear).
            bool mips = MipFilter.LevelCount(size) > 1;
            _height = NewTexture(size, size, TileUpload.HeightFormat(), true, "base relief", mips);
            TileUpload.WriteHeightTexture(relief, _height);
            if (mips) TileUpload.WriteStaticLevels(null, relief, _height);
            _height.Apply(false, true);
            MaterialBinding.BakedRelief(renderers, _height);
        }

        /// <summary>The height texture (live and frozen modes; the base relief in baked mode): R16,
        /// or RHalf / RFloat where the device lacks R16.</summary>
        public Texture2D HeightMap { get { return _height; } }

        static Vector4 RampDays(AgeingBake bake)
        {
            float[] d = bake.ShaderSkinRampDays();
            return new Vector4(d[0], d[1], d[2], d[3]);
        }

        /// <summary>Whether a baked base of <paramref name="size"/>² becomes ASTC 6 × 6 by the
        /// native encoder on this device: no BC (DXT5) for it, ASTC 6 × 6 sampled. Main thread
        /// (SystemInfo); a spawner asks before its workers encode.</summary>
        internal static bool BaseIsRuntimeAstc(int size)
        {
            return !(size % 4 == 0 && SystemInfo.SupportsTextureFormat(TextureFormat.DXT5)) && SystemInfo.SupportsTextureFormat(TextureFormat.ASTC_6x6);
        }

        // Loads a whole chain of ASTC blocks into a new ASTC_6x6 texture (readable until Apply).
        static unsafe void LoadBlocks(Texture2D astc, byte[] blocks, int size)
        {
            int want = AstcEncoder.ChainLength(size, astc.mipmapCount);
            if (blocks.Length != want)
                throw new System.ArgumentException(blocks.Length + " bytes of ASTC blocks for a " + size + "² base of " + astc.mipmapCount + " levels, which takes " + want, "blocks");
            fixed (byte* o = blocks) astc.LoadRawTextureData((System.IntPtr)o, blocks.Length);
        }

        /// <summary>Replaces a square RGBA32 texture (every mip level written) by an ASTC 6 × 6
        /// copy of the same levels, encoded natively on this thread (<see cref="AstcEncoder"/>,
        /// about 80 ms of one core at 512² on a desktop x86-64, about a third more with the mips;
        /// a spawn encodes on its workers instead, <see cref="AstcEncoder.EncodeBakeBase"/>), and destroys
        /// the RGBA32 one. The copy stays readable until the caller's Apply.</summary>
        static unsafe void ReplaceWithAstc(ref Texture2D rgba, int size, bool mips)
        {
            int levels = rgba.mipmapCount;
            var blocks = new byte[AstcEncoder.ChainLength(size, levels)];
            int at = 0;
            fixed (byte* o = blocks)
            {
                for (int k = 0; k < levels; k++)
                {
                    int s = System.Math.Max(1, size >> k);
                    int n = AstcEncoder.EncodedLength(s, s);
                    NativeArray<byte> level = rgba.GetPixelData<byte>(k);
                    AstcEncoder.Encode((byte*)level.GetUnsafePtr(), level.Length, s, s, o + at, n);
                    at += n;
                }
                Texture2D astc = NewTexture(size, size, TextureFormat.ASTC_6x6, true, "base", mips);
                try
                {
                    astc.LoadRawTextureData((System.IntPtr)o, blocks.Length);
                }
                catch
                {
                    DestroyTexture(ref astc);
                    throw;
                }
                DestroyTexture(ref rgba);
                rgba = astc;
            }
        }

        static Texture2D NewTexture(int w, int h, TextureFormat format, bool linear, string name, bool mips = false)
        {
            return new Texture2D(w, h, format, mips, linear)
            {
                name = "Ripe " + name,
                wrapMode = TextureWrapMode.Clamp,
                filterMode = mips ? FilterMode.Trilinear : FilterMode.Bilinear,
            };
        }

        /// <summary>Mip levels of the live textures (1: none; live mode at a power-of-two size
        /// has the whole chain).</summary>
        public int MipLevels { get { return _mips != null ? _mips.Levels : 1; } }

        static void DestroyTexture(ref Texture2D t)
        {
            if (t != null) Destroy(t);
            t = null;
        }

        /// <summary>Hybrid mode: the native bake the item's shelf is made from (null otherwise).</summary>
        internal AgeingBake NativeBake { get { return _mode == AgeingMode.Hybrid ? _bake : null; } }

        /// <summary>The item's start day (its age at scene day 0).</summary>
        public float StartDay { get { return _startDay; } }

        /// <summary>The item's share of the view of <paramref name="camera"/>, 0 to 1: its
        /// bounds' angular size squared over the field of view's; 0 when no renderer of it is
        /// visible, 1 without a camera.</summary>
        public float ScreenShare(Camera camera)
        {
            if (_renderers == null || _renderers.Length == 0) return 0f;
            bool visible = false;
            foreach (Renderer r in _renderers)
                if (r != null && r.isVisible) { visible = true; break; }
            if (!visible) return 0f;
            if (camera == null) return 1f;
            Bounds b = _renderers[0].bounds;
            float d = (b.center - camera.transform.position).magnitude;
            float half = (float)System.Math.Tan(camera.fieldOfView * 0.5f * Mathf.Deg2Rad) * System.Math.Max(d, 1e-3f);
            float share = b.extents.magnitude / half;
            return System.Math.Min(1f, share * share);
        }

        /// <summary>Hybrid mode: uploads one session tile (tightly packed RGBA8 albedo and u16
        /// height, row 0 at v = 0) into the overlay and sets its mask texel; returns the bytes of
        /// mask sent (the tile's own bytes are counted by TileUpload).</summary>
        internal unsafe long UploadSessionTile(PixelRect rect, byte[] albedo, ushort[] height)
        {
            if (_sessionAlbedo == null) MakeOverlay();
            long bytes = 0;
            if (TileUpload.TilesSupported)
            {
                fixed (byte* a = albedo)
                fixed (ushort* h = height)
                    TileUpload.UploadPacked(rect, a, h, _sessionAlbedo, _sessionHeight);
            }
            else
            {
                TileUpload.UploadPackedWhole(rect, albedo, height, _sessionAlbedo, _sessionHeight);
            }
            int n = _sessionMask.width;
            int index = (rect.Y / SessionTileEdge) * n + rect.X / SessionTileEdge;
            NativeArray<byte> mask = _sessionMask.GetPixelData<byte>(0);
            if (mask[index * 4] != 255)
            {
                mask[index * 4] = 255;
                _sessionMask.Apply(false);
                bytes += (long)n * n * 4;
            }
            return bytes;
        }

        void MakeOverlay()
        {
            int size = _albedo.width;
            int n = (size + SessionTileEdge - 1) / SessionTileEdge;
            bool keepCpu = !TileUpload.TilesSupported;
            _sessionAlbedo = NewTexture(size, size, TextureFormat.RGBA32, true, "session albedo");
            _sessionAlbedo.filterMode = FilterMode.Point;
            _sessionHeight = NewTexture(size, size, TileUpload.HeightFormat(), true, "session height");
            _sessionHeight.filterMode = FilterMode.Point;
            _sessionMask = NewTexture(n, n, TextureFormat.RGBA32, true, "session tiles");
            _sessionMask.filterMode = FilterMode.Point;
            NativeArray<byte> mask = _sessionMask.GetPixelData<byte>(0);
            for (int i = 0; i < mask.Length; i++) mask[i] = 0;
            _sessionMask.Apply(false);
            // The overlay's texels are read only where the mask is set, after their tile came.
            _sessionAlbedo.Apply(false, !keepCpu);
            _sessionHeight.Apply(false, !keepCpu);
            MaterialBinding.SessionOverlay(_renderers, _sessionAlbedo, _sessionHeight, _sessionMask);
        }

        void RegisterHybrid()
        {
            _clock = AgeingClock.Active;
            if (_clock != null) { _clock.Shelves.Add(this); _shelfRegistered = true; }
            else Debug.LogWarning("Ripe: no AgeingClock is enabled in the scene, so " + name + " shows its bake without session events (add one, or enable it before the items)", this);
        }

        void UnregisterHybrid()
        {
            if (_shelfRegistered && _clock != null) _clock.Shelves.Remove(this);
            _shelfRegistered = false;
        }

        void Register()
        {
            _clock = AgeingClock.Active;
            if (_clock != null) _clock.Scheduler.Add(this);
            else Debug.LogWarning("Ripe: no AgeingClock is enabled in the scene, so " + name + " stays at its start day (add one, or enable it before the items)", this);
        }

        void Unregister()
        {
            if (_clock != null) _clock.Scheduler.Remove(this);
            if (!_shelfRegistered) _clock = null;
        }

        void OnEnable()
        {
            if (_manager != null && _mode == AgeingMode.Live && _clock == null) Register();
        }

        // A hybrid item stays on its shelf while disabled (its session events are kept).
        void OnDisable() { Unregister(); }

        void OnDestroy() { Release(); }
    }
}
