// Levels and grades through the .NET layer against the real library: the level item replays and
// lies in its band, bands rise with the level, the class never improves as days pass, and bad
// arguments are exceptions naming them.

using System;
using NUnit.Framework;

namespace Ripe.Tests
{
    [TestFixture]
    public class GradingTests
    {
        [Test]
        public void LevelItemsLieInRisingDisjointBandsAndReplay()
        {
            using (Preset p = Preset.Builtin("bell_pepper"))
            {
                LevelItem low = Grading.FindLevel(p, 11, 1, 2);
                LevelItem high = Grading.FindLevel(p, 11, 2, 2);
                foreach (LevelItem it in new[] { low, high })
                {
                    Assert.AreEqual(11UL, it.Seed);
                    Assert.AreEqual(2, it.Levels);
                    Assert.That(it.Deviation, Is.InRange(it.BandLow, it.BandHigh), "in its band");
                    Assert.That(it.Deformity, Is.InRange(0f, 1f));
                }
                Assert.Greater(high.BandLow, low.BandHigh, "disjoint, rising");
                Assert.IsTrue(float.IsPositiveInfinity(high.BandHigh), "the top band is open");
                Assert.Greater(high.Deviation, low.Deviation);
                // The same call gives the same item; the item replays as a plain generation.
                Assert.AreEqual(low, Grading.FindLevel(p, 11, 1, 2));
                using (var m = ProduceMesh.Generate(p, high.ItemSeed, high.Deformity, 0))
                    Assert.AreEqual(high.Deviation, m.Info.Deviation);
                var e = Assert.Throws<RipeException>(() => Grading.FindLevel(p, 11, 3, 2));
                Assert.AreEqual(RipeError.InvalidArgument, e.Error);
                StringAssert.Contains("level", e.Message);
                e = Assert.Throws<RipeException>(() => Grading.FindLevel(p, 11, 1, 11));
                StringAssert.Contains("levels", e.Message);
                Assert.Throws<ArgumentOutOfRangeException>(() => Grading.FindLevel(p, 11, 0, 2));
                Assert.Throws<ArgumentNullException>(() => Grading.FindLevel(null, 11, 1, 2));
            }
        }

        [Test]
        public void ABananaGradeNeverImprovesAndDropsOverItsAgeing()
        {
            using (Preset p = Preset.Builtin("banana"))
            using (var probe = new AgeingManager(p, 1, 8))
            {
                float a = probe.StartDay, b = probe.EndDay;
                var days = new float[6];
                for (int i = 0; i < days.Length; i++) days[i] = a + (b - a) * i / 5f;
                DayGrade[] g = Grading.Grade(p, 3, 0.3f, 32, days);
                Assert.AreEqual(days.Length, g.Length);
                for (int i = 0; i < g.Length; i++)
                {
                    Assert.AreEqual(days[i], g[i].Day);
                    Assert.That(g[i].SizeMm, Is.InRange(100f, 300f), "a banana's length in mm");
                    Assert.GreaterOrEqual((int)g[i].Class, (int)g[i].SkinClass);
                    Assert.GreaterOrEqual((int)g[i].Class, (int)g[i].ShapeClass);
                    if (i > 0) Assert.GreaterOrEqual((int)g[i].Class, (int)g[i - 1].Class, "never improves");
                }
                Assert.Greater((int)g[g.Length - 1].Class, (int)g[0].Class, "it drops a class");
                Assert.Greater(g[g.Length - 1].TotalDefectCm2, 0f);
                float? first = Grading.FirstDayAtOrWorse(g, g[g.Length - 1].Class);
                Assert.IsTrue(first.HasValue && first.Value <= b);
                Assert.IsNull(Grading.FirstDayAtOrWorse(new DayGrade[0], GradeClass.II));
                Assert.AreEqual(0, Grading.Grade(p, 3, 0.3f, 32, new float[0]).Length);

                var e = Assert.Throws<RipeException>(() => Grading.Grade(p, 3, 0.3f, 32, new[] { a, b + 1 }));
                Assert.AreEqual(RipeError.InvalidArgument, e.Error);
                StringAssert.Contains("days[1]", e.Message);
                e = Assert.Throws<RipeException>(() => Grading.Grade(p, 3, 0.3f, 32, days, "no_such_standard"));
                Assert.AreEqual(RipeError.UnknownName, e.Error);
                e = Assert.Throws<RipeException>(() => Grading.Grade(p, 3, float.NaN, 32, days));
                StringAssert.Contains("deformity", e.Message);
                Assert.Throws<ArgumentNullException>(() => Grading.Grade(p, 3, 0.3f, 32, null));
            }
        }
    }
}
