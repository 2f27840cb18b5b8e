using NUnit.Framework;
using Ripe.Layout;

namespace Ripe.Tests.Editor
{
    [TestFixture]
    public class BakeUseTests
    {
        static BakeFacts Full()
        {
            return new BakeFacts { Found = true, HasMesh = true, HasAlbedo = true, HasArrival = true, HasDeparture = true, HasCoverage = true, HasRamps = true };
        }

        [Test]
        public void AFullBakeIsUsedWholeInBakedMode()
        {
            var d = BakeUsePolicy.Decide(Full(), true);
            Assert.AreEqual(BakeUse.BakedMeshAndMaps, d.Use);
            Assert.IsNull(d.Reason);
        }

        [Test]
        public void NoBakeOrNoMeshGenerates()
        {
            var none = BakeUsePolicy.Decide(new BakeFacts(), true);
            Assert.AreEqual(BakeUse.Generate, none.Use);
            StringAssert.Contains("no bake of this stimulus", none.Reason);
            var f = Full();
            f.HasMesh = false;
            var noMesh = BakeUsePolicy.Decide(f, false);
            Assert.AreEqual(BakeUse.Generate, noMesh.Use);
            StringAssert.Contains("mesh asset is missing", noMesh.Reason);
        }

        [Test]
        public void LiveOrFrozenModeUsesOnlyTheMeshAndSaysNothing()
        {
            var d = BakeUsePolicy.Decide(Full(), false);
            Assert.AreEqual(BakeUse.BakedMesh, d.Use);
            Assert.IsNull(d.Reason);
        }

        [Test]
        public void ABakeWithoutMapsKeepsTheMeshAndMakesTheMapsNatively()
        {
            // A bake made without maps (ArrivalPath == null) has a time axis but no textures.
            foreach (int missing in new[] { 0, 1, 2, 3, 4 })
            {
                var f = Full();
                if (missing == 0) f.HasArrival = false;
                if (missing == 1) f.HasDeparture = false;
                if (missing == 2) f.HasRamps = false;
                if (missing == 3) f.HasAlbedo = false;
                if (missing == 4) f.HasCoverage = false;
                var d = BakeUsePolicy.Decide(f, true);
                Assert.AreEqual(BakeUse.BakedMesh, d.Use, "missing " + missing);
                Assert.IsNotNull(d.Reason, "missing " + missing);
            }
        }

        [Test]
        public void TheReportGroupsSlotsByReasonInOrder()
        {
            var r = new BakeUseReport();
            r.Add(0, BakeUsePolicy.Decide(Full(), true));
            Assert.IsFalse(r.HasFallbacks);
            Assert.IsNull(r.Message("shelf"));
            r.Add(7, BakeUsePolicy.Decide(new BakeFacts(), true));
            r.Add(3, BakeUsePolicy.Decide(new BakeFacts(), true));
            var f = Full();
            f.HasArrival = false;
            r.Add(5, BakeUsePolicy.Decide(f, true));
            Assert.IsTrue(r.HasFallbacks);
            Assert.AreEqual(1, r.Baked);
            Assert.AreEqual(1, r.MeshOnly);
            Assert.AreEqual(2, r.Generated);
            string m = r.Message("shelf");
            StringAssert.StartsWith("Ripe: layout 'shelf': 1 slot(s) from the bake, 1 with a baked mesh and native ageing, 2 generated", m);
            StringAssert.Contains("slots 3, 7: no bake of this stimulus", m);
            StringAssert.Contains("slot 5: the bake has no ageing maps", m);
        }
    }
}
