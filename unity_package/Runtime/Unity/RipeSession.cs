// What the package shares across a session: built-in presets, each species' ageing preparation
// (made once per species and texture size, used by every item of it), and the package's
// materials (loaded from Runtime/Resources, so a player build keeps their shaders).
//
// Lifetime: static state is cleared at RuntimeInitializeLoadType.SubsystemRegistration, so
// entering play mode with domain reload off starts clean; native handles are released when the
// application quits (Application.quitting, also on leaving play mode in the editor) and when the
// domain unloads (AppDomain.DomainUnload, a script reload in the editor).

using System.Collections.Generic;
using UnityEngine;

namespace Ripe
{
    /// <summary>The session's shared native objects and materials.</summary>
    public static class RipeSession
    {
        /// <summary>Resources path of the built-in pipeline's live/frozen material.</summary>
        public const string ProduceMaterial = "Ripe/RipeProduce";
        /// <summary>Resources path of the built-in pipeline's baked material.</summary>
        public const string ProduceBakedMaterial = "Ripe/RipeProduceBaked";
        /// <summary>Resources path of URP's live/frozen material.</summary>
        public const string ProduceUrpMaterial = "Ripe/RipeProduceURP";
        /// <summary>Resources path of URP's baked material.</summary>
        public const string ProduceBakedUrpMaterial = "Ripe/RipeProduceBakedURP";

        static readonly Dictionary<string, Preset> s_Presets = new Dictionary<string, Preset>();
        static readonly Dictionary<string, AgeingPreparation> s_Preparations = new Dictionary<string, AgeingPreparation>();
        static readonly Dictionary<string, Material> s_FoundInEditor = new Dictionary<string, Material>();
        static bool s_Hooked;

        /// <summary>Preparations made so far in this session (each species and size once).</summary>
        public static int PreparationCount { get { return s_Preparations.Count; } }

        /// <summary>The session's instance of a built-in preset (loaded once).</summary>
        public static Preset Builtin(string id)
        {
            Hook();
            Preset p;
            if (!s_Presets.TryGetValue(id, out p))
            {
                p = Preset.Builtin(id);
                s_Presets[id] = p;
            }
            return p;
        }

        /// <summary>The shared ageing preparation of <paramref name="preset"/> (by content hash) at
        /// <paramref name="size"/>² texels, made on first use; the session owns it.</summary>
        public static AgeingPreparation Preparation(Preset preset, int size)
        {
            if (preset == null) throw new System.ArgumentNullException("preset");
            Hook();
            string key = preset.Hash + "@" + size;
            AgeingPreparation prep;
            if (!s_Preparations.TryGetValue(key, out prep))
            {
                prep = new AgeingPreparation(preset, size);
                s_Preparations[key] = prep;
            }
            return prep;
        }

        /// <summary>The package's material for an ageing mode and the active pipeline, from
        /// Runtime/Resources (always in a player build, with its shader); items copy it. In the
        /// editor a missing asset falls back to Shader.Find.</summary>
        public static Material MaterialFor(AgeingMode mode, bool urp)
        {
            bool baked = mode == AgeingMode.Baked || mode == AgeingMode.Hybrid;
            string path = baked ? (urp ? ProduceBakedUrpMaterial : ProduceBakedMaterial) : (urp ? ProduceUrpMaterial : ProduceMaterial);
            Material m = Resources.Load<Material>(path);
            if (m != null) return m;
            string shader = baked ? (urp ? "Ripe/URP/Produce Baked" : "Ripe/Produce Baked") : (urp ? "Ripe/URP/Produce" : "Ripe/Produce");
            if (s_FoundInEditor.TryGetValue(shader, out m) && m != null) return m;
            Shader s = Application.isEditor ? Shader.Find(shader) : null;
            if (s == null)
                throw new System.InvalidOperationException("the material Resources/" + path + " (shader '" + shader + "') is missing from the package: reinstall it, or give the item a material template");
            m = new Material(s) { name = shader };
            s_FoundInEditor[shader] = m;
            return m;
        }

        /// <summary>Releases every shared native object (presets, preparations). Items keep their own.</summary>
        public static void ReleaseAll()
        {
            foreach (AgeingPreparation p in s_Preparations.Values) p.Dispose();
            s_Preparations.Clear();
            foreach (Preset p in s_Presets.Values) p.Dispose();
            s_Presets.Clear();
        }

        static void Hook()
        {
            if (s_Hooked) return;
            s_Hooked = true;
            Application.quitting += ReleaseAll;
            System.AppDomain.CurrentDomain.DomainUnload += (sender, e) => ReleaseAll();
        }

        // Play mode without a domain reload keeps statics: start every session clean.
        [RuntimeInitializeOnLoadMethod(RuntimeInitializeLoadType.SubsystemRegistration)]
        static void ResetStatics()
        {
            ReleaseAll();
            TileUpload.Reset();
            ProduceItem.ResetStatics();
            AgeingClock.ResetStatics();
        }
    }
}
