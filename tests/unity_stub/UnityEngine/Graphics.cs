// Stand-in of UnityEngine graphics types: meshes (Mesh.MeshData), renderers, materials, shaders,
// textures, LODs, Graphics.CopyTexture. Memory the engine owns in Unity (vertex and index
// buffers, a readable texture's pixels) is unmanaged memory here, freed when the object is
// destroyed. Each texture also keeps its uploaded ("GPU") copy, written only by Apply and
// Graphics.CopyTexture, so tests see what a shader would sample (StandIn.GpuPixels).
using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;
using Unity.Collections;
using UnityEngine.Rendering;

namespace UnityEngine
{
    // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public enum MeshTopology)
    public enum MeshTopology { Triangles = 0, Quads = 2, Lines = 3, LineStrip = 4, Points = 5 }

    // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public enum FilterMode)
    public enum FilterMode { Point = 0, Bilinear = 1, Trilinear = 2 }

    // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public enum TextureWrapMode)
    public enum TextureWrapMode { Repeat = 0, Clamp = 1, Mirror = 2, MirrorOnce = 3 }

    // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public enum TextureFormat) — the values used
    public enum TextureFormat { RGBA32 = 4, R16 = 9, DXT1 = 10, DXT5 = 12, RHalf = 15, RGBAHalf = 17, RFloat = 18, RGBAFloat = 20, BC7 = 25, ETC2_RGBA8 = 47, ASTC_6x6 = 50, RGBA64 = 74 }

    internal static class Native
    {
        public static IntPtr Alloc(long bytes)
        {
            IntPtr p = Marshal.AllocHGlobal(new IntPtr(Math.Max(1L, bytes)));
            unsafe { new Span(p, bytes).Clear(); }
            return p;
        }

        public static void Free(ref IntPtr p)
        {
            if (p != IntPtr.Zero) Marshal.FreeHGlobal(p);
            p = IntPtr.Zero;
        }

        unsafe struct Span
        {
            readonly byte* m_P; readonly long m_N;
            public Span(IntPtr p, long n) { m_P = (byte*)p; m_N = n; }
            public void Clear() { for (long i = 0; i < m_N; i++) m_P[i] = 0; }
        }

        public static bool IsBlockFormat(TextureFormat f)
        {
            return f == TextureFormat.DXT5 || f == TextureFormat.BC7 || f == TextureFormat.ETC2_RGBA8 || f == TextureFormat.ASTC_6x6;
        }

        // Texels a block side: 4 for DXT5, BC7, ETC2; 6 for ASTC 6 × 6 (16 bytes a block each).
        public static int BlockSide(TextureFormat f) { return f == TextureFormat.ASTC_6x6 ? 6 : 4; }

        public static int TexelBytes(TextureFormat f)
        {
            switch (f)
            {
                case TextureFormat.RGBA32: return 4;
                case TextureFormat.R16: return 2;
                case TextureFormat.RHalf: return 2;
                case TextureFormat.RGBAHalf: return 8;
                case TextureFormat.RFloat: return 4;
                case TextureFormat.RGBAFloat: return 16;
                case TextureFormat.RGBA64: return 8;
                case TextureFormat.DXT5: case TextureFormat.BC7: case TextureFormat.ETC2_RGBA8: return 1; // 16 bytes a 4×4 block
            }
            throw new ArgumentException("format " + f + " is not modelled");
        }

        public static int AttributeBytes(VertexAttributeFormat f)
        {
            switch (f)
            {
                case VertexAttributeFormat.Float32: case VertexAttributeFormat.UInt32: case VertexAttributeFormat.SInt32: return 4;
                case VertexAttributeFormat.Float16: case VertexAttributeFormat.UNorm16: case VertexAttributeFormat.SNorm16: case VertexAttributeFormat.UInt16: case VertexAttributeFormat.SInt16: return 2;
                default: return 1;
            }
        }
    }

    // The buffers behind a Mesh or a MeshData.
    internal sealed class MeshBuffers
    {
        public int VertexCount;
        public IntPtr[] Streams = new IntPtr[0];
        public int[] Strides = new int[0];
        public IntPtr Indices;
        public int IndexCount;
        public IndexFormat IndexFormat;
        public List<SubMeshDescriptor> SubMeshes = new List<SubMeshDescriptor>();

        public void Free()
        {
            for (int i = 0; i < Streams.Length; i++) Native.Free(ref Streams[i]);
            Native.Free(ref Indices);
        }
    }

    // ref: Runtime/Export/Graphics/Mesh.bindings.cs (public sealed partial class Mesh : Object)
    public sealed partial class Mesh : Object
    {
        internal MeshBuffers m_Buffers = new MeshBuffers();
        Bounds m_Bounds;

        // ref: Runtime/Export/Graphics/Mesh.bindings.cs (public Mesh())
        public Mesh() { StandIn.MeshesCreated++; }
        // ref: Runtime/Export/Graphics/Mesh.bindings.cs (extern public Bounds bounds { get; set; })
        public Bounds bounds { get { StandIn.Alive(this); return m_Bounds; } set { StandIn.Alive(this); m_Bounds = value; } }
        // ref: Runtime/Export/Graphics/Mesh.bindings.cs (extern public int vertexCount { get; })
        public int vertexCount { get { StandIn.Alive(this); return m_Buffers.VertexCount; } }
        // ref: Runtime/Export/Graphics/Mesh.bindings.cs (extern public int subMeshCount { get; set; })
        public int subMeshCount { get { StandIn.Alive(this); return m_Buffers.SubMeshes.Count; } }
        // ref: Runtime/Export/Graphics/Mesh.bindings.cs (extern public IndexFormat indexFormat { get; set; })
        public IndexFormat indexFormat { get { StandIn.Alive(this); return m_Buffers.IndexFormat; } }

        // ref: Runtime/Export/Graphics/Mesh.cs (public static MeshDataArray AcquireReadOnlyMeshData(Mesh mesh))
        public static MeshDataArray AcquireReadOnlyMeshData(Mesh mesh)
        {
            StandIn.Alive(mesh);
            return new MeshDataArray(new[] { mesh.m_Buffers }, true);
        }
        // ref: Runtime/Export/Graphics/Mesh.cs (public static MeshDataArray AllocateWritableMeshData(int meshCount))
        public static MeshDataArray AllocateWritableMeshData(int meshCount)
        {
            var b = new MeshBuffers[meshCount];
            for (int i = 0; i < meshCount; i++) b[i] = new MeshBuffers();
            return new MeshDataArray(b, false);
        }
        // ref: Runtime/Export/Graphics/Mesh.cs (public static void ApplyAndDisposeWritableMeshData(MeshDataArray data, Mesh mesh, MeshUpdateFlags flags = MeshUpdateFlags.Default))
        public static void ApplyAndDisposeWritableMeshData(MeshDataArray data, Mesh mesh, MeshUpdateFlags flags = MeshUpdateFlags.Default)
        {
            StandIn.Alive(mesh);
            if (data.Length != 1) throw new ArgumentException("ApplyAndDisposeWritableMeshData: the data holds " + data.Length + " meshes, one mesh is given");
            mesh.m_Buffers.Free();
            mesh.m_Buffers = data.m_Buffers[0];
            data.m_Buffers[0] = null;
            if ((flags & MeshUpdateFlags.DontRecalculateBounds) == 0)
                throw new NotImplementedException("stand-in: bounds recalculation is not modelled (the package passes DontRecalculateBounds)");
        }

        internal override void OnDestroyedByStandIn() { m_Buffers.Free(); }

        // ref: Runtime/Export/Graphics/MeshData.cs (public unsafe partial struct MeshDataArray : IDisposable)
        public unsafe partial struct MeshDataArray : IDisposable
        {
            internal MeshBuffers[] m_Buffers;
            readonly bool m_ReadOnly;
            internal MeshDataArray(MeshBuffers[] buffers, bool readOnly) { m_Buffers = buffers; m_ReadOnly = readOnly; }
            // ref: Runtime/Export/Graphics/MeshData.cs (public int Length => m_Length;)
            public int Length { get { return m_Buffers.Length; } }
            // ref: Runtime/Export/Graphics/MeshData.cs (public MeshData this[int index])
            public MeshData this[int index] { get { return new MeshData(m_Buffers[index], m_ReadOnly); } }
            // ref: Runtime/Export/Graphics/MeshData.cs (public void Dispose())
            public void Dispose()
            {
                if (m_ReadOnly || m_Buffers == null) return;
                foreach (MeshBuffers b in m_Buffers) if (b != null) b.Free();
            }
        }

        // ref: Runtime/Export/Graphics/MeshData.cs (public partial struct MeshData)
        public partial struct MeshData
        {
            readonly MeshBuffers m_B;
            readonly bool m_ReadOnly;
            internal MeshData(MeshBuffers b, bool readOnly) { m_B = b; m_ReadOnly = readOnly; }
            // ref: Runtime/Export/Graphics/MeshData.cs (public int vertexCount)
            public int vertexCount { get { return m_B.VertexCount; } }
            // ref: Runtime/Export/Graphics/MeshData.cs (public NativeArray<T> GetVertexData<T>([DefaultValue("0")] int stream = 0) where T : struct)
            public NativeArray<T> GetVertexData<T>(int stream = 0) where T : struct
            {
                long bytes = (long)m_B.Strides[stream] * m_B.VertexCount;
                return new NativeArray<T>(m_B.Streams[stream], (int)(bytes / Marshal.SizeOf(typeof(T))), m_ReadOnly);
            }
            // ref: Runtime/Export/Graphics/MeshData.cs (public void SetVertexBufferParams(int vertexCount, params VertexAttributeDescriptor[] attributes))
            public void SetVertexBufferParams(int vertexCount, params VertexAttributeDescriptor[] attributes)
            {
                if (m_ReadOnly) throw new InvalidOperationException("read-only MeshData");
                int streams = 0;
                foreach (VertexAttributeDescriptor a in attributes) streams = Math.Max(streams, a.stream + 1);
                var strides = new int[streams];
                foreach (VertexAttributeDescriptor a in attributes) strides[a.stream] += Native.AttributeBytes(a.format) * a.dimension;
                m_B.Free();
                m_B.VertexCount = vertexCount;
                m_B.Strides = strides;
                m_B.Streams = new IntPtr[streams];
                for (int s = 0; s < streams; s++) m_B.Streams[s] = Native.Alloc((long)strides[s] * vertexCount);
            }
            // ref: Runtime/Export/Graphics/MeshData.cs (public void SetIndexBufferParams(int indexCount, IndexFormat format))
            public void SetIndexBufferParams(int indexCount, IndexFormat format)
            {
                Native.Free(ref m_B.Indices);
                m_B.IndexCount = indexCount;
                m_B.IndexFormat = format;
                m_B.Indices = Native.Alloc((long)indexCount * (format == IndexFormat.UInt16 ? 2 : 4));
            }
            // ref: Runtime/Export/Graphics/MeshData.cs (public IndexFormat indexFormat { get; })
            public IndexFormat indexFormat { get { return m_B.IndexFormat; } }
            // ref: Runtime/Export/Graphics/MeshData.cs (public NativeArray<T> GetIndexData<T>() where T : struct)
            public NativeArray<T> GetIndexData<T>() where T : struct
            {
                int size = Marshal.SizeOf(typeof(T));
                int want = m_B.IndexFormat == IndexFormat.UInt16 ? 2 : 4;
                if (size != want) throw new ArgumentException("Index buffer element size (" + want + ") does not match the requested type size (" + size + ")");
                return new NativeArray<T>(m_B.Indices, m_B.IndexCount, m_ReadOnly);
            }
            // ref: Runtime/Export/Graphics/MeshData.cs (public int subMeshCount { get; set; })
            public int subMeshCount
            {
                get { return m_B.SubMeshes.Count; }
                set { while (m_B.SubMeshes.Count < value) m_B.SubMeshes.Add(new SubMeshDescriptor()); while (m_B.SubMeshes.Count > value) m_B.SubMeshes.RemoveAt(m_B.SubMeshes.Count - 1); }
            }
            // ref: Runtime/Export/Graphics/MeshData.cs (public void SetSubMesh(int index, SubMeshDescriptor desc, MeshUpdateFlags flags = MeshUpdateFlags.Default))
            public void SetSubMesh(int index, SubMeshDescriptor desc, MeshUpdateFlags flags = MeshUpdateFlags.Default)
            {
                if (desc.indexStart < 0 || desc.indexStart + desc.indexCount > m_B.IndexCount) throw new ArgumentException("SubMesh indices out of range");
                m_B.SubMeshes[index] = desc;
            }
            // ref: Runtime/Export/Graphics/MeshData.cs (public SubMeshDescriptor GetSubMesh(int index))
            public SubMeshDescriptor GetSubMesh(int index) { return m_B.SubMeshes[index]; }
        }
    }

    // ref: Runtime/Export/Graphics/GraphicsComponents.bindings.cs (public sealed partial class MeshFilter : Component)
    public sealed partial class MeshFilter : Component
    {
        // ref: Runtime/Export/Graphics/GraphicsComponents.bindings.cs (extern public Mesh sharedMesh { get; set; })
        public Mesh sharedMesh { get; set; }
    }

    // ref: Runtime/Export/Graphics/GraphicsRenderers.bindings.cs (public partial class Renderer : Component)
    public partial class Renderer : Component
    {
        MaterialPropertyBlock m_Block;
        // ref: Runtime/Export/Graphics/GraphicsRenderers.bindings.cs (public Material sharedMaterial { get; set; })
        public Material sharedMaterial { get; set; }
        // ref: Runtime/Export/Graphics/GraphicsRenderers.bindings.cs (public void SetPropertyBlock(MaterialPropertyBlock properties))
        public void SetPropertyBlock(MaterialPropertyBlock properties) { m_Block = properties == null ? null : properties.Copy(); }
        // ref: Runtime/Export/Graphics/GraphicsRenderers.bindings.cs (public void GetPropertyBlock(MaterialPropertyBlock properties))
        public void GetPropertyBlock(MaterialPropertyBlock properties)
        {
            properties.Clear();
            if (m_Block != null) foreach (var kv in m_Block.m_Values) properties.m_Values[kv.Key] = kv.Value;
        }
        // ref: Runtime/Export/Graphics/GraphicsRenderers.bindings.cs (public bool HasPropertyBlock())
        public bool HasPropertyBlock() { return m_Block != null; }
    }

    // ref: Runtime/Export/Graphics/GraphicsRenderers.bindings.cs (public partial class MeshRenderer : Renderer)
    public partial class MeshRenderer : Renderer
    {
    }

    // ref: Runtime/Export/Shaders/Material.bindings.cs (public partial class Material : Object)
    public partial class Material : Object
    {
        // ref: Runtime/Export/Shaders/Material.bindings.cs (public Material(Shader shader))
        public Material(Shader shader) { this.shader = shader; }
        // ref: Runtime/Export/Shaders/Material.bindings.cs (public Material(Material source))
        public Material(Material source) { StandIn.Alive(source); shader = source.shader; name = source.name; }
        // ref: Runtime/Export/Shaders/Material.bindings.cs (extern public Shader shader { get; set; })
        public Shader shader { get; set; }
        // ref: Runtime/Export/Shaders/Material.bindings.cs (public Texture mainTexture { get; set; })
        public Texture mainTexture { get; set; }
        // The material's property values (shaders: MaterialBinding sets the item's ageing inputs here).
        internal readonly Dictionary<int, object> m_Values = new Dictionary<int, object>();
        // ref: Runtime/Export/Shaders/Material.cs (public void SetFloat(int nameID, float value))
        public void SetFloat(int nameID, float value) { StandIn.Alive(this); m_Values[nameID] = value; }
        // ref: Runtime/Export/Shaders/Material.cs (public void SetVector(int nameID, Vector4 value))
        public void SetVector(int nameID, Vector4 value) { StandIn.Alive(this); m_Values[nameID] = value; }
        // ref: Runtime/Export/Shaders/Material.cs (public void SetTexture(int nameID, Texture value))
        public void SetTexture(int nameID, Texture value) { StandIn.Alive(this); m_Values[nameID] = value; }
        // ref: Runtime/Export/Shaders/Material.cs (public float GetFloat(int nameID))
        public float GetFloat(int nameID) { object v; return m_Values.TryGetValue(nameID, out v) && v is float ? (float)v : 0f; }
        // ref: Runtime/Export/Shaders/Material.cs (public Vector4 GetVector(int nameID))
        public Vector4 GetVector(int nameID) { object v; return m_Values.TryGetValue(nameID, out v) && v is Vector4 ? (Vector4)v : new Vector4(0f, 0f, 0f, 0f); }
        // ref: Runtime/Export/Shaders/Material.cs (public Texture GetTexture(int nameID))
        public Texture GetTexture(int nameID) { object v; return m_Values.TryGetValue(nameID, out v) ? v as Texture : null; }
    }

    // ref: Runtime/Export/Shaders/Shader.bindings.cs (public sealed partial class Shader : Object)
    public sealed partial class Shader : Object
    {
        // Unity makes shaders from assets only; the stand-in's come from StandIn.NewShader.
        internal Shader() { }
        static readonly Dictionary<string, int> s_Ids = new Dictionary<string, int>();
        internal static readonly Dictionary<int, float> s_GlobalFloats = new Dictionary<int, float>();
        // ref: Runtime/Export/Shaders/Shader.bindings.cs (public static Shader Find(string name))
        public static Shader Find(string name)
        {
            Shader s;
            return StandIn.Shaders.TryGetValue(name, out s) ? s : null;
        }
        // ref: Runtime/Export/Shaders/Shader.bindings.cs (extern public static int PropertyToID(string name))
        public static int PropertyToID(string name)
        {
            lock (s_Ids)
            {
                int id;
                if (!s_Ids.TryGetValue(name, out id)) { id = s_Ids.Count + 1; s_Ids[name] = id; }
                return id;
            }
        }
        // ref: Runtime/Export/Shaders/Shader.cs (public static void SetGlobalFloat(int nameID, float value))
        public static void SetGlobalFloat(int nameID, float value) { s_GlobalFloats[nameID] = value; }
        // ref: Runtime/Export/Shaders/Shader.cs (public static float       GetGlobalFloat(int nameID))
        public static float GetGlobalFloat(int nameID) { float v; return s_GlobalFloats.TryGetValue(nameID, out v) ? v : 0f; }
    }

    // ref: Runtime/Export/Shaders/MaterialPropertyBlock.cs (public sealed partial class MaterialPropertyBlock)
    public sealed partial class MaterialPropertyBlock
    {
        internal readonly Dictionary<int, object> m_Values = new Dictionary<int, object>();
        // ref: Runtime/Export/Shaders/MaterialPropertyBlock.cs (public MaterialPropertyBlock())
        public MaterialPropertyBlock() { }
        internal MaterialPropertyBlock Copy()
        {
            var b = new MaterialPropertyBlock();
            foreach (var kv in m_Values) b.m_Values[kv.Key] = kv.Value;
            return b;
        }
        // ref: Runtime/Export/Shaders/MaterialPropertyBlock.bindings.cs (public void Clear() { Clear(true); })
        public void Clear() { m_Values.Clear(); }
        // ref: Runtime/Export/Shaders/MaterialPropertyBlock.cs (public void SetFloat(int nameID, float value))
        public void SetFloat(int nameID, float value) { m_Values[nameID] = value; }
        // ref: Runtime/Export/Shaders/MaterialPropertyBlock.cs (public void SetVector(int nameID, Vector4 value))
        public void SetVector(int nameID, Vector4 value) { m_Values[nameID] = value; }
        // ref: Runtime/Export/Shaders/MaterialPropertyBlock.cs (public void SetTexture(int nameID, Texture value))
        public void SetTexture(int nameID, Texture value) { m_Values[nameID] = value; }
        // ref: Runtime/Export/Shaders/MaterialPropertyBlock.cs (public float GetFloat(int nameID))
        public float GetFloat(int nameID) { object v; return m_Values.TryGetValue(nameID, out v) && v is float ? (float)v : 0f; }
        // ref: Runtime/Export/Shaders/MaterialPropertyBlock.cs (public Texture GetTexture(int nameID))
        public Texture GetTexture(int nameID) { object v; return m_Values.TryGetValue(nameID, out v) ? v as Texture : null; }
    }

    // ref: Runtime/Export/Graphics/Texture.bindings.cs (public partial class Texture : Object)
    public partial class Texture : Object
    {
        // ref: Runtime/Export/Graphics/Texture.bindings.cs (extern public TextureWrapMode wrapMode { get; set; })
        public TextureWrapMode wrapMode { get; set; }
        // ref: Runtime/Export/Graphics/Texture.bindings.cs (extern public FilterMode filterMode { get; set; })
        public FilterMode filterMode { get; set; }
        // ref: Runtime/Export/Graphics/Texture.bindings.cs (virtual public int width { get; set; })
        public virtual int width { get { throw Stub.Fail(); } set { throw Stub.Fail(); } }
        // ref: Runtime/Export/Graphics/Texture.bindings.cs (virtual public int height { get; set; })
        public virtual int height { get { throw Stub.Fail(); } set { throw Stub.Fail(); } }
        // ref: Runtime/Export/Graphics/Texture.bindings.cs (extern virtual public bool isReadable { get; })
        public virtual bool isReadable { get { return false; } }
    }

    // ref: Runtime/Export/Graphics/Texture.bindings.cs (public sealed partial class Texture2D : Texture)
    // Mip levels are stored as Unity lays them out for GetPixelData: level 0 first, each level
    // max(1, w >> k) × max(1, h >> k), one block of CPU memory and one "GPU" copy for all.
    public sealed partial class Texture2D : Texture
    {
        readonly int m_Width, m_Height, m_MipCount;
        TextureFormat m_Format;
        IntPtr m_Cpu;
        bool m_Readable = true;
        internal byte[] m_Gpu;

        // ref: Runtime/Export/Graphics/Texture.cs (public Texture2D(int width, int height, TextureFormat textureFormat, bool mipChain, bool linear))
        public Texture2D(int width, int height, TextureFormat textureFormat, bool mipChain, bool linear)
        {
            if (width <= 0 || height <= 0) throw new UnityException("Failed to create texture because of invalid parameters.");
            m_Width = width;
            m_Height = height;
            m_Format = textureFormat;
            int levels = 1;
            if (mipChain)
                while ((Math.Max(width, height) >> (levels - 1)) > 1) levels++;
            m_MipCount = levels;
            m_Cpu = Native.Alloc(Bytes);
        }

        internal int LevelWidth(int mip) { return Math.Max(1, m_Width >> mip); }
        internal int LevelHeight(int mip) { return Math.Max(1, m_Height >> mip); }
        // Block formats (DXT5, BC7, ETC2: 16 bytes a 4 × 4 block; ASTC 6 × 6: 16 bytes a 6 × 6
        // block) round each side of a level up to whole blocks, as GPUs store them: the small
        // levels take a block each.
        internal long LevelBytes(int mip)
        {
            int b = Native.BlockSide(m_Format);
            if (Native.IsBlockFormat(m_Format)) return 16L * ((LevelWidth(mip) + b - 1) / b) * ((LevelHeight(mip) + b - 1) / b);
            return (long)LevelWidth(mip) * LevelHeight(mip) * Native.TexelBytes(m_Format);
        }
        internal long LevelOffset(int mip)
        {
            long o = 0;
            for (int k = 0; k < mip; k++) o += LevelBytes(k);
            return o;
        }
        internal long Bytes { get { return LevelOffset(m_MipCount); } }

        // ref: Runtime/Export/Graphics/Texture.bindings.cs (extern public int mipmapCount { [NativeName("GetMipmapCount")] get; })
        public int mipmapCount { get { return m_MipCount; } }
        // ref: Runtime/Export/Graphics/Texture.bindings.cs (override public int width { get; set; })
        public override int width { get { return m_Width; } set { throw new NotImplementedException(); } }
        // ref: Runtime/Export/Graphics/Texture.bindings.cs (override public int height { get; set; })
        public override int height { get { return m_Height; } set { throw new NotImplementedException(); } }
        // ref: Runtime/Export/Graphics/Texture.bindings.cs (extern public TextureFormat format { get; })
        public TextureFormat format { get { return m_Format; } }
        // ref: Runtime/Export/Graphics/Texture.bindings.cs (extern override public bool isReadable { get; })
        public override bool isReadable { get { return m_Readable; } }

        // ref: Runtime/Export/Graphics/Texture.cs (public unsafe NativeArray<T> GetPixelData<T>(int mipLevel) where T : struct)
        public NativeArray<T> GetPixelData<T>(int mipLevel) where T : struct
        {
            StandIn.Alive(this);
            if (!m_Readable) throw new UnityException("Texture '" + name + "' is not readable, the texture memory can not be accessed from scripts. You can make the texture readable in the Texture Import Settings.");
            if (mipLevel < 0 || mipLevel >= m_MipCount) throw new ArgumentException("Texture2D.GetPixelData: mip level " + mipLevel + " does not exist");
            return new NativeArray<T>(new IntPtr(m_Cpu.ToInt64() + LevelOffset(mipLevel)), (int)(LevelBytes(mipLevel) / Marshal.SizeOf(typeof(T))), false);
        }

        // ref: Runtime/Export/Graphics/Texture.cs (public void Apply([uei.DefaultValue("true")] bool updateMipmaps, [uei.DefaultValue("false")] bool makeNoLongerReadable))
        // updateMipmaps on a texture with mips regenerates them from level 0, which the stand-in
        // does not model: it throws, so code that relies on its own mips is what runs here.
        public void Apply(bool updateMipmaps, bool makeNoLongerReadable)
        {
            StandIn.Alive(this);
            if (!m_Readable) throw new UnityException("Texture '" + name + "' is not readable, the texture memory can not be accessed from scripts.");
            if (updateMipmaps && m_MipCount > 1) throw new NotImplementedException("stand-in: Apply(updateMipmaps: true) on a texture with mips");
            if (StandIn.KeepGpuCopies)
            {
                if (m_Gpu == null) m_Gpu = new byte[Bytes];
                Marshal.Copy(m_Cpu, m_Gpu, 0, m_Gpu.Length);
            }
            StandIn.AppliedBytes += Bytes;
            if (makeNoLongerReadable)
            {
                m_Readable = false;
                Native.Free(ref m_Cpu);
            }
        }
        // ref: Runtime/Export/Graphics/Texture.cs ([uei.ExcludeFromDocs] public void Apply(bool updateMipmaps))
        public void Apply(bool updateMipmaps) { Apply(updateMipmaps, false); }

        // ref: Runtime/Export/Graphics/Texture.cs (public void LoadRawTextureData(IntPtr data, int size)):
        // not readable → the non-readable UnityException; NULL or size 0 → Debug.LogError and
        // nothing loaded; less than the whole chain → UnityException "LoadRawTextureData: not
        // enough data provided (will result in overread)." (LoadRawTextureDataImpl returns false).
        // The stand-in copies the chain's bytes into the texture's CPU copy.
        public void LoadRawTextureData(IntPtr data, int size)
        {
            StandIn.Alive(this);
            if (!m_Readable) throw new UnityException("Texture '" + name + "' is not readable, the texture memory can not be accessed from scripts. You can make the texture readable in the Texture Import Settings.");
            if (data == IntPtr.Zero || size == 0) { Debug.LogError("No texture data provided to LoadRawTextureData", this); return; }
            if (size < Bytes) throw new UnityException("LoadRawTextureData: not enough data provided (will result in overread).");
            var copy = new byte[Bytes];
            Marshal.Copy(data, copy, 0, copy.Length);
            Marshal.Copy(copy, 0, m_Cpu, copy.Length);
        }

        // ref: Runtime/Export/Graphics/Texture.bindings.cs (extern public void Compress(bool highQuality))
        // Desktop: RGBA32 becomes DXT5 (BC3), every mip level kept and compressed (what the
        // package assumes of Unity: needs an editor to confirm, Documentation~/verification.md);
        // the stand-in keeps no compressed texels (the bytes are zero). Stricter than the docs
        // say: a level-0 side that is not a multiple of 4 throws (the package never asks).
        public void Compress(bool highQuality)
        {
            StandIn.Alive(this);
            if (!m_Readable) throw new UnityException("Texture '" + name + "' is not readable");
            if (m_Format != TextureFormat.RGBA32) throw new NotImplementedException("stand-in: only RGBA32 compresses");
            if (m_Width % 4 != 0 || m_Height % 4 != 0) throw new NotImplementedException("stand-in: a " + m_Width + "×" + m_Height + " texture is not whole 4 × 4 blocks");
            m_Format = TextureFormat.DXT5;
            Native.Free(ref m_Cpu);
            m_Cpu = Native.Alloc(Bytes);
        }

        internal override void OnDestroyedByStandIn() { Native.Free(ref m_Cpu); m_Gpu = null; }
    }

    // ref: Runtime/Export/Graphics/Graphics.bindings.cs (public partial class Graphics)
    public partial class Graphics
    {
        // ref: Runtime/Export/Graphics/Graphics.cs (public static void CopyTexture(Texture src, int srcElement, int srcMip, int srcX, int srcY, int srcWidth, int srcHeight, Texture dst, int dstElement, int dstMip, int dstX, int dstY))
        // Regions are checked against the named mip level of each texture, as Unity does.
        public static void CopyTexture(Texture src, int srcElement, int srcMip, int srcX, int srcY, int srcWidth, int srcHeight, Texture dst, int dstElement, int dstMip, int dstX, int dstY)
        {
            if ((SystemInfo.copyTextureSupport & CopyTextureSupport.Basic) == 0) throw new UnityException("Graphics.CopyTexture is not supported on this device");
            var s = (Texture2D)src;
            var d = (Texture2D)dst;
            StandIn.Alive(s);
            StandIn.Alive(d);
            if (srcElement != 0 || dstElement != 0) throw new ArgumentException("stand-in: only element 0");
            if (srcMip < 0 || srcMip >= s.mipmapCount || dstMip < 0 || dstMip >= d.mipmapCount)
                throw new ArgumentException("Graphics.CopyTexture called with invalid mip level (src " + srcMip + " of " + s.mipmapCount + ", dst " + dstMip + " of " + d.mipmapCount + ")");
            if (s.format != d.format) throw new ArgumentException("Graphics.CopyTexture called with incompatible formats (src=" + s.format + ", dst=" + d.format + ")");
            int sw = s.LevelWidth(srcMip), sh = s.LevelHeight(srcMip), dw = d.LevelWidth(dstMip), dh = d.LevelHeight(dstMip);
            if (srcX < 0 || srcY < 0 || srcWidth < 0 || srcHeight < 0 || srcX + srcWidth > sw || srcY + srcHeight > sh)
                throw new ArgumentException("Graphics.CopyTexture called with region not fitting in source element");
            if (dstX < 0 || dstY < 0 || dstX + srcWidth > dw || dstY + srcHeight > dh)
                throw new ArgumentException("Graphics.CopyTexture called with region not fitting in destination element");
            int t = Native.TexelBytes(s.format);
            StandIn.CopiedBytes += (long)srcWidth * srcHeight * t;
            if (!StandIn.KeepGpuCopies) return;
            if (s.m_Gpu == null) throw new InvalidOperationException("stand-in: CopyTexture from a texture never uploaded");
            if (d.m_Gpu == null) d.m_Gpu = new byte[d.Bytes];
            long so = s.LevelOffset(srcMip), dof = d.LevelOffset(dstMip);
            for (int y = 0; y < srcHeight; y++)
                Buffer.BlockCopy(s.m_Gpu, (int)(so + ((srcY + y) * sw + srcX) * t), d.m_Gpu, (int)(dof + ((dstY + y) * dw + dstX) * t), srcWidth * t);
        }
    }

    // ref: Runtime/Export/Graphics/LOD.bindings.cs (public struct LOD)
    public partial struct LOD
    {
        // ref: Runtime/Export/Graphics/LOD.bindings.cs (public LOD(float screenRelativeTransitionHeight, Renderer[] renderers))
        public LOD(float screenRelativeTransitionHeight, Renderer[] renderers)
        {
            this.screenRelativeTransitionHeight = screenRelativeTransitionHeight;
            this.renderers = renderers;
        }
        // ref: Runtime/Export/Graphics/LOD.bindings.cs (public float screenRelativeTransitionHeight;)
        public float screenRelativeTransitionHeight;
        // ref: Runtime/Export/Graphics/LOD.bindings.cs (public Renderer[] renderers;)
        public Renderer[] renderers;
    }

    // ref: Runtime/Export/Graphics/LOD.bindings.cs (public class LODGroup : Component)
    public partial class LODGroup : Component
    {
        LOD[] m_Lods = new LOD[0];
        // ref: Runtime/Export/Graphics/LOD.bindings.cs (extern public void RecalculateBounds())
        public void RecalculateBounds() { }
        // ref: Runtime/Export/Graphics/LOD.bindings.cs (extern public void SetLODs([Unmarshalled] LOD[] lods))
        public void SetLODs(LOD[] lods) { m_Lods = (LOD[])lods.Clone(); }
        // ref: Runtime/Export/Graphics/LOD.bindings.cs (extern public LOD[] GetLODs())
        public LOD[] GetLODs() { return (LOD[])m_Lods.Clone(); }
        // ref: Runtime/Export/Graphics/LOD.bindings.cs (extern public int lodCount { get; })
        public int lodCount { get { return m_Lods.Length; } }
    }
}

namespace UnityEngine.Rendering
{
    // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public enum IndexFormat)
    public enum IndexFormat { UInt16 = 0, UInt32 = 1 }

    // ref: Runtime/Export/Graphics/GraphicsEnums.cs ([Flags] public enum MeshUpdateFlags)
    [Flags]
    public enum MeshUpdateFlags { Default = 0, DontValidateIndices = 1 << 0, DontResetBoneBounds = 1 << 1, DontNotifyMeshUsers = 1 << 2, DontRecalculateBounds = 1 << 3 }

    // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public enum CopyTextureSupport)
    [Flags]
    public enum CopyTextureSupport { None = 0, Basic = (1 << 0), Copy3D = (1 << 1), DifferentTypes = (1 << 2), TextureToRT = (1 << 3), RTToTexture = (1 << 4) }

    // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public enum VertexAttributeFormat)
    public enum VertexAttributeFormat { Float32 = 0, Float16 = 1, UNorm8 = 2, SNorm8 = 3, UNorm16 = 4, SNorm16 = 5, UInt8 = 6, SInt8 = 7, UInt16 = 8, SInt16 = 9, UInt32 = 10, SInt32 = 11 }

    // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public enum VertexAttribute)
    public enum VertexAttribute { Position = 0, Normal, Tangent, Color, TexCoord0, TexCoord1, TexCoord2, TexCoord3, TexCoord4, TexCoord5, TexCoord6, TexCoord7, BlendWeight, BlendIndices }

    // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public struct SubMeshDescriptor)
    public partial struct SubMeshDescriptor
    {
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public SubMeshDescriptor(int indexStart, int indexCount, MeshTopology topology = MeshTopology.Triangles))
        public SubMeshDescriptor(int indexStart, int indexCount, MeshTopology topology = MeshTopology.Triangles) : this()
        {
            this.indexStart = indexStart;
            this.indexCount = indexCount;
            this.topology = topology;
        }
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public Bounds bounds { get; set; })
        public Bounds bounds { get; set; }
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public int vertexCount { get; set; })
        public int vertexCount { get; set; }
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public int indexStart { get; set; })
        public int indexStart { get; set; }
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public int indexCount { get; set; })
        public int indexCount { get; set; }
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public MeshTopology topology { get; set; })
        public MeshTopology topology { get; set; }
    }

    // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public struct VertexAttributeDescriptor : IEquatable<VertexAttributeDescriptor>)
    public partial struct VertexAttributeDescriptor
    {
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public VertexAttributeDescriptor(VertexAttribute attribute = VertexAttribute.Position, VertexAttributeFormat format = VertexAttributeFormat.Float32, int dimension = 3, int stream = 0))
        public VertexAttributeDescriptor(VertexAttribute attribute = VertexAttribute.Position, VertexAttributeFormat format = VertexAttributeFormat.Float32, int dimension = 3, int stream = 0) : this()
        {
            this.attribute = attribute;
            this.format = format;
            this.dimension = dimension;
            this.stream = stream;
        }
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public VertexAttribute attribute { get; set; })
        public VertexAttribute attribute { get; set; }
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public VertexAttributeFormat format { get; set; })
        public VertexAttributeFormat format { get; set; }
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public int dimension { get; set; })
        public int dimension { get; set; }
        // ref: Runtime/Export/Graphics/GraphicsEnums.cs (public int stream { get; set; })
        public int stream { get; set; }
    }

    // ref: Runtime/Export/RenderPipeline/RenderPipelineAsset.cs (public abstract class RenderPipelineAsset : ScriptableObject)
    public abstract partial class RenderPipelineAsset : ScriptableObject
    {
    }

    // ref: Runtime/Export/Graphics/GraphicsSettings.bindings.cs (public sealed partial class GraphicsSettings : Object)
    public sealed partial class GraphicsSettings : Object
    {
        // ref: Runtime/Export/Graphics/GraphicsSettings.bindings.cs (public static RenderPipelineAsset currentRenderPipeline)
        public static RenderPipelineAsset currentRenderPipeline { get { return null; } }
    }
}
