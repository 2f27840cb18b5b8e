// Live texture upload of only what changed: the changed rectangle is cut into cells of a
// 64-texel grid; each cell's texels go into a small staging texture (its edge the next power of
// two of the cell, 8 to 64), which one Apply(false) sends to the GPU, and Graphics.CopyTexture
// (the region overload, GPU side) puts it in place in the item's texture. The item's textures
// are made non-readable after their first whole upload (Apply(false, true)), so their CPU copy
// is freed. Where the device cannot copy textures (SystemInfo.copyTextureSupport is None), the
// rectangle is written into the readable texture and the whole texture is applied.
//
// Staging textures are shared by every item (a ring of four per format, edge and colour space):
// Apply and CopyTexture are queued on the render thread in call order, so a staging texture
// reused later in the frame is copied before it is overwritten.
//
// Height maps: R16 where the device samples it (SystemInfo.SupportsTextureFormat), else RHalf,
// else RFloat, the same [0, 1] value (32768 = no displacement) either way.
//
// Mip chains (live textures of a power-of-two size, LiveMips): the first upload writes every level
// (MipFilter's box filter, on the CPU). Then each changed cell sends, besides its own texels, the
// texels of every level that cover it: the cell's 64-texel tile is read whole from the manager,
// filtered down to 1 × 1, and the covering region of each level goes through a staging texture
// and Graphics.CopyTexture into that level. The levels coarser than a tile's 1 × 1 (one texel per
// tile and less) are kept on the CPU (LiveMips); the levels below it (TileLevels + 1 ..) are
// remade from them and sent whole when a tile changed: 21 texels at 512², 85 at 1024².

using System.Collections.Generic;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using UnityEngine;
using UnityEngine.Rendering;

namespace Ripe
{
    /// <summary>Uploads changed texels of live ageing textures as tiles; counts the bytes sent.</summary>
    public static class TileUpload
    {
        /// <summary>Edge of the tile grid, in texels.</summary>
        public const int TileEdge = 64;
        const int Ring = 4;

        static readonly Dictionary<long, Texture2D[]> s_Staging = new Dictionary<long, Texture2D[]>();
        static readonly Dictionary<long, int> s_Next = new Dictionary<long, int>();
        static readonly byte[] s_Albedo = new byte[TileEdge * TileEdge * 4];
        static readonly ushort[] s_Height = new ushort[TileEdge * TileEdge];

        // Scratch of the mip filter and the height conversions, owned by the uploader and grown to
        // the largest texture seen (so no managed allocation once every size was uploaded): two
        // levels of albedo and height filter values (each level is made from the other), a whole
        // level-0 height map, and height values on their way to an RHalf or RFloat texture.
        static readonly ushort[][] s_LevelAlbedo = new ushort[2][];
        static readonly ushort[][] s_LevelHeight = new ushort[2][];
        static ushort[] s_Height0;
        static ushort[] s_Values;

        static ushort[] Scratch(ref ushort[] buffer, int length)
        {
            if (buffer == null || buffer.Length < length) buffer = new ushort[length];
            return buffer;
        }

        /// <summary>Bytes sent to the GPU by live ageing since the session started (staging tiles,
        /// or whole textures on the fall-back path).</summary>
        public static long UploadedBytes { get; private set; }

        /// <summary>Tiles sent since the session started.</summary>
        public static long UploadedTiles { get; private set; }

        /// <summary>Whether tiles can be copied on this device (else whole textures are applied).</summary>
        public static bool TilesSupported
        {
            get { return (SystemInfo.copyTextureSupport & CopyTextureSupport.Basic) != 0; }
        }

        /// <summary>The height map's format on this device: R16, else RHalf, else RFloat.</summary>
        public static TextureFormat HeightFormat()
        {
            if (SystemInfo.SupportsTextureFormat(TextureFormat.R16)) return TextureFormat.R16;
            if (SystemInfo.SupportsTextureFormat(TextureFormat.RHalf)) return TextureFormat.RHalf;
            return TextureFormat.RFloat;
        }

        /// <summary>Writes the whole textures from the manager and applies them; with tiles
        /// supported the textures become non-readable (their CPU copy is freed).</summary>
        public static void UploadAll(AgeingManager manager, Texture2D albedo, Texture2D height)
        {
            UploadAll(manager, albedo, height, null);
        }

        /// <summary>As <see cref="UploadAll(AgeingManager, Texture2D, Texture2D)"/>, with every mip
        /// level of textures made with <paramref name="mips"/>' level count (null: level 0 only).</summary>
        public static unsafe void UploadAll(AgeingManager manager, Texture2D albedo, Texture2D height, LiveMips mips)
        {
            int size = manager.Size;
            NativeArray<byte> a = albedo.GetPixelData<byte>(0);
            manager.CopyAlbedo((byte*)a.GetUnsafePtr(), a.Length);
            if (height.format == TextureFormat.R16)
            {
                NativeArray<ushort> h = height.GetPixelData<ushort>(0);
                manager.CopyHeight((ushort*)h.GetUnsafePtr(), h.Length);
            }
            else
            {
                ushort[] values = Scratch(ref s_Height0, size * size);
                fixed (ushort* p = values) manager.CopyHeight(p, size * size);
                WriteHeight(values, size, size, size, height);
            }
            if (mips != null) WriteAllLevels(manager, albedo, height, mips);
            bool freeCpu = TilesSupported;
            albedo.Apply(false, freeCpu);
            height.Apply(false, freeCpu);
            UploadedBytes += WholeBytes(size, height.format, mips);
        }

        // Every texel of every level, in bytes.
        static long WholeBytes(int size, TextureFormat heightFormat, LiveMips mips)
        {
            long texels = 0;
            int levels = mips != null ? mips.Levels : 1;
            for (int k = 0; k < levels; k++) texels += (long)System.Math.Max(1, size >> k) * System.Math.Max(1, size >> k);
            return texels * (4 + HeightBytes(heightFormat));
        }

        // Levels 1.. of both (readable) textures from level 0 of the albedo and the manager's
        // height; the tail (one texel per tile and coarser) is kept in mips.
        static unsafe void WriteAllLevels(AgeingManager manager, Texture2D albedo, Texture2D height, LiveMips mips)
        {
            int size = manager.Size;
            ushort[] h = Scratch(ref s_Height0, size * size);
            fixed (ushort* p = h) manager.CopyHeight(p, size * size);
            WriteLevels(albedo, h, height, size, mips.Levels, mips);
        }

        /// <summary>Writes mip levels 1.. of textures that never change after they are made (baked
        /// mode's base albedo and its relief, a layout bake's relief): each level the box filter of
        /// level 0 as the live chains make it (MipFilter: colour in linear light, alpha and height as
        /// stored). <paramref name="albedo"/>: a readable RGBA32 texture whose level 0 is written, or
        /// null; <paramref name="height"/>: a readable height texture (R16, RHalf or RFloat) and
        /// <paramref name="height0"/> its level-0 values (the core's u16 encoding), or both null.
        /// Both square, of one power-of-two size, with their whole mip chain. The caller applies
        /// them with <c>Apply(false, …)</c> (updateMipmaps would overwrite the levels with Unity's
        /// own filter, which averages the raw sRGB bytes).</summary>
        public static void WriteStaticLevels(Texture2D albedo, ushort[] height0, Texture2D height)
        {
            if (albedo == null && height == null) throw new System.ArgumentNullException("albedo", "an albedo or a height texture");
            if ((height == null) != (height0 == null)) throw new System.ArgumentException("a height texture comes with its level-0 values", height == null ? "height" : "height0");
            Texture2D any = albedo != null ? albedo : height;
            int size = any.width, levels = MipFilter.LevelCount(size);
            foreach (Texture2D t in new[] { albedo, height })
            {
                if (t == null) continue;
                if (t.width != size || t.height != size) throw new System.ArgumentException(t.name + " is " + t.width + "×" + t.height + ", not " + size + "²", "height");
                if (levels < 2 || t.mipmapCount != levels)
                    throw new System.ArgumentException(t.name + " has " + t.mipmapCount + " mip levels; a " + size + "² texture with mips has " + levels, t == albedo ? "albedo" : "height");
            }
            if (albedo != null && albedo.format != TextureFormat.RGBA32) throw new System.ArgumentException(albedo.name + " is " + albedo.format + ", not RGBA32", "albedo");
            if (height0 != null && height0.Length != size * size) throw new System.ArgumentException(height0.Length + " values for a " + size + "² height map", "height0");
            WriteLevels(albedo, height0, height, size, levels, null);
        }

        // Levels 1 .. levels - 1 of the albedo (from its level 0; null: none) and the height (from h,
        // its level-0 values; null: none); with mips, the tail level is kept there for the tiles.
        static unsafe void WriteLevels(Texture2D albedo, ushort[] h, Texture2D height, int size, int levels, LiveMips mips)
        {
            ushort[] a = null;
            int w = size;
            for (int k = 1; k < levels; k++)
            {
                int hw = w / 2;
                if (albedo != null)
                {
                    ushort[] na = Scratch(ref s_LevelAlbedo[k & 1], 4 * hw * hw);
                    if (k == 1)
                    {
                        NativeArray<byte> a0 = albedo.GetPixelData<byte>(0);
                        MipFilter.HalfAlbedo((byte*)a0.GetUnsafeReadOnlyPtr(), a0.Length, size, na);
                    }
                    else MipFilter.Half(a, w, w, 4, na);
                    a = na;
                    NativeArray<byte> ak = albedo.GetPixelData<byte>(k);
                    MipFilter.EncodeAlbedo(a, hw, 0, 0, hw, hw, (byte*)ak.GetUnsafePtr(), ak.Length, hw);
                }
                if (height != null)
                {
                    ushort[] nh = Scratch(ref s_LevelHeight[k & 1], hw * hw);
                    MipFilter.Half(h, w, w, 1, nh);
                    h = nh;
                    WriteHeightLevel(h, hw, hw, hw, height, k);
                }
                w = hw;
                if (mips != null && k == mips.TileLevels)
                {
                    System.Array.Copy(a, mips.TailAlbedo, 4 * w * w);
                    System.Array.Copy(h, mips.TailHeight, w * w);
                    mips.TailReady = true;
                }
            }
        }

        /// <summary>Sends the texels of <paramref name="rect"/> from the manager to the textures.</summary>
        public static void UploadRect(AgeingManager manager, PixelRect rect, Texture2D albedo, Texture2D height)
        {
            UploadRect(manager, rect, albedo, height, null);
        }

        /// <summary>As <see cref="UploadRect(AgeingManager, PixelRect, Texture2D, Texture2D)"/>, with
        /// the covering texels of every mip level of textures made with <paramref name="mips"/>' level
        /// count (null: level 0 only).</summary>
        public static void UploadRect(AgeingManager manager, PixelRect rect, Texture2D albedo, Texture2D height, LiveMips mips)
        {
            s_OneRect[0] = rect;
            UploadRects(manager, s_OneRect, 1, albedo, height, mips);
        }

        static readonly PixelRect[] s_OneRect = new PixelRect[1];

        /// <summary>As <see cref="UploadRect(AgeingManager, PixelRect, Texture2D, Texture2D, LiveMips)"/>
        /// for the first <paramref name="count"/> rectangles of <paramref name="rects"/> (disjoint:
        /// a manager's changed rectangles, one per chart, <see cref="AgeingManager.TakeChangedRects"/>),
        /// each rectangle's tiles, and the mip levels coarser than a tile once for all of them.</summary>
        public static unsafe void UploadRects(AgeingManager manager, PixelRect[] rects, int count, Texture2D albedo, Texture2D height, LiveMips mips)
        {
            if (rects == null) throw new System.ArgumentNullException("rects");
            if (count < 0 || count > rects.Length) throw new System.ArgumentOutOfRangeException("count", count, "rects holds " + rects.Length);
            bool any = false;
            for (int i = 0; i < count; i++) any |= !rects[i].IsEmpty;
            if (!any) return;
            if (!TilesSupported)
            {
                NativeArray<byte> a = albedo.GetPixelData<byte>(0);
                for (int i = 0; i < count; i++)
                {
                    PixelRect rect = rects[i];
                    if (rect.IsEmpty) continue;
                    manager.CopyAlbedoRect(rect, (byte*)a.GetUnsafePtr(), a.Length);
                    if (height.format == TextureFormat.R16)
                    {
                        NativeArray<ushort> h = height.GetPixelData<ushort>(0);
                        manager.CopyHeightRect(rect, (ushort*)h.GetUnsafePtr(), h.Length);
                    }
                    else
                    {
                        ushort[] values = PackedHeight(manager, rect);
                        WriteHeightAt(values, rect, manager.Size, height);
                    }
                }
                if (mips != null) WriteAllLevels(manager, albedo, height, mips);
                albedo.Apply(false);
                height.Apply(false);
                UploadedBytes += WholeBytes(manager.Size, height.format, mips);
                return;
            }
            if (mips != null)
            {
                bool tail = false;
                for (int i = 0; i < count; i++)
                    if (!rects[i].IsEmpty) tail |= UploadTilesWithMips(manager, rects[i], albedo, height, mips);
                if (tail) UploadTail(albedo, height, mips);
                return;
            }
            for (int i = 0; i < count; i++)
            {
                PixelRect rect = rects[i];
                if (rect.IsEmpty) continue;
                int x1 = rect.X + rect.Width, y1 = rect.Y + rect.Height;
                for (int ty = rect.Y / TileEdge * TileEdge; ty < y1; ty += TileEdge)
                {
                    for (int tx = rect.X / TileEdge * TileEdge; tx < x1; tx += TileEdge)
                    {
                        int x = System.Math.Max(tx, rect.X), y = System.Math.Max(ty, rect.Y);
                        int w = System.Math.Min(tx + TileEdge, x1) - x, h = System.Math.Min(ty + TileEdge, y1) - y;
                        UploadTile(manager, new PixelRect(x, y, w, h), albedo, height);
                    }
                }
            }
        }

        static readonly byte[] s_TileAlbedo = new byte[TileEdge * TileEdge * 4];
        static readonly ushort[] s_TileHeight = new ushort[TileEdge * TileEdge];

        // The tiles of rect with their mips: each tile read whole, its cell sent at level 0, then
        // the region of each finer level covering the cell. True when the tail levels (coarser
        // than a texel a tile) need sending (UploadTail, once for every rectangle of an upload).
        static unsafe bool UploadTilesWithMips(AgeingManager manager, PixelRect rect, Texture2D albedo, Texture2D height, LiveMips mips)
        {
            int edge = mips.TileEdgeTexels;
            int x1 = rect.X + rect.Width, y1 = rect.Y + rect.Height;
            bool tail = false;
            for (int ty = rect.Y / edge * edge; ty < y1; ty += edge)
            {
                for (int tx = rect.X / edge * edge; tx < x1; tx += edge)
                {
                    var tile = new PixelRect(tx, ty, edge, edge);
                    int x = System.Math.Max(tx, rect.X), y = System.Math.Max(ty, rect.Y);
                    var cell = new PixelRect(x, y, System.Math.Min(tx + edge, x1) - x, System.Math.Min(ty + edge, y1) - y);
                    fixed (byte* ta = s_TileAlbedo)
                    fixed (ushort* th = s_TileHeight)
                    fixed (byte* ca = s_Albedo)
                    fixed (ushort* ch = s_Height)
                    {
                        manager.CopyAlbedoPacked(tile, ta, s_TileAlbedo.Length);
                        manager.CopyHeightPacked(tile, th, s_TileHeight.Length);
                        // Level 0: the cell's texels, packed, as UploadTile sends them.
                        if (cell.Width == edge && cell.Height == edge) UploadPacked(cell, ta, th, albedo, height);
                        else
                        {
                            for (int j = 0; j < cell.Height; j++)
                            {
                                int from = (cell.Y - ty + j) * edge + cell.X - tx;
                                System.Buffer.MemoryCopy(ta + 4 * from, ca + j * cell.Width * 4, 4 * cell.Width, 4 * cell.Width);
                                System.Buffer.MemoryCopy(th + from, ch + j * cell.Width, 2 * cell.Width, 2 * cell.Width);
                            }
                            UploadPacked(cell, ca, ch, albedo, height);
                        }
                        ushort[] a = null, h = null;
                        int w = edge;
                        for (int k = 1; k <= mips.TileLevels; k++)
                        {
                            int hw = w / 2;
                            ushort[] na = Scratch(ref s_LevelAlbedo[k & 1], 4 * hw * hw), nh = Scratch(ref s_LevelHeight[k & 1], hw * hw);
                            if (k == 1)
                            {
                                MipFilter.HalfAlbedo(ta, s_TileAlbedo.Length, edge, na);
                                MipFilter.HalfHeight(th, s_TileHeight.Length, edge, nh);
                            }
                            else
                            {
                                MipFilter.Half(a, w, w, 4, na);
                                MipFilter.Half(h, w, w, 1, nh);
                            }
                            a = na;
                            h = nh;
                            w = hw;
                            // The texels of level k whose blocks meet the cell, in tile-local coordinates.
                            int rx0 = (cell.X - tx) >> k, ry0 = (cell.Y - ty) >> k;
                            int rx1 = ((cell.X + cell.Width - 1 - tx) >> k) + 1, ry1 = ((cell.Y + cell.Height - 1 - ty) >> k) + 1;
                            UploadLevelRegion(a, h, w, rx0, ry0, rx1 - rx0, ry1 - ry0, albedo, height, k, (tx >> k) + rx0, (ty >> k) + ry0);
                        }
                        if (mips.TailReady && mips.Levels - 1 > mips.TileLevels)
                        {
                            int t = (ty / edge) * mips.TilesPerSide + tx / edge;
                            for (int c = 0; c < 4; c++) mips.TailAlbedo[4 * t + c] = a[c];
                            mips.TailHeight[t] = h[0];
                            tail = true;
                        }
                    }
                }
            }
            return tail;
        }

        // The levels coarser than one texel per tile, whole, from the kept tile texels.
        static void UploadTail(Texture2D albedo, Texture2D height, LiveMips mips)
        {
            ushort[] ta2 = mips.TailAlbedo, th2 = mips.TailHeight;
            int tw = mips.TilesPerSide;
            for (int k = mips.TileLevels + 1; k < mips.Levels; k++)
            {
                int hw = tw / 2;
                ushort[] na = Scratch(ref s_LevelAlbedo[k & 1], 4 * hw * hw), nh = Scratch(ref s_LevelHeight[k & 1], hw * hw);
                MipFilter.Half(ta2, tw, tw, 4, na);
                MipFilter.Half(th2, tw, tw, 1, nh);
                ta2 = na;
                th2 = nh;
                tw = hw;
                UploadLevelRegion(ta2, th2, tw, 0, 0, tw, tw, albedo, height, k, 0, 0);
            }
        }

        // The region (x, y, w, h) of filter levels of width levelWidth (albedo 4 values a texel,
        // height 1) into mip `mip` at (dx, dy) of both textures, through staging textures.
        static unsafe void UploadLevelRegion(ushort[] a, ushort[] h, int levelWidth, int x, int y, int w, int hh, Texture2D albedo, Texture2D height, int mip, int dx, int dy)
        {
            // Mip regions are small (a 64-texel tile is 32² at level 1, 1² at level 6): staging
            // textures of the region's power-of-two edge, down to 1 texel.
            int edge = 1;
            while (edge < System.Math.Max(w, hh)) edge *= 2;
            Texture2D sa = Staging(TextureFormat.RGBA32, edge, false);
            NativeArray<byte> dstA = sa.GetPixelData<byte>(0);
            MipFilter.EncodeAlbedo(a, levelWidth, x, y, w, hh, (byte*)dstA.GetUnsafePtr(), dstA.Length, edge);
            sa.Apply(false);
            Graphics.CopyTexture(sa, 0, 0, 0, 0, w, hh, albedo, 0, mip, dx, dy);
            Texture2D sh = Staging(height.format, edge, true);
            if (height.format == TextureFormat.R16)
            {
                NativeArray<ushort> dstH = sh.GetPixelData<ushort>(0);
                ushort* d = (ushort*)dstH.GetUnsafePtr();
                fixed (ushort* src = h)
                    for (int j = 0; j < hh; j++)
                        System.Buffer.MemoryCopy(src + (y + j) * levelWidth + x, d + j * edge, 2 * w, 2 * w);
            }
            else
            {
                ushort[] values = Scratch(ref s_Values, w * hh);
                for (int j = 0; j < hh; j++)
                    for (int i = 0; i < w; i++) values[j * w + i] = h[(y + j) * levelWidth + x + i];
                WriteHeightLevel(values, w, hh, edge, sh, 0);
            }
            sh.Apply(false);
            Graphics.CopyTexture(sh, 0, 0, 0, 0, w, hh, height, 0, mip, dx, dy);
            UploadedBytes += (long)edge * edge * (4 + HeightBytes(height.format));
        }

        // Tightly packed w × h height values into rows of `stride` texels of level `mip` of a height
        // texture of any format (R16 as stored; RHalf and RFloat the same [0, 1] value).
        static unsafe void WriteHeightLevel(ushort[] values, int w, int h, int stride, Texture2D texture, int mip)
        {
            if (texture.format == TextureFormat.R16)
            {
                NativeArray<ushort> dst = texture.GetPixelData<ushort>(mip);
                if (h > 0 && ((long)(h - 1) * stride + w > dst.Length || (long)w * h > values.Length))
                    throw new System.ArgumentOutOfRangeException("h", h, "the region leaves level " + mip + " or its values");
                ushort* d = (ushort*)dst.GetUnsafePtr();
                fixed (ushort* src = values)
                    for (int y = 0; y < h; y++) System.Buffer.MemoryCopy(src + y * w, d + y * stride, 2 * w, 2 * w);
            }
            else if (texture.format == TextureFormat.RHalf)
            {
                NativeArray<ushort> dst = texture.GetPixelData<ushort>(mip);
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++) dst[y * stride + x] = HalfFloat.FromSingle(values[y * w + x] / 65535f);
            }
            else
            {
                NativeArray<float> dst = texture.GetPixelData<float>(mip);
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++) dst[y * stride + x] = values[y * w + x] / 65535f;
            }
        }

        static unsafe void UploadTile(AgeingManager manager, PixelRect cell, Texture2D albedo, Texture2D height)
        {
            fixed (byte* a = s_Albedo)
            fixed (ushort* h = s_Height)
            {
                manager.CopyAlbedoPacked(cell, a, s_Albedo.Length);
                manager.CopyHeightPacked(cell, h, s_Height.Length);
                UploadPacked(cell, a, h, albedo, height);
            }
        }

        /// <summary>Sends one cell of at most <see cref="TileEdge"/>² texels, given tightly packed
        /// (RGBA8 albedo, u16 height in the core's encoding, row 0 first) from any source (a live
        /// manager, or a shelf's worker tiles), to its place in the textures through staging
        /// textures and Graphics.CopyTexture. Needs <see cref="TilesSupported"/>.</summary>
        public static unsafe void UploadPacked(PixelRect cell, byte* albedoTexels, ushort* heightTexels, Texture2D albedo, Texture2D height)
        {
            if (cell.IsEmpty) return;
            if (cell.Width > TileEdge || cell.Height > TileEdge)
                throw new System.ArgumentOutOfRangeException("cell", cell, "a cell is at most " + TileEdge + " texels on a side");
            if (!cell.Inside(albedo.width) || albedo.width != albedo.height || height.width != albedo.width)
                throw new System.ArgumentOutOfRangeException("cell", cell, "the cell leaves the " + albedo.width + "² textures");
            int edge = StagingEdge(System.Math.Max(cell.Width, cell.Height));
            var tight = new PixelRect(0, 0, cell.Width, cell.Height);

            Texture2D sa = Staging(TextureFormat.RGBA32, edge, false);
            NativeArray<byte> dstA = sa.GetPixelData<byte>(0);
            PixelRect.CopyInto(tight, albedoTexels, 4, edge, (byte*)dstA.GetUnsafePtr(), dstA.Length);
            sa.Apply(false);
            Graphics.CopyTexture(sa, 0, 0, 0, 0, cell.Width, cell.Height, albedo, 0, 0, cell.X, cell.Y);

            Texture2D sh = Staging(height.format, edge, true);
            if (height.format == TextureFormat.R16)
            {
                NativeArray<ushort> dstH = sh.GetPixelData<ushort>(0);
                PixelRect.CopyInto(tight, (byte*)heightTexels, 2, edge, (byte*)dstH.GetUnsafePtr(), dstH.Length * 2);
            }
            else
            {
                ushort[] values = Scratch(ref s_Values, cell.Area);
                for (int i = 0; i < cell.Area; i++) values[i] = heightTexels[i];
                WriteHeight(values, cell.Width, cell.Height, edge, sh);
            }
            sh.Apply(false);
            Graphics.CopyTexture(sh, 0, 0, 0, 0, cell.Width, cell.Height, height, 0, 0, cell.X, cell.Y);
            UploadedBytes += (long)edge * edge * (4 + HeightBytes(height.format));
            UploadedTiles++;
        }

        /// <summary>The fall-back of <see cref="UploadPacked"/> where textures cannot be copied:
        /// writes the tightly packed texels of <paramref name="rect"/> into the readable textures and
        /// applies them whole (counted whole).</summary>
        public static void UploadPackedWhole(PixelRect rect, byte[] albedoTexels, ushort[] heightTexels, Texture2D albedo, Texture2D height)
        {
            if (rect.IsEmpty) return;
            int size = albedo.width;
            if (!rect.Inside(size) || height.width != size)
                throw new System.ArgumentOutOfRangeException("rect", rect, "the rectangle leaves the " + size + "² textures");
            NativeArray<byte> a = albedo.GetPixelData<byte>(0);
            for (int y = 0; y < rect.Height; y++)
                for (int x = 0; x < rect.Width * 4; x++)
                    a[((rect.Y + y) * size + rect.X) * 4 + x] = albedoTexels[y * rect.Width * 4 + x];
            if (height.format == TextureFormat.R16)
            {
                NativeArray<ushort> h = height.GetPixelData<ushort>(0);
                for (int y = 0; y < rect.Height; y++)
                    for (int x = 0; x < rect.Width; x++)
                        h[(rect.Y + y) * size + rect.X + x] = heightTexels[y * rect.Width + x];
            }
            else
            {
                WriteHeightAt(heightTexels, rect, size, height);
            }
            albedo.Apply(false);
            height.Apply(false);
            UploadedBytes += (long)size * size * (4 + HeightBytes(height.format));
        }

        static ushort[] PackedHeight(AgeingManager manager, PixelRect rect)
        {
            ushort[] values = Scratch(ref s_Values, rect.Area);
            unsafe
            {
                fixed (ushort* p = values) manager.CopyHeightPacked(rect, p, values.Length);
            }
            return values;
        }

        // Tightly packed w × h height values into rows of `stride` texels of a RHalf or RFloat texture.
        static void WriteHeight(ushort[] values, int w, int h, int stride, Texture2D texture)
        {
            if (texture.format == TextureFormat.RHalf)
            {
                NativeArray<ushort> dst = texture.GetPixelData<ushort>(0);
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++) dst[y * stride + x] = HalfFloat.FromSingle(values[y * w + x] / 65535f);
            }
            else
            {
                NativeArray<float> dst = texture.GetPixelData<float>(0);
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++) dst[y * stride + x] = values[y * w + x] / 65535f;
            }
        }

        static void WriteHeightAt(ushort[] values, PixelRect rect, int size, Texture2D texture)
        {
            if (texture.format == TextureFormat.RHalf)
            {
                NativeArray<ushort> dst = texture.GetPixelData<ushort>(0);
                for (int y = 0; y < rect.Height; y++)
                    for (int x = 0; x < rect.Width; x++) dst[(rect.Y + y) * size + rect.X + x] = HalfFloat.FromSingle(values[y * rect.Width + x] / 65535f);
            }
            else
            {
                NativeArray<float> dst = texture.GetPixelData<float>(0);
                for (int y = 0; y < rect.Height; y++)
                    for (int x = 0; x < rect.Width; x++) dst[(rect.Y + y) * size + rect.X + x] = values[y * rect.Width + x] / 65535f;
            }
        }

        /// <summary>Writes a whole height map (Size² values in the library's encoding) into
        /// <paramref name="texture"/>'s CPU copy, whatever its height format (R16, RHalf or
        /// RFloat: the same [0, 1] value); the caller applies it.</summary>
        public static void WriteHeightTexture(ushort[] values, Texture2D texture)
        {
            if (values == null) throw new System.ArgumentNullException("values");
            if (texture == null) throw new System.ArgumentNullException("texture");
            if (values.Length != texture.width * texture.height)
                throw new System.ArgumentException(values.Length + " values for a " + texture.width + "×" + texture.height + " texture", "values");
            if (texture.format == TextureFormat.R16)
            {
                NativeArray<ushort> dst = texture.GetPixelData<ushort>(0);
                for (int i = 0; i < values.Length; i++) dst[i] = values[i];
            }
            else WriteHeight(values, texture.width, texture.height, texture.width, texture);
        }

        /// <summary>Bytes a height texel takes in <paramref name="format"/>.</summary>
        public static int HeightBytes(TextureFormat format)
        {
            return format == TextureFormat.RFloat ? 4 : 2;
        }

        /// <summary>The staging edge for a cell whose longer side is <paramref name="side"/> texels.</summary>
        public static int StagingEdge(int side)
        {
            int edge = 8;
            while (edge < side) edge *= 2;
            return edge;
        }

        static Texture2D Staging(TextureFormat format, int edge, bool linear)
        {
            long key = ((long)format << 32) | ((long)edge << 1) | (linear ? 1L : 0L);
            Texture2D[] ring;
            if (!s_Staging.TryGetValue(key, out ring))
            {
                ring = new Texture2D[Ring];
                s_Staging[key] = ring;
                s_Next[key] = 0;
            }
            int i = s_Next[key];
            s_Next[key] = (i + 1) % Ring;
            if (ring[i] == null)
                ring[i] = new Texture2D(edge, edge, format, false, linear) { name = "Ripe staging " + edge, hideFlags = HideFlags.HideAndDontSave };
            return ring[i];
        }

        /// <summary>Frees the staging textures and zeroes the counters (a new play session).</summary>
        public static void Reset()
        {
            foreach (Texture2D[] ring in s_Staging.Values)
                foreach (Texture2D t in ring)
                    if (t != null) Object.Destroy(t);
            s_Staging.Clear();
            s_Next.Clear();
            s_LevelAlbedo[0] = s_LevelAlbedo[1] = s_LevelHeight[0] = s_LevelHeight[1] = null;
            s_Height0 = s_Values = null;
            UploadedBytes = 0;
            UploadedTiles = 0;
        }
    }

    /// <summary>The mip state of one item's live textures (see <see cref="TileUpload"/>): the level
    /// count and the kept texels of the level with one texel per tile, from which the coarser
    /// levels are remade when a tile changes.</summary>
    public sealed class LiveMips
    {
        /// <summary>Mip levels of the textures (MipFilter.LevelCount of the size).</summary>
        public readonly int Levels;
        /// <summary>Edge of a tile in texels: TileUpload.TileEdge, or the texture's size if smaller.</summary>
        public readonly int TileEdgeTexels;
        /// <summary>The level at which a tile is one texel (log2 of the tile edge).</summary>
        public readonly int TileLevels;
        /// <summary>Tiles along a side.</summary>
        public readonly int TilesPerSide;
        // The level with one texel per tile (filter values: 4 a texel, 1 a texel), allocated once
        // here; TailReady once the first whole upload wrote them.
        internal readonly ushort[] TailAlbedo, TailHeight;
        internal bool TailReady;

        /// <summary>The mip state of <paramref name="size"/>² textures; a size that is not a power
        /// of two gets no mips (throws: check MipFilter.LevelCount first).</summary>
        public LiveMips(int size)
        {
            Levels = MipFilter.LevelCount(size);
            if (Levels < 2) throw new System.ArgumentOutOfRangeException("size", size, "live mips need a power-of-two size above 1");
            TileEdgeTexels = System.Math.Min(TileUpload.TileEdge, size);
            TilesPerSide = size / TileEdgeTexels;
            int l = 0;
            while ((1 << l) < TileEdgeTexels) l++;
            TileLevels = l;
            TailAlbedo = new ushort[4 * TilesPerSide * TilesPerSide];
            TailHeight = new ushort[TilesPerSide * TilesPerSide];
        }
    }
}
