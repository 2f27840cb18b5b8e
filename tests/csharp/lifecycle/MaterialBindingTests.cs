// Where an item's ageing inputs go (unity_package/Runtime/Unity/MaterialBinding.cs): on the item's
// own material, which URP's SRP Batcher keeps on the GPU as UnityPerMaterial, and never in a
// MaterialPropertyBlock (a renderer with one is not SRP-Batcher compatible). Spawned through the
// lifecycle stand-in in each ageing mode.
using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;

namespace Ripe.Tests.Lifecycle
{
    [TestFixture]
    public class MaterialBindingKeepsTheSrpBatcher
    {
        [SetUp] public void Clean() { Fixture.Player(); }

        [TestCase(AgeingMode.Live)]
        [TestCase(AgeingMode.Frozen)]
        [TestCase(AgeingMode.Baked)]
        public void AgeingInputsAreOnEachItemsOwnMaterial(AgeingMode mode)
        {
            ShelfSpawner s = Fixture.Spawner(2, 1, mode, 16);
            StandIn.Frame();
            Assert.AreEqual(2, s.Items.Count);
            var materials = new HashSet<Material>();
            foreach (ProduceItem item in s.Items)
            {
                MeshRenderer renderer = item.GetComponent<MeshRenderer>();
                Assert.IsFalse(renderer.HasPropertyBlock(), "no MaterialPropertyBlock: it would take the item out of the SRP Batcher");
                Material m = renderer.sharedMaterial;
                Assert.IsTrue(materials.Add(m), "each item has its own material (its textures and start day are per item)");
                Assert.AreSame(item.Surface.Albedo, m.GetTexture(AgeingSurface.AlbedoProperty), "albedo / base map on the material");
                Assert.Greater(m.GetFloat(AgeingSurface.HeightScaleProperty), 0f, "height full scale on the material");
                Assert.AreEqual(item.StartDay, m.GetFloat(AgeingSurface.StartDayProperty), "the item's start day on its material");
                if (mode == AgeingMode.Baked)
                {
                    Assert.IsNotNull(m.GetTexture(AgeingSurface.ArrivalProperty), "arrival days");
                    Assert.IsNotNull(m.GetTexture(AgeingSurface.DepartureProperty), "departure days");
                    Assert.IsNotNull(m.GetTexture(AgeingSurface.CoverageProperty), "coverage");
                    Assert.IsNotNull(m.GetTexture(AgeingSurface.RampProperty), "ramps");
                    Vector4 time = m.GetVector(AgeingSurface.TimeProperty);
                    Assert.LessOrEqual(time.x, time.z, "time axis: start day <= end day");
                    Assert.Greater(time.w, 0f, "time axis: layer count");
                }
                else
                {
                    Assert.AreSame(item.Surface.HeightMap, m.GetTexture(AgeingSurface.HeightProperty), "live height map on the material");
                }
            }
        }
    }
}
