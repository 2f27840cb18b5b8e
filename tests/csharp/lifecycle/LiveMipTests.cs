// Mip chains of the live textures (albedo with its smoothness alpha, height for the normals):
// every level on the "GPU" is the box filter of what the native manager shows at that day, after
// the first upload, ageing and a bruise sent as tiles; the arrival-time maps of baked mode have
// none; sizes that are not powers of two get none.
using System;
using NUnit.Framework;
using UnityEngine;

namespace Ripe.Tests.Lifecycle
{
    [TestFixture]
    public class LiveMipChains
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

        static double ToLinear(byte c)
        {
            double v = c / 255.0;
            return v <= 0.04045 ? v / 12.92 : Math.Pow((v + 0.055) / 1.055, 2.4);
        }

        static double ToSrgb255(double l)
        {
            double v = l <= 0.0031308 ? 12.92 * l : 1.055 * Math.Pow(l, 1.0 / 2.4) - 0.055;
            return 255.0 * Math.Min(1.0, Math.Max(0.0, v));
        }

        // Level k straight from level 0, in doubles: each texel the mean of its 2^k × 2^k block
        // (colour in linear light, alpha and height as stored): colour and alpha within one unit of
        // 255, height within half a unit of 65535 per level (each level rounds once).
        static void AssertLevels(AgeingSurface surface, AgeingManager m, int size)
        {
            Assert.AreEqual(TextureFormat.R16, surface.HeightMap.format);
            AssertLevels(surface.Albedo, m.Albedo(), surface.HeightMap, m.Height(), size, surface.MipLevels);
        }

        internal static void AssertLevels(Texture2D albedo, byte[] a0, Texture2D height, ushort[] h0, int size, int levels)
        {
            for (int k = 1; k < levels; k++)
            {
                int w = size >> k, b = 1 << k;
                byte[] ga = StandIn.GpuPixels(albedo, k);
                byte[] gh = StandIn.GpuPixels(height, k);
                Assert.AreEqual(w * w * 4, ga.Length, "level " + k + " is " + w + "²");
                double worst = 0, worstHeight = 0;
                for (int y = 0; y < w; y++)
                    for (int x = 0; x < w; x++)
                    {
                        var sum = new double[5];
                        for (int j = 0; j < b; j++)
                            for (int i = 0; i < b; i++)
                            {
                                int t = (y * b + j) * size + x * b + i;
                                for (int c = 0; c < 3; c++) sum[c] += ToLinear(a0[4 * t + c]);
                                sum[3] += a0[4 * t + 3];
                                sum[4] += h0[t];
                            }
                        int o = y * w + x;
                        for (int c = 0; c < 3; c++) worst = Math.Max(worst, Math.Abs(ToSrgb255(sum[c] / (b * b)) - ga[4 * o + c]));
                        worst = Math.Max(worst, Math.Abs(sum[3] / (b * b) - ga[4 * o + 3]));
                        worstHeight = Math.Max(worstHeight, Math.Abs(sum[4] / (b * b) - BitConverter.ToUInt16(gh, 2 * o)));
                    }
                Assert.LessOrEqual(worst, 1.0, "level " + k + " is the box filter of level 0 (worst colour or alpha difference " + worst + ")");
                Assert.LessOrEqual(worstHeight, 0.5 * k, "level " + k + " height is the box filter of level 0 (worst difference " + worstHeight + " of 65535)");
            }
        }

        [Test]
        public void EveryLevelIsTheBoxFilterOfTheShownTextureAfterAgeingAndABruise()
        {
            const int size = 128; // two tiles a side: the levels coarser than a tile are remade too
            Clock(2f);
            ShelfSpawner s = Fixture.Spawner(1, 1, AgeingMode.Live, size);
            StandIn.DeltaTime = 0.5f;
            StandIn.Frame();
            ProduceItem item = s.Items[0];
            AgeingSurface surface = item.Surface;
            Assert.AreEqual(8, surface.MipLevels, "128² down to 1²");
            Assert.AreEqual(8, surface.Albedo.mipmapCount);
            Assert.AreEqual(8, surface.HeightMap.mipmapCount);
            Assert.AreEqual(FilterMode.Trilinear, surface.Albedo.filterMode);
            using (var m = new AgeingManager(RipeSession.Builtin(item.PresetId), item.Seed, size))
            {
                m.Seek(surface.ShownDay);
                AssertLevels(surface, m, size);
                for (int f = 0; f < 3; f++) StandIn.Frame();
                Assert.Greater(surface.ShownDay, 1.0);
                m.Seek(surface.ShownDay);
                CollectionAssert.AreEqual(m.Albedo(), StandIn.GpuPixels(surface.Albedo), "level 0 as the native texture");
                AssertLevels(surface, m, size);
                // A bruise: a few tiles and their mips, not whole textures (the clock stands still
                // for that frame, else a day of ageing changes every texel of the item).
                StandIn.DeltaTime = 0f;
                double day = surface.ShownDay;
                // In the middle of the body's band, away from its cuts (a bruise at a cut:
                // ABruiseAtACapCutUploadsEachChartsRectangleNotTheAtlasBetween).
                var uv = new Vector2(0.3f, 0.15f);
                Assert.IsTrue(item.StartBruise(uv, 0.006f));
                long before = TileUpload.UploadedBytes;
                StandIn.Frame();
                long sent = TileUpload.UploadedBytes - before;
                m.Seek(day);
                m.SeedParticles(AgeingManager.BruisePSystem, uv.x, uv.y, 0.006f);
                m.Seek(surface.ShownDay);
                CollectionAssert.AreEqual(m.Albedo(), StandIn.GpuPixels(surface.Albedo));
                AssertLevels(surface, m, size);
                Assert.Greater(sent, 0);
                // One item's whole chain (every level of both textures, R16 height): the bruise
                // sends well under a quarter of it.
                long chain = 0;
                for (int k = 0; k < surface.MipLevels; k++) chain += (long)(size >> k) * (size >> k) * (4 + 2);
                Assert.Less(sent, chain / 4, "a bruise sends " + sent + " bytes, the whole chain is " + chain);
            }
        }

        // After a bruise of 6 mm at uv on day `day`, the item's GPU textures (albedo and height,
        // level 0 byte for byte, then every mip level) equal a native manager's that was given
        // the same bruise on the same day.
        static void AssertGpuEqualsNativeBruise(ProduceItem item, AgeingSurface surface, double day, Vector2 uv, int size)
        {
            using (var m = new AgeingManager(RipeSession.Builtin(item.PresetId), item.Seed, size))
            {
                m.Seek(day);
                m.SeedParticles(AgeingManager.BruisePSystem, uv.x, uv.y, 0.006f);
                m.Seek(surface.ShownDay);
                CollectionAssert.AreEqual(m.Albedo(), StandIn.GpuPixels(surface.Albedo), "albedo level 0 as the native texture");
                ushort[] h = m.Height();
                var hb = new byte[2 * h.Length];
                Buffer.BlockCopy(h, 0, hb, 0, hb.Length);
                CollectionAssert.AreEqual(hb, StandIn.GpuPixels(surface.HeightMap), "height level 0 as the native texture");
                AssertLevels(surface, m, size);
            }
        }

        // Bytes one upload of rects[0..n) sends (every mip level, R16 height) onto fresh textures
        // of manager m's present state: what those rectangles cost on their own.
        static long BytesOfUpload(AgeingManager m, PixelRect[] rects, int n, int size)
        {
            var a = new Texture2D(size, size, TextureFormat.RGBA32, true, false);
            var h = new Texture2D(size, size, TileUpload.HeightFormat(), true, true);
            var mips = new LiveMips(size);
            TileUpload.UploadAll(m, a, h, mips);
            long before = TileUpload.UploadedBytes;
            TileUpload.UploadRects(m, rects, n, a, h, mips);
            long sent = TileUpload.UploadedBytes - before;
            UnityEngine.Object.Destroy(a);
            UnityEngine.Object.Destroy(h);
            return sent;
        }

        [Test]
        public void ABruiseAtACapCutUploadsEachChartsRectangleNotTheAtlasBetween()
        {
            const int size = 128;
            Clock(2f);
            ShelfSpawner s = Fixture.Spawner(1, 1, AgeingMode.Live, size);
            StandIn.DeltaTime = 0.5f;
            for (int f = 0; f < 3; f++) StandIn.Frame();
            StandIn.DeltaTime = 0f; // the clock stands still: only the bruise changes texels
            StandIn.Frame();
            ProduceItem item = s.Items[0];
            AgeingSurface surface = item.Surface;
            double day = surface.ShownDay;
            Assert.Greater(day, 0.5);
            AgeingPreparation prep = RipeSession.Preparation(RipeSession.Builtin(item.PresetId), size);

            // A bruise at a cut: up the atlas column u = 0.3, the first centre whose bruise
            // rewrites texels of two charts (the band and, through the twins, a cap).
            var rects = new PixelRect[64];
            int n = 0;
            Vector2 uv = default(Vector2);
            long perChart = 0, union = 0;
            for (int row = 0; row < size && n < 2; row++)
            {
                using (var probe = new AgeingManager(prep, item.Seed))
                {
                    Assert.LessOrEqual(probe.MaxChangedRects, rects.Length);
                    probe.Seek(day);
                    probe.TakeChangedRects(rects);
                    uv = new Vector2(0.3f, (row + 0.5f) / size);
                    try { probe.SeedParticles(AgeingManager.BruisePSystem, uv.x, uv.y, 0.006f); }
                    catch (RipeException) { continue; } // no chart there
                    n = probe.TakeChangedRects(rects);
                    if (n < 2) continue;
                    perChart = BytesOfUpload(probe, rects, n, size);
                    PixelRect u = rects[0];
                    for (int k = 1; k < n; k++)
                    {
                        PixelRect r = rects[k];
                        int x0 = Math.Min(u.X, r.X), y0 = Math.Min(u.Y, r.Y);
                        u = new PixelRect(x0, y0, Math.Max(u.X + u.Width, r.X + r.Width) - x0, Math.Max(u.Y + u.Height, r.Y + r.Height) - y0);
                    }
                    var one = new[] { u };
                    union = BytesOfUpload(probe, one, 1, size);
                    for (int k = 0; k < n; k++) Assert.Less(rects[k].Area, size * size, "a bruise, not a whole recomposite");
                }
            }
            Assert.GreaterOrEqual(n, 2, "some centre up the column meets a cut");

            Assert.IsTrue(item.StartBruise(uv, 0.006f));
            long before = TileUpload.UploadedBytes;
            StandIn.Frame();
            long sent = TileUpload.UploadedBytes - before;
            Console.WriteLine("bruise at a cap cut (uv {0:F3}, {1:F3}), {2}² live with mips: {3} bytes uploaded; the charts' rectangles alone {4} bytes ({5} rectangles); one rectangle around both {6} bytes",
                uv.x, uv.y, size, sent, perChart, n, union);
            Assert.Greater(sent, 0);
            Assert.LessOrEqual(sent, perChart, "the upload sends the charts' own rectangles");
            Assert.Less(sent, union, "not the one rectangle spanning the atlas between the charts");

            AssertGpuEqualsNativeBruise(item, surface, day, uv, size);
        }

        // One rectangle around rects[0..n).
        static PixelRect Around(PixelRect[] rects, int n)
        {
            PixelRect u = rects[0];
            for (int k = 1; k < n; k++)
            {
                PixelRect r = rects[k];
                int x0 = Math.Min(u.X, r.X), y0 = Math.Min(u.Y, r.Y);
                u = new PixelRect(x0, y0, Math.Max(u.X + u.Width, r.X + r.Width) - x0, Math.Max(u.Y + u.Height, r.Y + r.Height) - y0);
            }
            return u;
        }

        // A bruise on the band's u = 0 / 1 seam rewrites both ends of the band's rows: the manager
        // reports the two sides (ripe_ageing_take_dirty_rects), and the upload sends no more than
        // those two rectangles alone, less than one rectangle the band's width (what it sent
        // before: the test fails then); the textures equal the native manager's byte for byte.
        [Test]
        public void ABruiseOnTheBandsSeamUploadsItsTwoSidesNotTheBandsWidth()
        {
            const int size = 128;
            Clock(2f);
            ShelfSpawner s = Fixture.Spawner(1, 1, AgeingMode.Live, size);
            StandIn.DeltaTime = 0.5f;
            for (int f = 0; f < 3; f++) StandIn.Frame();
            StandIn.DeltaTime = 0f; // the clock stands still: only the bruise changes texels
            StandIn.Frame();
            ProduceItem item = s.Items[0];
            AgeingSurface surface = item.Surface;
            double day = surface.ShownDay;
            AgeingPreparation prep = RipeSession.Preparation(RipeSession.Builtin(item.PresetId), size);

            // Up the atlas column of the seam (u of the first texel column), the first centre whose
            // bruise rewrites texels at both ends of the atlas rows (the band's two sides).
            var rects = new PixelRect[64];
            int n = 0;
            Vector2 uv = default(Vector2);
            long sides = 0, across = 0;
            bool found = false;
            for (int row = 0; row < size && !found; row++)
            {
                using (var probe = new AgeingManager(prep, item.Seed))
                {
                    Assert.LessOrEqual(probe.MaxChangedRects, rects.Length);
                    probe.Seek(day);
                    probe.TakeChangedRects(rects);
                    uv = new Vector2(0.5f / size, (row + 0.5f) / size);
                    try { probe.SeedParticles(AgeingManager.BruisePSystem, uv.x, uv.y, 0.006f); }
                    catch (RipeException) { continue; } // no chart there
                    n = probe.TakeChangedRects(rects);
                    bool left = false, right = false;
                    for (int k = 0; k < n; k++)
                    {
                        left |= rects[k].X == 0;
                        right |= rects[k].X + rects[k].Width == size;
                    }
                    if (!left || !right) continue;
                    found = true;
                    for (int k = 0; k < n; k++) Assert.Less(rects[k].Width, size / 2, "the seam's sides, not the band's width: rectangle " + k);
                    sides = BytesOfUpload(probe, rects, n, size);
                    across = BytesOfUpload(probe, new[] { Around(rects, n) }, 1, size);
                }
            }
            Assert.IsTrue(found, "some centre up the seam's column wraps across it");

            Assert.IsTrue(item.StartBruise(uv, 0.006f));
            long before = TileUpload.UploadedBytes;
            StandIn.Frame();
            long sent = TileUpload.UploadedBytes - before;
            Console.WriteLine("bruise on the band's seam (uv {0:F4}, {1:F3}), {2}² live with mips: {3} bytes uploaded; the two sides alone {4} bytes ({5} rectangles); one rectangle across the band {6} bytes",
                uv.x, uv.y, size, sent, sides, n, across);
            Assert.Greater(sent, 0);
            Assert.LessOrEqual(sent, sides, "the upload sends the seam's two sides");
            Assert.Less(sent, across, "not one rectangle the band's width");

            AssertGpuEqualsNativeBruise(item, surface, day, uv, size);
        }

        // Live uploads of changed tiles with their mips allocate no managed memory once every
        // staging texture and scratch buffer exists (DESIGN.md: no per-frame managed allocation):
        // GC.GetAllocatedBytesForCurrentThread (Mono 6.8, .NET Standard 2.1) over 3 passes of
        // rectangles of every size class, after one pass to warm up.
        [Test]
        public void TileUploadsWithMipsAllocateNothingAfterWarmUp()
        {
            const int size = 256;
            var allocatedMethod = typeof(GC).GetMethod("GetAllocatedBytesForCurrentThread", Type.EmptyTypes);
            Assert.IsNotNull(allocatedMethod, "GC.GetAllocatedBytesForCurrentThread exists on this runtime");
            var allocated = (Func<long>)Delegate.CreateDelegate(typeof(Func<long>), allocatedMethod);
            Assert.IsTrue(TileUpload.TilesSupported);
            string id = Preset.BuiltinIds()[0];
            using (var m = new AgeingManager(RipeSession.Preparation(RipeSession.Builtin(id), size), 11))
            {
                m.Seek(4.0);
                var a = new Texture2D(size, size, TextureFormat.RGBA32, true, false);
                var h = new Texture2D(size, size, TileUpload.HeightFormat(), true, true);
                var mips = new LiveMips(size);
                TileUpload.UploadAll(m, a, h, mips);
                // A bruise-sized cell, a cell across four tiles, a row of tiles, the whole texture.
                var rects = new[]
                {
                    new PixelRect(70, 90, 5, 4), new PixelRect(60, 60, 9, 9), new PixelRect(0, 128, 256, 20),
                    new PixelRect(0, 0, size, size), new PixelRect(200, 3, 40, 61),
                };
                Action pass = () => { foreach (PixelRect r in rects) TileUpload.UploadRect(m, r, a, h, mips); };
                for (int i = 0; i < 4; i++) pass(); // every staging texture of the rings, the JIT
                long idle = allocated();
                idle = allocated() - idle;
                long tiles = TileUpload.UploadedTiles;
                long before = allocated();
                for (int i = 0; i < 3; i++) pass();
                long grew = allocated() - before - idle;
                Assert.Greater(TileUpload.UploadedTiles - tiles, 3 * 16, "the passes sent tiles");
                Assert.AreEqual(0, grew, "bytes allocated by 3 passes of tile uploads with mips");
                UnityEngine.Object.Destroy(a);
                UnityEngine.Object.Destroy(h);
            }
        }

        // Baked mode: the base albedo and its relief never change, so their chains are made once
        // (TileUpload.WriteStaticLevels), the same box filter as the live ones: checked against
        // level 0 of what went to the "GPU", where no BC compression hides the texels.
        [Test]
        public void BakedBaseAndReliefHaveTheBoxFilteredChain()
        {
            const int size = 64;
            StandIn.UnsupportedFormats.Add(TextureFormat.DXT5); // the base stays RGBA32: its texels are checkable
            StandIn.UnsupportedFormats.Add(TextureFormat.ASTC_6x6);
            ShelfSpawner s = Fixture.Spawner(1, 1, AgeingMode.Baked, size);
            StandIn.Frame();
            AgeingSurface surface = s.Items[0].Surface;
            Texture2D albedo = surface.Albedo, relief = surface.HeightMap;
            Assert.AreEqual(TextureFormat.RGBA32, albedo.format);
            Assert.AreEqual(TextureFormat.R16, relief.format);
            foreach (Texture2D t in new[] { albedo, relief })
            {
                Assert.AreEqual(7, t.mipmapCount, t.name + ": 64² down to 1²");
                Assert.AreEqual(FilterMode.Trilinear, t.filterMode, t.name);
                Assert.IsFalse(t.isReadable, t.name + ": the CPU copy is freed");
            }
            byte[] a0 = StandIn.GpuPixels(albedo, 0);
            byte[] h0b = StandIn.GpuPixels(relief, 0);
            var h0 = new ushort[size * size];
            Buffer.BlockCopy(h0b, 0, h0, 0, h0b.Length);
            // Level 0 is the bake's base and relief, and they are not flat (else any filter passes).
            int distinct = new System.Collections.Generic.HashSet<ushort>(h0).Count;
            Assert.Greater(distinct, 8, "the relief has detail to filter");
            AssertLevels(albedo, a0, relief, h0, size, albedo.mipmapCount);
            var m = s.Items[0].GetComponent<MeshRenderer>().sharedMaterial;
            Assert.AreSame(relief, m.GetTexture(AgeingSurface.HeightProperty), "the relief with its chain is what the material samples");
        }

        [Test]
        public void BakedBaseIsCompressedWithEveryLevelOnDesktop()
        {
            const int size = 64;
            ShelfSpawner s = Fixture.Spawner(1, 1, AgeingMode.Baked, size);
            StandIn.Frame();
            Texture2D albedo = s.Items[0].Surface.Albedo;
            Assert.AreEqual(TextureFormat.DXT5, albedo.format);
            Assert.AreEqual(7, albedo.mipmapCount, "compression keeps the chain");
            // 16 bytes a 4 × 4 block; the 2², 1² levels take a block each: 64² → 16² … 1 block.
            long gpu = 0;
            for (int k = 0; k < albedo.mipmapCount; k++) gpu += StandIn.GpuPixels(albedo, k).Length;
            Assert.AreEqual(16L * (256 + 64 + 16 + 4 + 1 + 1 + 1), gpu);
        }

        [Test]
        public void AStaticChainRefusesTexturesItCannotFill()
        {
            var noMips = new Texture2D(64, 64, TextureFormat.RGBA32, false, true) { name = "no mips" };
            var ex = Assert.Throws<ArgumentException>(() => TileUpload.WriteStaticLevels(noMips, null, null));
            StringAssert.Contains("no mips has 1 mip levels", ex.Message);
            var odd = new Texture2D(96, 96, TextureFormat.RGBA32, true, true) { name = "odd" };
            Assert.Throws<ArgumentException>(() => TileUpload.WriteStaticLevels(odd, null, null), "96² gets no mips (MipFilter.LevelCount)");
            var h = new Texture2D(64, 64, TextureFormat.R16, true, true) { name = "h" };
            ex = Assert.Throws<ArgumentException>(() => TileUpload.WriteStaticLevels(null, new ushort[10], h));
            StringAssert.Contains("10 values for a 64² height map", ex.Message);
            Assert.Throws<ArgumentException>(() => TileUpload.WriteStaticLevels(null, null, h), "a height texture needs its values");
            Assert.Throws<ArgumentNullException>(() => TileUpload.WriteStaticLevels(null, null, null));
            var half = new Texture2D(32, 32, TextureFormat.RGBA32, true, true) { name = "half" };
            Assert.Throws<ArgumentException>(() => TileUpload.WriteStaticLevels(half, new ushort[64 * 64], h), "both of one size");
            var r16 = new Texture2D(64, 64, TextureFormat.R16, true, true) { name = "r16" };
            Assert.Throws<ArgumentException>(() => TileUpload.WriteStaticLevels(r16, null, null), "the albedo is RGBA32");
            foreach (var t in new[] { noMips, odd, h, half, r16 }) UnityEngine.Object.Destroy(t);
        }

        [Test]
        public void SizesThatAreNotPowersOfTwoAndBakedArrivalMapsHaveNoMips()
        {
            ShelfSpawner s = Fixture.Spawner(1, 1, AgeingMode.Frozen, 96);
            StandIn.Frame();
            Assert.AreEqual(1, s.Items[0].Surface.MipLevels);
            Assert.AreEqual(1, s.Items[0].Surface.Albedo.mipmapCount);
            ShelfSpawner b = Fixture.Spawner(1, 1, AgeingMode.Baked, 64);
            StandIn.Frame();
            foreach (int property in new[] { AgeingSurface.ArrivalProperty, AgeingSurface.DepartureProperty, AgeingSurface.CoverageProperty })
            {
                var t = (Texture2D)b.Items[0].GetComponent<MeshRenderer>().sharedMaterial.GetTexture(property);
                Assert.IsNotNull(t);
                Assert.AreEqual(1, t.mipmapCount, "point-sampled maps have no mips");
                Assert.AreEqual(FilterMode.Point, t.filterMode);
            }
        }
    }
}
