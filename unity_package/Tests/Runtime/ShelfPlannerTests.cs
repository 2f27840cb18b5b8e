// Shelf planning: counts of the mixes, stable per-slot seeds, same study seed → same shelf, and
// placed items that neither intersect each other nor leave the shelf (checked with the separating
// axis test on the turned footprints, independently of how the planner places them).

using System;
using System.Collections.Generic;
using NUnit.Framework;

namespace Ripe.Tests
{
    [TestFixture]
    public class ShelfPlannerTests
    {
        static ShelfPlanSettings Settings(ulong seed)
        {
            return new ShelfPlanSettings
            {
                StudySeed = seed,
                Box = new ShelfBox { Width = 1.2f, Height = 0.3f, Depth = 0.4f, Columns = 8, Rows = 3, Margin = 0.005f },
                Species = new[] { new SpeciesShare("apple", 2), new SpeciesShare("tomato", 1), new SpeciesShare("orange", 1) },
                Deformities = new[] { new DeformityShare(0.1f, 18), new DeformityShare(0.9f, 6) },
                PositionJitter = 1f,
                YawJitterDegrees = 180f,
            };
        }

        [Test]
        public void ApportionKeepsExactCountsAndSums()
        {
            CollectionAssert.AreEqual(new[] { 18, 6 }, ShelfPlanner.Apportion(24, new[] { 18, 6 }));
            CollectionAssert.AreEqual(new[] { 12, 6, 6 }, ShelfPlanner.Apportion(24, new[] { 2, 1, 1 }));
            // 10 seats over 1:1:1 → 4,3,3 (the tie goes to the earliest share).
            CollectionAssert.AreEqual(new[] { 4, 3, 3 }, ShelfPlanner.Apportion(10, new[] { 1, 1, 1 }));
            CollectionAssert.AreEqual(new[] { 0, 7 }, ShelfPlanner.Apportion(7, new[] { 0, 5 }));
            for (int total = 0; total < 50; total++)
            {
                int[] c = ShelfPlanner.Apportion(total, new[] { 3, 7, 11, 1 });
                Assert.AreEqual(total, c[0] + c[1] + c[2] + c[3], "total " + total);
            }
            Assert.Throws<ArgumentException>(() => ShelfPlanner.Apportion(5, new[] { 0, 0 }));
            Assert.Throws<ArgumentOutOfRangeException>(() => ShelfPlanner.Apportion(5, new[] { -1, 3 }));
        }

        [Test]
        public void AssignmentHonoursTheMixes()
        {
            SlotPlan[] plan = ShelfPlanner.Assign(Settings(42));
            Assert.AreEqual(24, plan.Length);
            var species = new Dictionary<string, int>();
            int misshapen = 0;
            var seeds = new HashSet<ulong>();
            for (int i = 0; i < plan.Length; i++)
            {
                Assert.AreEqual(i, plan[i].Slot);
                Assert.AreEqual(i % 8, plan[i].Column);
                Assert.AreEqual(i / 8, plan[i].Row);
                int n;
                species.TryGetValue(plan[i].PresetId, out n);
                species[plan[i].PresetId] = n + 1;
                if (plan[i].Deformity == 0.9f) misshapen++;
                Assert.AreEqual(SeedMix.SlotSeed(42, i), plan[i].Seed);
                seeds.Add(plan[i].Seed);
            }
            Assert.AreEqual(12, species["apple"]);
            Assert.AreEqual(6, species["tomato"]);
            Assert.AreEqual(6, species["orange"]);
            Assert.AreEqual(6, misshapen);
            Assert.AreEqual(24, seeds.Count, "slot seeds are distinct");
        }

        [Test]
        public void SameStudySeedGivesTheSameShelfAndAnotherSeedAnother()
        {
            SlotPlan[] a = ShelfPlanner.Assign(Settings(7)), b = ShelfPlanner.Assign(Settings(7)), c = ShelfPlanner.Assign(Settings(8));
            int differ = 0;
            for (int i = 0; i < a.Length; i++)
            {
                Assert.AreEqual(a[i].PresetId, b[i].PresetId);
                Assert.AreEqual(a[i].Deformity, b[i].Deformity);
                Assert.AreEqual(a[i].Seed, b[i].Seed);
                if (a[i].PresetId != c[i].PresetId || a[i].Deformity != c[i].Deformity) differ++;
            }
            Assert.Greater(differ, 0, "a different study seed shuffles the shelf");
            var bounds = Bounds(a.Length, 0.05f, 0.07f, 0.06f);
            SlotPlacement[] pa = ShelfPlanner.Place(Settings(7), a, bounds), pb = ShelfPlanner.Place(Settings(7), b, bounds);
            for (int i = 0; i < pa.Length; i++)
            {
                Assert.AreEqual(pa[i].Position, pb[i].Position);
                Assert.AreEqual(pa[i].YawDegrees, pb[i].YawDegrees);
            }
        }

        [Test]
        public void SlotSeedIsTheDocumentedMix()
        {
            // Mix64 is the Rust core's rng::mix64: SplitMix64's first output from state 0 is
            // 0xE220A8397B1DCDAF (Vigna's reference splitmix64.c), which is Mix64(0).
            Assert.AreEqual(0xE220A8397B1DCDAFUL, SeedMix.Mix64(0));
            Assert.AreEqual(SeedMix.Mix64(SeedMix.Mix64(99) ^ 5UL), SeedMix.SlotSeed(99, 5));
            // The same literal as rust/ripe/tests/seed_vectors.rs asserts from rng::mix64.
            Assert.AreEqual(0xb2b1a8a6e515938dUL, SeedMix.SlotSeed(99, 5));
            var g = new SplitMix64(0);
            Assert.AreEqual(0xE220A8397B1DCDAFUL, g.NextUInt64());
            Assert.AreEqual(0x6E789E6AA1B965F4UL, g.NextUInt64());
            Assert.AreEqual(0xcbf29ce484222325UL, SeedMix.Fnv1a(""));
            Assert.AreEqual(0xaf63dc4c8601ec8cUL, SeedMix.Fnv1a("a"));
        }

        static List<ItemBounds> Bounds(int n, float sx, float sy, float sz)
        {
            var list = new List<ItemBounds>();
            for (int i = 0; i < n; i++)
            {
                // Off-centre boxes of varied size, like real meshes whose origin is not their centre.
                float k = 0.7f + 0.3f * (i % 4) / 3f;
                list.Add(new ItemBounds(new Float3(-0.3f * sx * k, -0.1f * sy, -0.6f * sz * k), new Float3(0.7f * sx * k, 0.9f * sy * k, 0.4f * sz * k)));
            }
            return list;
        }

        [Test]
        public void PlacedItemsStayInsideAndApart()
        {
            foreach (ulong seed in new ulong[] { 1, 2, 3, 1234567 })
            {
                ShelfPlanSettings s = Settings(seed);
                SlotPlan[] plan = ShelfPlanner.Assign(s);
                List<ItemBounds> bounds = Bounds(plan.Length, 0.1f, 0.08f, 0.1f);
                SlotPlacement[] placed = ShelfPlanner.Place(s, plan, bounds);
                var rects = new List<Float2[]>();
                bool anyTurned = false;
                for (int i = 0; i < placed.Length; i++)
                {
                    Float2[] r = Footprint(bounds[i], placed[i]);
                    foreach (Float2 p in r)
                    {
                        Assert.That(p.X >= -0.6f + 0.0025f - 1e-5f && p.X <= 0.6f - 0.0025f + 1e-5f, "slot " + i + " inside in x");
                        Assert.That(p.Z >= -0.2f + 0.0025f - 1e-5f && p.Z <= 0.2f - 0.0025f + 1e-5f, "slot " + i + " inside in z");
                    }
                    float bottom = bounds[i].Min.Y + placed[i].Position.Y;
                    Assert.AreEqual(0f, bottom, 1e-6f, "slot " + i + " stands on the floor");
                    Assert.LessOrEqual(bounds[i].Max.Y + placed[i].Position.Y, 0.3f + 1e-6f);
                    if (Math.Abs(placed[i].YawDegrees) > 1f) anyTurned = true;
                    rects.Add(r);
                }
                Assert.That(anyTurned, "yaw jitter is applied");
                for (int i = 0; i < rects.Count; i++)
                    for (int j = i + 1; j < rects.Count; j++)
                        Assert.IsFalse(Overlap(rects[i], rects[j]), "slots " + i + " and " + j + " intersect (seed " + seed + ")");
            }
        }

        [Test]
        public void ItemsTooBigAreReportedWithTheirSlot()
        {
            ShelfPlanSettings s = Settings(1);
            SlotPlan[] plan = ShelfPlanner.Assign(s);
            List<ItemBounds> bounds = Bounds(plan.Length, 0.1f, 0.08f, 0.1f);
            bounds[5] = new ItemBounds(new Float3(-0.2f, 0, -0.2f), new Float3(0.2f, 0.1f, 0.2f));
            var e = Assert.Throws<ShelfPlanException>(() => ShelfPlanner.Place(s, plan, bounds));
            StringAssert.Contains("slot 5", e.Message);
            bounds = Bounds(plan.Length, 0.1f, 0.08f, 0.1f);
            bounds[3] = new ItemBounds(new Float3(-0.01f, 0, -0.01f), new Float3(0.01f, 0.5f, 0.01f));
            e = Assert.Throws<ShelfPlanException>(() => ShelfPlanner.Place(s, plan, bounds));
            StringAssert.Contains("slot 3", e.Message);
            StringAssert.Contains("tall", e.Message);
        }

        [Test]
        public void BadSettingsAreNamed()
        {
            ShelfPlanSettings s = Settings(1);
            s.Box.Columns = 0;
            StringAssert.Contains("Columns", Assert.Throws<ShelfPlanException>(() => ShelfPlanner.Assign(s)).Message);
            s = Settings(1);
            s.Deformities = new[] { new DeformityShare(1.5f, 1) };
            StringAssert.Contains("Deformities[0]", Assert.Throws<ShelfPlanException>(() => ShelfPlanner.Assign(s)).Message);
            s = Settings(1);
            s.PositionJitter = float.NaN;
            StringAssert.Contains("PositionJitter", Assert.Throws<ShelfPlanException>(() => ShelfPlanner.Assign(s)).Message);
            s = Settings(1);
            s.Species = new[] { new SpeciesShare("", 1) };
            StringAssert.Contains("Species[0].PresetId", Assert.Throws<ShelfPlanException>(() => ShelfPlanner.Assign(s)).Message);
        }

        [Test]
        public void TurnMatchesUnityYaw()
        {
            float x, z;
            ShelfPlanner.Turn(0, 1, 90, out x, out z); // forward turns to the right
            Assert.AreEqual(1f, x, 1e-6f);
            Assert.AreEqual(0f, z, 1e-6f);
            ShelfPlanner.Turn(1, 0, 90, out x, out z); // right turns to the back
            Assert.AreEqual(0f, x, 1e-6f);
            Assert.AreEqual(-1f, z, 1e-6f);
        }

        struct Float2
        {
            public float X, Z;
            public Float2(float x, float z) { X = x; Z = z; }
        }

        // The four corners of an item's bounding box footprint after its placement (yaw, then move).
        static Float2[] Footprint(ItemBounds b, SlotPlacement p)
        {
            var r = new Float2[4];
            float[] xs = { b.Min.X, b.Max.X, b.Max.X, b.Min.X };
            float[] zs = { b.Min.Z, b.Min.Z, b.Max.Z, b.Max.Z };
            for (int k = 0; k < 4; k++)
            {
                float tx, tz;
                ShelfPlanner.Turn(xs[k], zs[k], p.YawDegrees, out tx, out tz);
                r[k] = new Float2(tx + p.Position.X, tz + p.Position.Z);
            }
            return r;
        }

        // Separating axis test of two convex quadrilaterals.
        static bool Overlap(Float2[] a, Float2[] b)
        {
            foreach (Float2[] poly in new[] { a, b })
            {
                for (int k = 0; k < 4; k++)
                {
                    Float2 p = poly[k], q = poly[(k + 1) % 4];
                    float nx = -(q.Z - p.Z), nz = q.X - p.X;
                    float amin = float.MaxValue, amax = float.MinValue, bmin = float.MaxValue, bmax = float.MinValue;
                    foreach (Float2 v in a) { float d = v.X * nx + v.Z * nz; amin = Math.Min(amin, d); amax = Math.Max(amax, d); }
                    foreach (Float2 v in b) { float d = v.X * nx + v.Z * nz; bmin = Math.Min(bmin, d); bmax = Math.Max(bmax, d); }
                    if (amax < bmin || bmax < amin) return false;
                }
            }
            return true;
        }
    }
}
