// Conversion from the core's space (glTF: right-handed, +Y up, counter-clockwise front faces) to
// Unity's (left-handed, +Y up, clockwise front faces), done here and nowhere else.
//
// Method (as Unity's glTF importers, e.g. glTFast, do): mirror through the XY plane, z → -z, for
// positions, normals and tangents. A mirror reverses orientation, so each triangle's winding is
// reversed (indices 1 and 2 swapped) to keep front faces outward, and the tangent's handedness
// sign w is negated so that cross(n, t) * w is still the mirrored bitangent. UVs are unchanged:
// texel row 0 is v = 0 in the native textures and in Unity's pixel data alike.

namespace Ripe
{
    /// <summary>Right-handed (core, glTF) to left-handed (Unity) conversion of mesh data, in place.</summary>
    public static unsafe class CoordinateConversion
    {
        /// <summary>Mirrors z of <paramref name="count"/> float3 items (positions or normals) in place.</summary>
        public static void FlipZ3(float* xyz, int count)
        {
            for (int i = 0; i < count; i++) xyz[3 * i + 2] = -xyz[3 * i + 2];
        }

        /// <summary>Mirrors z and negates w of <paramref name="count"/> float4 tangents in place.</summary>
        public static void FlipTangents(float* xyzw, int count)
        {
            for (int i = 0; i < count; i++)
            {
                xyzw[4 * i + 2] = -xyzw[4 * i + 2];
                xyzw[4 * i + 3] = -xyzw[4 * i + 3];
            }
        }

        /// <summary>Reverses the winding of a 32-bit triangle list in place (swaps corners 1 and 2).</summary>
        public static void FlipWinding(uint* indices, int indexCount)
        {
            for (int i = 0; i + 2 < indexCount; i += 3)
            {
                uint t = indices[i + 1];
                indices[i + 1] = indices[i + 2];
                indices[i + 2] = t;
            }
        }

        /// <summary>Reverses the winding of a 16-bit triangle list in place (swaps corners 1 and 2).</summary>
        public static void FlipWinding(ushort* indices, int indexCount)
        {
            for (int i = 0; i + 2 < indexCount; i += 3)
            {
                ushort t = indices[i + 1];
                indices[i + 1] = indices[i + 2];
                indices[i + 2] = t;
            }
        }

        /// <summary>Array form of FlipZ3 (positions or normals as x, y, z triples).</summary>
        public static void FlipZ3(float[] xyz)
        {
            if (xyz == null) throw new System.ArgumentNullException("xyz");
            fixed (float* p = xyz) FlipZ3(p, xyz.Length / 3);
        }

        /// <summary>Array form of FlipTangents (x, y, z, w quadruples).</summary>
        public static void FlipTangents(float[] xyzw)
        {
            if (xyzw == null) throw new System.ArgumentNullException("xyzw");
            fixed (float* p = xyzw) FlipTangents(p, xyzw.Length / 4);
        }

        /// <summary>Array form of FlipWinding for 32-bit indices.</summary>
        public static void FlipWinding(uint[] indices)
        {
            if (indices == null) throw new System.ArgumentNullException("indices");
            fixed (uint* p = indices) FlipWinding(p, indices.Length);
        }

        /// <summary>Array form of FlipWinding for 16-bit indices.</summary>
        public static void FlipWinding(ushort[] indices)
        {
            if (indices == null) throw new System.ArgumentNullException("indices");
            fixed (ushort* p = indices) FlipWinding(p, indices.Length);
        }

        /// <summary>Converts a whole mesh given as arrays (any may be null) to Unity's space, in place.</summary>
        public static void ToUnity(float[] positions, float[] normals, float[] tangents, uint[] indices)
        {
            if (positions != null) FlipZ3(positions);
            if (normals != null) FlipZ3(normals);
            if (tangents != null) FlipTangents(tangents);
            if (indices != null) FlipWinding(indices);
        }

        /// <summary>A rotation quaternion (x, y, z, w) mirrored to Unity's space: with M the z mirror,
        /// M·R·M is the rotation about the mirrored axis by the opposite angle, whose quaternion is
        /// (−x, −y, z, w).</summary>
        public static void QuaternionToUnity(ref float x, ref float y, ref float z, ref float w)
        {
            x = -x;
            y = -y;
        }

        /// <summary>A bounding box's corners mirrored to Unity's space (min.z and max.z swap and negate).</summary>
        public static void BoundsToUnity(ref Float3 min, ref Float3 max)
        {
            float zmin = -max.Z;
            float zmax = -min.Z;
            min.Z = zmin;
            max.Z = zmax;
        }
    }
}
