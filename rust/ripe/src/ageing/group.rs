//! # A group of p-systems stepped together (paper §III-B, Fig. 6): the scheduled ageing or a session's additions
//!
//! Every item has one *scheduled* group: each p-system of the spec with its own random stream
//! (`ageing.psystem`), its initial and spontaneous particles. The bake records that group's run.
//! What a session adds at run time (a bruise where a participant squeezed the item, damage) goes
//! into a second, *session* group: the same p-systems over the same maps, but with no initial or
//! spontaneous particles and random streams of their own (`ageing.session`), so only the runtime
//! seeds and what they emit and trigger (transitions into the group's own targets) live there.
//! A seed therefore never changes a single draw of the scheduled ageing: the bake stays valid,
//! and the session group is composited over it as extra layers ([`super::session`]).
//!
//! One step of a group over `(t0, t1]`, each p-system in transition order (sources first):
//! emission (where and how many, then emit), propagation, departures handed to the transition's
//! target in the same group; then the maturing bands drop texels older than their ramp.
//! A session group that holds no particle draws nothing and covers nothing, so it may be made
//! late and brought up to the current step ([`Group::catch_up`]) with the same result as one made
//! at the start.

use std::sync::Arc;

use crate::rng::{self, mix64};
use crate::{Error, Result};

use super::composite::LayerView;
use super::manager::Prepared;
use super::propagation::Departure;
use super::psystem::PSystem;

/// Random stream purpose of the session group's p-systems.
const SESSION_STREAM: &str = "ageing.session";
/// Salt of the session group's per-particle transition draws.
const SESSION_SALT: u64 = 0x7365_7373_696f_6e00;

/// A runtime seed: p-system `k`'s particle at `texel` covering `radius_mm` around it, applied
/// after step `step` (0 = at the start).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SeedEvent {
    pub step: u64,
    pub k: usize,
    pub texel: usize,
    pub radius_mm: f32,
}

/// The p-systems of one group and the scratch their transitions use.
#[derive(Debug)]
pub(crate) struct Group {
    pub ps: Vec<PSystem>,
    session: bool,
    departures: Vec<Departure>,
}

impl Group {
    /// The scheduled ageing of item `seed` (the initial phase already run).
    pub fn scheduled(prep: &Arc<Prepared>, seed: u64) -> Result<Group> {
        let mut g = Self::build(prep, seed, false)?;
        g.init_phase(prep);
        Ok(g)
    }

    /// An empty session group of item `seed` brought up to the end of step `steps`.
    pub fn session(prep: &Arc<Prepared>, seed: u64, steps: u64) -> Result<Group> {
        let mut g = Self::build(prep, seed, true)?;
        g.init_phase(prep);
        g.catch_up(prep, steps);
        Ok(g)
    }

    fn build(prep: &Arc<Prepared>, seed: u64, session: bool) -> Result<Group> {
        let ps = (0..prep.spec.psystems.len())
            .map(|k| {
                PSystem::new(&prep.spec, k, seed, &prep.grid, &prep.limits).map(|mut p| {
                    if session {
                        p.initial = 0;
                        p.spontaneous = 0.0;
                        p.transition_key = mix64(p.transition_key ^ SESSION_SALT);
                        p.rng = session_stream(seed, k);
                    }
                    p
                })
            })
            .collect::<std::result::Result<Vec<_>, String>>()
            .map_err(|m| {
                Error::Invalid(vec![crate::SpecError {
                    path: "ageing.psystems".into(),
                    message: m,
                }])
            })?;
        Ok(Group {
            ps,
            session,
            departures: Vec::new(),
        })
    }

    /// Back to the state before the first step (the initial phase run again).
    pub fn reset(&mut self, prep: &Arc<Prepared>, seed: u64) {
        for (k, p) in self.ps.iter_mut().enumerate() {
            p.reset(seed, k);
            if self.session {
                // `reset` keeps the counts and keys, but restarts the scheduled stream.
                p.rng = session_stream(seed, k);
            }
        }
        self.init_phase(prep);
    }

    /// Runs steps `0..steps` without rendering (a group that holds nothing covers nothing).
    fn catch_up(&mut self, prep: &Arc<Prepared>, steps: u64) {
        let mut sink = Vec::new();
        for s in 0..steps {
            let (t0, t1) = (prep.step_time(s), prep.step_time(s + 1));
            self.run_phase(prep, t0, t1, &mut sink);
            self.end_step(t1, None);
            sink.clear();
        }
    }

    /// The initial phase at the start time: p-systems starting then place their particles.
    fn init_phase(&mut self, prep: &Arc<Prepared>) {
        let t = prep.step_time(0);
        let mut sink = Vec::new();
        self.run_phase(prep, t, t, &mut sink);
    }

    /// One pass over `(t0, t1]`, transition sources before targets; texels that left a
    /// p-system are pushed to `touched`.
    pub fn run_phase(&mut self, prep: &Prepared, t0: f32, t1: f32, touched: &mut Vec<u32>) {
        for &k in &prep.order {
            let p = &mut self.ps[k];
            // 1–3: where and how many, then emit.
            p.emit(&prep.grid, t0, t1);
            // 4: propagate.
            p.propagate(&prep.grid, t1);
            // 5: mature (the ramps are read at composite time) and pass on.
            self.departures.clear();
            p.depart(t1, &mut self.departures);
            if let Some(tr) = p.transition {
                touched.extend(self.departures.iter().map(|d| d.texel as u32));
                let deps = std::mem::take(&mut self.departures);
                for d in &deps {
                    self.ps[tr.to].arrive_from(k, d);
                }
                self.departures = deps;
            }
        }
    }

    /// After a step ending at `t1`: texels still maturing (they change colour) go to `touched`
    /// when given; those past their ramp leave the band.
    pub fn end_step(&mut self, t1: f32, mut touched: Option<&mut Vec<u32>>) {
        for p in &mut self.ps {
            if let Some(t) = touched.as_deref_mut() {
                t.extend(p.maturing.iter().map(|&(_, i)| i));
            }
            while let Some(&(a, _)) = p.maturing.front() {
                if t1 - a >= p.ramp_duration {
                    p.maturing.pop_front();
                } else {
                    break;
                }
            }
        }
    }

    /// Applies a runtime seed at time `t`; the texels it covered at once go to `touched`.
    pub fn apply_seed(&mut self, prep: &Prepared, ev: SeedEvent, t: f32, touched: &mut Vec<u32>) {
        let p = &mut self.ps[ev.k];
        let before = p.maturing.len();
        p.seed_disc(&prep.grid, ev.texel, ev.radius_mm, t);
        p.propagate(&prep.grid, t);
        touched.extend(p.maturing.iter().skip(before).map(|&(_, i)| i));
    }

    /// The group's layers for the blend, p-system `k` reporting defect `k + 1`.
    pub fn layers<'a>(&'a self, prep: &'a Prepared) -> impl Iterator<Item = LayerView<'a>> {
        self.ps
            .iter()
            .zip(&prep.ramps)
            .enumerate()
            .map(|(k, (p, r))| LayerView {
                arrival: &p.arrival,
                departure: &p.departure,
                ramp: r,
                defect: k as u8 + 1,
                coverage: &p.cov,
            })
    }
}

/// The session group's random stream for p-system `k` of item `seed`.
fn session_stream(seed: u64, k: usize) -> crate::rng::ChaCha8Rng {
    rng::stream(seed, SESSION_STREAM, k as u64)
}
