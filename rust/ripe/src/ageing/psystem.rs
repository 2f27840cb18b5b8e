//! # A p-system's state (paper §III-B, Fig. 7)
//!
//! Per texel: when the p-system covered it (`arrival`), when it passed to another p-system
//! (`departure`, only for p-systems with a transition), and packed in one [`Cell`] for the
//! front: the tentative arrival, the distance walked from the particle's origin, the particle's
//! id and the cached map values; a bit set says which texels are done.
//! Plus the particles (origin texels that may emit), the front (a radix heap of tentative
//! arrivals, [`super::propagation`]), the pending transitions (a min-heap of departures) and the
//! maturing band (texels younger than the ramp, in arrival order) that the live composite must
//! refresh each step. A part p-system ([`PSystemSpec::part`]) also holds its region's texels
//! with their onsets ([`part_onsets`]), queued on the front at the initial phase.
//!
//! Emission and probability maps are evaluated lazily, once per texel the front or an emission
//! touches, so a step costs in proportion to the active front rather than to the texture.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, VecDeque};

use crate::Limits;
use crate::rng::{self, ChaCha8Rng, mix64};

use super::field::Compiled;
use super::grid::Grid;
use super::queue::{RadixHeap, from_ord_bits, ord_bits};
use super::spec::{AgeingSpec, PSystemSpec, PartAgeing, PartEnd};
use crate::stages::atlas;

/// A transition resolved to an index.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Transition {
    pub to: usize,
    pub after: f32,
    pub probability: f32,
}

/// A map of `mask × probability`, evaluated lazily per texel and cached in the texel's
/// [`Cell`] quantised to 16 bits (0 = not evaluated yet).
#[derive(Debug, Clone)]
pub(crate) struct LazyMap {
    mask: Compiled,
    prob: Compiled,
    constant: bool,
}

impl LazyMap {
    fn new(mask: Compiled, prob: Compiled) -> LazyMap {
        let constant = mask.is_one() && prob.is_one();
        LazyMap {
            mask,
            prob,
            constant,
        }
    }

    /// The map's value at texel `i`, in `[0, 1]` (0 outside every chart), from the texel's
    /// cached `slot`; with the value to cache in the slot when it was evaluated now (the slot
    /// is only written then, so a texel whose map is constant or cached stays unwritten).
    #[inline]
    pub fn get(&self, grid: &Grid, i: usize, slot: u16) -> (f32, Option<u16>) {
        if grid.chart[i] == super::grid::NO_CHART {
            return (0.0, None);
        }
        if self.constant {
            return (1.0, None);
        }
        if slot != 0 {
            return (f32::from(slot - 1) / 65534.0, None);
        }
        let (u, v) = grid.local_uv(i);
        let w = self.mask.eval(u, v) * self.prob.eval(u, v);
        let q = (w * 65534.0 + 0.5) as u16;
        (f32::from(q) / 65534.0, Some(q + 1))
    }
}

/// What the front keeps per texel, packed so that one cache line serves a visit.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Cell {
    /// Tentative arrival (final once the texel is done).
    pub t: f32,
    /// mm walked from the particle's origin.
    pub dist: f32,
    /// The particle's id.
    pub origin: u32,
    /// From the point the front started from (a particle's landing point, the texel a
    /// transition handed over, a seed's centre) to this texel, in mm of the surface (`u`, `v`),
    /// within the exact start of [`super::propagation`]; [`super::propagation::FAR`] beyond.
    pub ray: [f32; 2],
    /// Cached propagation map value.
    pub prop: u16,
    /// Cached emission map value.
    pub emit: u16,
    /// Cached front-roughness speed factor (0 = not evaluated yet).
    pub rough: u16,
}

/// A texel no front reached yet and no map evaluated at.
const FRESH: Cell = Cell {
    t: f32::INFINITY,
    dist: 0.0,
    origin: 0,
    ray: [0.0; 2],
    prop: 0,
    emit: 0,
    rough: 0,
};

/// Texels a [`Cells`] block holds: `2^BLOCK_SHIFT` consecutive texels of a row (at most two
/// rows where the width is not a multiple of it), 1,792 bytes.
const BLOCK_SHIFT: u32 = 6;
const BLOCK: usize = 1 << BLOCK_SHIFT;

/// The front's per-texel [`Cell`]s, made on first write: texels in blocks of [`BLOCK`], a block
/// allocated (all [`FRESH`]) when one of its texels is first written, an unallocated block
/// reading as [`FRESH`]. A front, an emission or a map evaluation touches a few blocks around
/// its texels, so a p-system that has not started, or covers a few spots, holds almost nothing;
/// what it reads and writes is the same as a full array's, so the ageing's bytes are unchanged.
///
/// Blocks of 64 texels, not runs of rows: a run of whole rows (1,024 texels, four rows at 256²)
/// made a part's narrow atlas rectangle (Granny Smith's stalk, 31 × 51 texels at 256²) hold 13
/// runs, 364 KiB, where blocks hold 51–102 of 1.75 KiB; a spot likewise. A spawn keeps every
/// live manager it makes, so each page one writes is a fresh one the kernel faults in and
/// zeroes: that, not the instructions, was most of a new manager's cost. The table is of
/// `Option<Box<_>>`, all `None` (zero bits): its pages too are only faulted in where written.
#[derive(Debug, Clone)]
pub(crate) struct Cells {
    /// Per block: its cells, or `None` while fresh.
    blocks: Vec<Option<Box<[Cell; BLOCK]>>>,
    len: usize,
}

impl Cells {
    /// `len` fresh cells, none allocated.
    fn new(len: usize) -> Cells {
        Cells {
            blocks: vec![None; len.div_ceil(BLOCK)],
            len,
        }
    }

    /// Back to fresh, keeping every allocated texel's map caches (they depend only on the texel
    /// and the seed).
    fn reset(&mut self) {
        for c in self.blocks.iter_mut().flatten().flat_map(|b| b.iter_mut()) {
            *c = Cell {
                prop: c.prop,
                emit: c.emit,
                rough: c.rough,
                ..FRESH
            };
        }
    }

    /// Bytes held: the block table and the allocated blocks.
    fn heap_bytes(&self) -> usize {
        self.blocks.capacity() * std::mem::size_of::<Option<Box<[Cell; BLOCK]>>>()
            + self.blocks.iter().flatten().count() * std::mem::size_of::<[Cell; BLOCK]>()
    }
}

/// A block of fresh cells (a texel's first write).
#[cold]
#[inline(never)]
fn fresh_block() -> Box<[Cell; BLOCK]> {
    Box::new([FRESH; BLOCK])
}

impl std::ops::Index<usize> for Cells {
    type Output = Cell;

    #[inline]
    fn index(&self, i: usize) -> &Cell {
        debug_assert!(i < self.len, "texel {i} of {}", self.len);
        match &self.blocks[i >> BLOCK_SHIFT] {
            Some(b) => &b[i & (BLOCK - 1)],
            None => &FRESH,
        }
    }
}

impl std::ops::IndexMut<usize> for Cells {
    #[inline]
    fn index_mut(&mut self, i: usize) -> &mut Cell {
        debug_assert!(i < self.len, "texel {i} of {}", self.len);
        let b = self.blocks[i >> BLOCK_SHIFT].get_or_insert_with(fresh_block);
        &mut b[i & (BLOCK - 1)]
    }
}

/// Orders `f32` keys (any sign) with a texel as a `u64` for the transition heap.
#[inline]
pub(crate) fn ord_key(t: f32, texel: usize) -> u64 {
    (u64::from(ord_bits(t)) << 32) | texel as u64
}

/// Inverse of [`ord_key`].
#[inline]
pub(crate) fn key_time(k: u64) -> (f32, usize) {
    (from_ord_bits((k >> 32) as u32), (k & 0xffff_ffff) as usize)
}

/// One p-system's parameters and state.
#[derive(Debug, Clone)]
pub(crate) struct PSystem {
    pub start: f32,
    pub end: f32,
    pub initial: u32,
    pub initial_done: bool,
    /// A part p-system's texels and their onsets, in texel order (empty for a skin p-system).
    pub part_onsets: Vec<(f32, u32)>,
    pub spontaneous: f32,
    pub emit_rate: f32,
    pub emit_distance: f32,
    pub prop_rate: f32,
    pub prop_distance: f32,
    pub roughness: f32,
    pub ramp_duration: f32,
    pub transition: Option<Transition>,
    pub emit_map: LazyMap,
    pub prop_map: LazyMap,
    /// Texels of the texture.
    pub texels: usize,
    /// Final arrival per texel (`f32::INFINITY` until covered); empty until the first texel is
    /// covered ([`PSystem::set_arrival`], read through [`PSystem::arrival_map`]).
    pub arrival: Vec<f32>,
    /// Departure per texel (`f32::INFINITY` until it passes on); empty until the first texel
    /// departs, and always when the p-system has no transition (nothing ever departs).
    pub departure: Vec<f32>,
    /// How much of each texel the covered region takes up, 0–255 (anti-aliased edges where a
    /// front stopped inside a texel; tentative until the texel is covered); empty (255
    /// everywhere) until the first texel is queued.
    pub cov: Vec<u8>,
    pub done: Vec<u64>,
    /// The front's state per texel, allocated in runs as the front first reaches them.
    pub cells: Cells,
    pub front: RadixHeap,
    pub pending: BinaryHeap<Reverse<u64>>,
    pub particles: Vec<u32>,
    pub next_id: u32,
    pub maturing: VecDeque<(f32, u32)>,
    pub rng: ChaCha8Rng,
    /// The species' front-roughness noise for this p-system (shared by its items).
    pub rough_noise: std::sync::Arc<super::field::SharedNoise>,
    pub transition_key: u64,
    pub covered: u64,
    /// The item's skin, where its particles land ([`super::emission::Landing`]); `None` for a
    /// species' run without an item (every owned texel, by the grid's area).
    pub land: Option<std::sync::Arc<super::emission::Landing>>,
}

impl PSystem {
    /// Builds p-system `k` of a validated spec for an item `seed` on `grid`.
    pub fn new(
        spec: &AgeingSpec,
        k: usize,
        seed: u64,
        grid: &Grid,
        limits: &Limits,
        rough_noise: std::sync::Arc<super::field::SharedNoise>,
    ) -> Result<PSystem, String> {
        let p: &PSystemSpec = &spec.psystems[k];
        let n = grid.len();
        let key = mix64(seed ^ mix64(k as u64 ^ 0xa6e1));
        let compile = |f, salt: u64| Compiled::new(f, mix64(key ^ salt), limits);
        let emit_map = LazyMap::new(
            compile(&p.emission.mask, 1)?,
            compile(&p.emission.probability, 2)?,
        );
        let prop_map = LazyMap::new(
            compile(&p.propagation.mask, 3)?,
            compile(&p.propagation.probability, 4)?,
        );
        let transition = p.transition.as_ref().and_then(|t| {
            spec.psystem_index(&t.to).map(|to| Transition {
                to,
                after: t.after_days,
                probability: t.probability,
            })
        });
        let start = p.start_days.unwrap_or(spec.start_days).max(spec.start_days);
        let end = p.end_days.unwrap_or(spec.end_days);
        // A part texel whose onset falls at or after the p-system's end is never covered, as a
        // front stops at the end (propagation's `spread_from`).
        let part_onsets = match &p.part {
            Some(part) => {
                let mut o = part_onsets(part, start, grid, mix64(key ^ 5), limits)?;
                o.retain(|&(t, _)| t < end);
                o
            }
            None => Vec::new(),
        };
        Ok(PSystem {
            start,
            end,
            initial: p.initial_particles,
            initial_done: false,
            part_onsets,
            spontaneous: p.emission.spontaneous_per_day,
            emit_rate: p.emission.rate_per_day,
            emit_distance: p.emission.distance_mm,
            prop_rate: p.propagation.rate_mm_per_day,
            prop_distance: p.propagation.distance_mm,
            roughness: p.propagation.roughness,
            ramp_duration: p.maturation.keys.last().map_or(0.0, |k| k.age_days),
            transition,
            emit_map,
            prop_map,
            texels: n,
            arrival: Vec::new(),
            departure: Vec::new(),
            cov: Vec::new(),
            done: vec![0; n.div_ceil(64)],
            cells: Cells::new(n),
            front: RadixHeap::default(),
            pending: BinaryHeap::new(),
            particles: Vec::new(),
            next_id: 0,
            maturing: VecDeque::new(),
            rng: rng::stream(seed, "ageing.psystem", k as u64),
            rough_noise,
            transition_key: mix64(key ^ 0x7472_616e),
            covered: 0,
            land: None,
        })
    }

    /// Back to the state before the first step (same seed).
    pub fn reset(&mut self, seed: u64, k: usize) {
        self.initial_done = false;
        self.arrival.fill(f32::INFINITY);
        self.departure.fill(f32::INFINITY);
        self.cov.fill(255);
        self.done.fill(0);
        self.cells.reset();
        self.front.clear();
        self.pending.clear();
        self.particles.clear();
        self.next_id = 0;
        self.maturing.clear();
        self.rng = rng::stream(seed, "ageing.psystem", k as u64);
        self.covered = 0;
    }

    /// Whether the particle `origin`'s texels pass over (a fixed draw per particle).
    #[inline]
    pub fn passes(&self, origin: u32) -> bool {
        match self.transition {
            Some(t) if t.probability >= 1.0 => true,
            Some(t) => {
                let h = mix64(self.transition_key ^ u64::from(origin));
                ((h >> 40) as f32 * (1.0 / 16_777_216.0)) < t.probability
            }
            None => false,
        }
    }

    /// Whether texel `i` is covered (its arrival final).
    #[inline]
    pub fn is_done(&self, i: usize) -> bool {
        self.done[i >> 6] & (1 << (i & 63)) != 0
    }

    /// Marks texel `i` covered.
    #[inline]
    pub fn set_done(&mut self, i: usize) {
        self.done[i >> 6] |= 1 << (i & 63);
    }

    /// The particle id of texel `i` (0 where ids are not kept).
    #[inline]
    pub fn origin_of(&self, i: usize) -> u32 {
        self.cells[i].origin
    }

    /// The emission map at texel `i`.
    #[inline]
    pub fn emit_weight(&mut self, grid: &Grid, i: usize) -> f32 {
        let (w, slot) = self.emit_map.get(grid, i, self.cells[i].emit);
        if let Some(q) = slot {
            self.cells[i].emit = q;
        }
        w
    }

    /// The propagation map at texel `i`.
    #[inline]
    pub fn prop_weight(&mut self, grid: &Grid, i: usize) -> f32 {
        self.prop_weight_cached(grid, i, self.cells[i].prop)
    }

    /// [`Self::prop_weight`] given the texel's cached slot as read from its cell (`slot`), so a
    /// caller holding the cell reads it once.
    #[inline]
    pub fn prop_weight_cached(&mut self, grid: &Grid, i: usize, slot: u16) -> f32 {
        let (w, slot) = self.prop_map.get(grid, i, slot);
        if let Some(q) = slot {
            self.cells[i].prop = q;
        }
        w
    }

    /// The front's speed factor at texel `i` from the roughness noise, in `(0, 1]`, given the
    /// factor cached in the texel's cell as the caller read it (`c`, 0 = not evaluated yet).
    #[inline]
    pub fn rough_weight(&mut self, grid: &Grid, i: usize, c: u16) -> f32 {
        if c != 0 {
            return f32::from(c) / 65535.0;
        }
        let h = self.rough_noise.at(grid, i);
        let g = (1.0 - self.roughness * h).max(1.0 / 65535.0);
        let q = ((g * 65535.0 + 0.5) as u16).max(1);
        self.cells[i].rough = q;
        f32::from(q) / 65535.0
    }

    /// Queues texel `i` to start a particle (or a front) at time `t` with walked distance `d`,
    /// `ray` from its anchor (mm) and coverage `cov` (0–255). Returns whether it was queued
    /// (not already covered or reached earlier).
    #[inline]
    pub fn queue(&mut self, i: usize, t: f32, d: f32, ray: [f32; 2], origin: u32, cov: u8) -> bool {
        if self.is_done(i) || self.cells[i].t <= t {
            return false;
        }
        let c = &mut self.cells[i];
        c.t = self.front.push(t, i);
        c.dist = d;
        c.ray = ray;
        c.origin = origin;
        self.set_cov(i, cov);
        true
    }

    /// Records texel `i`'s coverage (the map is made at the first).
    #[inline]
    pub fn set_cov(&mut self, i: usize, cov: u8) {
        if self.cov.is_empty() {
            self.cov = vec![255; self.texels];
        }
        self.cov[i] = cov;
    }

    /// Records texel `i`'s arrival (the map is made at the first).
    #[inline]
    pub fn set_arrival(&mut self, i: usize, t: f32) {
        if self.arrival.is_empty() {
            self.arrival = vec![f32::INFINITY; self.texels];
        }
        self.arrival[i] = t;
    }

    /// Records texel `i`'s departure (the map is made at the first).
    #[inline]
    pub fn set_departure(&mut self, i: usize, t: f32) {
        if self.departure.is_empty() {
            self.departure = vec![f32::INFINITY; self.texels];
        }
        self.departure[i] = t;
    }

    /// Whether any texel has been covered since the start or the last reset (arrivals are set
    /// only by a covering, which counts it); until then every arrival is `f32::INFINITY`.
    pub fn has_covered(&self) -> bool {
        self.covered > 0
    }

    /// The arrival per texel, `fresh` (every texel `f32::INFINITY`, [`Prepared`]'s) while
    /// nothing is covered.
    ///
    /// [`Prepared`]: super::Prepared
    pub fn arrival_map<'a>(&'a self, fresh: &'a [f32]) -> &'a [f32] {
        if self.arrival.is_empty() {
            fresh
        } else {
            &self.arrival
        }
    }

    /// The departure per texel: empty when the p-system has no transition, `fresh` (every
    /// texel `f32::INFINITY`) while nothing departed.
    pub fn departure_map<'a>(&'a self, fresh: &'a [f32]) -> &'a [f32] {
        if self.departure.is_empty() && self.transition.is_some() {
            fresh
        } else {
            &self.departure
        }
    }

    /// The `(arrival, departure, coverage)` maps, consumed, made full-size where they were not
    /// yet (departure stays empty without a transition).
    pub fn into_maps(self) -> (Vec<f32>, Vec<f32>, Vec<u8>) {
        let n = self.texels;
        let full = |v: Vec<f32>| {
            if v.is_empty() {
                vec![f32::INFINITY; n]
            } else {
                v
            }
        };
        let departure = if self.transition.is_some() {
            full(self.departure)
        } else {
            self.departure
        };
        let cov = if self.cov.is_empty() {
            vec![255; n]
        } else {
            self.cov
        };
        (full(self.arrival), departure, cov)
    }

    /// The ray from a spontaneous particle's landing point to the centre of its texel `i`
    /// (mm): the point is uniform over the texel, drawn from the particle's id so that fronts
    /// start anywhere in a texel, not on the texel lattice (a lattice of centres gives every
    /// spot the grid's 8-fold symmetry).
    pub fn landing_ray(&self, grid: &Grid, i: usize, id: u32) -> [f32; 2] {
        let h = mix64(self.transition_key ^ 0x6c61_6e64 ^ (u64::from(id) << 32 | i as u64));
        let unit = |b: u64| (b & 0xff_ffff) as f32 * (1.0 / 16_777_216.0) - 0.5;
        [-unit(h) * grid.mm_u(i), -unit(h >> 32) * grid.mm_v(i)]
    }

    /// Bytes this p-system holds on the heap: the capacities of its vectors and heaps (the
    /// shared roughness noise and the compiled maps not counted).
    pub fn heap_bytes(&self) -> usize {
        use std::mem::size_of;
        self.part_onsets.capacity() * size_of::<(f32, u32)>()
            + self.arrival.capacity() * size_of::<f32>()
            + self.departure.capacity() * size_of::<f32>()
            + self.cov.capacity()
            + self.done.capacity() * size_of::<u64>()
            + self.cells.heap_bytes()
            + self.front.heap_bytes()
            + self.pending.capacity() * size_of::<u64>()
            + self.particles.capacity() * size_of::<u32>()
            + self.maturing.capacity() * size_of::<(f32, u32)>()
    }

    /// A fresh particle id.
    pub fn new_id(&mut self) -> u32 {
        let id = self.next_id;
        self.next_id = self.next_id.wrapping_add(1);
        id
    }
}

/// The texels of a part p-system's region (those of the part's atlas rectangle outside every
/// chart of `grid`, as [`super::base`] paints them) with their onsets: `start` plus
/// `spread_days` times the distance from the `from` end plus `jitter_days` times a fibre noise
/// keyed by `key` (see [`PartAgeing`]).
pub(crate) fn part_onsets(
    part: &PartAgeing,
    start: f32,
    grid: &Grid,
    key: u64,
    limits: &Limits,
) -> Result<Vec<(f32, u32)>, String> {
    let noise = Compiled::new(&super::base::part_fibres(0), key, limits)?;
    let rect = atlas::part_rect(part.region.kind());
    let s = grid.size as usize;
    let span = |a: f32, b: f32| {
        let lo = ((a * s as f32 - 0.5).floor().max(0.0)) as usize;
        let hi = (((b * s as f32 - 0.5).ceil() + 1.0).max(0.0) as usize).min(s);
        lo..hi
    };
    let mut out = Vec::new();
    for y in span(rect.v0, rect.v1) {
        for x in span(rect.u0, rect.u1) {
            let i = y * s + x;
            let uv = [(x as f32 + 0.5) / s as f32, (y as f32 + 0.5) / s as f32];
            if grid.chart[i] != super::grid::NO_CHART || !rect.contains(uv) {
                continue;
            }
            let [u, v] = rect.to_local(uv).map(|c| c.clamp(0.0, 1.0));
            let d = match part.from {
                PartEnd::Tip => 1.0 - v,
                PartEnd::Base => v,
            };
            let t = start + part.spread_days * d + part.jitter_days * noise.eval(u, v);
            out.push((t, i as u32));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_order_like_their_times() {
        let ts = [-3.5f32, -0.0, 0.0, 0.25, 1.0, 7.5, 1e9];
        for w in ts.windows(2) {
            assert!(ord_key(w[0], 9) <= ord_key(w[1], 1) || w[0] == w[1]);
        }
        for &t in &ts {
            let (b, i) = key_time(ord_key(t, 12345));
            assert_eq!((b.to_bits(), i), (t.to_bits(), 12345));
        }
        assert!(ord_key(1.0, 1) < ord_key(1.0, 2));
    }

    /// Lazy cells read and write as a full vector would (a texel count that is not a multiple
    /// of the block, so the last block is short of texels), and a reset keeps exactly the map
    /// caches.
    #[test]
    fn lazy_cells_behave_like_a_vector() {
        let n = 50 * BLOCK + 37;
        let mut lazy = Cells::new(n);
        let mut full = vec![FRESH; n];
        let mut r = rng::stream(5, "cells", 0);
        for step in 0..5000u32 {
            let i = (crate::rng::RngCore::next_u32(&mut r) as usize) % n;
            if step % 3 == 0 {
                let (a, b) = (lazy[i], full[i]);
                assert_eq!(format!("{a:?}"), format!("{b:?}"), "texel {i}");
            } else {
                let v = step as f32 * 0.25;
                for c in [&mut lazy[i], &mut full[i]] {
                    c.t = v;
                    c.origin = step;
                    c.emit = (step % 7) as u16;
                    c.rough = (step % 5) as u16;
                }
            }
        }
        lazy.reset();
        for c in &mut full {
            *c = Cell {
                prop: c.prop,
                emit: c.emit,
                rough: c.rough,
                ..FRESH
            };
        }
        for (i, b) in full.iter().enumerate() {
            assert_eq!(format!("{:?}", lazy[i]), format!("{b:?}"), "texel {i}");
        }
        // Reading never allocates; a write allocates its block alone.
        let mut fresh = Cells::new(n);
        let _ = fresh[n - 1];
        assert!(fresh.blocks.iter().all(Option::is_none));
        fresh[n - 1].t = 1.0;
        fresh[BLOCK - 1].t = 1.0;
        let made: Vec<usize> = (0..fresh.blocks.len())
            .filter(|&k| fresh.blocks[k].is_some())
            .collect();
        assert_eq!(made, [0, n / BLOCK]);
        assert_eq!(fresh[n - 1].t, 1.0);
        assert_eq!(fresh[n - 2].t, f32::INFINITY);
    }

    /// A live manager made from a shared preparation holds the fronts' cells only where its
    /// p-systems have touched texels, far less than every texel of every p-system (what it held
    /// before the cells were lazy: `n · p-systems · size_of::<Cell>()` alone).
    #[test]
    fn a_fresh_manager_holds_few_cells() {
        let species = crate::presets::builtin("granny_smith").unwrap();
        let size = 128;
        let metric = crate::shape::surface_metric(&species, size).unwrap();
        let prep =
            super::super::Prepared::new(&species.ageing, &metric, &Limits::default()).unwrap();
        let mut m = super::super::Manager::from_prepared(&prep, 3).unwrap();
        let n = (size * size) as usize;
        let eager_cells = n * species.ageing.psystems.len() * std::mem::size_of::<Cell>();
        let fresh = m.heap_bytes();
        assert!(
            fresh * 2 < eager_cells,
            "fresh manager {fresh} B, eager cells {eager_cells} B"
        );
        // The outputs alone: albedo, height, defect mask.
        assert!(fresh >= n * 7, "heap_bytes {fresh} B misses the outputs");
        // Maps not made yet still read as full ones: every texel uncovered, none departed.
        for (k, p) in species.ageing.psystems.iter().enumerate() {
            let a = m.arrival_map(k).unwrap();
            assert_eq!(a.len(), n, "{}", p.name);
            let d = m.departure_map(k).unwrap();
            assert_eq!(d.len(), if p.transition.is_some() { n } else { 0 });
            if m.sched.get(k).is_some_and(|p| p.arrival.is_empty()) {
                assert!(a.iter().all(|&t| t == f32::INFINITY), "{}", p.name);
            }
        }
        let unmade = (0..species.ageing.psystems.len())
            .filter(|&k| m.sched.get(k).is_some_and(|p| p.cov.is_empty()))
            .count();
        assert!(unmade > 0, "every p-system made its maps at the start");
        m.seek(m.end_time()).unwrap();
        assert!(m.heap_bytes() > fresh, "the run allocated no cells");
    }
}
