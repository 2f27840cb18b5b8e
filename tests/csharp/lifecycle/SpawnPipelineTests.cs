// The spawner's pipeline (native work on worker threads, Unity objects on the main thread) gives
// each slot exactly what the item built alone gives: the same LOD meshes, collider mass, rest pose
// and first textures (every mip level) at the clock's day, in live, frozen and baked mode.
using System;
using System.Collections.Generic;
using NUnit.Framework;
using Ripe;
using UnityEngine;

namespace Ripe.Tests.Lifecycle
{
    [TestFixture]
    public class SpawnPipelineThroughTheLifecycle
    {
        [SetUp] public void Clean() { Fixture.Player(); }

        static AgeingClock Clock(float startDay)
        {
            var go = new GameObject("Clock");
            go.SetActive(false);
            AgeingClock c = go.AddComponent<AgeingClock>();
            Fixture.Set(c, "daysPerSecond", 0f);
            Fixture.Set(c, "startDay", startDay);
            go.SetActive(true);
            return c;
        }

        // Every stream and the indices of a mesh, as bytes.
        static unsafe byte[] Bytes(Mesh mesh)
        {
            Mesh.MeshDataArray data = Mesh.AcquireReadOnlyMeshData(mesh);
            try
            {
                Mesh.MeshData md = data[0];
                var all = new List<byte>();
                for (int stream = 0; stream < 4; stream++)
                {
                    var v = md.GetVertexData<float>(stream);
                    for (int i = 0; i < v.Length; i++) all.AddRange(BitConverter.GetBytes(v[i]));
                }
                if (md.indexFormat == UnityEngine.Rendering.IndexFormat.UInt32)
                {
                    var ix = md.GetIndexData<uint>();
                    for (int i = 0; i < ix.Length; i++) all.AddRange(BitConverter.GetBytes(ix[i]));
                }
                else
                {
                    var ix = md.GetIndexData<ushort>();
                    for (int i = 0; i < ix.Length; i++) all.AddRange(BitConverter.GetBytes(ix[i]));
                }
                return all.ToArray();
            }
            finally
            {
                data.Dispose();
            }
        }

        static List<Mesh> Lods(ProduceItem item)
        {
            var meshes = new List<Mesh> { item.GetComponent<MeshFilter>().sharedMesh };
            LODGroup g = item.GetComponent<LODGroup>();
            if (g != null)
            {
                LOD[] lods = g.GetLODs();
                for (int k = 1; k < lods.Length; k++) meshes.Add(lods[k].renderers[0].GetComponent<MeshFilter>().sharedMesh);
            }
            return meshes;
        }

        static void AssertSameTextures(Texture2D alone, Texture2D spawned, string what)
        {
            Assert.AreEqual(alone.mipmapCount, spawned.mipmapCount, what + ": mip levels");
            for (int k = 0; k < alone.mipmapCount; k++)
                CollectionAssert.AreEqual(StandIn.GpuPixels(alone, k), StandIn.GpuPixels(spawned, k), what + " level " + k);
        }

        static void AssertSpawnEqualsAlone(AgeingMode mode, int size, int columns)
        {
            ShelfSpawner s = Fixture.Spawner(columns, 1, mode, size);
            StandIn.Frame(); // Start → Spawn
            Assert.AreEqual(columns, s.Items.Count);
            Assert.IsEmpty(StandIn.LogsOf("Error"));
            foreach (ProduceItem item in s.Items)
            {
                var go = new GameObject("alone");
                go.SetActive(false);
                ProduceItem alone = go.AddComponent<ProduceItem>();
                alone.Configure(item.PresetId, item.Seed, item.Deformity, item.StartDay, mode);
                alone.TextureSize = size;
                alone.Build(); // one generation on this thread, its own manager sought here
                go.SetActive(true);
                string slot = "slot of seed " + item.Seed + " (" + mode + ")";
                List<Mesh> a = Lods(alone), b = Lods(item);
                Assert.AreEqual(a.Count, b.Count, slot + ": LOD count");
                for (int k = 0; k < a.Count; k++) CollectionAssert.AreEqual(Bytes(a[k]), Bytes(b[k]), slot + ": LOD " + k + " mesh bytes");
                Assert.AreEqual(alone.Mass, item.Mass, slot + ": mass");
                Assert.AreEqual(alone.RestRotation, item.RestRotation, slot + ": rest rotation");
                Assert.AreEqual(alone.RestedBounds, item.RestedBounds, slot + ": rested bounds");
                Assert.AreEqual(ProduceItem.RotatedBounds(b[0], item.RestRotation), item.RestedBounds, slot + ": the worker's rested bounds are those of the built Unity mesh");
                Assert.AreEqual(alone.LocalBounds, item.LocalBounds, slot + ": bounds");
                if (mode == AgeingMode.Baked)
                {
                    AssertSameTextures(alone.Surface.Albedo, item.Surface.Albedo, slot + ": baked base");
                    continue;
                }
                Assert.AreEqual(alone.Surface.ShownDay, item.Surface.ShownDay, slot + ": shown day");
                AssertSameTextures(alone.Surface.Albedo, item.Surface.Albedo, slot + ": albedo");
                AssertSameTextures(alone.Surface.HeightMap, item.Surface.HeightMap, slot + ": height");
            }
        }

        [Test]
        public void ALiveSpawnAtDayEightEqualsEachItemBuiltAlone()
        {
            Clock(8f);
            AssertSpawnEqualsAlone(AgeingMode.Live, 32, 5); // 5 items: chunks of 2 on several workers, one left over
            Assert.That(ProduceItem.Active[0].Surface.ShownDay, Is.GreaterThan(7.9), "the spawn showed the clock's day, not the start");
            bool turned = false;
            foreach (ProduceItem item in ProduceItem.Active) { Quaternion q = item.RestRotation; turned |= q.x != 0f || q.y != 0f || q.z != 0f || q.w != 1f; }
            Assert.IsTrue(turned, "some item rests turned, so the rotated-bounds path ran on the workers");
        }

        [Test]
        public void AFrozenSpawnEqualsEachItemBuiltAlone()
        {
            Clock(8f); // frozen items show their start day whatever the clock says
            AssertSpawnEqualsAlone(AgeingMode.Frozen, 32, 3);
        }

        [Test]
        public void ABakedSpawnEqualsEachItemBuiltAlone()
        {
            AssertSpawnEqualsAlone(AgeingMode.Baked, 16, 3);
        }

        [Test]
        public void AWorkersNativeErrorReachesTheMainThreadAndNothingLeaks()
        {
            // SpawnPipeline is internal: reached by reflection. Item 3's NaN deformity fails its
            // worker's native batch (INVALID_ARGUMENT); items of other chunks may be made.
            Type pipeline = typeof(ShelfSpawner).Assembly.GetType("Ripe.SpawnPipeline", true);
            Preset preset = RipeSession.Builtin(Fixture.AgeingPresetId());
            AgeingPreparation prep = RipeSession.Preparation(preset, 16);
            var seeds = new ulong[] { 1, 2, 3, 4, 5, 6 };
            var defs = new float[] { 0f, 0.1f, 0.2f, float.NaN, 0.4f, 0.5f };
            var days = new float[6];
            var work = (IDisposable)Activator.CreateInstance(pipeline, System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.NonPublic, null,
                new object[] { preset, seeds, defs, days, prep, AgeingMode.Live, 0.0, 2 }, null);
            System.Reflection.MethodInfo take = pipeline.GetMethod("Take", System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.NonPublic);
            Exception error = null;
            try
            {
                for (int i = 0; i < seeds.Length; i++)
                {
                    object item = take.Invoke(work, new object[] { i });
                    item.GetType().GetMethod("Dispose", System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.NonPublic).Invoke(item, null);
                }
            }
            catch (System.Reflection.TargetInvocationException e) { error = e.InnerException; }
            finally { work.Dispose(); }
            Assert.IsInstanceOf<RipeException>(error, "the worker's exception, rethrown on the taking thread");
            Assert.AreEqual(RipeError.InvalidArgument, ((RipeException)error).Error);
            StringAssert.Contains("deformit", error.Message.ToLowerInvariant(), "the message names the bad argument");
        }

        // The session's shared objects (the preset, its preparation at 16²) made, and every
        // unreachable wrapper of earlier tests finalized: what a leak check counts from.
        static long LiveHandlesAfterWarmUp()
        {
            RipeSession.Preparation(RipeSession.Builtin(Fixture.AgeingPresetId()), 16);
            GC.Collect();
            GC.WaitForPendingFinalizers();
            return RipeLibrary.LiveHandles;
        }

        // The ageing object a spawner's worker made is the one the item keeps (review finding:
        // Build's Clear disposed the premade manager or bake, and the surface made, and sought, a
        // new one on the main thread, so the workers' ageing work was thrown away).
        [TestCase(AgeingMode.Live)]
        [TestCase(AgeingMode.Baked)]
        public void BuildKeepsTheAgeingObjectItIsHanded(AgeingMode mode)
        {
            Fixture.Player();
            Clock(8f);
            var go = new GameObject("item");
            go.SetActive(false);
            ProduceItem item = go.AddComponent<ProduceItem>();
            item.Configure("granny_smith", 5, 0.2f, 8f, mode);
            item.TextureSize = 16;
            Preset preset = Preset.Builtin("granny_smith");
            ProduceMesh[] lods = ProduceMesh.GenerateLods(preset, 5, 0.2f);
            AgeingPreparation prep = RipeSession.Preparation(preset, 16);
            IDisposable premade = mode == AgeingMode.Live ? (IDisposable)new AgeingManager(prep, 5) : AgeingBake.Create(prep, 5);
            long made = RipeLibrary.HandlesMade;
            item.Build(preset, lods, premade);
            go.SetActive(true);
            object kept = typeof(AgeingSurface).GetField(mode == AgeingMode.Live ? "_manager" : "_bake",
                System.Reflection.BindingFlags.NonPublic | System.Reflection.BindingFlags.Instance).GetValue(item.Surface);
            Assert.AreSame(premade, kept, "the surface holds the object it was handed");
            Assert.AreEqual(made, RipeLibrary.HandlesMade, "Build made no native object of its own");
        }

        [Test]
        public void ABuildThatThrowsBeforeTakingItsManagerLeavesNoNativeHandle()
        {
            // A player that lacks the package's materials: ProduceItem.Build throws in MakeMaterial,
            // before the surface takes the item's premade manager. No GC runs between the spawn and
            // the count, so only a Dispose can bring the count back.
            StandIn.Reset();
            StandIn.IsEditor = false;
            long before = LiveHandlesAfterWarmUp();
            ShelfSpawner s = Fixture.Spawner(3, 1, AgeingMode.Live, 16);
            Fixture.Set(s, "spawnOnStart", false);
            StandIn.Frame();
            InvalidOperationException e = Assert.Throws<InvalidOperationException>(() => s.Spawn());
            StringAssert.Contains("Resources/", e.Message, "the missing material is named");
            StandIn.Frame();
            Assert.AreEqual(0, s.transform.childCount, "no slot is left");
            Assert.AreEqual(before, RipeLibrary.LiveHandles, "native handles live after the failed spawn (its manager, meshes, ageing objects)");
        }

        [Test]
        public void ABakedBuildThatThrowsLeavesNoNativeHandle()
        {
            StandIn.Reset();
            StandIn.IsEditor = false;
            long before = LiveHandlesAfterWarmUp();
            ShelfSpawner s = Fixture.Spawner(3, 1, AgeingMode.Baked, 16);
            Fixture.Set(s, "spawnOnStart", false);
            StandIn.Frame();
            Assert.Throws<InvalidOperationException>(() => s.Spawn());
            StandIn.Frame();
            Assert.AreEqual(before, RipeLibrary.LiveHandles, "native handles live after the failed baked spawn (its bakes, meshes)");
        }

        [Test]
        public void AShelfSpawnedWhileInactiveFreesEveryManagerOnDespawn()
        {
            // Its items never become active in the hierarchy, so Unity gives them no OnDestroy: the
            // spawner frees their native objects itself.
            long before = LiveHandlesAfterWarmUp();
            ShelfSpawner s = Fixture.Spawner(3, 1, AgeingMode.Live, 16);
            Fixture.Set(s, "spawnOnStart", false);
            s.gameObject.SetActive(false);
            s.Spawn();
            Assert.AreEqual(3, s.Items.Count);
            Assert.AreEqual(before + 3, RipeLibrary.LiveHandles, "one live manager an item (the LOD meshes were copied and freed)");
            s.Despawn();
            StandIn.Frame();
            Assert.AreEqual(before, RipeLibrary.LiveHandles, "native handles live after Despawn of a shelf spawned inactive");
        }

        [Test]
        public void AFailedSpawnLeavesNoItemBehind()
        {
            // The second species does not exist: its group fails after the first one was built.
            ShelfSpawner s = Fixture.Spawner(4, 1, AgeingMode.Frozen, 16);
            Fixture.Set(s, "species", new[] { new SpeciesShare(Fixture.AgeingPresetId(), 1), new SpeciesShare("no_such_species", 1) });
            Fixture.Set(s, "spawnOnStart", false);
            StandIn.Frame();
            Assert.Throws<RipeException>(() => s.Spawn());
            StandIn.Frame(); // destroyed objects go at the end of the frame
            Assert.AreEqual(0, s.Items.Count);
            Assert.AreEqual(0, s.transform.childCount, "no slot's GameObject is left under the shelf");
            Assert.AreEqual(0, ProduceItem.Active.Count);
        }

        [Test]
        public void AFailedSecondGroupLeavesNoNativeHandle()
        {
            long before = LiveHandlesAfterWarmUp();
            ShelfSpawner s = Fixture.Spawner(4, 1, AgeingMode.Live, 16);
            Fixture.Set(s, "species", new[] { new SpeciesShare(Fixture.AgeingPresetId(), 1), new SpeciesShare("no_such_species", 1) });
            Fixture.Set(s, "spawnOnStart", false);
            StandIn.Frame();
            Assert.Throws<RipeException>(() => s.Spawn());
            StandIn.Frame();
            Assert.AreEqual(before, RipeLibrary.LiveHandles, "native handles live after a spawn whose second species failed");
        }
    }
}
