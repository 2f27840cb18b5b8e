// Stand-in of UnityEngine's math value types: the members the package uses, with Unity's
// arithmetic (Runtime/Export/Math/*.cs, Runtime/Export/Geometry/Bounds.cs).
using System;

namespace UnityEngine
{
    // ref: Runtime/Export/Math/Vector2.cs (public partial struct Vector2)
    public partial struct Vector2
    {
        // ref: Runtime/Export/Math/Vector2.cs (public float x; public float y;)
        public float x;
        public float y;
        // ref: Runtime/Export/Math/Vector2.cs (public Vector2(float x, float y))
        public Vector2(float x, float y) { this.x = x; this.y = y; }
    }

    // ref: Runtime/Export/Math/Vector3.cs (public partial struct Vector3)
    public partial struct Vector3
    {
        // ref: Runtime/Export/Math/Vector3.cs (public float x; public float y; public float z;)
        public float x;
        public float y;
        public float z;
        // ref: Runtime/Export/Math/Vector3.cs (public Vector3(float x, float y, float z))
        public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        // ref: Runtime/Export/Math/Vector3.cs (public static Vector3 zero)
        public static Vector3 zero { get { return new Vector3(0f, 0f, 0f); } }
        // ref: Runtime/Export/Math/Vector3.cs (public static Vector3 one)
        public static Vector3 one { get { return new Vector3(1f, 1f, 1f); } }
        // ref: Runtime/Export/Math/Vector3.cs (public static Vector3 forward)
        public static Vector3 forward { get { return new Vector3(0f, 0f, 1f); } }
        // ref: Runtime/Export/Math/Vector3.cs (public float magnitude)
        public float magnitude { get { return (float)Math.Sqrt(x * x + y * y + z * z); } }
        // ref: Runtime/Export/Math/Vector3.cs (public static Vector3 operator+(Vector3 a, Vector3 b))
        public static Vector3 operator +(Vector3 a, Vector3 b) { return new Vector3(a.x + b.x, a.y + b.y, a.z + b.z); }
        // ref: Runtime/Export/Math/Vector3.cs (public static Vector3 operator-(Vector3 a, Vector3 b))
        public static Vector3 operator -(Vector3 a, Vector3 b) { return new Vector3(a.x - b.x, a.y - b.y, a.z - b.z); }
        // ref: Runtime/Export/Math/Vector3.cs (public static Vector3 operator*(Vector3 a, float d))
        public static Vector3 operator *(Vector3 a, float d) { return new Vector3(a.x * d, a.y * d, a.z * d); }
        // ref: Runtime/Export/Math/Vector3.cs (public static Vector3 operator/(Vector3 a, float d))
        public static Vector3 operator /(Vector3 a, float d) { return new Vector3(a.x / d, a.y / d, a.z / d); }
        // ref: Runtime/Export/Math/Vector3.cs (public static float Distance(Vector3 a, Vector3 b))
        public static float Distance(Vector3 a, Vector3 b) { return (a - b).magnitude; }
        /// <inheritdoc />
        public override string ToString() { return string.Format(System.Globalization.CultureInfo.InvariantCulture, "({0:F2}, {1:F2}, {2:F2})", x, y, z); }
    }

    // ref: Runtime/Export/Math/Vector4.cs (public partial struct Vector4)
    public partial struct Vector4
    {
        // ref: Runtime/Export/Math/Vector4.cs (public float x; y; z; w;)
        public float x;
        public float y;
        public float z;
        public float w;
        // ref: Runtime/Export/Math/Vector4.cs (public Vector4(float x, float y, float z, float w))
        public Vector4(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
    }

    // ref: Runtime/Export/Math/Quaternion.cs (public partial struct Quaternion)
    public partial struct Quaternion
    {
        // ref: Runtime/Export/Math/Quaternion.cs (public float x; y; z; w;)
        public float x;
        public float y;
        public float z;
        public float w;
        // ref: Runtime/Export/Math/Quaternion.cs (public Quaternion(float x, float y, float z, float w))
        public Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        // ref: Runtime/Export/Math/Quaternion.cs (public static Quaternion identity)
        public static Quaternion identity { get { return new Quaternion(0f, 0f, 0f, 1f); } }

        // ref: Runtime/Export/Math/Quaternion.cs (public static Quaternion Euler(float x, float y, float z))
        // Unity's order: z, then x, then y (rotation = Ry * Rx * Rz).
        public static Quaternion Euler(float x, float y, float z)
        {
            return Axis(0f, 1f, 0f, y) * Axis(1f, 0f, 0f, x) * Axis(0f, 0f, 1f, z);
        }

        static Quaternion Axis(float ax, float ay, float az, float degrees)
        {
            double h = degrees * Math.PI / 360.0;
            float s = (float)Math.Sin(h);
            return new Quaternion(ax * s, ay * s, az * s, (float)Math.Cos(h));
        }

        // ref: Runtime/Export/Math/Math.bindings.cs (extern public static Quaternion Inverse(Quaternion rotation))
        public static Quaternion Inverse(Quaternion rotation)
        {
            float n = rotation.x * rotation.x + rotation.y * rotation.y + rotation.z * rotation.z + rotation.w * rotation.w;
            return new Quaternion(-rotation.x / n, -rotation.y / n, -rotation.z / n, rotation.w / n);
        }

        // ref: Runtime/Export/Math/Quaternion.cs (public static Quaternion operator*(Quaternion lhs, Quaternion rhs))
        public static Quaternion operator *(Quaternion lhs, Quaternion rhs)
        {
            return new Quaternion(
                lhs.w * rhs.x + lhs.x * rhs.w + lhs.y * rhs.z - lhs.z * rhs.y,
                lhs.w * rhs.y + lhs.y * rhs.w + lhs.z * rhs.x - lhs.x * rhs.z,
                lhs.w * rhs.z + lhs.z * rhs.w + lhs.x * rhs.y - lhs.y * rhs.x,
                lhs.w * rhs.w - lhs.x * rhs.x - lhs.y * rhs.y - lhs.z * rhs.z);
        }

        // ref: Runtime/Export/Math/Quaternion.cs (public static Vector3 operator*(Quaternion rotation, Vector3 point))
        public static Vector3 operator *(Quaternion rotation, Vector3 point)
        {
            Quaternion p = new Quaternion(point.x, point.y, point.z, 0f);
            Quaternion r = rotation * p * new Quaternion(-rotation.x, -rotation.y, -rotation.z, rotation.w);
            return new Vector3(r.x, r.y, r.z);
        }

        // ref: Runtime/Export/Math/Math.bindings.cs (public static Quaternion LookRotation(Vector3 forward))
        public static Quaternion LookRotation(Vector3 forward) { throw Stub.Fail(); }
    }

    // ref: Runtime/Export/Geometry/Bounds.cs (public partial struct Bounds)
    public partial struct Bounds
    {
        Vector3 m_Center;
        Vector3 m_Extents;
        // ref: Runtime/Export/Geometry/Bounds.cs (public Bounds(Vector3 center, Vector3 size))
        public Bounds(Vector3 center, Vector3 size) { m_Center = center; m_Extents = size * 0.5f; }
        // ref: Runtime/Export/Geometry/Bounds.cs (public Vector3 center { get; set; })
        public Vector3 center { get { return m_Center; } set { m_Center = value; } }
        // ref: Runtime/Export/Geometry/Bounds.cs (public Vector3 extents { get; set; })
        public Vector3 extents { get { return m_Extents; } set { m_Extents = value; } }
        // ref: Runtime/Export/Geometry/Bounds.cs (public Vector3 size { get; set; })
        public Vector3 size { get { return m_Extents * 2f; } set { m_Extents = value * 0.5f; } }
        // ref: Runtime/Export/Geometry/Bounds.cs (public Vector3 min { get; set; })
        public Vector3 min { get { return m_Center - m_Extents; } set { SetMinMax(value, max); } }
        // ref: Runtime/Export/Geometry/Bounds.cs (public Vector3 max { get; set; })
        public Vector3 max { get { return m_Center + m_Extents; } set { SetMinMax(min, value); } }
        // ref: Runtime/Export/Geometry/Bounds.cs (public void SetMinMax(Vector3 min, Vector3 max))
        public void SetMinMax(Vector3 min, Vector3 max) { m_Extents = (max - min) * 0.5f; m_Center = min + m_Extents; }
    }

    // ref: Runtime/Export/Math/Mathf.cs (public partial struct Mathf)
    public partial struct Mathf
    {
        // ref: Runtime/Export/Math/Mathf.cs (public const float Deg2Rad)
        public const float Deg2Rad = (float)Math.PI * 2f / 360f;
        // ref: Runtime/Export/Math/Mathf.cs (public static float Sin(float f))
        public static float Sin(float f) { return (float)Math.Sin(f); }
        // ref: Runtime/Export/Math/Mathf.cs (public static float Max(float a, float b))
        public static float Max(float a, float b) { return a > b ? a : b; }
        // ref: Runtime/Export/Math/Mathf.cs (public static float Round(float f))
        public static float Round(float f) { return (float)Math.Round(f); }
    }
}
