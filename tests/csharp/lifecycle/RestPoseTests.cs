// The spawner lays items as they rest on a flat shelf (issue 10 item 5): bananas on their sides,
// apples standing; every item on the floor, inside its shelf, clear of the others; a squeeze on
// the rested skin still finds the texel under the hand (the surface locator turns with the item).
using System;
using System.Collections.Generic;
using NUnit.Framework;
using Ripe.Layout;
using UnityEngine;

namespace Ripe.Tests.Lifecycle
{
    [TestFixture]
    public class RestPoseOnTheShelf
    {
        const int Size = 64;
        const float Radius = 0.01f;

        [SetUp] public void Clean() { Fixture.Player(); }

        static ShelfSpawner Shelf(bool restPose, AgeingMode mode)
        {
            var go = new GameObject("Shelf");
            go.SetActive(false);
            ShelfSpawner s = go.AddComponent<ShelfSpawner>();
            Fixture.Set(s, "columns", 4);
            Fixture.Set(s, "rows", 1);
            Fixture.Set(s, "size", new Vector3(1.0f, 0.3f, 0.3f));
            Fixture.Set(s, "ageing", mode);
            Fixture.Set(s, "textureSize", Size);
            Fixture.Set(s, "species", new[] { new SpeciesShare("banana", 1), new SpeciesShare("granny_smith", 1) });
            Fixture.Set(s, "restPose", restPose);
            go.SetActive(true);
            return s;
        }

        // LOD 0's vertices (Unity mesh, item space) and its first skin vertex whose position no
        // other vertex shares (not on a UV seam), with that vertex's UV.
        static List<Vector3> Vertices(ProduceItem item, out int unique, out Vector2 uv)
        {
            Mesh mesh = item.GetComponent<MeshFilter>().sharedMesh;
            Mesh.MeshDataArray data = Mesh.AcquireReadOnlyMeshData(mesh);
            try
            {
                Mesh.MeshData md = data[0];
                var p = md.GetVertexData<float>(ProduceMeshBuilder.PositionStream);
                var t = md.GetVertexData<float>(ProduceMeshBuilder.UvStream);
                var list = new List<Vector3>(md.vertexCount);
                var seen = new Dictionary<Vector3, int>();
                for (int i = 0; i < md.vertexCount; i++)
                {
                    var v = new Vector3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
                    list.Add(v);
                    int n;
                    seen[v] = seen.TryGetValue(v, out n) ? n + 1 : 1;
                }
                unique = -1;
                uv = default(Vector2);
                // The skin's triangles come first in the index list (parts follow).
                bool wide = md.indexFormat == UnityEngine.Rendering.IndexFormat.UInt32;
                int count = wide ? md.GetIndexData<uint>().Length : md.GetIndexData<ushort>().Length;
                for (int k = 0; k < count && unique < 0; k++)
                {
                    int i = wide ? (int)md.GetIndexData<uint>()[k] : md.GetIndexData<ushort>()[k];
                    if (seen[list[i]] == 1) { unique = i; uv = new Vector2(t[2 * i], t[2 * i + 1]); }
                }
                return list;
            }
            finally
            {
                data.Dispose();
            }
        }

        // The world box of an item's LOD 0 vertices.
        static Bounds WorldBox(ProduceItem item)
        {
            int unused;
            Vector2 uv;
            var lo = new Vector3(float.PositiveInfinity, float.PositiveInfinity, float.PositiveInfinity);
            var hi = new Vector3(float.NegativeInfinity, float.NegativeInfinity, float.NegativeInfinity);
            foreach (Vector3 v in Vertices(item, out unused, out uv))
            {
                Vector3 w = item.transform.TransformPoint(v);
                lo = new Vector3(Math.Min(lo.x, w.x), Math.Min(lo.y, w.y), Math.Min(lo.z, w.z));
                hi = new Vector3(Math.Max(hi.x, w.x), Math.Max(hi.y, w.y), Math.Max(hi.z, w.z));
            }
            var b = new Bounds();
            b.SetMinMax(lo, hi);
            return b;
        }

        static double AngleDegrees(Vector3 a, Vector3 b)
        {
            double c = (a.x * b.x + a.y * b.y + a.z * b.z) / Math.Sqrt((a.x * a.x + a.y * a.y + a.z * a.z) * (b.x * b.x + b.y * b.y + b.z * b.z));
            return Math.Acos(Math.Max(-1.0, Math.Min(1.0, c))) * 180.0 / Math.PI;
        }

        [Test]
        public void BananasLieOnTheirSidesApplesStandAndEveryItemSitsOnTheFloorApart()
        {
            ShelfSpawner s = Shelf(true, AgeingMode.Frozen);
            StandIn.Frame(); // Start → Spawn
            Assert.AreEqual(4, s.Items.Count);
            var boxes = new List<Bounds>();
            int bananas = 0, apples = 0;
            foreach (ProduceItem item in s.Items)
            {
                Bounds w = WorldBox(item);
                boxes.Add(w);
                Assert.AreEqual(0f, w.min.y, 1e-4f, item.name + " rests on the shelf floor");
                Assert.That(w.min.x, Is.GreaterThanOrEqualTo(-0.5f), item.name + " inside the shelf");
                Assert.That(w.max.x, Is.LessThanOrEqualTo(0.5f));
                Assert.That(w.min.z, Is.GreaterThanOrEqualTo(-0.15f));
                Assert.That(w.max.z, Is.LessThanOrEqualTo(0.15f));
                float across = Math.Max(w.size.x, w.size.z);
                // The rest rotation is a rotation (unit quaternion), applied before the slot's yaw.
                Quaternion r = item.RestRotation;
                Assert.AreEqual(1.0, Math.Sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w), 1e-5);
                Vector3 up = r * new Vector3(0f, 1f, 0f); // the generated frame's up, at rest
                if (item.PresetId == "banana")
                {
                    bananas++;
                    Bounds upright = item.LocalBounds;
                    Assert.Greater(upright.size.y, Math.Max(upright.size.x, upright.size.z), "as generated a banana stands on its end");
                    Assert.Less(w.size.y, 0.6f * across, item.name + " lies on its side");
                    Assert.Greater(AngleDegrees(up, new Vector3(0f, 1f, 0f)), 45.0, item.name + ": its length axis is turned down");
                }
                else
                {
                    apples++;
                    Assert.Less(AngleDegrees(up, new Vector3(0f, 1f, 0f)), 5.0, item.name + " stands stalk up");
                }
                // Colliders and the LODs turn with the item: they are on it or below it.
                Assert.AreSame(item.GetComponent<MeshCollider>().transform, item.transform);
                for (int c = 0; c < item.transform.childCount; c++)
                    Assert.AreSame(item.transform, item.transform.GetChild(c).parent);
            }
            Assert.Greater(bananas, 0);
            Assert.Greater(apples, 0);
            for (int i = 0; i < boxes.Count; i++)
                for (int j = i + 1; j < boxes.Count; j++)
                {
                    bool apart = boxes[i].max.x <= boxes[j].min.x || boxes[j].max.x <= boxes[i].min.x
                        || boxes[i].max.z <= boxes[j].min.z || boxes[j].max.z <= boxes[i].min.z;
                    Assert.IsTrue(apart, "items " + i + " and " + j + " do not overlap");
                }
            Assert.IsEmpty(StandIn.LogsOf("Error"));
        }

        [Test]
        public void ABakeLaysItsBananaDownWithNoNativeCallAndAnOlderBakeStandsItUpright()
        {
            Preset preset = RipeSession.Builtin("banana");
            var layout = ScriptableObject.CreateInstance<ShelfLayout>();
            var bakes = new List<BakedVariant>();
            for (int slot = 0; slot < 2; slot++)
            {
                ulong seed = 60 + (ulong)slot;
                layout.Model.Assign(slot, new StimulusSpec("banana", preset.Hash, seed, 0.25f), 0f);
                using (ProduceMesh m = ProduceMesh.Generate(preset, seed, 0.25f, 0))
                {
                    var b = new BakedVariant { PresetHash = preset.Hash, Seed = seed, Deformity = 0.25f, Mesh = ProduceMeshBuilder.Build(m) };
                    if (slot == 0)
                    {
                        // What the layout baker records.
                        b.RestRotation = ProduceItem.RestRotationOf(m);
                        b.RestedBounds = ProduceItem.RotatedBounds(b.Mesh, b.RestRotation);
                    }
                    bakes.Add(b);
                }
            }
            layout.SetBaked(bakes, layout.ComputeHash());
            var go = new GameObject("Shelf");
            go.SetActive(false);
            ShelfSpawner s = go.AddComponent<ShelfSpawner>();
            Fixture.Set(s, "columns", 2);
            Fixture.Set(s, "rows", 1);
            Fixture.Set(s, "size", new Vector3(0.6f, 0.3f, 0.3f));
            Fixture.Set(s, "ageing", AgeingMode.Frozen);
            Fixture.Set(s, "textureSize", 16);
            Fixture.Set(s, "layout", layout);
            go.SetActive(true);
            int meshes = StandIn.MeshesCreated;
            StandIn.Frame();
            Assert.AreEqual(meshes, StandIn.MeshesCreated, "from the bake: no mesh made");
            Assert.AreEqual(2, s.Items.Count);
            Bounds lying = WorldBox(s.Items[0]), standing = WorldBox(s.Items[1]);
            Assert.IsTrue(s.Items[0].FromBake && s.Items[1].FromBake);
            Assert.AreEqual(0f, lying.min.y, 1e-4f, "the recorded rested bounds stand it on the floor");
            Assert.Less(lying.size.y, 0.6f * Math.Max(lying.size.x, lying.size.z), "the baked banana lies on its side");
            Assert.AreEqual(0f, standing.min.y, 1e-4f);
            Assert.Greater(standing.size.y, Math.Max(standing.size.x, standing.size.z), "a bake without a rest rotation stands upright");
        }

        // The angle in degrees, in (-90, 90], between +x and the principal axis of the item's LOD 0
        // vertices as placed (world x and z): the market's footprint measure.
        static double LongAxisDegrees(ProduceItem item, out double elongation)
        {
            int unused;
            Vector2 uv;
            var w = new List<Vector3>();
            foreach (Vector3 v in Vertices(item, out unused, out uv)) w.Add(item.transform.TransformPoint(v));
            double mx = 0, mz = 0;
            foreach (Vector3 v in w) { mx += v.x / w.Count; mz += v.z / w.Count; }
            double sxx = 0, szz = 0, sxz = 0;
            foreach (Vector3 v in w)
            {
                double x = v.x - mx, z = v.z - mz;
                sxx += x * x / w.Count;
                szz += z * z / w.Count;
                sxz += x * z / w.Count;
            }
            double half = 0.5 * (sxx + szz), disc = Math.Sqrt(0.25 * (sxx - szz) * (sxx - szz) + sxz * sxz);
            elongation = Math.Sqrt((half + disc) / Math.Max(1e-18, half - disc));
            // Unity's yaw turns +x towards -z: the axis (cos a, sin a) in (x, z) is at -a degrees of yaw.
            return 0.5 * Math.Atan2(2 * sxz, sxx - szz) * 180.0 / Math.PI;
        }

        [Test]
        public void ACarrotShelfKeepsEveryItemWithin12DegreesOfTheBoard()
        {
            // The Rust market's rule (LYING_ELONGATION, LYING_JITTER_DEG in rust/ripe-cli/src/
            // market.rs): a rested footprint 1.5 times longer than wide lies along the board within
            // 12 degrees. Before, the planner's yaw of up to 180 degrees showed carrots end-on.
            var go = new GameObject("Shelf");
            go.SetActive(false);
            ShelfSpawner s = go.AddComponent<ShelfSpawner>();
            Fixture.Set(s, "columns", 3);
            Fixture.Set(s, "rows", 3);
            Fixture.Set(s, "size", new Vector3(1.0f, 0.3f, 1.0f)); // cells that would fit a carrot end-on too
            Fixture.Set(s, "ageing", AgeingMode.Frozen);
            Fixture.Set(s, "textureSize", Size);
            Fixture.Set(s, "species", new[] { new SpeciesShare("carrot", 1) });
            go.SetActive(true);
            StandIn.Frame();
            Assert.AreEqual(9, s.Items.Count);
            double worst = 0;
            foreach (ProduceItem item in s.Items)
            {
                double e;
                double a = LongAxisDegrees(item, out e);
                Assert.IsTrue(item.LiesAlongBoard, "carrot seed " + item.Seed + " (d " + item.Deformity + ", footprint elongation " + e.ToString("0.00") + ") lies along its length");
                Assert.GreaterOrEqual(e, ShelfPlanner.LyingElongation * 0.999, "seed " + item.Seed);
                worst = Math.Max(worst, Math.Abs(a));
                Assert.LessOrEqual(Math.Abs(a), ShelfPlanner.LyingJitterDegrees + 0.01, "carrot seed " + item.Seed + "'s long axis is " + a.ToString("0.0") + " degrees off the board");
            }
            Console.WriteLine("carrot shelf: 9 carrots, worst long axis " + worst.ToString("0.0") + " degrees off the board");
            Assert.IsEmpty(StandIn.LogsOf("Error"));
        }

        [Test]
        public void WithRestPosesOffItemsStandUprightAsGenerated()
        {
            ShelfSpawner s = Shelf(false, AgeingMode.Frozen);
            StandIn.Frame();
            foreach (ProduceItem item in s.Items)
            {
                Bounds w = WorldBox(item);
                Assert.AreEqual(0f, w.min.y, 1e-4f);
                Assert.AreEqual(item.LocalBounds.size.y, w.size.y, 1e-4f, item.name + " is only turned about +y");
            }
        }

        [Test]
        public void ASqueezeOnALyingBananaBruisesTheTexelUnderTheHand()
        {
            var clockGo = new GameObject("Clock");
            clockGo.SetActive(false);
            AgeingClock clock = clockGo.AddComponent<AgeingClock>();
            Fixture.Set(clock, "daysPerSecond", 2f);
            Fixture.Set(clock, "frameBudgetMilliseconds", 1000f);
            clockGo.SetActive(true);
            ShelfSpawner s = Shelf(true, AgeingMode.Live);
            StandIn.DeltaTime = 0.5f;
            StandIn.Frame();
            StandIn.Frame();
            ProduceItem banana = null;
            foreach (ProduceItem i in s.Items) if (i.PresetId == "banana") { banana = i; break; }
            Assert.IsNotNull(banana);
            Assert.Greater(AngleDegrees(banana.RestRotation * new Vector3(0f, 1f, 0f), new Vector3(0f, 1f, 0f)), 45.0, "the banana lies down");
            int k;
            Vector2 uv;
            List<Vector3> vertices = Vertices(banana, out k, out uv);
            Assert.GreaterOrEqual(k, 0, "a skin vertex off the seams");
            // Where the hand is, in the world: that skin vertex of the lying banana.
            Vector3 hand = banana.transform.TransformPoint(vertices[k]);
            double bruiseDay = banana.Surface.ShownDay;
            Assert.IsTrue(banana.StartBruiseAt(hand, Radius), "the squeeze finds the skin");
            for (int f = 0; f < 3; f++) StandIn.Frame();
            Assert.Greater(banana.Surface.ShownDay, bruiseDay, "the clock aged the item");
            using (var m = ItemAgeing.Manager(banana, Size))
            using (var unbruised = ItemAgeing.Manager(banana, Size))
            {
                m.Seek(bruiseDay);
                m.SeedParticles(AgeingManager.BruisePSystem, uv.x, uv.y, Radius);
                m.Seek(banana.Surface.ShownDay);
                unbruised.Seek(banana.Surface.ShownDay);
                byte[] shown = StandIn.GpuPixels(banana.Surface.Albedo);
                CollectionAssert.AreNotEqual(unbruised.Albedo(), shown, "the bruise shows");
                CollectionAssert.AreEqual(m.Albedo(), shown, "the bruise is where the vertex under the hand is");
            }
        }
    }
}
