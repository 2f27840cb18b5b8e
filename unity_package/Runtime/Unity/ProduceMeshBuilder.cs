// Mesh building straight from the native output into Mesh.MeshData (Unity's writable mesh data
// API, as com.unity.splines and glTFast use it): count, allocate, fill, apply once.
//
// Layout: four vertex streams, each a tightly packed array the native count-then-fill copies write
// into directly (stream 0 positions float3, 1 normals float3, 2 tangents float4, 3 uv0 float2);
// 16-bit indices when every vertex fits, else 32-bit; one sub-mesh whose bounds come from the
// native bounds. The conversion to Unity's left-handed space happens in place, in those buffers,
// through CoordinateConversion (the one place that does it). No managed allocation per mesh.

using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using UnityEngine;
using UnityEngine.Rendering;

namespace Ripe
{
    /// <summary>Fills Unity meshes from generated produce meshes.</summary>
    public static class ProduceMeshBuilder
    {
        /// <summary>Stream of each attribute.</summary>
        public const int PositionStream = 0, NormalStream = 1, TangentStream = 2, UvStream = 3;

        static readonly VertexAttributeDescriptor[] Layout =
        {
            new VertexAttributeDescriptor(VertexAttribute.Position, VertexAttributeFormat.Float32, 3, PositionStream),
            new VertexAttributeDescriptor(VertexAttribute.Normal, VertexAttributeFormat.Float32, 3, NormalStream),
            new VertexAttributeDescriptor(VertexAttribute.Tangent, VertexAttributeFormat.Float32, 4, TangentStream),
            new VertexAttributeDescriptor(VertexAttribute.TexCoord0, VertexAttributeFormat.Float32, 2, UvStream),
        };

        /// <summary>Writes <paramref name="source"/> into <paramref name="target"/> (a new Mesh when
        /// null) in Unity's space, and returns it.</summary>
        public static unsafe Mesh Build(ProduceMesh source, Mesh target = null)
        {
            if (source == null) throw new System.ArgumentNullException("source");
            int vertexCount = source.VertexCount;
            int indexCount = source.IndexCount;
            bool small = source.FitsUInt16;
            if (target == null) target = new Mesh();

            Mesh.MeshDataArray array = Mesh.AllocateWritableMeshData(1);
            bool applied = false;
            try
            {
                Mesh.MeshData data = array[0];
                data.SetVertexBufferParams(vertexCount, Layout);
                data.SetIndexBufferParams(indexCount, small ? IndexFormat.UInt16 : IndexFormat.UInt32);

                NativeArray<float> positions = data.GetVertexData<float>(PositionStream);
                NativeArray<float> normals = data.GetVertexData<float>(NormalStream);
                NativeArray<float> tangents = data.GetVertexData<float>(TangentStream);
                NativeArray<float> uvs = data.GetVertexData<float>(UvStream);
                float* p = (float*)positions.GetUnsafePtr();
                float* n = (float*)normals.GetUnsafePtr();
                float* t = (float*)tangents.GetUnsafePtr();
                source.CopyPositions(p, positions.Length);
                source.CopyNormals(n, normals.Length);
                source.CopyTangents(t, tangents.Length);
                source.CopyUvs((float*)uvs.GetUnsafePtr(), uvs.Length);
                CoordinateConversion.FlipZ3(p, vertexCount);
                CoordinateConversion.FlipZ3(n, vertexCount);
                CoordinateConversion.FlipTangents(t, vertexCount);

                if (small)
                {
                    NativeArray<ushort> indices = data.GetIndexData<ushort>();
                    ushort* ix = (ushort*)indices.GetUnsafePtr();
                    source.CopyIndices(ix, indices.Length);
                    CoordinateConversion.FlipWinding(ix, indexCount);
                }
                else
                {
                    NativeArray<uint> indices = data.GetIndexData<uint>();
                    uint* ix = (uint*)indices.GetUnsafePtr();
                    source.CopyIndices(ix, indices.Length);
                    CoordinateConversion.FlipWinding(ix, indexCount);
                }

                Bounds bounds = UnityBounds(source);
                data.subMeshCount = 1;
                data.SetSubMesh(0, new SubMeshDescriptor(0, indexCount, MeshTopology.Triangles)
                {
                    bounds = bounds,
                    vertexCount = vertexCount,
                }, MeshUpdateFlags.DontRecalculateBounds);
                Mesh.ApplyAndDisposeWritableMeshData(array, target, MeshUpdateFlags.DontRecalculateBounds);
                applied = true;
                target.bounds = bounds;
                return target;
            }
            finally
            {
                if (!applied) array.Dispose();
            }
        }

        /// <summary>The mesh's bounds in Unity's space.</summary>
        public static Bounds UnityBounds(ProduceMesh source)
        {
            Float3 min, max;
            source.GetBounds(out min, out max);
            CoordinateConversion.BoundsToUnity(ref min, ref max);
            var b = new Bounds();
            b.SetMinMax(UnityConvert.ToVector3(min), UnityConvert.ToVector3(max));
            return b;
        }
    }

    /// <summary>Conversions between the .NET layer's plain types and UnityEngine's.</summary>
    public static class UnityConvert
    {
        /// <summary>Float3 to Vector3.</summary>
        public static Vector3 ToVector3(Float3 v) { return new Vector3(v.X, v.Y, v.Z); }

        /// <summary>Vector3 to Float3.</summary>
        public static Float3 ToFloat3(Vector3 v) { return new Float3(v.x, v.y, v.z); }

        /// <summary>Unity bounds to the planner's item bounds.</summary>
        public static ItemBounds ToItemBounds(Bounds b) { return new ItemBounds(ToFloat3(b.min), ToFloat3(b.max)); }

        /// <summary>As <see cref="ToItemBounds(Bounds)"/>, for an item that lies along +x when
        /// <paramref name="liesAlongX"/> (<see cref="ProduceItem.LiesAlongBoard"/>).</summary>
        public static ItemBounds ToItemBounds(Bounds b, bool liesAlongX)
        {
            ItemBounds r = ToItemBounds(b);
            r.LiesAlongX = liesAlongX;
            return r;
        }
    }
}
