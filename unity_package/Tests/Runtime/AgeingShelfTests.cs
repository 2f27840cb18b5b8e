// The shelf through the .NET layer against the real library: a bruise seeded on the shelf shows,
// tile by tile over the bake, exactly what a live manager given the same bruise shows; seeks back
// replay it; bad input and disposal are reported.

using System;
using NUnit.Framework;

namespace Ripe.Tests
{
    [TestFixture]
    public class AgeingShelfTests
    {
        const int Size = 64;

        /// <summary>Pastes every tile of the collects into <paramref name="albedo"/> and
        /// <paramref name="height"/> (full textures); returns how many tiles item 1 got.</summary>
        static int Paste(AgeingShelf shelf, byte[] albedo, ushort[] height)
        {
            var a = new byte[AgeingShelf.TileBytes];
            var h = new ushort[AgeingShelf.TileBytes / 6];
            int got = 0;
            for (int n = shelf.Collect(1 << 20); n > 0; n = shelf.Collect(1 << 20))
            {
                for (int i = 0; i < n; i++)
                {
                    ShelfTileInfo t = shelf.TileInfo(i);
                    Assert.AreEqual(1, t.Item, "only the bruised item has tiles");
                    shelf.CopyTile(i, a, h);
                    for (int r = 0; r < t.Rect.Height; r++)
                    {
                        int row = (t.Rect.Y + r) * Size + t.Rect.X;
                        Array.Copy(a, r * t.Rect.Width * 4, albedo, row * 4, t.Rect.Width * 4);
                        Array.Copy(h, r * t.Rect.Width, height, row, t.Rect.Width);
                    }
                    got++;
                }
            }
            return got;
        }

        [Test]
        public void ABruiseOnTheShelfEqualsTheLiveManager()
        {
            using (Preset p = TestPresets.LoadAgeing())
            using (var prep = new AgeingPreparation(p, Size))
            using (AgeingBake b0 = AgeingBake.Create(prep, 3))
            using (AgeingBake b1 = AgeingBake.Create(prep, 4))
            using (var live = new AgeingManager(prep, 4))
            using (var shelf = new AgeingShelf(new[] { b0, b1 }, 2))
            {
                Assert.AreEqual(2, shelf.Count);
                double day = live.StartDay + 2.0;
                shelf.Advance(day);
                shelf.Seed(1, AgeingManager.BruisePSystem, 0.5f, 0.5f, 0.01f);
                live.Seek(day);
                live.SeedParticles(AgeingManager.BruisePSystem, 0.5f, 0.5f, 0.01f);
                double later = day + 1.5;
                shelf.Advance(later);
                live.Seek(later);
                shelf.WaitIdle();
                // The shown texture: the bake at the live manager's step, tiles pasted over it.
                byte[] albedo;
                ushort[] height;
                b1.Composite(live.ShownDay, out albedo, out height);
                Assert.Greater(Paste(shelf, albedo, height), 0, "the bruise's tiles came");
                TestPresets.AssertSame(live.Albedo(), albedo, "bake + shelf tiles = live albedo");
                TestPresets.AssertSame(live.Height(), height, "and height");
                Assert.Greater(shelf.Stats.WorkerMilliseconds, 0.0, "the workers did it");
                // Back in time and forwards again: the recorded bruise replays.
                shelf.Advance(day - 1.0);
                shelf.Advance(later);
                live.Seek(day - 1.0);
                live.Seek(later);
                shelf.WaitIdle();
                Paste(shelf, albedo, height);
                TestPresets.AssertSame(live.Albedo(), albedo, "after a seek back and forth");
            }
        }

        [Test]
        public void ADayOffsetAgesAnItemOnItsOwnClock()
        {
            using (Preset p = TestPresets.LoadAgeing())
            using (var prep = new AgeingPreparation(p, Size))
            using (AgeingBake b = AgeingBake.Create(prep, 4))
            using (var live = new AgeingManager(prep, 4))
            using (var shelf = new AgeingShelf(new[] { b, b }, 1))
            {
                // Item 1 is 1.5 days older than the scene (item 0 stays unbruised).
                shelf.SetDayOffset(1, 1.5f);
                double day = live.StartDay + 2.0;
                shelf.Advance(day - 1.5);
                shelf.Seed(1, AgeingManager.BruisePSystem, 0.5f, 0.5f, 0.01f);
                shelf.Advance(day - 0.5);
                live.Seek(day);
                live.SeedParticles(AgeingManager.BruisePSystem, 0.5f, 0.5f, 0.01f);
                live.Seek(day + 1.0);
                shelf.WaitIdle();
                byte[] albedo;
                ushort[] height;
                b.Composite(live.ShownDay, out albedo, out height);
                Assert.Greater(Paste(shelf, albedo, height), 0);
                TestPresets.AssertSame(live.Albedo(), albedo, "seeded and shown at the item's own days");
            }
        }

        [Test]
        public void BadInputIsReported()
        {
            using (Preset p = TestPresets.LoadAgeing())
            using (var prep = new AgeingPreparation(p, Size))
            using (AgeingBake b = AgeingBake.Create(prep, 3))
            {
                Assert.Throws<ArgumentNullException>(() => new AgeingShelf(null));
                Assert.Throws<ArgumentOutOfRangeException>(() => new AgeingShelf(new[] { b }, 0));
                Assert.Throws<RipeException>(() => new AgeingShelf(new AgeingBake[0]));
                Assert.Throws<RipeException>(() => new AgeingShelf(new[] { b }, 17));
                var shelf = new AgeingShelf(new[] { b }, 1);
                Assert.Throws<RipeException>(() => shelf.Collect(100));
                Assert.Throws<RipeException>(() => shelf.TileInfo(0));
                Assert.Throws<RipeException>(() => shelf.CopyTile(0, new byte[8], null));
                Assert.Throws<RipeException>(() => shelf.Seed(0, "nope", 0.5f, 0.5f, 0));
                Assert.Throws<RipeException>(() => shelf.Seed(1, AgeingManager.BruisePSystem, 0.5f, 0.5f, 0));
                Assert.Throws<RipeException>(() => shelf.Seed(0, AgeingManager.BruisePSystem, float.NaN, 0.5f, 0));
                Assert.Throws<RipeException>(() => shelf.SetPriority(0, -1));
                Assert.Throws<RipeException>(() => shelf.SetDayOffset(0, float.NaN));
                Assert.Throws<RipeException>(() => shelf.SetDayOffset(1, 0));
                Assert.Throws<ArgumentOutOfRangeException>(() => shelf.SetDayOffset(-1, 0));
                Assert.Throws<RipeException>(() => shelf.Advance(double.PositiveInfinity));
                shelf.Dispose();
                Assert.Throws<ObjectDisposedException>(() => shelf.Advance(1));
                Assert.Throws<ObjectDisposedException>(() => shelf.Collect());
                b.Dispose();
                Assert.Throws<ObjectDisposedException>(() => new AgeingShelf(new[] { b }));
            }
        }
    }
}
