// Ageing through the .NET layer against the real library: deterministic whatever the frame dt,
// seek equals stepping, live equals baked, partial uploads rebuild the full texture, bruises
// seeded at runtime, packing of the shader textures, errors and disposal.

using System;
using NUnit.Framework;

namespace Ripe.Tests
{
    [TestFixture]
    public class AgeingTests
    {
        const int Size = 64;

        static Preset First() { return TestPresets.LoadAgeing(); }

        static void Run(AgeingManager m, double total, double frameDays)
        {
            double done = 0;
            while (done + frameDays < total) { m.Step(frameDays); done += frameDays; }
            m.Step(total - done);
        }

        [Test]
        public void SameSeedSameBytesWhateverTheFrameRate()
        {
            using (Preset p = First())
            using (var a = new AgeingManager(p, 9, Size))
            using (var b = new AgeingManager(p, 9, Size))
            using (var c = new AgeingManager(p, 9, Size))
            {
                // Half a step past a step boundary, so float sums of frame times land in the same step.
                double total = 0.6 * (a.EndDay - a.StartDay) + 0.5 * a.TimeStep;
                Run(a, total, 0.1 / 30);
                Run(b, total, 0.1 / 90);
                c.Seek(a.StartDay + total);
                TestPresets.AssertSame(a.Albedo(), b.Albedo(), "30 Hz and 90 Hz frames give the same albedo");
                TestPresets.AssertSame(a.Height(), b.Height(), "and the same height");
                TestPresets.AssertSame(a.Albedo(), c.Albedo(), "seek equals stepping");
                // Back in time: a seek replays from the start.
                double back = a.StartDay + 0.25 * (a.EndDay - a.StartDay) + 0.5 * a.TimeStep;
                c.Seek(back);
                using (var d = new AgeingManager(p, 9, Size))
                {
                    d.Seek(back);
                    TestPresets.AssertSame(d.Albedo(), c.Albedo(), "seeking back equals a fresh run");
                }
            }
        }

        [Test]
        public void TextureChangesOverTimeAndBySeed()
        {
            using (Preset p = First())
            using (var a = new AgeingManager(p, 1, Size))
            using (var b = new AgeingManager(p, 2, Size))
            {
                byte[] start = a.Albedo();
                a.Seek(a.EndDay);
                b.Seek(b.EndDay);
                Assert.IsTrue(TestPresets.Differ(start, a.Albedo()), "the item ages");
                Assert.IsTrue(TestPresets.Differ(a.Albedo(), b.Albedo()), "another seed ages differently");
            }
        }

        [Test]
        public void ABakeWithProgressReportsOnThisThreadEqualsThePlainBakeAndCancels()
        {
            using (Preset p = First())
            using (var prep = new AgeingPreparation(p, Size))
            using (AgeingBake plain = AgeingBake.Create(prep, 6))
            {
                int thread = System.Threading.Thread.CurrentThread.ManagedThreadId;
                var calls = new System.Collections.Generic.List<int[]>();
                bool offThread = false;
                using (AgeingBake reported = AgeingBake.Create(prep, 6, (done, total) =>
                {
                    offThread |= System.Threading.Thread.CurrentThread.ManagedThreadId != thread;
                    calls.Add(new[] { done, total });
                    return true;
                }))
                {
                    Assert.IsFalse(offThread, "progress comes on the caller's thread");
                    int total = calls[0][1];
                    Assert.Greater(total, 10);
                    Assert.AreEqual(0, calls[0][0], "first report: nothing done");
                    Assert.AreEqual(total, calls[calls.Count - 1][0], "last report: all done");
                    for (int i = 1; i < calls.Count; i++)
                    {
                        Assert.Greater(calls[i][0], calls[i - 1][0], "done rises");
                        Assert.AreEqual(total, calls[i][1]);
                    }
                    foreach (double day in new[] { plain.StartDay, (plain.StartDay + plain.EndDay) / 2, plain.EndDay })
                    {
                        byte[] a, b;
                        ushort[] ha, hb;
                        plain.Composite(day, out a, out ha);
                        reported.Composite(day, out b, out hb);
                        TestPresets.AssertSame(a, b, "albedo at day " + day);
                        TestPresets.AssertSame(ha, hb, "height at day " + day);
                    }
                }
                int cancelCalls = 0;
                Assert.Throws<System.OperationCanceledException>(() => AgeingBake.Create(prep, 6, (d, t) => { cancelCalls++; return false; }));
                Assert.AreEqual(1, cancelCalls, "cancelled at the first report, before any step");
                var thrown = Assert.Throws<System.InvalidOperationException>(() =>
                    AgeingBake.Create(prep, 6, (d, t) => { if (d > 0) throw new System.InvalidOperationException("from the callback"); return true; }));
                Assert.AreEqual("from the callback", thrown.Message, "the callback's own exception comes back");
                Assert.Throws<System.ArgumentNullException>(() => AgeingBake.Create(prep, 6, (System.Func<int, int, bool>)null));
                // The pinned state and the native call leave nothing behind: the prep still works.
                using (AgeingBake again = AgeingBake.Create(prep, 6, (d, t) => true))
                    Assert.AreEqual(plain.Size, again.Size);
            }
        }

        [Test]
        public void LiveEqualsBaked()
        {
            using (Preset p = First())
            using (var live = new AgeingManager(p, 4, Size))
            using (AgeingBake bake = AgeingBake.Create(p, 4, Size))
            {
                Assert.AreEqual(Size, bake.Size);
                Assert.AreEqual(live.StartDay, bake.StartDay);
                Assert.AreEqual(live.EndDay, bake.EndDay);
                for (int k = 1; k <= 8; k++)
                {
                    // The bake at the day the live texture shows (its last completed step).
                    live.Seek(live.StartDay + (live.EndDay - live.StartDay) * k / 8.0 - 0.3 * live.TimeStep);
                    double day = live.ShownDay;
                    Assert.Less(day, live.Day + 1e-6, "the shown day is the last completed step");
                    byte[] albedo;
                    ushort[] height;
                    bake.Composite(day, out albedo, out height);
                    TestPresets.AssertSame(live.Albedo(), albedo, "albedo at day " + day);
                    TestPresets.AssertSame(live.Height(), height, "height at day " + day);
                }
            }
        }

        [Test]
        public unsafe void ChangedRectanglesRebuildTheTexture()
        {
            using (Preset p = First())
            using (var m = new AgeingManager(p, 6, Size))
            {
                byte[] texture = m.Albedo();
                ushort[] height = m.Height();
                m.TakeChanged();
                int frames = 0, partial = 0;
                while (m.Day < m.EndDay && frames < 400)
                {
                    m.Step(m.TimeStep * 0.7);
                    PixelRect r = m.TakeChanged();
                    frames++;
                    if (r.IsEmpty) continue;
                    Assert.That(r.Inside(Size), "rect " + r + " inside the texture");
                    if (r.Area < Size * Size) partial++;
                    fixed (byte* t = texture) m.CopyAlbedoRect(r, t, texture.Length);
                    fixed (ushort* h = height) m.CopyHeightRect(r, h, height.Length);
                }
                TestPresets.AssertSame(m.Albedo(), texture, "uploading only the changed rectangles gives the whole texture");
                TestPresets.AssertSame(m.Height(), height, "height");
                Assert.Greater(partial, 0, "some frames change less than the whole texture");
            }
        }

        [Test]
        public void BruiseSeededAtRuntimeShowsThereAndErrorsAreNamed()
        {
            using (Preset p = First())
            using (var plain = new AgeingManager(p, 3, Size))
            using (var bruised = new AgeingManager(p, 3, Size))
            {
                double mid = plain.StartDay + 0.3 * (plain.EndDay - plain.StartDay);
                plain.Seek(mid);
                bruised.Seek(mid);
                bruised.SeedParticles(AgeingManager.BruisePSystem, 0.5f, 0.5f, 0.01f);
                plain.Step(3 * plain.TimeStep);
                bruised.Step(3 * bruised.TimeStep);
                byte[] a = plain.Albedo(), b = bruised.Albedo();
                int x = Size / 2, y = Size / 2, i = 4 * (y * Size + x);
                Assert.IsFalse(a[i] == b[i] && a[i + 1] == b[i + 1] && a[i + 2] == b[i + 2], "the texel at the bruise changed");
                var e = Assert.Throws<RipeException>(() => bruised.SeedParticles("no_such_psystem", 0.5f, 0.5f, 0.01f));
                Assert.AreEqual(RipeError.UnknownName, e.Error);
                StringAssert.Contains("no_such_psystem", e.Message);
                e = Assert.Throws<RipeException>(() => bruised.SeedParticles(AgeingManager.BruisePSystem, 1.5f, 0.5f, 0.01f));
                Assert.AreEqual(RipeError.InvalidArgument, e.Error);
                e = Assert.Throws<RipeException>(() => bruised.Step(double.NaN));
                Assert.AreEqual(RipeError.InvalidArgument, e.Error);
            }
        }

        [Test]
        public void ABakeOfABruisedItemReplaysTheBruise()
        {
            using (Preset p = First())
            using (var live = new AgeingManager(p, 12, Size))
            {
                live.Seek(live.StartDay + 2 + 0.5 * live.TimeStep);
                // A point on the skin: the atlas layout is per species (band and caps), so the
                // first of a few atlas points that lies in a chart is used.
                bool seeded = false;
                foreach (float v in new[] { 0.6f, 0.5f, 0.4f, 0.3f, 0.7f, 0.2f })
                    foreach (float u in new[] { 0.3f, 0.4f, 0.5f, 0.2f, 0.6f })
                    {
                        if (seeded) break;
                        try { live.SeedParticles(AgeingManager.BruisePSystem, u, v, 0.012f); seeded = true; }
                        catch (RipeException e) { StringAssert.Contains("outside every chart", e.Message); }
                    }
                Assert.IsTrue(seeded, "one of the atlas points lies on the skin");
                using (AgeingBake bake = AgeingBake.FromManager(live))
                {
                    live.Seek(live.StartDay + 5 + 0.5 * live.TimeStep);
                    byte[] albedo;
                    ushort[] height;
                    bake.Composite(live.ShownDay, out albedo, out height);
                    TestPresets.AssertSame(live.Albedo(), albedo, "the bake of a bruised item shows the bruise as the live item does");
                    TestPresets.AssertSame(live.Height(), height, "and its dent");
                    using (AgeingBake plain = AgeingBake.Create(p, 12, Size))
                    {
                        byte[] plainAlbedo;
                        ushort[] plainHeight;
                        plain.Composite(live.ShownDay, out plainAlbedo, out plainHeight);
                        Assert.IsTrue(TestPresets.Differ(albedo, plainAlbedo), "without the bruise the bake looks different");
                    }
                }
            }
        }

        [Test]
        public unsafe void ShaderTexturesPackTheLayers()
        {
            using (Preset p = First())
            using (AgeingBake bake = AgeingBake.Create(p, 5, Size))
            {
                int n = Size * Size;
                var days = new float[4 * n];
                var halves = new ushort[4 * n];
                fixed (float* q = days) bake.CopyArrivalDays(q, days.Length);
                fixed (ushort* q = halves) bake.CopyArrivalHalf(q, halves.Length);
                int covered = 0;
                // Channel k of a texel holds the layer that channel shows in the texel's region.
                var layers = new float[bake.LayerCount][];
                var quantised = new ushort[bake.LayerCount][];
                for (int l = 0; l < bake.LayerCount; l++)
                {
                    layers[l] = new float[n];
                    quantised[l] = new ushort[n];
                    fixed (float* q = layers[l]) bake.CopyArrivalDays(l, q, n);
                    fixed (ushort* q = quantised[l]) bake.CopyArrival(l, q, n);
                }
                for (int i = 0; i < n; i++)
                {
                    int region = AgeingBake.RegionOf(i % Size, i / Size, Size);
                    for (int k = 0; k < AgeingBake.MaxShaderLayers; k++)
                    {
                        int l = bake.ShaderLayer(region, k);
                        bool never = l < 0 || float.IsPositiveInfinity(layers[l][i]);
                        if (l >= 0) Assert.AreEqual(float.IsPositiveInfinity(layers[l][i]), quantised[l][i] == AgeingBake.Never, "u16 and f32 maps agree on coverage");
                        float expected = never ? AgeingBake.NeverDay : layers[l][i];
                        Assert.AreEqual(expected, days[4 * i + k], "channel " + k + " (layer " + l + ") texel " + i);
                        if (!never) Assert.AreEqual(bake.StartDay + quantised[l][i] * bake.TimeQuantum, layers[l][i], bake.TimeQuantum, "u16 quantisation");
                        float half = HalfFloat.ToSingle(halves[4 * i + k]);
                        if (never) Assert.AreEqual(65504f, half);
                        else { covered++; Assert.AreEqual(expected, half, Math.Abs(expected) / 1024f + 1e-6f, "half precision"); }
                    }
                }
                Assert.Greater(covered, 0, "some texel is covered during the run");
                // Every layer that covers a texel has a channel in that texel's region (the test preset
                // has at most four a region).
                for (int l = 0; l < bake.LayerCount; l++)
                    for (int i = 0; i < n; i++)
                    {
                        if (float.IsPositiveInfinity(layers[l][i])) continue;
                        int region = AgeingBake.RegionOf(i % Size, i / Size, Size);
                        bool shown = false;
                        for (int k = 0; k < AgeingBake.MaxShaderLayers; k++) shown |= bake.ShaderLayer(region, k) == l;
                        Assert.IsTrue(shown, "layer " + l + " covers texel " + i + " of region " + region + " and has a channel there");
                    }
                Assert.IsTrue(bake.ShaderShowsEveryLayer);
                var ramps = new float[bake.RampLength * AgeingBake.RampRows * 4];
                fixed (float* r = ramps) bake.CopyRampsTexture(r, ramps.Length);
                foreach (float f in ramps) Assert.That(!float.IsNaN(f));
                Assert.Throws<ArgumentException>(() => { fixed (float* q = days) bake.CopyArrivalDays(q, days.Length - 1); });
            }
        }

        // RipeAgeing.hlsl's RipeBakedTexel, in C#, over the packed float textures the shader reads.
        static void ShaderTexel(float[] baseRgba, ushort[] baseHeight, float[] arrival, float[] departure, byte[] coverage, float[] ramps, int rampLen, int layers,
            float[] rampDays, int size, int i, float t, float start, float end, out float r, out float g, out float b, out float h, out float s, out float layerHeights, out float entryStep)
        {
            layerHeights = 0;
            entryStep = 0;
            t = Math.Max(start, Math.Min(end, t));
            float cr = baseRgba[4 * i] * 255f, cg = baseRgba[4 * i + 1] * 255f, cb = baseRgba[4 * i + 2] * 255f;
            s = baseRgba[4 * i + 3] * 255f;
            // _RipeHeight in baked mode: the base relief (R16 UNorm decoded as RipeDecodeHeight).
            h = baseHeight[i] - 32768f;
            // RipeRegion: the part regions carry their own layers in the four channels.
            int region = AgeingBake.RegionOf(i % size, i / size, size);
            for (int k = 0; k < AgeingBake.MaxShaderLayers; k++)
            {
                float a = arrival[4 * i + k] >= 65000f ? 3e38f : arrival[4 * i + k];
                float d = departure[4 * i + k] >= 65000f ? 3e38f : departure[4 * i + k];
                if ((region != 0 || k < layers) && a <= t && t < d)
                {
                    int row = 8 * region + 2 * k;
                    float duration = region == 0 ? rampDays[k] : ramps[((row + 1) * rampLen) * 4 + 3];
                    int index = duration > 0 ? (int)Math.Min(Math.Floor((t - a) / duration * (rampLen - 1) + 0.5f), rampLen - 1) : rampLen - 1;
                    int c = (row * rampLen + index) * 4, hh = ((row + 1) * rampLen + index) * 4;
                    // RipeAgeing.hlsl: the ramp's opacity times the layer's coverage (RGBA8 UNorm).
                    float al = ramps[c + 3] * (coverage[4 * i + k] / 255f);
                    if (al > 0)
                    {
                        cr += (ramps[c] * 255f - cr) * al;
                        cg += (ramps[c + 1] * 255f - cg) * al;
                        cb += (ramps[c + 2] * 255f - cb) * al;
                        layerHeights = Math.Max(layerHeights, Math.Abs(ramps[hh] - h));
                        // A neighbouring entry's height step (the CPU may round the index a half apart).
                        if (index > 0) entryStep = Math.Max(entryStep, Math.Abs(ramps[hh] - ramps[hh - 4]) * al);
                        if (index < rampLen - 1) entryStep = Math.Max(entryStep, Math.Abs(ramps[hh + 4] - ramps[hh]) * al);
                        h += (ramps[hh] - h) * al;
                        s += (ramps[hh + 1] * 255f - s) * al * ramps[hh + 2];
                    }
                }
            }
            r = cr; g = cg; b = cb;
        }

        // The shader model over a bake's packed maps against the CPU composite at four days; returns
        // the texels of the part regions whose colour at the last of them differs by more than 10
        // of 255 from the base (parts that age show it in baked shader mode).
        static unsafe int AssertShaderMatchesCpu(AgeingBake bake, int size, string what)
        {
            int n = size * size;
            var baseBytes = new byte[4 * n];
            fixed (byte* q = baseBytes) bake.CopyBase(q, baseBytes.Length);
            var baseRgba = new float[4 * n];
            for (int i = 0; i < baseRgba.Length; i++) baseRgba[i] = baseBytes[i] / 255f;
            var baseHeight = new ushort[n];
            fixed (ushort* q = baseHeight) bake.CopyBaseHeight(q, baseHeight.Length);
            var arrival = new float[4 * n];
            var departure = new float[4 * n];
            var ramps = new float[bake.RampLength * AgeingBake.RampRows * 4];
            fixed (float* q = arrival) bake.CopyArrivalDays(q, arrival.Length);
            fixed (float* q = departure) bake.CopyDepartureDays(q, departure.Length);
            var coverage = new byte[4 * n];
            fixed (byte* q = coverage) bake.CopyCoverageRgba8(q, coverage.Length);
            fixed (float* q = ramps) bake.CopyRampsTexture(q, ramps.Length);
            float[] rampDays = bake.ShaderSkinRampDays();
            int layers = bake.ShaderSkinLayers;
            Assert.IsTrue(bake.ShaderShowsEveryLayer, what + ": no region has more than four layers");
            int partsChanged = 0;
            for (int step = 1; step <= 4; step++)
            {
                float t = bake.StartDay + (bake.EndDay - bake.StartDay) * step / 4.5f;
                byte[] albedo;
                ushort[] height;
                bake.Composite(t, out albedo, out height);
                int off = 0;
                string firstOff = "";
                float worst = 0, worstH = 0;
                var shown = new float[3 * n];
                for (int i = 0; i < n; i++)
                {
                    float r, g, b, h, sm, lh, step1;
                    ShaderTexel(baseRgba, baseHeight, arrival, departure, coverage, ramps, bake.RampLength, layers, rampDays, size, i, t, bake.StartDay, bake.EndDay, out r, out g, out b, out h, out sm, out lh, out step1);
                    shown[3 * i] = r; shown[3 * i + 1] = g; shown[3 * i + 2] = b;
                    // Colour and smoothness (the albedo's alpha) alike.
                    float d = Math.Max(Math.Max(Math.Abs(r - albedo[4 * i]), Math.Abs(sm - albedo[4 * i + 3])), Math.Max(Math.Abs(g - albedo[4 * i + 1]), Math.Abs(b - albedo[4 * i + 2])));
                    float dh = Math.Abs(h + 32768 - height[i]);
                    worst = Math.Max(worst, d);
                    worstH = Math.Max(worstH, dh);
                    // The shader reads the RGBA8 ramps (colour and opacity in 8 bits) where the CPU
                    // blends their float tables: colour within 2 steps of 255; height within half
                    // an opacity step (1/510) of the largest height step a layer blended over (its
                    // ramp height minus the height below it) for each of up to four layers, plus
                    // two neighbouring ramp entries' height steps where the CPU's index (age ×
                    // scale) and the shader's ((t − a) / duration × (n − 1)) round apart, plus
                    // 4/255 of the final height and a unit for rounding; a 0.5 mm pit: within
                    // about 18 units, 1 µm (measured worst 16.75 on granny_smith). Known and not
                    // explained: bell_pepper seed 3 at 64², day 13.3, has texels where the CPU's
                    // height is 5 units (0.3 µm) below the base relief with no layer blended in the
                    // model (colour equal); the 4/255 term admits it.
                    if (d > 2 || dh > 1f + 2f * step1 + (Math.Abs(height[i] - 32768f) + lh) * AgeingBake.MaxShaderLayers / 255f)
                    {
                        if (off == 0) firstOff = "texel " + i + " (region " + AgeingBake.RegionOf(i % size, i / size, size) + "): colour off by " + d + ", height by " + dh + " (shader " + h + ", cpu " + (height[i] - 32768) + ", largest layer step " + lh + ", entry step " + step1 + ")";
                        off++;
                    }
                }
                Console.WriteLine(what + ": shader model at day " + t + ": worst colour difference " + worst + ", worst height difference " + worstH);
                Assert.AreEqual(0, off, what + ": texels where the shader's composite differs beyond the 8-bit ramps' quantisation, day " + t + "; first: " + firstOff);
                if (step == 4)
                    for (int i = 0; i < n; i++)
                    {
                        if (AgeingBake.RegionOf(i % size, i / size, size) == 0) continue;
                        float dc = 0;
                        for (int c = 0; c < 3; c++) dc = Math.Max(dc, Math.Abs(shown[3 * i + c] - baseBytes[4 * i + c]));
                        if (dc > 10f) partsChanged++;
                    }
            }
            return partsChanged;
        }

        [Test]
        public void TheShadersCompositeEqualsTheCpuComposite()
        {
            using (Preset p = First())
            using (AgeingBake bake = AgeingBake.Create(p, 8, Size))
                AssertShaderMatchesCpu(bake, Size, "test preset");
        }

        // Every shipped species' scheduled bake, parts included: each region has at most four
        // layers (the part p-systems ride in the part regions' channels), so the baked shaders show
        // what the CPU composite shows, and the parts' ageing shows in them. Before the regional
        // channels, the shaders showed the first four p-systems and dropped the parts (and the test
        // asserted nothing for presets of more than four).
        [Test]
        public void EveryBuiltinSpeciesBakedShaderShowsEveryLayerPartsIncluded()
        {
            int beyondFour = 0;
            foreach (string id in Preset.BuiltinIds())
            foreach (int size in new[] { 64, 128 })
            foreach (ulong seed in new ulong[] { 3, 11 })
            {
                if (size == 128 && seed == 11) continue; // 3 bakes a species: 64² twice, 128² once
                using (Preset p = Preset.Builtin(id))
                using (AgeingBake bake = AgeingBake.Create(p, seed, size))
                {
                    int changed = AssertShaderMatchesCpu(bake, size, id + " seed " + seed + " at " + size + "²");
                    Assert.Greater(changed, 0, id + ": some part-region texel ages visibly in the baked shader; channels " + string.Join(",", new[] { bake.ShaderLayer(0, 0), bake.ShaderLayer(0, 1), bake.ShaderLayer(0, 2), bake.ShaderLayer(0, 3), bake.ShaderLayer(1, 0), bake.ShaderLayer(1, 1), bake.ShaderLayer(2, 0), bake.ShaderLayer(2, 1) }) + " layers " + bake.LayerCount + " days " + bake.StartDay + "-" + bake.EndDay);
                    Assert.GreaterOrEqual(bake.ShaderLayer(1, 0), 0, id + ": the stalks' region has a layer");
                    if (bake.LayerCount > AgeingBake.MaxShaderLayers) beyondFour++;
                }
            }
            Assert.Greater(beyondFour, 15, "most shipped species have more p-systems than four channels (what this test is about)");
        }

        // A bruise recorded into a bake of a species whose four skin p-systems all cover the skin
        // has no channel left: the bake says so (AgeingSurface logs it) instead of dropping it
        // silently.
        [Test]
        public void ABruiseBeyondFourSkinLayersIsReportedAsNotShown()
        {
            const int size = 64;
            using (Preset p = Preset.Builtin("banana"))
            using (var m = new AgeingManager(p, 3, size))
            {
                m.Seek(2.0);
                m.SeedParticles(AgeingManager.BruisePSystem, 0.3f, 0.4f, 0.01f);
                m.Seek(m.EndDay);
                using (AgeingBake bake = AgeingBake.FromManager(m))
                {
                    int bruise = -1;
                    for (int k = 0; k < m.PSystemCount; k++) if (m.PSystemName(k) == AgeingManager.BruisePSystem) bruise = k;
                    Assert.GreaterOrEqual(bruise, 0);
                    int skin = 0;
                    for (int k = 0; k < AgeingBake.MaxShaderLayers; k++) if (bake.ShaderLayer(0, k) >= 0) skin++;
                    Assert.AreEqual(AgeingBake.MaxShaderLayers, skin, "the banana's four skin p-systems take the skin's channels");
                    Assert.IsFalse(bake.ShaderShowsEveryLayer);
                    // The recorded session's layers come after the preset's p-systems in a bake.
                    Assert.Greater(bake.LayerCount, m.PSystemCount);
                    int[] dropped = bake.ShaderDroppedLayers();
                    Assert.AreEqual(1, dropped.Length, "only the bruise is left without a channel");
                    Assert.GreaterOrEqual(dropped[0], m.PSystemCount, "the session's bruise layer");
                }
            }
        }

        [Test]
        public void DisposedAgeingObjectsThrow()
        {
            using (Preset p = First())
            {
                var m = new AgeingManager(p, 1, Size);
                AgeingBake b = AgeingBake.Create(p, 1, Size);
                m.Dispose();
                b.Dispose();
                m.Dispose();
                Assert.Throws<ObjectDisposedException>(() => m.Step(0.1));
                Assert.Throws<ObjectDisposedException>(() => { var d = m.Day; });
                Assert.Throws<ObjectDisposedException>(() => m.Albedo());
                Assert.Throws<ObjectDisposedException>(() => { byte[] a; ushort[] h; b.Composite(1, out a, out h); });
                Assert.Throws<ObjectDisposedException>(() => AgeingBake.FromManager(m));
                var e = Assert.Throws<RipeException>(() => new AgeingManager(p, 1, 1000000));
                Assert.IsNotEmpty(e.Message);
            }
        }
    }
}
