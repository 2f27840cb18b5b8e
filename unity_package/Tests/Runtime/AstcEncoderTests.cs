// AstcEncoder on the real native library: block counts of levels and chains, a flat level is
// void-extent blocks carrying the colour as the ASTC specification lays them out (Khronos Data
// Format Specification 1.3 §23.23: bits 0-8 0x1FC, 10-11 set, 12-63 all ones, then RGBA as
// UNORM16), the same bytes for the same pixels, and bad input refused by name.
using System;
using NUnit.Framework;

namespace Ripe.Tests
{
    [TestFixture]
    public class AstcEncoderTests
    {
        static byte[] Level(int w, int h, Func<int, int, int, byte> f)
        {
            var px = new byte[w * h * 4];
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++)
                    for (int c = 0; c < 4; c++) px[(y * w + x) * 4 + c] = f(x, y, c);
            return px;
        }

        [Test]
        public void LengthsCountWholeAndPartialBlocks()
        {
            Assert.AreEqual(16, AstcEncoder.EncodedLength(1, 1));
            Assert.AreEqual(16, AstcEncoder.EncodedLength(6, 6));
            Assert.AreEqual(4 * 16, AstcEncoder.EncodedLength(7, 12));
            Assert.AreEqual(86 * 86 * 16, AstcEncoder.EncodedLength(512, 512));
            // 256² down to 1²: 43², 22², 11², 6², 3², 2², 1, 1, 1 blocks.
            Assert.AreEqual((43 * 43 + 22 * 22 + 11 * 11 + 6 * 6 + 3 * 3 + 2 * 2 + 1 + 1 + 1) * 16, AstcEncoder.ChainLength(256, 9));
            Assert.Throws<ArgumentOutOfRangeException>(() => AstcEncoder.EncodedLength(0, 4));
            Assert.Throws<ArgumentOutOfRangeException>(() => AstcEncoder.EncodedLength(4, 16385));
        }

        [Test]
        public void AFlatLevelIsVoidExtentBlocksOfItsColour()
        {
            byte[] flat = Level(12, 6, (x, y, c) => new byte[] { 200, 100, 50, 255 }[c]);
            byte[] blocks = AstcEncoder.Encode(flat, 12, 6);
            Assert.AreEqual(32, blocks.Length);
            for (int b = 0; b < 2; b++)
            {
                ulong head = BitConverter.ToUInt64(blocks, 16 * b);
                Assert.AreEqual(0x1FCUL, head & 0x1FF, "void-extent mode, block " + b);
                Assert.AreEqual(0UL, (head >> 9) & 1, "LDR, block " + b);
                Assert.AreEqual(0xFFFFFFFFFFFFFUL << 12 | 3UL << 10, head & ~0x3FFUL, "extents 'all', block " + b);
                CollectionAssert.AreEqual(new ushort[] { 200 * 257, 100 * 257, 50 * 257, 255 * 257 },
                    new[] { BitConverter.ToUInt16(blocks, 16 * b + 8), BitConverter.ToUInt16(blocks, 16 * b + 10), BitConverter.ToUInt16(blocks, 16 * b + 12), BitConverter.ToUInt16(blocks, 16 * b + 14) });
            }
        }

        [Test]
        public void TheSamePixelsGiveTheSameBytesAndDetailIsNotVoidExtent()
        {
            byte[] px = Level(30, 18, (x, y, c) => (byte)(c == 3 ? 255 - 3 * x : (x * 8 + y * (c + 1) * 5) & 255));
            byte[] a = AstcEncoder.Encode(px, 30, 18);
            byte[] b = AstcEncoder.Encode(px, 30, 18);
            CollectionAssert.AreEqual(a, b);
            Assert.AreEqual(5 * 3 * 16, a.Length);
            Assert.AreNotEqual(0x1FC, BitConverter.ToUInt16(a, 0) & 0x1FF, "a gradient block is not one colour");
        }

        [Test]
        public unsafe void BadInputIsRefusedByName()
        {
            byte[] px = Level(8, 8, (x, y, c) => (byte)x);
            var ex = Assert.Throws<RipeException>(() => AstcEncoder.Encode(px, 8, 9));
            StringAssert.Contains("pixels", ex.Message);
            Assert.Throws<ArgumentNullException>(() => AstcEncoder.Encode(null, 8, 8));
            var small = new byte[AstcEncoder.EncodedLength(8, 8) - 1];
            for (int i = 0; i < small.Length; i++) small[i] = 0xAA;
            fixed (byte* p = px)
            fixed (byte* o = small)
            {
                byte* pp = p, oo = o;
                var e2 = Assert.Throws<RipeException>(() => AstcEncoder.Encode(pp, px.Length, 8, 8, oo, small.Length));
                StringAssert.Contains("out", e2.Message);
            }
            foreach (byte v in small) Assert.AreEqual(0xAA, v, "nothing written on failure");
        }
    }
}
