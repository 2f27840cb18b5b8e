// Live ageing of one item's texture in the native library (paper §III-B): p-systems stepped in
// fixed simulation steps whatever the frame's dt, seek to any day, the changed rectangle for a
// partial upload, and runtime seeding (a bruise where the item was squeezed or dropped).
// One thread at a time per manager (the native side reports misuse as Busy).

using System;
using System.Text;
using Ripe.Native;

namespace Ripe
{
    /// <summary>Live ageing of one item: albedo RGBA8 and height map (R16, 32768 = no displacement),
    /// size × size texels, row 0 at v = 0.</summary>
    public sealed unsafe class AgeingManager : IDisposable
    {
        /// <summary>The p-system the species presets name for runtime bruises.</summary>
        public const string BruisePSystem = "bruise";

        internal readonly AgeingHandle Handle = new AgeingHandle();

        // The tightly packed rectangle on its way into a texture: one buffer per thread, shared by
        // every manager used on it, sized for a whole texture when a manager is made (so uploads
        // never allocate in the steady state).
        [ThreadStatic] private static byte[] t_scratch;

        private static byte[] Scratch(int bytes)
        {
            if (t_scratch == null || t_scratch.Length < bytes) t_scratch = new byte[bytes];
            return t_scratch;
        }

        /// <summary>A manager for item <paramref name="seed"/> of <paramref name="preset"/> at
        /// <paramref name="size"/> × <paramref name="size"/> texels, at its start day.</summary>
        /// <exception cref="RipeException">InvalidArgument (size), Limit.</exception>
        public AgeingManager(Preset preset, ulong seed, int size)
        {
            if (preset == null) throw new ArgumentNullException("preset");
            if (size <= 0) throw new ArgumentOutOfRangeException("size", size, "a texture size is positive");
            RipeAgeing handle;
            using (var use = preset.Handle.Use("Preset"))
                NativeCall.Check(NativeMethods.ripe_ageing_new(new RipePreset { id = use.Id }, seed, (uint)size, &handle));
            Handle.Adopt(handle.id);
            ReadInfo();
        }

        /// <summary>A manager for item <paramref name="seed"/> from its species' shared
        /// preparation (the same bytes as the preset constructor at the preparation's size,
        /// without redoing the species' work per item).</summary>
        /// <exception cref="RipeException">InvalidHandle (a disposed preparation), Limit.</exception>
        public AgeingManager(AgeingPreparation prep, ulong seed)
        {
            if (prep == null) throw new ArgumentNullException("prep");
            RipeAgeing handle;
            using (var use = prep.Handle.Use("AgeingPreparation"))
                NativeCall.Check(NativeMethods.ripe_ageing_new_from_prep(new RipeAgeingPrep { id = use.Id }, seed, &handle));
            Handle.Adopt(handle.id);
            ReadInfo();
        }

        /// <summary>A manager for one generated item, <paramref name="mesh"/> (its LOD 0),
        /// from its species' shared preparation (ripe_ageing_new_for_item): its spawned
        /// branches' slots wear the body's skin where they join it, as
        /// <see cref="AgeingBake.Create(AgeingPreparation, ProduceMesh, ulong)"/>, and its spots
        /// land on its own skin only (the texels its UVs cover), at the species' rate for its body
        /// plus its branches' share by area; so even an item without a branch differs from the
        /// <see cref="AgeingManager(AgeingPreparation, ulong)"/> bytes, a species' run with no
        /// mesh. <paramref name="mesh"/> may be disposed after.</summary>
        /// <exception cref="ArgumentNullException"><paramref name="prep"/> or <paramref name="mesh"/> is null (named).</exception>
        /// <exception cref="ObjectDisposedException">The preparation or the mesh is disposed (named by its type).</exception>
        /// <exception cref="RipeException">InvalidArgument (a mesh of another preset than the
        /// preparation's, or not LOD 0), Limit.</exception>
        public AgeingManager(AgeingPreparation prep, ProduceMesh mesh, ulong seed)
        {
            if (prep == null) throw new ArgumentNullException("prep");
            if (mesh == null) throw new ArgumentNullException("mesh");
            RipeAgeing handle;
            using (var use = prep.Handle.Use("AgeingPreparation"))
            using (var m = mesh.Handle.Use("ProduceMesh"))
                NativeCall.Check(NativeMethods.ripe_ageing_new_for_item(new RipeAgeingPrep { id = use.Id },
                    new RipeMesh { id = m.Id }, seed, &handle));
            Handle.Adopt(handle.id);
            ReadInfo();
        }

        private void ReadInfo()
        {
            RipeAgeingInfo info;
            NativeCall.Check(NativeMethods.ripe_ageing_info(NativeStruct, &info));
            Size = (int)info.size;
            PSystemCount = (int)info.psystem_count;
            StartDay = info.start_days;
            EndDay = info.end_days;
            TimeStep = info.time_step_days;
            HeightScaleMm = info.height_scale_mm;
            Scratch(4 * Size * Size);
        }

        /// <summary>A square manager given as width × height (<paramref name="width"/> must equal
        /// <paramref name="height"/>: the core's textures are square).</summary>
        public AgeingManager(Preset preset, ulong seed, int width, int height)
            : this(preset, seed, SquareSize(width, height))
        {
        }

        private static int SquareSize(int width, int height)
        {
            if (width != height) throw new ArgumentException("ageing textures are square: width " + width + " and height " + height + " differ", "height");
            return width;
        }

        private RipeAgeing NativeStruct
        {
            get
            {
                if (Handle.IsClosed) throw new ObjectDisposedException("AgeingManager");
                return new RipeAgeing { id = Handle.Id };
            }
        }

        /// <summary>Texture edge in texels.</summary>
        public int Size { get; private set; }

        /// <summary>Number of p-systems (texture layers), bottom first.</summary>
        public int PSystemCount { get; private set; }

        /// <summary>The name of p-system <paramref name="index"/> (layer order).</summary>
        public string PSystemName(int index)
        {
            if (index < 0) throw new ArgumentOutOfRangeException("index", index, "an index is 0 or more");
            using (var use = Handle.Use("AgeingManager"))
            {
                var h = new RipeAgeing { id = use.Id };
                UIntPtr i = (UIntPtr)(uint)index;
                return NativeCall.CopyString((b, l, o) => NativeMethods.ripe_ageing_psystem_name(h, i, b, l, o));
            }
        }

        /// <summary>Simulation start, in days.</summary>
        public float StartDay { get; private set; }

        /// <summary>Simulation end, in days.</summary>
        public float EndDay { get; private set; }

        /// <summary>Fixed simulation step, in days.</summary>
        public float TimeStep { get; private set; }

        /// <summary>Millimetres of displacement at the height map's full scale.</summary>
        public float HeightScaleMm { get; private set; }

        /// <summary>The requested day (what Step and Seek accumulated, clamped to [StartDay, EndDay]).</summary>
        public double Day
        {
            get
            {
                float t;
                using (var use = Handle.Use("AgeingManager"))
                    NativeCall.Check(NativeMethods.ripe_ageing_time(new RipeAgeing { id = use.Id }, &t));
                return t;
            }
        }

        /// <summary>The day the textures show: the last completed simulation step (at most Day).</summary>
        public double ShownDay
        {
            get
            {
                RipeAgeingInfo info;
                using (var use = Handle.Use("AgeingManager"))
                    NativeCall.Check(NativeMethods.ripe_ageing_info(new RipeAgeing { id = use.Id }, &info));
                return info.sim_time_days;
            }
        }

        /// <summary>Advances by <paramref name="days"/> (0 or more) in whole simulation steps; the
        /// remainder carries to the next call, so any split of a time gives the same bytes.</summary>
        public void Step(double days)
        {
            using (var use = Handle.Use("AgeingManager"))
                NativeCall.Check(NativeMethods.ripe_ageing_step(new RipeAgeing { id = use.Id }, (float)days));
        }

        /// <summary>Goes to <paramref name="day"/>, forwards or back (equal to stepping there).</summary>
        public void Seek(double day)
        {
            using (var use = Handle.Use("AgeingManager"))
                NativeCall.Check(NativeMethods.ripe_ageing_seek(new RipeAgeing { id = use.Id }, (float)day));
        }

        /// <summary>The texels rewritten since the last call (empty when none), and forgets them.</summary>
        public PixelRect TakeChanged()
        {
            RipeRect r;
            byte any;
            using (var use = Handle.Use("AgeingManager"))
                NativeCall.Check(NativeMethods.ripe_ageing_take_dirty(new RipeAgeing { id = use.Id }, &r, &any));
            return any != 0 ? new PixelRect((int)r.x, (int)r.y, (int)r.w, (int)r.h) : PixelRect.Empty;
        }

        /// <summary>The most rectangles <see cref="TakeChangedRects"/> writes: two for each atlas
        /// chart (the sides of the band's u seam) and one for texels outside them
        /// (ripe_ageing_max_dirty_rects).</summary>
        public int MaxChangedRects
        {
            get
            {
                if (_rects == null)
                {
                    UIntPtr n;
                    using (var use = Handle.Use("AgeingManager"))
                        NativeCall.Check(NativeMethods.ripe_ageing_max_dirty_rects(new RipeAgeing { id = use.Id }, &n));
                    _rects = new RipeRect[(int)n];
                }
                return _rects.Length;
            }
        }

        private RipeRect[] _rects; // the native call's buffer, made once (no per-frame allocation)

        /// <summary>The texels rewritten since the last take, as disjoint rectangles (one per
        /// atlas chart with changes, two for a change on both sides of the band's u = 0 / 1 seam,
        /// or the whole texture alone), written to the start of
        /// <paramref name="into"/> (at least <see cref="MaxChangedRects"/> long); returns their
        /// number, 0 when nothing changed, and forgets them. A change near a cap cut rewrites the
        /// cap's twin texels too: <see cref="TakeChanged"/>'s one rectangle around both spans the
        /// atlas between the charts, these do not.</summary>
        public int TakeChangedRects(PixelRect[] into)
        {
            if (into == null) throw new ArgumentNullException("into");
            int max = MaxChangedRects;
            if (into.Length < max) throw new ArgumentException("holds " + into.Length + " rectangles, the manager may report " + max + " (MaxChangedRects)", "into");
            UIntPtr n;
            fixed (RipeRect* r = _rects)
            {
                using (var use = Handle.Use("AgeingManager"))
                    NativeCall.Check(NativeMethods.ripe_ageing_take_dirty_rects(new RipeAgeing { id = use.Id }, r, (UIntPtr)(uint)_rects.Length, &n));
            }
            int count = (int)n;
            for (int i = 0; i < count; i++)
                into[i] = new PixelRect((int)_rects[i].x, (int)_rects[i].y, (int)_rects[i].w, (int)_rects[i].h);
            return count;
        }

        /// <summary>Copies the whole albedo (4 × Size² bytes).</summary>
        public void CopyAlbedo(byte* destination, int capacity)
        {
            using (var use = Handle.Use("AgeingManager"))
                NativeCall.Check(NativeMethods.ripe_ageing_copy_albedo(new RipeAgeing { id = use.Id }, null, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Copies the whole height map (Size² values).</summary>
        public void CopyHeight(ushort* destination, int capacity)
        {
            using (var use = Handle.Use("AgeingManager"))
                NativeCall.Check(NativeMethods.ripe_ageing_copy_height(new RipeAgeing { id = use.Id }, null, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Writes the albedo texels of <paramref name="rect"/> into their place in a full
        /// Size² RGBA8 texture of <paramref name="capacity"/> bytes (the rest is left as it is).</summary>
        public void CopyAlbedoRect(PixelRect rect, byte* texture, int capacity)
        {
            CopyRect(rect, 4, texture, capacity, false);
        }

        /// <summary>Writes the height texels of <paramref name="rect"/> into their place in a full
        /// Size² R16 texture of <paramref name="capacity"/> values.</summary>
        public void CopyHeightRect(PixelRect rect, ushort* texture, int capacity)
        {
            CopyRect(rect, 2, (byte*)texture, capacity * 2, true);
        }

        /// <summary>Copies the albedo texels of <paramref name="rect"/>, tightly packed (4 ×
        /// Width × Height bytes, row 0 first), to <paramref name="destination"/> of
        /// <paramref name="capacity"/> bytes: a staging tile's pixel memory.</summary>
        public void CopyAlbedoPacked(PixelRect rect, byte* destination, int capacity)
        {
            if (rect.IsEmpty) return;
            var r = new RipeRect { x = (uint)rect.X, y = (uint)rect.Y, w = (uint)rect.Width, h = (uint)rect.Height };
            using (var use = Handle.Use("AgeingManager"))
                NativeCall.Check(NativeMethods.ripe_ageing_copy_albedo(new RipeAgeing { id = use.Id }, &r, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Copies the height texels of <paramref name="rect"/>, tightly packed (Width ×
        /// Height values), to <paramref name="destination"/> of <paramref name="capacity"/> values.</summary>
        public void CopyHeightPacked(PixelRect rect, ushort* destination, int capacity)
        {
            if (rect.IsEmpty) return;
            var r = new RipeRect { x = (uint)rect.X, y = (uint)rect.Y, w = (uint)rect.Width, h = (uint)rect.Height };
            using (var use = Handle.Use("AgeingManager"))
                NativeCall.Check(NativeMethods.ripe_ageing_copy_height(new RipeAgeing { id = use.Id }, &r, destination, NativeCall.Size(capacity)));
        }

        private void CopyRect(PixelRect rect, int texelBytes, byte* texture, int capacityBytes, bool height)
        {
            if (rect.IsEmpty) return;
            int bytes = rect.Area * texelBytes;
            byte[] scratch = Scratch(bytes);
            var r = new RipeRect { x = (uint)rect.X, y = (uint)rect.Y, w = (uint)rect.Width, h = (uint)rect.Height };
            fixed (byte* s = scratch)
            {
                using (var use = Handle.Use("AgeingManager"))
                {
                    var h = new RipeAgeing { id = use.Id };
                    if (height) NativeCall.Check(NativeMethods.ripe_ageing_copy_height(h, &r, (ushort*)s, NativeCall.Size(rect.Area)));
                    else NativeCall.Check(NativeMethods.ripe_ageing_copy_albedo(h, &r, s, NativeCall.Size(bytes)));
                }
                PixelRect.CopyInto(rect, s, texelBytes, Size, texture, capacityBytes);
            }
        }

        /// <summary>Starts particles of <paramref name="psystem"/> at (u, v) now, covering every texel
        /// within <paramref name="radiusMetres"/> on the surface; recorded, so seeks replay it.</summary>
        /// <exception cref="RipeException">UnknownName (no such p-system, the message lists them), InvalidArgument.</exception>
        public void SeedParticles(string psystem, float u, float v, float radiusMetres)
        {
            if (psystem == null) throw new ArgumentNullException("psystem");
            byte[] name = Encoding.UTF8.GetBytes(psystem);
            fixed (byte* p = name.Length == 0 ? new byte[1] : name)
            {
                using (var use = Handle.Use("AgeingManager"))
                    NativeCall.Check(NativeMethods.ripe_ageing_seed(new RipeAgeing { id = use.Id }, p, (UIntPtr)(uint)name.Length, u, v, radiusMetres));
            }
        }

        /// <summary>The albedo as a new array.</summary>
        public byte[] Albedo()
        {
            var a = new byte[4 * Size * Size];
            fixed (byte* p = a) CopyAlbedo(p, a.Length);
            return a;
        }

        /// <summary>The height map as a new array.</summary>
        public ushort[] Height()
        {
            var a = new ushort[Size * Size];
            fixed (ushort* p = a) CopyHeight(p, a.Length);
            return a;
        }

        /// <summary>Releases the native manager.</summary>
        public void Dispose()
        {
            Handle.Dispose();
        }
    }

    internal sealed class AgeingHandle : NativeHandle
    {
        protected override void Free(ulong id) { NativeMethods.ripe_ageing_free(new RipeAgeing { id = id }); }
    }
}
