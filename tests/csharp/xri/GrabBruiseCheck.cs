// The XR Interaction Toolkit hook through the stand-ins: an item with GrabBruise gets an
// XRGrabInteractable; a grab (selectEntered) by a hand at the item seeds one bruise in live mode.
using System;
using UnityEngine;
using UnityEngine.XR.Interaction.Toolkit;
using Ripe;
using Ripe.XR;

static class GrabBruiseCheck
{
    sealed class Hand : IXRSelectInteractor
    {
        public Transform transform { get; set; }
    }

    static int Main()
    {
        var clockGo = new GameObject("Clock");
        clockGo.AddComponent<AgeingClock>();
        var go = new GameObject("Apple");
        go.SetActive(false);
        ProduceItem item = go.AddComponent<ProduceItem>();
        string id = Preset.BuiltinIds()[0];
        item.Configure(id, 3, 0.2f, 0f, AgeingMode.Live);
        item.TextureSize = 32;
        foreach (string path in new[] { RipeSession.ProduceMaterial })
            StandIn.ResourceAssets[path] = new Material(StandIn.NewShader(path, false));
        item.Build();
        GrabBruise hook = go.AddComponent<GrabBruise>();
        go.SetActive(true);
        var grab = go.GetComponent<XRGrabInteractable>();
        if (grab == null) { Console.WriteLine("xri: no XRGrabInteractable added"); return 1; }
        var hand = new GameObject("Hand");
        hand.transform.position = item.transform.position + new Vector3(0.2f, 0f, 0f);
        grab.selectEntered.Invoke(new SelectEnterEventArgs { interactorObject = new Hand { transform = hand.transform } });
        Console.WriteLine("xri: a grab seeded " + hook.Bruises + " bruise(s)");
        return hook.Bruises == 1 ? 0 : 1;
    }
}
