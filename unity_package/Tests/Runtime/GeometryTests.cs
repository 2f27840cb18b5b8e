// The handedness conversion on a closed mesh made here (an octahedron): after conversion every
// triangle's normal by Unity's rule (cross(b - a, c - a) for front faces) points outwards and agrees
// with the converted vertex normals; tangents keep their bitangent. And the surface locator's
// closest point and UV.

using NUnit.Framework;

namespace Ripe.Tests
{
    [TestFixture]
    public class GeometryTests
    {
        // An octahedron, counter-clockwise seen from outside in a right-handed frame (glTF's rule).
        static float[] OctaPositions()
        {
            return new float[] { 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1 };
        }

        static uint[] OctaIndices()
        {
            return new uint[]
            {
                0, 2, 4, 4, 2, 1, 1, 2, 5, 5, 2, 0,
                4, 3, 0, 1, 3, 4, 5, 3, 1, 0, 3, 5,
            };
        }

        static Float3 P(float[] p, uint i) { return new Float3(p[3 * i], p[3 * i + 1], p[3 * i + 2]); }

        // In a right-handed frame, CCW triangles give outward cross(b - a, c - a). In Unity's
        // left-handed frame, front faces are clockwise seen from outside, and Unity's own
        // RecalculateNormals uses the same formula: so after a correct conversion the formula is
        // still outward. Returns the number of triangles whose formula normal points inwards.
        public static int InwardTriangles(float[] positions, uint[] indices)
        {
            int inward = 0;
            for (int t = 0; t < indices.Length; t += 3)
            {
                Float3 a = P(positions, indices[t]), b = P(positions, indices[t + 1]), c = P(positions, indices[t + 2]);
                Float3 n = Float3.Cross(b - a, c - a);
                Float3 centre = (a + b + c) * (1f / 3);
                if (Float3.Dot(n, centre) <= 0) inward++;
            }
            return inward;
        }

        /// <summary>q · v · q⁻¹ for a unit quaternion (x, y, z, w).</summary>
        static Float3 Rotate(float[] q, Float3 v)
        {
            float x = q[0], y = q[1], z = q[2], w = q[3];
            // t = 2 (q.xyz × v); v' = v + w t + q.xyz × t
            float tx = 2 * (y * v.Z - z * v.Y), ty = 2 * (z * v.X - x * v.Z), tz = 2 * (x * v.Y - y * v.X);
            return new Float3(v.X + w * tx + (y * tz - z * ty), v.Y + w * ty + (z * tx - x * tz), v.Z + w * tz + (x * ty - y * tx));
        }

        [Test]
        public void RestPosesLayBananasDownAndStandApplesInUnitySpace()
        {
            foreach (string id in new[] { "banana", "granny_smith" })
                using (Preset p = Preset.Builtin(id))
                using (var m = ProduceMesh.Generate(p, 4, 0.2f, 0))
                {
                    RestPose placed = m.ComputeRestPose();
                    RestPose dropped = m.ComputeRestPose(true);
                    if (id == "banana") Assert.Less(System.Math.Abs(placed.Down.Y), 0.3f, "a banana lies on its side");
                    else Assert.Less(placed.Down.Y, -0.99f, "an apple stands");
                    Assert.LessOrEqual(dropped.ComHeightM, placed.ComHeightM + 1e-6f);
                    foreach (RestPose r in new[] { placed, dropped })
                    {
                        // The rotation, mirrored to Unity's space, still turns Down to -Y.
                        Float3 d = Rotate(r.Rotation, r.Down);
                        Assert.AreEqual(0f, d.X, 1e-4f, id);
                        Assert.AreEqual(-1f, d.Y, 1e-4f, id);
                        Assert.AreEqual(0f, d.Z, 1e-4f, id);
                        Assert.That(r.ComHeightM, Is.InRange(0.005f, 0.06f), id);
                    }
                }
        }

        [Test]
        public void TheTestMeshIsOutwardBeforeConversion()
        {
            Assert.AreEqual(0, InwardTriangles(OctaPositions(), OctaIndices()));
        }

        [Test]
        public void ConversionKeepsTrianglesOutward()
        {
            float[] p = OctaPositions();
            uint[] ix = OctaIndices();
            float[] normals = (float[])p.Clone(); // unit vertex normals of the octahedron point along the axes
            CoordinateConversion.ToUnity(p, normals, null, ix);
            Assert.AreEqual(0, InwardTriangles(p, ix));
            for (int i = 0; i < 6; i++)
                Assert.AreEqual(p[3 * i + 2], normals[3 * i + 2], "normals mirror with positions");
            // Mirroring alone (without the winding flip) turns every triangle inwards.
            float[] q = OctaPositions();
            CoordinateConversion.FlipZ3(q);
            Assert.AreEqual(8, InwardTriangles(q, OctaIndices()));
        }

        [Test]
        public void SixteenBitWindingMatchesThirtyTwo()
        {
            uint[] a = OctaIndices();
            var b = new ushort[a.Length];
            for (int i = 0; i < a.Length; i++) b[i] = (ushort)a[i];
            CoordinateConversion.FlipWinding(a);
            CoordinateConversion.FlipWinding(b);
            for (int i = 0; i < a.Length; i++) Assert.AreEqual(a[i], (uint)b[i]);
            Assert.AreEqual(new uint[] { 0, 4, 2 }, new[] { a[0], a[1], a[2] });
        }

        [Test]
        public void TangentsKeepTheirBitangent()
        {
            // n = +y, t = +x, w = +1 → b = cross(n, t) * w = -z (right-handed). After the mirror,
            // b must be +z (the mirrored bitangent) with the converted n, t and w.
            float[] n = { 0, 1, 0 };
            float[] t = { 1, 0, 0, 1 };
            var before = Float3.Cross(new Float3(n[0], n[1], n[2]), new Float3(t[0], t[1], t[2])) * t[3];
            CoordinateConversion.FlipZ3(n);
            CoordinateConversion.FlipTangents(t);
            var after = Float3.Cross(new Float3(n[0], n[1], n[2]), new Float3(t[0], t[1], t[2])) * t[3];
            Assert.AreEqual(-before.Z, after.Z);
            Assert.AreEqual(before.X, after.X);
            Assert.AreEqual(before.Y, after.Y);
        }

        [Test]
        public void BoundsMirror()
        {
            var min = new Float3(-1, -2, -3);
            var max = new Float3(1, 2, 5);
            CoordinateConversion.BoundsToUnity(ref min, ref max);
            Assert.AreEqual(new Float3(-1, -2, -5), min);
            Assert.AreEqual(new Float3(1, 2, 3), max);
        }

        [Test]
        public void LocatorFindsTheClosestPointAndItsUv()
        {
            // One quad in the xz plane, u along x, v along z.
            float[] p = { 0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1 };
            float[] uv = { 0, 0, 1, 0, 1, 1, 0, 1 };
            uint[] ix = { 0, 2, 1, 0, 3, 2 };
            float u, v;
            float d2 = SurfaceLocator.ClosestUv(p, uv, ix, new Float3(0.25f, 0.5f, 0.75f), out u, out v);
            Assert.AreEqual(0.25f, d2, 1e-6f);
            Assert.AreEqual(0.25f, u, 1e-6f);
            Assert.AreEqual(0.75f, v, 1e-6f);
            // Beyond a corner: the corner itself.
            d2 = SurfaceLocator.ClosestUv(p, uv, ix, new Float3(2, 0, 2), out u, out v);
            Assert.AreEqual(2f, d2, 1e-6f);
            Assert.AreEqual(1f, u, 1e-6f);
            Assert.AreEqual(1f, v, 1e-6f);
            Assert.Throws<System.ArgumentException>(() => SurfaceLocator.ClosestUv(p, uv, new uint[] { 0, 1, 9 }, new Float3(), out u, out v));
        }

        [Test]
        public void HalfFloatRoundsToNearestEven()
        {
            Assert.AreEqual(0x3C00, HalfFloat.FromSingle(1f));
            Assert.AreEqual(0x3800, HalfFloat.FromSingle(0.5f));
            Assert.AreEqual(0xC000, HalfFloat.FromSingle(-2f));
            Assert.AreEqual(0x2E66, HalfFloat.FromSingle(0.1f));
            Assert.AreEqual(HalfFloat.MaxBits, HalfFloat.FromSingle(65504f));
            Assert.AreEqual(HalfFloat.MaxBits, HalfFloat.FromSingle(1e9f), "saturates");
            Assert.AreEqual(HalfFloat.MaxBits, HalfFloat.FromSingle(float.PositiveInfinity));
            Assert.AreEqual(0x3C00, HalfFloat.FromSingle(1.00048828125f), "a tie goes to the even neighbour");
            Assert.AreEqual(0x3C02, HalfFloat.FromSingle(1.00146484375f), "a tie goes to the even neighbour");
            Assert.AreEqual(0x0001, HalfFloat.FromSingle(5.9604645e-08f), "smallest subnormal");
            Assert.AreEqual(0x0000, HalfFloat.FromSingle(1e-8f));
            for (int i = 0; i < 0x7C00; i++)
                Assert.AreEqual(i, HalfFloat.FromSingle(HalfFloat.ToSingle((ushort)i)), "every finite half round-trips");
        }
    }
}
