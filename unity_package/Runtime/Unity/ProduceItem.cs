// One item of produce in the scene: (preset, seed, deformity, start day) → its LOD meshes, its
// material and its ageing surface.

using System.Collections.Generic;
using UnityEngine;

namespace Ripe
{
    /// <summary>How an item's texture ages.</summary>
    public enum AgeingMode
    {
        /// <summary>The p-systems step natively on the clock's time; the changed rectangle is uploaded.</summary>
        Live = 0,
        /// <summary>A shader evaluates baked arrival-time maps at the item's day: no CPU work per frame.</summary>
        Baked = 1,
        /// <summary>The texture stays at the start day.</summary>
        Frozen = 2,
        /// <summary>Baked base, live events: the shader evaluates the bake; bruises run on native
        /// worker threads (the clock's LiveShelfDriver) and only their tiles are uploaded.</summary>
        Hybrid = 3,
    }

    /// <summary>One generated item: builds its meshes (with a LODGroup), material and ageing surface.</summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("Ripe/Produce Item")]
    public sealed partial class ProduceItem : MonoBehaviour
    {
        [Tooltip("Built-in preset id (ignored when Preset Json is set).")]
        [SerializeField] string presetId = "granny_smith";

        [Tooltip("A preset as JSON text; overrides Preset Id.")]
        [SerializeField] TextAsset presetJson = null;

        [SerializeField] ulong seed = 1;

        [Tooltip("0 = standard, 1 = very misshapen.")]
        [Range(0f, 1f)]
        [SerializeField] float deformity = 0f;

        [Tooltip("The item's simulated age when the scene's day is 0.")]
        [SerializeField] float startDay = 0f;

        [SerializeField] AgeingMode ageing = AgeingMode.Live;

        [Tooltip("Ageing texture size in texels (square).")]
        [SerializeField] int textureSize = 512;

        [Tooltip("Material to copy; empty: the package's shader for the active pipeline.")]
        [SerializeField] Material materialTemplate = null;

        [Tooltip("Build in Awake (off when a spawner builds the item).")]
        [SerializeField] bool buildOnAwake = true;

        static readonly List<ProduceItem> s_Active = new List<ProduceItem>();

        readonly List<Mesh> _meshes = new List<Mesh>();
        Mesh _bakedMesh; // a layout's baked mesh asset: shared, never destroyed here
        string _bakedHash;
        AgeingSurface _surface;
        Material _material;
        Preset _preset;
        bool _ownsPreset;
        Bounds _bounds;
        Quaternion _restRotation = Quaternion.identity;
        Bounds _restedBounds;

        /// <summary>Default bruise radius: 8 mm of surface.</summary>
        public const float DefaultBruiseRadius = 0.008f;

        /// <summary>Items enabled in the scene (for the stimulus log), in enabling order.</summary>
        public static IReadOnlyList<ProduceItem> Active { get { return s_Active; } }

        /// <summary>The preset id (species).</summary>
        public string PresetId { get { return _preset != null ? _preset.Id : presetId; } }

        /// <summary>The preset's content hash (empty before Build).</summary>
        public string PresetHash { get { return _preset != null ? _preset.Hash : _bakedHash ?? ""; } }

        /// <summary>True when the item was built from a layout's baked mesh asset.</summary>
        public bool FromBake { get { return _bakedMesh != null; } }

        /// <summary>The item's seed.</summary>
        public ulong Seed { get { return seed; } }

        /// <summary>The item's deformity in [0, 1].</summary>
        public float Deformity { get { return deformity; } }

        /// <summary>The item's age at scene day 0.</summary>
        public float StartDay { get { return startDay; } }

        /// <summary>LOD 0's bounds in the item's local space (after Build).</summary>
        public Bounds LocalBounds { get { return _bounds; } }

        /// <summary>How the item lies at rest on a flat shelf, as a rotation of its generated
        /// (upright) frame in Unity space: set down upright and let go, it rolls to the nearest
        /// equilibrium (ProduceMesh.ComputeRestPose; apples, tomatoes, pears and peppers stand,
        /// bananas and carrots lie on their sides). Computed from LOD 0 at Build, or read from a
        /// layout's bake; identity before Build and for bakes made before it was recorded. The
        /// spawner turns the item by it (before the slot's yaw); the meshes, colliders and surface
        /// locator stay in the item's own frame, so they turn with it.</summary>
        public Quaternion RestRotation { get { return _restRotation; } }

        /// <summary>The item lies along its length (its rested footprint at least
        /// ShelfPlanner.LyingElongation times longer than wide: bananas, carrots, a pear that fell
        /// over), and <see cref="RestRotation"/> also turns it about +y so that length lies along
        /// +x; the spawner then keeps it along the board (ShelfPlanner.LyingJitterDegrees), as the
        /// Rust market does. False for round and upright items, and before Build.</summary>
        public bool LiesAlongBoard { get { return _liesAlongBoard; } }

        bool _liesAlongBoard;

        /// <summary>LOD 0's bounds turned by <see cref="RestRotation"/>: the box, in the item's
        /// local axes after the rest rotation, that the spawner stands on the shelf floor.</summary>
        public Bounds RestedBounds { get { return _restedBounds; } }

        /// <summary>The item's ageing surface (after Build), or null.</summary>
        public AgeingSurface Surface { get { return _surface; } }

        /// <summary>The item's simulated age now.</summary>
        public double SimulatedDay
        {
            get
            {
                AgeingClock clock = AgeingClock.Active;
                return AgeingTimeline.ItemDay(clock != null ? clock.Day : 0.0, startDay);
            }
        }

        /// <summary>Ageing texture size in texels (square); takes effect at the next Build.</summary>
        public int TextureSize
        {
            get { return textureSize; }
            set
            {
                if (value < 8 || value > 4096) throw new System.ArgumentOutOfRangeException("value", value, "an ageing texture is 8 to 4096 texels wide");
                textureSize = value;
            }
        }

        /// <summary>Sets what the item is; call Build after.</summary>
        public void Configure(string preset, ulong itemSeed, float itemDeformity, float itemStartDay, AgeingMode mode)
        {
            presetId = preset;
            presetJson = null;
            seed = itemSeed;
            deformity = itemDeformity;
            startDay = itemStartDay;
            ageing = mode;
            buildOnAwake = false;
        }

        /// <summary>Generates the meshes, material and surface (again, if built before).</summary>
        public void Build()
        {
            Clear();
            _preset = LoadPreset(out _ownsPreset);
            // One native generation gives every LOD.
            ProduceMesh[] sources = ProduceMesh.GenerateLods(_preset, seed, deformity);
            try
            {
                BuildFrom(sources);
            }
            finally
            {
                foreach (ProduceMesh m in sources) m.Dispose();
            }
        }

        /// <summary>Builds from meshes generated elsewhere (a spawner's batch): <paramref name="lods"/>
        /// are this item's LODs, LOD 0 first, made from <paramref name="preset"/> with this item's
        /// seed and deformity. The caller keeps ownership of both.</summary>
        public void Build(Preset preset, IList<ProduceMesh> lods)
        {
            Build(preset, lods, null);
        }

        /// <summary>As <see cref="Build(Preset, IList{ProduceMesh})"/>, with the item's ageing
        /// object made beforehand (see <see cref="AgeingSurface.Initialise(Preset, ulong, int, float, AgeingMode, Renderer[], System.IDisposable)"/>);
        /// the item takes ownership of <paramref name="premadeAgeing"/>.</summary>
        public void Build(Preset preset, IList<ProduceMesh> lods, System.IDisposable premadeAgeing)
        {
            Build(preset, lods, premadeAgeing, null);
        }

        // As Build(preset, lods, premadeAgeing), with LOD 0's facts (rest rotation, rested bounds,
        // volume) computed beforehand by FactsOf (a spawner computes them on its worker threads);
        // null computes them here.
        // The item owns premadeAgeing on every path: a Build that throws disposes it (or, once
        // the surface took it, releases the surface) and every native object it made, so a failed
        // slot leaves no native handle behind even though its GameObject, never active, gets no
        // OnDestroy from Unity.
        internal void Build(Preset preset, IList<ProduceMesh> lods, System.IDisposable premadeAgeing, MeshFacts facts)
        {
            bool held = false;
            try
            {
                if (preset == null) throw new System.ArgumentNullException("preset");
                if (lods == null || lods.Count == 0) throw new System.ArgumentException("give at least LOD 0", "lods");
                ProduceMesh lod0 = lods[0];
                if (lod0.Seed != seed || lod0.Deformity != deformity)
                    throw new System.ArgumentException("the meshes were made with seed " + lod0.Seed + " and deformity " + lod0.Deformity + ", the item has " + seed + " and " + deformity, "lods");
                // Clear first: it disposes whatever ageing object the item still holds, so the one
                // handed in is taken only after it (else Clear would dispose it and the surface
                // would make, and seek, a new one on the main thread).
                Clear();
                _premade = premadeAgeing;
                held = true;
                _preset = preset;
                _ownsPreset = false;
                BuildFrom(lods, facts);
            }
            catch
            {
                if (!held && premadeAgeing != null) premadeAgeing.Dispose();
                Clear(); // disposes _premade when the surface has not taken it yet
                throw;
            }
        }

        // The ageing object Build was handed, until AgeingSurface.Initialise takes it (which owns
        // it on every path from then on); Clear disposes it.
        System.IDisposable _premade;

        /// <summary>Builds from a layout's bake of this item's stimulus: the baked mesh asset (one
        /// LOD) and, in baked ageing mode when <paramref name="useBakedMaps"/>, the baked ageing maps,
        /// with no native call. Otherwise the ageing is set up natively from <paramref name="preset"/>
        /// (needed then; the caller keeps ownership). The bake's assets are shared, never destroyed.</summary>
        public void BuildFromBake(BakedVariant bake, bool useBakedMaps, Preset preset)
        {
            if (bake == null) throw new System.ArgumentNullException("bake");
            if (bake.Mesh == null) throw new System.ArgumentException("the bake has no mesh asset", "bake");
            if (bake.Seed != seed || Ripe.Layout.FloatBits.Of(bake.Deformity) != Ripe.Layout.FloatBits.Of(deformity))
                throw new System.ArgumentException("the bake is of seed " + bake.Seed + " and deformity " + bake.Deformity + ", the item has " + seed + " and " + deformity, "bake");
            bool maps = useBakedMaps && ageing == AgeingMode.Baked;
            if (!maps && preset == null)
                throw new System.ArgumentNullException("preset", "native ageing from a baked mesh needs the preset");
            Clear();
            _preset = preset;
            _ownsPreset = false;
            _bakedHash = bake.PresetHash;
            _bakedMesh = bake.Mesh;
            _bounds = bake.Mesh.bounds;
            Quaternion rest = BakedRestRotation(bake);
            Vector3 recorded = bake.RestedBounds.size;
            Quaternion q = bake.RestRotation;
            if ((recorded.x > 0f || recorded.y > 0f || recorded.z > 0f) && q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w > 1e-6f)
            {
                // Recorded by the baker: no vertex is read.
                _restRotation = rest;
                _restedBounds = bake.RestedBounds;
                _liesAlongBoard = bake.LiesAlongBoard;
            }
            else SetRest(rest, bake.Mesh);
            Material material = MakeMaterial();
            _material = material;
            MeshFilter filter = GetComponent<MeshFilter>();
            if (filter == null) filter = gameObject.AddComponent<MeshFilter>();
            filter.sharedMesh = bake.Mesh;
            MeshRenderer renderer = GetComponent<MeshRenderer>();
            if (renderer == null) renderer = gameObject.AddComponent<MeshRenderer>();
            renderer.sharedMaterial = material;
            var renderers = new Renderer[] { renderer };
            _surface = GetComponent<AgeingSurface>();
            if (_surface == null) _surface = gameObject.AddComponent<AgeingSurface>();
            if (maps) _surface.InitialiseFromBake(bake, startDay, renderers);
            else _surface.Initialise(preset, seed, textureSize, startDay, ageing, renderers);
            AddPhysics(bake.Mesh, VolumeOf(bake.Mesh));
        }

        // The enclosed volume of a Unity mesh in the package's layout (stream 0 positions).
        static unsafe double VolumeOf(Mesh mesh)
        {
            Mesh.MeshDataArray data = Mesh.AcquireReadOnlyMeshData(mesh);
            try
            {
                Mesh.MeshData md = data[0];
                var positions = md.GetVertexData<float>(ProduceMeshBuilder.PositionStream);
                bool wide = md.indexFormat == UnityEngine.Rendering.IndexFormat.UInt32;
                if (wide)
                {
                    var ix = md.GetIndexData<uint>();
                    return MeshVolume.Of((float*)Unity.Collections.LowLevel.Unsafe.NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(positions), md.vertexCount,
                        Unity.Collections.LowLevel.Unsafe.NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(ix), true, ix.Length);
                }
                var sx = md.GetIndexData<ushort>();
                return MeshVolume.Of((float*)Unity.Collections.LowLevel.Unsafe.NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(positions), md.vertexCount,
                    Unity.Collections.LowLevel.Unsafe.NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(sx), false, sx.Length);
            }
            finally
            {
                data.Dispose();
            }
        }

        /// <summary>The session's shared instance of a built-in preset (loaded once; released
        /// when the application quits, see RipeSession).</summary>
        public static Preset SharedBuiltin(string id)
        {
            return RipeSession.Builtin(id);
        }

        // Domain reload off: the list of enabled items starts empty in each play session.
        internal static void ResetStatics() { s_Active.Clear(); }

        /// <summary>The rotation an item gets on a shelf: <see cref="RestRotationOf"/>, then, for
        /// an item that lies along its length (<paramref name="lying"/>), the turn about +y that
        /// lays that length along +x (ProduceMesh.ComputeShelfFacts, the native rule). What
        /// <see cref="RestRotation"/> holds after Build. Thread-safe.</summary>
        public static Quaternion ShelfRestRotationOf(ProduceMesh lod0, out bool lying)
        {
            if (lod0 == null) throw new System.ArgumentNullException("lod0");
            MeshFacts facts = FactsOf(lod0);
            lying = facts.Lying;
            return facts.Rest;
        }

        /// <summary>LOD 0's rest rotation (ProduceMesh.ComputeRestPose, set down upright) as a Unity
        /// quaternion. Thread-safe: a spawner calls it for many items at once.</summary>
        public static Quaternion RestRotationOf(ProduceMesh lod0)
        {
            if (lod0 == null) throw new System.ArgumentNullException("lod0");
            float[] r = lod0.ComputeRestPose().Rotation;
            return Normalised(new Quaternion(r[0], r[1], r[2], r[3]));
        }

        // A bake's recorded rest rotation; identity for a bake made before it was recorded (all
        // zeros, the serialised default) or a non-finite one.
        static Quaternion BakedRestRotation(BakedVariant bake)
        {
            Quaternion q = bake.RestRotation;
            float n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
            return n > 1e-6f && !float.IsInfinity(n) && !float.IsNaN(n) ? Normalised(q) : Quaternion.identity;
        }

        static Quaternion Normalised(Quaternion q)
        {
            float n = (float)System.Math.Sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
            return new Quaternion(q.x / n, q.y / n, q.z / n, q.w / n);
        }

        // The rest rotation and LOD 0's bounds turned by it.
        void SetRest(Quaternion rest, Mesh lod0)
        {
            _restRotation = rest;
            _restedBounds = RotatedBounds(lod0, rest);
        }

        /// <summary>The bounds of <paramref name="mesh"/>'s vertices turned by
        /// <paramref name="rotation"/> (every vertex rotated: exact, unlike the turned box of the
        /// upright bounds); the mesh's own bounds for the identity.</summary>
        public static unsafe Bounds RotatedBounds(Mesh mesh, Quaternion rotation)
        {
            if (mesh == null) throw new System.ArgumentNullException("mesh");
            if (IsIdentity(rotation)) return mesh.bounds;
            Mesh.MeshDataArray data = Mesh.AcquireReadOnlyMeshData(mesh);
            try
            {
                Mesh.MeshData md = data[0];
                var positions = md.GetVertexData<float>(ProduceMeshBuilder.PositionStream);
                return RotatedBounds((float*)Unity.Collections.LowLevel.Unsafe.NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(positions), md.vertexCount, rotation, false);
            }
            finally
            {
                data.Dispose();
            }
        }

        static bool IsIdentity(Quaternion q) { return q.x == 0f && q.y == 0f && q.z == 0f && q.w == 1f; }

        // The bounds of n float3 positions turned by rest: Unity-space positions, or the core's
        // when flipZ (mirrored in z as they are read, the conversion ProduceMeshBuilder makes).
        static unsafe Bounds RotatedBounds(float* p, int n, Quaternion rest, bool flipZ)
        {
            var m = new Turn(rest, flipZ);
            float lx = float.PositiveInfinity, ly = float.PositiveInfinity, lz = float.PositiveInfinity;
            float hx = float.NegativeInfinity, hy = float.NegativeInfinity, hz = float.NegativeInfinity;
            for (int i = 0; i < n; i++)
            {
                float* q = p + 3 * i;
                float x = m.X(q), y = m.Y(q), z = m.Z(q);
                lx = System.Math.Min(lx, x); ly = System.Math.Min(ly, y); lz = System.Math.Min(lz, z);
                hx = System.Math.Max(hx, x); hy = System.Math.Max(hy, y); hz = System.Math.Max(hz, z);
            }
            var b = new Bounds();
            if (n > 0) b.SetMinMax(new Vector3(lx, ly, lz), new Vector3(hx, hy, hz));
            return b;
        }

        // A rotation as the 3 × 3 matrix Unity's `Quaternion * Vector3` forms from the quaternion
        // (Runtime/Export/Math/Quaternion.cs: the same products and sums in the same order, so the
        // same floats), formed once for a loop over a mesh's vertices instead of once a vertex
        // (on Mono the operator's struct copies cost about 1 ms an item over LOD 0's three passes).
        // flipZ negates the third column: the core's positions mirrored in z as they are read.
        struct Turn
        {
            readonly float m00, m01, m02, m10, m11, m12, m20, m21, m22;

            internal Turn(Quaternion r, bool flipZ)
            {
                float x = r.x * 2f, y = r.y * 2f, z = r.z * 2f;
                float xx = r.x * x, yy = r.y * y, zz = r.z * z;
                float xy = r.x * y, xz = r.x * z, yz = r.y * z;
                float wx = r.w * x, wy = r.w * y, wz = r.w * z;
                m00 = 1f - (yy + zz); m01 = xy - wz; m02 = xz + wy;
                m10 = xy + wz; m11 = 1f - (xx + zz); m12 = yz - wx;
                m20 = xz - wy; m21 = yz + wx; m22 = 1f - (xx + yy);
                if (flipZ) { m02 = -m02; m12 = -m12; m22 = -m22; }
            }

            internal unsafe float X(float* p) { return m00 * p[0] + m01 * p[1] + m02 * p[2]; }
            internal unsafe float Y(float* p) { return m10 * p[0] + m11 * p[1] + m12 * p[2]; }
            internal unsafe float Z(float* p) { return m20 * p[0] + m21 * p[1] + m22 * p[2]; }
        }

        // What an item needs of its LOD 0 beside the Unity meshes: the rest rotation, LOD 0's
        // bounds turned by it (what RotatedBounds gives for the built mesh) and the enclosed volume.
        internal sealed class MeshFacts
        {
            internal Quaternion Rest;
            internal Bounds RestedBounds;
            internal double Volume;
            internal bool Lying;
        }

        // LOD 0's facts from the native mesh alone (no Unity object: thread-safe, so a spawner's
        // workers compute them while the main thread builds other items), in one native call
        // (ripe_mesh_shelf_facts: the arithmetic of RestRotationOf, the lying rule (the C#
        // ShelfPlanner.LyingYaw before), Quaternion.Euler, RotatedBounds and MeshVolume.Of,
        // operation for operation, so the same floats as these give for the built mesh; 2.2 ms
        // an item in C# before, on Mono).
        internal static MeshFacts FactsOf(ProduceMesh lod0)
        {
            if (lod0 == null) throw new System.ArgumentNullException("lod0");
            ShelfFacts f = lod0.ComputeShelfFacts();
            var bounds = new Bounds();
            bounds.SetMinMax(UnityConvert.ToVector3(f.RestedMin), UnityConvert.ToVector3(f.RestedMax));
            return new MeshFacts
            {
                Rest = new Quaternion(f.Rotation[0], f.Rotation[1], f.Rotation[2], f.Rotation[3]),
                RestedBounds = bounds,
                Volume = f.VolumeM3,
                Lying = f.Lying,
            };
        }

        void BuildFrom(IList<ProduceMesh> sources, MeshFacts facts = null)
        {
            Material material = MakeMaterial();
            _material = material;
            var renderers = new List<Renderer>();
            int lods = sources.Count;
            for (int lod = 0; lod < lods; lod++)
            {
                ProduceMesh source = sources[lod];
                if (lod == 0) _bounds = ProduceMeshBuilder.UnityBounds(source);
                Mesh mesh = ProduceMeshBuilder.Build(source);
                mesh.name = _preset.Id + " #" + seed + " LOD" + lod;
                _meshes.Add(mesh);
                GameObject go = lod == 0 ? gameObject : new GameObject("LOD" + lod);
                if (lod > 0) go.transform.SetParent(transform, false);
                MeshFilter filter = go.GetComponent<MeshFilter>();
                if (filter == null) filter = go.AddComponent<MeshFilter>();
                filter.sharedMesh = mesh;
                MeshRenderer renderer = go.GetComponent<MeshRenderer>();
                if (renderer == null) renderer = go.AddComponent<MeshRenderer>();
                renderer.sharedMaterial = material;
                renderers.Add(renderer);
            }
            if (lods > 1)
            {
                LODGroup group = GetComponent<LODGroup>();
                if (group == null) group = gameObject.AddComponent<LODGroup>();
                var levels = new LOD[lods];
                for (int lod = 0; lod < lods; lod++)
                {
                    // Screen heights halve per level: 50 %, 25 %, 12.5 %... of the view.
                    float height = 0.5f / (1 << lod);
                    levels[lod] = new LOD(height, new Renderer[] { renderers[lod] });
                }
                group.SetLODs(levels);
                group.RecalculateBounds();
            }
            _surface = GetComponent<AgeingSurface>();
            if (_surface == null) _surface = gameObject.AddComponent<AgeingSurface>();
            System.IDisposable premade = _premade;
            _premade = null; // Initialise owns it on every path, throwing or not
            _surface.Initialise(_preset, seed, textureSize, startDay, ageing, renderers.ToArray(), premade, sources[0]);
            if (facts == null) facts = FactsOf(sources[0]);
            AddPhysics(_meshes[_meshes.Count - 1], facts.Volume);
            _restRotation = facts.Rest;
            _restedBounds = facts.RestedBounds;
            _liesAlongBoard = facts.Lying;
        }

        /// <summary>Mass in kilograms: LOD 0's enclosed volume × the species' density (after Build).</summary>
        public float Mass { get; private set; }

        // A convex collider of the coarsest LOD (Unity hulls it) and a kinematic rigidbody with the
        // item's mass, so a grab (XR Interaction Toolkit, or any physics hand) can pick it up; it
        // stays put on the shelf until something makes it non-kinematic.
        void AddPhysics(Mesh colliderMesh, double volume)
        {
            Mass = (float)(volume * MeshVolume.DensityOf(PresetId));
#if RIPE_PHYSICS
            MeshCollider collider = GetComponent<MeshCollider>();
            if (collider == null) collider = gameObject.AddComponent<MeshCollider>();
            collider.convex = true;
            collider.sharedMesh = colliderMesh;
            Rigidbody body = GetComponent<Rigidbody>();
            if (body == null) { body = gameObject.AddComponent<Rigidbody>(); body.isKinematic = true; }
            body.mass = Mass;
#endif
        }

        /// <summary>Starts a bruise at texture coordinate (u, v) covering <paramref name="radius"/>
        /// metres of surface around it; live mode only (other modes ignore it and return false).</summary>
        public bool StartBruise(Vector2 uv, float radius = DefaultBruiseRadius)
        {
            return _surface != null && _surface.StartBruise(uv.x, uv.y, radius);
        }

        /// <summary>Starts a bruise at the surface point closest to <paramref name="worldPoint"/>
        /// (where the participant's hand squeezed or the item hit the floor).</summary>
        public unsafe bool StartBruiseAt(Vector3 worldPoint, float radius = DefaultBruiseRadius)
        {
            Mesh lod0 = _meshes.Count > 0 ? _meshes[0] : _bakedMesh;
            if (_surface == null || lod0 == null) return false;
            Vector3 local = transform.InverseTransformPoint(worldPoint);
            Mesh.MeshDataArray data = Mesh.AcquireReadOnlyMeshData(lod0);
            try
            {
                Mesh.MeshData md = data[0];
                var positions = md.GetVertexData<float>(ProduceMeshBuilder.PositionStream);
                var uvs = md.GetVertexData<float>(ProduceMeshBuilder.UvStream);
                bool wide = md.indexFormat == UnityEngine.Rendering.IndexFormat.UInt32;
                void* indices;
                int count;
                if (wide)
                {
                    var ix = md.GetIndexData<uint>();
                    indices = Unity.Collections.LowLevel.Unsafe.NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(ix);
                    count = ix.Length;
                }
                else
                {
                    var ix = md.GetIndexData<ushort>();
                    indices = Unity.Collections.LowLevel.Unsafe.NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(ix);
                    count = ix.Length;
                }
                float u, v;
                float d2 = SurfaceLocator.ClosestUv(
                    (float*)Unity.Collections.LowLevel.Unsafe.NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(positions),
                    (float*)Unity.Collections.LowLevel.Unsafe.NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(uvs),
                    indices, wide, count, UnityConvert.ToFloat3(local), out u, out v);
                return d2 >= 0 && _surface.StartBruise(u, v, radius);
            }
            finally
            {
                data.Dispose();
            }
        }

        Preset LoadPreset(out bool owned)
        {
            owned = presetJson != null;
            return owned ? Preset.FromJson(presetJson.text) : SharedBuiltin(presetId);
        }

        Material MakeMaterial()
        {
            if (materialTemplate != null) return new Material(materialTemplate);
            // The package's materials live in Runtime/Resources, so a player keeps their shaders.
            bool urp = UnityEngine.Rendering.GraphicsSettings.currentRenderPipeline != null;
            return new Material(RipeSession.MaterialFor(ageing, urp));
        }

        void Clear()
        {
            for (int i = transform.childCount - 1; i >= 0; i--)
            {
                Transform child = transform.GetChild(i);
                if (child.name.StartsWith("LOD")) Destroy(child.gameObject);
            }
            foreach (Mesh m in _meshes) Destroy(m);
            _meshes.Clear();
            _bakedMesh = null;
            _bakedHash = null;
            _restRotation = Quaternion.identity;
            _restedBounds = new Bounds();
            _liesAlongBoard = false;
            if (_material != null) Destroy(_material);
            _material = null;
            if (_surface != null) _surface.Release();
            if (_premade != null) { _premade.Dispose(); _premade = null; }
            // Presets from JSON are the item's own; built-ins are shared and live for the session.
            if (_preset != null && _ownsPreset) _preset.Dispose();
            _preset = null;
        }

        // Frees the item's meshes, material and native ageing objects now (a spawner's Despawn,
        // before Destroy: OnDestroy never runs on an item that was never active).
        internal void ReleaseNative() { Clear(); }

        void Awake()
        {
            if (buildOnAwake) Build();
        }

        void OnEnable() { s_Active.Add(this); }

        void OnDisable() { s_Active.Remove(this); }

        void OnDestroy() { Clear(); }
    }
}
