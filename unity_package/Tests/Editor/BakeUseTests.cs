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
        public void ABakeWithTheOldRampLayoutKeepsTheMeshAndMakesTheMapsNatively()
        {
            // Bakes made before the part regions' layers have 8 ramp rows; the shaders read 24.
            var f = Full();
            f.RampRows = 8;
            var d = BakeUsePolicy.Decide(f, true);
            Assert.AreEqual(BakeUse.BakedMesh, d.Use);
            StringAssert.Contains("8 rows", d.Reason);
            StringAssert.Contains("bake the layout again", d.Reason);
            f.RampRows = BakedTextures.RampRows;
            Assert.AreEqual(BakeUse.BakedMeshAndMaps, BakeUsePolicy.Decide(f, true).Use);
            Assert.AreEqual(24, BakedTextures.RampRows, "3 regions × 4 channels × 2 rows");
        }

        [Test]
        public void ABakeFromAnotherRipeIsUsedWithANote()
        {
            var f = Full();
            f.OutputVersion = "00112233aabbccdd";
            var same = BakeUsePolicy.Decide(f, true, "00112233aabbccdd");
            Assert.AreEqual(BakeUse.BakedMeshAndMaps, same.Use);
            Assert.IsNull(same.Note, "same output version: nothing to say");
            var other = BakeUsePolicy.Decide(f, true, "ffffffffffffffff");
            Assert.AreEqual(BakeUse.BakedMeshAndMaps, other.Use, "the saved stimulus is still shown");
            StringAssert.Contains("output version 00112233aabbccdd (this library's is ffffffffffffffff)", other.Note);
            f.OutputVersion = "";
            StringAssert.Contains("did not record its output version", BakeUsePolicy.Decide(f, false, "ffffffffffffffff").Note);
            Assert.IsNull(BakeUsePolicy.Decide(f, true).Note, "no library version given: no judgement");
            Assert.IsNull(BakeUsePolicy.Decide(new BakeFacts(), true, "ffffffffffffffff").Note, "generated: no bake to judge");
            var r = new BakeUseReport();
            r.Add(4, other);
            Assert.IsTrue(r.HasFallbacks);
            Assert.AreEqual(1, r.Baked);
            StringAssert.Contains("slot 4: baked by a Ripe with output version 00112233aabbccdd", r.Message("shelf"));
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
