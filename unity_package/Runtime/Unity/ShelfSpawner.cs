// Fills a shelf's slots with produce: the ShelfPlanner's random policy from a study seed (species
// mix, deformity mix, jitter), or a curated ShelfLayout asset. Same study seed → same shelf.
// A layout's slots whose stimulus it has baked (ShelfLayout.FindBaked) are built from the baked
// assets, with no native generation; the others are generated, and one log line says why
// (BakeUsePolicy decides, in plain C#).

using System.Collections.Generic;
using Ripe.Layout;
using UnityEngine;

namespace Ripe
{
    /// <summary>Spawns ProduceItems into a grid of slots inside a box (this transform's local space:
    /// x across, y up from the shelf's floor, z from front to back, centred on the origin).</summary>
    [AddComponentMenu("Ripe/Shelf Spawner")]
    public sealed partial class ShelfSpawner : MonoBehaviour
    {
        [Tooltip("Inside of the shelf in metres: width (x), clearance (y), depth (z).")]
        [SerializeField] Vector3 size = new Vector3(1.2f, 0.3f, 0.4f);
        [SerializeField] int columns = 8;
        [SerializeField] int rows = 3;
        [Tooltip("Smallest gap between items and to the walls, in metres.")]
        [SerializeField] float margin = ShelfBox.DefaultMargin;

        [Tooltip("Every slot's seed and jitter derive from this.")]
        [SerializeField] ulong studySeed = 1;
        [SerializeField] SpeciesShare[] species = { new SpeciesShare("granny_smith", 1) };
        [SerializeField] DeformityShare[] deformities = { new DeformityShare(0.1f, 3), new DeformityShare(0.8f, 1) };
        [Range(0f, 1f)] [SerializeField] float positionJitter = 0.8f;
        [Range(0f, 180f)] [SerializeField] float yawJitterDegrees = 180f;
        [Tooltip("Start day of every item (the random policy).")]
        [SerializeField] float startDay = 0f;

        [Tooltip("A curated layout; when set it replaces the random policy.")]
        [SerializeField] ShelfLayout layout = null;

        [SerializeField] AgeingMode ageing = AgeingMode.Live;
        [Tooltip("Ageing texture size of every item, in texels (square): 512 costs 2 MiB of GPU memory an item live (1.5 MiB and its mip maps), 256 a quarter of it.")]
        [SerializeField] int textureSize = 512;
        [SerializeField] bool spawnOnStart = true;
        [Tooltip("Lay each item as it rests on a flat shelf (set down upright and let go: bananas and carrots on their sides); off: every item upright as generated.")]
        [SerializeField] bool restPose = true;

        readonly List<ProduceItem> _items = new List<ProduceItem>();

        /// <summary>The items spawned, in slot order.</summary>
        public IReadOnlyList<ProduceItem> Items { get { return _items; } }

        /// <summary>The planner's settings from the inspector's fields.</summary>
        public ShelfPlanSettings Settings()
        {
            return new ShelfPlanSettings
            {
                StudySeed = studySeed,
                Box = new ShelfBox { Width = size.x, Height = size.y, Depth = size.z, Columns = columns, Rows = rows, Margin = margin },
                Species = species,
                Deformities = deformities,
                PositionJitter = positionJitter,
                YawJitterDegrees = yawJitterDegrees,
            };
        }

        /// <summary>Where the last <see cref="Spawn"/> spent its time (the spawn benchmark prints it).</summary>
        public SpawnTimes LastSpawnTimes { get; private set; }

        /// <summary>Removes the spawned items and spawns the shelf again.</summary>
        public void Spawn()
        {
            long start = System.Diagnostics.Stopwatch.GetTimestamp();
            _times = new SpawnTimes();
            Despawn();
            ShelfPlanSettings settings = Settings();
            SlotPlan[] plan;
            float[] startDays;
            string[] hashes;
            FromPolicyOrLayout(settings, out plan, out startDays, out hashes);

            var itemOfSlot = new Dictionary<int, ProduceItem>();
            BakeUseReport bakeReport = layout != null ? new BakeUseReport() : null;

            // Per species, the native work (every LOD of an item from one generation, its ageing
            // object from the species' shared preparation, its rest pose) runs on worker threads,
            // one per core, while this thread builds the Unity objects of the items already made
            // (SpawnPipeline). Slots of the same preset (id and, from a layout, content hash) form one group.
            var bySpecies = new Dictionary<string, List<SlotPlan>>();
            var order = new List<string>();
            foreach (SlotPlan slot in plan)
            {
                if (layout != null && SpawnFromBake(slot, startDays[slot.Slot], hashes[slot.Slot], bakeReport, itemOfSlot)) continue;
                string key = slot.PresetId + "\n" + hashes[slot.Slot];
                List<SlotPlan> group;
                if (!bySpecies.TryGetValue(key, out group))
                {
                    group = new List<SlotPlan>();
                    bySpecies.Add(key, group);
                    order.Add(key);
                }
                group.Add(slot);
            }
            if (bakeReport != null && bakeReport.HasFallbacks)
                Debug.Log(bakeReport.Message(layout.name), this);
            double sceneDay = AgeingSurface.FirstSceneDay(ageing);
            try
            {
                SpawnGenerated(order, bySpecies, startDays, hashes, sceneDay, itemOfSlot);
            }
            catch
            {
                // No half-built shelf: the items made before the failure go too, their native
                // objects at once (an item whose GameObject never became active in the hierarchy
                // gets no OnDestroy from Unity).
                foreach (ProduceItem made in itemOfSlot.Values)
                    DestroyItem(made);
                throw;
            }

            var bounds = new List<ItemBounds>(plan.Length);
            var slots = new List<int>(plan.Length);
            foreach (SlotPlan slot in plan)
            {
                ProduceItem item = itemOfSlot[slot.Slot];
                _items.Add(item);
                bounds.Add(restPose ? UnityConvert.ToItemBounds(item.RestedBounds, item.LiesAlongBoard) : UnityConvert.ToItemBounds(item.LocalBounds));
                slots.Add(slot.Slot);
            }

            SlotPlacement[] placed = ShelfPlanner.Place(settings, slots, bounds);
            for (int i = 0; i < placed.Length; i++)
            {
                Transform t = _items[i].transform;
                t.localPosition = UnityConvert.ToVector3(placed[i].Position);
                // The rest rotation first (in the item's frame), then the slot's yaw about +y: the
                // planner stood the rested bounds on the floor and turned them by that yaw.
                Quaternion yaw = Quaternion.Euler(0f, placed[i].YawDegrees, 0f);
                t.localRotation = restPose ? yaw * _items[i].RestRotation : yaw;
            }
            _times.Total = (System.Diagnostics.Stopwatch.GetTimestamp() - start) / (double)System.Diagnostics.Stopwatch.Frequency;
            LastSpawnTimes = _times;
        }

        SpawnTimes _times;

        // Worker threads of a spawn's pipeline: one per core (0: that default; the spawn benchmark
        // sets others to compare, RIPE_SPAWN_WORKERS).
        internal static int s_WorkersOverride;

        // Encode runtime-ASTC baked bases on the main thread as each item is built, as before
        // they moved to the workers (the spawn benchmark and a test compare the two).
        internal static bool s_AstcOnMainThread;

        static int SpawnWorkers()
        {
            return s_WorkersOverride > 0 ? s_WorkersOverride : System.Environment.ProcessorCount;
        }

        // The generated slots, one species group at a time through a SpawnPipeline: the native
        // work on worker threads, each item's Unity objects here, in slot order within the group.
        void SpawnGenerated(List<string> order, Dictionary<string, List<SlotPlan>> bySpecies, float[] startDays, string[] hashes, double sceneDay, Dictionary<int, ProduceItem> itemOfSlot)
        {
            foreach (string key in order)
            {
                List<SlotPlan> group = bySpecies[key];
                Preset preset = ResolvePreset(group[0].PresetId, hashes[group[0].Slot]);
                var seeds = new ulong[group.Count];
                var defs = new float[group.Count];
                var days = new float[group.Count];
                for (int i = 0; i < group.Count; i++) { seeds[i] = group[i].Seed; defs[i] = group[i].Deformity; days[i] = startDays[group[i].Slot]; }
                AgeingPreparation prep = RipeSession.Preparation(preset, textureSize);
                // A baked base that becomes ASTC is encoded on the workers (about 80 ms an item at
                // 512²), unless a comparison asks for the main thread (s_AstcOnMainThread).
                bool astcOnWorkers = !s_AstcOnMainThread && AgeingSurface.BaseIsRuntimeAstc(textureSize);
                var work = new SpawnPipeline(preset, seeds, defs, days, prep, ageing, sceneDay, SpawnWorkers(), astcOnWorkers);
                try
                {
                    double f = 1.0 / System.Diagnostics.Stopwatch.Frequency;
                    for (int i = 0; i < group.Count; i++)
                    {
                        long t0 = System.Diagnostics.Stopwatch.GetTimestamp();
                        SpawnPipeline.Item made = work.Take(i);
                        long t1 = System.Diagnostics.Stopwatch.GetTimestamp();
                        _times.MainWait += (t1 - t0) * f;
                        _times.Generated++;
                        try
                        {
                            SlotPlan slot = group[i];
                            ProduceItem item = NewItem(slot, startDays[slot.Slot]);
                            itemOfSlot[slot.Slot] = item; // from here a failure destroys it with the rest
                            System.IDisposable mine = made.Ageing;
                            made.Ageing = null; // the item owns it now, on every path (a Build that throws disposes it)
                            item.Build(preset, made.Lods, mine, made.Facts);
                            item.gameObject.SetActive(true);
                            string expected = hashes[slot.Slot];
                            if (!string.IsNullOrEmpty(expected) && expected != item.PresetHash)
                                Debug.LogError(string.Format("Ripe: slot {0} of layout '{1}' was curated with preset {2} hash {3}, the loaded preset's hash is {4}: the stimulus differs from the curated one",
                                    slot.Slot, layout != null ? layout.name : "", slot.PresetId, expected, item.PresetHash), this);
                        }
                        finally
                        {
                            made.Dispose(); // the LODs (copied into the Unity meshes) and an ageing object no item took
                            _times.MainBuild += (System.Diagnostics.Stopwatch.GetTimestamp() - t1) * f;
                        }
                    }
                }
                finally
                {
                    work.Dispose();
                    work.AddTimes(ref _times);
                }
            }
        }

        // A layout slot from its bake when the layout has a current one (same preset hash, seed and
        // deformity; mesh asset present): true when the item was built, false to generate it.
        bool SpawnFromBake(SlotPlan slot, float slotStartDay, string hash, BakeUseReport report, Dictionary<int, ProduceItem> itemOfSlot)
        {
            BakedVariant bake = layout.FindBaked(new SlotAssignment
            {
                Slot = slot.Slot, PresetId = slot.PresetId, PresetHash = hash ?? "", Seed = slot.Seed, Deformity = slot.Deformity,
            });
            BakeDecision decision = BakeUsePolicy.Decide(BakedVariant.FactsOf(bake), ageing == AgeingMode.Baked, RipeLibrary.OutputVersion);
            report.Add(slot.Slot, decision);
            if (decision.Use == BakeUse.Generate) return false;
            // Native ageing from a baked mesh still needs the preset (loading it is no generation).
            Preset preset = decision.Use == BakeUse.BakedMeshAndMaps ? null : ResolvePreset(slot.PresetId, hash);
            if (preset != null && !string.IsNullOrEmpty(hash) && preset.Hash != hash)
                Debug.LogError(string.Format("Ripe: slot {0} of layout '{1}' was curated with preset {2} hash {3}, the loaded preset's hash is {4}: its ageing differs from the curated one",
                    slot.Slot, layout.name, slot.PresetId, hash, preset.Hash), this);
            ProduceItem item = NewItem(slot, slotStartDay);
            item.BuildFromBake(bake, decision.Use == BakeUse.BakedMeshAndMaps, preset);
            item.gameObject.SetActive(true);
            itemOfSlot[slot.Slot] = item;
            return true;
        }

        // A slot's item, configured while its GameObject is inactive: AddComponent on an active
        // object runs Awake at once, which would build a default item before Configure. Awake and
        // OnEnable run when the caller activates it after Build.
        ProduceItem NewItem(SlotPlan slot, float slotStartDay)
        {
            var go = new GameObject(string.Format("Slot {0:00} {1}", slot.Slot, slot.PresetId));
            go.SetActive(false);
            go.transform.SetParent(transform, false);
            ProduceItem item = go.AddComponent<ProduceItem>();
            item.Configure(slot.PresetId, slot.Seed, slot.Deformity, slotStartDay, ageing);
            ApplyLevel(item, slot.Slot);
            item.TextureSize = textureSize;
            return item;
        }

        // A layout's preset: its preset asset with that content hash when the layout has one (a
        // custom preset), else the built-in preset of that id. Presets from assets are the
        // spawner's, freed when it is destroyed.
        Preset ResolvePreset(string id, string hash)
        {
            Preset p;
            if (layout != null && !string.IsNullOrEmpty(hash))
            {
                if (_fromAssets.TryGetValue(hash, out p)) return p;
                PresetAsset asset = layout.FindPreset(hash);
                if (asset != null)
                {
                    p = Preset.FromJson(asset.Json);
                    _fromAssets.Add(hash, p);
                    return p;
                }
            }
            return ProduceItem.SharedBuiltin(id);
        }

        readonly Dictionary<string, Preset> _fromAssets = new Dictionary<string, Preset>();

        void OnDestroy()
        {
            Despawn();
            foreach (Preset p in _fromAssets.Values) p.Dispose();
            _fromAssets.Clear();
        }

        /// <summary>Destroys the spawned items; their native objects are freed at once.</summary>
        public void Despawn()
        {
            foreach (ProduceItem item in _items)
                DestroyItem(item);
            _items.Clear();
        }

        // Frees an item's native objects now and destroys its GameObject at the frame's end. Unity
        // calls OnDestroy only on objects that were once active, so an item spawned under an
        // inactive shelf, or one whose Build failed, would otherwise keep its manager until the
        // finalizer (MonoBehaviour.OnDestroy: "only called on game objects that have previously
        // been active").
        static void DestroyItem(ProduceItem item)
        {
            if (item == null) return;
            item.ReleaseNative();
            Destroy(item.gameObject);
        }

        void FromPolicyOrLayout(ShelfPlanSettings settings, out SlotPlan[] plan, out float[] startDays, out string[] hashes)
        {
            int n = settings.Box.SlotCount;
            startDays = new float[n];
            hashes = new string[n];
            if (layout == null)
            {
                plan = ShelfPlanner.Assign(settings);
                for (int i = 0; i < n; i++) startDays[i] = startDay;
                return;
            }
            IReadOnlyList<SlotAssignment> assigned = PlainLayoutSlots(); // level slots resolved (ShelfSpawner.Levels.cs)
            var list = new List<SlotPlan>(assigned.Count);
            foreach (SlotAssignment a in assigned)
            {
                if (a == null) continue;
                if (a.Slot < 0 || a.Slot >= n)
                    throw new ShelfPlanException("layout '" + layout.name + "' names slot " + a.Slot + ", the shelf has " + n + " slots (" + columns + " × " + rows + ")");
                list.Add(new SlotPlan
                {
                    Slot = a.Slot,
                    Column = a.Slot % columns,
                    Row = a.Slot / columns,
                    PresetId = a.PresetId,
                    Deformity = a.Deformity,
                    Seed = a.Seed,
                });
                startDays[a.Slot] = a.StartDay;
                hashes[a.Slot] = a.PresetHash;
            }
            plan = list.ToArray();
        }

        void Start()
        {
            if (spawnOnStart) Spawn();
        }
    }
}
