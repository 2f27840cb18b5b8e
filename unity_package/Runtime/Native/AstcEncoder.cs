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

        [ThreadStatic] static long t_Levels;

        /// <summary>Levels this thread has asked the encoder for (diagnostics: the tests check
        /// which thread of a spawn encodes).</summary>
        public static long LevelsEncodedOnThisThread { get { return t_Levels; } }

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
            t_Levels++;
            NativeCall.Check(NativeMethods.ripe_astc_encode_rgba8(pixels, NativeCall.Size(pixelsLength), (uint)Math.Max(0, width), (uint)Math.Max(0, height),
                BlockSize, BlockSize, destination, NativeCall.Size(capacity)));
        }

        /// <summary>Encodes a square RGBA8 base texture's whole mip chain from its level 0
        /// (<paramref name="size"/>² texels, 4 bytes each, in <paramref name="level0"/>): levels 1 ..
        /// <paramref name="levels"/> − 1 made by <see cref="MipFilter"/>'s box filter (the colour
        /// averaged in linear light), as the Unity layer writes a baked base's levels; then every
        /// level's blocks, in the order Texture2D.LoadRawTextureData expects them
        /// (<see cref="ChainLength"/> bytes). Allocates its own buffers: any thread, at once.
        /// A spawn's worker threads run it so that the main thread only loads the blocks.</summary>
        public static byte[] EncodeChain(byte[] level0, int size, int levels)
        {
            if (level0 == null) throw new ArgumentNullException("level0");
            if (levels < 1 || levels > MipFilter.LevelCount(size))
                throw new ArgumentOutOfRangeException("levels", levels, "1, or up to " + MipFilter.LevelCount(size) + " for a " + size + "² texture");
            if (level0.Length != 4L * size * size) throw new ArgumentException(level0.Length + " bytes for a " + size + "² RGBA8 level", "level0");
            var blocks = new byte[ChainLength(size, levels)];
            int at = 0;
            ushort[] filtered = null; // level k's filter values (16-bit linear colour, alpha × 257)
            byte[] rgba = level0;
            fixed (byte* o = blocks)
            {
                for (int k = 0; k < levels; k++)
                {
                    int s = Math.Max(1, size >> k);
                    if (k > 0)
                    {
                        var next = new ushort[4 * s * s];
                        if (k == 1)
                        {
                            fixed (byte* p0 = level0) MipFilter.HalfAlbedo(p0, level0.Length, size, next);
                        }
                        else MipFilter.Half(filtered, 2 * s, 2 * s, 4, next);
                        filtered = next;
                        rgba = new byte[4 * s * s];
                        fixed (byte* d = rgba) MipFilter.EncodeAlbedo(filtered, s, 0, 0, s, s, d, rgba.Length, s);
                    }
                    int n = EncodedLength(s, s);
                    fixed (byte* p = rgba) Encode(p, rgba.Length, s, s, o + at, n);
                    at += n;
                }
            }
            return blocks;
        }

        /// <summary>The ASTC blocks of <paramref name="bake"/>'s base with its whole mip chain at
        /// <paramref name="size"/>² (<see cref="EncodeChain"/>): what the Unity layer's
        /// AgeingSurface loads for a baked base on a device with ASTC and no BC. A spawn's worker
        /// threads call it, so it lives here, in the engine-free layer (the Unity component's type
        /// holds Shader.PropertyToID ids in its static fields, which a worker must not be the one
        /// to initialise). Any thread, for a bake no other thread uses.</summary>
        internal static byte[] EncodeBakeBase(AgeingBake bake, int size)
        {
            if (bake == null) throw new ArgumentNullException("bake");
            var level0 = new byte[4 * size * size];
            fixed (byte* p = level0) bake.CopyBase(p, level0.Length);
            return EncodeChain(level0, size, MipFilter.LevelCount(size));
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
