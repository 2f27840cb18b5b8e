//! # A shelf of live sessions on worker threads: baked base, live events, off the main thread
//!
//! Every item of a shelf shows its [`Bake`] (a shader evaluates it: no CPU per frame); what the
//! session adds to an item (runtime seeds and what they emit and trigger) runs in that item's
//! [`Session`] on a small pool of worker threads the shelf owns (std threads; at most
//! [`MAX_THREADS`]). The main thread only hands over time and events and collects finished tiles:
//!
//! ```text
//! main thread                          worker threads (one item at a time each)
//! advance(t)  ── target time ──►  queue ──► session.seek(events' times, seed; then t)
//! seed(i, …)  ── event at t ──►          ──► changed tiles copied out (back buffer)
//! collect(budget) ◄── swap ready list ◄──── published under the lock (front buffer)
//!   backlog per (item, tile), newest bytes win; served by score within the byte budget
//! ```
//!
//! Each item may have a day offset ([`Shelf::set_day_offset`], its age at scene time 0): item `i`
//! is brought to `t + offset[i]`, so a shelf of items of different start days is one shelf.
//!
//! Results do not depend on the number of threads or on when a worker runs: an item's state is
//! a function of its events (each applied at the step of the main thread's time when it was
//! made) and of the target time, and [`Session::seek`] is exact. Only how many intermediate
//! versions of a tile are published varies; the last version of every tile is its final bytes.
//!
//! ## The per-frame budget policy
//! [`Shelf::collect`] hands out at most `max_bytes` of tiles per frame (the upload budget; at
//! least one full tile, [`TILE_BYTES`], so every frame makes progress), in this order:
//!
//! 1. the tile that has waited longest, if it has waited [`MAX_WAIT_FRAMES`] or more;
//! 2. *news*: tiles of items with a runtime seed not shown yet (tiles whose bytes include more
//!    events than any tile of that item handed out so far), so a bruise shows at once;
//! 3. the other tiles that waited `MAX_WAIT_FRAMES` or more, longest wait first;
//! 4. the rest by score `(priority + MIN_PRIORITY) · (1 + frames waited)`, highest first.
//!
//! Ties go by item, then tile. `priority` is the item's share of the screen
//! ([`Shelf::set_priority`], 0 = out of view), so large items upload first and a waiting tile's
//! score grows. A newer version of a waiting tile keeps the wait of the first, so no tile waits
//! forever: with `n` tiles in the backlog at most, none waits more than `MAX_WAIT_FRAMES + n`
//! frames (rule 1 serves one overdue tile every frame, whatever the news). Items out of view
//! (priority 0) are also stepped less often: only every [`OUT_OF_VIEW_PERIOD`]-th frame
//! (staggered by item) or when [`Shelf::wait_idle`] brings everything to the current time.
//!
//! ## Bruise latency
//! A seed jumps the workers' queue (the item goes to its front), so the next free worker applies
//! it before routine steps of other items, and its tiles are news at the next collect. If no
//! worker has started on it by the first [`Shelf::collect`] of a later frame (every worker busy,
//! or the threads not scheduled), that collect runs the item's pass itself on the calling thread
//! (at most one item per collect; counted by [`Shelf::helped`]), so a seed made in frame `f` is
//! handed out by frame `f + 1` unless a worker holds the item then; the main thread pays for it
//! only in that overload.
//!
//! Thread rules: a `Shelf` is used from one thread at a time (its methods take `&mut self`); the
//! workers share only the locked state below, so there is never a data race.

use std::collections::{BTreeMap, VecDeque};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::Instant;

use crate::{Error, Result};

use super::Rect;
use super::bake::Bake;
use super::session::{Session, TILE_SIZE};

/// Most worker threads a shelf may own.
pub const MAX_THREADS: usize = 16;
/// Items out of view are stepped every this many frames.
pub const OUT_OF_VIEW_PERIOD: u64 = 8;
/// The priority every tile has on top of its item's, so that waiting raises any tile's score.
pub const MIN_PRIORITY: f32 = 1.0 / 64.0;
/// A tile that has waited this many frames is handed out before any other that waited less
/// (half a second at 72 Hz).
pub const MAX_WAIT_FRAMES: u64 = 36;
/// Bytes one full tile uploads: RGBA8 albedo and the `u16` height map.
pub const TILE_BYTES: usize = (TILE_SIZE * TILE_SIZE) as usize * 6;

/// A finished session tile, ready to upload.
#[derive(Debug, Clone, PartialEq)]
pub struct ShelfTile {
    /// The item (index in the shelf).
    pub item: u32,
    /// The tile index within the item's texture (row-major, [`Session::tiles_per_row`]).
    pub tile: u32,
    /// The texels it covers.
    pub rect: Rect,
    /// Simulation time of these bytes, in days.
    pub sim_time: f32,
    /// RGBA8 albedo, rows of `rect.w` texels.
    pub albedo: Vec<u8>,
    /// Height map, rows of `rect.w` values.
    pub height: Vec<u16>,
    /// Defect mask, rows of `rect.w` bytes.
    pub defect: Vec<u8>,
    /// Frames it waited in the backlog before [`Shelf::collect`] handed it out.
    pub waited_frames: u64,
    /// Runtime seeds of the item these bytes include (the first `events` made on it).
    pub events: u32,
}

impl ShelfTile {
    /// Bytes an upload of this tile moves (albedo and height).
    pub fn upload_bytes(&self) -> usize {
        self.albedo.len() + self.height.len() * 2
    }
}

/// A runtime seed already checked on the main thread, made at time `t`.
#[derive(Debug, Clone, Copy)]
struct Op {
    /// The frame ([`Shelf::frame`]) it was made in.
    frame: u64,
    t: f32,
    k: usize,
    texel: usize,
    radius_mm: f32,
}

#[derive(Debug)]
struct Slot {
    /// `None` while a worker holds it.
    session: Option<Session>,
    ops: VecDeque<Op>,
    target: f32,
    queued: bool,
    busy: bool,
}

#[derive(Debug)]
struct State {
    slots: Vec<Slot>,
    queue: VecDeque<usize>,
    ready: Vec<ShelfTile>,
    running: usize,
    stop: bool,
}

impl State {
    /// Queues item `i` unless it is queued or a worker holds it (that worker requeues it).
    fn enqueue(&mut self, i: usize) -> bool {
        let s = &mut self.slots[i];
        if s.queued || s.busy {
            return false;
        }
        s.queued = true;
        if s.ops.is_empty() {
            self.queue.push_back(i);
        } else {
            self.queue.push_front(i);
        }
        true
    }

    /// Moves queued item `i` to the front of the queue (it has a seed to apply).
    fn move_to_front(&mut self, i: usize) {
        if let Some(at) = self.queue.iter().position(|&q| q == i) {
            self.queue.remove(at);
            self.queue.push_front(i);
        }
    }

    /// Takes item `i`'s work out of the state (the caller then runs it unlocked): its session,
    /// its events and its target. `None` when a worker holds it.
    fn take(&mut self, i: usize) -> Option<Job> {
        let slot = &mut self.slots[i];
        slot.queued = false;
        let session = slot.session.take()?;
        slot.busy = true;
        let ops: Vec<Op> = slot.ops.drain(..).collect();
        let target = slot.target;
        self.running += 1;
        Some(Job {
            item: i,
            session,
            ops,
            target,
        })
    }

    /// Publishes a finished job's tiles and gives its session back; requeues the item if more
    /// came meanwhile. True when the shelf went idle.
    fn finish(&mut self, job: Job, tiles: Vec<ShelfTile>) -> bool {
        self.ready.extend(tiles);
        let i = job.item;
        let slot = &mut self.slots[i];
        slot.session = Some(job.session);
        slot.busy = false;
        let again = !slot.ops.is_empty() || slot.target != job.target;
        if again {
            self.enqueue(i);
        }
        self.running -= 1;
        self.running == 0 && self.queue.is_empty()
    }
}

/// One item's pass, taken out of the shared state.
#[derive(Debug)]
struct Job {
    item: usize,
    session: Session,
    ops: Vec<Op>,
    target: f32,
}

#[derive(Debug)]
struct Shared {
    state: Mutex<State>,
    work: Condvar,
    idle: Condvar,
    busy_ns: AtomicU64,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, State> {
        // A worker never panics while holding the lock; if one did, the state is still whole.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// A shelf of items: bakes on the GPU, sessions on worker threads (see the module doc).
#[derive(Debug)]
pub struct Shelf {
    shared: Arc<Shared>,
    workers: Vec<JoinHandle<()>>,
    bakes: Vec<Arc<Bake>>,
    priority: Vec<f32>,
    offset: Vec<f32>,
    active: Vec<bool>,
    time: f32,
    frame: u64,
    backlog: BTreeMap<(u32, u32), (ShelfTile, u64)>,
    inbox: Vec<ShelfTile>,
    order: Vec<(u8, u64, f32, (u32, u32))>,
    /// Per item: the most events any tile handed out so far included.
    shown_events: Vec<u32>,
    helped: u64,
}

impl Shelf {
    /// A shelf of one item per bake (bakes of the scheduled ageing alone; items may share one),
    /// at the bakes' start time, with `threads` workers (1 to [`MAX_THREADS`]). Every item starts
    /// in view with priority 1. Errors: [`Error::Argument`] `threads` out of range, `bakes` empty
    /// or one holding session layers (named by index).
    pub fn new(bakes: Vec<Arc<Bake>>, threads: usize) -> Result<Shelf> {
        if !(1..=MAX_THREADS).contains(&threads) {
            return Err(Error::argument(
                "threads",
                format!("must be in [1, {MAX_THREADS}] (got {threads})"),
            ));
        }
        if bakes.is_empty() || bakes.len() > u32::MAX as usize {
            return Err(Error::argument("bakes", "a shelf needs at least one item"));
        }
        let mut slots = Vec::with_capacity(bakes.len());
        for (i, b) in bakes.iter().enumerate() {
            let s = Session::new(Arc::clone(b))
                .map_err(|e| Error::argument("bakes", format!("item {i}: {e}")))?;
            slots.push(Slot {
                session: Some(s),
                ops: VecDeque::new(),
                target: b.start_time(),
                queued: false,
                busy: false,
            });
        }
        let time = bakes[0].start_time();
        let shared = Arc::new(Shared {
            state: Mutex::new(State {
                slots,
                queue: VecDeque::new(),
                ready: Vec::new(),
                running: 0,
                stop: false,
            }),
            work: Condvar::new(),
            idle: Condvar::new(),
            busy_ns: AtomicU64::new(0),
        });
        let mut workers = Vec::with_capacity(threads);
        for w in 0..threads {
            let sh = Arc::clone(&shared);
            let h = std::thread::Builder::new()
                .name(format!("ripe-ageing-{w}"))
                .spawn(move || worker(&sh))
                .map_err(|e| Error::argument("threads", format!("cannot start a worker: {e}")))?;
            workers.push(h);
        }
        let n = bakes.len();
        Ok(Shelf {
            shared,
            workers,
            bakes,
            priority: vec![1.0; n],
            offset: vec![0.0; n],
            active: vec![false; n],
            time,
            frame: 0,
            backlog: BTreeMap::new(),
            inbox: Vec::new(),
            order: Vec::new(),
            shown_events: vec![0; n],
            helped: 0,
        })
    }

    /// Number of items.
    pub fn len(&self) -> usize {
        self.bakes.len()
    }

    /// Always false: a shelf has at least one item.
    pub fn is_empty(&self) -> bool {
        self.bakes.is_empty()
    }

    /// Worker threads.
    pub fn threads(&self) -> usize {
        self.workers.len()
    }

    /// The time handed over last, in days.
    pub fn time(&self) -> f32 {
        self.time
    }

    /// Frames handed over ([`Shelf::advance`] calls).
    pub fn frame(&self) -> u64 {
        self.frame
    }

    /// Nanoseconds the workers have spent stepping and compositing, in total.
    pub fn worker_ns(&self) -> u64 {
        self.shared.busy_ns.load(Ordering::Relaxed)
    }

    /// Tiles waiting for [`Shelf::collect`] (published ones not yet handed out).
    pub fn backlog_len(&self) -> usize {
        self.backlog.len()
    }

    /// Passes [`Shelf::collect`] ran on the calling thread because no worker had started a seed
    /// made in an earlier frame (see the module doc's "Bruise latency").
    pub fn helped(&self) -> u64 {
        self.helped
    }

    /// The simulation step item `i` shows at time `t` (as [`Session::seek`] clamps and rounds).
    fn step_of(&self, i: usize, t: f32) -> u64 {
        let b = &self.bakes[i];
        b.prepared()
            .steps_for(f64::from(t.clamp(b.start_time(), b.end_time())))
    }

    fn check_item(&self, item: usize) -> Result<()> {
        if item >= self.bakes.len() {
            return Err(Error::argument(
                "item",
                format!("{item} is past the last item ({})", self.bakes.len() - 1),
            ));
        }
        Ok(())
    }

    /// Sets item `item`'s share of the screen (`0` = out of view; any finite value ≥ 0).
    pub fn set_priority(&mut self, item: usize, priority: f32) -> Result<()> {
        self.check_item(item)?;
        if !(priority.is_finite() && priority >= 0.0) {
            return Err(Error::argument(
                "priority",
                format!("must be a finite number >= 0 (got {priority})"),
            ));
        }
        self.priority[item] = priority;
        Ok(())
    }

    /// Sets item `item`'s day offset: it shows time `t + offset_days` when the scene's time is
    /// `t` (its age at scene time 0; any finite value, default 0). Takes effect at the next
    /// [`Shelf::advance`]; seeds keep the item time they were made at.
    pub fn set_day_offset(&mut self, item: usize, offset_days: f32) -> Result<()> {
        self.check_item(item)?;
        if !offset_days.is_finite() {
            return Err(Error::argument(
                "offset_days",
                format!("must be a finite number (got {offset_days})"),
            ));
        }
        self.offset[item] = offset_days;
        Ok(())
    }

    /// Item `item`'s time when the scene's is `t`.
    fn item_time(&self, item: usize, t: f32) -> f32 {
        t + self.offset[item]
    }

    /// One frame: hands over the scene time `t_days` (any time, forwards or backwards).
    /// Items with session events whose simulation step changes are queued for the workers
    /// (out-of-view ones every [`OUT_OF_VIEW_PERIOD`]-th frame); the call does not wait.
    pub fn advance(&mut self, t_days: f32) -> Result<()> {
        if !t_days.is_finite() {
            return Err(Error::argument(
                "t_days",
                format!("must be a finite number (got {t_days})"),
            ));
        }
        self.time = t_days;
        self.frame += 1;
        let mut st = self.shared.lock();
        let mut woke = false;
        for i in 0..self.bakes.len() {
            if !self.active[i] {
                continue;
            }
            let due = self.priority[i] > 0.0 || (self.frame + i as u64) % OUT_OF_VIEW_PERIOD == 0;
            // Only a new simulation step can change an item's bytes: no wake-up for the others.
            let t = self.item_time(i, t_days);
            if due && self.step_of(i, st.slots[i].target) != self.step_of(i, t) {
                st.slots[i].target = t;
                woke |= st.enqueue(i);
            }
        }
        drop(st);
        if woke {
            self.shared.work.notify_all();
        }
        Ok(())
    }

    /// Seeds `psystem` on item `item` at atlas `(u, v)` within `radius_m`, at the time handed
    /// over last plus the item's day offset (as [`Session::seed_particles`]); checked here,
    /// applied by a worker.
    /// Errors: `item` out of range, or those of `Session::seed_particles`.
    pub fn seed(
        &mut self,
        item: usize,
        psystem: &str,
        u: f32,
        v: f32,
        radius_m: f32,
    ) -> Result<()> {
        self.check_item(item)?;
        let (k, texel, radius_mm) = self.bakes[item]
            .prepared()
            .resolve_seed(psystem, u, v, radius_m)?;
        self.active[item] = true;
        let t = self.item_time(item, self.time);
        let mut st = self.shared.lock();
        let slot = &mut st.slots[item];
        slot.ops.push_back(Op {
            frame: self.frame,
            t,
            k,
            texel,
            radius_mm,
        });
        slot.target = t;
        if !st.enqueue(item) {
            // Already queued (for a routine step): the seed puts it first.
            st.move_to_front(item);
        }
        drop(st);
        self.shared.work.notify_one();
        Ok(())
    }

    /// Moves the tiles the workers finished into the backlog, then hands out the best-scored
    /// ones that fit in `max_bytes` (see the module doc) into `out` (appended); returns the bytes
    /// handed out. Errors: [`Error::Argument`] `max_bytes` below [`TILE_BYTES`].
    pub fn collect(&mut self, max_bytes: usize, out: &mut Vec<ShelfTile>) -> Result<usize> {
        if max_bytes < TILE_BYTES {
            return Err(Error::argument(
                "max_bytes",
                format!("must hold one tile, {TILE_BYTES} bytes (got {max_bytes})"),
            ));
        }
        self.help();
        {
            let mut st = self.shared.lock();
            std::mem::swap(&mut st.ready, &mut self.inbox);
        }
        let frame = self.frame;
        for t in self.inbox.drain(..) {
            match self.backlog.entry((t.item, t.tile)) {
                std::collections::btree_map::Entry::Occupied(mut e) => e.get_mut().0 = t,
                std::collections::btree_map::Entry::Vacant(e) => {
                    e.insert((t, frame));
                }
            }
        }
        // Classes of the module doc's order: 0 the longest overdue, 1 news, 2 overdue, 3 the rest.
        self.order.clear();
        for (&key, (t, since)) in &self.backlog {
            let waited = frame.saturating_sub(*since);
            let class = if t.events > self.shown_events[key.0 as usize] {
                1
            } else if waited >= MAX_WAIT_FRAMES {
                2
            } else {
                3
            };
            let p = self.priority[key.0 as usize] + MIN_PRIORITY;
            self.order
                .push((class, waited, p * (1.0 + waited as f32), key));
        }
        let longest = self
            .order
            .iter()
            .enumerate()
            .filter(|(_, e)| e.1 >= MAX_WAIT_FRAMES)
            .max_by(|a, b| a.1.1.cmp(&b.1.1).then_with(|| b.1.3.cmp(&a.1.3)))
            .map(|(i, _)| i);
        if let Some(i) = longest {
            self.order[i].0 = 0;
        }
        self.order.sort_by(|a, b| {
            a.0.cmp(&b.0)
                .then_with(|| match a.0 {
                    0 | 2 => b.1.cmp(&a.1),
                    1 => std::cmp::Ordering::Equal,
                    _ => b.2.total_cmp(&a.2),
                })
                .then_with(|| a.3.cmp(&b.3))
        });
        let mut bytes = 0;
        for &(_, _, _, key) in &self.order {
            let need = self.backlog[&key].0.upload_bytes();
            if bytes + need > max_bytes {
                continue;
            }
            if let Some((mut t, since)) = self.backlog.remove(&key) {
                bytes += need;
                t.waited_frames = frame - since;
                let shown = &mut self.shown_events[t.item as usize];
                *shown = (*shown).max(t.events);
                out.push(t);
            }
        }
        Ok(bytes)
    }

    /// The fallback of the module doc's "Bruise latency": runs, on this thread, the pass of one
    /// queued item holding a seed made before this frame that no worker has started.
    fn help(&mut self) {
        let frame = self.frame;
        let mut st = self.shared.lock();
        let late = st.queue.iter().position(|&i| {
            st.slots[i]
                .ops
                .front()
                .is_some_and(|op| op.frame < frame && !st.slots[i].busy)
        });
        let Some(at) = late else { return };
        let Some(i) = st.queue.remove(at) else { return };
        let Some(mut job) = st.take(i) else { return };
        drop(st);
        self.helped += 1;
        let tiles = run(&mut job);
        let mut st = self.shared.lock();
        let idle = st.finish(job, tiles);
        drop(st);
        if idle {
            self.shared.idle.notify_all();
        }
        self.shared.work.notify_one();
    }

    /// Brings every item with events to the time handed over last (out-of-view ones too) and
    /// waits until the workers are done.
    pub fn wait_idle(&mut self) {
        let mut st = self.shared.lock();
        let mut woke = false;
        for i in 0..self.bakes.len() {
            let t = self.item_time(i, self.time);
            if self.active[i] && self.step_of(i, st.slots[i].target) != self.step_of(i, t) {
                st.slots[i].target = t;
                woke |= st.enqueue(i);
            }
        }
        if woke {
            self.shared.work.notify_all();
        }
        while st.running > 0 || !st.queue.is_empty() {
            st = self.shared.idle.wait(st).unwrap_or_else(|e| e.into_inner());
        }
    }

    /// Item `item` as shown once idle: its bake at the session's time with its session tiles
    /// over it ([`Session::render`]); waits for the workers first.
    pub fn render(
        &mut self,
        item: usize,
        albedo: &mut [u8],
        height: &mut [u16],
        defect: &mut [u8],
    ) -> Result<()> {
        self.check_item(item)?;
        self.wait_idle();
        let st = self.shared.lock();
        match &st.slots[item].session {
            Some(s) if self.active[item] => s.render(albedo, height, defect),
            _ => self.bakes[item].composite_threads(
                self.item_time(item, self.time),
                albedo,
                height,
                Some(defect),
                1,
            ),
        }
    }
}

impl Drop for Shelf {
    fn drop(&mut self) {
        self.shared.lock().stop = true;
        self.shared.work.notify_all();
        for h in self.workers.drain(..) {
            let _ = h.join();
        }
    }
}

/// A worker: takes a queued item, applies its events and brings it to its target time, copies
/// out the tiles that changed, publishes them, and requeues the item if more came meanwhile.
fn worker(sh: &Shared) {
    let mut st = sh.lock();
    loop {
        if st.stop {
            return;
        }
        let Some(i) = st.queue.pop_front() else {
            st = sh.work.wait(st).unwrap_or_else(|e| e.into_inner());
            continue;
        };
        let Some(mut job) = st.take(i) else {
            continue;
        };
        drop(st);

        let start = Instant::now();
        let tiles = run(&mut job);
        sh.busy_ns
            .fetch_add(start.elapsed().as_nanos() as u64, Ordering::Relaxed);

        st = sh.lock();
        if st.finish(job, tiles) {
            sh.idle.notify_all();
        }
    }
}

/// One pass over an item (the back buffer: tiles copied out before publishing).
fn run(job: &mut Job) -> Vec<ShelfTile> {
    let session = &mut job.session;
    for op in &job.ops {
        // Both cannot fail: the times are finite and the seed was checked on the main thread.
        let _ = session.seek(op.t);
        let _ = session.seed_resolved(op.k, op.texel, op.radius_mm);
    }
    let _ = session.seek(job.target);
    let t = session.sim_time();
    let item = job.item as u32;
    let events = u32::try_from(session.event_count()).unwrap_or(u32::MAX);
    session
        .take_changed()
        .into_iter()
        .filter_map(|tile| session.tile(tile))
        .map(|v| ShelfTile {
            item,
            tile: v.index,
            rect: v.rect,
            sim_time: t,
            albedo: v.albedo.to_vec(),
            height: v.height.to_vec(),
            defect: v.defect.to_vec(),
            waited_frames: 0,
            events,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ageing::{AgeingSpec, Prepared};
    use crate::atlas::SurfaceMetric;

    /// A shelf whose workers have stopped: only the calling thread runs passes.
    fn shelf_without_workers() -> Shelf {
        let species = crate::presets::builtin("banana").expect("banana ships");
        let spec: &AgeingSpec = &species.ageing;
        let metric = SurfaceMetric::uniform(64, 1.0, 1.0);
        let prep = Arc::new(Prepared::new(spec, &metric, &crate::Limits::default()).unwrap());
        let bake = Arc::new(Bake::from_prepared(&prep, 7).unwrap());
        let mut shelf = Shelf::new(vec![bake], 1).unwrap();
        shelf.shared.lock().stop = true;
        shelf.shared.work.notify_all();
        for h in shelf.workers.drain(..) {
            h.join().unwrap();
        }
        shelf
    }

    #[test]
    fn a_seed_no_worker_started_is_run_by_the_next_frames_collect() {
        let mut shelf = shelf_without_workers();
        shelf.advance(3.0).unwrap();
        shelf.seed(0, "bruise", 0.5, 0.5, 0.004).unwrap();
        let mut out = Vec::new();
        shelf.collect(1 << 20, &mut out).unwrap();
        assert!(
            out.is_empty() && shelf.helped() == 0,
            "not in the seed's own frame"
        );
        shelf.advance(3.01).unwrap();
        shelf.collect(1 << 20, &mut out).unwrap();
        assert_eq!(shelf.helped(), 1);
        assert!(!out.is_empty() && out.iter().all(|t| t.item == 0 && t.events == 1));
        // The same bytes as a session given the same history on this thread.
        let mut s = Session::new(Arc::clone(&shelf.bakes[0])).unwrap();
        s.seek(3.0).unwrap();
        s.seed_particles("bruise", 0.5, 0.5, 0.004).unwrap();
        s.seek(3.01).unwrap();
        for t in &out {
            let v = s.tile(t.tile).unwrap();
            assert!(v.albedo == t.albedo.as_slice() && v.height == t.height.as_slice());
        }
        // Routine steps are not run on the calling thread.
        shelf.advance(4.0).unwrap();
        out.clear();
        shelf.collect(1 << 20, &mut out).unwrap();
        assert!(out.is_empty() && shelf.helped() == 1);
    }
}
