// The volume a closed triangle mesh encloses (divergence theorem: the sum of the signed volumes
// of the tetrahedra each triangle makes with the origin), for an item's mass from its species'
// density. Works in any handedness: the magnitude is returned.

namespace Ripe
{
    /// <summary>Enclosed volume of a closed mesh.</summary>
    public static class MeshVolume
    {
        /// <summary>Cubic metres enclosed by the triangles <paramref name="indices"/> over
        /// <paramref name="positions"/> (x, y, z per vertex, metres).</summary>
        public static double Of(float[] positions, uint[] indices)
        {
            if (positions == null) throw new System.ArgumentNullException("positions");
            if (indices == null) throw new System.ArgumentNullException("indices");
            if (indices.Length % 3 != 0) throw new System.ArgumentException("a triangle list has a multiple of 3 indices (got " + indices.Length + ")", "indices");
            double six = 0;
            for (int t = 0; t < indices.Length; t += 3)
            {
                long a = 3L * indices[t], b = 3L * indices[t + 1], c = 3L * indices[t + 2];
                if (a + 2 >= positions.Length || b + 2 >= positions.Length || c + 2 >= positions.Length)
                    throw new System.ArgumentOutOfRangeException("indices", "index at " + t + " is past the " + positions.Length / 3 + " vertices");
                double ax = positions[a], ay = positions[a + 1], az = positions[a + 2];
                double bx = positions[b], by = positions[b + 1], bz = positions[b + 2];
                double cx = positions[c], cy = positions[c + 1], cz = positions[c + 2];
                six += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
            }
            return System.Math.Abs(six) / 6.0;
        }

        /// <summary>The same from raw buffers (Unity's MeshData): <paramref name="positions"/> holds
        /// 3 floats a vertex for <paramref name="vertexCount"/> vertices; <paramref name="indices"/>
        /// holds <paramref name="count"/> 32-bit (<paramref name="wide"/>) or 16-bit indices.</summary>
        public static unsafe double Of(float* positions, int vertexCount, void* indices, bool wide, int count)
        {
            if (positions == null || indices == null) throw new System.ArgumentNullException(positions == null ? "positions" : "indices");
            if (count % 3 != 0) throw new System.ArgumentException("a triangle list has a multiple of 3 indices (got " + count + ")", "count");
            double six = 0;
            for (int t = 0; t < count; t += 3)
            {
                long a, b, c;
                if (wide) { uint* ix = (uint*)indices; a = ix[t]; b = ix[t + 1]; c = ix[t + 2]; }
                else { ushort* ix = (ushort*)indices; a = ix[t]; b = ix[t + 1]; c = ix[t + 2]; }
                if (a >= vertexCount || b >= vertexCount || c >= vertexCount)
                    throw new System.ArgumentOutOfRangeException("indices", "index at " + t + " is past the " + vertexCount + " vertices");
                float* pa = positions + 3 * a, pb = positions + 3 * b, pc = positions + 3 * c;
                six += (double)pa[0] * ((double)pb[1] * pc[2] - (double)pb[2] * pc[1])
                     - (double)pa[1] * ((double)pb[0] * pc[2] - (double)pb[2] * pc[0])
                     + (double)pa[2] * ((double)pb[0] * pc[1] - (double)pb[1] * pc[0]);
            }
            return System.Math.Abs(six) / 6.0;
        }

        /// <summary>Whole-fruit densities in kg/m³ by built-in species (typical values: apples
        /// float, about 800; carrots and potatoes sink, about 1050); others get 950.</summary>
        public static float DensityOf(string presetId)
        {
            string id = (presetId ?? "").ToLowerInvariant();
            if (id.Contains("apple") || id.Contains("granny") || id.Contains("gala") || id.Contains("fuji")) return 800f;
            if (id.Contains("carrot") || id.Contains("potato")) return 1050f;
            if (id.Contains("tomato") || id.Contains("pepper")) return 1000f;
            if (id.Contains("banana")) return 950f;
            if (id.Contains("orange") || id.Contains("lemon") || id.Contains("citrus")) return 900f;
            return 950f;
        }
    }
}
