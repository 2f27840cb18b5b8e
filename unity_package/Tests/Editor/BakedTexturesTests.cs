using System;
using NUnit.Framework;
using Ripe.Layout;

namespace Ripe.Tests.Editor
{
    [TestFixture]
    public class BakedTexturesTests
    {
        [Test]
        public void OnlyTheBaseIsBlockCompressedBcOnDesktopAstcOnMobile()
        {
            Assert.AreEqual(BakedFormat.Bc7, BakedTextures.FormatOf(BakedMap.Base, BakePlatform.Desktop));
            Assert.AreEqual(BakedFormat.Astc6x6, BakedTextures.FormatOf(BakedMap.Base, BakePlatform.Android));
            Assert.AreEqual(BakedFormat.Astc6x6, BakedTextures.FormatOf(BakedMap.Base, BakePlatform.IOS));
            foreach (BakePlatform p in Enum.GetValues(typeof(BakePlatform)))
            {
                // The exact maps keep the formats the baked shader compares values in.
                Assert.AreEqual(BakedFormat.RgbaHalf, BakedTextures.FormatOf(BakedMap.Arrival, p));
                Assert.AreEqual(BakedFormat.RgbaHalf, BakedTextures.FormatOf(BakedMap.Departure, p));
                Assert.AreEqual(BakedFormat.Rgba8, BakedTextures.FormatOf(BakedMap.Coverage, p));
                Assert.AreEqual(BakedFormat.RgbaFloat, BakedTextures.FormatOf(BakedMap.Ramps, p));
                Assert.AreEqual(BakedFormat.R16, BakedTextures.FormatOf(BakedMap.Relief, p));
            }
            foreach (BakedMap m in Enum.GetValues(typeof(BakedMap)))
                Assert.AreEqual(m == BakedMap.Base, BakedTextures.IsCompressed(m), m.ToString());
            Assert.AreEqual(Enum.GetValues(typeof(BakePlatform)).Length, BakedTextures.ImporterPlatformNames.Length);
            CollectionAssert.AreEqual(new[] { "Standalone", "Android", "iPhone" }, BakedTextures.ImporterPlatformNames);
        }

        [Test]
        public void BlockFormatsRoundSidesUpToWholeBlocks()
        {
            // 16 bytes a block: BC7 4 × 4, ASTC 6 × 6.
            Assert.AreEqual(512L * 512, BakedTextures.GpuBytes(BakedFormat.Bc7, 512, 512));
            Assert.AreEqual(86L * 86 * 16, BakedTextures.GpuBytes(BakedFormat.Astc6x6, 512, 512));
            Assert.AreEqual(43L * 43 * 16, BakedTextures.GpuBytes(BakedFormat.Astc6x6, 256, 256));
            Assert.AreEqual(16L, BakedTextures.GpuBytes(BakedFormat.Astc6x6, 1, 1));
            Assert.AreEqual(2L * 16, BakedTextures.GpuBytes(BakedFormat.Bc7, 5, 4));
            Assert.AreEqual(4L * 3 * 5, BakedTextures.GpuBytes(BakedFormat.Rgba8, 3, 5));
            Assert.AreEqual(8L * 3 * 5, BakedTextures.GpuBytes(BakedFormat.RgbaHalf, 3, 5));
            Assert.AreEqual(16L * 3 * 5, BakedTextures.GpuBytes(BakedFormat.RgbaFloat, 3, 5));
            Assert.AreEqual(2L * 3 * 5, BakedTextures.GpuBytes(BakedFormat.R16, 3, 5));
            Assert.Throws<ArgumentOutOfRangeException>(() => BakedTextures.GpuBytes(BakedFormat.Bc7, 0, 4));
            Assert.Throws<ArgumentOutOfRangeException>(() => BakedTextures.GpuBytes(BakedFormat.Bc7, 4, -1));
        }

        [Test]
        public void MipChainsSumEveryLevelWithBlocksRoundedUp()
        {
            // R16 512²: 2 bytes × (512² + 256² + … + 1²) = 2 × 349,525.
            Assert.AreEqual(2L * 349525, BakedTextures.GpuBytesWithMips(BakedFormat.R16, 512));
            // BC7 8²: 4 blocks, then 1 block each for 4², 2², 1².
            Assert.AreEqual(16L * (4 + 1 + 1 + 1), BakedTextures.GpuBytesWithMips(BakedFormat.Bc7, 8));
            // ASTC 6 × 6 at 16²: 3 × 3 blocks, 2 × 2 (8²), then a block each for 4², 2², 1².
            Assert.AreEqual(16L * (9 + 4 + 1 + 1 + 1), BakedTextures.GpuBytesWithMips(BakedFormat.Astc6x6, 16));
            // Not a power of two: level 0 alone (the runtime makes no chain there).
            Assert.AreEqual(BakedTextures.GpuBytes(BakedFormat.R16, 300, 300), BakedTextures.GpuBytesWithMips(BakedFormat.R16, 300));
            Assert.Throws<ArgumentOutOfRangeException>(() => BakedTextures.GpuBytesWithMips(BakedFormat.R16, 0));
            foreach (BakedMap m in Enum.GetValues(typeof(BakedMap)))
                Assert.AreEqual(m == BakedMap.Base || m == BakedMap.Relief, BakedTextures.HasMips(m), m.ToString());
        }

        [Test]
        public void AStimulusCostsItsBasePlusTheExactMaps()
        {
            const int ramp = 256;
            long relief512 = 2L * 349525; // with its mips
            long exact512 = 2L * 8 * 512 * 512 + 4L * 512 * 512 + relief512 + 16L * ramp * BakedTextures.RampRows;
            long bc7Base512 = 16L * (128 * 128 + 64 * 64 + 32 * 32 + 16 * 16 + 8 * 8 + 4 * 4 + 2 * 2 + 1 + 1 + 1);
            Assert.AreEqual(bc7Base512 + exact512, BakedTextures.GpuBytesPerStimulus(512, true, ramp, BakePlatform.Desktop));
            long astc512 = 16L * (86 * 86 + 43 * 43 + 22 * 22 + 11 * 11 + 6 * 6 + 3 * 3 + 2 * 2 + 1 + 1 + 1);
            Assert.AreEqual(astc512 + exact512, BakedTextures.GpuBytesPerStimulus(512, true, ramp, BakePlatform.Android));
            long astc256 = 16L * (43 * 43 + 22 * 22 + 11 * 11 + 6 * 6 + 3 * 3 + 2 * 2 + 1 + 1 + 1);
            Assert.AreEqual(astc256, BakedTextures.GpuBytesPerStimulus(256, false, ramp, BakePlatform.Android));
            // Compression saves most of the base (4 bytes a texel uncompressed), not of the exact maps.
            long uncompressedBase = 4L * 349525; // RGBA8 512² with its mips
            Assert.Less(BakedTextures.GpuBytesPerStimulus(512, false, ramp, BakePlatform.Android) * 8, uncompressedBase);
        }
    }
}
