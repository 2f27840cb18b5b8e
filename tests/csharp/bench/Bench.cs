// The budget benchmark of the Unity package's .NET layer on Mono (printed, never a timed test):
// the per-frame main-thread cost of ageing 200 shelf items in live mode (scheduler + native steps
// + the changed-rectangle copies that precede Texture2D.Apply) and in baked mode (the clock only:
// the shader does the rest), at 90 Hz with one simulated day per 10 real seconds.
//
//   mono RipeBench.exe [items=200] [size=256] [frames=900] [budget_ms=0.5] [preset=<first that ages>]
//
// Then the shelf path (AgeingMode.Hybrid, AgeingShelf): the items' bakes on the GPU, bruises on
// native worker threads; paced at 90 Hz, one bruise a second on a random item at a random place.
// Its timer surrounds what LiveShelfDriver does on the main thread each frame: Advance, Seed when
// a bruise is due, Collect within 64 KiB, TileInfo and CopyTile of every collected tile into a
// staging buffer (the CPU side of TileUpload.UploadPacked). Printed next to the all-live numbers
// of the same run (unbudgeted, same speed, no bruises).
//
// What it cannot measure here: the GPU upload inside Texture2D.Apply and the shader's cost.

using System;
using System.Collections.Generic;
using System.Diagnostics;
using Ripe;

static class Bench
{
    // What AgeingSurface does in live mode, less the Texture2D: the tracker decides, the manager
    // steps, the changed rectangle is copied into the texture's pixel memory.
    sealed class LiveItem : ILiveAgeingItem
    {
        public AgeingManager Manager;
        public LiveAgeingTracker Tracker;
        public byte[] Albedo;
        public ushort[] Height;
        public long RectTexels;

        public bool NeedsUpdate(double sceneDay) { return Tracker.NeedsUpdate(sceneDay, 0); }

        public unsafe void UpdateTo(double sceneDay)
        {
            bool seek;
            double argument;
            Tracker.Plan(sceneDay, 0, out seek, out argument);
            if (seek) Manager.Seek(argument); else Manager.Step(argument);
            PixelRect r = Manager.TakeChanged();
            if (r.IsEmpty) return;
            RectTexels += r.Area;
            fixed (byte* a = Albedo) Manager.CopyAlbedoRect(r, a, Albedo.Length);
            fixed (ushort* h = Height) Manager.CopyHeightRect(r, h, Height.Length);
        }
    }

    static double Median(List<double> v)
    {
        v.Sort();
        return v.Count == 0 ? 0 : v[v.Count / 2];
    }

    static double Percentile(List<double> v, double p)
    {
        v.Sort();
        return v.Count == 0 ? 0 : v[Math.Min(v.Count - 1, (int)(p * v.Count))];
    }

    static string Line(List<double> v, string unit)
    {
        if (v.Count == 0) return "n/a";
        double mean = 0;
        foreach (double x in v) mean += x;
        mean /= v.Count;
        var sorted = new List<double>(v);
        sorted.Sort();
        return string.Format(System.Globalization.CultureInfo.InvariantCulture, "mean {0:F3} {4}, p50 {1:F3}, p99 {2:F3}, max {3:F3}",
            mean, sorted[sorted.Count / 2], sorted[Math.Min(sorted.Count - 1, (int)Math.Ceiling(0.99 * sorted.Count) - 1)], sorted[sorted.Count - 1], unit);
    }

    // The shelf path: see the file's header.
    static unsafe void ShelfPath(Preset preset, int items, int size, int frames, double hz, double daysPerSecond, List<double> allLive)
    {
        const int Distinct = 8, BruiseEvery = 90, Budget = AgeingShelf.DefaultBudgetBytes;
        var sw = Stopwatch.StartNew();
        var distinct = new AgeingBake[Math.Min(Distinct, items)];
        for (int i = 0; i < distinct.Length; i++) distinct[i] = AgeingBake.Create(preset, SeedMix.SlotSeed(1, i), size);
        var bakes = new AgeingBake[items];
        for (int i = 0; i < items; i++) bakes[i] = distinct[i % distinct.Length];
        double bakeMs = sw.Elapsed.TotalMilliseconds;
        double step = distinct[0].TimeStep;
        using (var shelf = new AgeingShelf(bakes, 2))
        {
            foreach (AgeingBake b in distinct) b.Dispose();
            var albedo = new byte[32 * 32 * 4];
            var height = new ushort[32 * 32];
            var staging = new byte[Budget];
            var main = new List<double>(frames);
            var quiet = new List<double>(frames); // frames neither seeding nor one after a seed
            var worker = new List<double>(frames);
            var bytes = new List<double>(frames);
            var latency = new List<double>();
            var pending = new List<KeyValuePair<int, int>>(); // (item, frame seeded)
            var pendingDay = new List<double>();
            var rng = new Random(14);
            int offChart = 0, bruises = 0;
            double workerBefore = shelf.Stats.WorkerMilliseconds;
            var clock = new AgeingTimeline(0, daysPerSecond);
            long frameTicks = (long)(Stopwatch.Frequency / hz);
            long start = Stopwatch.GetTimestamp();
            for (int f = 0; f < frames; f++)
            {
                long deadline = start + f * frameTicks;
                while (Stopwatch.GetTimestamp() < deadline)
                {
                    // Sleep, never spin: a spinning main thread would take a core from the workers.
                    long left = (deadline - Stopwatch.GetTimestamp()) * 1000 / Stopwatch.Frequency;
                    System.Threading.Thread.Sleep((int)Math.Max(0, left));
                }
                clock.Advance(1.0 / hz);
                double day = clock.Day;
                long t0 = Stopwatch.GetTimestamp();
                shelf.Advance(day);
                if (f % BruiseEvery == BruiseEvery / 2)
                {
                    int item = rng.Next(items);
                    bruises++;
                    try
                    {
                        shelf.Seed(item, AgeingManager.BruisePSystem, (float)rng.NextDouble(), 0.15f + 0.7f * (float)rng.NextDouble(), 0.006f);
                        pending.Add(new KeyValuePair<int, int>(item, f));
                        pendingDay.Add(day);
                    }
                    catch (RipeException e)
                    {
                        if (e.Error != RipeError.InvalidArgument) throw;
                        offChart++; // a point between the atlas's charts
                    }
                }
                int n = shelf.Collect(Budget);
                long sent = 0;
                for (int k = 0; k < n; k++)
                {
                    ShelfTileInfo t = shelf.TileInfo(k);
                    shelf.CopyTile(k, albedo, height);
                    int texels = t.Rect.Width * t.Rect.Height;
                    Buffer.BlockCopy(albedo, 0, staging, 0, texels * 4);
                    sent += texels * 6;
                    // Bruise latency: the first tile of a bruised item showing the bruise's step (a
                    // tile of an earlier bruise on the same item could count: items are drawn from
                    // 200, so rarely).
                    for (int p = pending.Count - 1; p >= 0; p--)
                        if (pending[p].Key == t.Item && t.SimDay > pendingDay[p] - step - 1e-4)
                        {
                            latency.Add(f - pending[p].Value);
                            pending.RemoveAt(p);
                            pendingDay.RemoveAt(p);
                        }
                }
                main.Add((Stopwatch.GetTimestamp() - t0) * 1000.0 / Stopwatch.Frequency);
                int phase = f % BruiseEvery - BruiseEvery / 2;
                if (phase != 0 && phase != 1) quiet.Add(main[main.Count - 1]);
                double w = shelf.Stats.WorkerMilliseconds;
                worker.Add(w - workerBefore);
                workerBefore = w;
                bytes.Add(sent);
            }
            string load = System.IO.File.Exists("/proc/loadavg") ? System.IO.File.ReadAllText("/proc/loadavg").Trim() : "?";
            Console.WriteLine("shelf path (AgeingShelf, {0} items sharing {1} bakes made in {2:F0} ms, 2 worker threads, {3} KiB upload budget, paced at {4} Hz, {5} bruises, one a second, {6} off the charts; load average after: {7}):",
                items, distinct.Length, bakeMs, Budget / 1024, hz, bruises, offChart, load);
            Console.WriteLine("  main thread per frame:  " + Line(main, "ms"));
            Console.WriteLine("  of which frames without a bruise seeded in them or the frame before (a seed's frame: validation; the next: its tiles, or its pass when no worker has started it): " + Line(quiet, "ms"));
            Console.WriteLine("  worker time per frame:  " + Line(worker, "ms"));
            Console.WriteLine("  bytes uploaded / frame: " + Line(bytes, "B"));
            Console.WriteLine("  bruise → visible:       " + Line(latency, "frames") + " (" + pending.Count + " never seen)");
            if (allLive != null)
            {
                Console.WriteLine("  all-live, same run (unbudgeted, no bruises): " + Line(allLive, "ms"));
                double a = 0, h = 0;
                foreach (double x in allLive) a += x;
                foreach (double x in main) h += x;
                Console.WriteLine("  main thread, all-live mean / shelf mean: {0:F0}×", (a / allLive.Count) / Math.Max(1e-9, h / main.Count));
            }
        }
    }

    static int Main(string[] args)
    {
        int items = args.Length > 0 ? int.Parse(args[0]) : 200;
        int size = args.Length > 1 ? int.Parse(args[1]) : 256;
        int frames = args.Length > 2 ? int.Parse(args[2]) : 900;
        double budget = args.Length > 3 ? double.Parse(args[3], System.Globalization.CultureInfo.InvariantCulture) : 0.5;
        // The first built-in preset whose items age (or the one named), else the tests' ageing preset.
        string id = args.Length > 4 ? args[4] : null;
        if (id == null)
        {
            foreach (string b in Preset.BuiltinIds())
            {
                using (Preset p = Preset.Builtin(b))
                using (var m = new AgeingManager(p, 1, 8))
                    if (m.PSystemCount > 0) { id = b; break; }
            }
        }
        const double Hz = 90, DaysPerSecond = 0.1, FastDaysPerSecond = 1.0;
        Console.WriteLine("bench: {0} items of {1} at {2}², {3} frames at {4} Hz, {5} and {6} days/s, budget {7} ms (Mono {8})",
            items, id ?? "the tests' ageing preset", size, frames, Hz, DaysPerSecond, FastDaysPerSecond, budget, Environment.Version);

        using (Preset preset = id != null ? Preset.Builtin(id) : Preset.FromJson(Ripe.Tests.TestPresetData.AgeingOrange))
        {
            if (id == null) Console.WriteLine("bench: no built-in preset ages yet; using the tests' preset " + preset.Id);
            // Live mode: set-up (not per frame), then frames with the budget and without.
            var sw = Stopwatch.StartNew();
            var live = new List<LiveItem>();
            List<double> allLive = null;
            for (int i = 0; i < items; i++)
            {
                var m = new AgeingManager(preset, SeedMix.SlotSeed(1, i), size);
                live.Add(new LiveItem { Manager = m, Albedo = m.Albedo(), Height = m.Height() });
            }
            Console.WriteLine("live: set-up {0:F1} ms for {1} managers", sw.Elapsed.TotalMilliseconds, items);

            foreach (double speed in new[] { DaysPerSecond, FastDaysPerSecond })
            foreach (bool budgeted in new[] { true, false })
            {
                for (int i = 0; i < live.Count; i++)
                {
                    LiveItem it = live[i];
                    it.Manager.Seek(it.Manager.StartDay);
                    it.Manager.TakeChanged();
                    it.Tracker = new LiveAgeingTracker((i % 5) * 0.5f, it.Manager.StartDay, it.Manager.EndDay, it.Manager.TimeStep);
                    it.RectTexels = 0;
                }
                var scheduler = new LiveAgeingScheduler(items) { BudgetMilliseconds = budgeted ? budget : 1e6 };
                foreach (LiveItem it in live) scheduler.Add(it);
                var clock = new AgeingTimeline(0, speed);
                var cost = new List<double>(frames);
                long updates = 0;
                long gcBefore = GC.CollectionCount(0);
                var m = typeof(GC).GetMethod("GetAllocatedBytesForCurrentThread", Type.EmptyTypes);
                Func<long> allocated = m == null ? null : (Func<long>)Delegate.CreateDelegate(typeof(Func<long>), m);
                long bytes = 0;
                for (int f = 0; f < frames; f++)
                {
                    long a0 = allocated != null ? allocated() : 0;
                    long t0 = Stopwatch.GetTimestamp();
                    clock.Advance(1.0 / Hz);
                    updates += scheduler.Tick(clock.Day);
                    long t1 = Stopwatch.GetTimestamp();
                    if (allocated != null && f >= 10) bytes += allocated() - a0; // after the first frames' one-off growth
                    cost.Add((t1 - t0) * 1000.0 / Stopwatch.Frequency);
                }
                long rect = 0;
                foreach (LiveItem it in live) rect += it.RectTexels;
                double mean = 0;
                foreach (double c in cost) mean += c;
                mean /= cost.Count;
                if (!budgeted && speed == DaysPerSecond) allLive = cost;
                Console.WriteLine("live at " + speed + " days/s {0}: per frame median {1:F3} ms, p99 {2:F3} ms, mean {3:F3} ms; {4:F1} item updates a frame (an item refreshed every {8:F1} simulated days); {5:F0} changed texels copied a frame; {7} bytes allocated a frame; gen-0 GCs {6}",
                    budgeted ? "with a " + budget + " ms budget" : "unbudgeted (every item whose step changed, every frame)",
                    Median(cost), Percentile(cost, 0.99), mean, updates / (double)frames, rect / (double)frames, GC.CollectionCount(0) - gcBefore,
                    allocated != null ? (bytes / (double)Math.Max(1, frames - 10)).ToString("F1") : "(unknown)",
                    updates > 0 ? items / (updates / (double)frames) * speed / Hz : double.PositiveInfinity);
            }
            foreach (LiveItem it in live) it.Manager.Dispose();
            ShelfPath(preset, items, size, frames, Hz, DaysPerSecond, allLive);

            // Baked mode: a bake per item once; per frame only the clock (one global shader float).
            sw.Restart();
            int bakes = Math.Min(items, 20);
            var baked = new List<AgeingBake>();
            for (int i = 0; i < bakes; i++) baked.Add(AgeingBake.Create(preset, SeedMix.SlotSeed(1, i), size));
            double bakeMs = sw.Elapsed.TotalMilliseconds / bakes;
            var clock2 = new AgeingTimeline(0, DaysPerSecond);
            var bakedCost = new List<double>(frames);
            for (int f = 0; f < frames; f++)
            {
                long t0 = Stopwatch.GetTimestamp();
                clock2.Advance(1.0 / Hz);
                bakedCost.Add((Stopwatch.GetTimestamp() - t0) * 1000.0 / Stopwatch.Frequency);
            }
            // For comparison: compositing on the CPU instead of the shader, one item at one day.
            var albedo = new byte[4 * size * size];
            var height = new ushort[size * size];
            var composite = new List<double>();
            unsafe
            {
                fixed (byte* a = albedo)
                fixed (ushort* h = height)
                    for (int r = 0; r < 20; r++)
                    {
                        long t0 = Stopwatch.GetTimestamp();
                        baked[r % bakes].Composite(baked[0].StartDay + (baked[0].EndDay - baked[0].StartDay) * (r + 1) / 21.0, a, albedo.Length, h, height.Length);
                        composite.Add((Stopwatch.GetTimestamp() - t0) * 1000.0 / Stopwatch.Frequency);
                    }
            }
            // The timer above surrounds only AgeingTimeline.Advance: the one scene clock a baked
            // shelf keeps on the CPU, whatever its item count; the shader's work is on the GPU and
            // not measured here.
            Console.WriteLine("baked: bake {0:F1} ms an item (once, at load); CPU per frame: the scene clock's advance, median {1:F4} ms (one clock for the shelf, no per-item CPU work; the GPU composite is not measured here); a CPU composite instead would cost {2:F3} ms an item",
                bakeMs, Median(bakedCost), Median(composite));
            foreach (AgeingBake b in baked) b.Dispose();
        }
        return 0;
    }
}
