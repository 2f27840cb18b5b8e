//! # The p-system manager (paper §III-B, Fig. 6; §III-B1 "Implementation details")
//!
//! Holds the start time, end time and time step; advances in fixed simulation steps whatever
//! the frame's `dt`; in each step runs every p-system (sources of transitions before their
//! targets) through the paper's order: emission (where and how many, then emit), propagation,
//! maturation and transitions; then blends the p-systems over the base texture
//! ([`super::composite`]) for the texels the step touched: newly covered or departed ones and the
//! maturing band (texels younger than their ramp). The displayed state is the one at the last
//! completed step, [`Manager::sim_time`].
//!
//! Runtime seeds ([`Manager::seed_particles`]) start particles in the item's *session* group
//! ([`super::group`]): the same p-systems with their own random streams, blended as extra layers
//! over the scheduled ones, so a seed never changes the scheduled ageing (the bake) and
//! [`super::Session`] can add the same history to a bake tile by tile, byte for byte.
//!
//! Seeking forwards steps; seeking backwards resets to the start and replays, applying the
//! recorded runtime seeds after the same steps as before, so a seek to `t` always equals stepping
//! to `t`.
//!
//! **Dirty rectangles, one per chart.** The texels a step rewrites are gathered per atlas chart
//! ([`Manager::take_dirty_rects`]): a change near a cap cut also rewrites the twin texels of the
//! cap beside it, and one rectangle around both would span the atlas between the two charts.
//! A chart that wraps around in `x` (the band's u seam at 0 / 1) keeps a bound for each half of
//! its columns: a change on the seam touches both ends of its row, and is reported as its two
//! sides, not as a rectangle the chart's width; halves that meet give one rectangle.

use std::sync::Arc;

use crate::atlas::SurfaceMetric;
use crate::{Error, Limits, Result, Species};

use super::composite::{self, LayerView};
use super::emission::Landing;
use super::grid::Grid;
use super::group::{Group, SeedEvent};
use super::maturation::Ramp;
use super::spec::AgeingSpec;

/// Smallest texture edge accepted.
pub const MIN_TEXTURE_SIZE: u32 = 8;
/// Largest seeding radius, in metres.
pub const MAX_SEED_RADIUS_M: f32 = 0.1;
/// A frame that advances more steps than this composites the whole texture once at the end
/// instead of the touched texels after every step (same bytes either way).
pub const LIVE_RENDER_MAX_STEPS: u64 = 8;

/// Keys the fronts' roughness noise of p-system `k`: `mix64(mix64(k) ^ ROUGH_NOISE_SALT)`.
/// The key is the p-system's position in its species' list, not the item's seed (every item of
/// a species shares the noise) and not the species: p-system `k` of two species shares one
/// noise lattice, though not its pattern on the fruit, since the texel positions it is sampled
/// at differ with the species' surface.
const ROUGH_NOISE_SALT: u64 = 0x726f_7567_686e;

/// Bounds of a chart without rewritten texels.
const NO_DIRTY: [u32; 4] = [u32::MAX, u32::MAX, 0, 0];

/// A texel rectangle: columns `x..x + w`, rows `y..y + h` (row 0 = atlas `v = 0`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rect {
    /// First column.
    pub x: u32,
    /// First row.
    pub y: u32,
    /// Width in texels.
    pub w: u32,
    /// Height in texels.
    pub h: u32,
}

impl Rect {
    /// The smallest rectangle holding both.
    pub fn union(self, o: Rect) -> Rect {
        let x = self.x.min(o.x);
        let y = self.y.min(o.y);
        let x1 = (self.x + self.w).max(o.x + o.w);
        let y1 = (self.y + self.h).max(o.y + o.h);
        Rect {
            x,
            y,
            w: x1 - x,
            h: y1 - y,
        }
    }
}

/// What every item of one species at one texture size shares: the validated spec, the texel
/// grid with its metric, the base texture, the sampled ramps, the fronts' roughness noise. Build once, share with [`Arc`]
/// across a shelf of [`Manager`]s or [`super::Bake`]s.
#[derive(Debug)]
pub struct Prepared {
    pub(crate) spec: AgeingSpec,
    pub(crate) limits: Limits,
    pub(crate) grid: Grid,
    pub(crate) base: Arc<super::base::BaseMaps>,
    pub(crate) ramps: Vec<Ramp>,
    pub(crate) order: Vec<usize>,
    pub(crate) total_steps: u64,
    /// Per p-system: the front-roughness noise its items share (see [`super::field::SharedNoise`]).
    pub(crate) rough_noise: Vec<Arc<super::field::SharedNoise>>,
    /// `f32::INFINITY` for every texel: the arrival (or departure) map of a p-system that has
    /// covered (or passed on) nothing yet, shared so that such a p-system holds none.
    pub(crate) fresh_times: Vec<f32>,
    /// What items' own bases share ([`super::base::ItemPaint`]), built on the first
    /// [`Prepared::item_base`] with a join (a species without branches never holds it).
    pub(crate) item_paint: std::sync::OnceLock<super::base::ItemPaint>,
}

impl Prepared {
    /// Validates `spec` and builds the shared data for a `metric.size²` texture.
    /// Errors: [`Error::Invalid`] listing every broken rule (paths start at `ageing.`),
    /// [`Error::Argument`] `size` out of `[MIN_TEXTURE_SIZE, limits.max_texture_size]`, or `metric`
    /// malformed.
    pub fn new(
        spec: &AgeingSpec,
        metric: &SurfaceMetric,
        limits: &Limits,
    ) -> Result<Arc<Prepared>> {
        check_size(metric.size, limits)?;
        let mut v = crate::validate::Validator::new();
        v.field("ageing", |v| spec.validate(v, limits));
        v.finish()?;
        let grid = Grid::new(metric)?;
        let units = 32767.0 / spec.height_scale_mm;
        let base = super::base::render(&spec.base, &grid, units, limits).map_err(|m| {
            Error::Invalid(vec![crate::SpecError {
                path: "ageing.base".into(),
                message: m,
            }])
        })?;
        let ramps = spec
            .psystems
            .iter()
            .map(|p| Ramp::new(&p.maturation, units))
            .collect();
        let order = transition_order(spec);
        let span = f64::from(spec.end_days) - f64::from(spec.start_days);
        let total_steps = (span / f64::from(spec.time_step_days) - 1e-9)
            .ceil()
            .max(0.0) as u64;
        // The mean of each texel's longer side: blocks keep about 4 samples a noise cell.
        let texel_mm = (grid
            .edge
            .iter()
            .map(|e| f64::from(e[0].max(e[1])))
            .sum::<f64>()
            / grid.len().max(1) as f64) as f32;
        let rough_noise = spec
            .psystems
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let cell = super::propagation::roughness_cell_mm(p.propagation.distance_mm);
                Arc::new(super::field::SharedNoise::new(
                    crate::rng::mix64(crate::rng::mix64(k as u64) ^ ROUGH_NOISE_SALT),
                    cell,
                    super::field::SharedNoise::step_for(cell, texel_mm),
                    texel_mm,
                    grid.len(),
                ))
            })
            .collect();
        Ok(Arc::new(Prepared {
            base: Arc::new(base),
            rough_noise,
            fresh_times: vec![f32::INFINITY; grid.len()],
            item_paint: std::sync::OnceLock::new(),
            spec: spec.clone(),
            limits: *limits,
            grid,
            ramps,
            order,
            total_steps,
        }))
    }

    /// [`Prepared::new`] under the default limits, after checking that `metric` is for `size`:
    /// the shared step of [`Manager::from_spec`] and [`super::Bake::from_spec`].
    pub(crate) fn for_size(
        spec: &AgeingSpec,
        size: u32,
        metric: &SurfaceMetric,
    ) -> Result<Arc<Prepared>> {
        check_metric(size, metric)?;
        Prepared::new(spec, metric, &Limits::default())
    }

    /// The base maps every item starts from: albedo (alpha = smoothness) and relief. An item
    /// with a spawned branch may have its own ([`Prepared::item_base`]).
    pub fn base(&self) -> &super::base::BaseMaps {
        &self.base
    }

    /// The joins of an item's spawned branches, read off the item's LOD 0 mesh
    /// ([`super::base::branch_joins`]): none for an item without a branch. The mesh must be
    /// of this spec's species (its UVs in this grid's atlas).
    pub fn branch_joins(&self, mesh: &crate::Mesh) -> Vec<super::base::BranchJoin> {
        super::base::branch_joins(&self.grid, mesh)
    }

    /// The base maps of one item whose branches meet its body at `joins`
    /// ([`super::base::render_item`]): the shared [`Prepared::base`] itself (the same
    /// allocation, the same bytes) when `joins` is empty or the base is an embedded PNG.
    /// Errors: [`Error::Argument`] `joins` naming a slot or texel this grid lacks.
    pub fn item_base(
        &self,
        joins: &[super::base::BranchJoin],
    ) -> Result<Arc<super::base::BaseMaps>> {
        if joins.is_empty()
            || !matches!(self.spec.base, super::spec::BaseTexture::Procedural { .. })
        {
            return Ok(Arc::clone(&self.base));
        }
        let units = 32767.0 / self.spec.height_scale_mm;
        let cache = self
            .item_paint
            .get_or_init(|| super::base::ItemPaint::new(&self.spec.base, &self.grid));
        super::base::render_item_with(
            &self.spec.base,
            &self.grid,
            units,
            &self.limits,
            &self.base,
            joins,
            cache,
        )
        .map(Arc::new)
        .map_err(|m| Error::argument("joins", m))
    }

    /// [`Prepared::item_base`] at the joins of `mesh` ([`Prepared::branch_joins`]).
    pub fn item_base_for_mesh(&self, mesh: &crate::Mesh) -> Result<Arc<super::base::BaseMaps>> {
        self.item_base(&self.branch_joins(mesh))
    }

    /// What item `mesh` (its LOD 0, of this spec's species) brings to its ageing: its base maps
    /// ([`Prepared::item_base_for_mesh`]) and its skin, where its particles land
    /// ([`Landing`]). Errors: those of [`Prepared::item_base`].
    pub fn item_skin(&self, mesh: &crate::Mesh) -> Result<ItemSkin> {
        Ok(ItemSkin {
            base: self.item_base_for_mesh(mesh)?,
            landing: Arc::new(Landing::new(&self.grid, mesh)),
        })
    }

    /// The prepared data of `species` at `size` texels under the default limits, and item
    /// `mesh`'s skin on it: the shared step of [`Manager::new_for_item`] and
    /// [`super::Bake::new_for_item`].
    pub(crate) fn for_item(
        species: &Species,
        size: u32,
        mesh: &crate::Mesh,
    ) -> Result<(Arc<Prepared>, ItemSkin)> {
        let limits = Limits::default();
        let metric = species_metric(species, size, &limits)?;
        let prep = Prepared::new(&species.ageing, &metric, &limits)?;
        let item = prep.item_skin(mesh)?;
        Ok((prep, item))
    }

    /// Checks that `base` has this grid's texel count (the base of one of its items).
    pub(crate) fn check_base(&self, base: &super::base::BaseMaps) -> Result<()> {
        let n = self.grid.len();
        if base.albedo.len() != n * 4 || base.height.len() != n {
            return Err(Error::argument(
                "base",
                format!(
                    "base maps of {} texels for a {}² grid ({n} texels)",
                    base.height.len(),
                    self.grid.size
                ),
            ));
        }
        Ok(())
    }

    /// The spec this was built from.
    pub fn spec(&self) -> &AgeingSpec {
        &self.spec
    }

    /// Texture edge in texels.
    pub fn size(&self) -> u32 {
        self.grid.size
    }

    /// Time of the end of step `s`, in days (step 0 = the start).
    pub(crate) fn step_time(&self, s: u64) -> f32 {
        let t = f64::from(self.spec.start_days) + s as f64 * f64::from(self.spec.time_step_days);
        (t as f32).min(self.spec.end_days)
    }

    /// Checks a runtime seed's arguments: `psystem` a known name of a skin p-system (not a part
    /// one, [`super::spec::PSystemSpec::part`]), `u`, `v` in `[0, 1]` and
    /// inside a chart, `radius_m` in `[0, MAX_SEED_RADIUS_M]`. Returns the p-system's index, the
    /// texel and the radius in millimetres.
    pub(crate) fn resolve_seed(
        &self,
        psystem: &str,
        u: f32,
        v: f32,
        radius_m: f32,
    ) -> Result<(usize, usize, f32)> {
        let Some(k) = self.spec.psystem_index(psystem) else {
            let names: Vec<&str> = self.spec.psystems.iter().map(|p| p.name.as_str()).collect();
            return Err(Error::Unknown {
                kind: "p-system",
                name: crate::validate::clip(psystem, crate::validate::MAX_TEXT_BYTES),
                hint: format!("known: {}", names.join(", ")),
            });
        };
        if self.spec.psystems[k].part.is_some() {
            return Err(Error::argument(
                "psystem",
                format!("`{psystem}` ages a part region; only the skin's p-systems can be seeded"),
            ));
        }
        for (name, x) in [("u", u), ("v", v)] {
            if !(x.is_finite() && (0.0..=1.0).contains(&x)) {
                return Err(Error::argument(
                    name,
                    format!("must be in [0, 1] (got {x})"),
                ));
            }
        }
        if !(radius_m.is_finite() && (0.0..=MAX_SEED_RADIUS_M).contains(&radius_m)) {
            return Err(Error::argument(
                "radius_m",
                format!("must be in [0, {MAX_SEED_RADIUS_M}] metres (got {radius_m})"),
            ));
        }
        let Some(texel) = self.grid.texel_at(u, v) else {
            return Err(Error::argument(
                "v",
                format!("({u}, {v}) lies outside every chart of the atlas"),
            ));
        };
        Ok((k, texel, radius_m * 1000.0))
    }

    /// Simulation steps from the run's start to its end (what a bake runs; see
    /// [`super::Bake::from_prepared_with_progress`]).
    pub fn total_steps(&self) -> u64 {
        self.total_steps
    }

    /// Whole steps completed by time `t` (a step counts as done within 10⁻⁴ of its end, so
    /// that rounding in a sum of frame times does not lose a step; the end time completes all).
    pub(crate) fn steps_for(&self, t: f64) -> u64 {
        if t >= f64::from(self.spec.end_days) {
            return self.total_steps;
        }
        let s = (t - f64::from(self.spec.start_days)) / f64::from(self.spec.time_step_days);
        ((s + 1e-4).floor().max(0.0) as u64).min(self.total_steps)
    }
}

/// One generated item's own inputs to its ageing, read off its LOD 0 ([`Prepared::item_skin`]):
/// give it to [`Manager::from_prepared_for_item`] and [`super::Bake::from_prepared_for_item`]
/// (the same item's live and baked runs are the same bytes).
#[derive(Debug, Clone)]
pub struct ItemSkin {
    /// The item's base maps ([`Prepared::item_base_for_mesh`]: the shared ones without a
    /// branch).
    pub base: Arc<super::base::BaseMaps>,
    /// Where its particles land, and its branches' share of its skin ([`Landing`]).
    pub landing: Arc<Landing>,
}

impl ItemSkin {
    /// Bytes the item holds of its own on the heap: its landing, and its base maps unless they
    /// are `prep`'s shared ones.
    pub fn heap_bytes(&self, prep: &Prepared) -> usize {
        let base = if std::ptr::eq(&*self.base, prep.base()) {
            0
        } else {
            self.base.albedo.capacity() + self.base.height.capacity() * 2
        };
        self.landing.heap_bytes() + base
    }
}

/// The surface metric of `species`' base shape at `size` texels, `size` checked against
/// `limits` first: the shared step of [`Manager::new_with_limits`] and
/// [`super::Bake::new_with_limits`].
pub(crate) fn species_metric(
    species: &Species,
    size: u32,
    limits: &Limits,
) -> Result<SurfaceMetric> {
    check_size(size, limits)?;
    crate::shape::surface_metric_with_limits(species, size, limits)
}

/// Checks a texture size against `[MIN_TEXTURE_SIZE, limits.max_texture_size]`, naming the
/// argument `size` otherwise.
pub fn check_size(size: u32, limits: &Limits) -> Result<()> {
    if size < MIN_TEXTURE_SIZE || size > limits.max_texture_size {
        return Err(Error::argument(
            "size",
            format!(
                "texture size must be in [{MIN_TEXTURE_SIZE}, {}] (limits.max_texture_size) (got {size})",
                limits.max_texture_size
            ),
        ));
    }
    Ok(())
}

/// P-systems ordered so that every transition's source comes before its target (stable).
fn transition_order(spec: &AgeingSpec) -> Vec<usize> {
    let n = spec.psystems.len();
    let target: Vec<Option<usize>> = spec
        .psystems
        .iter()
        .map(|p| {
            p.transition
                .as_ref()
                .and_then(|t| spec.psystem_index(&t.to))
        })
        .collect();
    let mut indeg = vec![0usize; n];
    for t in target.iter().flatten() {
        indeg[*t] += 1;
    }
    let mut order = Vec::with_capacity(n);
    let mut done = vec![false; n];
    while order.len() < n {
        let Some(k) = (0..n).find(|&k| !done[k] && indeg[k] == 0) else {
            // A cycle (rejected by validation): keep the remaining ones in index order.
            order.extend((0..n).filter(|&k| !done[k]));
            break;
        };
        done[k] = true;
        order.push(k);
        if let Some(t) = target[k] {
            indeg[t] -= 1;
        }
    }
    order
}

/// Live ageing of one item: p-systems stepped in fixed steps, blended into RGBA8 albedo, a
/// height map and a defect mask.
///
/// Outputs (all `size × size`, row 0 = atlas `v = 0`, see [`crate::atlas`]):
/// * [`Manager::albedo`]: RGBA8 sRGB;
/// * [`Manager::height`]: `u16`, 32768 = undisplaced; value `h` means a displacement along the
///   normal of `(h − 32768) / 32767 × height_scale_mm` millimetres (the spec's
///   [`AgeingSpec::height_scale_mm`], default 2 mm), positive outwards;
/// * [`Manager::defect_mask`]: 0 = unaffected, `k` = p-system `k − 1` is the topmost covering it.
///
/// Layers, bottom first: the scheduled p-systems in spec order, then (once a runtime seed was
/// made) the session group's copies of them in the same order.
#[derive(Debug)]
pub struct Manager {
    prep: Arc<Prepared>,
    /// The base maps this item starts from: the shared [`Prepared::base`] or the item's own
    /// ([`Manager::from_prepared_with_base`]).
    base: Arc<super::base::BaseMaps>,
    /// The item's skin its particles land on ([`Manager::from_prepared_for_item`]; `None`: a
    /// species' run).
    land: Option<Arc<Landing>>,
    seed: u64,
    pub(super) sched: Group,
    session: Option<Group>,
    steps_done: u64,
    time: f64,
    seeds: Vec<SeedEvent>,
    albedo: Vec<u8>,
    height: Vec<u16>,
    defect: Vec<u8>,
    /// Per chart of the grid (then for texels outside every chart), two bounds, of the texels
    /// rewritten since the last take left and right of the chart's middle column (only the
    /// first for a chart that does not wrap in `x`): `[x0, y0, x1, y1]` inclusive
    /// ([`NO_DIRTY`]: none).
    dirty: Vec<[u32; 4]>,
    /// Every texel was rewritten since the last take (one whole-texture rectangle).
    dirty_all: bool,
    touched: Vec<u32>,
    /// One bit a texel, set for the texels of `touched` while they are blended, clear between
    /// steps: the blend visits each touched texel once, in texel order (see `composite_touched`).
    touched_bits: Vec<u64>,
}

impl Manager {
    /// Live ageing of `species` for item `seed` at `size × size` texels, spreading with the
    /// physical texel sizes of the species' base shape (`crate::shape::surface_metric`).
    /// Errors: `size` out of range ([`Error::Argument`]), an invalid ageing spec, or the metric's
    /// own errors.
    pub fn new(species: &Species, seed: u64, size: u32) -> Result<Manager> {
        Self::new_with_limits(species, seed, size, &Limits::default())
    }

    /// [`Manager::new`] for a generated item, `mesh` its LOD 0 ([`Prepared::item_skin`]): where
    /// its spawned branches join its body, their slots wear the body's skin there
    /// ([`Prepared::item_base`]; an item without a branch has the species' base), and its
    /// particles land on its own skin ([`Landing`]).
    pub fn new_for_item(
        species: &Species,
        seed: u64,
        size: u32,
        mesh: &crate::Mesh,
    ) -> Result<Manager> {
        let (prep, item) = Prepared::for_item(species, size, mesh)?;
        Self::from_prepared_for_item(&prep, seed, &item)
    }

    /// [`Manager::new`] under the caller's `limits`: `size` is bounded by
    /// `limits.max_texture_size`, and the spec is validated and its fields and images compiled
    /// under them. (With a metric of your own, [`Prepared::new`] takes limits, then
    /// [`Manager::from_prepared`].)
    pub fn new_with_limits(
        species: &Species,
        seed: u64,
        size: u32,
        limits: &Limits,
    ) -> Result<Manager> {
        let metric = species_metric(species, size, limits)?;
        Self::from_prepared(&Prepared::new(&species.ageing, &metric, limits)?, seed)
    }

    /// As [`Manager::new`] with a given surface metric (whose `size` must equal `size`).
    pub fn with_metric(
        species: &Species,
        seed: u64,
        size: u32,
        metric: SurfaceMetric,
    ) -> Result<Manager> {
        Self::from_spec(&species.ageing, seed, size, &metric)
    }

    /// As [`Manager::with_metric`] from an ageing spec alone (validated here), under the default
    /// limits.
    pub fn from_spec(
        spec: &AgeingSpec,
        seed: u64,
        size: u32,
        metric: &SurfaceMetric,
    ) -> Result<Manager> {
        Self::from_prepared(&Prepared::for_size(spec, size, metric)?, seed)
    }

    /// Live ageing over shared [`Prepared`] data (cheap per item on a shelf).
    pub fn from_prepared(prep: &Arc<Prepared>, seed: u64) -> Result<Manager> {
        Self::from_prepared_with_base(prep, seed, Arc::clone(&prep.base))
    }

    /// [`Manager::from_prepared`] for one item whose base maps are `base` (its own, from
    /// [`Prepared::item_base`], where a spawned branch joins its body; the shared
    /// [`Prepared::base`] gives [`Manager::from_prepared`]'s bytes). Errors:
    /// [`Error::Argument`] `base` of another texel count.
    pub fn from_prepared_with_base(
        prep: &Arc<Prepared>,
        seed: u64,
        base: Arc<super::base::BaseMaps>,
    ) -> Result<Manager> {
        Self::rendered(Self::unrendered_for(prep, seed, base, None)?)
    }

    /// Live ageing of one generated item over shared [`Prepared`] data: its own base and its
    /// particles on its own skin (`item`, from [`Prepared::item_skin`] of the same `prep`).
    /// Errors: [`Error::Argument`] `base` of another texel count.
    pub fn from_prepared_for_item(
        prep: &Arc<Prepared>,
        seed: u64,
        item: &ItemSkin,
    ) -> Result<Manager> {
        let land = Some(Arc::clone(&item.landing));
        Self::rendered(Self::unrendered_for(
            prep,
            seed,
            Arc::clone(&item.base),
            land,
        )?)
    }

    /// A new manager's outputs: its base with what the initial phase covered over it.
    fn rendered(mut m: Manager) -> Result<Manager> {
        let prep = Arc::clone(&m.prep);
        // The base, then the words a layer has reached blended over it.
        m.albedo = m.base.albedo.clone();
        m.height = m.base.height.clone();
        m.defect = vec![0; prep.grid.len()];
        m.composite(true);
        Ok(m)
    }

    /// A manager whose outputs are not composited yet (for baking), over `base` (checked
    /// against the grid), landing on `land` (`None`: a species' run).
    pub(crate) fn unrendered_for(
        prep: &Arc<Prepared>,
        seed: u64,
        base: Arc<super::base::BaseMaps>,
        land: Option<Arc<Landing>>,
    ) -> Result<Manager> {
        prep.check_base(&base)?;
        Ok(Manager {
            prep: Arc::clone(prep),
            base,
            sched: Group::scheduled(prep, seed, land.clone())?,
            land,
            seed,
            session: None,
            steps_done: 0,
            time: f64::from(prep.spec.start_days),
            seeds: Vec::new(),
            albedo: Vec::new(),
            height: Vec::new(),
            defect: Vec::new(),
            dirty: vec![NO_DIRTY; 2 * (prep.grid.charts.len() + 1)],
            dirty_all: false,
            touched: Vec::new(),
            touched_bits: Vec::new(),
        })
    }

    /// The shared data.
    pub fn prepared(&self) -> &Arc<Prepared> {
        &self.prep
    }

    /// The base maps this item starts from (see [`Manager::from_prepared_with_base`]).
    pub fn base(&self) -> &Arc<super::base::BaseMaps> {
        &self.base
    }

    /// The item's skin its particles land on ([`Manager::from_prepared_for_item`]); `None` for
    /// a species' run, whose particles land on every owned texel.
    pub fn landing(&self) -> Option<&Arc<Landing>> {
        self.land.as_ref()
    }

    /// The item's seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Advances by `dt_days` (≥ 0, any size; the time stops at the end). Whole simulation steps
    /// are run; the remainder carries to the next call, so any split of the same total time gives
    /// the same bytes.
    pub fn step(&mut self, dt_days: f32) -> Result<()> {
        if !(dt_days.is_finite() && dt_days >= 0.0) {
            return Err(Error::argument(
                "dt_days",
                format!("must be a finite number >= 0 (got {dt_days})"),
            ));
        }
        self.time = (self.time + f64::from(dt_days)).min(f64::from(self.prep.spec.end_days));
        self.advance_to(self.prep.steps_for(self.time));
        Ok(())
    }

    /// Goes to time `t_days` (clamped to `[start, end]`), forwards by stepping, backwards by
    /// replaying from the start with the recorded seeds. Equals stepping to `t_days`.
    pub fn seek(&mut self, t_days: f32) -> Result<()> {
        if !t_days.is_finite() {
            return Err(Error::argument(
                "t_days",
                format!("must be a finite number (got {t_days})"),
            ));
        }
        let s = &self.prep.spec;
        let t = f64::from(t_days.clamp(s.start_days, s.end_days));
        let target = self.prep.steps_for(t);
        if target < self.steps_done {
            self.reset();
        }
        self.time = t;
        self.advance_to(target);
        Ok(())
    }

    /// The requested time in days (what `step` and `seek` accumulated).
    pub fn time(&self) -> f32 {
        self.time as f32
    }

    /// Time of the state shown (the last completed step), in days.
    pub fn sim_time(&self) -> f32 {
        self.prep.step_time(self.steps_done)
    }

    /// Simulation start, in days.
    pub fn start_time(&self) -> f32 {
        self.prep.spec.start_days
    }

    /// Simulation end, in days.
    pub fn end_time(&self) -> f32 {
        self.prep.spec.end_days
    }

    /// Fixed simulation step, in days.
    pub fn time_step(&self) -> f32 {
        self.prep.spec.time_step_days
    }

    /// Texture edge in texels.
    pub fn size(&self) -> u32 {
        self.prep.grid.size
    }

    /// RGBA8 albedo, `size * size * 4` bytes, row 0 = atlas `v = 0`.
    pub fn albedo(&self) -> &[u8] {
        &self.albedo
    }

    /// Height map, `size * size` values; see the type's doc for the encoding.
    pub fn height(&self) -> &[u16] {
        &self.height
    }

    /// Millimetres of displacement at height value 65535 (and minus that at 1).
    pub fn height_scale_mm(&self) -> f32 {
        self.prep.spec.height_scale_mm
    }

    /// Defect mask, `size * size` bytes: 0 unaffected, `k` = p-system `k − 1` on top.
    pub fn defect_mask(&self) -> &[u8] {
        &self.defect
    }

    /// The union of texels rewritten since the last take, if any (of this call or
    /// [`Manager::take_dirty_rects`]).
    pub fn take_dirty(&mut self) -> Option<Rect> {
        self.take_dirty_rects()
            .into_iter()
            .reduce(|a, b| a.union(b))
    }

    /// The texels rewritten since the last take, as at most [`Manager::max_dirty_rects`]
    /// disjoint rectangles: per atlas chart with changes, in chart order (then one for texels
    /// outside every chart), one rectangle, or two where the changes of a chart that wraps in
    /// `x` lie on both sides of its seam apart from each other (the sides of the band's u = 0 /
    /// 1 seam); or the whole texture alone after a full recomposite. Empty when nothing changed.
    /// Forgets them.
    pub fn take_dirty_rects(&mut self) -> Vec<Rect> {
        let out = self.dirty_rects().collect();
        self.forget_dirty();
        out
    }

    /// The rectangles [`Manager::take_dirty_rects`] would return, without forgetting them.
    pub fn dirty_rects(&self) -> impl Iterator<Item = Rect> + '_ {
        let s = self.prep.grid.size;
        let whole = self.dirty_all.then_some(Rect {
            x: 0,
            y: 0,
            w: s,
            h: s,
        });
        let charts = self
            .dirty
            .chunks_exact(2)
            .filter(move |_| !self.dirty_all)
            .flat_map(|halves| chart_rects(halves[0], halves[1]));
        whole.into_iter().chain(charts)
    }

    /// Forgets the rewritten texels (what a take does after reading them).
    pub fn forget_dirty(&mut self) {
        self.dirty_all = false;
        self.dirty.iter_mut().for_each(|b| *b = NO_DIRTY);
    }

    /// The most rectangles [`Manager::take_dirty_rects`] returns: two for each chart of the
    /// grid (the sides of a wrapping chart's seam) and one for texels outside them.
    pub fn max_dirty_rects(&self) -> usize {
        self.dirty.len() - 1
    }

    /// Bytes this manager holds on the heap (its own, not the shared [`Prepared`]): the
    /// capacities of its outputs (albedo, height, defect mask), its p-systems' per-texel state
    /// and queues, scheduled and session, its scratch and its landing. What a shelf of live items costs in
    /// CPU memory is about this times the items (plus one [`Prepared`] a species).
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.groups().map(Group::heap_bytes).sum::<usize>()
            + self.seeds.capacity() * size_of::<SeedEvent>()
            + self.albedo.capacity()
            + self.height.capacity() * size_of::<u16>()
            + self.defect.capacity()
            + self.touched.capacity() * size_of::<u32>()
            + self.touched_bits.capacity() * size_of::<u64>()
            + self.dirty.capacity() * size_of::<[u32; 4]>()
            + self.land.as_ref().map_or(0, |l| l.heap_bytes())
    }

    /// The p-systems' names, in layer order (bottom first).
    pub fn psystem_names(&self) -> Vec<&str> {
        self.prep
            .spec
            .psystems
            .iter()
            .map(|p| p.name.as_str())
            .collect()
    }

    fn groups(&self) -> impl Iterator<Item = &Group> {
        std::iter::once(&self.sched).chain(self.session.as_ref())
    }

    /// Texels p-system `k` has covered so far, scheduled and session layers together
    /// (including ones that passed on).
    pub fn covered_texels(&self, k: usize) -> u64 {
        self.groups()
            .map(|g| g.get(k).map_or(0, |p| p.covered))
            .sum()
    }

    /// Particles p-system `k` holds so far (emitted, seeded or passed over), scheduled and
    /// session layers together.
    pub fn particle_count(&self, k: usize) -> usize {
        self.groups()
            .map(|g| g.get(k).map_or(0, |p| p.particles.len()))
            .sum()
    }

    /// Arrival time per texel of scheduled p-system `k` (`f32::INFINITY`: not covered yet).
    pub fn arrival_map(&self, k: usize) -> Option<&[f32]> {
        self.sched
            .get(k)
            .map(|p| p.arrival_map(&self.prep.fresh_times))
    }

    /// Departure (transition) time per texel of scheduled p-system `k` (`f32::INFINITY`: none
    /// yet); empty when the p-system has no transition.
    pub fn departure_map(&self, k: usize) -> Option<&[f32]> {
        self.sched
            .get(k)
            .map(|p| p.departure_map(&self.prep.fresh_times))
    }

    /// Arrival time per texel of p-system `k`'s session layer (what runtime seeds started);
    /// `None` before the first seed or for an unknown `k`.
    pub fn session_arrival_map(&self, k: usize) -> Option<&[f32]> {
        self.session
            .as_ref()
            .and_then(|g| g.get(k))
            .map(|p| p.arrival_map(&self.prep.fresh_times))
    }

    /// Departure time per texel of p-system `k`'s session layer (empty when the p-system has no
    /// transition); `None` as [`Manager::session_arrival_map`].
    pub fn session_departure_map(&self, k: usize) -> Option<&[f32]> {
        self.session
            .as_ref()
            .and_then(|g| g.get(k))
            .map(|p| p.departure_map(&self.prep.fresh_times))
    }

    /// Starts particles of `psystem` at atlas point `(u, v)` now (at [`Manager::sim_time`]):
    /// every texel within `radius_m` metres on the surface is covered at once, and the p-system's
    /// emission and propagation carry on from there. The seed is recorded, so seeks and
    /// [`super::Bake::from_manager`] replay it.
    /// Errors: unknown name ([`Error::Unknown`]); `u`, `v` outside `[0, 1]` or outside every
    /// chart, `radius_m` not in `[0, MAX_SEED_RADIUS_M]` ([`Error::Argument`]).
    pub fn seed_particles(&mut self, psystem: &str, u: f32, v: f32, radius_m: f32) -> Result<()> {
        let (k, texel, radius_mm) = self.prep.resolve_seed(psystem, u, v, radius_m)?;
        let ev = SeedEvent {
            step: self.steps_done,
            k,
            texel,
            radius_mm,
        };
        self.seeds.push(ev);
        self.apply_seed(ev, true)
    }

    /// Forgets the recorded seeds (takes effect at the next backward seek).
    pub fn clear_seeds(&mut self) {
        self.seeds.clear();
    }

    /// Runs every remaining step without compositing (for baking).
    pub(crate) fn run_to_end(&mut self) {
        // A report that never cancels cannot fail.
        let _ = self.run_to_end_with(&|_, _| true);
    }

    /// [`Manager::run_to_end`], calling `progress(steps_done, total_steps)` before the first step
    /// and after every step; `false` stops the run with [`crate::Error::Cancelled`] (the manager
    /// is then part-way and must not be used for output).
    pub(crate) fn run_to_end_with(&mut self, progress: &dyn Fn(u64, u64) -> bool) -> Result<()> {
        let total = self.prep.total_steps;
        if !progress(self.steps_done.min(total), total) {
            return Err(crate::Error::Cancelled);
        }
        while self.steps_done < total {
            self.run_step(false);
            if !progress(self.steps_done, total) {
                return Err(crate::Error::Cancelled);
            }
        }
        self.time = f64::from(self.prep.spec.end_days);
        Ok(())
    }

    /// The `(arrival, departure, coverage)` maps per layer (scheduled, then session ones),
    /// consumed.
    pub(crate) fn into_maps(self) -> Vec<(Vec<f32>, Vec<f32>, Vec<u8>)> {
        let n = self.prep.grid.len();
        std::iter::once(self.sched)
            .chain(self.session)
            .flat_map(|g| g.into_maps(n))
            .collect()
    }

    /// A fresh manager over the same data and seed with this one's recorded seeds.
    pub(crate) fn replica(&self) -> Result<Manager> {
        let mut m = Manager::unrendered_for(
            &self.prep,
            self.seed,
            Arc::clone(&self.base),
            self.land.clone(),
        )?;
        m.seeds = self.seeds.clone();
        // Seeds recorded before any step apply at once.
        for ev in m.seeds.clone().into_iter().filter(|e| e.step == 0) {
            m.apply_seed(ev, false)?;
        }
        Ok(m)
    }

    fn reset(&mut self) {
        self.sched.reset(&self.prep, self.seed);
        if let Some(g) = &mut self.session {
            g.reset(&self.prep, self.seed);
        }
        self.steps_done = 0;
        for ev in self.seeds.clone().into_iter().filter(|e| e.step == 0) {
            // The session group exists already (made by the first seed).
            let _ = self.apply_seed(ev, false);
        }
        self.composite_all();
    }

    fn advance_to(&mut self, target: u64) {
        if target <= self.steps_done {
            return;
        }
        let render = target - self.steps_done <= LIVE_RENDER_MAX_STEPS;
        while self.steps_done < target {
            self.run_step(render);
        }
        if !render {
            self.composite_all();
        }
    }

    fn run_step(&mut self, render: bool) {
        let s = self.steps_done;
        let (t0, t1) = (self.prep.step_time(s), self.prep.step_time(s + 1));
        let prep = Arc::clone(&self.prep);
        self.sched.run_phase(&prep, t0, t1, &mut self.touched);
        if let Some(g) = &mut self.session {
            g.run_phase(&prep, t0, t1, &mut self.touched);
        }
        self.steps_done += 1;
        // Texels still maturing change colour; the rest hold still.
        let mut touched = render.then_some(&mut self.touched);
        self.sched.end_step(t1, touched.as_deref_mut());
        if let Some(g) = &mut self.session {
            g.end_step(t1, touched);
        }
        let due: Vec<SeedEvent> = self
            .seeds
            .iter()
            .filter(|e| e.step == self.steps_done)
            .copied()
            .collect();
        for ev in due {
            // Cannot fail: the session group was made when the seed was recorded.
            let _ = self.apply_seed(ev, render);
        }
        if render {
            self.composite_touched(t1);
        } else {
            self.touched.clear();
        }
    }

    fn apply_seed(&mut self, ev: SeedEvent, render: bool) -> Result<()> {
        let t = self.prep.step_time(ev.step);
        let g = self
            .session
            .get_or_insert_with(|| Group::session(&self.prep, self.seed, self.land.clone()));
        g.ensure(&self.prep, ev.k, self.steps_done)?;
        g.apply_seed(&self.prep, ev, t, &mut self.touched);
        if render {
            self.composite_touched(t);
        } else {
            self.touched.clear();
        }
        Ok(())
    }
    /// Blends the texels of `touched` at `t` and widens their charts' dirty bounds.
    ///
    /// The list comes from the p-systems' maturing bands in arrival order: texels of fronts all
    /// over the atlas, and a texel in several p-systems' bands more than once. Blending in that
    /// order reads every layer's maps at scattered addresses; so the texels are first marked in
    /// a bitmap and then blended in texel order, each once, a word of 64 texels at a time
    /// ([`composite::word`]: each layer's maps cut to the word once). The blend of a texel
    /// depends only on the state at `t`, so the bytes are those of the list's order.
    fn composite_touched(&mut self, t: f32) {
        if self.touched.is_empty() {
            return;
        }
        let touched = std::mem::take(&mut self.touched);
        let s = self.prep.grid.size;
        let words = self.prep.grid.len().div_ceil(composite::WORD);
        if self.touched_bits.len() != words {
            self.touched_bits = vec![0; words];
        }
        let bits = &mut self.touched_bits;
        let (mut lo, mut hi) = (usize::MAX, 0);
        for &i in &touched {
            let w = i as usize / composite::WORD;
            bits[w] |= 1 << (i as usize % composite::WORD);
            lo = lo.min(w);
            hi = hi.max(w);
        }
        // Each touched texel widens its chart's bounds (the last entry: outside every chart), of
        // its half of the chart's columns where the chart wraps in x.
        let charts = &self.prep.grid.charts;
        let outside = charts.len();
        let bounds = &mut self.dirty;
        {
            let layers = all_layers(&self.prep, &self.sched, self.session.as_ref());
            let base = &self.base;
            let chart = &self.prep.grid.chart;
            let mut out = composite::Outputs {
                albedo: &mut self.albedo,
                height: &mut self.height,
                defect: &mut self.defect,
            };
            let mut scratch = Vec::with_capacity(layers.len());
            // The bound a texel widens, with its column and row.
            let key = |i: usize| {
                let (x, y) = (i as u32 % s, i as u32 / s);
                let c = usize::from(chart[i]).min(outside);
                let right = charts
                    .get(c)
                    .is_some_and(|k| k.wraps && 2 * x >= k.x0 + k.x1);
                (2 * c + usize::from(right), x, y)
            };
            let widen = |b: &mut [u32; 4], x0: u32, x1: u32, y: u32| {
                b[0] = b[0].min(x0);
                b[1] = b[1].min(y);
                b[2] = b[2].max(x1);
                b[3] = b[3].max(y);
            };
            // Where rows are whole words, a word's texels lie in one row; and when its first and
            // last touched texels widen the same bound, so do those between (charts are
            // disjoint rectangles, a wrapping chart's halves split its columns): one widening
            // serves the word.
            let rows_of_words = s as usize % composite::WORD == 0;
            for (w, slot) in bits.iter_mut().enumerate().take(hi + 1).skip(lo) {
                let set = std::mem::take(slot);
                if set == 0 {
                    continue;
                }
                composite::word(base, &layers, w, set, t, &mut out, &mut scratch);
                let first = key(w * composite::WORD + set.trailing_zeros() as usize);
                let last =
                    key(w * composite::WORD + composite::WORD - 1 - set.leading_zeros() as usize);
                if rows_of_words && first.0 == last.0 {
                    widen(&mut bounds[first.0], first.1, last.1, first.2);
                } else {
                    let mut word = set;
                    while word != 0 {
                        let (k, x, y) = key(w * composite::WORD + word.trailing_zeros() as usize);
                        word &= word - 1;
                        widen(&mut bounds[k], x, x, y);
                    }
                }
            }
        }
        let mut touched = touched;
        touched.clear();
        self.touched = touched;
    }

    /// Blends every texel at the shown time, a 64-texel word at a time as a live step does
    /// ([`composite::whole_word`]: [`composite::word`] with every bit set, the layers that reach
    /// none of the word's texels left out; the last word's texels stop at the texture's end).
    fn composite_all(&mut self) {
        self.composite(false);
    }

    /// [`Manager::composite_all`]; with `over_base`, the outputs hold the base already (a new
    /// manager's), so the words no layer has reached are left as they are.
    fn composite(&mut self, over_base: bool) {
        let t = self.sim_time();
        let n = self.prep.grid.len();
        let layers = all_layers(&self.prep, &self.sched, self.session.as_ref());
        let mut out = composite::Outputs {
            albedo: &mut self.albedo,
            height: &mut self.height,
            defect: &mut self.defect,
        };
        if layers.is_empty() {
            // No p-system has an arrival (a new manager): every texel shows the base.
            if !over_base {
                let base = &self.base;
                out.albedo.copy_from_slice(&base.albedo);
                out.height.copy_from_slice(&base.height);
                out.defect.fill(0);
            }
            self.touched.clear();
            self.dirty_all = true;
            return;
        }
        let mut scratch = Vec::with_capacity(layers.len());
        for w in 0..n.div_ceil(composite::WORD) {
            composite::whole_word(&self.base, &layers, w, t, over_base, &mut out, &mut scratch);
        }
        self.touched.clear();
        self.dirty_all = true;
    }
}

/// A chart's rectangles from the bounds of its two halves (left, right of its middle column):
/// none, one, or both apart (a change on each side of a wrapping chart's seam); halves that meet
/// or overlap in `x` (a change across the middle) give their union.
fn chart_rects(left: [u32; 4], right: [u32; 4]) -> impl Iterator<Item = Rect> {
    let rect = |[x0, y0, x1, y1]: [u32; 4]| {
        (x0 <= x1).then_some(Rect {
            x: x0,
            y: y0,
            w: x1 - x0 + 1,
            h: y1 - y0 + 1,
        })
    };
    let (l, r) = (rect(left), rect(right));
    let pair = match (l, r) {
        (Some(a), Some(b)) if left[2] + 1 >= right[0] => [Some(a.union(b)), None],
        _ => [l, r],
    };
    pair.into_iter().flatten()
}

/// The blend's layers: the scheduled group's, then the session group's.
fn all_layers<'a>(
    prep: &'a Prepared,
    sched: &'a Group,
    session: Option<&'a Group>,
) -> Vec<LayerView<'a>> {
    sched
        .layers(prep)
        .chain(session.into_iter().flat_map(|g| g.layers(prep)))
        .collect()
}

pub(crate) fn check_metric(size: u32, metric: &SurfaceMetric) -> Result<()> {
    if metric.size != size {
        return Err(Error::argument(
            "metric",
            format!("is for size {} but size is {size}", metric.size),
        ));
    }
    Ok(())
}
