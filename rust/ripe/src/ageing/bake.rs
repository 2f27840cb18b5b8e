//! # Baked ageing: one run recorded as per-texel arrival and departure times
//!
//! A [`Bake`] runs the live simulation once to the end (no compositing on the way) and keeps,
//! per p-system, the time each texel was covered and the time it passed to another p-system,
//! plus the sampled maturation ramps and the base texture. The texture at time `t` is then a
//! pure function of `t` ([`Bake::composite`]), blended by the same per-texel function as the live
//! manager, so `Bake::composite(m.sim_time())` equals the live [`super::Manager`]'s output byte for
//! byte. Tiles of 32 texels where no layer has arrived by `t` are copied from the base.
//!
//! Layers: one per p-system; a bake of a live manager that was given runtime seeds
//! ([`Bake::from_manager`]) also holds that manager's session layers, one more per p-system,
//! after them (same names and ramps). A bake of the scheduled ageing alone
//! ([`Bake::from_prepared`]) is what a [`super::Session`] adds a session's events to.
//!
//! For a shader: [`Bake::arrival_map_u16`] / [`Bake::departure_map_u16`] quantise times over the
//! run as `q = round((t − start) / (end − start) · 65534)` (65535 = never), a step of
//! `(end − start) / 65534` days (13 s for a 10-day run); [`Bake::ramps`] gives each p-system's
//! RGBA8 ramp over `[0, duration_days]` in [`super::RAMP_LEN`] entries.

use std::sync::Arc;

use crate::atlas::SurfaceMetric;
use crate::{Error, Limits, Result, Species};

use super::composite::{self, LayerView};
use super::emission::Landing;
use super::manager::{ItemSkin, Manager, Prepared, species_metric};
use super::maturation::Ramp;

/// Quantised time meaning "never".
pub const NEVER_U16: u16 = u16::MAX;

/// A recorded ageing run.
#[derive(Debug, Clone)]
pub struct Bake {
    prep: Arc<Prepared>,
    /// The item's base maps: the shared [`Prepared::base`] or its own
    /// ([`Bake::from_prepared_with_base`]).
    base: Arc<super::base::BaseMaps>,
    /// The item's skin its particles landed on ([`Bake::from_prepared_for_item`]), which a
    /// [`super::Session`]'s particles land on too.
    land: Option<Arc<Landing>>,
    seed: u64,
    /// The p-system each layer belongs to.
    layer_psystem: Vec<usize>,
    ramps: Vec<Ramp>,
    arrival: Vec<Vec<f32>>,
    departure: Vec<Vec<f32>>,
    coverage: Vec<Vec<u8>>,
    tiles: Vec<Vec<f32>>,
}

impl Bake {
    /// Bakes `species` for item `seed` at `size × size` texels on its base shape's metric.
    pub fn new(species: &Species, seed: u64, size: u32) -> Result<Bake> {
        Self::new_with_limits(species, seed, size, &Limits::default())
    }

    /// [`Bake::new`] for a generated item, `mesh` its LOD 0 (see
    /// [`super::Manager::new_for_item`]): its spawned branches wear the body's skin where they
    /// join it, and its particles land on its own skin.
    pub fn new_for_item(
        species: &Species,
        seed: u64,
        size: u32,
        mesh: &crate::Mesh,
    ) -> Result<Bake> {
        let (prep, item) = Prepared::for_item(species, size, mesh)?;
        Self::from_prepared_for_item(&prep, seed, &item)
    }

    /// [`Bake::new`] under the caller's `limits` (see [`super::Manager::new_with_limits`]).
    pub fn new_with_limits(
        species: &Species,
        seed: u64,
        size: u32,
        limits: &Limits,
    ) -> Result<Bake> {
        let metric = species_metric(species, size, limits)?;
        Self::from_prepared(&Prepared::new(&species.ageing, &metric, limits)?, seed)
    }

    /// As [`Bake::new`] with a given metric (whose `size` must equal `size`).
    pub fn with_metric(
        species: &Species,
        seed: u64,
        size: u32,
        metric: SurfaceMetric,
    ) -> Result<Bake> {
        Self::from_spec(&species.ageing, seed, size, &metric)
    }

    /// As [`Bake::with_metric`] from an ageing spec alone, under the default limits.
    pub fn from_spec(
        spec: &super::AgeingSpec,
        seed: u64,
        size: u32,
        metric: &SurfaceMetric,
    ) -> Result<Bake> {
        Self::from_prepared(&Prepared::for_size(spec, size, metric)?, seed)
    }

    /// Bakes over shared [`Prepared`] data.
    pub fn from_prepared(prep: &Arc<Prepared>, seed: u64) -> Result<Bake> {
        Self::from_prepared_with_progress(prep, seed, &|_, _| true)
    }

    /// Bakes one generated item over shared [`Prepared`] data: its own base and its particles
    /// on its own skin (`item`, from [`Prepared::item_skin`] of the same `prep`), the bytes of
    /// [`super::Manager::from_prepared_for_item`]. Errors: [`Error::Argument`] `base` of
    /// another texel count.
    pub fn from_prepared_for_item(
        prep: &Arc<Prepared>,
        seed: u64,
        item: &ItemSkin,
    ) -> Result<Bake> {
        Self::from_prepared_for_item_with_progress(prep, seed, item, &|_, _| true)
    }

    /// [`Bake::from_prepared_for_item`] with progress and cancellation, as
    /// [`Bake::from_prepared_with_progress`].
    pub fn from_prepared_for_item_with_progress(
        prep: &Arc<Prepared>,
        seed: u64,
        item: &ItemSkin,
        progress: &dyn Fn(u64, u64) -> bool,
    ) -> Result<Bake> {
        let land = Some(Arc::clone(&item.landing));
        Self::run(prep, seed, Arc::clone(&item.base), land, progress)
    }

    /// [`Bake::from_prepared`] for one item whose base maps are `base` ([`Prepared::item_base`]:
    /// its own where a spawned branch joins its body). Errors: [`Error::Argument`] `base` of
    /// another texel count.
    pub fn from_prepared_with_base(
        prep: &Arc<Prepared>,
        seed: u64,
        base: Arc<super::base::BaseMaps>,
    ) -> Result<Bake> {
        Self::from_prepared_with_base_and_progress(prep, seed, base, &|_, _| true)
    }

    /// [`Bake::from_prepared_with_base`] with progress and cancellation, as
    /// [`Bake::from_prepared_with_progress`].
    pub fn from_prepared_with_base_and_progress(
        prep: &Arc<Prepared>,
        seed: u64,
        base: Arc<super::base::BaseMaps>,
        progress: &dyn Fn(u64, u64) -> bool,
    ) -> Result<Bake> {
        Self::run(prep, seed, base, None, progress)
    }

    /// [`Bake::from_prepared`] with progress and cancellation: `progress(steps_done,
    /// total_steps)` is called on this thread before the first simulation step and after each
    /// one (`total_steps` is [`Prepared::total_steps`], the same in every call); returning
    /// `false` stops the bake with [`Error::Cancelled`]. The result, when not cancelled, is the
    /// same bytes as [`Bake::from_prepared`] gives.
    ///
    /// A bake's cost is almost all in those steps (the shared [`Prepared`] data is made
    /// beforehand), and the steps cost about the same each, so they are an even measure of the
    /// work: at 4096² one step of a 10-day run (100 steps) is about a second on one core.
    pub fn from_prepared_with_progress(
        prep: &Arc<Prepared>,
        seed: u64,
        progress: &dyn Fn(u64, u64) -> bool,
    ) -> Result<Bake> {
        Self::run(prep, seed, Arc::clone(&prep.base), None, progress)
    }

    /// The run of item `seed` over `base`, landing on `land`, with progress.
    fn run(
        prep: &Arc<Prepared>,
        seed: u64,
        base: Arc<super::base::BaseMaps>,
        land: Option<Arc<Landing>>,
        progress: &dyn Fn(u64, u64) -> bool,
    ) -> Result<Bake> {
        let mut m = Manager::unrendered_for(prep, seed, base, land)?;
        m.run_to_end_with(progress)?;
        Ok(Self::finish(m))
    }

    /// Bakes the run of a live manager (same data, seed and recorded runtime seeds).
    pub fn from_manager(m: &Manager) -> Result<Bake> {
        Ok(Self::finish(m.replica()?))
    }

    fn finish(mut m: Manager) -> Bake {
        m.run_to_end();
        let prep = Arc::clone(m.prepared());
        let base = Arc::clone(m.base());
        let land = m.landing().cloned();
        let seed = m.seed();
        let s = prep.grid.size as usize;
        let (mut arrival, mut departure, mut coverage) = (Vec::new(), Vec::new(), Vec::new());
        for (a, d, c) in m.into_maps() {
            arrival.push(a);
            departure.push(d);
            coverage.push(c);
        }
        let tiles = arrival.iter().map(|a| composite::tile_min(a, s)).collect();
        let n = prep.spec.psystems.len().max(1);
        let layer_psystem: Vec<usize> = (0..arrival.len()).map(|l| l % n).collect();
        let ramps = layer_psystem
            .iter()
            .map(|&k| prep.ramps[k].clone())
            .collect();
        Bake {
            prep,
            base,
            land,
            seed,
            layer_psystem,
            ramps,
            arrival,
            departure,
            coverage,
            tiles,
        }
    }

    /// Texture edge in texels.
    pub fn size(&self) -> u32 {
        self.prep.grid.size
    }

    /// Run start, in days.
    pub fn start_time(&self) -> f32 {
        self.prep.spec.start_days
    }

    /// Run end, in days.
    pub fn end_time(&self) -> f32 {
        self.prep.spec.end_days
    }

    /// The live run's fixed step, in days.
    pub fn time_step(&self) -> f32 {
        self.prep.spec.time_step_days
    }

    /// Millimetres of displacement at height value 65535.
    pub fn height_scale_mm(&self) -> f32 {
        self.prep.spec.height_scale_mm
    }

    /// Number of layers: the p-systems, and as many again when the bake holds a manager's
    /// session layers (see the module doc).
    pub fn psystem_count(&self) -> usize {
        self.arrival.len()
    }

    /// Whether the bake holds session layers (made by [`Bake::from_manager`] after runtime
    /// seeds).
    pub fn has_session_layers(&self) -> bool {
        self.arrival.len() > self.prep.spec.psystems.len()
    }

    /// The base maps the item starts from (see [`Bake::from_prepared_with_base`]).
    pub fn base(&self) -> &Arc<super::base::BaseMaps> {
        &self.base
    }

    /// The item's skin its particles landed on ([`Bake::from_prepared_for_item`]); `None` for
    /// a species' run.
    pub fn landing(&self) -> Option<&Arc<Landing>> {
        self.land.as_ref()
    }

    /// The item seed the run was made for.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The shared data.
    pub fn prepared(&self) -> &Arc<Prepared> {
        &self.prep
    }

    /// Each layer's p-system name, in layer order.
    pub fn psystem_names(&self) -> Vec<&str> {
        self.layer_psystem
            .iter()
            .map(|&k| self.prep.spec.psystems[k].name.as_str())
            .collect()
    }

    /// The base texture, RGBA8 (alpha: smoothness, see [`super::base`]).
    pub fn base_albedo(&self) -> &[u8] {
        &self.base.albedo
    }

    /// The skin's relief before any ageing (`size²` values, encoded as [`Manager::height`]):
    /// what a composite shows where no p-system covers a texel.
    pub fn base_height(&self) -> &[u16] {
        &self.base.height
    }

    /// Arrival time in days per texel of p-system `k` (`f32::INFINITY`: never). Panics never;
    /// `None` for an unknown `k`.
    pub fn arrival_map(&self, k: usize) -> Option<&[f32]> {
        self.arrival.get(k).map(Vec::as_slice)
    }

    /// Departure (transition) time in days per texel of p-system `k` (`f32::INFINITY`: never);
    /// empty when the p-system has no transition.
    pub fn departure_map(&self, k: usize) -> Option<&[f32]> {
        self.departure.get(k).map(Vec::as_slice)
    }

    /// Coverage per texel of p-system `k`, 0–255 (the share of the texel its region takes up,
    /// multiplying the ramp's opacity: anti-aliased outlines); `None` for an unknown `k`.
    pub fn coverage_map(&self, k: usize) -> Option<&[u8]> {
        self.coverage.get(k).map(Vec::as_slice)
    }

    /// [`Bake::arrival_map`] quantised to `u16` (see the module doc for the scale).
    pub fn arrival_map_u16(&self, k: usize) -> Option<Vec<u16>> {
        self.arrival.get(k).map(|a| self.quantise(a))
    }

    /// [`Bake::departure_map`] quantised to `u16`.
    pub fn departure_map_u16(&self, k: usize) -> Option<Vec<u16>> {
        self.departure.get(k).map(|a| self.quantise(a))
    }

    /// Days per quantisation step of the `u16` maps.
    pub fn time_quantum(&self) -> f32 {
        ((self.end_time() - self.start_time()) / 65534.0).max(f32::MIN_POSITIVE)
    }

    fn quantise(&self, a: &[f32]) -> Vec<u16> {
        if a.is_empty() {
            let n = self.size() as usize;
            return vec![NEVER_U16; n * n];
        }
        let s = self.start_time();
        let inv = 1.0 / self.time_quantum();
        a.iter()
            .map(|&t| {
                if t.is_finite() {
                    ((t - s) * inv).round().clamp(0.0, 65534.0) as u16
                } else {
                    NEVER_U16
                }
            })
            .collect()
    }

    /// Each layer's sampled maturation ramp (RGBA8 and height tables over age).
    pub fn ramps(&self) -> &[Ramp] {
        &self.ramps
    }

    /// The texture at `t_days` (clamped to `[start, end]`), a pure function of `t_days`.
    /// `albedo` must hold `size² · 4` bytes and `height` `size²` values (see
    /// [`Manager`] for the height encoding). Errors: [`Error::Argument`] naming the buffer or
    /// `t_days`.
    pub fn composite(&self, t_days: f32, albedo: &mut [u8], height: &mut [u16]) -> Result<()> {
        self.composite_threads(t_days, albedo, height, None, 1)
    }

    /// Composites only the texels of `rect` at `t_days` into full-size `albedo` and `height`
    /// buffers (the rest is left as it was): a partial update after a live step's
    /// [`super::Manager::take_dirty`], or a shelf item that changed in one region.
    pub fn composite_rect(
        &self,
        t_days: f32,
        rect: super::Rect,
        albedo: &mut [u8],
        height: &mut [u16],
    ) -> Result<()> {
        let s = self.size() as usize;
        self.check_buffers(t_days, albedo.len(), height.len(), None)?;
        let (x0, y0) = (rect.x as usize, rect.y as usize);
        let (x1, y1) = (x0 + rect.w as usize, y0 + rect.h as usize);
        if x1 > s || y1 > s {
            return Err(Error::argument(
                "rect",
                format!("{rect:?} does not fit a {s}×{s} texture"),
            ));
        }
        let t = t_days.clamp(self.start_time(), self.end_time());
        let layers = self.layers();
        for y in y0..y1 {
            for x in x0..x1 {
                let i = y * s + x;
                let (h, _) =
                    composite::texel(&self.base, &layers, i, t, &mut albedo[i * 4..i * 4 + 4]);
                height[i] = h;
            }
        }
        Ok(())
    }

    /// The layers for the blend, bottom first.
    pub(crate) fn layers(&self) -> Vec<LayerView<'_>> {
        self.arrival
            .iter()
            .zip(&self.departure)
            .zip(&self.ramps)
            .zip(&self.layer_psystem)
            .zip(&self.coverage)
            .map(|((((a, d), r), &k), c)| LayerView {
                arrival: a,
                departure: d,
                ramp: r,
                defect: k as u8 + 1,
                coverage: c,
            })
            .collect()
    }

    fn check_buffers(
        &self,
        t_days: f32,
        albedo: usize,
        height: usize,
        defect: Option<usize>,
    ) -> Result<()> {
        let s = self.size() as usize;
        let n = s * s;
        if !t_days.is_finite() {
            return Err(Error::argument(
                "t_days",
                format!("must be a finite number (got {t_days})"),
            ));
        }
        if albedo != n * 4 {
            return Err(Error::argument(
                "albedo",
                format!("needs {} bytes (got {albedo})", n * 4),
            ));
        }
        if height != n {
            return Err(Error::argument(
                "height",
                format!("needs {n} values (got {height})"),
            ));
        }
        if let Some(d) = defect
            && d != n
        {
            return Err(Error::argument(
                "defect",
                format!("needs {n} bytes (got {d})"),
            ));
        }
        Ok(())
    }

    /// As [`Bake::composite`], also writing the defect mask (`size²` bytes) when given, split
    /// over `threads` threads by rows (the bytes do not depend on `threads`).
    pub fn composite_threads(
        &self,
        t_days: f32,
        albedo: &mut [u8],
        height: &mut [u16],
        defect: Option<&mut [u8]>,
        threads: usize,
    ) -> Result<()> {
        let s = self.size() as usize;
        self.check_buffers(
            t_days,
            albedo.len(),
            height.len(),
            defect.as_ref().map(|d| d.len()),
        )?;
        let t = t_days.clamp(self.start_time(), self.end_time());
        let layers = self.layers();
        let threads = threads.clamp(1, 64);
        let rows_per = s.div_ceil(threads);
        if threads == 1 {
            composite::rows(
                &self.base,
                &layers,
                Some(&self.tiles),
                s,
                0,
                s,
                t,
                albedo,
                height,
                defect,
            );
            return Ok(());
        }
        let mut defect_chunks: Vec<Option<&mut [u8]>> = match defect {
            Some(d) => d.chunks_mut(rows_per * s).map(Some).collect(),
            None => (0..threads).map(|_| None).collect(),
        };
        std::thread::scope(|sc| {
            for (c, ((a, h), d)) in albedo
                .chunks_mut(rows_per * s * 4)
                .zip(height.chunks_mut(rows_per * s))
                .zip(defect_chunks.iter_mut())
                .enumerate()
            {
                let layers = &layers;
                let base = &self.base;
                let tiles = &self.tiles;
                let y0 = c * rows_per;
                let y1 = (y0 + rows_per).min(s);
                let d = d.take();
                sc.spawn(move || {
                    composite::rows(base, layers, Some(tiles), s, y0, y1, t, a, h, d);
                });
            }
        });
        Ok(())
    }
}
