// The ageing clock's mapping of real seconds to days, and the live scheduler's budget, fairness
// and allocation-free ticks (with a fake time source in which each update costs a known time).

using System;
using System.Collections.Generic;
using NUnit.Framework;

namespace Ripe.Tests
{
    [TestFixture]
    public class AgeingTimelineTests
    {
        [Test]
        public void SpeedPauseAndJump()
        {
            var t = new AgeingTimeline(2, 0.5);
            Assert.AreEqual(2.0, t.Day);
            t.Advance(4);
            Assert.AreEqual(4.0, t.Day, 1e-12);
            t.Paused = true;
            t.Advance(100);
            Assert.AreEqual(4.0, t.Day, 1e-12);
            t.Paused = false;
            t.Speed = 2;
            t.Advance(0.25);
            Assert.AreEqual(4.5, t.Day, 1e-12);
            int jumps = t.JumpCount;
            t.JumpTo(1);
            Assert.AreEqual(1.0, t.Day);
            Assert.AreEqual(jumps + 1, t.JumpCount);
            Assert.AreEqual(4.0, t.ItemDay(3f), 1e-12);
            Assert.AreEqual(0.0, AgeingTimeline.ItemDay(1, -5f), "an item is never younger than day 0");
        }

        [Test]
        public void ManySmallFramesEqualOneLongOne()
        {
            var a = new AgeingTimeline(0, 0.1);
            var b = new AgeingTimeline(0, 0.1);
            for (int i = 0; i < 9000; i++) a.Advance(1.0 / 90); // 100 s at 90 Hz
            b.Advance(100);
            Assert.AreEqual(b.Day, a.Day, 1e-9);
        }

        [Test]
        public void BadInputIsRefused()
        {
            var t = new AgeingTimeline();
            Assert.Throws<ArgumentOutOfRangeException>(() => t.Advance(-1));
            Assert.Throws<ArgumentOutOfRangeException>(() => t.Advance(double.NaN));
            Assert.Throws<ArgumentOutOfRangeException>(() => t.JumpTo(-0.5));
            Assert.Throws<ArgumentOutOfRangeException>(() => t.Speed = double.PositiveInfinity);
            Assert.Throws<ArgumentOutOfRangeException>(() => new AgeingTimeline(double.NaN));
        }
    }

    [TestFixture]
    public class LiveAgeingSchedulerTests
    {
        sealed class FakeTime : ITimeSource
        {
            public long T;
            public long Now() { return T; }
            public long Frequency { get { return 1000000; } } // microseconds
        }

        sealed class Item : ILiveAgeingItem, ILiveAgeingPriority
        {
            readonly FakeTime _time;
            long _cost;
            uint _jitter; // 0: exact costs; else an LCG state varying each cost by up to ±20 %
            public double Shown = -1;
            public int Updates;
            public float Share = 1;
            public bool Always; // needs an update every frame
            public long LastServed = -1, LongestGap;
            public long Frame; // set by the test before each Tick
            public Item(FakeTime time, long costMicros, uint jitterSeed = 0) { _time = time; _cost = costMicros; _jitter = jitterSeed; }
            public float ScreenShare { get { return Share; } }
            public long Cost { set { _cost = value; } }
            public bool NeedsUpdate(double day) { return Always || Shown != day; }
            public void UpdateTo(double day)
            {
                long c = _cost;
                if (_jitter != 0)
                {
                    _jitter = _jitter * 1664525u + 1013904223u;
                    c = _cost * (80 + (long)(_jitter >> 8) % 41) / 100;
                }
                _time.T += c;
                Shown = day;
                Updates++;
                if (LastServed >= 0) LongestGap = Math.Max(LongestGap, Frame - LastServed);
                LastServed = Frame;
            }
        }

        static double P99(List<long> v)
        {
            v.Sort();
            return v[(int)Math.Ceiling(v.Count * 0.99) - 1];
        }

        [Test]
        public void NeverSpendsMoreThanTheCapAndServesEveryoneInTurn()
        {
            var time = new FakeTime();
            var s = new LiveAgeingScheduler(4, time) { BudgetMilliseconds = 0.55 };
            var items = new List<Item>();
            for (int i = 0; i < 200; i++) { var it = new Item(time, 100); items.Add(it); s.Add(it); } // 0.1 ms each
            Assert.AreEqual(200, s.Count);
            double day = 0;
            int total = 0;
            for (int frame = 0; frame < 100; frame++)
            {
                day += 0.001;
                long before = time.T;
                int n = s.Tick(day);
                Assert.LessOrEqual(time.T - before, 550, "frame " + frame + " stays within the 0.55 ms cap");
                Assert.GreaterOrEqual(n, 1);
                total += n;
            }
            Assert.AreEqual(0, s.Overruns);
            Assert.Greater(total, 470, "five 0.1 ms updates fit each 0.55 ms frame once the cost is known (the first frames predict it 2× dearer)");
            Assert.LessOrEqual(total, 500);
            // In turn: nobody is served twice before everybody was served once.
            int min = int.MaxValue, max = 0;
            foreach (Item it in items) { min = Math.Min(min, it.Updates); max = Math.Max(max, it.Updates); }
            Assert.LessOrEqual(max - min, 1, "updates are spread evenly");
        }

        [Test]
        public void TheCapHoldsAtP99WithVaryingCostsAndNoItemStarves()
        {
            var time = new FakeTime();
            var s = new LiveAgeingScheduler(256, time) { BudgetMilliseconds = 0.5 };
            var items = new List<Item>();
            for (int i = 0; i < 200; i++)
            {
                // 10–60 µs, ±20 % per update (about 12 fit a frame: each item every 16 frames on
                // average); shares from large (1) to out of view (0).
                var it = new Item(time, 10 + (i * 37) % 51, (uint)(i + 1)) { Always = true };
                it.Share = i % 10 == 0 ? 0f : (i % 3 == 0 ? 1f : 0.3f);
                items.Add(it);
                s.Add(it);
            }
            var ticks = new List<long>();
            const int Frames = 10000;
            for (int f = 0; f < Frames; f++)
            {
                foreach (Item it in items) it.Frame = f;
                long before = time.T;
                s.Tick(f * 0.001);
                ticks.Add(time.T - before);
            }
            Assert.LessOrEqual(P99(ticks), 500, "the 99th percentile of the time per frame is under the 0.5 ms cap");
            Assert.Less(s.Overruns, Frames / 100, "fewer than 1 % of the frames overrun");
            // Every item is served, none waits longer than the bound, and rank follows the share.
            int bound = LiveAgeingScheduler.MaxWaitFrames + items.Count;
            long inView = 0, small = 0, outOfView = 0;
            int nIn = 0, nSmall = 0, nOut = 0;
            for (int i = 0; i < items.Count; i++)
            {
                Item it = items[i];
                Assert.Greater(it.Updates, 0, "item " + i + " was served");
                Assert.LessOrEqual(it.LongestGap, bound, "item " + i + " waited at most MaxWaitFrames + n frames");
                if (it.Share == 0) { outOfView += it.Updates; nOut++; }
                else if (it.Share == 1) { inView += it.Updates; nIn++; }
                else { small += it.Updates; nSmall++; }
            }
            Assert.LessOrEqual(s.LongestWaitFrames, bound);
            Assert.Greater(inView / (double)nIn, small / (double)nSmall, "large items are updated more often than small ones");
            Assert.Greater(small / (double)nSmall, outOfView / (double)nOut, "items out of view least often");
        }

        [Test]
        public void AnUpdateDearerThanTheCapRunsAloneOnceOverdue()
        {
            var time = new FakeTime();
            var s = new LiveAgeingScheduler(8, time) { BudgetMilliseconds = 0.5 };
            var dear = new Item(time, 2000) { Always = true }; // 2 ms: four times the cap
            var cheap = new Item(time, 100) { Always = true };
            s.Add(dear);
            s.Add(cheap);
            Assert.AreEqual(1, s.Tick(1), "an update of unknown cost runs only as the frame's first");
            Assert.AreEqual(1, dear.Updates);
            Assert.AreEqual(1, s.Overruns);
            Assert.AreEqual(4.0, s.PredictedMilliseconds(0), 1e-9, "its cost × (1 + 2 × 0.5): the first relative error assumed");
            for (int f = 0; f < 400; f++)
            {
                long before = time.T;
                int n = s.Tick(2 + f);
                long spent = time.T - before;
                dear.Frame = cheap.Frame = f + 1;
                Assert.LessOrEqual(n, spent > 500 ? 1 : 2, "the dear update runs alone");
            }
            Assert.Greater(dear.Updates, 400 / (LiveAgeingScheduler.MaxWaitFrames + 2), "it is not starved");
            Assert.LessOrEqual(dear.Updates, 400 / LiveAgeingScheduler.MaxWaitFrames + 2, "only when overdue");
            Assert.Greater(cheap.Updates, 350, "the cheap item is served the other frames");
            Assert.AreEqual(dear.Updates, s.Overruns, "each dear update is an overrun, counted");
        }

        [Test]
        public void RemoveKeepsTheRing()
        {
            var time = new FakeTime();
            var s = new LiveAgeingScheduler(2, time) { BudgetMilliseconds = 1000 };
            var items = new Item[5];
            for (int i = 0; i < 5; i++) { items[i] = new Item(time, 1); s.Add(items[i]); }
            s.Add(items[0]);
            Assert.AreEqual(5, s.Count, "adding twice registers once");
            Assert.IsTrue(s.Remove(items[2]));
            Assert.IsFalse(s.Remove(items[2]));
            Assert.AreEqual(4, s.Tick(3));
            Assert.AreEqual(-1.0, items[2].Shown);
            Assert.Throws<ArgumentNullException>(() => s.Add(null));
            Assert.Throws<ArgumentOutOfRangeException>(() => s.BudgetMilliseconds = 0);
        }

        // Bytes allocated by this thread so far (GC.GetAllocatedBytesForCurrentThread, in Mono and
        // .NET Standard 2.1, looked up so the tests compile on older profiles), or -1.
        public static Func<long> AllocatedBytes()
        {
            var m = typeof(GC).GetMethod("GetAllocatedBytesForCurrentThread", Type.EmptyTypes);
            return m == null ? null : (Func<long>)Delegate.CreateDelegate(typeof(Func<long>), m);
        }

        [Test]
        public void TicksDoNotAllocate()
        {
            var time = new FakeTime();
            var s = new LiveAgeingScheduler(256, time);
            for (int i = 0; i < 200; i++) s.Add(new Item(time, 10));
            for (int i = 0; i < 100; i++) s.Tick(i); // warm up (JIT)
            Func<long> allocated = AllocatedBytes();
            if (allocated != null)
            {
                long idle = allocated();
                idle = allocated() - idle; // the counter's own cost (0 through a delegate)
                long before = allocated();
                for (int i = 100; i < 10100; i++) s.Tick(i);
                long after = allocated();
                Assert.AreEqual(0, after - before - idle, "10,000 ticks over 200 items allocate no managed memory");
            }
            // Independent of that counter: a million ticks would fill the nursery many times over
            // if a tick allocated even one small object.
            var small = new LiveAgeingScheduler(4, time);
            for (int i = 0; i < 2; i++) small.Add(new Item(time, 10));
            small.Tick(0);
            int collections = GC.CollectionCount(0);
            for (int i = 1; i <= 1000000; i++) small.Tick(i);
            Assert.AreEqual(collections, GC.CollectionCount(0), "no garbage collection during a million ticks");
        }
    }

    [TestFixture]
    public class LiveAgeingTrackerTests
    {
        [Test]
        public void UpdatesOnlyWhenTheStepChanges()
        {
            var t = new LiveAgeingTracker(2f, 0, 10, 0.25);
            Assert.IsTrue(t.NeedsUpdate(0, 0), "the first frame updates");
            bool seek;
            double arg;
            t.Plan(0, 0, out seek, out arg);
            Assert.IsTrue(seek, "the first update seeks to the item's day");
            Assert.AreEqual(2.0, arg, "scene day 0 is item day 2 (its start day)");
            Assert.AreEqual(8, t.ShownStep);
            Assert.IsFalse(t.NeedsUpdate(0.2, 0), "still in step 8");
            Assert.IsTrue(t.NeedsUpdate(0.25, 0), "step 9");
            t.Plan(0.3, 0, out seek, out arg);
            Assert.IsFalse(seek);
            Assert.AreEqual(0.3, arg, 1e-12, "forwards: a step by the difference");
            Assert.IsTrue(t.NeedsUpdate(0.3, 1), "a clock jump always updates");
            t.Plan(0.1, 1, out seek, out arg);
            Assert.IsTrue(seek, "a jump seeks");
            Assert.AreEqual(2.1, arg, 1e-12);
            t.Plan(0.05, 1, out seek, out arg);
            Assert.IsTrue(seek, "going back seeks");
            t.Plan(100, 1, out seek, out arg);
            Assert.AreEqual(10.0, t.Day, "clamped to the end of the run");
            Assert.IsFalse(t.NeedsUpdate(200, 1), "nothing changes after the end");
            t.Invalidate();
            Assert.IsTrue(t.NeedsUpdate(200, 1), "invalidated: update again (a bruise was seeded)");
        }

        [Test]
        public void SkippedFramesAddUpToTheSameDay()
        {
            var a = new LiveAgeingTracker(0f, 0, 10, 0.1);
            double sum = 0;
            bool seek;
            double arg;
            a.Plan(0, 0, out seek, out arg);
            for (int f = 1; f <= 900; f++)
            {
                double day = f * 0.1 / 90;
                if (!a.NeedsUpdate(day, 0)) continue;
                a.Plan(day, 0, out seek, out arg);
                Assert.IsFalse(seek);
                sum += arg;
            }
            Assert.AreEqual(a.Day, sum, 1e-9, "the steps asked for add up to the day shown");
            Assert.AreEqual(1.0, a.Day, 1e-9);
        }
    }
}
