// Stand-in of the physics module's components the package adds (Modules/Physics/ScriptBindings/
// Dynamics.bindings.cs, UnityCsReference 2021.3): values are stored, nothing is simulated.
namespace UnityEngine
{
    // ref: Modules/Physics/ScriptBindings/Dynamics.bindings.cs (public partial class Collider : Component)
    public partial class Collider : Component
    {
    }

    // ref: Modules/Physics/ScriptBindings/Dynamics.bindings.cs (public partial class MeshCollider : Collider)
    public partial class MeshCollider : Collider
    {
        // ref: Modules/Physics/ScriptBindings/Dynamics.bindings.cs (extern public Mesh sharedMesh { get; set; })
        public Mesh sharedMesh { get; set; }
        // ref: Modules/Physics/ScriptBindings/Dynamics.bindings.cs (extern public bool convex { get; set; })
        public bool convex { get; set; }
    }

    // ref: Modules/Physics/ScriptBindings/Dynamics.bindings.cs (public partial class Rigidbody : UnityEngine.Component)
    public partial class Rigidbody : Component
    {
        // ref: Modules/Physics/ScriptBindings/Dynamics.bindings.cs (extern public float mass { get; set; })
        public float mass { get; set; }
        // ref: Modules/Physics/ScriptBindings/Dynamics.bindings.cs (extern public bool isKinematic { get; set; })
        public bool isKinematic { get; set; }
    }
}
