// Stand-in of what decides an item's screen share: renderer visibility and bounds, the main
// camera. Every renderer is visible unless a test says otherwise (StandIn.Hidden); there is no
// main camera (Camera.main is null, as in a scene without a camera tagged MainCamera).
using System.Collections.Generic;

namespace UnityEngine
{
    public partial class Renderer
    {
        // ref: Runtime/Export/Graphics/GraphicsRenderers.bindings.cs (extern public bool isVisible { [NativeName("IsVisibleInScene")] get; })
        public bool isVisible { get { StandIn.Alive(this); return !StandIn.Hidden.Contains(this); } }
        // ref: Runtime/Export/Graphics/GraphicsRenderers.bindings.cs (extern public Bounds bounds { get; set; })
        public Bounds bounds { get { StandIn.Alive(this); return default(Bounds); } }
    }

    public sealed partial class Camera
    {
        // ref: Runtime/Export/Camera/Camera.bindings.cs (public static Camera main { get; })
        public static Camera main { get { return null; } }
    }

    public static partial class StandIn
    {
        /// <summary>Renderers whose isVisible is false (out of every camera's view).</summary>
        public static readonly HashSet<Renderer> Hidden = new HashSet<Renderer>();
    }
}
