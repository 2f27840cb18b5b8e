// How an item's ageing inputs reach its shader: on the item's own material, never in a
// MaterialPropertyBlock. A renderer with a property block is not SRP-Batcher compatible (URP then
// sets every draw up again); with the values on the material, every item that uses the same shader
// variant goes through the SRP Batcher, which keeps each material's UnityPerMaterial buffer on the
// GPU and only rebinds it. The built-in pipeline draws the same either way. Per-item values (the
// start day, the bake's time axis) are therefore per material: a material may be shared only by
// items that show the same bake from the same start day (ProduceItem makes one per item).
// Documentation~/shaders.md lists the properties.

using UnityEngine;

namespace Ripe
{
    /// <summary>Sets an item's ageing textures and values on its renderers' materials.</summary>
    static class MaterialBinding
    {
        /// <summary>Live and frozen ageing: the albedo and height maps the native manager writes.</summary>
        public static void Live(Renderer[] renderers, Texture albedo, Texture height, float heightScaleMm, float startDay)
        {
            foreach (Material m in Materials(renderers))
            {
                m.SetTexture(AgeingSurface.AlbedoProperty, albedo);
                m.SetTexture(AgeingSurface.HeightProperty, height);
                m.SetFloat(AgeingSurface.HeightScaleProperty, heightScaleMm);
                m.SetFloat(AgeingSurface.StartDayProperty, startDay);
            }
        }

        /// <summary>Baked ageing: base, arrival, departure, coverage and ramp maps, the time axis, the ramp
        /// lengths and the item's start day.</summary>
        public static void Baked(Renderer[] renderers, Texture albedo, Texture arrival, Texture departure, Texture coverage, Texture ramps,
            Vector4 time, Vector4 rampDays, float heightScaleMm, float startDay)
        {
            foreach (Material m in Materials(renderers))
            {
                m.SetTexture(AgeingSurface.AlbedoProperty, albedo);
                m.SetTexture(AgeingSurface.ArrivalProperty, arrival);
                m.SetTexture(AgeingSurface.DepartureProperty, departure);
                m.SetTexture(AgeingSurface.CoverageProperty, coverage);
                m.SetTexture(AgeingSurface.RampProperty, ramps);
                m.SetVector(AgeingSurface.TimeProperty, time);
                m.SetVector(AgeingSurface.RampDaysProperty, rampDays);
                m.SetFloat(AgeingSurface.HeightScaleProperty, heightScaleMm);
                m.SetFloat(AgeingSurface.StartDayProperty, startDay);
            }
        }

        /// <summary>Hybrid ageing: the session overlay over the bake (albedo, height, tile mask).</summary>
        public static void SessionOverlay(Renderer[] renderers, Texture albedo, Texture height, Texture mask)
        {
            foreach (Material m in Materials(renderers))
            {
                m.SetTexture(AgeingSurface.SessionAlbedoProperty, albedo);
                m.SetTexture(AgeingSurface.SessionHeightProperty, height);
                m.SetTexture(AgeingSurface.SessionMaskProperty, mask);
            }
        }

        /// <summary>Baked ageing: the skin's relief before any ageing (pores, lenticels, rings),
        /// where the baked composite's height starts (RipeAgeing.hlsl reads _RipeHeight in both modes).</summary>
        public static void BakedRelief(Renderer[] renderers, Texture height)
        {
            foreach (Material m in Materials(renderers)) m.SetTexture(AgeingSurface.HeightProperty, height);
        }

        // Each distinct shared material once (an item's LOD renderers share one).
        static System.Collections.Generic.List<Material> Materials(Renderer[] renderers)
        {
            if (renderers == null) throw new System.ArgumentNullException("renderers");
            var list = new System.Collections.Generic.List<Material>();
            for (int i = 0; i < renderers.Length; i++)
            {
                Renderer r = renderers[i];
                if (r == null) throw new System.ArgumentException("renderers[" + i + "] is null (destroyed?)", "renderers");
                Material m = r.sharedMaterial;
                if (m == null) throw new System.ArgumentException("renderers[" + i + "] (" + r.name + ") has no material: the item's material is where its ageing values go", "renderers");
                if (!list.Contains(m)) list.Add(m);
            }
            return list;
        }
    }
}
