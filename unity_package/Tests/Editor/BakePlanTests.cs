using System;
using System.Collections.Generic;
using NUnit.Framework;
using Ripe.Layout;

namespace Ripe.Tests.Editor
{
    [TestFixture]
    public class BakePlanTests
    {
        static List<SlotAssignment> Shelf()
        {
            return new List<SlotAssignment>
            {
                TestData.Pear(2, 0.5f).At(0, 0f),
                TestData.Apple(1, 0f).At(1, 0f),
                TestData.Apple(1, 0f).At(2, 4f), // same stimulus, other start day
                TestData.Apple(1, 0.75f).At(3, 0f),
            };
        }

        [Test]
        public void OneJobPerDistinctStimulusInAStableOrder()
        {
            var plan = BakePlanner.Plan(Shelf(), new BakeOptions());
            Assert.IsTrue(plan.CanRun);
            Assert.AreEqual(3, plan.Jobs.Count);
            Assert.AreEqual("apple", plan.Jobs[0].Stimulus.PresetId);
            CollectionAssert.AreEqual(new[] { 1, 2 }, plan.Jobs[0].Slots);
            Assert.AreSame(plan.Jobs[0], plan.JobOfSlot(2));
            var reversed = Shelf();
            reversed.Reverse();
            var again = BakePlanner.Plan(reversed, new BakeOptions());
            for (int i = 0; i < plan.Jobs.Count; i++)
                Assert.AreEqual(plan.Jobs[i].MeshPath, again.Jobs[i].MeshPath, "input order does not matter");
        }

        [Test]
        public void PathsAreReadableUniqueAndInsideTheFolder()
        {
            var plan = BakePlanner.Plan(Shelf(), new BakeOptions { OutputFolder = "Assets/Study/Baked/" });
            var j = plan.Jobs[0];
            Assert.AreEqual("Assets/Study/Baked/apple/apple_a1b2c3d4_0000000000000001_d0000_mesh.asset", j.MeshPath);
            Assert.AreEqual("Assets/Study/Baked/apple/apple_a1b2c3d4_0000000000000001_d0000_albedo.png", j.AlbedoPath);
            Assert.AreEqual("Assets/Study/Baked/apple/apple_a1b2c3d4_0000000000000001_d0000_arrival.asset", j.ArrivalPath);
            Assert.AreEqual("Assets/Study/Baked/apple/apple_a1b2c3d4_0000000000000001_d0000_departure.asset", j.DeparturePath);
            Assert.AreEqual("Assets/Study/Baked/apple/apple_a1b2c3d4_0000000000000001_d0000_ramps.asset", j.RampsPath);
            Assert.AreEqual("Assets/Study/Baked/apple/apple_a1b2c3d4_0000000000000001_d0000_relief.asset", j.ReliefPath);
            CollectionAssert.AreEqual(new[] { "Assets/Study", "Assets/Study/Baked", "Assets/Study/Baked/apple", "Assets/Study/Baked/pear" }, plan.Folders);
            var all = new HashSet<string>();
            foreach (var job in plan.Jobs)
            {
                Assert.IsTrue(all.Add(job.MeshPath));
                Assert.IsTrue(all.Add(job.AlbedoPath));
                Assert.IsTrue(all.Add(job.ArrivalPath));
                Assert.IsTrue(all.Add(job.DeparturePath));
                Assert.IsTrue(all.Add(job.CoveragePath));
                Assert.IsTrue(all.Add(job.RampsPath));
            }
        }

        [Test]
        public void StimuliThatRoundToOneNameGetDistinctPaths()
        {
            var slots = new List<SlotAssignment>
            {
                TestData.Apple(1, 0.1f).At(0, 0f),
                TestData.Apple(1, 0.10001f).At(1, 0f),
            };
            var plan = BakePlanner.Plan(slots, new BakeOptions());
            Assert.AreEqual(2, plan.Jobs.Count);
            Assert.AreNotEqual(plan.Jobs[0].MeshPath, plan.Jobs[1].MeshPath);
            StringAssert.EndsWith("_d0100_2_mesh.asset", plan.Jobs[1].MeshPath);
        }

        [Test]
        public void AgeingMapsAreOptional()
        {
            var plan = BakePlanner.Plan(Shelf(), new BakeOptions { BakeAgeing = false });
            foreach (var j in plan.Jobs)
            {
                Assert.IsNull(j.ArrivalPath);
                Assert.IsNull(j.DeparturePath);
                Assert.IsNull(j.CoveragePath);
                Assert.IsNull(j.RampsPath);
                Assert.IsNotNull(j.AlbedoPath);
            }
        }

        [Test]
        public void BadOptionsAndSlotsAreListedNotThrown()
        {
            var slots = Shelf();
            slots.Add(new SlotAssignment { Slot = 9, PresetId = "apple", PresetHash = "nothex", Seed = 1 });
            slots.Add(TestData.Apple(1).At(1, 0f));
            var plan = BakePlanner.Plan(slots, new BakeOptions { OutputFolder = "/tmp/out", TextureSize = 300 });
            Assert.IsFalse(plan.CanRun);
            var text = string.Join("\n", plan.Problems.ConvertAll(p => p.ToString()).ToArray());
            StringAssert.Contains("options.OutputFolder", text);
            StringAssert.Contains("options.TextureSize", text);
            StringAssert.Contains("slots[4]: preset hash", text);
            StringAssert.Contains("slots[5].Slot: slot 1 is assigned twice", text);
            Assert.IsFalse(BakePlanner.Plan(Shelf(), new BakeOptions { OutputFolder = "Assets/../x" }).CanRun);
        }

        [Test]
        public void SafeNameKeepsOnlyPortableCharacters()
        {
            Assert.AreEqual("granny_smith", BakePlanner.SafeName("granny_smith"));
            Assert.AreEqual("a_b_c-d", BakePlanner.SafeName("A b/c-d"));
            Assert.AreEqual("_", BakePlanner.SafeName(""));
        }
    }

    [TestFixture]
    public class BakeRunnerTests
    {
        sealed class FakeBackend : IBakeBackend
        {
            public readonly List<string> Calls = new List<string>();
            public string FailOn;

            public void Begin(BakePlan plan) { Calls.Add("begin " + plan.Folders.Count); }

            public void Bake(BakeJob job)
            {
                if (job.MeshPath == FailOn) throw new InvalidOperationException("native error: out of texels");
                Calls.Add("bake " + job.Stimulus.Seed);
            }

            public void End(BakeReport report) { Calls.Add("end " + report.Done.Count); }
        }

        static BakePlan Plan(int n)
        {
            var slots = new List<SlotAssignment>();
            for (int i = 0; i < n; i++) slots.Add(TestData.Apple((ulong)i).At(i, 0f));
            return BakePlanner.Plan(slots, new BakeOptions());
        }

        [Test]
        public void RunsEveryJobWithRisingProgress()
        {
            var backend = new FakeBackend();
            var fractions = new List<float>();
            var report = BakeRunner.Run(Plan(4), backend, (info, p) => { fractions.Add(p); return false; });
            Assert.AreEqual(4, report.Done.Count);
            Assert.IsFalse(report.Cancelled);
            CollectionAssert.AreEqual(new[] { 0f, 0.25f, 0.5f, 0.75f, 1f }, fractions);
            Assert.AreEqual("begin 2", backend.Calls[0], "Assets/RipeBaked and its apple folder");
            Assert.AreEqual("end 4", backend.Calls[backend.Calls.Count - 1]);
            Assert.AreEqual("baked 4 of 4", report.Summary());
        }

        [Test]
        public void CancelStopsBeforeTheNextJobAndStillEnds()
        {
            var backend = new FakeBackend();
            int calls = 0;
            var report = BakeRunner.Run(Plan(5), backend, (info, p) => ++calls == 3);
            Assert.IsTrue(report.Cancelled);
            Assert.AreEqual(2, report.Done.Count);
            Assert.AreEqual("end 2", backend.Calls[backend.Calls.Count - 1]);
            StringAssert.Contains("cancelled", report.Summary());
        }

        [Test]
        public void AFailingJobIsReportedAndTheOthersRun()
        {
            var plan = Plan(3);
            var backend = new FakeBackend { FailOn = plan.Jobs[1].MeshPath };
            var report = BakeRunner.Run(plan, backend, (info, p) => false);
            Assert.AreEqual(2, report.Done.Count);
            Assert.AreEqual(1, report.Failures.Count);
            StringAssert.Contains("out of texels", report.Failures[0].Message);
            Assert.AreSame(plan.Jobs[1], report.Failures[0].Job);
        }

        [Test]
        public void APlanWithProblemsDoesNotRun()
        {
            var plan = BakePlanner.Plan(new List<SlotAssignment>(), new BakeOptions { OutputFolder = "C:/x" });
            var backend = new FakeBackend();
            var e = Assert.Throws<ArgumentException>(() => BakeRunner.Run(plan, backend, (i, p) => false));
            StringAssert.Contains("options.OutputFolder", e.Message);
            Assert.AreEqual(0, backend.Calls.Count);
        }
    }
}
