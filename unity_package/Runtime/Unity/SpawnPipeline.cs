// The native half of a spawn on worker threads while the main thread builds Unity objects
// (a producer–consumer pipeline over one species' group of items, in slot order).
//
// Each worker takes the next few items of the group (an atomic counter over chunks of
// ChunkItems), generates their LODs in one native batch on its own thread
// (ProduceMesh.GenerateBatchLods, threads 1: the same meshes byte for byte as any other batch),
// makes each item's ageing object from the species' shared preparation (a live manager sought to
// the day its surface first shows, or a whole bake in baked and hybrid mode) and LOD 0's facts
// (rest rotation, rested bounds, volume: ProduceItem.FactsOf); where the device samples ASTC
// but not BC, a bake's base is encoded there too (AstcEncoder.EncodeBakeBase). The main thread takes the items in
// order (Take waits for the next one) and makes every GameObject, Mesh, Texture and component
// itself: no Unity object is created or touched off the main thread.
//
// Before this, a spawn ran three phases one after the other: every mesh (native threads), every
// ageing object (Parallel.For), then the Unity objects and each live manager's seek on the main
// thread alone, so one core idled for the whole last phase.

using System;
using System.Runtime.ExceptionServices;
using System.Threading;

namespace Ripe
{
    /// <summary>Where a <see cref="ShelfSpawner"/>'s last Spawn spent its time, in seconds of each
    /// thread's clock (Stopwatch: a thread waiting for a core counts), worker times summed over the
    /// spawn's worker threads.</summary>
    public struct SpawnTimes
    {
        /// <summary>The whole Spawn call (main thread).</summary>
        public double Total;
        /// <summary>Main thread: the generated items' Unity objects (GameObjects, meshes, materials,
        /// textures and their first upload, components).</summary>
        public double MainBuild;
        /// <summary>Main thread: waiting for the workers' next item.</summary>
        public double MainWait;
        /// <summary>Workers: native mesh generation, every LOD.</summary>
        public double WorkerMeshes;
        /// <summary>Workers: ageing objects (live managers made from the shared preparation and
        /// sought to their first day, or bakes).</summary>
        public double WorkerAgeing;
        /// <summary>Workers: baked bases encoded as ASTC 6 × 6 with their mip chains, where the
        /// device samples ASTC but not BC (0 elsewhere; the main thread only loads the blocks).</summary>
        public double WorkerBaseAstc;
        /// <summary>Workers: LOD 0's rest pose, rested bounds and volume.</summary>
        public double WorkerFacts;
        /// <summary>Worker threads started (over every species group).</summary>
        public int Workers;
        /// <summary>Items generated (not built from a layout's bake).</summary>
        public int Generated;
    }

    /// <summary>A bake made on a spawn's worker with its base's ASTC 6 × 6 blocks, whole mip
    /// chain (<see cref="AstcEncoder.EncodeBakeBase"/>): what the surface then only loads.
    /// Owns the bake until <see cref="TakeBake"/>.</summary>
    internal sealed class BakeWithAstcBase : IDisposable
    {
        AgeingBake _bake;

        internal BakeWithAstcBase(AgeingBake bake, byte[] astcBase)
        {
            _bake = bake;
            AstcBase = astcBase;
        }

        /// <summary>The base's blocks, every level, in LoadRawTextureData's order.</summary>
        internal byte[] AstcBase { get; private set; }

        /// <summary>The bake; the caller owns it from here.</summary>
        internal AgeingBake TakeBake()
        {
            AgeingBake b = _bake;
            _bake = null;
            return b;
        }

        public void Dispose()
        {
            if (_bake != null) _bake.Dispose();
            _bake = null;
        }
    }

    internal sealed class SpawnPipeline : IDisposable
    {
        /// <summary>One item's native work, handed to the main thread.</summary>
        internal sealed class Item
        {
            internal ProduceMesh[] Lods;
            internal IDisposable Ageing;
            internal ProduceItem.MeshFacts Facts;

            internal void Dispose()
            {
                if (Lods != null)
                    foreach (ProduceMesh m in Lods)
                        if (m != null) m.Dispose();
                Lods = null;
                if (Ageing != null) Ageing.Dispose();
                Ageing = null;
            }
        }

        // Items a worker generates in one native batch: small, so the first item reaches the main
        // thread soon and the workers finish together; the batch's per-call work (the preset's
        // hash, the cached base shape) is shared anyway.
        const int ChunkItems = 2;

        readonly Preset _preset;
        readonly ulong[] _seeds;
        readonly float[] _deformities;
        readonly float[] _startDays;
        readonly AgeingPreparation _prep;
        readonly bool _baked;
        readonly bool _astcBase;
        readonly double _sceneDay;
        readonly Item[] _ready;
        readonly bool[] _taken;
        readonly Thread[] _threads;
        readonly object _lock = new object();
        int _nextChunk = -1;
        volatile bool _stop;
        ExceptionDispatchInfo _error;
        long _meshTicks, _ageingTicks, _astcTicks, _factsTicks;

        /// <summary>Adds the workers' times to <paramref name="times"/> (after Dispose).</summary>
        internal void AddTimes(ref SpawnTimes times)
        {
            double f = 1.0 / System.Diagnostics.Stopwatch.Frequency;
            times.WorkerMeshes += Interlocked.Read(ref _meshTicks) * f;
            times.WorkerAgeing += Interlocked.Read(ref _ageingTicks) * f;
            times.WorkerBaseAstc += Interlocked.Read(ref _astcTicks) * f;
            times.WorkerFacts += Interlocked.Read(ref _factsTicks) * f;
            times.Workers += _threads.Length;
        }

        /// <summary>Starts the workers for items (seeds[i], deformities[i]) of <paramref name="preset"/>
        /// with their ageing from <paramref name="prep"/> in <paramref name="mode"/>; a live or frozen
        /// item i is sought to the day its surface first shows at <paramref name="sceneDay"/> with start
        /// day startDays[i]. <paramref name="threads"/> workers (at most one per chunk). With
        /// <paramref name="astcBase"/> (baked and hybrid modes; the caller asks
        /// <see cref="AgeingSurface.BaseIsRuntimeAstc"/> on the main thread), each bake comes with
        /// its base's ASTC blocks (<see cref="BakeWithAstcBase"/>).</summary>
        internal SpawnPipeline(Preset preset, ulong[] seeds, float[] deformities, float[] startDays, AgeingPreparation prep, AgeingMode mode, double sceneDay, int threads)
            : this(preset, seeds, deformities, startDays, prep, mode, sceneDay, threads, false)
        {
        }

        /// <summary>As the constructor above; with <paramref name="astcBase"/>, bakes come with
        /// their base's ASTC blocks.</summary>
        internal SpawnPipeline(Preset preset, ulong[] seeds, float[] deformities, float[] startDays, AgeingPreparation prep, AgeingMode mode, double sceneDay, int threads, bool astcBase)
        {
            if (preset == null) throw new ArgumentNullException("preset");
            if (prep == null) throw new ArgumentNullException("prep");
            if (seeds == null || deformities == null || startDays == null) throw new ArgumentNullException(seeds == null ? "seeds" : deformities == null ? "deformities" : "startDays");
            if (deformities.Length != seeds.Length || startDays.Length != seeds.Length)
                throw new ArgumentException("seeds, deformities and start days differ in length (" + seeds.Length + ", " + deformities.Length + ", " + startDays.Length + ")");
            _preset = preset;
            _seeds = seeds;
            _deformities = deformities;
            _startDays = startDays;
            _prep = prep;
            _baked = mode == AgeingMode.Baked || mode == AgeingMode.Hybrid; // hybrid items start from their bake
            _sceneDay = sceneDay;
            _astcBase = astcBase && _baked;
            _ready = new Item[seeds.Length];
            _taken = new bool[seeds.Length];
            int chunks = (seeds.Length + ChunkItems - 1) / ChunkItems;
            _threads = new Thread[Math.Max(0, Math.Min(Math.Max(1, threads), chunks))];
            for (int t = 0; t < _threads.Length; t++)
            {
                _threads[t] = new Thread(Work) { IsBackground = true, Name = "Ripe spawn " + t };
                _threads[t].Start();
            }
        }

        /// <summary>Item <paramref name="index"/>'s native work, waiting for it; the caller owns
        /// what it returns. Rethrows a worker's exception (the first one) instead when the item was
        /// not made.</summary>
        internal Item Take(int index)
        {
            if (index < 0 || index >= _ready.Length) throw new ArgumentOutOfRangeException("index", index, "the pipeline has " + _ready.Length + " items");
            lock (_lock)
            {
                if (_taken[index]) throw new InvalidOperationException("item " + index + " was taken already");
                while (_ready[index] == null && _error == null) Monitor.Wait(_lock);
                Item item = _ready[index];
                if (item == null) _error.Throw();
                _ready[index] = null;
                _taken[index] = true;
                return item;
            }
        }

        void Work()
        {
            while (!_stop)
            {
                int chunk = Interlocked.Increment(ref _nextChunk);
                int lo = chunk * ChunkItems;
                if (lo >= _seeds.Length) return;
                int count = Math.Min(ChunkItems, _seeds.Length - lo);
                var made = new Item[count];
                try
                {
                    var seeds = new ulong[count];
                    var deformities = new float[count];
                    Array.Copy(_seeds, lo, seeds, 0, count);
                    Array.Copy(_deformities, lo, deformities, 0, count);
                    long t0 = System.Diagnostics.Stopwatch.GetTimestamp();
                    ProduceMesh[][] lods = ProduceMesh.GenerateBatchLods(_preset, seeds, deformities, 1);
                    for (int j = 0; j < count; j++) made[j] = new Item { Lods = lods[j] };
                    long t1 = System.Diagnostics.Stopwatch.GetTimestamp();
                    Interlocked.Add(ref _meshTicks, t1 - t0);
                    for (int j = 0; j < count && !_stop; j++)
                    {
                        Item item = made[j];
                        t0 = System.Diagnostics.Stopwatch.GetTimestamp();
                        if (_baked)
                        {
                            // The item's own base: its spawned branches wear the body's skin
                            // where they join it (the species' base for an item without one).
                            AgeingBake bake = AgeingBake.Create(_prep, item.Lods[0], seeds[j]);
                            item.Ageing = bake;
                            if (_astcBase)
                            {
                                long a0 = System.Diagnostics.Stopwatch.GetTimestamp();
                                byte[] blocks = AstcEncoder.EncodeBakeBase(bake, _prep.Size);
                                item.Ageing = new BakeWithAstcBase(bake, blocks);
                                long a1 = System.Diagnostics.Stopwatch.GetTimestamp();
                                Interlocked.Add(ref _astcTicks, a1 - a0);
                                t0 += a1 - a0; // counted apart from the bake
                            }
                        }
                        else
                        {
                            var manager = new AgeingManager(_prep, item.Lods[0], seeds[j]);
                            item.Ageing = manager;
                            AgeingSurface.SeekToFirstDay(manager, _startDays[lo + j], _sceneDay);
                        }
                        t1 = System.Diagnostics.Stopwatch.GetTimestamp();
                        item.Facts = ProduceItem.FactsOf(item.Lods[0]);
                        Interlocked.Add(ref _ageingTicks, t1 - t0);
                        Interlocked.Add(ref _factsTicks, System.Diagnostics.Stopwatch.GetTimestamp() - t1);
                        lock (_lock)
                        {
                            _ready[lo + j] = item;
                            made[j] = null; // the pipeline holds it now
                            Monitor.PulseAll(_lock);
                        }
                    }
                }
                catch (Exception e)
                {
                    lock (_lock)
                    {
                        if (_error == null) _error = ExceptionDispatchInfo.Capture(e);
                        _stop = true;
                        Monitor.PulseAll(_lock);
                    }
                }
                finally
                {
                    foreach (Item item in made)
                        if (item != null) item.Dispose();
                }
            }
        }

        /// <summary>Stops the workers (each finishes the item it is on), waits for them and frees
        /// every item not taken.</summary>
        public void Dispose()
        {
            _stop = true;
            foreach (Thread t in _threads) t.Join();
            lock (_lock)
            {
                for (int i = 0; i < _ready.Length; i++)
                {
                    if (_ready[i] != null) _ready[i].Dispose();
                    _ready[i] = null;
                }
            }
        }
    }
}
