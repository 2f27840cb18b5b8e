//! An item's own landing (`PreparedAgeing::item_skin`): its live run equals its bake at every
//! time, a session's seeds over its bake equal the same seeds in its live manager (their
//! children land on the item's skin in both), the species-level constructors give the same
//! bytes as the prepared ones, and a species' run (no mesh) is untouched by it.

use std::sync::Arc;

use ripe::presets;
use ripe::stages::ageing::grid::{CAP_INDEX, Grid, NO_CHART};
use ripe::stages::ageing::{Bake, Manager, Prepared, Session};

const SIZE: u32 = 64;

type Snap = (Vec<u8>, Vec<u16>, Vec<u8>);

fn live(m: &Manager) -> Snap {
    (
        m.albedo().to_vec(),
        m.height().to_vec(),
        m.defect_mask().to_vec(),
    )
}

fn shown(s: &Session) -> Snap {
    let n = (SIZE * SIZE) as usize;
    let mut out = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
    s.render(&mut out.0, &mut out.1, &mut out.2).unwrap();
    out
}

fn baked(b: &Bake, t: f32) -> Snap {
    let n = (SIZE * SIZE) as usize;
    let mut out = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
    b.composite_threads(t, &mut out.0, &mut out.1, Some(&mut out.2), 1)
        .unwrap();
    out
}

/// Granny Smith growth s25 at deformity 1: a growth in slot 1, blotches that emit children
/// and pass into pits.
fn item() -> (ripe::Species, ripe::Variant, Arc<Prepared>) {
    let sp = presets::builtin("granny_smith_growth").unwrap();
    let v = ripe::generate(&sp, 25, 1.0).unwrap();
    let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
    let prep = Prepared::new(&sp.ageing, &metric, &ripe::Limits::default()).unwrap();
    (sp, v, prep)
}

#[test]
fn an_items_live_run_equals_its_bake_and_its_session() {
    let (sp, v, prep) = item();
    let skin = prep.item_skin(&v.lods[0]).unwrap();
    assert!(
        skin.landing.branch_share() > 0.1,
        "{}",
        skin.landing.branch_share()
    );
    let bake = Arc::new(Bake::from_prepared_for_item(&prep, 9, &skin).unwrap());
    assert!(Arc::ptr_eq(bake.landing().unwrap(), &skin.landing));
    let mut m = Manager::from_prepared_for_item(&prep, 9, &skin).unwrap();
    for t in [0.0f32, 4.0, 11.3, 30.0] {
        m.seek(t).unwrap();
        assert_eq!(live(&m), baked(&bake, m.sim_time()), "day {t}");
    }
    // Seeds on the growth and on the body, in a session over the bake and in the live manager
    // (blotches emit children there, which land on the item's skin only).
    let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
    let grid = Grid::new(&metric).unwrap();
    let on_growth = (0..grid.len())
        .find(|&i| {
            let c = grid.chart[i];
            c != NO_CHART && (1..CAP_INDEX).contains(&usize::from(c)) && skin.landing.contains(i)
        })
        .unwrap();
    let uv = |i: usize| {
        let s = SIZE as usize;
        (
            ((i % s) as f32 + 0.5) / SIZE as f32,
            ((i / s) as f32 + 0.5) / SIZE as f32,
        )
    };
    let events = [(2.0f32, uv(on_growth)), (5.0, (0.4, 0.5))];
    let mut m = Manager::from_prepared_for_item(&prep, 9, &skin).unwrap();
    let mut s = Session::new(Arc::clone(&bake)).unwrap();
    let mut next = 0;
    for t in [1.0f32, 2.0, 3.5, 5.0, 9.0, 20.0] {
        while next < events.len() && events[next].0 <= t {
            let (at, (u, v)) = events[next];
            m.seek(at).unwrap();
            s.seek(at).unwrap();
            m.seed_particles("blotch", u, v, 0.004).unwrap();
            s.seed_particles("blotch", u, v, 0.004).unwrap();
            next += 1;
        }
        m.seek(t).unwrap();
        s.seek(t).unwrap();
        assert_eq!(live(&m), shown(&s), "session at day {t}");
    }
    // Back again: the replay is the same.
    m.seek(3.0).unwrap();
    s.seek(3.0).unwrap();
    assert_eq!(live(&m), shown(&s), "session after a seek back");
    // The species-level constructors: the same bytes.
    let b2 = Bake::new_for_item(&sp, 9, SIZE, &v.lods[0]).unwrap();
    let mut m2 = Manager::new_for_item(&sp, 9, SIZE, &v.lods[0]).unwrap();
    m2.seek(11.3).unwrap();
    assert_eq!(baked(&b2, 11.3), baked(&bake, 11.3));
    assert_eq!(live(&m2), baked(&bake, m2.sim_time()));
}

#[test]
fn a_species_run_lands_apart_from_any_item() {
    // No mesh, no landing: a species' bake is `Bake::from_prepared`'s, and an item's own
    // landing moves its spots (even a branch-less item's: it lands on its own skin by the
    // mesh's area, not on every owned texel by the species' metric).
    let (sp, _, prep) = item();
    let plain = ripe::generate(&sp, 25, 0.0).unwrap();
    let skin = prep.item_skin(&plain.lods[0]).unwrap();
    assert_eq!(skin.landing.branch_share(), 0.0);
    assert!(std::ptr::eq(&*skin.base, prep.base()));
    let species = Bake::from_prepared(&prep, 9).unwrap();
    assert!(species.landing().is_none());
    assert_eq!(
        baked(&species, 20.0),
        baked(&Bake::new(&sp, 9, SIZE).unwrap(), 20.0)
    );
    let own = Bake::from_prepared_for_item(&prep, 9, &skin).unwrap();
    assert_ne!(baked(&species, 20.0), baked(&own, 20.0));
    // Only owned texels are the item's: none outside every chart.
    let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
    let grid = Grid::new(&metric).unwrap();
    let mut texels = 0;
    for i in 0..grid.len() {
        if skin.landing.contains(i) {
            texels += 1;
            assert!(grid.is_owned(i), "texel {i} is not owned");
        }
    }
    assert_eq!(texels, skin.landing.texels());
    assert!(!skin.landing.contains(grid.len()));
}
