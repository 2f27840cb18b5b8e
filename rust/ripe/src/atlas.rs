//! The canonical texture space shared by every variant of a species.
//!
//! UVs come from the sweep: `u` runs around the cross-section (periodic, counter-clockwise seen
//! looking down the skeleton's tangent), `v` along the skeleton from the root (`v = 0`) to the tip
//! of a chart's chain (`v = 1`). The body (chart 0) takes a rectangle in the lower part of the
//! texture; spawned branches (growths, forks) get their own slots, in a strip above it or
//! where the body's charts leave room ([`Layout::with_branches`]), and the parts their regions
//! at the strip's right.
//!
//! **Branch slots per species.** A species has [`Layout::slots`] slots, all of one size
//! ([`Layout::slot_rects`]): as many as a variant of the species can have spawned branches
//! (node spawns and the malformations that add branches, [`crate::shape::branch_bound`]), at
//! most [`BRANCH_SLOTS`] (a species without branches keeps the default four). By default they
//! lie side by side in the strip `[0, BRANCH_U_MAX] × [BRANCH_V_MIN, 1]`: as wide as the strip
//! shares among them where the branches are lumps (a growth, a navel: up to
//! [`LUMP_SLOT_PITCH`]), and the default quarter where one can be a tube longer than its girth
//! (a leg, a fork). Where the species' band and caps leave room in the atlas (a round body's
//! caps leave a second strip above them, a long body's a tall corner above its caps), the
//! slots go there instead when that makes them at least [`SLOT_GAIN`] times as wide at square
//! texels for the species' nominal branch ([`Layout::with_branches`], sized by
//! `shape::branch_proportions`: how long it shows against its girth, and how thick it is
//! against the body): the banana's twin finger (2.4 times as long as round) takes a slot 0.20
//! by 0.59 of the atlas above its caps instead of the strip's quarter, 0.16 by 0.2, in which
//! it was squeezed along its length; the apples' lumps two slots 0.375 wide, one in the strip
//! and one above the caps. A packed slot's `u` edges lie just inside
//! [`LAYOUT_STEP`] lines ([`SLOT_EDGE_INSET`]), so the texels either side of its `u` seam are
//! its own at power-of-two sizes from 128 to 4096. Each branch takes as much of its slot's
//! height as makes its texels square ([`slot_scale`]).
//!
//! **Layout per species.** The body's rectangle is sized to the species' base shape
//! ([`Layout::for_body`]): on a long body (banana, carrot, pear) its width over its height is the
//! base body's circumference over its pole-to-pole meridian length, so a texel covers about as
//! many millimetres around as along instead of being squeezed into the square; a round body
//! keeps the whole width. Every variant of a species shares its layout, so one ageing texture
//! fits them all. [`Layout::default`] is the full-width body of a species-free metric
//! ([`SurfaceMetric::uniform`]) and of every round species.
//!
//! **Cap charts** (issue 10 item 4). A measured species layout ([`Layout::for_profile`]) cuts
//! the body into a *band* and two *caps*: the band keeps `u` around and, along the body, the
//! meridian's arc length (not the sweep's `v`, so a texel covers as many mm along as around
//! where the band is at its reference girth); each cap, cut where the two charts stretch
//! texels least ([`Layout::for_profile`]), is an azimuthal equidistant projection of that end (the pole at
//! the cap's centre, the arc length from the pole along each ray of `u` as the radius, `u` as
//! the angle: [`Caps::ray`]), so no pole is a twisted fan of texels. A tapering end (the carrot's tip, the pear's neck) would be
//! stretched around on a disc, so its cap is a sector instead, the end's cone unrolled flat
//! ([`Caps::sector`]); the wedge left over holds ghosts of the texels across the sector's
//! seam. Every chart extends [`GHOST`] atlas units past its cut: the mesh
//! never samples there, but the ageing grid computes those texels too and ties each to the texel
//! of the other chart at the same surface point, so fronts and filtering cross the cut.
//!
//! Texel `(x, y)` of a `w × h` texture covers the atlas point `((x + 0.5) / w, (y + 0.5) / h)`;
//! row 0 is the first row in memory. Both glTF (first image row at `v = 0`) and Unity
//! (`GetPixelData` row 0 at `v = 0`) then agree with no flip.

/// Most branch slots in the atlas strip (the default layout's count): the uv stage writes branch
/// `i` (0-based) into slot `i % BRANCH_SLOTS` of the default layout ([`chart_rect`]); a species
/// layout with fewer [`Layout::slots`] moves default slot `d` into its slot `d % slots`
/// ([`Layout::slot_from_default`]).
pub const BRANCH_SLOTS: u16 = 4;
/// Top of the body chart in atlas `v`.
pub const BODY_V_MAX: f32 = 0.78;
/// Bottom of the branch strip in atlas `v` (the gap guards against filtering bleed).
pub const BRANCH_V_MIN: f32 = 0.80;
/// Gap left on each side of a branch slot in atlas `u`.
pub const SLOT_GUTTER: f32 = 0.01;
/// Right edge of the branch strip in atlas `u`; the part regions lie right of it.
pub const BRANCH_U_MAX: f32 = 0.72;
/// Chart id of the stalk region (outside the branch ids a sweep can give).
pub const STALK_CHART: u16 = 0xFFF0;
/// Chart id of the calyx region.
pub const CALYX_CHART: u16 = 0xFFF1;

/// The atlas region of a part kind: stalks `[0.74, 0.86] × [0.80, 1]`, sepals
/// `[0.88, 1] × [0.80, 1]`. Local `u` runs around the part's section, `v` from its base (0) to
/// its tip (1); every instance of a kind shares the region.
pub fn part_rect(kind: crate::PartKind) -> ChartRect {
    chart_rect(match kind {
        crate::PartKind::Stalk => STALK_CHART,
        crate::PartKind::Calyx => CALYX_CHART,
    })
}

/// A chart's rectangle in the atlas, `[u0, u1] × [v0, v1]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartRect {
    /// Left edge.
    pub u0: f32,
    /// Bottom edge (smaller `v`).
    pub v0: f32,
    /// Right edge.
    pub u1: f32,
    /// Top edge.
    pub v1: f32,
}

impl ChartRect {
    /// Maps chart-local `(u, v) ∈ [0, 1]²` into the atlas.
    pub fn to_atlas(&self, u: f32, v: f32) -> [f32; 2] {
        [
            self.u0 + (self.u1 - self.u0) * u.clamp(0.0, 1.0),
            self.v0 + (self.v1 - self.v0) * v.clamp(0.0, 1.0),
        ]
    }

    /// Maps an atlas point into chart-local coordinates (may fall outside `[0, 1]`).
    pub fn to_local(&self, uv: [f32; 2]) -> [f32; 2] {
        [
            (uv[0] - self.u0) / (self.u1 - self.u0),
            (uv[1] - self.v0) / (self.v1 - self.v0),
        ]
    }

    /// Whether the atlas point lies inside the rectangle.
    pub fn contains(&self, uv: [f32; 2]) -> bool {
        uv[0] >= self.u0 && uv[0] <= self.u1 && uv[1] >= self.v0 && uv[1] <= self.v1
    }
}

/// The atlas layout of one species: where its body chart lies, its cap charts when it has them,
/// and where its branch slots lie (the part regions are the same for every species).
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// The body chart's rectangle (the band when there are caps), `u0 = v0 = 0`, inside
    /// `[0, 1] × [0, BODY_V_MAX]`.
    pub body: ChartRect,
    /// The cap charts and the band's arc-length map; `None`: the body is one rectangle whose
    /// `v` is the sweep's `v` (the default layout, and the form the uv stage writes).
    pub caps: Option<Caps>,
    /// Branch slots, `1..=BRANCH_SLOTS` (in the strip or where the body's charts leave room,
    /// [`Layout::slot_rects`]): chart `1 + i` for `i < slots` ([`Layout::chart_rect`]).
    pub slots: u16,
    /// Each branch slot's rectangle (slot `i`, chart `1 + i`, for `i < slots`; the rest are
    /// the default layout's and hold nothing): all of one size, disjoint, clear of the body's
    /// charts and the part regions ([`Layout::with_branches`]).
    pub slot_rects: [ChartRect; BRANCH_SLOTS as usize],
}

/// The default layout's branch slot pitch: a quarter of the strip.
pub const SLOT_PITCH: f32 = BRANCH_U_MAX / BRANCH_SLOTS as f32;

/// The widest slot pitch a species whose branches are all lumps gives each (half the strip):
/// a lump (growth, twin fruit, navel) is about twice as long around as along what shows of it,
/// so at the slot's height it keeps square texels up to about this width, and its density
/// reaches the body's there (`shape::caps::BRANCH_DENSITY_MAX` caps it past that, stretching its
/// texels around instead).
pub const LUMP_SLOT_PITCH: f32 = 0.5 * BRANCH_U_MAX;

/// A lump's nominal aspect, what shows of it along over its girth ([`Layout::with_branches`]):
/// about twice as long around as along (Fuji seed 21's twin fruit 0.46 at deformity 1).
pub const LUMP_ASPECT: f32 = 0.5;

/// How much wider (between their gutters, at square texels for the nominal branch) the slots
/// laid in the atlas's free room must be than the strip's for a species to take them
/// ([`Layout::with_branches`]): below it the strip's are kept (a few per cent would move every
/// item's branch texels for nothing).
pub const SLOT_GAIN: f32 = 1.1;

impl Default for Layout {
    /// The body over the whole lower part, `[0, 1] × [0, BODY_V_MAX]`, no caps.
    fn default() -> Self {
        Layout {
            body: ChartRect {
                u0: 0.0,
                v0: 0.0,
                u1: 1.0,
                v1: BODY_V_MAX,
            },
            caps: None,
            slots: BRANCH_SLOTS,
            slot_rects: default_slot_rects(),
        }
    }
}

/// The body rectangle's width is a whole multiple of this (whole texels at every power-of-two
/// size from 128 up, so the `u` seam of the ageing grid falls on a texel edge).
pub const LAYOUT_STEP: f32 = 1.0 / 128.0;

/// Samples of a cap layout's arc-length table over the sweep's `v` (`ARC_SAMPLES + 1` values).
pub const ARC_SAMPLES: usize = 64;
/// Rays of the sweep's `u` in a cap layout's per-ray arc-length table ([`Caps::ray`]) and in a
/// measured [`BodyProfile::rays`]: ray `j` is the meridian at `u = (j + 0.5) / RAYS`.
pub const RAYS: usize = 32;
/// Turns of `u` in the band's ring-square table ([`Caps::band_u`] and
/// [`BodyProfile::turn`]): trajectory `j` leaves the band's reference ring at `u = j / TURNS`.
pub const TURNS: usize = 128;
/// How much of its way to the ring-square trajectory each of the band's `u` lines takes
/// ([`Caps::band_u`]): 1 runs them square to every ring (no shear across a rib's flank), but
/// crowds them towards a rib's crest or groove the farther a ring lies from the reference ring
/// (texels squeezed along the ring); 0 keeps the sweep's rays. The band's worst median / p90
/// over seeds 0-29 at deformity 0 (misshapen tomato; beefsteak) for 0, 0.35, 0.5, 0.75, 1:
/// 1.33 / 1.69, 1.26 / 1.60, 1.24 / 1.58, 1.21 / 1.56, 1.19 / 1.57; 1.18 / 1.39, 1.15 / 1.38,
/// 1.14 / 1.38, 1.14 / 1.40, 1.15 / 1.43 (at deformity 1 the beefsteak's 1.39 / 1.99 -> 1.40 /
/// 1.99, 1.41 / 2.01, 1.44 / 2.04 past 0.5), measured before the slopes were smoothed
/// (`shape::caps`); with them, 0.5 gives 1.25 / 1.58 and 1.14 / 1.38 (1.40 / 1.98 at 1).
pub const BAND_SQUARE: f32 = 0.5;
/// The least turn (a share of a full one) that some band `u` line must take from its ray for
/// [`Caps::band_u`] to be kept: below it the lines follow the base skin's noise (the round
/// species' largest turn 0.0004-0.0012, 0.1-0.3 mm, against the tomatoes' 0.0069-0.0116, the
/// pepper's 0.0081, the banana's 0.0098 and the carrot's 0.0065), which moved the round
/// species' band p90 by up to 0.005 either way for nothing.
pub const BAND_SHIFT_MIN: f32 = 0.002;
/// How far every body chart extends past its cut, in atlas units (3 texels at 128²).
pub const GHOST: f32 = 3.0 / 128.0;
/// Gap between two body charts in the atlas (2 texels at 128²).
pub const CHART_GAP: f32 = 2.0 / 128.0;
/// The narrowest [`Caps::sector`] a cap takes (a cone of half-angle 3°).
pub const MIN_SECTOR: f32 = 0.05;
/// A cap whose best sector is wider than this stays a whole disc (a sphere's best is about
/// 0.95: a wedge of ghosts would buy it little and add one more seam inside the cap).
pub const DISC_SECTOR: f32 = 0.9;
/// How far a cap's radius goes from the arc length towards the conformal map where its rings
/// would be longer than their meridians ([`Caps::warp`]): the ring-over-meridian stretch `x` of
/// the equidistant cap becomes `x^(1 - CAP_CONFORMAL)`.
pub const CAP_CONFORMAL: f64 = 0.75;
/// The largest ring-over-meridian stretch [`Caps::warp`] answers for (a pole bin's girth, taken
/// from its neighbour, can claim any).
pub const CAP_STRETCH_MAX: f64 = 4.0;
/// Chart ids of the root cap (sweep `v = 0`) and the tip cap (`v = 1`).
pub const CAP_CHARTS: [u16; 2] = [0xFFE0, 0xFFE1];

/// Which body chart a point of the body maps to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyChart {
    /// The band around the body's middle.
    Band,
    /// The root cap (0) or the tip cap (1).
    Cap(usize),
}

/// The cap charts of a measured layout and the band's arc-length map.
#[derive(Debug, Clone, PartialEq)]
pub struct Caps {
    /// Meridian arc length from the root pole at sweep `v = i / ARC_SAMPLES`, as a share of the
    /// whole (`arc[0] = 0`, `arc[ARC_SAMPLES] = 1`, strictly increasing).
    pub arc: [f32; ARC_SAMPLES + 1],
    /// The meridian's pole-to-pole length in atlas units (atlas units per mm times its mm).
    pub length: f32,
    /// Arc shares of the two cuts: the band owns `[cut[0], cut[1]]`, the root cap below, the
    /// tip cap above.
    pub cut: [f32; 2],
    /// Arc shares at the band rectangle's bottom and top edges (the cuts ∓ [`GHOST`]; may fall
    /// outside `[0, 1]`, where the band's ghost rows repeat the pole).
    pub band_arc: [f32; 2],
    /// Share of the full turn each cap's chart spans around its pole: 1 is a disc (the
    /// azimuthal equidistant cap), less is a sector, a cone unrolled flat (`sin` of its
    /// half-angle), so a tapering end's texels are as long as wide. The rest of the disc, the
    /// wedge past the sector, holds ghosts of the texels across the sector's two edges.
    pub sector: [f32; 2],
    /// The turn (share of a full one, counter-clockwise from the atlas's `+u`, mirrored in `v`
    /// for the root cap) at which each cap's `u = 0` edge lies: a sector is turned so that its
    /// bounding box is small in the packing's tight direction.
    pub turn0: [f32; 2],
    /// Cap centres (the poles) in the atlas.
    pub centre: [[f32; 2]; 2],
    /// Cap rectangles in the atlas (the owned disc or sector and the ghosts around it: its
    /// bounding box plus [`GHOST`] on each side).
    pub rect: [ChartRect; 2],
    /// Per ray `j` of the sweep's `u` ([`RAYS`]), the meridian arc length from the root pole
    /// along that ray at sweep `v = i / ARC_SAMPLES`, in [`Caps::arc`]'s unit (a share of the
    /// median meridian's whole; `ray[j][0] = 0`, increasing). A cap's radius at a point is the
    /// arc along its own ray from the pole ([`Caps::cap_to_atlas`]), so where the rings are not
    /// circles round the axis (a ribbed tomato's scaled ribbed sections) its rings in the atlas
    /// bend with them and stay square to its rays, instead of shearing across a rib's flank.
    pub ray: [[f32; ARC_SAMPLES + 1]; RAYS],
    /// Per cap, its radius (in [`Caps::arc`]'s unit) at the median meridian's arc distance
    /// from its pole at sample `i` (cap 0: `arc[i]`; cap 1: `1 - arc[ARC_SAMPLES - i]`);
    /// linear between, the distance itself past the last. The arc distance `r` is the radius
    /// wherever the equidistant cap's rings are no longer than their meridians; where they are
    /// longer by `x` (a blunt point in a sector cut for the cone behind it: `girth / 2πσr`),
    /// `d ln ρ / d ln r` is `x^-CAP_CONFORMAL` instead of 1 ([`CAP_CONFORMAL`]), integrated in from
    /// the cut, so the stretch falls to `x^(1 - CAP_CONFORMAL)` and the inner rings open out
    /// (denser texels there: the conformal map's price, paid in part).
    pub warp: [[f32; ARC_SAMPLES + 1]; 2],
    /// The band's `u` lines: per sample `i` of the sweep's `v` (`ARC_SAMPLES + 1` rows), the
    /// sweep's `u` at band turn `j / TURNS` (`TURNS + 1` values, `0` and `1` at the ends, so the
    /// band's `u` seam is the sweep's, increasing). A band turn's line leaves the band's widest
    /// ring at that sweep `u` and runs square to the rings (the constant-`v` rings of the base
    /// skin, along which a ribbed section's scaled copies slide across a rib's flank: `∂p/∂v ·
    /// ∂p/∂u = s s' r r'`) [`BAND_SQUARE`] of the way ([`BodyProfile::turn`]); empty: the band's
    /// `u` is the sweep's.
    pub band_u: Vec<[f32; TURNS + 1]>,
}

impl Caps {
    /// The band's turn at sweep `u` and `v` ([`Caps::band_u`] inverted along its row; the
    /// identity without a table).
    pub fn band_turn(&self, u: f32, v: f32) -> f32 {
        let u = u.clamp(0.0, 1.0);
        if self.band_u.len() != ARC_SAMPLES + 1 {
            return u;
        }
        let x = v.clamp(0.0, 1.0) * ARC_SAMPLES as f32;
        let i = (x.floor() as usize).min(ARC_SAMPLES - 1);
        let f = x - i as f32;
        let (r0, r1) = (&self.band_u[i], &self.band_u[i + 1]);
        let at = |j: usize| r0[j] + (r1[j] - r0[j]) * f;
        // Last turn at or below `u` (each blended row increases from 0 to 1).
        let (mut lo, mut hi) = (0usize, TURNS);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if at(mid) <= u {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (a, b) = (at(lo), at(hi));
        let g = if b > a {
            ((u - a) / (b - a)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (lo as f32 + g) / TURNS as f32
    }

    /// The sweep's `u` at band turn `w` and sweep `v` (the inverse of [`Caps::band_turn`]:
    /// [`Caps::band_u`] linear in both).
    pub fn sweep_turn(&self, w: f32, v: f32) -> f32 {
        let w = w.clamp(0.0, 1.0);
        if self.band_u.len() != ARC_SAMPLES + 1 {
            return w;
        }
        let x = v.clamp(0.0, 1.0) * ARC_SAMPLES as f32;
        let i = (x.floor() as usize).min(ARC_SAMPLES - 1);
        let f = x - i as f32;
        let y = w * TURNS as f32;
        let j = (y.floor() as usize).min(TURNS - 1);
        let g = y - j as f32;
        let row = |r: &[f32; TURNS + 1]| r[j] + (r[j + 1] - r[j]) * g;
        let (a, b) = (row(&self.band_u[i]), row(&self.band_u[i + 1]));
        a + (b - a) * f
    }

    /// The arc share at sweep `v` (piecewise linear in the table).
    pub fn arc_at(&self, v: f32) -> f32 {
        table_at(&self.arc, v)
    }

    /// The sweep `v` at arc share `a` (the inverse of [`Caps::arc_at`], clamped to `[0, 1]`).
    pub fn v_at(&self, a: f32) -> f32 {
        if a.is_nan() || a <= 0.0 {
            return 0.0;
        }
        if a >= 1.0 {
            return 1.0;
        }
        // First sample above `a` (the table is strictly increasing).
        let hi = self.arc.partition_point(|&x| x <= a).clamp(1, ARC_SAMPLES);
        let (a0, a1) = (self.arc[hi - 1], self.arc[hi]);
        let f = if a1 > a0 { (a - a0) / (a1 - a0) } else { 0.0 };
        ((hi - 1) as f32 + f) / ARC_SAMPLES as f32
    }

    /// The chart a point at arc share `a` belongs to.
    pub fn chart_of(&self, a: f32) -> BodyChart {
        if a < self.cut[0] {
            BodyChart::Cap(0)
        } else if a > self.cut[1] {
            BodyChart::Cap(1)
        } else {
            BodyChart::Band
        }
    }

    /// The arc along ray `u` from the root pole to sweep `v`, in [`Caps::arc`]'s unit (the
    /// [`Caps::ray`] table, linear in `v` and, between the two nearest rays, in `u`, which
    /// wraps).
    pub fn ray_arc(&self, u: f32, v: f32) -> f32 {
        let ((j0, j1), f) = ray_pair(u);
        let (a0, a1) = (table_at(&self.ray[j0], v), table_at(&self.ray[j1], v));
        a0 + (a1 - a0) * f
    }

    /// Distance in the atlas from cap `k`'s pole of the body point at turn `u` and sweep `v`:
    /// the arc along ray `u` from that pole ([`Caps::ray_arc`]) at the layout's scale.
    pub fn cap_radius(&self, k: usize, u: f32, v: f32) -> f32 {
        let a = self.ray_arc(u, v);
        let r = if k == 0 { a } else { self.ray_arc(u, 1.0) - a };
        self.length * self.warp_of(k, r)
    }

    /// The median meridian's arc distance from cap `k`'s pole at sample `i` (increasing in `i`).
    fn pole_distance(&self, k: usize, i: usize) -> f32 {
        if k == 0 {
            self.arc[i]
        } else {
            1.0 - self.arc[ARC_SAMPLES - i]
        }
    }

    /// Cap `k`'s radius at arc distance `r` from its pole ([`Caps::warp`]), both in
    /// [`Caps::arc`]'s unit.
    pub fn warp_of(&self, k: usize, r: f32) -> f32 {
        if r.is_nan() || r <= 0.0 {
            return 0.0;
        }
        if r >= self.pole_distance(k, ARC_SAMPLES) {
            return r - self.pole_distance(k, ARC_SAMPLES) + self.warp[k][ARC_SAMPLES];
        }
        let (mut lo, mut hi) = (0usize, ARC_SAMPLES);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if self.pole_distance(k, mid) <= r {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (d0, d1) = (self.pole_distance(k, lo), self.pole_distance(k, hi));
        let f = if d1 > d0 { (r - d0) / (d1 - d0) } else { 0.0 };
        self.warp[k][lo] + (self.warp[k][hi] - self.warp[k][lo]) * f
    }

    /// The arc distance from cap `k`'s pole at radius `w` (the inverse of [`Caps::warp_of`]).
    pub fn unwarp(&self, k: usize, w: f32) -> f32 {
        let table = &self.warp[k];
        if w.is_nan() || w <= 0.0 {
            return 0.0;
        }
        if w >= table[ARC_SAMPLES] {
            return w - table[ARC_SAMPLES] + self.pole_distance(k, ARC_SAMPLES);
        }
        let hi = table.partition_point(|&x| x <= w).clamp(1, ARC_SAMPLES);
        let (w0, w1) = (table[hi - 1], table[hi]);
        let f = if w1 > w0 { (w - w0) / (w1 - w0) } else { 0.0 };
        let (d0, d1) = (self.pole_distance(k, hi - 1), self.pole_distance(k, hi));
        d0 + (d1 - d0) * f
    }

    /// The sweep `v` on ray `u` at distance `rho` (atlas units) from cap `k`'s pole: the
    /// inverse of [`Caps::cap_radius`] in `v`, clamped to `[0, 1]`.
    pub fn v_on_ray(&self, k: usize, u: f32, rho: f32) -> f32 {
        let ((j0, j1), f) = ray_pair(u);
        let col = |i: usize| self.ray[j0][i] + (self.ray[j1][i] - self.ray[j0][i]) * f;
        let r = self.unwarp(k, rho / self.length);
        let target = if k == 0 { r } else { col(ARC_SAMPLES) - r };
        if target.is_nan() || target <= 0.0 {
            return 0.0;
        }
        if target >= col(ARC_SAMPLES) {
            return 1.0;
        }
        // First sample above the target (the column is increasing).
        let (mut lo, mut hi) = (0usize, ARC_SAMPLES);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if col(mid) <= target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (a0, a1) = (col(lo), col(hi));
        let g = if a1 > a0 {
            (target - a0) / (a1 - a0)
        } else {
            0.0
        };
        ((lo as f32 + g) / ARC_SAMPLES as f32).clamp(0.0, 1.0)
    }

    /// Atlas point of cap `k` at turn `u` and sweep `v`: the arc length along ray `u` from the
    /// pole as the radius ([`Caps::cap_radius`]), `u` times the cap's [`Caps::sector`] of a
    /// turn as the angle. The root cap is mirrored so both caps keep the band's winding (UV
    /// triangles counter-clockwise seen from outside).
    pub fn cap_to_atlas(&self, k: usize, u: f32, v: f32) -> [f32; 2] {
        let rho = self.cap_radius(k, u, v);
        let (s, c) = libm::sincosf(std::f32::consts::TAU * (self.turn0[k] + self.sector[k] * u));
        let sign = if k == 0 { -1.0 } else { 1.0 };
        [
            self.centre[k][0] + rho * c,
            self.centre[k][1] + sign * rho * s,
        ]
    }

    /// Turn `u ∈ [0, 1)` and sweep `v` of atlas point `uv` of cap `k` (the inverse of
    /// [`Caps::cap_to_atlas`]; any point of the plane has one, `u = 0` at the centre, `v`
    /// clamped to `[0, 1]`). A point in the wedge past a sector ([`Caps::in_sector`] false)
    /// takes the turn continued across the nearer of the sector's edges, wrapped into `[0, 1)`.
    pub fn cap_from_atlas(&self, k: usize, uv: [f32; 2]) -> (f32, f32) {
        let dx = uv[0] - self.centre[k][0];
        let dy = uv[1] - self.centre[k][1];
        let rho = (dx * dx + dy * dy).sqrt();
        let t = self.turn(k, uv);
        let sigma = self.sector[k];
        let u = if t <= sigma {
            t / sigma
        } else if t < 0.5 * (1.0 + sigma) {
            // Past the edge at `u = 1`: on from `u = 0`.
            (t - sigma) / sigma
        } else {
            // Before the edge at `u = 0`: back from `u = 1`.
            1.0 - (1.0 - t) / sigma
        };
        let u = u.rem_euclid(1.0).min(1.0 - f32::EPSILON);
        (u, self.v_on_ray(k, u, rho))
    }

    /// Whether atlas point `uv` lies in cap `k`'s sector (always, for a disc), where the mesh
    /// maps the body; outside it, in the wedge, the cap holds ghosts.
    pub fn in_sector(&self, k: usize, uv: [f32; 2]) -> bool {
        self.sector[k] >= 1.0 || self.turn(k, uv) <= self.sector[k]
    }

    /// Across a sector cap's seam ([`Caps::sector`] below 1), the other atlas point of the
    /// surface point at `uv` of cap `k`: a point of the sector within [`GHOST`] (along its
    /// ring) of one of its edges has a copy in the wedge past the other edge, and a wedge point
    /// within [`GHOST`] of an edge the sector's point it continues. `None` elsewhere and on a
    /// disc.
    pub fn across_seam(&self, k: usize, uv: [f32; 2]) -> Option<[f32; 2]> {
        let sigma = self.sector[k];
        if sigma >= 1.0 {
            return None;
        }
        let dx = uv[0] - self.centre[k][0];
        let dy = uv[1] - self.centre[k][1];
        let rho = (dx * dx + dy * dy).sqrt();
        if rho <= 0.0 {
            return None;
        }
        let t = self.turn(k, uv);
        // Turns of the ring at this radius that GHOST spans, at most half the wedge.
        let reach = (GHOST / (std::f32::consts::TAU * rho)).min(0.5 * (1.0 - sigma));
        let to = if t <= sigma {
            if t <= reach {
                t + sigma
            } else if sigma - t <= reach {
                t - sigma + 1.0
            } else {
                return None;
            }
        } else if t - sigma <= reach {
            t - sigma
        } else if 1.0 - t <= reach {
            t + sigma - 1.0
        } else {
            return None;
        };
        let (s, c) = libm::sincosf(std::f32::consts::TAU * (self.turn0[k] + to));
        let sign = if k == 0 { -1.0 } else { 1.0 };
        Some([
            self.centre[k][0] + rho * c,
            self.centre[k][1] + sign * rho * s,
        ])
    }

    /// Share of a full turn, in `[0, 1)`, of atlas point `uv` around cap `k`'s centre, counted
    /// the way [`Caps::cap_to_atlas`] turns (0 at the centre).
    fn turn(&self, k: usize, uv: [f32; 2]) -> f32 {
        let dx = uv[0] - self.centre[k][0];
        let dy = uv[1] - self.centre[k][1];
        let sign = if k == 0 { -1.0 } else { 1.0 };
        if dx == 0.0 && dy == 0.0 {
            return 0.0;
        }
        (libm::atan2f(sign * dy, dx) / std::f32::consts::TAU - self.turn0[k])
            .rem_euclid(1.0)
            .min(1.0 - f32::EPSILON)
    }
}

/// The band's `u` lines ([`Caps::band_u`]) from a profile's ring-square slopes `turn`
/// ([`BodyProfile::turn`]): per turn `j`, the line through `u = j / TURNS` on row `reference`
/// integrated row by row (Heun's steps, the slope linear in `u` between turns) up and down to
/// `rows`, held past them; each row's lines then shifted by its seam line's (so the band's `u`
/// seam stays the sweep's) and taken [`BAND_SQUARE`] of their way from the sweep's rays, and
/// kept increasing. Empty (the sweep's rays) where no line would turn [`BAND_SHIFT_MIN`].
fn band_lines(turn: &[Vec<f32>], rows: [usize; 2], reference: usize) -> Vec<[f32; TURNS + 1]> {
    let t = TURNS as f32;
    let h = 1.0 / ARC_SAMPLES as f32;
    let slope = |i: usize, u: f32| {
        let x = u.rem_euclid(1.0) * t;
        let j = (x.floor() as usize).min(TURNS - 1);
        let f = x - j as f32;
        let r = &turn[i];
        r[j] + (r[(j + 1) % TURNS] - r[j]) * f
    };
    let start: [f32; TURNS] = std::array::from_fn(|j| j as f32 / t);
    let mut lines = vec![start; ARC_SAMPLES + 1];
    let reference = reference.clamp(rows[0], rows[1]);
    for up in [true, false] {
        let mut i = reference;
        loop {
            let next = if up { i + 1 } else { i.wrapping_sub(1) };
            if next < rows[0] || next > rows[1] {
                break;
            }
            let step = if up { h } else { -h };
            let mut row = lines[i];
            for u in &mut row {
                let k1 = slope(i, *u);
                let k2 = slope(next, *u + step * k1);
                *u += 0.5 * step * (k1 + k2);
            }
            lines[next] = row;
            i = next;
        }
    }
    for i in 0..=ARC_SAMPLES {
        lines[i] = lines[i.clamp(rows[0], rows[1])];
    }
    let eps = 1e-3 / t;
    let shift = lines
        .iter()
        .flat_map(|l| {
            l.iter()
                .enumerate()
                .map(move |(j, u)| (u - l[0] - j as f32 / t).abs())
        })
        .fold(0.0f32, f32::max);
    if BAND_SQUARE * shift < BAND_SHIFT_MIN {
        return Vec::new();
    }
    lines
        .iter()
        .map(|line| {
            let mut row = [0.0f32; TURNS + 1];
            for j in 1..TURNS {
                let w = j as f32 / t;
                let u = w + BAND_SQUARE * (line[j] - line[0] - w);
                row[j] = u.max(row[j - 1] + eps).min(1.0 - (TURNS - j) as f32 * eps);
            }
            row[TURNS] = 1.0;
            row
        })
        .collect()
}

/// A table over the sweep's `v` ([`ARC_SAMPLES`] intervals) at `v`, clamped to `[0, 1]`:
/// linear between its samples.
fn table_at(table: &[f32; ARC_SAMPLES + 1], v: f32) -> f32 {
    let x = v.clamp(0.0, 1.0) * ARC_SAMPLES as f32;
    let i = (x.floor() as usize).min(ARC_SAMPLES - 1);
    table[i] + (table[i + 1] - table[i]) * (x - i as f32)
}

/// Ray `j` and `j + 1` (wrapped) whose centres lie either side of turn `u`, and how far `u`
/// lies from the first to the second.
fn ray_pair(u: f32) -> ((usize, usize), f32) {
    let x = u.rem_euclid(1.0) * RAYS as f32 - 0.5;
    let j = x.floor();
    let f = x - j;
    let j0 = (j as i64).rem_euclid(RAYS as i64) as usize;
    ((j0, (j0 + 1) % RAYS), f.clamp(0.0, 1.0))
}

/// Per bin of the sweep's `v` (bin `i` covers `[i, i + 1) / n`), a body's girth and the
/// meridian's speed, measured on its base skin: what [`Layout::for_profile`] needs.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyProfile {
    /// Circumference in metres (`|∂p/∂u|`, median over the bin).
    pub girth: Vec<f32>,
    /// Metres of meridian per unit of `v` (`|∂p/∂v|`, median over the bin).
    pub speed: Vec<f32>,
    /// The meridian's speed per ray: [`RAYS`] rows (ray `j` the meridian at the sweep's
    /// `u = (j + 0.5) / RAYS`) of one value per bin of `v`, each as `speed`'s but measured along
    /// that one meridian; empty, every ray runs at `speed`.
    pub rays: Vec<Vec<f32>>,
    /// Per bin edge `i` of `v` (`n + 1` rows, `v = i / n`), per turn `j` ([`TURNS`] values,
    /// `u = j / TURNS`): `du/dv` of the line square to the ring `v` there, `-(∂p/∂u · ∂p/∂v) /
    /// |∂p/∂u|²` (0 where unmeasured), what [`Caps::band_u`] integrates; empty, none.
    pub turn: Vec<Vec<f32>>,
}

impl Layout {
    /// The layout whose body rectangle spans `[0, BODY_V_MAX]` in `v` and is `around / along`
    /// times as wide as tall (`around`: a typical circumference of the base body, `along`: its
    /// pole-to-pole meridian length, any unit), at most the atlas's width: a texel covers as many
    /// millimetres around as along on a body longer than `BODY_V_MAX` times its girth (banana,
    /// carrot, pear). A rounder body keeps the full width. The width is rounded down to
    /// [`LAYOUT_STEP`] (at least one step). Non-finite or non-positive lengths give the default.
    /// No caps: [`Layout::for_profile`] is the measured layout with them.
    pub fn for_body(around: f32, along: f32) -> Layout {
        if !(around.is_finite() && along.is_finite() && around > 0.0 && along > 0.0) {
            return Layout::default();
        }
        let width = around / along * BODY_V_MAX;
        if width >= 1.0 {
            return Layout::default();
        }
        let snap = ((width / LAYOUT_STEP + 1e-3).floor() * LAYOUT_STEP).max(LAYOUT_STEP);
        Layout {
            body: ChartRect {
                u0: 0.0,
                v0: 0.0,
                u1: snap,
                v1: BODY_V_MAX,
            },
            caps: None,
            slots: BRANCH_SLOTS,
            slot_rects: default_slot_rects(),
        }
    }

    /// The band-and-caps layout of a body with this profile, as large as fits the atlas's body
    /// area `[0, 1] × [0, BODY_V_MAX]` at one scale (atlas units per mm) for every chart:
    ///
    /// * the cuts are the pair of profile bin edges that stretch texels least: the area-weighted
    ///   mean of ln(anisotropy)² over the body, where a cap texel at arc length `s` from its pole
    ///   is stretched by `girth / 2πs` (an equidistant cap is exact on a flat disc, 1.11 at a
    ///   sphere's 46° from the pole, `1 / sin α` on a cone of half-angle α) and a band texel by
    ///   `girth / reference` (each in whichever direction is above 1);
    /// * the band's reference girth is the area-weighted median over it (so half the band's
    ///   texels are wider than tall and half narrower); the band is as wide as that and as tall
    ///   as its meridian length, plus [`GHOST`] at each end; its width is rounded down to
    ///   [`LAYOUT_STEP`];
    /// * each cap spans [`Caps::sector`] of a turn: for the cuts, the σ that minimises the same
    ///   score over it (`ln σ` the area-weighted mean of `ln(girth / 2πs)`: a cone of
    ///   half-angle α unrolls to a sector of `sin α` turns with isotropic texels at one
    ///   density); at the chosen cuts, the σ that minimises what the stretch leaves after the
    ///   cap's warp ([`Caps::warp`], which opens out rings longer than their meridians, so a
    ///   blunt point no longer pulls the sector wider than the cone behind it); σ is kept in
    ///   `[MIN_SECTOR, 1]` and rounded up to 1 (a disc) above [`DISC_SECTOR`];
    /// * each ray of `u` keeps its own arc from the pole ([`BodyProfile::rays`], [`Caps::ray`]);
    ///   each cap's rectangle is its disc's or sector's bounding box (radius: the longest ray's
    ///   pole-to-cut arc length) plus [`GHOST`] on each side;
    /// * two packings are tried, the caps side by side above the band (round bodies) or stacked
    ///   right of it (long ones), each with the sectors' bisectors along `v` or along `u`, and
    ///   the one with the largest scale is kept.
    ///
    /// A profile that is empty, has mismatched lengths or a non-finite or non-positive value
    /// anywhere, or leaves no band, gives `None` (the caller keeps a capless layout).
    pub fn for_profile(profile: &BodyProfile) -> Option<Layout> {
        let n = profile.girth.len();
        if n < 4 || profile.speed.len() != n {
            return None;
        }
        let ok = |x: &f32| x.is_finite() && *x >= 0.0;
        if !profile.girth.iter().all(ok) || !profile.speed.iter().all(ok) {
            return None;
        }
        if !profile.rays.is_empty()
            && (profile.rays.len() != RAYS
                || profile
                    .rays
                    .iter()
                    .any(|r| r.len() != n || !r.iter().all(ok)))
        {
            return None;
        }
        if !profile.turn.is_empty()
            && (n != ARC_SAMPLES
                || profile.turn.len() != n + 1
                || profile
                    .turn
                    .iter()
                    .any(|r| r.len() != TURNS || !r.iter().all(|x| x.is_finite())))
        {
            return None;
        }
        let mean_speed = profile.speed.iter().sum::<f32>() / n as f32;
        if mean_speed.is_nan() || mean_speed <= 0.0 {
            return None;
        }
        // Arc length per bin (never 0, so the table is strictly increasing), in metres.
        let seg: Vec<f64> = profile
            .speed
            .iter()
            .map(|&s| f64::from(s.max(1e-3 * mean_speed)) / n as f64)
            .collect();
        let total: f64 = seg.iter().sum();
        let mut cum = Vec::with_capacity(n + 1);
        cum.push(0.0f64);
        for s in &seg {
            cum.push(cum.last().unwrap() + s);
        }
        let mut arc = [0.0f32; ARC_SAMPLES + 1];
        for (i, a) in arc.iter_mut().enumerate() {
            let x = i as f64 / ARC_SAMPLES as f64 * n as f64;
            let b = (x.floor() as usize).min(n - 1);
            let f = x - b as f64;
            *a = ((cum[b] + seg[b] * f) / total) as f32;
        }
        arc[ARC_SAMPLES] = 1.0;
        for i in 1..=ARC_SAMPLES {
            if arc[i] <= arc[i - 1] {
                return None;
            }
        }
        // Each ray's own arc from the root pole, in the same unit (the median meridian's whole).
        let mut ray = [arc; RAYS];
        if !profile.rays.is_empty() {
            for (r, speeds) in ray.iter_mut().zip(&profile.rays) {
                let seg: Vec<f64> = speeds
                    .iter()
                    .map(|&s| f64::from(s.max(1e-3 * mean_speed)) / n as f64)
                    .collect();
                let mut cum = 0.0f64;
                let mut at = vec![0.0f64];
                for s in &seg {
                    cum += s;
                    at.push(cum);
                }
                for (i, a) in r.iter_mut().enumerate() {
                    let x = i as f64 / ARC_SAMPLES as f64 * n as f64;
                    let b = (x.floor() as usize).min(n - 1);
                    let f = x - b as f64;
                    *a = ((at[b] + seg[b] * f) / total) as f32;
                }
            }
        }
        // The cuts: the pair of bin edges whose charts stretch texels least, scored by the
        // area-weighted mean of ln(anisotropy)² (a cap's texel at arc length s from its pole
        // is stretched by girth / 2πs; a band's by girth / its reference girth).
        let centre_s = |i: usize| cum[i] + 0.5 * seg[i];
        let area: Vec<f64> = (0..n)
            .map(|i| f64::from(profile.girth[i]) * seg[i])
            .collect();
        let area_sum: f64 = area.iter().sum();
        if area_sum.is_nan() || area_sum <= 0.0 {
            return None;
        }
        let ln2 = |ratio: f64| {
            let l = libm::log(ratio.max(1e-9));
            l * l
        };
        // Per bin and cap, `ln(girth / 2πs)`: the log stretch of an equidistant disc there;
        // a sector of σ turns takes `ln σ` off it, and where what is left is positive (rings
        // longer than meridians) the cap's warp ([`Caps::warp`]) takes `CAP_CONFORMAL` of it
        // (up to [`CAP_STRETCH_MAX`]). The chosen caps' σ minimises the area-weighted square of
        // the stretch left (convex in `ln σ`: a golden-section search).
        let tau = std::f64::consts::TAU;
        let log_stretch = |i: usize, k: usize| {
            let s = if k == 0 {
                centre_s(i)
            } else {
                total - centre_s(i)
            };
            libm::log((f64::from(profile.girth[i]) / (tau * s)).max(1e-9))
        };
        let ln_max = libm::log(CAP_STRETCH_MAX);
        let left = |q: f64| {
            if q <= 0.0 {
                q
            } else if q <= ln_max {
                (1.0 - CAP_CONFORMAL) * q
            } else {
                q - CAP_CONFORMAL * ln_max
            }
        };
        // Per cap, its bins from the pole: (weight, log stretch).
        let from_pole: [Vec<(f64, f64)>; 2] = [
            (0..n).map(|i| (area[i], log_stretch(i, 0))).collect(),
            (0..n)
                .map(|i| (area[n - 1 - i], log_stretch(n - 1 - i, 1)))
                .collect(),
        ];
        let cost_at = |k: usize, bins: usize, ln_sigma: f64| -> f64 {
            from_pole[k][..bins]
                .iter()
                .map(|&(w, x)| {
                    let l = left(x - ln_sigma);
                    w * l * l
                })
                .sum()
        };
        // Cap `k` over its first `bins` bins from its pole: σ.
        let fit = |k: usize, bins: usize| -> f64 {
            let (mut lo, mut hi) = (libm::log(f64::from(MIN_SECTOR)), 0.0f64);
            let g = 0.5 * (5f64.sqrt() - 1.0);
            for _ in 0..48 {
                let a = hi - g * (hi - lo);
                let b = lo + g * (hi - lo);
                if cost_at(k, bins, a) <= cost_at(k, bins, b) {
                    hi = b;
                } else {
                    lo = a;
                }
            }
            let ln_sigma = 0.5 * (lo + hi);
            if ln_sigma > libm::log(f64::from(DISC_SECTOR)) {
                1.0
            } else {
                libm::exp(ln_sigma)
            }
        };
        // The cuts are chosen on the equidistant caps' cost (the warp's gain at a blunt point
        // would draw a cut far into a tapering body, where spawned branches join and fold);
        // prefix sums (weight, Σwx, Σwx²) from each pole give every candidate's in O(1).
        let mut sums = [vec![[0.0f64; 3]; n + 1], vec![[0.0f64; 3]; n + 1]];
        for i in 0..n {
            for k in 0..2 {
                let (w, x) = from_pole[k][i];
                let p = sums[k][i];
                sums[k][i + 1] = [p[0] + w, p[1] + w * x, p[2] + w * x * x];
            }
        }
        let cap = |k: usize, bins: usize| -> (f64, f64) {
            let [w, wx, wxx] = sums[k][bins];
            let ln_sigma = if w > 0.0 {
                (wx / w).clamp(libm::log(f64::from(MIN_SECTOR)), 0.0)
            } else {
                0.0
            };
            let ln_sigma = if ln_sigma > libm::log(f64::from(DISC_SECTOR)) {
                0.0
            } else {
                ln_sigma
            };
            (
                wxx - 2.0 * ln_sigma * wx + ln_sigma * ln_sigma * w,
                libm::exp(ln_sigma),
            )
        };
        let median_girth = |lo: usize, hi: usize| -> f64 {
            let mut b: Vec<(f32, f64)> = (lo..hi).map(|i| (profile.girth[i], area[i])).collect();
            b.sort_by(|x, y| x.0.total_cmp(&y.0));
            let half = b.iter().map(|x| x.1).sum::<f64>() * 0.5;
            let mut acc = 0.0;
            for &(g, w) in &b {
                acc += w;
                if acc >= half {
                    return f64::from(g);
                }
            }
            f64::from(b.last().map_or(0.0, |x| x.0))
        };
        let mut best: Option<(f64, usize, usize, f64)> = None;
        for c0 in 1..n {
            let root = cap(0, c0).0;
            for c1 in (c0 + 2)..n {
                let tip = cap(1, n - c1).0;
                let reference = median_girth(c0, c1);
                if reference.is_nan() || reference <= 0.0 {
                    continue;
                }
                let band: f64 = (c0..c1)
                    .map(|i| area[i] * ln2(f64::from(profile.girth[i]) / reference))
                    .sum();
                let score = (root + tip + band) / area_sum;
                if best.is_none_or(|b| score < b.0) {
                    best = Some((score, c0, c1, reference));
                }
            }
        }
        let (_, c0, c1, girth) = best?;
        let sector = [fit(0, c0) as f32, fit(1, n - c1) as f32];
        let cut = [(cum[c0] / total) as f32, (cum[c1] / total) as f32];
        let girth = girth as f32;
        let total = total as f32;
        let band_len = total * (cut[1] - cut[0]);
        // Each cap's radius at its cut: the longest ray's arc from the pole (the table sampled
        // at the cut's bin edge).
        let (v0, v1) = (c0 as f32 / n as f32, c1 as f32 / n as f32);
        // Each cap's radius over its arc distance from the pole (`Caps::warp`), integrated in
        // from the cut: per sample interval, `ln ρ` falls by `m ln(r1 / r0)` where `m` is
        // `x^-CAP_CONFORMAL` (at most 1) and `x` the equidistant cap's ring stretch there.
        let mut warp = [[0.0f32; ARC_SAMPLES + 1]; 2];
        for k in 0..2 {
            let dist = |i: usize| -> f64 {
                if k == 0 {
                    f64::from(arc[i])
                } else {
                    1.0 - f64::from(arc[ARC_SAMPLES - i])
                }
            };
            let sigma = f64::from(sector[k]);
            let mut ln_w = 0.0f64;
            for i in (0..=ARC_SAMPLES).rev() {
                let d = dist(i);
                // Sample `i`'s sweep `v`, and whether the interval below it lies in the cap.
                let v = if k == 0 { i } else { ARC_SAMPLES - i } as f32 / ARC_SAMPLES as f32;
                let inside = if k == 0 { v <= v0 } else { v >= v1 };
                warp[k][i] = if i == 0 {
                    0.0
                } else {
                    (d * libm::exp(ln_w)) as f32
                };
                if i == 0 || !inside {
                    continue;
                }
                let below = dist(i - 1);
                let mid_v = if k == 0 {
                    (i as f64 - 0.5) / ARC_SAMPLES as f64
                } else {
                    (ARC_SAMPLES as f64 - i as f64 + 0.5) / ARC_SAMPLES as f64
                };
                let b = ((mid_v * n as f64) as usize).min(n - 1);
                let s = 0.5 * (d + below) * f64::from(total);
                let x =
                    (f64::from(profile.girth[b]) / (tau * sigma * s)).clamp(1.0, CAP_STRETCH_MAX);
                let m = libm::pow(x, -CAP_CONFORMAL);
                if below > 0.0 {
                    ln_w += (1.0 - m) * libm::log(d / below);
                }
            }
        }
        let cap_len = [
            total * ray.iter().map(|r| table_at(r, v0)).fold(0.0f32, f32::max),
            total
                * ray
                    .iter()
                    .map(|r| r[ARC_SAMPLES] - table_at(r, v1))
                    .fold(0.0f32, f32::max),
        ];
        let (g, gap) = (GHOST, CHART_GAP);
        // Largest scale k (atlas units per metre) with every `a·k + b <= c`.
        let scale = |rules: &[(f32, f32, f32)]| -> f32 {
            rules
                .iter()
                .map(|&(a, b, c)| if a > 0.0 { (c - b) / a } else { f32::INFINITY })
                .fold(f32::INFINITY, f32::min)
        };
        // Each cap's bounding box per unit of radius, its sector's bisector along `v` (a
        // short box for the caps side by side above the band) or along `u` (a narrow one for
        // the caps stacked beside it); `u = 0` at the turn `turn0`.
        let boxes = |along_v: bool| -> [([f32; 4], f32); 2] {
            [0, 1].map(|c| {
                let sigma = sector[c];
                if sigma >= 1.0 {
                    return ([-1.0, 1.0, -1.0, 1.0], 0.0);
                }
                let bisector = if along_v { 0.25 } else { 0.0 };
                let turn0 = bisector - 0.5 * sigma;
                let sign = if c == 0 { -1.0 } else { 1.0 };
                let mut ext = [0.0f32; 4];
                let mut take = |t: f32| {
                    let (y, x) = libm::sincosf(std::f32::consts::TAU * t);
                    ext = [
                        ext[0].min(x),
                        ext[1].max(x),
                        ext[2].min(sign * y),
                        ext[3].max(sign * y),
                    ];
                };
                take(turn0);
                take(turn0 + sigma);
                for q in 0..4 {
                    // A quarter turn inside the sector reaches the circle's extreme there.
                    let t = 0.25 * q as f32;
                    if (t - turn0).rem_euclid(1.0) <= sigma {
                        take(t);
                    }
                }
                (ext, turn0)
            })
        };
        let size = |e: [f32; 4], c: usize| [(e[1] - e[0]) * cap_len[c], (e[3] - e[2]) * cap_len[c]];
        // Both packings with both turns of the sectors; the largest scale wins (the first of
        // equals: above, bisectors along `v`).
        // (scale, above, per cap (unit box, turn0), per cap box size in metres)
        type Packing = (f32, bool, [([f32; 4], f32); 2], [[f32; 2]; 2]);
        let mut pick: Option<Packing> = None;
        for above in [true, false] {
            for along_v in [true, false] {
                let b = boxes(along_v);
                let w = [0, 1].map(|c| size(b[c].0, c));
                let k = if above {
                    scale(&[
                        (girth, 0.0, 1.0),
                        (w[0][0] + w[1][0], 4.0 * g + gap, 1.0),
                        (band_len + w[0][1].max(w[1][1]), 4.0 * g + gap, BODY_V_MAX),
                    ])
                } else {
                    scale(&[
                        (girth + w[0][0].max(w[1][0]), 2.0 * g + gap, 1.0),
                        (band_len, 2.0 * g, BODY_V_MAX),
                        (w[0][1] + w[1][1], 4.0 * g + gap, BODY_V_MAX),
                    ])
                };
                if pick.is_none_or(|p| k > p.0) {
                    pick = Some((k, above, b, w));
                }
            }
        }
        let (k, above, boxes, dims) = pick?;
        if !(k.is_finite() && k > 0.0) {
            return None;
        }
        let width = ((k * girth / LAYOUT_STEP + 1e-3).floor() * LAYOUT_STEP).max(LAYOUT_STEP);
        let height = k * band_len + 2.0 * g;
        let side = dims.map(|d| [k * d[0] + 2.0 * g, k * d[1] + 2.0 * g]);
        let origins = if above {
            [[0.0, height + gap], [side[0][0] + gap, height + gap]]
        } else {
            [[width + gap, 0.0], [width + gap, side[0][1] + gap]]
        };
        let rect = [0, 1].map(|c| ChartRect {
            u0: origins[c][0],
            v0: origins[c][1],
            u1: origins[c][0] + side[c][0],
            v1: origins[c][1] + side[c][1],
        });
        // The pole sits where the box's corner puts it.
        let centre = [0, 1].map(|c| {
            let e = boxes[c].0;
            [
                rect[c].u0 + g - e[0] * k * cap_len[c],
                rect[c].v0 + g - e[2] * k * cap_len[c],
            ]
        });
        let length = k * total;
        let ghost_arc = g / length;
        let band_arc = [cut[0] - ghost_arc, cut[1] + ghost_arc];
        // The band's `u` lines over the rows its rectangle spans, from its widest ring.
        let band_u = if profile.turn.is_empty() {
            Vec::new()
        } else {
            let lo = arc.iter().rposition(|&a| a <= band_arc[0]).unwrap_or(0);
            let hi = arc
                .iter()
                .position(|&a| a >= band_arc[1])
                .unwrap_or(ARC_SAMPLES);
            let edge_girth = |i: usize| profile.girth[i - 1] + profile.girth[i.min(n - 1)];
            let reference = (c0.max(1)..=c1.min(n - 1))
                .max_by(|&a, &b| edge_girth(a).total_cmp(&edge_girth(b)).then(b.cmp(&a)))
                .unwrap_or(c0);
            band_lines(&profile.turn, [lo, hi], reference)
        };
        Some(Layout {
            body: ChartRect {
                u0: 0.0,
                v0: 0.0,
                u1: width,
                v1: height,
            },
            caps: Some(Caps {
                arc,
                length,
                cut,
                band_arc,
                sector,
                turn0: boxes.map(|b| b.1),
                centre,
                rect,
                ray,
                warp,
                band_u,
            }),
            slots: BRANCH_SLOTS,
            slot_rects: default_slot_rects(),
        })
    }

    /// This layout with room for `branches` spawned branches whose nominal branch shows
    /// `aspect` times as long as it is round (what shows of it out of its parent, along its
    /// length over its girth) and is `girth` times as thick around as the body: that many slots, at most [`BRANCH_SLOTS`] (more branches than
    /// slots share them, as they wrap in the default layout), all of one size. A species with
    /// no branches keeps the default slots (nothing of its items maps there; its ageing texture
    /// stays as it was, byte for byte).
    ///
    /// The slots lie where the atlas is free ([`Layout::free_rects`]: the strip above the body,
    /// and whatever the body's band and caps leave of the body area, such as the corner above a
    /// long body's caps or a round body's top), each as wide as makes the nominal branch's
    /// texels square at the slot's height (`aspect` times the width), and no wider than gives
    /// it the body's density (`girth` times the body rectangle's width, which is the body's
    /// reference girth: wider, `shape::caps::BRANCH_DENSITY_MAX` would stretch its texels
    /// around), the widest such slots that [`Layout::pack_slots`] fits `slots` of. They replace the strip's slots
    /// ([`Layout::strip_slots`]: an equal share of the strip up to [`LUMP_SLOT_PITCH`] for
    /// lumps, else the default quarter) only where they are at least [`SLOT_GAIN`] times as
    /// wide between their gutters as those, measured the same way.
    pub fn with_branches(mut self, branches: usize, aspect: f32, girth: f32) -> Layout {
        if branches == 0 {
            self.slots = BRANCH_SLOTS;
            self.slot_rects = std::array::from_fn(|i| slot_rect(i as u16, SLOT_PITCH));
            return self;
        }
        let n = branches.min(usize::from(BRANCH_SLOTS)) as u16;
        self.slots = n;
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        let strip = self.strip_slots(n, aspect <= LUMP_ASPECT);
        // The strip's slots' width at square texels for the nominal branch.
        let square = |r: &ChartRect| (r.u1 - r.u0).min((r.v1 - r.v0) / aspect);
        let strip_w = square(&strip[0]);
        let widest = if girth.is_finite() && girth > 0.0 {
            girth * (self.body.u1 - self.body.u0)
        } else {
            f32::INFINITY
        };
        self.slot_rects = match self.pack_slots(n, aspect, widest) {
            Some(rects) if square(&rects[0]) >= SLOT_GAIN * strip_w => rects,
            _ => strip,
        };
        self
    }

    /// The branch strip's slots: `slots` side by side in `[0, BRANCH_U_MAX] × [BRANCH_V_MIN, 1]`,
    /// an equal share of it up to [`LUMP_SLOT_PITCH`] each where the branches are all `lumps`,
    /// else the default quarter (unused entries: the default slots').
    pub fn strip_slots(&self, slots: u16, lumps: bool) -> [ChartRect; BRANCH_SLOTS as usize] {
        let pitch = if lumps {
            (BRANCH_U_MAX / f32::from(slots.max(1))).min(LUMP_SLOT_PITCH)
        } else {
            SLOT_PITCH
        };
        std::array::from_fn(|i| {
            if i < usize::from(slots) {
                slot_rect(i as u16, pitch)
            } else {
                slot_rect(i as u16, SLOT_PITCH)
            }
        })
    }

    /// The free rectangles of the atlas a slot's cell (the slot and [`SLOT_GUTTER`] round it)
    /// may lie in: inside `[0, 1]²`, clear of the body's charts (band and caps) and the part
    /// regions by [`BRANCH_V_MIN`] `-` [`BODY_V_MAX`] less the gutter (so a slot lies as far
    /// from them as the strip's do). Each is bounded by the atlas's edges and those of the
    /// charts (every rectangle whose sides lie on such edges and that no chart overlaps).
    pub fn free_rects(&self) -> Vec<ChartRect> {
        let pad = BRANCH_V_MIN - BODY_V_MAX - SLOT_GUTTER;
        let mut blocks = vec![self.body];
        if let Some(c) = &self.caps {
            blocks.extend(c.rect);
        }
        let parts = ChartRect {
            u0: part_rect(crate::PartKind::Stalk).u0,
            v0: BRANCH_V_MIN,
            u1: 1.0,
            v1: 1.0,
        };
        blocks.push(parts);
        let blocks: Vec<ChartRect> = blocks
            .iter()
            .filter(|b| b.u1 > b.u0 && b.v1 > b.v0)
            .map(|b| ChartRect {
                u0: b.u0 - pad,
                v0: b.v0 - pad,
                u1: b.u1 + pad,
                v1: b.v1 + pad,
            })
            .collect();
        let clamp = |x: f32| x.clamp(0.0, 1.0);
        let mut us0 = vec![0.0f32];
        let mut us1 = vec![1.0f32];
        let mut vs0 = vec![0.0f32];
        let mut vs1 = vec![1.0f32];
        for b in &blocks {
            us0.push(clamp(b.u1));
            us1.push(clamp(b.u0));
            vs0.push(clamp(b.v1));
            vs1.push(clamp(b.v0));
        }
        let overlaps = |a: &ChartRect, b: &ChartRect| {
            a.u0 < b.u1 - 1e-6 && b.u0 < a.u1 - 1e-6 && a.v0 < b.v1 - 1e-6 && b.v0 < a.v1 - 1e-6
        };
        let mut out: Vec<ChartRect> = Vec::new();
        for &u0 in &us0 {
            for &u1 in &us1 {
                for &v0 in &vs0 {
                    for &v1 in &vs1 {
                        let r = ChartRect { u0, v0, u1, v1 };
                        if u1 - u0 < 2.0 * SLOT_GUTTER
                            || v1 - v0 < 2.0 * SLOT_GUTTER
                            || blocks.iter().any(|b| overlaps(&r, b))
                            || out.contains(&r)
                        {
                            continue;
                        }
                        out.push(r);
                    }
                }
            }
        }
        // Only the maximal ones: a rectangle inside another adds no room.
        let inside = |a: &ChartRect, b: &ChartRect| {
            a != b && a.u0 >= b.u0 && a.u1 <= b.u1 && a.v0 >= b.v0 && a.v1 <= b.v1
        };
        let all = out.clone();
        out.retain(|r| !all.iter().any(|o| inside(r, o)));
        out
    }

    /// `slots` slots of one size in the atlas's free rectangles ([`Layout::free_rects`]), the
    /// widest (between their gutters) that fit, each as tall as its rectangle's share of rows
    /// and at most `1 / aspect` of that as wide (square texels for a nominal branch `aspect`
    /// times as long as round at the slot's full height) and `widest`. Every size a free rectangle cut into
    /// `r` rows and `c` columns gives (`r, c` up to `slots`) is tried, its width first snapped
    /// so that each slot's `u` edges lie [`SLOT_EDGE_INSET`] inside [`LAYOUT_STEP`] lines
    /// (texel-safe at power-of-two sizes from 128 to 4096: the ageing grid holds the texel at
    /// either side of the slot's `u` seam), so sizes are compared as laid; its slots are laid
    /// rectangle by rectangle (the one holding most first, ties the higher then the left),
    /// row by row from the rectangle's top-left (each left edge just past a line), each clear
    /// of those laid before. `None` where
    /// no size fits them all. Ties keep the taller slots.
    pub fn pack_slots(
        &self,
        slots: u16,
        aspect: f32,
        widest: f32,
    ) -> Option<[ChartRect; BRANCH_SLOTS as usize]> {
        let n = usize::from(slots.clamp(1, BRANCH_SLOTS));
        let free = self.free_rects();
        let g = SLOT_GUTTER;
        let mut best: Option<(f32, f32, Vec<ChartRect>)> = None;
        for f in &free {
            for rows in 1..=n {
                for cols in 1..=n {
                    let ch = (f.v1 - f.v0) / rows as f32;
                    let h = ch - 2.0 * g;
                    // Scored as laid: the width snapped to whole LAYOUT_STEPs (less the two
                    // insets) before it is compared, and each slot's left edge on a line.
                    let w = snap_slot_width(
                        ((f.u1 - f.u0) / cols as f32 - 2.0 * g)
                            .min(h / aspect)
                            .min(widest),
                    );
                    if w <= 0.0 || h <= 0.0 {
                        continue;
                    }
                    if best.as_ref().is_some_and(|b| (w, h) <= (b.0, b.1)) {
                        continue;
                    }
                    if let Some(cells) = place_cells(&free, n, w, ch) {
                        best = Some((w, h, cells));
                    }
                }
            }
        }
        let (_, _, cells) = best?;
        let mut out = self.strip_slots(slots, false);
        out[..cells.len()].copy_from_slice(&cells);
        Some(out)
    }

    /// The slot chart (`1..=slots`) of this layout that holds what the uv stage wrote into
    /// default slot chart `chart` (`1..=BRANCH_SLOTS`, [`chart_rect`]): default slot `d` goes to
    /// slot `d % slots`. Other ids are returned as they are.
    pub fn slot_from_default(&self, chart: u16) -> u16 {
        if (1..=BRANCH_SLOTS).contains(&chart) {
            (chart - 1) % self.slots.clamp(1, BRANCH_SLOTS) + 1
        } else {
            chart
        }
    }

    /// The rectangle of `chart` in this layout (see [`chart_rect`] for the ids; a cap id is its
    /// square here, or an empty square at the origin without caps). Branch slot `1 + i` is
    /// [`Layout::slot_rects`]`[i]` for `i < slots`, and an empty
    /// square at the origin for a slot the species does not have (`slots < i + 1 <=
    /// BRANCH_SLOTS`); ids past [`BRANCH_SLOTS`] wrap as in [`chart_rect`].
    pub fn chart_rect(&self, chart: u16) -> ChartRect {
        const EMPTY: ChartRect = ChartRect {
            u0: 0.0,
            v0: 0.0,
            u1: 0.0,
            v1: 0.0,
        };
        if chart == 0 {
            self.body
        } else if let Some(k) = CAP_CHARTS.iter().position(|&c| c == chart) {
            self.caps.as_ref().map_or(EMPTY, |c| c.rect[k])
        } else if chart == STALK_CHART || chart == CALYX_CHART {
            chart_rect(chart)
        } else {
            let slot = (chart - 1) % BRANCH_SLOTS;
            if slot < self.slots {
                self.slot_rects[usize::from(slot)]
            } else {
                EMPTY
            }
        }
    }

    /// The chart whose rectangle in this layout holds this atlas point, if any.
    pub fn chart_at(&self, uv: [f32; 2]) -> Option<u16> {
        let caps = if self.caps.is_some() {
            &CAP_CHARTS[..]
        } else {
            &[]
        };
        (0..=BRANCH_SLOTS)
            .chain(caps.iter().copied())
            .chain([STALK_CHART, CALYX_CHART])
            .find(|&c| self.chart_rect(c).contains(uv))
    }

    /// The atlas point of body point `(u, v)` (turn around, sweep `v` along) on `chart`.
    pub fn body_to_atlas(&self, chart: BodyChart, u: f32, v: f32) -> [f32; 2] {
        match (&self.caps, chart) {
            (None, _) => self.body.to_atlas(u, v),
            (Some(c), BodyChart::Band) => self.band_at_arc(u, c.arc_at(v)),
            (Some(c), BodyChart::Cap(k)) => c.cap_to_atlas(k, u, v),
        }
    }

    /// The band's atlas point at turn `u` and arc share `a` ([`Caps::arc`]'s unit; the band
    /// rectangle spans [`Caps::band_arc`] in `v`, linearly). Without caps, the body rectangle at
    /// local `(u, a)`.
    pub fn band_at_arc(&self, u: f32, a: f32) -> [f32; 2] {
        let Some(c) = &self.caps else {
            return self.body.to_atlas(u, a);
        };
        let l = (a - c.band_arc[0]) / (c.band_arc[1] - c.band_arc[0]);
        let w = if c.band_u.is_empty() {
            u.clamp(0.0, 1.0)
        } else {
            c.band_turn(u, c.v_at(a))
        };
        [
            self.body.u0 + (self.body.u1 - self.body.u0) * w,
            self.body.v0 + (self.body.v1 - self.body.v0) * l,
        ]
    }

    /// The body point `(u, v)` at atlas point `uv` of a body chart (`0` or a cap id), with
    /// whether the chart owns it (the mesh maps it there) rather than holding it as a ghost.
    /// `None` for other charts.
    pub fn atlas_to_body(&self, chart: u16, uv: [f32; 2]) -> Option<(f32, f32, bool)> {
        match &self.caps {
            None if chart == 0 => {
                let l = self.body.to_local(uv);
                Some((l[0].clamp(0.0, 1.0), l[1].clamp(0.0, 1.0), true))
            }
            None => None,
            Some(c) if chart == 0 => {
                let l = self.body.to_local(uv);
                let a = c.band_arc[0] + (c.band_arc[1] - c.band_arc[0]) * l[1];
                let owned = a >= c.cut[0] && a <= c.cut[1];
                let v = c.v_at(a);
                Some((c.sweep_turn(l[0], v), v, owned))
            }
            Some(c) => {
                let k = CAP_CHARTS.iter().position(|&id| id == chart)?;
                let (u, v) = c.cap_from_atlas(k, uv);
                let a = c.arc_at(v);
                let owned = c.in_sector(k, uv) && if k == 0 { a < c.cut[0] } else { a > c.cut[1] };
                Some((u, v, owned))
            }
        }
    }

    /// Moves UVs written in the default layout's body rectangle into this layout's (an affine map
    /// of the body chart; every other chart stays where it is). Only for capless layouts: a
    /// layout with caps cuts the mesh ([`crate::shape::caps::place_body_charts`]).
    pub fn place_body(&self, uvs: &mut [[f32; 2]]) {
        let from = Layout::default().body;
        if self.body == from {
            return;
        }
        for uv in uvs.iter_mut().filter(|uv| from.contains(**uv)) {
            let l = from.to_local(*uv);
            *uv = self.body.to_atlas(l[0], l[1]);
        }
    }
}

/// Chart rectangles of the default [`Layout`]: chart id 0 is the body; chart `1 + i` is branch
/// slot `i`. Ids past the last slot wrap, except [`STALK_CHART`] and [`CALYX_CHART`], the part
/// regions.
pub fn chart_rect(chart: u16) -> ChartRect {
    match chart {
        STALK_CHART => {
            return ChartRect {
                u0: 0.74,
                v0: BRANCH_V_MIN,
                u1: 0.86,
                v1: 1.0,
            };
        }
        CALYX_CHART => {
            return ChartRect {
                u0: 0.88,
                v0: BRANCH_V_MIN,
                u1: 1.0,
                v1: 1.0,
            };
        }
        _ => {}
    }
    if chart == 0 {
        return ChartRect {
            u0: 0.0,
            v0: 0.0,
            u1: 1.0,
            v1: BODY_V_MAX,
        };
    }
    slot_rect((chart - 1) % BRANCH_SLOTS, SLOT_PITCH)
}

/// The default layout's slot rectangles ([`chart_rect`]'s).
fn default_slot_rects() -> [ChartRect; BRANCH_SLOTS as usize] {
    std::array::from_fn(|i| slot_rect(i as u16, SLOT_PITCH))
}

/// How far inside a [`LAYOUT_STEP`] line a packed slot's `u` edges lie ([`Layout::pack_slots`]):
/// its left edge this far right of a line, its right edge this far left of one. At a texture
/// size `S` that is a power of two from 128 to 4096 (the default `Limits::max_texture_size`) a line is a texel edge, so the texel a UV on
/// the slot's `u` seam falls in (either side, turn 0 or 1) has its centre inside the slot: the
/// ageing grid, whose chart holds the columns whose centres lie in its rectangle
/// (`stages::ageing::grid`), holds that texel, and both sides of the seam read the slot's
/// paint. (At other sizes an edge can fall in a column whose centre lies in the gutter, as the
/// strip's slots can.)
pub const SLOT_EDGE_INSET: f32 = LAYOUT_STEP / 128.0;

/// The widest slot width up to `w` whose edges, the left one [`SLOT_EDGE_INSET`] past a
/// [`LAYOUT_STEP`] line, end [`SLOT_EDGE_INSET`] short of one (`w` itself where it is not
/// positive).
fn snap_slot_width(w: f32) -> f32 {
    let steps = ((w + 2.0 * SLOT_EDGE_INSET) / LAYOUT_STEP).floor();
    if w <= 0.0 || steps < 1.0 {
        return w.min(0.0);
    }
    steps * LAYOUT_STEP - 2.0 * SLOT_EDGE_INSET
}

/// The left edges of the slots `w` wide (their [`SLOT_GUTTER`] on each side) that one row of the
/// free rectangle `f` holds, laid from its left: each [`SLOT_EDGE_INSET`] past the first
/// [`LAYOUT_STEP`] line at or after the gutter past the one before.
fn row_slots(f: &ChartRect, w: f32) -> Vec<f32> {
    let g = SLOT_GUTTER;
    let mut out = Vec::new();
    let mut x = f.u0;
    loop {
        let u0 = ((x + g - SLOT_EDGE_INSET) / LAYOUT_STEP).ceil() * LAYOUT_STEP + SLOT_EDGE_INSET;
        if u0 + w + g > f.u1 + 1e-5 || out.len() >= usize::from(BRANCH_SLOTS) {
            return out;
        }
        out.push(u0);
        x = u0 + w + g;
    }
}

/// `n` slots `w` wide in cells `ch` tall (the slot and its [`SLOT_GUTTER`] round it) laid in the
/// free rectangles `free`: rectangle by rectangle (the one holding most first, ties the higher
/// then the left), row by row from its top-left ([`row_slots`]: each slot's left edge just past
/// a [`LAYOUT_STEP`] line), each cell clear of those laid before; `None` where fewer fit.
/// Returns the slots (the cells less their gutters).
fn place_cells(free: &[ChartRect], n: usize, w: f32, ch: f32) -> Option<Vec<ChartRect>> {
    let eps = 1e-5;
    let g = SLOT_GUTTER;
    let holds = |f: &ChartRect| {
        let r = ((f.v1 - f.v0 + eps) / ch).floor().max(0.0) as usize;
        row_slots(f, w).len() * r
    };
    let mut order: Vec<&ChartRect> = free.iter().filter(|f| holds(f) > 0).collect();
    order.sort_by(|a, b| {
        holds(b)
            .cmp(&holds(a))
            .then(b.v1.total_cmp(&a.v1))
            .then(a.u0.total_cmp(&b.u0))
    });
    let mut cells: Vec<ChartRect> = Vec::with_capacity(n);
    for f in order {
        let starts = row_slots(f, w);
        let rows = ((f.v1 - f.v0 + eps) / ch).floor() as usize;
        for r in 0..rows {
            for &u0 in &starts {
                if cells.len() == n {
                    return Some(cells);
                }
                let slot = ChartRect {
                    u0,
                    v0: f.v1 - (r + 1) as f32 * ch + g,
                    u1: u0 + w,
                    v1: f.v1 - r as f32 * ch - g,
                };
                let clear = cells.iter().all(|o| {
                    slot.u1 + 2.0 * g <= o.u0 + eps
                        || o.u1 + 2.0 * g <= slot.u0 + eps
                        || slot.v1 + 2.0 * g <= o.v0 + eps
                        || o.v1 + 2.0 * g <= slot.v0 + eps
                });
                if clear {
                    cells.push(slot);
                }
            }
        }
    }
    (cells.len() == n).then_some(cells)
}

/// Slot `slot` (0-based) of the branch strip cut into slots `w` wide.
fn slot_rect(slot: u16, w: f32) -> ChartRect {
    ChartRect {
        u0: f32::from(slot) * w + SLOT_GUTTER,
        v0: BRANCH_V_MIN,
        u1: f32::from(slot + 1) * w - SLOT_GUTTER,
        v1: 1.0,
    }
}

/// How much of a branch slot's height a spawned branch's sweep `v` takes, as a scale of the
/// slot's height per unit of `v` (the uv stage writes `v ∈ [0, 1]` over the whole height):
/// `stretch` is the branch's millimetres per atlas unit around over those along in its
/// species' slot ([`Layout::chart_rect`]) as the uv stage writes it, moved there from its
/// default slot (the area-weighted median), so the scale `1 / stretch` makes its median texel
/// as long as wide; at most `fits`, the scale at which what the branch shows still fills the
/// slot's height. A branch too long for that takes the whole height with texels longer along
/// it than around: the slot's width stays the branch's whole turn (the ageing grid wraps `u`
/// across it), which is why a tube's slot is no wider than makes its nominal branch square at
/// the slot's height ([`Layout::with_branches`]). The skin's branches (`shape::caps::place_body_charts`) and the
/// ageing metric's nominal branch ([`crate::shape::surface_metric`]) both take their slots so.
pub fn slot_scale(stretch: f64, fits: f64) -> f64 {
    (1.0 / stretch).min(fits)
}

/// The chart (0 body, 1.. branch slots, then [`STALK_CHART`], [`CALYX_CHART`]) whose rectangle
/// in the default [`Layout`] holds this atlas point, if any.
pub fn chart_at(uv: [f32; 2]) -> Option<u16> {
    (0..=BRANCH_SLOTS)
        .chain([STALK_CHART, CALYX_CHART])
        .find(|&c| chart_rect(c).contains(uv))
}

/// Physical size of each texel of a square atlas texture, for spreading at the same speed in
/// millimetres per day wherever the UVs are stretched.
///
/// Built from the species' base shape by `shape::surface_metric`; `uniform` for tests.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceMetric {
    /// Texture edge in texels.
    pub size: u32,
    /// The species' atlas layout the texels are measured in.
    pub layout: Layout,
    /// Millimetres covered by one texel step along `u` (around), per texel, row-major.
    pub mm_per_texel_u: Vec<f32>,
    /// Millimetres covered by one texel step along `v` (along the skeleton), per texel.
    pub mm_per_texel_v: Vec<f32>,
    /// Per texel, its place in mm on the body's surface of revolution (radius and meridian
    /// length from the root pole, as [`crate::ageing::grid::Grid::pos`] describes) where the
    /// layout has caps, so that the band and both caps agree along their cuts; `None`: the grid
    /// recovers positions from the texel sizes, chart by chart.
    pub body_positions: Option<Vec<[f32; 3]>>,
}

impl SurfaceMetric {
    /// The same texel size everywhere.
    pub fn uniform(size: u32, mm_u: f32, mm_v: f32) -> Self {
        let n = size as usize * size as usize;
        SurfaceMetric {
            size,
            layout: Layout::default(),
            mm_per_texel_u: vec![mm_u; n],
            mm_per_texel_v: vec![mm_v; n],
            body_positions: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Cap `k`'s point `p` lies at least [`GHOST`] inside its rectangle `r`.
    fn assert_ghost_inside(k: usize, p: [f32; 2], r: ChartRect) {
        assert!(
            p[0] - r.u0 >= GHOST - 1e-5
                && r.u1 - p[0] >= GHOST - 1e-5
                && p[1] - r.v0 >= GHOST - 1e-5
                && r.v1 - p[1] >= GHOST - 1e-5,
            "cap {k}: {p:?} in {r:?}"
        );
    }

    #[test]
    fn charts_do_not_overlap_and_round_trip() {
        let all: Vec<u16> = (0..=BRANCH_SLOTS)
            .chain([STALK_CHART, CALYX_CHART])
            .collect();
        for &a in &all {
            let ra = chart_rect(a);
            let c = ra.to_atlas(0.5, 0.5);
            assert_eq!(chart_at(c), Some(a));
            let l = ra.to_local(c);
            assert!((l[0] - 0.5).abs() < 1e-6 && (l[1] - 0.5).abs() < 1e-6);
            for &b in &all {
                if a != b {
                    let rb = chart_rect(b);
                    let overlap = ra.u0 < rb.u1 && rb.u0 < ra.u1 && ra.v0 < rb.v1 && rb.v0 < ra.v1;
                    assert!(!overlap, "charts {a} and {b} overlap");
                }
            }
        }
        assert_eq!(chart_rect(1), chart_rect(1 + BRANCH_SLOTS));
    }

    /// Every slot of `l`: one size, inside the atlas, clear of the body's charts and the parts
    /// by the strip's gap, disjoint from each other, found by `chart_at`.
    fn assert_slots_fit(l: &Layout) {
        let gap = BRANCH_V_MIN - BODY_V_MAX - 1e-5;
        let rects: Vec<ChartRect> = (1..=l.slots).map(|c| l.chart_rect(c)).collect();
        let mut blocks = vec![
            l.body,
            part_rect(crate::PartKind::Stalk),
            part_rect(crate::PartKind::Calyx),
        ];
        if let Some(c) = &l.caps {
            blocks.extend(c.rect);
        }
        let apart = |a: &ChartRect, b: &ChartRect, d: f32| {
            a.u1 + d <= b.u0 || b.u1 + d <= a.u0 || a.v1 + d <= b.v0 || b.v1 + d <= a.v0
        };
        for (k, r) in rects.iter().enumerate() {
            assert!(
                r.u0 >= 0.0 && r.u1 <= 1.0 && r.v0 >= 0.0 && r.v1 <= 1.0,
                "{r:?}"
            );
            assert!(r.u1 - r.u0 > 0.1, "{r:?}");
            assert!(
                ((r.u1 - r.u0) - (rects[0].u1 - rects[0].u0)).abs() < 1e-6
                    && ((r.v1 - r.v0) - (rects[0].v1 - rects[0].v0)).abs() < 1e-6,
                "{rects:?}"
            );
            for b in &blocks {
                assert!(apart(r, b, gap), "{r:?} against {b:?}");
            }
            for o in &rects[k + 1..] {
                assert!(apart(r, o, 2.0 * SLOT_GUTTER - 1e-5), "{r:?} {o:?}");
            }
            assert_eq!(l.chart_at(r.to_atlas(0.5, 0.5)), Some(k as u16 + 1));
        }
    }

    #[test]
    fn species_slots_share_the_strip_and_take_the_default_slots() {
        // (branches, aspect) -> (slots, width) in the default layout, whose body leaves no
        // room but the strip: lumps an equal share of it up to half, tubes the quarter.
        let lump = LUMP_ASPECT;
        let quarter = SLOT_PITCH - 2.0 * SLOT_GUTTER;
        for (branches, aspect, slots, width) in [
            (0usize, lump, 4u16, quarter),
            // One lump: as wide as square at the strip's height less its gap (0.38 by 0.19),
            // snapped to whole LAYOUT_STEPs less the insets (0.375), against LUMP_SLOT_PITCH's
            // 0.34 by 0.2.
            (1, lump, 1, snap_slot_width(0.38)),
            (2, lump, 2, 0.34),
            (3, lump, 3, 0.22),
            (12, lump, 4, quarter),
            (1, 2.0, 1, quarter),
            (12, 1.5, 4, quarter),
        ] {
            let l = Layout::default().with_branches(branches, aspect, f32::INFINITY);
            assert_eq!(l.slots, slots, "{branches} {aspect}");
            let r = l.chart_rect(1);
            assert!(
                (r.u1 - r.u0 - width).abs() < 1e-6,
                "{branches} {aspect}: {l:?}"
            );
            assert!(r.v0 == BRANCH_V_MIN && r.v1 >= 0.99, "{r:?}");
            assert_slots_fit(&l);
            // The slots the species does not have hold nothing.
            for c in l.slots + 1..=BRANCH_SLOTS {
                let r = l.chart_rect(c);
                assert!(r.u1 <= r.u0 && r.v1 <= r.v0, "{r:?}");
                assert_eq!(l.slot_from_default(c), (c - 1) % l.slots + 1);
            }
            for c in 1..=l.slots {
                assert_eq!(l.slot_from_default(c), c);
            }
            assert_eq!(l.slot_from_default(0), 0);
            assert_eq!(l.slot_from_default(STALK_CHART), STALK_CHART);
        }
        // The default layout's slots are the default ids' rectangles.
        let d = Layout::default();
        for c in 1..=BRANCH_SLOTS {
            assert_eq!(d.chart_rect(c), chart_rect(c));
        }
    }

    #[test]
    fn slots_take_the_room_a_body_leaves_when_it_is_wider() {
        // A long body (a narrow rectangle) leaves the body area's right side: a tube twice as
        // long as round takes it, square at half its height, wider than the strip's quarter by
        // more than SLOT_GAIN; a round body with caps leaves room above its caps, where two
        // lumps get wider slots than the strip's halves.
        let long = Layout::for_body(0.3, 1.0);
        assert!(long.body.u1 < 0.3, "{long:?}");
        let fuji = crate::presets::builtin("fuji").unwrap();
        let round = crate::shape::pipeline::atlas_layout(&fuji)
            .unwrap()
            .with_branches(0, 1.0, f32::INFINITY);
        for (l, n, aspect) in [(long, 1usize, 2.0f32), (round, 2, LUMP_ASPECT)] {
            let strip = l.strip_slots(n as u16, aspect <= LUMP_ASPECT);
            let w0 = (strip[0].u1 - strip[0].u0).min((strip[0].v1 - strip[0].v0) / aspect);
            let with = l.clone().with_branches(n, aspect, f32::INFINITY);
            assert_slots_fit(&with);
            let r = with.chart_rect(1);
            let w = (r.u1 - r.u0).min((r.v1 - r.v0) / aspect);
            assert!(
                w >= SLOT_GAIN * w0,
                "{w} against the strip's {w0}: {with:?}"
            );
            assert!((r.u1 - r.u0) <= (r.v1 - r.v0) / aspect + 1e-5, "{r:?}");
        }
    }

    #[test]
    fn body_rectangle_has_the_body_proportions_and_fits() {
        // A banana-like body (11 cm around, 22 cm along) stands tall and narrow, as wide as its
        // proportions say; a tomato-like one (28 cm around, 10 cm along) keeps the whole width.
        let tall = Layout::for_body(0.11, 0.22);
        assert_eq!(tall.body.v1, BODY_V_MAX);
        assert!((tall.body.u1 / tall.body.v1 - 0.5).abs() < 0.02, "{tall:?}");
        assert_eq!(Layout::for_body(0.28, 0.10), Layout::default());
        for l in [
            tall,
            Layout::for_body(1.0, 1e-6),
            Layout::for_body(1e-6, 1.0),
        ] {
            let b = l.body;
            assert!(
                b.u1 > 0.0 && b.u1 <= 1.0 && b.v1 > 0.0 && b.v1 <= BODY_V_MAX,
                "{l:?}"
            );
            assert_eq!((b.u1 * 128.0).fract(), 0.0);
            // The body never reaches the branch strip: the other charts stay disjoint from it.
            for c in 1..=BRANCH_SLOTS {
                assert!(chart_rect(c).v0 > b.v1);
            }
            assert_eq!(l.chart_at(l.body.to_atlas(0.5, 0.5)), Some(0));
        }
        assert_eq!(Layout::for_body(f32::NAN, 1.0), Layout::default());
        assert_eq!(Layout::for_body(0.0, 1.0), Layout::default());
    }

    #[test]
    fn placing_the_body_maps_its_corners_and_leaves_other_charts() {
        let l = Layout::for_body(0.11, 0.22);
        let branch = chart_rect(2).to_atlas(0.3, 0.6);
        let mut uvs = vec![[0.0, 0.0], [1.0, BODY_V_MAX], [0.5, 0.39], branch];
        l.place_body(&mut uvs);
        assert_eq!(uvs[0], [0.0, 0.0]);
        assert_eq!(uvs[1], [l.body.u1, l.body.v1]);
        assert!((uvs[2][0] - 0.5 * l.body.u1).abs() < 1e-6);
        assert!((uvs[2][1] - 0.5 * l.body.v1).abs() < 1e-6);
        assert_eq!(uvs[3], branch);
    }

    /// A sphere's profile (radius 40 mm): girth 2πR sin θ, meridian speed πR per unit `v`.
    fn sphere() -> BodyProfile {
        let n = 64;
        let r = 0.04f32;
        let th = |b: usize| std::f32::consts::PI * (b as f32 + 0.5) / n as f32;
        BodyProfile {
            girth: (0..n)
                .map(|b| std::f32::consts::TAU * r * libm::sinf(th(b)))
                .collect(),
            speed: vec![std::f32::consts::PI * r; n],
            rays: Vec::new(),
            turn: Vec::new(),
        }
    }

    #[test]
    fn a_sphere_gets_a_band_and_two_round_caps_that_fit() {
        let l = Layout::for_profile(&sphere()).expect("layout");
        let c = l.caps.as_ref().expect("caps");
        // Symmetric cuts between 25° and 70° from each pole; the caps are sectors short of a
        // turn (a sphere's girth 2πR sin θ falls behind the disc's 2πRθ), their inner rings,
        // longer than their meridians on such a sector, opened out by the warp.
        assert!((c.cut[0] - (1.0 - c.cut[1])).abs() < 0.02, "{c:?}");
        assert!(c.cut[0] > 0.14 && c.cut[0] < 0.39, "{c:?}");
        assert!(c.sector.iter().all(|&s| s > 0.7 && s <= 1.0), "{c:?}");
        for k in 0..2 {
            let w = &c.warp[k];
            assert!(w.windows(2).all(|p| p[1] > p[0]), "cap {k}: {w:?}");
            // The radius is the arc distance at and past the cut, larger inside it.
            let cut = if k == 0 { c.cut[0] } else { 1.0 - c.cut[1] };
            for r in [cut, cut + 0.1, 1.0] {
                assert!((c.warp_of(k, r) - r).abs() < 1e-5, "cap {k} at {r}");
            }
            for r in [0.02, 0.5 * cut] {
                let w = c.warp_of(k, r);
                assert!(w > r && w < cut, "cap {k} at {r}: {w}");
                assert!((c.unwarp(k, w) - r).abs() < 1e-5, "cap {k} at {r}");
            }
        }
        // One scale: the band's width over its owned height is its girth over its meridian.
        let owned_h = l.body.v1 - l.body.v0 - 2.0 * GHOST;
        let ratio = (l.body.u1 - l.body.u0) / owned_h;
        let want = 2.0 * std::f32::consts::PI * 0.04 * 0.95
            / (std::f32::consts::PI * 0.04 * (c.cut[1] - c.cut[0]));
        assert!((ratio / want - 1.0).abs() < 0.2, "{ratio} vs {want}");
        // Every chart inside the body area, none overlapping another or the branch strip.
        let rects = [l.body, c.rect[0], c.rect[1]];
        for (k, a) in rects.iter().enumerate() {
            assert!(
                a.u0 >= 0.0 && a.u1 <= 1.0 && a.v0 >= 0.0 && a.v1 <= BODY_V_MAX + 1e-6,
                "{a:?}"
            );
            for b in &rects[k + 1..] {
                assert!(
                    a.u1 <= b.u0 || b.u1 <= a.u0 || a.v1 <= b.v0 || b.v1 <= a.v0,
                    "{a:?} {b:?}"
                );
            }
        }
        assert_eq!(l.chart_at(c.centre[0]), Some(CAP_CHARTS[0]));
        assert_eq!(l.chart_at(c.centre[1]), Some(CAP_CHARTS[1]));
    }

    #[test]
    fn body_points_round_trip_through_every_chart() {
        let l = Layout::for_profile(&sphere()).expect("layout");
        let c = l.caps.as_ref().unwrap();
        for &(u, v) in &[
            (0.1f32, 0.05f32),
            (0.7, 0.2),
            (0.3, 0.5),
            (0.95, 0.8),
            (0.5, 0.97),
        ] {
            let a = c.arc_at(v);
            assert!((c.v_at(a) - v).abs() < 1e-4, "{v}");
            let chart = c.chart_of(a);
            let uv = l.body_to_atlas(chart, u, v);
            let id = match chart {
                BodyChart::Band => 0,
                BodyChart::Cap(k) => CAP_CHARTS[k],
            };
            assert_eq!(l.chart_at(uv), Some(id), "({u}, {v}) at {uv:?}");
            let (u2, v2, owned) = l.atlas_to_body(id, uv).unwrap();
            assert!(owned, "({u}, {v}) is owned by its chart");
            assert!(
                (u2 - u).abs() < 1e-3 && (v2 - v).abs() < 1e-3,
                "({u}, {v}) -> ({u2}, {v2})"
            );
        }
        // A cap's centre is its pole, whatever the turn.
        for u in [0.0, 0.4, 0.9] {
            assert_eq!(l.body_to_atlas(BodyChart::Cap(0), u, 0.0), c.centre[0]);
        }
    }

    #[test]
    fn a_ribbed_cap_takes_each_rays_own_arc_and_round_trips() {
        // Eight ribs: ray `j`'s meridian runs 20 % longer or shorter than the median's.
        let mut p = sphere();
        let rib = |j: usize| {
            1.0 + 0.2 * libm::cosf(8.0 * std::f32::consts::TAU * (j as f32 + 0.5) / RAYS as f32)
        };
        p.rays = (0..RAYS)
            .map(|j| p.speed.iter().map(|s| s * rib(j)).collect())
            .collect();
        let l = Layout::for_profile(&p).expect("layout");
        let c = l.caps.as_ref().expect("caps");
        let plain = Layout::for_profile(&sphere()).unwrap().caps.unwrap();
        assert_eq!(c.cut, plain.cut);
        // On a ray's centre the radius is that ray's arc: its rib's share of the median's.
        for j in [0usize, 2, 4] {
            let u = (j as f32 + 0.5) / RAYS as f32;
            let v = 0.1;
            let want = c.length * c.warp_of(0, rib(j) * c.arc_at(v));
            assert!((c.cap_radius(0, u, v) / want - 1.0).abs() < 1e-3, "ray {j}");
        }
        // Body points round-trip through both caps, also between ray centres, and each cap's
        // rectangle holds its cut on the longest ray with GHOST to spare.
        for &(u, v) in &[(0.01f32, 0.05f32), (0.33, 0.2), (0.7, 0.9), (0.999, 0.97)] {
            let k = if v < 0.5 { 0 } else { 1 };
            let uv = l.body_to_atlas(BodyChart::Cap(k), u, v);
            let (u2, v2, owned) = l.atlas_to_body(CAP_CHARTS[k], uv).unwrap();
            assert!(owned, "({u}, {v})");
            assert!(
                (u2 - u).abs() < 1e-3 && (v2 - v).abs() < 1e-3,
                "({u}, {v}) -> ({u2}, {v2})"
            );
        }
        for k in 0..2 {
            let r = c.rect[k];
            for i in 0..256 {
                let p = c.cap_to_atlas(k, i as f32 / 256.0, c.v_at(c.cut[k]));
                assert_ghost_inside(k, p, r);
            }
        }
        // A table of the wrong shape gives no caps.
        let mut bad = p.clone();
        bad.rays.pop();
        assert_eq!(Layout::for_profile(&bad), None);
    }

    #[test]
    fn the_band_u_lines_turn_with_the_slopes_keep_the_seam_and_round_trip() {
        // Slopes of eight ribs' flanks, growing away from the equator (as `s'` does).
        let mut p = sphere();
        p.turn = (0..=64)
            .map(|i| {
                (0..TURNS)
                    .map(|j| {
                        let u = j as f32 / TURNS as f32;
                        0.3 * (i as f32 - 32.0) / 32.0 * libm::sinf(8.0 * std::f32::consts::TAU * u)
                    })
                    .collect()
            })
            .collect();
        let l = Layout::for_profile(&p).expect("layout");
        let c = l.caps.as_ref().unwrap();
        let plain = Layout::for_profile(&sphere()).unwrap();
        assert_eq!(c.cut, plain.caps.as_ref().unwrap().cut);
        assert!(plain.caps.unwrap().band_u.is_empty());
        assert_eq!(c.band_u.len(), ARC_SAMPLES + 1);
        for row in &c.band_u {
            assert_eq!((row[0], row[TURNS]), (0.0, 1.0));
            assert!(row.windows(2).all(|w| w[1] > w[0]), "{row:?}");
        }
        // The seam stays on the band's edges; off the widest ring the lines have turned.
        let (lo, hi) = (c.v_at(c.cut[0]), c.v_at(c.cut[1]));
        let mut moved = 0.0f32;
        for v in [lo, 0.5 * (lo + hi), hi] {
            let a = c.arc_at(v);
            assert_eq!(l.band_at_arc(0.0, a)[0], l.body.u0);
            assert_eq!(l.band_at_arc(1.0, a)[0], l.body.u1);
            for k in 0..40 {
                let u = (k as f32 + 0.3) / 40.0;
                moved = moved.max((c.band_turn(u, v) - u).abs());
                let uv = l.body_to_atlas(BodyChart::Band, u, v);
                let (u2, v2, owned) = l.atlas_to_body(0, uv).unwrap();
                assert!(owned, "({u}, {v})");
                assert!(
                    (u2 - u).abs() < 1e-4 && (v2 - v).abs() < 1e-4,
                    "({u}, {v}) -> ({u2}, {v2})"
                );
                assert!((c.sweep_turn(c.band_turn(u, v), v) - u).abs() < 1e-5);
            }
        }
        assert!(moved > 1e-3, "{moved}");
        // A table of the wrong shape gives no caps.
        let mut bad = p.clone();
        bad.turn[3].pop();
        assert_eq!(Layout::for_profile(&bad), None);
    }

    #[test]
    fn both_caps_keep_the_band_winding() {
        // A small counter-clockwise (u, v) triangle stays counter-clockwise in every chart.
        let l = Layout::for_profile(&sphere()).expect("layout");
        for (chart, v) in [
            (BodyChart::Band, 0.5),
            (BodyChart::Cap(0), 0.1),
            (BodyChart::Cap(1), 0.9),
        ] {
            let p =
                [(0.3, v), (0.31, v), (0.3, v + 0.01)].map(|(u, v)| l.body_to_atlas(chart, u, v));
            let area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1])
                - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
            assert!(area > 0.0, "{chart:?}: {area}");
        }
    }

    /// A body whose root half is a hemisphere of radius 30 mm and whose tip is a cone of
    /// half-angle 10° on it (a carrot-like taper), 64 bins of equal meridian length.
    fn cone_tipped() -> (BodyProfile, f32) {
        let n = 64;
        let r = 0.03f32;
        let sin_a = libm::sinf(10f32.to_radians());
        let (dome, cone) = (0.5 * std::f32::consts::PI * r, r / sin_a);
        let total = dome + cone;
        let girth = (0..n)
            .map(|b| {
                let s = total * (b as f32 + 0.5) / n as f32;
                let g = if s < dome {
                    r * libm::sinf(s / r)
                } else {
                    (total - s) * sin_a
                };
                std::f32::consts::TAU * g
            })
            .collect();
        (
            BodyProfile {
                girth,
                speed: vec![total; n],
                rays: Vec::new(),
                turn: Vec::new(),
            },
            sin_a,
        )
    }

    #[test]
    fn a_conical_end_unrolls_to_a_sector_and_a_round_one_stays_a_disc() {
        let (profile, sin_a) = cone_tipped();
        let l = Layout::for_profile(&profile).expect("layout");
        let c = l.caps.as_ref().expect("caps");
        // The tip's cap is the cone unrolled: a sector of sin α turns; the dome's nearly a
        // disc.
        assert!((c.sector[1] / sin_a - 1.0).abs() < 0.05, "{c:?}");
        assert!(c.sector[0] > 0.75, "{c:?}");
        // Most of the cone lies in its cap, where an equidistant disc would stretch texels
        // 1 / sin α = 5.8 times around.
        assert!(c.cut[1] < 0.5, "{c:?}");
        // Body points of the sector round-trip; its winding is the band's; the wedge past it is
        // a ghost whose turn continues across the nearer edge.
        for &(u, v) in &[(0.02f32, 0.9f32), (0.5, 0.8), (0.97, 0.95)] {
            let a = c.arc_at(v);
            assert_eq!(c.chart_of(a), BodyChart::Cap(1));
            let uv = l.body_to_atlas(BodyChart::Cap(1), u, v);
            assert!(c.in_sector(1, uv));
            let (u2, v2, owned) = l.atlas_to_body(CAP_CHARTS[1], uv).unwrap();
            assert!(
                owned && (u2 - u).abs() < 1e-3 && (v2 - v).abs() < 1e-3,
                "{u2} {v2}"
            );
            let p = [(u, v), (u + 0.01, v), (u, v + 0.01)]
                .map(|(u, v)| l.body_to_atlas(BodyChart::Cap(1), u, v));
            let area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1])
                - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
            assert!(area > 0.0, "({u}, {v}): {area}");
        }
        let rho = c.length * (1.0 - c.arc_at(0.9));
        // `turn` counted from the sector's `u = 0` edge.
        let past = |turn: f32| {
            let (s, co) = libm::sincosf(std::f32::consts::TAU * (c.turn0[1] + turn));
            [c.centre[1][0] + rho * co, c.centre[1][1] + rho * s]
        };
        let sigma = c.sector[1];
        let (u_after, _, owned) = l.atlas_to_body(CAP_CHARTS[1], past(sigma + 0.01)).unwrap();
        assert!(!owned && (u_after - 0.01 / sigma).abs() < 1e-3, "{u_after}");
        let (u_before, _, owned) = l.atlas_to_body(CAP_CHARTS[1], past(0.99)).unwrap();
        assert!(
            !owned && (u_before - (1.0 - 0.01 / sigma)).abs() < 1e-3,
            "{u_before}"
        );
        // Across the seam: a sector point next to an edge and its copy in the wedge.
        let inner = l.body_to_atlas(BodyChart::Cap(1), 0.001, 0.9);
        let copy = c.across_seam(1, inner).expect("next to the seam");
        assert!(!c.in_sector(1, copy));
        let back = c
            .across_seam(1, copy)
            .expect("the copy is next to the seam");
        assert!((back[0] - inner[0]).abs() < 1e-5 && (back[1] - inner[1]).abs() < 1e-5);
        // Each cap's rectangle holds its sector with GHOST to spare (a box round the sector, not
        // the whole disc's square), and no chart overlaps another or leaves the body area.
        for k in 0..2 {
            let r = c.rect[k];
            for i in 0..=64 {
                for &a in &[c.cut[k], if k == 0 { 0.0 } else { 1.0 }] {
                    let p = c.cap_to_atlas(k, i as f32 / 64.0, c.v_at(a));
                    assert_ghost_inside(k, p, r);
                }
            }
        }
        let tip = c.rect[1];
        assert!(
            (tip.u1 - tip.u0).min(tip.v1 - tip.v0)
                < 0.8 * (2.0 * c.length * (1.0 - c.cut[1]) + 2.0 * GHOST),
            "{tip:?}"
        );
        let rects = [l.body, c.rect[0], c.rect[1]];
        for (k, a) in rects.iter().enumerate() {
            assert!(
                a.u0 >= 0.0 && a.u1 <= 1.0 + 1e-6 && a.v0 >= 0.0 && a.v1 <= BODY_V_MAX + 1e-6,
                "{a:?}"
            );
            for b in &rects[k + 1..] {
                assert!(
                    a.u1 <= b.u0 || b.u1 <= a.u0 || a.v1 <= b.v0 || b.v1 <= a.v0,
                    "{a:?} {b:?}"
                );
            }
        }
        // Far from the pole, halfway round, is far from the seam.
        assert_eq!(
            c.across_seam(1, l.body_to_atlas(BodyChart::Cap(1), 0.5, 0.55)),
            None
        );
    }

    #[test]
    fn bad_profiles_give_no_caps() {
        let good = sphere();
        let mut nan = good.clone();
        nan.girth[5] = f32::NAN;
        let mut short = good.clone();
        short.speed.pop();
        let zero = BodyProfile {
            girth: vec![0.0; 64],
            speed: vec![0.0; 64],
            rays: Vec::new(),
            turn: Vec::new(),
        };
        let tiny = BodyProfile {
            girth: vec![1.0; 2],
            speed: vec![1.0; 2],
            rays: Vec::new(),
            turn: Vec::new(),
        };
        for p in [nan, short, zero, tiny] {
            assert_eq!(Layout::for_profile(&p), None, "{p:?}");
        }
    }
}
