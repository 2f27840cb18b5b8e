//! # Baked base, live events: a session's additions composited tile by tile over a bake
//!
//! The scheduled ageing of an item is its [`Bake`] (a shader evaluates it; no CPU per frame).
//! What the session adds — runtime seeds such as a bruise where a participant squeezed the item,
//! and whatever they emit and trigger — runs live in the item's session group
//! ([`super::group`]: the same p-systems with their own random streams, so the bake stays valid).
//! Only the [`TILE_SIZE`]² tiles where a session layer ever covered a texel are composited on the
//! CPU, with the bake's layers below the session's, by the same per-texel blend as the live
//! [`Manager`](super::Manager):
//!
//! ```text
//! events (seed at step s) ──► session group: emission → propagation → transitions, per step
//!        covered / departed texels ──► their tiles join the session set (never leave it)
//! per displayed step: each session tile ◄── composite(bake layers ++ session layers, t)
//!        bytes that differ from the tile's last ones ──► changed (what to upload)
//! ```
//!
//! So the bake's texture with the session tiles pasted over it equals, byte for byte, a live
//! manager of the same item given the same seeds at the same steps, at every step; outside the
//! session tiles no session layer covers anything and the blend gives the bake's bytes. Seeking
//! backwards resets the session group and replays the recorded events, as the manager does.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;

use crate::{Error, Result};

use super::Rect;
use super::bake::Bake;
use super::composite::{self, LayerView};
use super::group::{Group, SeedEvent};
use super::manager::Prepared;

/// Edge of a session tile in texels (tiles at the right and bottom edges are cut to fit).
pub const TILE_SIZE: u32 = 32;

/// One session tile's current bytes.
#[derive(Debug, Clone)]
struct TileBuf {
    albedo: Vec<u8>,
    height: Vec<u16>,
    defect: Vec<u8>,
}

/// A composited session tile, as [`Session::tile`] lends it.
#[derive(Debug, Clone, Copy)]
pub struct TileView<'a> {
    /// Tile index, row-major over `tiles_per_row()²` tiles.
    pub index: u32,
    /// The texels the tile covers.
    pub rect: Rect,
    /// RGBA8 albedo, `rect.w · rect.h · 4` bytes, rows of `rect.w` texels.
    pub albedo: &'a [u8],
    /// Height map (encoding of [`super::Manager::height`]), `rect.w · rect.h` values.
    pub height: &'a [u16],
    /// Defect mask, `rect.w · rect.h` bytes.
    pub defect: &'a [u8],
}

/// A session over one item's bake: runtime seeds live, composited over the bake in tiles.
#[derive(Debug)]
pub struct Session {
    bake: Arc<Bake>,
    group: Option<Group>,
    events: Vec<SeedEvent>,
    steps_done: u64,
    time: f64,
    tiles: BTreeMap<u32, TileBuf>,
    changed: BTreeSet<u32>,
    touched: Vec<u32>,
    scratch: TileBuf,
}

impl Session {
    /// A session over `bake` (a bake of the scheduled ageing alone, at its start time).
    /// Errors: [`Error::Argument`] `bake` when it already holds session layers (a
    /// [`Bake::from_manager`] of a seeded manager).
    pub fn new(bake: Arc<Bake>) -> Result<Session> {
        if bake.has_session_layers() {
            return Err(Error::argument(
                "bake",
                "holds a manager's session layers; a session needs the bake of the scheduled ageing alone",
            ));
        }
        let time = f64::from(bake.start_time());
        Ok(Session {
            bake,
            group: None,
            events: Vec::new(),
            steps_done: 0,
            time,
            tiles: BTreeMap::new(),
            changed: BTreeSet::new(),
            touched: Vec::new(),
            scratch: TileBuf {
                albedo: Vec::new(),
                height: Vec::new(),
                defect: Vec::new(),
            },
        })
    }

    /// The bake below.
    pub fn bake(&self) -> &Arc<Bake> {
        &self.bake
    }

    fn prep(&self) -> &Arc<Prepared> {
        self.bake.prepared()
    }

    /// Texture edge in texels.
    pub fn size(&self) -> u32 {
        self.bake.size()
    }

    /// Tiles per row (and per column).
    pub fn tiles_per_row(&self) -> u32 {
        self.size().div_ceil(TILE_SIZE)
    }

    /// The texels of tile `index` (`None` past the last tile).
    pub fn tile_rect(&self, index: u32) -> Option<Rect> {
        let (s, n) = (self.size(), self.tiles_per_row());
        if index >= n * n {
            return None;
        }
        let (x, y) = ((index % n) * TILE_SIZE, (index / n) * TILE_SIZE);
        Some(Rect {
            x,
            y,
            w: TILE_SIZE.min(s - x),
            h: TILE_SIZE.min(s - y),
        })
    }

    /// The requested time in days.
    pub fn time(&self) -> f32 {
        self.time as f32
    }

    /// Time of the state shown (the last completed step), in days.
    pub fn sim_time(&self) -> f32 {
        self.prep().step_time(self.steps_done)
    }

    /// Simulation steps completed.
    pub fn steps_done(&self) -> u64 {
        self.steps_done
    }

    /// Runtime seeds recorded so far.
    pub fn event_count(&self) -> usize {
        self.events.len()
    }

    /// Whether any runtime seed was made (a session with none costs nothing per step).
    pub fn is_active(&self) -> bool {
        self.group.is_some()
    }

    /// Session tiles (those a session layer ever covered a texel of), ascending.
    pub fn session_tiles(&self) -> impl Iterator<Item = u32> + '_ {
        self.tiles.keys().copied()
    }

    /// Tile `index`'s bytes, if it is a session tile.
    pub fn tile(&self, index: u32) -> Option<TileView<'_>> {
        let b = self.tiles.get(&index)?;
        Some(TileView {
            index,
            rect: self.tile_rect(index)?,
            albedo: &b.albedo,
            height: &b.height,
            defect: &b.defect,
        })
    }

    /// The session tiles whose bytes changed since the last call (new ones included),
    /// ascending.
    pub fn take_changed(&mut self) -> Vec<u32> {
        std::mem::take(&mut self.changed).into_iter().collect()
    }

    /// Starts particles of `psystem` at atlas point `(u, v)` now (at [`Session::sim_time`]),
    /// exactly as [`super::Manager::seed_particles`] does in a live manager, in the session
    /// layers. Recorded: seeks replay it. Errors: those of `Manager::seed_particles`.
    pub fn seed_particles(&mut self, psystem: &str, u: f32, v: f32, radius_m: f32) -> Result<()> {
        let (k, texel, radius_mm) = self.prep().resolve_seed(psystem, u, v, radius_m)?;
        self.seed_resolved(k, texel, radius_mm)
    }

    /// A seed already checked by [`Prepared::resolve_seed`].
    pub(crate) fn seed_resolved(&mut self, k: usize, texel: usize, radius_mm: f32) -> Result<()> {
        let ev = SeedEvent {
            step: self.steps_done,
            k,
            texel,
            radius_mm,
        };
        let prep = Arc::clone(self.bake.prepared());
        let seed = self.bake.seed();
        let land = self.bake.landing().cloned();
        let g = self
            .group
            .get_or_insert_with(|| Group::session(&prep, seed, land));
        g.ensure(&prep, k, self.steps_done)?;
        self.events.push(ev);
        self.apply(ev);
        self.refresh();
        Ok(())
    }

    /// Advances by `dt_days` (≥ 0; as [`super::Manager::step`]).
    pub fn step(&mut self, dt_days: f32) -> Result<()> {
        if !(dt_days.is_finite() && dt_days >= 0.0) {
            return Err(Error::argument(
                "dt_days",
                format!("must be a finite number >= 0 (got {dt_days})"),
            ));
        }
        let end = f64::from(self.bake.end_time());
        self.time = (self.time + f64::from(dt_days)).min(end);
        let target = self.prep().steps_for(self.time);
        self.advance_to(target);
        Ok(())
    }

    /// Goes to `t_days` (clamped to the run), backwards by replaying the recorded events; equals
    /// stepping there (as [`super::Manager::seek`]).
    pub fn seek(&mut self, t_days: f32) -> Result<()> {
        if !t_days.is_finite() {
            return Err(Error::argument(
                "t_days",
                format!("must be a finite number (got {t_days})"),
            ));
        }
        let t = f64::from(t_days.clamp(self.bake.start_time(), self.bake.end_time()));
        let target = self.prep().steps_for(t);
        if target < self.steps_done {
            self.reset();
        }
        self.time = t;
        self.advance_to(target);
        Ok(())
    }

    fn reset(&mut self) {
        let prep = Arc::clone(self.bake.prepared());
        if let Some(g) = &mut self.group {
            g.reset(&prep, self.bake.seed());
        }
        self.steps_done = 0;
        for ev in self.events.clone().into_iter().filter(|e| e.step == 0) {
            self.apply(ev);
        }
        self.refresh();
    }

    fn advance_to(&mut self, target: u64) {
        if target <= self.steps_done {
            return;
        }
        let prep = Arc::clone(self.bake.prepared());
        while self.steps_done < target {
            let s = self.steps_done;
            let (t0, t1) = (prep.step_time(s), prep.step_time(s + 1));
            if let Some(g) = &mut self.group {
                g.run_phase(&prep, t0, t1, &mut self.touched);
                g.end_step(t1, Some(&mut self.touched));
            }
            self.steps_done += 1;
            self.mark_touched();
            let due: Vec<SeedEvent> = self
                .events
                .iter()
                .filter(|e| e.step == self.steps_done)
                .copied()
                .collect();
            for ev in due {
                self.apply(ev);
            }
        }
        if self.group.is_some() {
            self.refresh();
        }
    }

    /// Applies a recorded seed (the session group exists: the first seed made it).
    fn apply(&mut self, ev: SeedEvent) {
        let prep = Arc::clone(self.bake.prepared());
        let t = prep.step_time(ev.step);
        if let Some(g) = &mut self.group {
            g.apply_seed(&prep, ev, t, &mut self.touched);
        }
        self.mark_touched();
    }

    /// Adds the tiles of the touched texels to the session set.
    fn mark_touched(&mut self) {
        let s = self.size();
        let n = self.tiles_per_row();
        for &i in &self.touched {
            let (x, y) = (i % s, i / s);
            let tile = (y / TILE_SIZE) * n + x / TILE_SIZE;
            self.tiles.entry(tile).or_insert_with(|| TileBuf {
                albedo: Vec::new(),
                height: Vec::new(),
                defect: Vec::new(),
            });
        }
        self.touched.clear();
    }

    /// Composites every session tile at the displayed time; those whose bytes changed are
    /// marked for [`Session::take_changed`].
    fn refresh(&mut self) {
        let t = self.sim_time();
        let s = self.size() as usize;
        let n = self.tiles_per_row();
        let prep = self.bake.prepared();
        let mut layers: Vec<LayerView<'_>> = self.bake.layers();
        if let Some(g) = &self.group {
            layers.extend(g.layers(prep));
        }
        let base = &**self.bake.base();
        let scratch = &mut self.scratch;
        for (&index, buf) in &mut self.tiles {
            let (x0, y0) = ((index % n) * TILE_SIZE, (index / n) * TILE_SIZE);
            let (x0, y0) = (x0 as usize, y0 as usize);
            let (x1, y1) = (
                (x0 + TILE_SIZE as usize).min(s),
                (y0 + TILE_SIZE as usize).min(s),
            );
            let len = (x1 - x0) * (y1 - y0);
            scratch.albedo.resize(len * 4, 0);
            scratch.height.resize(len, 0);
            scratch.defect.resize(len, 0);
            let mut o = 0;
            for y in y0..y1 {
                for x in x0..x1 {
                    let i = y * s + x;
                    let (h, d) = composite::texel(
                        base,
                        &layers,
                        i,
                        t,
                        &mut scratch.albedo[o * 4..o * 4 + 4],
                    );
                    scratch.height[o] = h;
                    scratch.defect[o] = d;
                    o += 1;
                }
            }
            if buf.albedo != scratch.albedo
                || buf.height != scratch.height
                || buf.defect != scratch.defect
            {
                std::mem::swap(buf, scratch);
                self.changed.insert(index);
            }
        }
    }

    /// The whole texture as shown: the bake at [`Session::sim_time`] with the session tiles
    /// pasted over it (what the GPU's baked path plus the uploaded tiles display, computed on
    /// the CPU). Buffers as [`Bake::composite_threads`]; errors name the buffer.
    pub fn render(&self, albedo: &mut [u8], height: &mut [u16], defect: &mut [u8]) -> Result<()> {
        self.bake
            .composite_threads(self.sim_time(), albedo, height, Some(defect), 1)?;
        let s = self.size() as usize;
        for index in self.tiles.keys() {
            let Some(tv) = self.tile(*index) else {
                continue;
            };
            let (x0, y0, w) = (tv.rect.x as usize, tv.rect.y as usize, tv.rect.w as usize);
            for r in 0..tv.rect.h as usize {
                let i = (y0 + r) * s + x0;
                albedo[i * 4..(i + w) * 4].copy_from_slice(&tv.albedo[r * w * 4..(r + 1) * w * 4]);
                height[i..i + w].copy_from_slice(&tv.height[r * w..(r + 1) * w]);
                defect[i..i + w].copy_from_slice(&tv.defect[r * w..(r + 1) * w]);
            }
        }
        Ok(())
    }
}
