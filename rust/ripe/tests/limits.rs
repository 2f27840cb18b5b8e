//! The caller's [`Limits`] reach every stage: a tight limit given to `generate_with_limits`,
//! `generate_batch_with_limits`, `AgeingManager::new_with_limits` and `Bake::new_with_limits` is
//! honoured (an [`Error::Limit`] / [`Error::Argument`] naming it, or spawning cut at it), where
//! the same call under the default limits succeeds.

use ripe::stages::shape::sample::nominal_skeleton;
use ripe::{AgeingManager, Bake, Error, Limits, Species, presets};

fn apple() -> Species {
    presets::builtin("granny_smith").unwrap()
}

#[test]
fn generate_honours_the_callers_triangle_and_cell_limits() {
    let s = apple();
    let v = ripe::generate_with_limits(&s, 3, 0.4, &Limits::default()).expect("default limits");
    assert!(v.lods[0].triangle_count() > 1000);
    assert_eq!(v, ripe::generate(&s, 3, 0.4).unwrap());

    let tight = Limits::default().with_max_triangles(1000);
    match ripe::generate_with_limits(&s, 3, 0.4, &tight) {
        Err(Error::Limit { what, limit, .. }) => {
            // The first stage over it says (mesh-a vertices or triangles, mesh-b triangles).
            assert_eq!(limit, 1000, "{what}");
            assert!(what.starts_with("mesh-"), "{what}");
        }
        other => panic!("max_triangles 1000 not honoured: {other:?}"),
    }
    let few_cells = Limits::default().with_max_grid_cells(5000);
    match ripe::generate_with_limits(&s, 3, 0.4, &few_cells) {
        Err(Error::Limit { what, limit, .. }) => {
            assert_eq!(limit, 5000, "{what}");
            assert!(what.contains("cells"), "{what}");
        }
        other => panic!("max_grid_cells 5000 not honoured: {other:?}"),
    }
    // The batch passes them on to every item.
    let r = ripe::generate_batch_with_limits(&s, &[(1, 0.0), (2, 0.5)], 2, &tight, &|_, _| true);
    assert!(matches!(r, Err(Error::Limit { limit: 1000, .. })), "{r:?}");
}

#[test]
fn generate_stops_spawning_at_the_callers_node_limit() {
    let s = presets::builtin("carrot").unwrap();
    let preset_nodes = nominal_skeleton(&s.shape).unwrap().nodes.len();
    let spawning = (0..40)
        .map(|seed| (seed, ripe::generate(&s, seed, 1.0).unwrap()))
        .find(|(_, v)| v.spawned_nodes > 0);
    let (seed, v) = spawning.expect("a misshapen carrot spawns within 40 seeds");
    // Malformations (a multi-legged carrot) add skeleton nodes before spawning: a limit below
    // the malformed skeleton is an error naming the nodes; the smallest limit that holds it
    // leaves no room to spawn.
    let mut cut = None;
    for max_nodes in preset_nodes..=256 {
        let room = Limits::default().with_max_nodes(max_nodes);
        match ripe::generate_with_limits(&s, seed, 1.0, &room) {
            Ok(c) => {
                cut = Some((max_nodes, c));
                break;
            }
            Err(Error::Limit { what, limit, .. }) => {
                assert_eq!(what, "skeleton nodes");
                assert_eq!(limit, max_nodes as u64);
            }
            Err(e) => panic!("max_nodes {max_nodes}: {e}"),
        }
    }
    let (max_nodes, cut) = cut.expect("a node limit of 256 holds the malformed carrot");
    assert_eq!(
        cut.spawned_nodes, 0,
        "max_nodes {max_nodes} (spawned {} without the limit)",
        v.spawned_nodes
    );
    assert_ne!(cut.lods[0], v.lods[0]);
}

#[test]
fn ageing_honours_the_callers_texture_limit() {
    let s = presets::builtin("banana").unwrap();
    let small = Limits::default().with_max_texture_size(64);
    assert!(AgeingManager::new(&s, 1, 128).is_ok());
    assert!(AgeingManager::new_with_limits(&s, 1, 64, &small).is_ok());
    for r in [
        AgeingManager::new_with_limits(&s, 1, 128, &small).map(|_| ()),
        Bake::new_with_limits(&s, 1, 128, &small).map(|_| ()),
    ] {
        match r {
            Err(Error::Argument { name, message }) => {
                assert_eq!(name, "size");
                assert!(message.contains("64"), "{message}");
            }
            other => panic!("max_texture_size 64 not honoured: {other:?}"),
        }
    }
    // Under the same limits the live manager and the bake still agree byte for byte.
    let mut m = AgeingManager::new_with_limits(&s, 1, 64, &small).unwrap();
    let b = Bake::new_with_limits(&s, 1, 64, &small).unwrap();
    let t = 0.5 * (m.start_time() + m.end_time());
    m.seek(t).unwrap();
    let (mut albedo, mut height) = (vec![0u8; 4 * 64 * 64], vec![0u16; 64 * 64]);
    b.composite(t, &mut albedo, &mut height).unwrap();
    assert!(albedo == m.albedo() && height == m.height());
}
