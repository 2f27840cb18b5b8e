// Stand-in (compile only) of the UnityEngine members the editor code and the VirtualMarket sample
// use beyond what the runtime's stand-in files here declare. Each member names its file (and line)
// in Unity 2021.3's C# reference source (Unity-Technologies/UnityCsReference, branch 2021.3).
using System;

namespace UnityEngine
{

    // Runtime/Export/Scripting/Attributes.cs:54
    [AttributeUsage(AttributeTargets.Class, AllowMultiple = false, Inherited = false)]
    public sealed partial class CreateAssetMenuAttribute : Attribute
    {
        // Runtime/Export/Scripting/Attributes.cs:56
        public string menuName { get; set; }
        // Runtime/Export/Scripting/Attributes.cs:57
        public string fileName { get; set; }
        // Runtime/Export/Scripting/Attributes.cs:58
        public int order { get; set; }
    }

    // Runtime/Export/Camera/Camera.bindings.cs:30
    public sealed partial class Camera : Behaviour
    {
        // Runtime/Export/Camera/Camera.bindings.cs:34
        public float nearClipPlane { get { throw new NotImplementedException(); } set { } }
        // Runtime/Export/Camera/Camera.bindings.cs:35
        public float farClipPlane { get { throw new NotImplementedException(); } set { } }
        // Runtime/Export/Camera/Camera.bindings.cs:36
        public float fieldOfView { get { throw new NotImplementedException(); } set { } }
    }

    // Runtime/Export/Graphics/Light.bindings.cs:17
    public sealed partial class Light : Behaviour
    {
    }

    // Runtime/Export/Math/Matrix4x4.cs:21
    public partial struct Matrix4x4
    {
        // Runtime/Export/Math/Matrix4x4.cs:413
        public static Matrix4x4 identity { get { throw new NotImplementedException(); } }
    }

}

namespace UnityEngine.SceneManagement
{
    // Runtime/Export/SceneManager/Scene.cs:10
    public partial struct Scene
    {
    }

    // Runtime/Export/SceneManager/SceneManager.bindings.cs
    public partial class SceneManager
    {
        // Runtime/Export/SceneManager/SceneManager.bindings.cs:66
        public static Scene GetActiveScene() { throw new NotImplementedException(); }
    }
}

namespace UnityEngine
{
    // Modules/ImageConversion/ScriptBindings/ImageConversion.bindings.cs:15
    public static class ImageConversion
    {
        // Modules/ImageConversion/ScriptBindings/ImageConversion.bindings.cs:39
        public static byte[] EncodeToPNG(this Texture2D tex) { throw new NotImplementedException(); }
    }
}
