using System.Collections.Generic;
using NUnit.Framework;
using Ripe.Layout;

namespace Ripe.Tests.Editor
{
    [TestFixture]
    public class SeedSequenceTests
    {
        [Test]
        public void SplitMixMatchesTheReferenceOutput()
        {
            // The reference SplitMix64 (Vigna's splitmix64.c) seeded with 0 yields these first
            // outputs; Mix(x) is one step from state x.
            Assert.AreEqual(0xe220a8397b1dcdafUL, SeedSequence.Mix(0));
            Assert.AreEqual(0x6e789e6aa1b965f4UL, SeedSequence.Mix(0x9E3779B97F4A7C15UL));
        }

        [Test]
        public void Fnv1aMatchesKnownValues()
        {
            Assert.AreEqual(0xcbf29ce484222325UL, SeedSequence.Fnv1a64(""));
            Assert.AreEqual(0xaf63dc4c8601ec8cUL, SeedSequence.Fnv1a64("a"));
            // UTF-8 bytes (C3 A9), not UTF-16 code units, for text beyond ASCII.
            Assert.AreEqual(0x0ac21707b7181e01UL, SeedSequence.Fnv1a64("\u00e9"));
        }

        [Test]
        public void SeedsAreStableDistinctAndPurposeBound()
        {
            var seen = new HashSet<ulong>();
            for (ulong i = 0; i < 1000; i++)
                Assert.IsTrue(seen.Add(SeedSequence.Derive(42, "curator", i)));
            Assert.AreEqual(SeedSequence.Derive(42, "curator", 7), SeedSequence.Derive(42, "curator", 7));
            // Pinned: Mix(Mix(42 ^ Fnv1a64("curator")) + golden * 8), computed outside C#; the Rust
            // core asserts the same literal from rng::mix64 (rust/ripe/tests/seed_vectors.rs).
            Assert.AreEqual(0x868aea6512b59773UL, SeedSequence.Derive(42, "curator", 7));
            Assert.AreNotEqual(SeedSequence.Derive(42, "curator", 7), SeedSequence.Derive(42, "spawner", 7));
            Assert.AreNotEqual(SeedSequence.Derive(42, "curator", 7), SeedSequence.Derive(43, "curator", 7));
        }
    }
}
