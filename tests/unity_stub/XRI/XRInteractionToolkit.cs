// Stand-in of the XR Interaction Toolkit members Ripe.XR uses (com.unity.xr.interaction.toolkit
// 2.x, Runtime/Interaction/...: XRGrabInteractable, XRBaseInteractable.selectEntered,
// SelectEnterEventArgs.interactorObject, IXRSelectInteractor, IXRInteractor.transform), compiled
// only to check that GrabBruise.cs compiles with RIPE_XRI (2.x) and RIPE_XRI3 (3.x namespaces).
using System;
using System.Collections.Generic;

namespace UnityEngine.Events
{
    // UnityEngine.CoreModule: Runtime/Export/UnityEvent/UnityEvent/UnityEvent_1.cs (public class UnityEvent<T0> : UnityEventBase)
    public class UnityEvent<T0>
    {
        readonly List<Action<T0>> m_Calls = new List<Action<T0>>();
        // (public void AddListener(UnityAction<T0> call))
        public void AddListener(UnityAction<T0> call) { m_Calls.Add(new Action<T0>(call)); }
        // (public void RemoveListener(UnityAction<T0> call))
        public void RemoveListener(UnityAction<T0> call) { }
        // (public void Invoke(T0 arg0))
        public void Invoke(T0 arg0) { foreach (var c in m_Calls) c(arg0); }
    }

    // Runtime/Export/UnityEvent/UnityEvent.cs (public delegate void UnityAction<T0>(T0 arg0))
    public delegate void UnityAction<T0>(T0 arg0);
}

namespace UnityEngine.XR.Interaction.Toolkit
{
    // Runtime/Interaction/Interactors/IXRInteractor.cs (Transform transform { get; })
    public interface IXRInteractor { Transform transform { get; } }
    // Runtime/Interaction/Interactors/IXRSelectInteractor.cs
    public interface IXRSelectInteractor : IXRInteractor { }
    // Runtime/Interaction/Events/InteractionEvents.cs (public class SelectEnterEventArgs : BaseInteractionEventArgs; public new IXRSelectInteractor interactorObject)
    public class SelectEnterEventArgs { public IXRSelectInteractor interactorObject { get; set; } }
    // Runtime/Interaction/Events/InteractionEvents.cs (public sealed class SelectEnterEvent : UnityEvent<SelectEnterEventArgs>)
    public sealed class SelectEnterEvent : UnityEngine.Events.UnityEvent<SelectEnterEventArgs> { }
}

#if XRI3_NAMESPACES
namespace UnityEngine.XR.Interaction.Toolkit.Interactables
#else
namespace UnityEngine.XR.Interaction.Toolkit
#endif
{
    // Runtime/Interaction/Interactables/XRBaseInteractable.cs (public SelectEnterEvent selectEntered)
    public abstract class XRBaseInteractable : MonoBehaviour { public UnityEngine.XR.Interaction.Toolkit.SelectEnterEvent selectEntered { get; } = new UnityEngine.XR.Interaction.Toolkit.SelectEnterEvent(); }
    // Runtime/Interaction/Interactables/XRGrabInteractable.cs (public class XRGrabInteractable : XRBaseInteractable)
    public class XRGrabInteractable : XRBaseInteractable { }
}
