// The XR Interaction Toolkit grab hook (optional): when a hand grabs the item, a bruise is seeded
// at the item's surface point closest to the hand (ProduceItem.StartBruiseAt), as a squeeze
// would leave one. Its assembly (Ripe.XR) compiles only when com.unity.xr.interaction.toolkit
// 2.x or 3.x is installed (the RIPE_XRI define from versionDefines is its defineConstraint), so
// the package compiles without XRI. In XRI 3 the interactables moved to the ...Interactables
// namespace (RIPE_XRI3). Live ageing only: baked and frozen items ignore bruises.
#if RIPE_XRI
using UnityEngine;
using UnityEngine.XR.Interaction.Toolkit;
#if RIPE_XRI3
using UnityEngine.XR.Interaction.Toolkit.Interactables;
#endif

namespace Ripe.XR
{
    /// <summary>Seeds a bruise where the item is grabbed; adds an XRGrabInteractable if none.</summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("Ripe/Grab Bruise (XR Interaction Toolkit)")]
    public sealed class GrabBruise : MonoBehaviour
    {
        [Tooltip("Bruise radius on the surface, in metres.")]
        [SerializeField] float radius = ProduceItem.DefaultBruiseRadius;

        XRGrabInteractable _grab;
        ProduceItem _item;

        /// <summary>Grabs that seeded a bruise.</summary>
        public int Bruises { get; private set; }

        void Awake()
        {
            _item = GetComponent<ProduceItem>();
            _grab = GetComponent<XRGrabInteractable>();
            if (_grab == null) _grab = gameObject.AddComponent<XRGrabInteractable>();
        }

        void OnEnable() { _grab.selectEntered.AddListener(OnGrab); }

        void OnDisable() { _grab.selectEntered.RemoveListener(OnGrab); }

        void OnGrab(SelectEnterEventArgs args)
        {
            if (_item == null || args.interactorObject == null) return;
            if (_item.StartBruiseAt(args.interactorObject.transform.position, radius)) Bruises++;
        }
    }
}
#endif
