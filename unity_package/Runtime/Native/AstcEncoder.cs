// ASTC compression of RGBA8 texture levels by the native library (ripe_astc_encode_rgba8; the
// encoder is ripe::export::astc, Khronos Data Format Specification 1.3 chapter 23): what a device
// that samples ASTC but not BC (Android and iOS headsets) uses for a baked item's base texture,
// where Unity's runtime Texture2D.Compress only produces DXT/BC or ETC. 6 × 6 blocks (3.56 bits a
// texel, 16 bytes a block), as the layout baker's importer settings use for Android and iOS.
// Thread-safe: worker threads may encode at once. No UnityEngine reference.

using System;
using Ripe.Native;

namespace Ripe
{
    /// <summary>ASTC 6 × 6 LDR compression of RGBA8 levels on the native side.</summary>
    public static unsafe class AstcEncoder
    {
        /// <summary>Texels a block side (6 × 6 blocks).</summary>
        public const int BlockSize = 6;

        /// <summary>Bytes the ASTC 6 × 6 blocks of a <paramref name="width"/> ×
        /// <paramref name="height"/> level take (16 a block, partial edge blocks included).</summary>
        public static int EncodedLength(int width, int height)
        {
            if (width <= 0 || width > 16384) throw new ArgumentOutOfRangeException("width", width, "a level side is 1 to 16384 texels");
            if (height <= 0 || height > 16384) throw new ArgumentOutOfRangeException("height", height, "a level side is 1 to 16384 texels");
            RipeLibrary.EnsureReady();
            return checked((int)NativeMethods.ripe_astc_encoded_len((uint)width, (uint)height, BlockSize, BlockSize));
        }

        /// <summary>Bytes of the blocks of a whole square mip chain from a
        /// <paramref name="size"/>² level 0 down to 1 × 1 (<paramref name="levels"/> levels), in
        /// the order Texture2D.LoadRawTextureData expects them.</summary>
        public static int ChainLength(int size, int levels)
        {
            if (levels < 1) throw new ArgumentOutOfRangeException("levels", levels, "at least one level");
            long n = 0;
            for (int k = 0; k < levels; k++)
            {
                int s = Math.Max(1, size >> k);
                n += EncodedLength(s, s);
            }
            return checked((int)n);
        }

        /// <summary>Encodes one RGBA8 level (<paramref name="width"/> × <paramref name="height"/>
        /// × 4 bytes at <paramref name="pixels"/>) into <paramref name="destination"/>
        /// (<see cref="EncodedLength"/> bytes). Throws RipeException naming the argument on bad
        /// input (nothing is written then).</summary>
        public static void Encode(byte* pixels, int pixelsLength, int width, int height, byte* destination, int capacity)
        {
            if (pixelsLength < 0) throw new ArgumentOutOfRangeException("pixelsLength");
            if (capacity < 0) throw new ArgumentOutOfRangeException("capacity");
            RipeLibrary.EnsureReady();
            NativeCall.Check(NativeMethods.ripe_astc_encode_rgba8(pixels, NativeCall.Size(pixelsLength), (uint)Math.Max(0, width), (uint)Math.Max(0, height),
                BlockSize, BlockSize, destination, NativeCall.Size(capacity)));
        }

        /// <summary>As <see cref="Encode(byte*, int, int, int, byte*, int)"/> for managed arrays;
        /// returns the blocks.</summary>
        public static byte[] Encode(byte[] rgba, int width, int height)
        {
            if (rgba == null) throw new ArgumentNullException("rgba");
            var blocks = new byte[EncodedLength(width, height)];
            fixed (byte* p = rgba)
            fixed (byte* o = blocks)
                Encode(p, rgba.Length, width, height, o, blocks.Length);
            return blocks;
        }
    }
}
