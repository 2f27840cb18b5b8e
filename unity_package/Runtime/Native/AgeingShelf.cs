// Baked base, live events, off the main thread (ripe_shelf_*): every item of a shelf shows its
// bake (the shader path, no CPU per frame); what the session adds (bruises seeded at run time and
// what they trigger) runs on native worker threads the shelf owns, composited over the bake in
// 32 × 32 tiles, byte for byte what a live manager of the same history shows. Each frame the main
// thread calls Advance (the scene day), Seed when a participant bruised an item, and Collect with
// its upload budget; the tiles Collect hands out (the longest-waiting tile first once it waited
// 36 frames, so none starves; then a new bruise's tiles, so it shows at once; then largest items
// first, a waiting tile gaining rank) are read with TileInfo and CopyTile and uploaded over the
// baked texture. A bruise no worker has started by the next frame's Collect is run by that
// Collect on the calling thread, so it shows by then even when the workers are busy. Items out of view (priority 0) upload last and
// step every 8th frame. One thread at a time per shelf (the native side reports misuse as Busy).

using System;
using System.Text;
using Ripe.Native;

namespace Ripe
{
    /// <summary>One tile a Collect handed out.</summary>
    public struct ShelfTileInfo
    {
        /// <summary>The item (index into the bakes the shelf was made from).</summary>
        public int Item;
        /// <summary>Tile index in the item's texture, row-major over 32 × 32 tiles.</summary>
        public int Tile;
        /// <summary>The texels it covers (row 0 at v = 0, as the textures).</summary>
        public PixelRect Rect;
        /// <summary>Simulation day of its bytes.</summary>
        public float SimDay;
        /// <summary>Frames it waited for the upload budget.</summary>
        public int WaitedFrames;
    }

    /// <summary>A shelf's counters.</summary>
    public struct ShelfStats
    {
        /// <summary>Frames handed over (Advance calls).</summary>
        public long Frame;
        /// <summary>Finished tiles waiting for a Collect.</summary>
        public int Backlog;
        /// <summary>Tiles the last Collect handed out.</summary>
        public int Collected;
        /// <summary>Milliseconds the workers spent stepping and compositing, in total.</summary>
        public double WorkerMilliseconds;
    }

    /// <summary>A shelf of baked items whose session events run on native worker threads.</summary>
    public sealed unsafe class AgeingShelf : IDisposable
    {
        /// <summary>Upload bytes of one full tile (32 × 32 RGBA8 + R16): the smallest budget.</summary>
        public const int TileBytes = 32 * 32 * 6;

        /// <summary>The default upload budget per frame: 64 KiB.</summary>
        public const int DefaultBudgetBytes = 64 * 1024;

        internal readonly ShelfHandle Handle = new ShelfHandle();

        /// <summary>A shelf with item i shown from <paramref name="bakes"/>[i] (bakes of the
        /// scheduled ageing; items may share one; they may be disposed afterwards) and
        /// <paramref name="threads"/> worker threads (1 to 16).</summary>
        /// <exception cref="RipeException">InvalidArgument (no bakes, threads out of range, a bake
        /// from a seeded manager), InvalidHandle (a disposed bake; the message names its index).</exception>
        public AgeingShelf(AgeingBake[] bakes, int threads = 2)
        {
            if (bakes == null) throw new ArgumentNullException(nameof(bakes));
            if (threads < 1) throw new ArgumentOutOfRangeException(nameof(threads), threads, "at least one worker thread");
            var ids = new RipeBake[Math.Max(1, bakes.Length)];
            var leases = new NativeHandle.Lease[bakes.Length];
            int held = 0;
            try
            {
                for (int i = 0; i < bakes.Length; i++)
                {
                    if (bakes[i] == null) throw new ArgumentNullException(nameof(bakes), "bakes[" + i + "] is null");
                    leases[i] = bakes[i].Handle.Use("AgeingBake");
                    held++;
                    ids[i] = new RipeBake { id = leases[i].Id };
                }
                RipeShelf handle;
                fixed (RipeBake* p = ids)
                    NativeCall.Check(NativeMethods.ripe_shelf_new(p, (UIntPtr)(uint)bakes.Length, (uint)threads, &handle));
                Handle.Adopt(handle.id);
            }
            finally
            {
                for (int i = 0; i < held; i++) leases[i].Dispose();
            }
            Count = bakes.Length;
            Threads = threads;
        }

        /// <summary>Items.</summary>
        public int Count { get; private set; }

        /// <summary>Worker threads.</summary>
        public int Threads { get; private set; }

        private RipeShelf Use(out NativeHandle.Lease lease)
        {
            lease = Handle.Use("AgeingShelf");
            return new RipeShelf { id = lease.Id };
        }

        /// <summary>Sets an item's share of the screen (0 = out of view). Default value: 1.</summary>
        /// <exception cref="RipeException">InvalidArgument (item, a negative or non-finite share).</exception>
        public void SetPriority(int item, float screenShare)
        {
            if (item < 0) throw new ArgumentOutOfRangeException(nameof(item), item, "an item index is >= 0");
            NativeHandle.Lease use;
            RipeShelf s = Use(out use);
            using (use) NativeCall.Check(NativeMethods.ripe_shelf_set_priority(s, (uint)item, screenShare));
        }

        /// <summary>Sets an item's day offset: it shows day + <paramref name="offsetDays"/> when
        /// Advance hands over day (its age at scene day 0, e.g. its start day), so items of
        /// different start days share one shelf. Default value: 0.</summary>
        /// <exception cref="RipeException">InvalidArgument (item, an offset that is not finite).</exception>
        public void SetDayOffset(int item, float offsetDays)
        {
            if (item < 0) throw new ArgumentOutOfRangeException(nameof(item), item, "an item index is >= 0");
            NativeHandle.Lease use;
            RipeShelf s = Use(out use);
            using (use) NativeCall.Check(NativeMethods.ripe_shelf_set_day_offset(s, (uint)item, offsetDays));
        }

        /// <summary>One frame: hands the scene day to the workers (forwards or backwards; exact
        /// either way) and returns at once.</summary>
        /// <exception cref="RipeException">InvalidArgument (not finite).</exception>
        public void Advance(double day)
        {
            NativeHandle.Lease use;
            RipeShelf s = Use(out use);
            using (use) NativeCall.Check(NativeMethods.ripe_shelf_advance(s, (float)day));
        }

        /// <summary>Seeds <paramref name="psystem"/> on <paramref name="item"/> at (u, v) within
        /// <paramref name="radiusMetres"/>, at the day of the last Advance; recorded, so seeks
        /// replay it. Its tiles come with a later Collect (the next frame's, when a worker is free).</summary>
        /// <exception cref="RipeException">UnknownName, InvalidArgument (item, u, v, radius).</exception>
        public void Seed(int item, string psystem, float u, float v, float radiusMetres)
        {
            if (psystem == null) throw new ArgumentNullException(nameof(psystem));
            if (item < 0) throw new ArgumentOutOfRangeException(nameof(item), item, "an item index is >= 0");
            byte[] name = Encoding.UTF8.GetBytes(psystem);
            NativeHandle.Lease use;
            RipeShelf s = Use(out use);
            using (use)
            fixed (byte* p = name.Length == 0 ? new byte[1] : name)
                NativeCall.Check(NativeMethods.ripe_shelf_seed(s, (uint)item, p, (UIntPtr)(uint)name.Length, u, v, radiusMetres));
        }

        /// <summary>Takes the finished tiles that fit in <paramref name="maxBytes"/> of upload
        /// (at least TileBytes); returns how many (read them with TileInfo and CopyTile, indices
        /// 0 .. count − 1, until the next Collect).</summary>
        /// <exception cref="RipeException">InvalidArgument (maxBytes below TileBytes).</exception>
        public int Collect(int maxBytes = DefaultBudgetBytes)
        {
            if (maxBytes < 0) throw new ArgumentOutOfRangeException(nameof(maxBytes), maxBytes, "a byte budget is >= 0");
            uint n;
            NativeHandle.Lease use;
            RipeShelf s = Use(out use);
            using (use) NativeCall.Check(NativeMethods.ripe_shelf_collect(s, (UIntPtr)(uint)maxBytes, &n));
            return (int)n;
        }

        /// <summary>Collected tile <paramref name="index"/>'s item, tile, rectangle and day.</summary>
        /// <exception cref="RipeException">InvalidArgument (index).</exception>
        public ShelfTileInfo TileInfo(int index)
        {
            if (index < 0) throw new ArgumentOutOfRangeException(nameof(index), index, "a tile index is >= 0");
            RipeShelfTile t;
            NativeHandle.Lease use;
            RipeShelf s = Use(out use);
            using (use) NativeCall.Check(NativeMethods.ripe_shelf_tile_info(s, (uint)index, &t));
            return new ShelfTileInfo
            {
                Item = (int)t.item,
                Tile = (int)t.tile,
                Rect = new PixelRect((int)t.rect.x, (int)t.rect.y, (int)t.rect.w, (int)t.rect.h),
                SimDay = t.sim_time_days,
                WaitedFrames = (int)t.waited_frames,
            };
        }

        /// <summary>Copies collected tile <paramref name="index"/>: RGBA8 albedo (w · h · 4 bytes,
        /// rows of w texels) into <paramref name="albedo"/> and the height map (w · h values) into
        /// <paramref name="height"/>; either may be null to skip it. Arrays may be longer than
        /// needed (reuse one pair for every tile: no allocation per frame).</summary>
        /// <exception cref="RipeException">InvalidArgument (index), BufferTooSmall.</exception>
        public void CopyTile(int index, byte[] albedo, ushort[] height)
        {
            if (index < 0) throw new ArgumentOutOfRangeException(nameof(index), index, "a tile index is >= 0");
            NativeHandle.Lease use;
            RipeShelf s = Use(out use);
            using (use)
            fixed (byte* a = albedo)
            fixed (ushort* h = height)
                NativeCall.Check(NativeMethods.ripe_shelf_copy_tile(s, (uint)index,
                    a, (UIntPtr)(uint)(albedo == null ? 0 : albedo.Length),
                    h, (UIntPtr)(uint)(height == null ? 0 : height.Length)));
        }

        /// <summary>Brings every item with events to the last Advance's day and waits for the
        /// workers (seeks that must show at once, tests, the end of a session).</summary>
        public void WaitIdle()
        {
            NativeHandle.Lease use;
            RipeShelf s = Use(out use);
            using (use) NativeCall.Check(NativeMethods.ripe_shelf_wait_idle(s));
        }

        /// <summary>The shelf's counters.</summary>
        public ShelfStats Stats
        {
            get
            {
                RipeShelfStats st;
                NativeHandle.Lease use;
                RipeShelf s = Use(out use);
                using (use) NativeCall.Check(NativeMethods.ripe_shelf_stats(s, &st));
                return new ShelfStats
                {
                    Frame = (long)st.frame,
                    Backlog = (int)st.backlog,
                    Collected = (int)st.collected,
                    WorkerMilliseconds = st.worker_ns / 1e6,
                };
            }
        }

        /// <summary>Stops and joins the workers and releases the native shelf.</summary>
        public void Dispose()
        {
            Handle.Dispose();
        }
    }

    internal sealed class ShelfHandle : NativeHandle
    {
        protected override void Free(ulong id) { NativeMethods.ripe_shelf_free(new RipeShelf { id = id }); }
    }
}
