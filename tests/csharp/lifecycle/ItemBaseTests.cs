// An item's own base texture (ripe_bake_new_for_item, ripe_ageing_new_for_item): a Fuji whose
// growth joins its body at the calyx end (seed 18, deformity 1) bakes over its own base, which
// differs from the species' in its branch slot; the same seed at deformity 0 (no branch) gets the
// species' base; the live manager equals the bake;
// bad input (null or disposed preparation or mesh, another preset's mesh, a LOD 1 mesh) is
// refused: ArgumentNullException / ObjectDisposedException naming the parameter / type, or the
// library's error.
using System;
using NUnit.Framework;
using Ripe;
using Ripe.Native;

namespace Ripe.Tests.Lifecycle
{
    /// <summary>The native ageing a spawned item shows: its own manager, made from its LOD 0 as
    /// the spawn makes it (its spots land on its own skin, so a species' manager of its seed is
    /// not its texture).</summary>
    static class ItemAgeing
    {
        public static AgeingManager Manager(ProduceItem item, int size)
        {
            Preset preset = RipeSession.Builtin(item.PresetId);
            using (ProduceMesh lod0 = ProduceMesh.Generate(preset, item.Seed, item.Deformity))
                return new AgeingManager(RipeSession.Preparation(preset, size), lod0, item.Seed);
        }
    }

    [TestFixture]
    public unsafe class ItemBaseThroughTheNativeLayer
    {
        const int Size = 64;

        static byte[] Base(AgeingBake bake)
        {
            var b = new byte[4 * bake.Size * bake.Size];
            fixed (byte* p = b) bake.CopyBase(p, b.Length);
            return b;
        }

        [Test]
        public void AnItemWithABranchBakesOverItsOwnBaseAndLiveEqualsBaked()
        {
            using (Preset fuji = Preset.Builtin("fuji"))
            using (var prep = new AgeingPreparation(fuji, Size))
            using (ProduceMesh grown = ProduceMesh.Generate(fuji, 18, 1f))
            using (ProduceMesh plain = ProduceMesh.Generate(fuji, 18, 0f))
            using (AgeingBake shared = AgeingBake.Create(prep, 5))
            using (AgeingBake own = AgeingBake.Create(prep, grown, 5))
            using (AgeingBake flat = AgeingBake.Create(prep, plain, 5))
            using (var live = new AgeingManager(prep, grown, 5))
            {
                byte[] s = Base(shared), o = Base(own);
                int differ = 0;
                for (int i = 0; i < s.Length; i++) if (s[i] != o[i]) differ++;
                Assert.Greater(differ, 0, "the growth's slot is repainted");
                CollectionAssert.AreEqual(s, Base(flat), "no branch: the species' base");
                live.Seek(4.0);
                var a = new byte[4 * Size * Size];
                fixed (byte* p = a) live.CopyAlbedo(p, a.Length);
                byte[] b;
                ushort[] h;
                own.Composite(live.ShownDay, out b, out h);
                CollectionAssert.AreEqual(a, b, "live == baked on the item's own base");
            }
        }

        [Test]
        public void BadInputIsRefused()
        {
            using (Preset fuji = Preset.Builtin("fuji"))
            using (Preset granny = Preset.Builtin("granny_smith"))
            using (var prep = new AgeingPreparation(fuji, Size))
            using (ProduceMesh other = ProduceMesh.Generate(granny, 18, 1f))
            {
                // Null arguments: ArgumentNullException naming the parameter.
                var n = Assert.Throws<ArgumentNullException>(() => AgeingBake.Create(prep, (ProduceMesh)null, 5));
                Assert.AreEqual("mesh", n.ParamName);
                n = Assert.Throws<ArgumentNullException>(() => new AgeingManager(prep, (ProduceMesh)null, 5));
                Assert.AreEqual("mesh", n.ParamName);
                n = Assert.Throws<ArgumentNullException>(() => AgeingBake.Create((AgeingPreparation)null, other, 5));
                Assert.AreEqual("prep", n.ParamName);
                n = Assert.Throws<ArgumentNullException>(() => new AgeingManager((AgeingPreparation)null, other, 5));
                Assert.AreEqual("prep", n.ParamName);
                var e = Assert.Throws<RipeException>(() => AgeingBake.Create(prep, other, 5));
                Assert.AreEqual(RipeError.InvalidArgument, e.Error);
                StringAssert.Contains("preset", e.Message);
                e = Assert.Throws<RipeException>(() => new AgeingManager(prep, other, 5));
                Assert.AreEqual(RipeError.InvalidArgument, e.Error);
                using (ProduceMesh coarse = ProduceMesh.Generate(fuji, 18, 1f, 1))
                {
                    e = Assert.Throws<RipeException>(() => AgeingBake.Create(prep, coarse, 5));
                    Assert.AreEqual(RipeError.InvalidArgument, e.Error);
                    StringAssert.Contains("LOD 1", e.Message);
                    e = Assert.Throws<RipeException>(() => new AgeingManager(prep, coarse, 5));
                    Assert.AreEqual(RipeError.InvalidArgument, e.Error);
                }
                // Disposed arguments: ObjectDisposedException naming the disposed object's type,
                // as every wrapper's handle lease does.
                ProduceMesh gone = ProduceMesh.Generate(fuji, 18, 1f);
                gone.Dispose();
                var d = Assert.Throws<ObjectDisposedException>(() => AgeingBake.Create(prep, gone, 5));
                Assert.AreEqual("ProduceMesh", d.ObjectName);
                d = Assert.Throws<ObjectDisposedException>(() => new AgeingManager(prep, gone, 5));
                Assert.AreEqual("ProduceMesh", d.ObjectName);
                var closed = new AgeingPreparation(fuji, Size);
                closed.Dispose();
                d = Assert.Throws<ObjectDisposedException>(() => AgeingBake.Create(closed, other, 5));
                Assert.AreEqual("AgeingPreparation", d.ObjectName);
                d = Assert.Throws<ObjectDisposedException>(() => new AgeingManager(closed, other, 5));
                Assert.AreEqual("AgeingPreparation", d.ObjectName);
            }
        }
    }
}
