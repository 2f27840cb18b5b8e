//! The seed derivation of the Unity package (`Runtime/Native/SeedMix.cs`,
//! `Runtime/Layout/Core/SeedSequence.cs`) is bit for bit the Rust core's `rng::mix64` and
//! `rng::fnv1a`: the same literal vectors are asserted here and in the package's C# tests
//! (`Tests/Editor/SeedSequenceTests.cs`, `Tests/Runtime/ShelfPlannerTests.cs`). A change on
//! either side that breaks a study's seeds fails on both.

use ripe::stages::rng::{fnv1a, mix64};

/// SplitMix64's increment (C# `SeedMix.Golden`).
const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

#[test]
fn mix64_is_splitmix64_as_in_csharp() {
    // Vigna's splitmix64.c from state 0, and one step from the golden ratio.
    assert_eq!(mix64(0), 0xe220_a839_7b1d_cdaf);
    assert_eq!(mix64(GOLDEN), 0x6e78_9e6a_a1b9_65f4);
}

#[test]
fn fnv1a_matches_csharp_on_utf8_bytes() {
    assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
    assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
    assert_eq!(fnv1a("\u{e9}".as_bytes()), 0x0ac2_1707_b718_1e01);
}

#[test]
fn csharp_seed_sequence_and_slot_seed_from_the_rust_mix() {
    // SeedSequence.Derive(base, purpose, index) = Mix(Mix(base ^ Fnv1a64(purpose)) + Golden·(index + 1)).
    let derive = |base: u64, purpose: &str, index: u64| {
        mix64(mix64(base ^ fnv1a(purpose.as_bytes())).wrapping_add(GOLDEN.wrapping_mul(index + 1)))
    };
    assert_eq!(derive(42, "curator", 7), 0x868a_ea65_12b5_9773);
    // SeedMix.SlotSeed(study, slot) = Mix64(Mix64(study) ^ slot).
    let slot_seed = |study: u64, slot: u64| mix64(mix64(study) ^ slot);
    assert_eq!(slot_seed(99, 5), 0xb2b1_a8a6_e515_938d);
}
