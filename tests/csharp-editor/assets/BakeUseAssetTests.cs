// A layout's bake as ShelfSpawner reads it at start-up (BakedVariant.FactsOf, then BakeUsePolicy),
// on Mono against the UnityEngine stand-in. The stand-in cannot make a Mesh or Texture2D, so these
// cover the fall-backs: a bake whose assets are gone, a bake of another stimulus, no bake.
using System.Collections.Generic;
using NUnit.Framework;
using Ripe.Layout;
using UnityEngine;

namespace Ripe.Tests.Assets
{
    [TestFixture]
    public class BakeUseAssetTests
    {
        const string Hash = "a1b2c3d4e5f60718293a4b5c6d7e8f90a1b2c3d4e5f60718293a4b5c6d7e8f90";

        [Test]
        public void ABakeWithoutItsAssetsIsFoundButGenerated()
        {
            var layout = new ShelfLayout();
            layout.Model.Assign(0, new StimulusSpec("apple", Hash, 9, 0.5f), 3f);
            layout.Model.Assign(1, new StimulusSpec("apple", Hash, 9, 0.75f), 0f);
            // As RuntimeVariantSource records a bake made without maps: a time axis, no textures.
            var bake = new BakedVariant { PresetHash = Hash, Seed = 9, Deformity = 0.5f, Time = new Vector4(0f, 1f, 20f, 2f) };
            layout.SetBaked(new List<BakedVariant> { bake }, layout.ComputeHash());

            BakeFacts found = BakedVariant.FactsOf(layout.FindBaked(layout.Model.Get(0)));
            Assert.IsTrue(found.Found);
            Assert.IsFalse(found.HasMesh || found.HasAlbedo || found.HasArrival || found.HasDeparture || found.HasCoverage || found.HasRamps);
            BakeDecision d = BakeUsePolicy.Decide(found, true);
            Assert.AreEqual(BakeUse.Generate, d.Use);
            StringAssert.Contains("mesh asset is missing", d.Reason);

            BakeFacts other = BakedVariant.FactsOf(layout.FindBaked(layout.Model.Get(1)));
            Assert.IsFalse(other.Found, "another deformity is another stimulus");
            Assert.AreEqual(BakeUse.Generate, BakeUsePolicy.Decide(other, false).Use);
            Assert.IsFalse(BakedVariant.FactsOf(null).Found);
        }
    }
}
