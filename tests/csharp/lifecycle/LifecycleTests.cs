// The Unity layer through Unity's component lifecycle, on Mono against the behaving stand-in
// (tests/unity_stub: AddComponent runs Awake/OnEnable on active objects, Destroy is deferred to
// the frame's end and destroyed objects compare equal to null, SystemInfo answers format and
// copy support, textures keep what reached the "GPU") and the real native library.
using System;
using System.Collections.Generic;
using System.Reflection;
using NUnit.Framework;
using Ripe.Layout;
using UnityEngine;

namespace Ripe.Tests.Lifecycle
{
    static class Fixture
    {
        public static void Set(object target, string field, object value)
        {
            FieldInfo f = target.GetType().GetField(field, BindingFlags.Instance | BindingFlags.NonPublic | BindingFlags.Public);
            if (f == null) throw new MissingFieldException(target.GetType().Name, field);
            f.SetValue(target, value);
        }

        public static T Get<T>(object target, string field)
        {
            FieldInfo f = target.GetType().GetField(field, BindingFlags.Instance | BindingFlags.NonPublic | BindingFlags.Public);
            return (T)f.GetValue(target);
        }

        // A player: the package's Resources materials exist; no shader can be found by name.
        public static void Player()
        {
            StandIn.Reset();
            StandIn.IsEditor = false;
            foreach (string path in new[] { RipeSession.ProduceMaterial, RipeSession.ProduceBakedMaterial, RipeSession.ProduceUrpMaterial, RipeSession.ProduceBakedUrpMaterial })
                StandIn.ResourceAssets[path] = new Material(StandIn.NewShader(path, false)) { name = path };
        }

        public static ShelfSpawner Spawner(int columns, int rows, AgeingMode mode, int textureSize)
        {
            var go = new GameObject("Shelf");
            go.SetActive(false); // configure before Start, as a scene file would
            ShelfSpawner s = go.AddComponent<ShelfSpawner>();
            Set(s, "columns", columns);
            Set(s, "rows", rows);
            Set(s, "size", new Vector3(0.12f * columns, 0.3f, 0.14f * rows));
            Set(s, "ageing", mode);
            Set(s, "textureSize", textureSize);
            Set(s, "species", new[] { new SpeciesShare(AgeingPresetId(), 1) });
            go.SetActive(true);
            return s;
        }

        static string s_Ageing;

        // The first built-in preset whose items age (live ageing needs p-systems).
        public static string AgeingPresetId()
        {
            if (s_Ageing != null) return s_Ageing;
            foreach (string id in Preset.BuiltinIds())
                using (Preset p = Preset.Builtin(id))
                using (var m = new AgeingManager(p, 1, 8))
                    if (m.PSystemCount > 0) return s_Ageing = id;
            return s_Ageing = Preset.BuiltinIds()[0];
        }
    }

    [TestFixture]
    public class StandInBehavesLikeUnity
    {
        sealed class Probe : MonoBehaviour
        {
            public readonly List<string> Calls = new List<string>();
            void Awake() { Calls.Add("Awake"); }
            void OnEnable() { Calls.Add("OnEnable"); }
            void Start() { Calls.Add("Start"); }
            void OnDisable() { Calls.Add("OnDisable"); }
            void OnDestroy() { Calls.Add("OnDestroy"); }
        }

        [SetUp] public void Clean() { StandIn.Reset(); }

        [Test]
        public void AddComponentAwakensAtOnceOnActiveObjectsAndOnActivationOtherwise()
        {
            var active = new GameObject("a").AddComponent<Probe>();
            CollectionAssert.AreEqual(new[] { "Awake", "OnEnable" }, active.Calls, "inside AddComponent");
            var go = new GameObject("b");
            go.SetActive(false);
            var later = go.AddComponent<Probe>();
            Assert.IsEmpty(later.Calls, "an inactive object's component waits");
            go.SetActive(true);
            CollectionAssert.AreEqual(new[] { "Awake", "OnEnable" }, later.Calls);
            StandIn.Frame();
            Assert.AreEqual("Start", later.Calls[2]);
        }

        [Test]
        public void DestroyIsDeferredThenTheObjectEqualsNull()
        {
            var p = new GameObject("c").AddComponent<Probe>();
            GameObject go = p.gameObject;
            UnityEngine.Object.Destroy(go);
            Assert.IsTrue(go != null, "alive until the frame ends");
            StandIn.Frame();
            Assert.IsTrue(go == null, "a destroyed object equals null");
            Assert.IsFalse((bool)p);
            Assert.IsFalse((object)p == null, "the C# object is still there");
            CollectionAssert.AreEqual(new[] { "Awake", "OnEnable", "Start", "OnDisable", "OnDestroy" }, p.Calls);
            Assert.Throws<MissingReferenceException>(() => { var t = p.transform; });
        }

        [Test]
        public void SystemInfoAnswersFormatsAndCopySupport()
        {
            Assert.IsTrue(SystemInfo.SupportsTextureFormat(TextureFormat.R16));
            StandIn.UnsupportedFormats.Add(TextureFormat.R16);
            Assert.IsFalse(SystemInfo.SupportsTextureFormat(TextureFormat.R16));
            Assert.AreEqual(TextureFormat.RHalf, TileUpload.HeightFormat());
            StandIn.UnsupportedFormats.Add(TextureFormat.RHalf);
            Assert.AreEqual(TextureFormat.RFloat, TileUpload.HeightFormat());
            Assert.Throws<ArgumentException>(() => SystemInfo.SupportsTextureFormat((TextureFormat)12345));
        }
    }

    [TestFixture]
    public class SpawningThroughTheLifecycle
    {
        [SetUp] public void Clean() { Fixture.Player(); }

        [Test]
        public void ASpawnedShelfBuildsEachSlotOnceInAPlayerWithoutShaderFind()
        {
            ShelfSpawner s = Fixture.Spawner(3, 2, AgeingMode.Frozen, 32);
            int meshesBefore = StandIn.MeshesCreated;
            StandIn.Frame(); // Start → Spawn
            Assert.AreEqual(6, s.Items.Count);
            int lods = ProduceMesh.LodCount(RipeSession.Builtin(Fixture.AgeingPresetId()));
            Assert.AreEqual(6 * lods, StandIn.MeshesCreated - meshesBefore, "one mesh per slot and LOD: no default item is built inside AddComponent");
            var seeds = new HashSet<ulong>();
            foreach (ProduceItem item in s.Items)
            {
                Assert.IsTrue(item.gameObject.activeInHierarchy);
                Assert.IsTrue(seeds.Add(item.Seed), "every slot its own seed");
                LODGroup g = item.GetComponent<LODGroup>();
                if (lods > 1)
                {
                    Assert.IsTrue(g != null);
                    Assert.AreEqual(lods, g.lodCount);
                    foreach (LOD l in g.GetLODs()) Assert.AreSame(item.GetComponent<MeshRenderer>().sharedMaterial, l.renderers[0].sharedMaterial, "one material per item, shared by its LODs");
                }
                Assert.AreEqual(RipeSession.ProduceMaterial, item.GetComponent<MeshRenderer>().sharedMaterial.name, "the material comes from Resources");
                Assert.IsTrue(item.GetComponent<MeshCollider>() != null && item.GetComponent<MeshCollider>().convex, "a convex collider to grab");
                Assert.That(item.Mass, Is.InRange(0.02f, 1.0f), "mass from volume × density: a fruit weighs grams to a kilogram");
                Assert.AreEqual(item.Mass, item.GetComponent<Rigidbody>().mass);
            }
            Assert.AreEqual(6, ProduceItem.Active.Count);
            Assert.IsEmpty(StandIn.LogsOf("Error"));
        }

        [Test]
        public void ItemsOfASpeciesShareOneAgeingPreparation()
        {
            int before = RipeSession.PreparationCount;
            ShelfSpawner s = Fixture.Spawner(4, 1, AgeingMode.Frozen, 24); // a size no other test uses
            StandIn.Frame();
            Assert.AreEqual(4, s.Items.Count);
            Assert.AreEqual(before + 1, RipeSession.PreparationCount, "one species at one size: one preparation");
        }

        [Test]
        public void DespawnedItemsAreNullAfterTheFrameAndLeaveTheActiveList()
        {
            ShelfSpawner s = Fixture.Spawner(2, 1, AgeingMode.Frozen, 16);
            StandIn.Frame();
            var items = new List<ProduceItem>(s.Items);
            s.Despawn();
            StandIn.Frame();
            foreach (ProduceItem i in items) Assert.IsTrue(i == null);
            Assert.AreEqual(0, ProduceItem.Active.Count);
        }

        [Test]
        public void ABakedLayoutSpawnsWithNoMeshGenerated()
        {
            string id = Fixture.AgeingPresetId();
            Preset preset = RipeSession.Builtin(id);
            var layout = ScriptableObject.CreateInstance<ShelfLayout>();
            var bakes = new List<BakedVariant>();
            for (int slot = 0; slot < 2; slot++)
            {
                ulong seed = 40 + (ulong)(slot % 1); // both slots show the same stimulus: one bake
                layout.Model.Assign(slot, new StimulusSpec(id, preset.Hash, seed, 0.25f), 0f);
                if (slot > 0) continue;
                using (ProduceMesh m = ProduceMesh.Generate(preset, seed, 0.25f, 0))
                    bakes.Add(new BakedVariant { PresetHash = preset.Hash, Seed = seed, Deformity = 0.25f, Mesh = ProduceMeshBuilder.Build(m) });
            }
            layout.SetBaked(bakes, layout.ComputeHash());
            ShelfSpawner s = Fixture.Spawner(2, 1, AgeingMode.Frozen, 16);
            Fixture.Set(s, "layout", layout);
            int meshes = StandIn.MeshesCreated;
            StandIn.Frame();
            Assert.AreEqual(2, s.Items.Count);
            Assert.AreEqual(meshes, StandIn.MeshesCreated, "no mesh generated: the bake's mesh asset is used");
            foreach (ProduceItem i in s.Items)
            {
                Assert.IsTrue(i.FromBake);
                Assert.That(i.Mass, Is.InRange(0.02f, 1.0f), "mass from the baked mesh's volume");
                Assert.AreSame(bakes[0].Mesh, i.GetComponent<MeshFilter>().sharedMesh, "one bake shared by the items of one stimulus");
            }
        }
    }

    [TestFixture]
    public class LayoutBakeInBakedMode
    {
        [SetUp] public void Clean() { Fixture.Player(); }

        [Test]
        public void ABakesMapsAndReliefReachTheMaterialAndItsAbsenceLeavesTheTemplatesHeight()
        {
            Assert.AreEqual(Ripe.Layout.BakedTextures.RampRows, AgeingBake.RampRows, "the layout's budget and policy use the shaders' ramp rows");
            string id = Fixture.AgeingPresetId();
            Preset preset = RipeSession.Builtin(id);
            var layout = ScriptableObject.CreateInstance<ShelfLayout>();
            var bakes = new List<BakedVariant>();
            for (int slot = 0; slot < 2; slot++)
            {
                ulong seed = 60 + (ulong)slot;
                layout.Model.Assign(slot, new StimulusSpec(id, preset.Hash, seed, 0f), 0f);
                using (ProduceMesh m = ProduceMesh.Generate(preset, seed, 0f, 0))
                    bakes.Add(new BakedVariant
                    {
                        PresetHash = preset.Hash, Seed = seed, Deformity = 0f, Mesh = ProduceMeshBuilder.Build(m),
                        Albedo = new Texture2D(8, 8, TextureFormat.RGBA32, false, true), Arrival = new Texture2D(8, 8, TextureFormat.RGBAHalf, false, true),
                        Departure = new Texture2D(8, 8, TextureFormat.RGBAHalf, false, true), Coverage = new Texture2D(8, 8, TextureFormat.RGBA32, false, true),
                        Ramps = new Texture2D(8, AgeingBake.RampRows, TextureFormat.RGBAFloat, false, true),
                        // Slot 1's bake predates the relief map.
                        Relief = slot == 0 ? new Texture2D(8, 8, TextureFormat.R16, false, true) : null,
                        Time = new Vector4(0f, 1f, 20f, 2f), RampDays = new Vector4(1f, 1f, 1f, 1f), HeightScaleMm = 1f,
                    });
            }
            layout.SetBaked(bakes, layout.ComputeHash());
            ShelfSpawner s = Fixture.Spawner(2, 1, AgeingMode.Baked, 8);
            Fixture.Set(s, "layout", layout);
            StandIn.Frame();
            Assert.AreEqual(2, s.Items.Count);
            for (int slot = 0; slot < 2; slot++)
            {
                ProduceItem item = s.Items[slot];
                Assert.IsTrue(item.FromBake);
                Material m = item.GetComponent<Renderer>().sharedMaterial;
                Assert.AreSame(bakes[slot].Arrival, m.GetTexture(Shader.PropertyToID("_RipeArrival")));
                if (slot == 0)
                    Assert.AreSame(bakes[0].Relief, m.GetTexture(AgeingSurface.HeightProperty), "the bake's relief is where the baked composite's height starts");
                else
                    Assert.IsNull(m.GetTexture(AgeingSurface.HeightProperty), "an older bake binds no relief (the template's default: no displacement)");
            }
        }
    }

    static class SkinPoints
    {
        // Bruises the item at the first of a few atlas points that lies on its skin and returns it:
        // the atlas layout is per species (band and caps), so no fixed point is on every skin.
        public static Vector2 Bruised(ProduceItem item, float radius)
        {
            foreach (float v in new[] { 0.6f, 0.5f, 0.4f, 0.3f, 0.7f, 0.2f })
                foreach (float u in new[] { 0.4f, 0.3f, 0.5f, 0.2f, 0.6f })
                    if (item.StartBruise(new Vector2(u, v), radius)) return new Vector2(u, v);
            Assert.Fail("none of the atlas points lies on the skin");
            return default(Vector2);
        }
    }

    [TestFixture]
    public class BakedAgeingThroughTheLifecycle
    {
        [SetUp] public void Clean() { Fixture.Player(); }

        [Test]
        public void BakedBaseIsBcCompressedOnDesktopAndEveryBakedMapLeavesCpuMemory()
        {
            ShelfSpawner s = Fixture.Spawner(1, 1, AgeingMode.Baked, 32);
            StandIn.Frame();
            Texture2D b = s.Items[0].Surface.Albedo;
            Assert.AreEqual(TextureFormat.DXT5, b.format);
            Assert.IsFalse(b.isReadable, "the CPU copy is freed");
        }

        [Test]
        public void WithoutBcOrAstcTheBakedBaseStaysRgba32()
        {
            StandIn.UnsupportedFormats.Add(TextureFormat.DXT5);
            StandIn.UnsupportedFormats.Add(TextureFormat.ASTC_6x6);
            ShelfSpawner s = Fixture.Spawner(1, 1, AgeingMode.Baked, 32);
            StandIn.Frame();
            Assert.AreEqual(TextureFormat.RGBA32, s.Items[0].Surface.Albedo.format);
        }

        // A headset (samples ASTC, not BC): the base is ASTC 6 × 6 with every level, and each
        // level's blocks are the native encoder's of the RGBA32 level the same item has where
        // neither format is sampled (so the chain, the level order and the sizes are right).
        [Test]
        public void WithAstcButNoBcTheBakedBaseIsAstcOfEveryLevel()
        {
            const int size = 64;
            StandIn.UnsupportedFormats.Add(TextureFormat.DXT5);
            StandIn.UnsupportedFormats.Add(TextureFormat.ASTC_6x6);
            ShelfSpawner plain = Fixture.Spawner(1, 1, AgeingMode.Baked, size);
            StandIn.Frame();
            Texture2D rgba = plain.Items[0].Surface.Albedo;
            var levels = new byte[rgba.mipmapCount][];
            for (int k = 0; k < levels.Length; k++) levels[k] = StandIn.GpuPixels(rgba, k);
            Fixture.Player();
            StandIn.UnsupportedFormats.Add(TextureFormat.DXT5);
            ShelfSpawner s = Fixture.Spawner(1, 1, AgeingMode.Baked, size);
            StandIn.Frame();
            Texture2D astc = s.Items[0].Surface.Albedo;
            Assert.AreEqual(TextureFormat.ASTC_6x6, astc.format);
            Assert.AreEqual(levels.Length, astc.mipmapCount, "the chain is kept");
            Assert.IsFalse(astc.isReadable, "the CPU copy is freed");
            long bytes = 0;
            for (int k = 0; k < levels.Length; k++)
            {
                int side = Math.Max(1, size >> k);
                byte[] want = AstcEncoder.Encode(levels[k], side, side);
                byte[] got = StandIn.GpuPixels(astc, k);
                CollectionAssert.AreEqual(want, got, "level " + k);
                bytes += got.Length;
            }
            Assert.AreEqual((11 * 11 + 6 * 6 + 3 * 3 + 2 * 2 + 1 + 1 + 1) * 16, bytes, "16 bytes a 6 × 6 block, partial blocks whole");
            Assert.AreEqual(0, StandIn.Logs.FindAll(l => l.Key == "Error").Count, "no error logged");
        }

        // Where the device samples ASTC but not BC, a spawn's workers encode the baked bases and
        // the main thread only loads the blocks: the same bytes on the GPU as the main thread's
        // own encoding (the path before, ShelfSpawner.s_AstcOnMainThread, and that of an item
        // built alone), and no level encoded on the main thread (21 before: 3 items × 7 levels).
        [Test]
        public void ASpawnEncodesItsAstcBasesOnTheWorkersWithTheMainThreadsBytes()
        {
            const int size = 64, items = 3;
            FieldInfo onMain = typeof(ShelfSpawner).GetField("s_AstcOnMainThread", BindingFlags.Static | BindingFlags.NonPublic);
            Assert.IsNotNull(onMain, "ShelfSpawner.s_AstcOnMainThread");
            var gpu = new Dictionary<bool, List<byte[]>>();
            var encodedHere = new Dictionary<bool, long>();
            try
            {
                foreach (bool main in new[] { true, false })
                {
                    Fixture.Player();
                    StandIn.UnsupportedFormats.Add(TextureFormat.DXT5);
                    onMain.SetValue(null, main);
                    long before = AstcEncoder.LevelsEncodedOnThisThread;
                    ShelfSpawner s = Fixture.Spawner(items, 1, AgeingMode.Baked, size);
                    StandIn.Frame();
                    encodedHere[main] = AstcEncoder.LevelsEncodedOnThisThread - before;
                    Assert.AreEqual(items, s.Items.Count);
                    var levels = new List<byte[]>();
                    foreach (ProduceItem item in s.Items)
                    {
                        Texture2D t = item.Surface.Albedo;
                        Assert.AreEqual(TextureFormat.ASTC_6x6, t.format);
                        Assert.AreEqual(7, t.mipmapCount);
                        Assert.IsFalse(t.isReadable, "the CPU copy is freed");
                        for (int k = 0; k < t.mipmapCount; k++) levels.Add(StandIn.GpuPixels(t, k));
                    }
                    gpu[main] = levels;
                    SpawnTimes times = s.LastSpawnTimes;
                    Console.WriteLine("ASTC bases encoded {0}: main thread building {1:F2} ms an item, workers encoding {2:F2} ms an item, levels encoded on the main thread {3}",
                        main ? "on the main thread" : "on the workers", 1e3 * times.MainBuild / items, 1e3 * times.WorkerBaseAstc / items, encodedHere[main]);
                    Assert.AreEqual(0, StandIn.Logs.FindAll(l => l.Key == "Error").Count, "no error logged");
                }
            }
            finally { onMain.SetValue(null, false); }
            Assert.AreEqual(items * 7, encodedHere[true], "the main-thread path encodes every level of every base there");
            Assert.AreEqual(0, encodedHere[false], "with the workers encoding, the main thread encodes nothing");
            Assert.AreEqual(gpu[true].Count, gpu[false].Count);
            for (int i = 0; i < gpu[true].Count; i++)
                CollectionAssert.AreEqual(gpu[true][i], gpu[false][i], "item " + i / 7 + " level " + i % 7 + ": the workers' blocks equal the main thread's");
        }
    }

    [TestFixture]
    public class LiveAgeingThroughTheLifecycle
    {
        [SetUp] public void Clean() { Fixture.Player(); }

        static AgeingClock Clock(float daysPerSecond)
        {
            var go = new GameObject("Clock");
            go.SetActive(false);
            AgeingClock c = go.AddComponent<AgeingClock>();
            Fixture.Set(c, "daysPerSecond", daysPerSecond);
            Fixture.Set(c, "frameBudgetMilliseconds", 1000f);
            go.SetActive(true);
            return c;
        }

        // What the GPU copy must hold: a fresh manager of the same item (from the preset, not the
        // shared preparation) at the day it shows, with the same bruise at the same day.
        static void AssertShown(ProduceItem item, int size, double bruiseDay = -1, Vector2 bruiseUv = default(Vector2))
        {
            AgeingSurface surface = item.Surface;
            using (var m = ItemAgeing.Manager(item, size))
            {
                if (bruiseDay >= 0)
                {
                    m.Seek(bruiseDay);
                    m.SeedParticles(AgeingManager.BruisePSystem, bruiseUv.x, bruiseUv.y, Radius);
                }
                m.Seek(surface.ShownDay);
                CollectionAssert.AreEqual(m.Albedo(), StandIn.GpuPixels(surface.Albedo), "the albedo on the GPU equals the native texture at the shown day");
                byte[] h = StandIn.GpuPixels(surface.HeightMap);
                ushort[] want = m.Height();
                if (surface.HeightMap.format == TextureFormat.R16)
                {
                    for (int i = 0; i < want.Length; i++) Assert.AreEqual(want[i], BitConverter.ToUInt16(h, 2 * i), "height texel " + i);
                }
                else
                {
                    Assert.AreEqual(TextureFormat.RHalf, surface.HeightMap.format);
                    for (int i = 0; i < want.Length; i++)
                        Assert.AreEqual(want[i] / 65535f, HalfFloat.ToSingle(BitConverter.ToUInt16(h, 2 * i)), 1e-3f, "height texel " + i);
                }
            }
        }

        const float Radius = 0.004f;

        static void Run(int size, bool tiles, bool r16)
        {
            if (!tiles) StandIn.CopyTextureSupport = UnityEngine.Rendering.CopyTextureSupport.None;
            if (!r16) StandIn.UnsupportedFormats.Add(TextureFormat.R16);
            AgeingClock clock = Clock(2f);
            ShelfSpawner s = Fixture.Spawner(2, 1, AgeingMode.Live, size);
            StandIn.Frame();
            Assert.AreEqual(2, s.Items.Count);
            ProduceItem item = s.Items[0];
            AssertShown(item, size);
            Assert.AreEqual(tiles, !item.Surface.Albedo.isReadable, "with tiles the CPU copy is freed after the first upload");
            long bytes = TileUpload.UploadedBytes;
            StandIn.DeltaTime = 0.5f;
            for (int f = 0; f < 3; f++) StandIn.Frame();
            Assert.Greater(item.Surface.ShownDay, 0.5, "the clock aged the item");
            AssertShown(item, size);
            AssertShown(s.Items[1], size);
            Assert.Greater(TileUpload.UploadedBytes, bytes, "updates were uploaded");
            double bruiseDay = item.Surface.ShownDay;
            var uv = SkinPoints.Bruised(item, Radius);
            for (int f = 0; f < 3; f++) StandIn.Frame();
            AssertShown(item, size, bruiseDay, uv);
            clock.JumpToDay(bruiseDay + 0.1);
            StandIn.Frame();
            AssertShown(item, size, bruiseDay, uv);
            Bounds lb = item.LocalBounds;
            Vector3 side = item.transform.TransformPoint(new Vector3(lb.max.x + 0.01f, lb.center.y, lb.center.z));
            Assert.IsTrue(item.StartBruiseAt(side), "a squeeze beside the item's side finds its skin");
        }

        [Test] public void TilesReachTheGpuAsTheNativeTextureShowsThem() { Run(96, true, true); }

        [Test] public void WithoutR16TheHeightMapIsHalfFloat() { Run(64, true, false); }

        [Test] public void WithoutCopyTextureWholeTexturesAreApplied() { Run(64, false, true); }

        [Test]
        public void ASmallChangeUploadsTilesNotTheTexture()
        {
            AgeingClock clock = Clock(0f);
            ShelfSpawner s = Fixture.Spawner(1, 1, AgeingMode.Live, 256);
            StandIn.Frame();
            ProduceItem item = s.Items[0];
            long before = TileUpload.UploadedBytes;
            double day = item.Surface.ShownDay;
            Assert.IsTrue(item.StartBruise(new Vector2(0.5f, 0.5f), Radius));
            StandIn.Frame();
            long sent = TileUpload.UploadedBytes - before;
            Assert.Greater(sent, 0L, "the bruise was uploaded");
            Assert.Less(sent, 256L * 256 * 6 / 4, "a bruise sends a few tiles, not the 384 KiB of both textures");
            AssertShown(item, 256, day, new Vector2(0.5f, 0.5f));
            GC.KeepAlive(clock);
        }
    }

    [TestFixture]
    public class PlayModeWithoutDomainReload
    {
        [Test]
        public void SubsystemRegistrationClearsStaticsAndQuitReleasesNativeObjects()
        {
            Fixture.Player();
            Fixture.Spawner(2, 1, AgeingMode.Frozen, 16);
            StandIn.Frame();
            Assert.Greater(RipeSession.PreparationCount, 0);
            StandIn.Quit();
            Assert.AreEqual(0, RipeSession.PreparationCount, "Application.quitting releases the shared native objects");
            StandIn.Reset(); // the scene unloads
            int n = StandIn.RunInitializeOnLoad(typeof(RipeSession).Assembly, RuntimeInitializeLoadType.SubsystemRegistration);
            Assert.GreaterOrEqual(n, 1);
            Assert.AreEqual(0, ProduceItem.Active.Count);
            Assert.IsNull(AgeingClock.Active);
            Assert.AreEqual(0L, TileUpload.UploadedBytes);
        }
    }
}

namespace Ripe.Tests.Lifecycle
{
    [TestFixture]
    public class HybridAgeingThroughTheLifecycle
    {
        [SetUp] public void Clean() { Fixture.Player(); }

        const float Radius = 0.004f;

        // The overlay's uploaded texels in every masked tile equal a full live manager of the same
        // item and history (bruise at bruiseDay, shown at day): hybrid == live, through the upload.
        static int AssertOverlay(ProduceItem item, int size, double bruiseDay, Vector2 uv, double day)
        {
            Texture2D albedo = Fixture.Get<Texture2D>(item.Surface, "_sessionAlbedo");
            Texture2D height = Fixture.Get<Texture2D>(item.Surface, "_sessionHeight");
            Texture2D mask = Fixture.Get<Texture2D>(item.Surface, "_sessionMask");
            Assert.IsNotNull(albedo, "the first session tile made the overlay");
            byte[] a = StandIn.GpuPixels(albedo), h = StandIn.GpuPixels(height), m = StandIn.GpuPixels(mask);
            int n = mask.width, tiles = 0;
            using (var live = new AgeingManager(RipeSession.Builtin(item.PresetId), item.Seed, size))
            {
                live.Seek(bruiseDay);
                live.SeedParticles(AgeingManager.BruisePSystem, uv.x, uv.y, Radius);
                live.Seek(day);
                byte[] la = live.Albedo();
                ushort[] lh = live.Height();
                for (int t = 0; t < n * n; t++)
                {
                    if (m[t * 4] != 255) continue;
                    tiles++;
                    int x0 = (t % n) * 32, y0 = (t / n) * 32;
                    for (int y = y0; y < Math.Min(size, y0 + 32); y++)
                        for (int x = x0; x < Math.Min(size, x0 + 32); x++)
                        {
                            int i = y * size + x;
                            for (int c = 0; c < 4; c++) Assert.AreEqual(la[i * 4 + c], a[i * 4 + c], "albedo texel (" + x + ", " + y + ") of tile " + t);
                            Assert.AreEqual(lh[i], BitConverter.ToUInt16(h, 2 * i), "height texel (" + x + ", " + y + ")");
                        }
                }
            }
            return tiles;
        }

        [Test]
        public void ABruiseOnAHybridItemUploadsOnlyItsTilesAndEqualsLiveAgeing()
        {
            const int Size = 96;
            var go = new GameObject("Clock");
            go.SetActive(false);
            AgeingClock clock = go.AddComponent<AgeingClock>();
            Fixture.Set(clock, "daysPerSecond", 2f);
            go.SetActive(true);
            ShelfSpawner s = Fixture.Spawner(2, 1, AgeingMode.Hybrid, Size);
            StandIn.Frame();
            Assert.AreEqual(2, s.Items.Count);
            ProduceItem item = s.Items[0];
            Assert.AreEqual(AgeingMode.Hybrid, item.Surface.Mode);
            Assert.AreEqual(2, clock.Shelves.Count, "both items registered with the clock's shelves");
            StandIn.DeltaTime = 0.5f;
            long before = TileUpload.UploadedBytes;
            for (int f = 0; f < 4; f++) StandIn.Frame();
            Assert.AreEqual(1, clock.Shelves.ShelfCount, "one native shelf for the spawner's items (one start day)");
            Assert.AreEqual(before, TileUpload.UploadedBytes, "without session events nothing is uploaded: the shader shows the bake");
            Assert.AreEqual(0L, clock.Shelves.LastBytes);

            // A bruise, the clock paused so that the tiles show the bruise's own day.
            clock.Paused = true;
            double bruiseDay = clock.Day;
            var uv = SkinPoints.Bruised(item, Radius);
            clock.Shelves.WaitIdle();
            StandIn.Frame();
            Assert.Greater(clock.Shelves.LastTiles, 0, "the bruise's tiles came with the next frame's collect");
            Assert.Greater(clock.Shelves.LastBytes, 0L);
            Assert.Less(clock.Shelves.LastBytes, (long)Size * Size * 6, "tiles, not the whole textures");
            int tiles = AssertOverlay(item, Size, bruiseDay, uv, bruiseDay);
            Assert.AreEqual(clock.Shelves.LastTiles, tiles, "one mask texel per uploaded tile");
            Assert.IsNull(Fixture.Get<Texture2D>(s.Items[1].Surface, "_sessionAlbedo"), "an item without events gets no overlay");
            StandIn.Frame();
            Assert.AreEqual(0L, clock.Shelves.LastBytes, "nothing changed: nothing uploaded");

            // Later, then back before the bruise: exact either way.
            clock.JumpToDay(bruiseDay + 1.0);
            clock.Shelves.Tick(clock.Day); // hand the jump over now; the frame below collects
            clock.Shelves.WaitIdle();
            StandIn.Frame();
            AssertOverlay(item, Size, bruiseDay, uv, bruiseDay + 1.0);
            clock.JumpToDay(bruiseDay - 0.5);
            clock.Shelves.Tick(clock.Day);
            clock.Shelves.WaitIdle();
            StandIn.Frame();
            AssertOverlay(item, Size, bruiseDay, uv, bruiseDay - 0.5);

            // Screen share: visible renderers count, hidden ones make the item out of view.
            Assert.AreEqual(1f, item.Surface.ScreenShare(null), "visible, no camera: share 1");
            foreach (Renderer r in Fixture.Get<Renderer[]>(item.Surface, "_renderers")) StandIn.Hidden.Add(r);
            Assert.AreEqual(0f, item.Surface.ScreenShare(null), "no renderer visible: out of view");
            StandIn.Hidden.Clear();
            Assert.IsEmpty(StandIn.LogsOf("Error"));
        }
    }
}
