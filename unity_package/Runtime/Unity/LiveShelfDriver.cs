// Hybrid ageing of the scene's items (AgeingMode.Hybrid): baked base, live events, off the main
// thread. Every hybrid item draws its bake with the baked shader (no CPU per frame); what the
// session adds (a bruise from the grab hook, AgeingSurface.StartBruise) goes to a native shelf
// (AgeingShelf: worker threads, 32 × 32 tiles composited over the bake, byte for byte what a live
// manager of the same history shows). Once a frame (AgeingClock.Update) the driver hands the day
// to each shelf, collects the finished tiles within the upload budget and uploads only those
// tiles (TileUpload.UploadPacked: a staging tile and Graphics.CopyTexture) into the item's
// session overlay, which the baked shader shows where the overlay's tile mask is set.
//
// Items registered in the same frame form one native shelf (a spawner's shelf: one); each item's
// start day is its day offset on that shelf (AgeingShelf.SetDayOffset). An item's screen share (its bounds
// against Camera.main's field of view, 0 when no renderer is visible) is its priority: large
// items' tiles upload first, items out of view step every 8th frame (AgeingShelf's policy).
// Counters: bytes and tiles uploaded by the last Tick. No managed allocation per frame.

using System.Collections.Generic;
using UnityEngine;

namespace Ripe
{
    /// <summary>Drives the native shelves of the scene's hybrid items (owned by the AgeingClock).</summary>
    public sealed class LiveShelfDriver : System.IDisposable
    {
        sealed class Group
        {
            public AgeingShelf Shelf;
            public AgeingSurface[] Items;
            public float[] Shares;
        }

        readonly List<AgeingSurface> _pending = new List<AgeingSurface>();
        readonly List<Group> _groups = new List<Group>();
        readonly Dictionary<AgeingSurface, KeyValuePair<Group, int>> _where = new Dictionary<AgeingSurface, KeyValuePair<Group, int>>();
        readonly byte[] _albedo = new byte[AgeingShelf.TileBytes / 6 * 4];
        readonly ushort[] _height = new ushort[AgeingShelf.TileBytes / 6];
        double _sceneDay;
        int _budget = AgeingShelf.DefaultBudgetBytes;

        /// <summary>Worker threads of each native shelf made from now on (1 to 16). Default value: 2.</summary>
        public int Threads = 2;

        /// <summary>Upload budget per frame in bytes, over all shelves (at least
        /// AgeingShelf.TileBytes). Default value: 64 KiB.</summary>
        public int BudgetBytes
        {
            get { return _budget; }
            set
            {
                if (value < AgeingShelf.TileBytes) throw new System.ArgumentOutOfRangeException(nameof(value), value, "the budget holds at least one tile, " + AgeingShelf.TileBytes + " bytes");
                _budget = value;
            }
        }

        /// <summary>Bytes the last Tick sent to the GPU (tiles and tile masks).</summary>
        public long LastBytes { get; private set; }

        /// <summary>Tiles the last Tick uploaded.</summary>
        public int LastTiles { get; private set; }

        /// <summary>Native shelves made so far and alive.</summary>
        public int ShelfCount { get { return _groups.Count; } }

        /// <summary>Hybrid items registered (pending ones included).</summary>
        public int Count { get { return _where.Count + _pending.Count; } }

        /// <summary>Registers a hybrid surface; its shelf is made at the next Tick or Seed.</summary>
        public void Add(AgeingSurface surface)
        {
            if (surface == null) throw new System.ArgumentNullException(nameof(surface));
            if (_where.ContainsKey(surface) || _pending.Contains(surface)) return;
            _pending.Add(surface);
        }

        /// <summary>Forgets a surface (its native item stays in its shelf, unused; a shelf whose
        /// items are all gone is freed).</summary>
        public void Remove(AgeingSurface surface)
        {
            if (surface == null) return;
            _pending.Remove(surface);
            KeyValuePair<Group, int> at;
            if (!_where.TryGetValue(surface, out at)) return;
            _where.Remove(surface);
            at.Key.Items[at.Value] = null;
            foreach (AgeingSurface s in at.Key.Items)
                if (s != null) return;
            at.Key.Shelf.Dispose();
            _groups.Remove(at.Key);
        }

        /// <summary>Seeds a bruise on a registered surface at (u, v) within radius metres, at the
        /// day of the last Tick; false where (u, v) lies on no ageing chart.</summary>
        public bool Seed(AgeingSurface surface, float u, float v, float radius)
        {
            Flush();
            KeyValuePair<Group, int> at;
            if (surface == null || !_where.TryGetValue(surface, out at)) return false;
            try
            {
                at.Key.Shelf.Seed(at.Value, AgeingManager.BruisePSystem, u, v, radius);
            }
            catch (RipeException e)
            {
                if (e.Error != RipeError.InvalidArgument) throw;
                return false;
            }
            return true;
        }

        /// <summary>One frame: new shelves for new items, the day to every shelf, priorities,
        /// then the finished tiles within the budget uploaded into their items' overlays.</summary>
        public void Tick(double sceneDay)
        {
            _sceneDay = sceneDay;
            Flush();
            LastBytes = 0;
            LastTiles = 0;
            if (_groups.Count == 0) return;
            long before = TileUpload.UploadedBytes;
            int budget = System.Math.Max(AgeingShelf.TileBytes, _budget / _groups.Count);
            Camera cam = Camera.main;
            for (int g = 0; g < _groups.Count; g++)
            {
                Group group = _groups[g];
                for (int i = 0; i < group.Items.Length; i++)
                {
                    AgeingSurface s = group.Items[i];
                    float share = s != null ? s.ScreenShare(cam) : 0f;
                    // Native calls only when the share moves noticeably.
                    if (System.Math.Abs(share - group.Shares[i]) > 0.01f || (share == 0) != (group.Shares[i] == 0))
                    {
                        group.Shelf.SetPriority(i, share);
                        group.Shares[i] = share;
                    }
                }
                group.Shelf.Advance(sceneDay);
                int n = group.Shelf.Collect(budget);
                for (int k = 0; k < n; k++)
                {
                    ShelfTileInfo t = group.Shelf.TileInfo(k);
                    AgeingSurface s = group.Items[t.Item];
                    if (s == null) continue;
                    group.Shelf.CopyTile(k, _albedo, _height);
                    LastBytes += s.UploadSessionTile(t.Rect, _albedo, _height);
                    LastTiles++;
                }
            }
            LastBytes += TileUpload.UploadedBytes - before;
        }

        // One new shelf for the surfaces registered since the last call, each at its start day.
        void Flush()
        {
            if (_pending.Count == 0) return;
            var items = new List<AgeingSurface>(_pending.Count);
            foreach (AgeingSurface s in _pending)
                if (s != null && s.NativeBake != null) items.Add(s);
            _pending.Clear();
            if (items.Count == 0) return;
            var bakes = new AgeingBake[items.Count];
            for (int i = 0; i < bakes.Length; i++) bakes[i] = items[i].NativeBake;
            var group = new Group
            {
                Shelf = new AgeingShelf(bakes, Threads),
                Items = items.ToArray(),
                Shares = new float[bakes.Length],
            };
            for (int i = 0; i < bakes.Length; i++)
            {
                group.Shares[i] = 1f; // the native default
                if (items[i].StartDay != 0) group.Shelf.SetDayOffset(i, items[i].StartDay);
            }
            group.Shelf.Advance(_sceneDay);
            _groups.Add(group);
            for (int i = 0; i < group.Items.Length; i++) _where[group.Items[i]] = new KeyValuePair<Group, int>(group, i);
        }

        /// <summary>Makes the pending shelves, brings every shelf's items to the last Tick's day
        /// and waits for the workers (tests; a seek that must show at the next frame).</summary>
        public void WaitIdle()
        {
            Flush();
            foreach (Group g in _groups) g.Shelf.WaitIdle();
        }

        /// <summary>Frees every native shelf (their workers stop); registered surfaces are forgotten.</summary>
        public void Dispose()
        {
            foreach (Group g in _groups) g.Shelf.Dispose();
            _groups.Clear();
            _where.Clear();
            _pending.Clear();
        }
    }
}
