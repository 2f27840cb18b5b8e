// Stand-in of UnityEngine core scripting types, with Unity's behaviour where the package depends
// on it (signatures from UnityCsReference 2021.3; each member names its file):
//   - AddComponent on an object active in the hierarchy runs Awake, then OnEnable (if enabled),
//     before it returns; on an inactive object they wait for SetActive(true)
//     (Runtime/Export/Scripting/GameObject.bindings.cs, MonoBehaviour docs "Order of execution");
//   - Start runs before the component's first Update (StandIn.Frame runs one frame);
//   - Destroy is deferred to the end of the frame (StandIn.Frame, or StandIn.FlushDestroyed);
//     then OnDisable and OnDestroy run (OnDestroy only for components that were awoken), children
//     go with their parent, and a destroyed object compares equal to null
//     (UnityEngineObject.bindings.cs: operator==, CompareBaseObjects, implicit operator bool);
//   - DestroyImmediate destroys at once.
// What is not Unity's is in StandIn.cs (the test driver), never used by the package.
using System;
using System.Collections.Generic;
using System.Reflection;

namespace UnityEngine
{
    internal static class Stub
    {
        public static Exception Fail() { return new NotImplementedException("UnityEngine stand-in: not modelled"); }
    }

    // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public partial class Object)
    public partial class Object
    {
        internal bool m_Destroyed;
        internal bool m_PendingDestroy;
        string m_Name = "";

        // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public string name)
        public string name { get { StandIn.Alive(this); return m_Name; } set { StandIn.Alive(this); m_Name = value ?? ""; } }
        // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public HideFlags hideFlags)
        public HideFlags hideFlags { get; set; }

        // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (static bool CompareBaseObjects(UnityEngine.Object lhs, UnityEngine.Object rhs))
        static bool CompareBaseObjects(Object lhs, Object rhs)
        {
            bool lhsNull = (object)lhs == null || lhs.m_Destroyed;
            bool rhsNull = (object)rhs == null || rhs.m_Destroyed;
            if (lhsNull && rhsNull) return true;
            if (lhsNull || rhsNull) return false;
            return ReferenceEquals(lhs, rhs);
        }

        // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public override bool Equals(object other))
        public override bool Equals(object other)
        {
            Object o = other as Object;
            if (o == null && other != null && !(other is Object)) return false;
            return CompareBaseObjects(this, o);
        }

        // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public override int GetHashCode())
        public override int GetHashCode() { return System.Runtime.CompilerServices.RuntimeHelpers.GetHashCode(this); }

        // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public static implicit operator bool(Object exists))
        public static implicit operator bool(Object exists) { return !CompareBaseObjects(exists, null); }
        // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public static bool operator==(Object x, Object y))
        public static bool operator ==(Object x, Object y) { return CompareBaseObjects(x, y); }
        // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public static bool operator!=(Object x, Object y))
        public static bool operator !=(Object x, Object y) { return !CompareBaseObjects(x, y); }

        // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public static void Destroy(Object obj))
        public static void Destroy(Object obj)
        {
            if ((object)obj == null || obj.m_Destroyed || obj.m_PendingDestroy) return;
            obj.m_PendingDestroy = true;
            StandIn.QueueDestroy(obj);
        }

        // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public static void DestroyImmediate(Object obj))
        public static void DestroyImmediate(Object obj)
        {
            if ((object)obj == null || obj.m_Destroyed) return;
            StandIn.DestroyNow(obj);
        }

        internal virtual void OnDestroyedByStandIn() { }
    }

    // ref: Runtime/Export/Scripting/Component.bindings.cs (public partial class Component : UnityEngine.Object)
    public partial class Component : Object
    {
        internal GameObject m_GameObject;
        // ref: Runtime/Export/Scripting/Component.bindings.cs (public extern Transform transform)
        public Transform transform { get { StandIn.Alive(this); return m_GameObject.transform; } }
        // ref: Runtime/Export/Scripting/Component.bindings.cs (public extern GameObject gameObject)
        public GameObject gameObject { get { StandIn.Alive(this); return m_GameObject; } }
        // ref: Runtime/Export/Scripting/Component.bindings.cs (public unsafe T GetComponent<T>())
        public T GetComponent<T>() { return gameObject.GetComponent<T>(); }
    }

    // ref: Runtime/Export/Scripting/Behaviour.bindings.cs (public class Behaviour : Component)
    public partial class Behaviour : Component
    {
        bool m_Enabled = true;
        internal bool m_Awoken, m_Started, m_EnabledCalled;
        // ref: Runtime/Export/Scripting/Behaviour.bindings.cs (public extern bool enabled { get; set; })
        public bool enabled
        {
            get { return m_Enabled; }
            set
            {
                if (m_Enabled == value) return;
                m_Enabled = value;
                if (m_GameObject != null && m_GameObject.activeInHierarchy) StandIn.Lifecycle(this);
            }
        }
        // ref: Runtime/Export/Scripting/Behaviour.bindings.cs (public extern bool isActiveAndEnabled { get; })
        public bool isActiveAndEnabled { get { return m_Enabled && m_GameObject != null && m_GameObject.activeInHierarchy; } }
    }

    // ref: Runtime/Export/Scripting/MonoBehaviour.bindings.cs (public class MonoBehaviour : Behaviour)
    public partial class MonoBehaviour : Behaviour
    {
    }

    // ref: Runtime/Export/Scripting/ScriptableObject.bindings.cs (public class ScriptableObject : Object)
    public partial class ScriptableObject : Object
    {
        // ref: Runtime/Export/Scripting/ScriptableObject.bindings.cs (public static T CreateInstance<T>() where T : ScriptableObject)
        public static T CreateInstance<T>() where T : ScriptableObject
        {
            T o = (T)Activator.CreateInstance(typeof(T), true);
            StandIn.Call(o, "Awake");
            StandIn.Call(o, "OnEnable");
            return o;
        }
    }

    // ref: Runtime/Export/Scripting/TextAsset.cs (public partial class TextAsset : Object)
    public partial class TextAsset : Object
    {
        string m_Text = "";
        // ref: Runtime/Export/Scripting/TextAsset.cs (public string text)
        public string text { get { return m_Text; } }
        // ref: Runtime/Export/Scripting/TextAsset.cs (public TextAsset(string text))
        public TextAsset(string text) { m_Text = text ?? ""; }
    }

    // ref: Runtime/Export/Scripting/GameObject.bindings.cs (public sealed partial class GameObject : Object)
    public sealed partial class GameObject : Object
    {
        internal readonly List<Component> m_Components = new List<Component>();
        readonly Transform m_Transform;
        bool m_ActiveSelf = true;

        // ref: Runtime/Export/Scripting/GameObject.bindings.cs (public GameObject(string name))
        public GameObject(string name)
        {
            this.name = name;
            m_Transform = new Transform();
            m_Transform.m_GameObject = this;
            m_Components.Add(m_Transform);
            StandIn.Register(this);
        }

        // ref: Runtime/Export/Scripting/GameObject.bindings.cs (public extern Transform transform)
        public Transform transform { get { StandIn.Alive(this); return m_Transform; } }
        // ref: Runtime/Export/Scripting/GameObject.bindings.cs (public extern bool activeSelf)
        public bool activeSelf { get { return m_ActiveSelf; } }
        // ref: Runtime/Export/Scripting/GameObject.bindings.cs (public extern bool activeInHierarchy)
        public bool activeInHierarchy
        {
            get
            {
                if (m_Destroyed || !m_ActiveSelf) return false;
                Transform p = m_Transform.parent;
                return p == null || p.gameObject.activeInHierarchy;
            }
        }

        // ref: Runtime/Export/Scripting/GameObject.bindings.cs (public extern void SetActive(bool value))
        public void SetActive(bool value)
        {
            StandIn.Alive(this);
            if (m_ActiveSelf == value) return;
            m_ActiveSelf = value;
            StandIn.HierarchyChanged(this);
        }

        // ref: Runtime/Export/Scripting/GameObject.bindings.cs (public unsafe T GetComponent<T>())
        public T GetComponent<T>()
        {
            StandIn.Alive(this);
            foreach (Component c in m_Components)
                if (!c.m_Destroyed && c is T) return (T)(object)c;
            return default(T);
        }

        // ref: Runtime/Export/Scripting/GameObject.bindings.cs (public T AddComponent<T>() where T : Component)
        public T AddComponent<T>() where T : Component
        {
            StandIn.Alive(this);
            if (typeof(T) == typeof(Transform)) throw new InvalidOperationException("a GameObject has its Transform already");
            if (Attribute.IsDefined(typeof(T), typeof(DisallowMultipleComponent), true) && GetComponent<T>() != null)
            {
                Debug.LogWarning("Can't add component '" + typeof(T).Name + "' to " + name + " because such a component is already added to the game object!", this);
                return null;
            }
            T c = (T)Activator.CreateInstance(typeof(T), true);
            c.m_GameObject = this;
            c.name = name;
            m_Components.Add(c);
            Behaviour b = c as Behaviour;
            if (b != null && activeInHierarchy) StandIn.Lifecycle(b);
            return c;
        }

        // ref: Runtime/Export/Scripting/GameObject.bindings.cs (public static GameObject CreatePrimitive(PrimitiveType type))
        public static GameObject CreatePrimitive(PrimitiveType type) { throw Stub.Fail(); }
    }

    // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public partial class Transform : Component, IEnumerable)
    public partial class Transform : Component
    {
        internal Transform m_Parent;
        internal readonly List<Transform> m_Children = new List<Transform>();
        Vector3 m_LocalPosition;
        Quaternion m_LocalRotation = Quaternion.identity;
        Vector3 m_LocalScale = new Vector3(1f, 1f, 1f);

        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public extern Vector3 localPosition { get; set; })
        public Vector3 localPosition { get { return m_LocalPosition; } set { m_LocalPosition = value; } }
        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public extern Quaternion localRotation { get; set; })
        public Quaternion localRotation { get { return m_LocalRotation; } set { m_LocalRotation = value; } }
        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public extern Vector3 localScale { get; set; })
        public Vector3 localScale { get { return m_LocalScale; } set { m_LocalScale = value; } }
        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public Transform parent)
        public Transform parent { get { return m_Parent; } set { SetParent(value, true); } }

        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public extern Vector3 position { get; set; })
        public Vector3 position
        {
            get { return m_Parent == null ? m_LocalPosition : m_Parent.TransformPoint(m_LocalPosition); }
            set { m_LocalPosition = m_Parent == null ? value : m_Parent.InverseTransformPoint(value); }
        }
        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public extern Quaternion rotation { get; set; })
        public Quaternion rotation
        {
            get { return m_Parent == null ? m_LocalRotation : m_Parent.rotation * m_LocalRotation; }
            set { m_LocalRotation = m_Parent == null ? value : Quaternion.Inverse(m_Parent.rotation) * value; }
        }

        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public extern void SetParent(Transform parent, bool worldPositionStays))
        public void SetParent(Transform parent, bool worldPositionStays)
        {
            Vector3 world = position;
            Quaternion worldRotation = rotation;
            if (m_Parent != null) m_Parent.m_Children.Remove(this);
            m_Parent = parent;
            if (parent != null) parent.m_Children.Add(this);
            if (worldPositionStays) { position = world; rotation = worldRotation; }
            StandIn.HierarchyChanged(gameObject);
        }

        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public Vector3 TransformPoint(Vector3 position))
        public Vector3 TransformPoint(Vector3 position)
        {
            Vector3 s = new Vector3(position.x * m_LocalScale.x, position.y * m_LocalScale.y, position.z * m_LocalScale.z);
            Vector3 p = m_LocalRotation * s + m_LocalPosition;
            return m_Parent == null ? p : m_Parent.TransformPoint(p);
        }

        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public extern Vector3 InverseTransformPoint(Vector3 position))
        public Vector3 InverseTransformPoint(Vector3 position)
        {
            Vector3 p = m_Parent == null ? position : m_Parent.InverseTransformPoint(position);
            Vector3 r = Quaternion.Inverse(m_LocalRotation) * (p - m_LocalPosition);
            return new Vector3(r.x / m_LocalScale.x, r.y / m_LocalScale.y, r.z / m_LocalScale.z);
        }

        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public extern int childCount)
        public int childCount { get { return m_Children.Count; } }
        // ref: Runtime/Transform/ScriptBindings/Transform.bindings.cs (public extern Transform GetChild(int index))
        public Transform GetChild(int index) { return m_Children[index]; }
    }

    // ref: Runtime/Export/BaseClass.cs (public enum PrimitiveType)
    public enum PrimitiveType { Sphere = 0, Capsule = 1, Cylinder = 2, Cube = 3, Plane = 4, Quad = 5 }

    // ref: Runtime/Export/Scripting/UnityEngineObject.bindings.cs (public enum HideFlags)
    [Flags]
    public enum HideFlags
    {
        None = 0,
        HideInHierarchy = 1,
        HideInInspector = 2,
        DontSaveInEditor = 4,
        NotEditable = 8,
        DontSaveInBuild = 16,
        DontUnloadUnusedAsset = 32,
        DontSave = 4 + 16 + 32,
        HideAndDontSave = 1 + 4 + 8 + 16 + 32,
    }

    // ref: Runtime/Export/Scripting/StackTrace.cs (public class UnityException : SystemException)
    public class UnityException : SystemException
    {
        // ref: Runtime/Export/Scripting/StackTrace.cs (public UnityException(string message))
        public UnityException(string message) : base(message) { }
    }

    // ref: Runtime/Export/Debug/Debug.bindings.cs (public partial class Debug)
    public partial class Debug
    {
        // ref: Runtime/Export/Debug/Debug.bindings.cs (public static void Log(object message))
        public static void Log(object message) { StandIn.AddLog("Log", message); }
        // ref: Runtime/Export/Debug/Debug.bindings.cs (public static void Log(object message, Object context))
        public static void Log(object message, Object context) { StandIn.AddLog("Log", message); }
        // ref: Runtime/Export/Debug/Debug.bindings.cs (public static void LogWarning(object message, Object context))
        public static void LogWarning(object message, Object context) { StandIn.AddLog("Warning", message); }
        // ref: Runtime/Export/Debug/Debug.bindings.cs (public static void LogError(object message, Object context))
        public static void LogError(object message, Object context) { StandIn.AddLog("Error", message); }
    }

    // ref: Runtime/Export/Time/Time.bindings.cs (public partial class Time)
    public partial class Time
    {
        // ref: Runtime/Export/Time/Time.bindings.cs (public static extern float unscaledDeltaTime { get; })
        public static float unscaledDeltaTime { get { return StandIn.DeltaTime; } }
        // ref: Runtime/Export/Time/Time.bindings.cs (public static extern float realtimeSinceStartup { get; })
        public static float realtimeSinceStartup { get { return (float)StandIn.Clock.Elapsed.TotalSeconds; } }
        // ref: Runtime/Export/Time/Time.bindings.cs (public static extern int frameCount { get; })
        public static int frameCount { get { return StandIn.FrameCount; } }
    }

    // ref: Runtime/Export/Application/Application.bindings.cs (public partial class Application)
    public partial class Application
    {
        // ref: Runtime/Export/Application/Application.bindings.cs (extern public static string persistentDataPath)
        public static string persistentDataPath { get { return System.IO.Path.GetTempPath(); } }
        // ref: Runtime/Export/Application/Application.bindings.cs (public static extern bool isPlaying)
        public static bool isPlaying { get { return true; } }
        // ref: Runtime/Export/Application/Application.cs (public static bool isEditor)
        public static bool isEditor { get { return StandIn.IsEditor; } }
        // ref: Runtime/Export/Application/Application.cs (public static event Action quitting;)
        public static event Action quitting;
        internal static void RaiseQuitting() { Action q = quitting; if (q != null) q(); }
    }

    // ref: Runtime/Export/Resources/Resources.bindings.cs (public sealed partial class Resources)
    public sealed partial class Resources
    {
        // ref: Runtime/Export/Resources/Resources.bindings.cs (public static T Load<T>(string path) where T : Object)
        public static T Load<T>(string path) where T : Object
        {
            Object o;
            return StandIn.ResourceAssets.TryGetValue(path, out o) ? o as T : null;
        }
    }

    // ref: Runtime/Export/SystemInfo/SystemInfo.bindings.cs (public sealed partial class SystemInfo)
    public sealed partial class SystemInfo
    {
        // ref: Runtime/Export/SystemInfo/SystemInfo.bindings.cs (public static bool SupportsTextureFormat(TextureFormat format))
        public static bool SupportsTextureFormat(TextureFormat format)
        {
            if (!Enum.IsDefined(typeof(TextureFormat), format)) throw new ArgumentException("Failed SupportsTextureFormat; format is not a valid TextureFormat");
            return !StandIn.UnsupportedFormats.Contains(format);
        }
        // ref: Runtime/Export/SystemInfo/SystemInfo.bindings.cs (public static Rendering.CopyTextureSupport copyTextureSupport)
        public static Rendering.CopyTextureSupport copyTextureSupport { get { return StandIn.CopyTextureSupport; } }
    }

    // ref: Runtime/Export/Scripting/RuntimeInitializeOnLoadAttribute.cs (public enum RuntimeInitializeLoadType)
    public enum RuntimeInitializeLoadType
    {
        AfterSceneLoad = 0,
        BeforeSceneLoad = 1,
        AfterAssembliesLoaded = 2,
        BeforeSplashScreen = 3,
        SubsystemRegistration = 4,
    }

    // ref: Runtime/Export/Scripting/RuntimeInitializeOnLoadAttribute.cs (public class RuntimeInitializeOnLoadMethodAttribute : Scripting.PreserveAttribute)
    [AttributeUsage(AttributeTargets.Method, AllowMultiple = false)]
    public class RuntimeInitializeOnLoadMethodAttribute : Attribute
    {
        // ref: Runtime/Export/Scripting/RuntimeInitializeOnLoadAttribute.cs (public RuntimeInitializeOnLoadMethodAttribute(RuntimeInitializeLoadType loadType))
        public RuntimeInitializeOnLoadMethodAttribute(RuntimeInitializeLoadType loadType) { this.loadType = loadType; }
        // ref: Runtime/Export/Scripting/RuntimeInitializeOnLoadAttribute.cs (public RuntimeInitializeLoadType loadType)
        public RuntimeInitializeLoadType loadType { get; private set; }
    }

    // ref: Runtime/Export/Serialization/Serialization.cs (public sealed partial class SerializeField : Attribute)
    [AttributeUsage(AttributeTargets.Field)]
    public sealed partial class SerializeField : Attribute { }

    // ref: Runtime/Export/PropertyDrawer/PropertyAttribute.cs (public abstract class PropertyAttribute : Attribute)
    public abstract partial class PropertyAttribute : Attribute { }

    // ref: Runtime/Export/PropertyDrawer/PropertyAttribute.cs (public TooltipAttribute(string tooltip))
    [AttributeUsage(AttributeTargets.Field, Inherited = true, AllowMultiple = false)]
    public partial class TooltipAttribute : PropertyAttribute
    {
        public TooltipAttribute(string tooltip) { }
    }

    // ref: Runtime/Export/PropertyDrawer/PropertyAttribute.cs (public RangeAttribute(float min, float max))
    [AttributeUsage(AttributeTargets.Field, Inherited = true, AllowMultiple = false)]
    public sealed partial class RangeAttribute : PropertyAttribute
    {
        public RangeAttribute(float min, float max) { }
    }

    // ref: Runtime/Export/Scripting/Attributes.cs (public sealed class DisallowMultipleComponent : Attribute {})
    [AttributeUsage(AttributeTargets.Class)]
    public sealed partial class DisallowMultipleComponent : Attribute { }

    // ref: Runtime/Export/Scripting/Attributes.cs (public RequireComponent(Type requiredComponent))
    [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)]
    public sealed partial class RequireComponent : Attribute
    {
        public RequireComponent(Type requiredComponent) { }
    }

    // ref: Runtime/Export/Scripting/Attributes.cs (public AddComponentMenu(string menuName))
    [AttributeUsage(AttributeTargets.Class)]
    public sealed partial class AddComponentMenu : Attribute
    {
        public AddComponentMenu(string menuName) { }
    }

    // ref: Runtime/Export/Scripting/Attributes.cs (public DefaultExecutionOrder(int order))
    [AttributeUsage(AttributeTargets.Class)]
    public partial class DefaultExecutionOrder : Attribute
    {
        public DefaultExecutionOrder(int order) { Order = order; }
        internal int Order;
    }
}
