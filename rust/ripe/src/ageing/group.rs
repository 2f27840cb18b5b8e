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
//! A session p-system that holds no particle draws nothing and covers nothing, so the session
//! group makes each of its p-systems only when a seed first needs it (with the p-systems its
//! transitions lead to), brought up to the current step alone ([`Group::ensure`]), with the same
//! result as one made at the start: a bruise costs one p-system's memory and steps, not all of
//! them. An absent p-system is a layer that covers nothing.

use std::sync::Arc;

use crate::rng::{self, mix64};
use crate::{Error, Result};

use super::composite::LayerView;
use super::emission::Landing;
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
    ps: Vec<Option<PSystem>>,
    seed: u64,
    session: bool,
    departures: Vec<Departure>,
    /// The item's skin its p-systems land on (`None`: a species' run).
    land: Option<Arc<Landing>>,
}

impl Group {
    /// The scheduled ageing of item `seed` (the initial phase already run), landing on `land`
    /// where given.
    pub fn scheduled(prep: &Arc<Prepared>, seed: u64, land: Option<Arc<Landing>>) -> Result<Group> {
        let mut g = Self::build(prep, seed, false, land)?;
        g.init_phase(prep);
        Ok(g)
    }

    /// An empty session group of item `seed` (its p-systems are made by [`Group::ensure`]).
    pub fn session(prep: &Arc<Prepared>, seed: u64, land: Option<Arc<Landing>>) -> Group {
        Group {
            ps: (0..prep.spec.psystems.len()).map(|_| None).collect(),
            seed,
            session: true,
            departures: Vec::new(),
            land,
        }
    }

    fn build(
        prep: &Arc<Prepared>,
        seed: u64,
        session: bool,
        land: Option<Arc<Landing>>,
    ) -> Result<Group> {
        let ps = (0..prep.spec.psystems.len())
            .map(|k| make(prep, seed, k, session, land.as_ref()).map(Some))
            .collect::<Result<Vec<_>>>()?;
        Ok(Group {
            ps,
            seed,
            session,
            departures: Vec::new(),
            land,
        })
    }

    /// Bytes the group's p-systems hold on the heap ([`PSystem::heap_bytes`]).
    pub fn heap_bytes(&self) -> usize {
        self.ps
            .iter()
            .flatten()
            .map(PSystem::heap_bytes)
            .sum::<usize>()
            + self.departures.capacity() * std::mem::size_of::<Departure>()
    }

    /// P-system `k` of the group, if made.
    pub fn get(&self, k: usize) -> Option<&PSystem> {
        self.ps.get(k).and_then(Option::as_ref)
    }

    /// Makes session p-system `k` and those its transitions lead to, if not made yet, each
    /// brought alone to the end of step `steps` (it holds nothing, so nothing else sees it).
    pub fn ensure(&mut self, prep: &Prepared, k: usize, steps: u64) -> Result<()> {
        let mut next = Some(k);
        while let Some(k) = next {
            if self.ps[k].is_some() {
                break;
            }
            let mut p = make(prep, self.seed, k, self.session, self.land.as_ref())?;
            let mut sink = Vec::new();
            let t = prep.step_time(0);
            step_alone(&mut p, prep, t, t, &mut sink);
            for s in 0..steps {
                step_alone(
                    &mut p,
                    prep,
                    prep.step_time(s),
                    prep.step_time(s + 1),
                    &mut sink,
                );
                sink.clear();
            }
            next = p.transition.map(|t| t.to);
            self.ps[k] = Some(p);
        }
        Ok(())
    }

    /// The `(arrival, departure, coverage)` maps of every p-system, consumed (an absent one:
    /// never covered, nothing departs, coverage 0).
    pub fn into_maps(self, n: usize) -> impl Iterator<Item = (Vec<f32>, Vec<f32>, Vec<u8>)> {
        self.ps.into_iter().map(move |p| match p {
            Some(p) => p.into_maps(),
            None => (vec![f32::INFINITY; n], Vec::new(), vec![0; n]),
        })
    }

    /// Back to the state before the first step (the initial phase run again).
    pub fn reset(&mut self, prep: &Arc<Prepared>, seed: u64) {
        for (k, p) in self.ps.iter_mut().enumerate() {
            let Some(p) = p else { continue };
            p.reset(seed, k);
            if self.session {
                // `reset` keeps the counts and keys, but restarts the scheduled stream.
                p.rng = session_stream(seed, k);
            }
        }
        self.init_phase(prep);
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
            let Some(p) = &mut self.ps[k] else { continue };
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
                // `ensure` made the target with its source.
                if let Some(to) = &mut self.ps[tr.to] {
                    for d in &deps {
                        to.arrive_from(k, d);
                    }
                }
                self.departures = deps;
            }
        }
    }

    /// After a step ending at `t1`: texels still maturing (they change colour) go to `touched`
    /// when given; those past their ramp leave the band.
    pub fn end_step(&mut self, t1: f32, mut touched: Option<&mut Vec<u32>>) {
        for p in self.ps.iter_mut().flatten() {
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

    /// Applies a runtime seed at time `t` (p-system `ev.k` made: [`Group::ensure`]); the texels
    /// it covered at once go to `touched`.
    pub fn apply_seed(&mut self, prep: &Prepared, ev: SeedEvent, t: f32, touched: &mut Vec<u32>) {
        let Some(p) = &mut self.ps[ev.k] else { return };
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
            .filter_map(|(k, (p, r))| p.as_ref().map(|p| (k, p, r)))
            // A p-system that has covered no texel yet blends nothing and marks no defect: left
            // out, so the blend does not read its arrival at every texel.
            .filter(|(_, p, _)| p.has_covered())
            .map(|(k, p, r)| LayerView {
                // Nothing covered: every texel's arrival infinite. Nothing departed: an empty
                // departure reads as never (the coverage is read only where covered, so its
                // map exists there).
                arrival: p.arrival_map(&prep.fresh_times),
                departure: &p.departure,
                ramp: r,
                defect: k as u8 + 1,
                coverage: &p.cov,
            })
    }
}

/// P-system `k` of item `seed`, scheduled or session flavour, landing on `land` where given.
fn make(
    prep: &Prepared,
    seed: u64,
    k: usize,
    session: bool,
    land: Option<&Arc<Landing>>,
) -> Result<PSystem> {
    let noise = prep.rough_noise[k].clone();
    let mut p =
        PSystem::new(&prep.spec, k, seed, &prep.grid, &prep.limits, noise).map_err(|m| {
            Error::Invalid(vec![crate::SpecError {
                path: "ageing.psystems".into(),
                message: m,
            }])
        })?;
    p.land = land.cloned();
    if session {
        p.initial = 0;
        p.spontaneous = 0.0;
        p.part_onsets.clear();
        p.transition_key = mix64(p.transition_key ^ SESSION_SALT);
        p.rng = session_stream(seed, k);
    }
    Ok(p)
}

/// One p-system's pass over `(t0, t1]` on its own (a session p-system being brought up to date:
/// nothing arrives from or departs to others), then its maturing band pruned.
fn step_alone(p: &mut PSystem, prep: &Prepared, t0: f32, t1: f32, sink: &mut Vec<Departure>) {
    p.emit(&prep.grid, t0, t1);
    p.propagate(&prep.grid, t1);
    p.depart(t1, sink);
    while let Some(&(a, _)) = p.maturing.front() {
        if t1 - a >= p.ramp_duration {
            p.maturing.pop_front();
        } else {
            break;
        }
    }
}

/// The session group's random stream for p-system `k` of item `seed`.
fn session_stream(seed: u64, k: usize) -> crate::rng::ChaCha8Rng {
    rng::stream(seed, SESSION_STREAM, k as u64)
}
