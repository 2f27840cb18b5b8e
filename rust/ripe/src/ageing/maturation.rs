//! # Maturation (paper §III-B step 5): colour and height over the age of a covered texel
//!
//! A p-system's maturation keys (age in days → RGBA, height) are sampled once into a table of
//! [`RAMP_LEN`] entries evenly spaced over `[0, duration]` (duration = the last key's age); a
//! texel of age `a` reads entry `round(a · (RAMP_LEN − 1) / duration)`, clamped to the last entry.
//! Live and baked composites read the same table, so they agree exactly; a shader reading the
//! exported RGBA8 table ([`Ramp::rgba8`]) with point sampling at the same index agrees within 8-bit
//! quantisation of the colour.

use super::spec::MaturationSpec;

/// Entries in every sampled maturation ramp.
pub const RAMP_LEN: usize = 256;

/// One p-system's maturation ramp, sampled.
#[derive(Debug, Clone, PartialEq)]
pub struct Ramp {
    /// Age in days at which the ramp reaches its last key (0: constant).
    pub duration_days: f32,
    /// RGBA8 colour and opacity per entry, for a shader (row of a small lookup texture).
    pub rgba8: Vec<[u8; 4]>,
    /// Height in mm per entry.
    pub height_mm: Vec<f32>,
    /// Perceptual roughness of a covered texel, or `None` where the p-system keeps the gloss.
    pub roughness: Option<f32>,
    /// The smoothness it stands for on the albedo alpha's 0–255 scale (unused when `None`).
    smoothness: f32,
    /// What a covered texel's `[r, g, b, smoothness]` blends towards per entry: colour 0–255,
    /// then the smoothness (0 where the p-system keeps the gloss, which [`Ramp::weights`] then
    /// leaves out). Fixed-size, so an index of type `u8` needs no bounds check.
    target: Box<[[f32; 4]; RAMP_LEN]>,
    /// Height in height-map units per entry.
    height: Box<[f32; RAMP_LEN]>,
    /// Opacity in [0, 1] per entry.
    opacity: Box<[f32; RAMP_LEN]>,
    /// Per channel of the target, the share of the opacity it blends with: 1 for the colour,
    /// 1 or 0 for the smoothness.
    weights: [f32; 4],
    /// Whether any entry has a non-zero opacity.
    visible: bool,
    /// `(RAMP_LEN − 1) / duration` (0 for a constant ramp).
    scale: f32,
}

impl Ramp {
    /// Samples `spec`; `height_units_per_mm` converts mm to height-map units.
    pub fn new(spec: &MaturationSpec, height_units_per_mm: f32) -> Ramp {
        let keys = &spec.keys;
        let duration = keys.last().map_or(0.0, |k| k.age_days);
        let smoothness = spec
            .roughness
            .map_or(0.0, |r| (1.0 - r.clamp(0.0, 1.0)) * 255.0);
        let mut target = Box::new([[0.0; 4]; RAMP_LEN]);
        let mut height = Box::new([0.0; RAMP_LEN]);
        let mut opacity = Box::new([0.0; RAMP_LEN]);
        let mut rgba8 = Vec::with_capacity(RAMP_LEN);
        let mut height_mm = Vec::with_capacity(RAMP_LEN);
        for i in 0..RAMP_LEN {
            let age = duration * i as f32 / (RAMP_LEN - 1) as f32;
            let (c, h) = eval_keys(spec, age);
            target[i] = [c[0] * 255.0, c[1] * 255.0, c[2] * 255.0, smoothness];
            height[i] = h * height_units_per_mm;
            opacity[i] = c[3];
            rgba8.push(c.map(|x| (x * 255.0 + 0.5) as u8));
            height_mm.push(h);
        }
        let visible = opacity.iter().any(|&o| o > 0.0);
        Ramp {
            duration_days: duration,
            rgba8,
            height_mm,
            roughness: spec.roughness,
            smoothness,
            target,
            height,
            opacity,
            weights: [
                1.0,
                1.0,
                1.0,
                if spec.roughness.is_some() { 1.0 } else { 0.0 },
            ],
            visible,
            scale: if duration > 0.0 {
                (RAMP_LEN - 1) as f32 / duration
            } else {
                0.0
            },
        }
    }

    /// The table entry index for a texel of age `age_days` (≥ 0).
    #[inline]
    pub fn index(&self, age_days: f32) -> usize {
        if self.scale > 0.0 {
            usize::from(self.entry(age_days))
        } else {
            RAMP_LEN - 1
        }
    }

    /// [`Ramp::index`] as a `u8` (every entry of a constant ramp is the same, so there the
    /// first serves): `age · scale + 0.5` truncated, which the cast's saturation clamps to the
    /// last entry ([`RAMP_LEN`] is 256).
    #[inline]
    fn entry(&self, age_days: f32) -> u8 {
        const _: () = assert!(RAMP_LEN == 256);
        (age_days * self.scale + 0.5) as u8
    }

    /// At an age: the `[r, g, b, smoothness]` target (colour 0–255, smoothness 0–255 or 0 where
    /// the p-system keeps the gloss), the height (height-map units) and the opacity (0–1).
    #[inline]
    pub fn sample(&self, age_days: f32) -> (&[f32; 4], f32, f32) {
        let k = usize::from(self.entry(age_days));
        (&self.target[k], self.height[k], self.opacity[k])
    }

    /// The share of the opacity each channel of [`Ramp::sample`]'s target blends with: 1 for
    /// the colour, 1 for the smoothness where the p-system sets a roughness, else 0 (a blend
    /// by 0 leaves the value as it was, exactly).
    #[inline]
    pub fn weights(&self) -> &[f32; 4] {
        &self.weights
    }

    /// The covered texels' smoothness on the 0–255 scale of the albedo's alpha, when the
    /// p-system changes the gloss.
    #[inline]
    pub fn smoothness(&self) -> Option<f32> {
        self.roughness.map(|_| self.smoothness)
    }

    /// Whether the p-system ever shows.
    pub fn visible(&self) -> bool {
        self.visible
    }
}

/// The ramp's colour and height at `age`, interpolated linearly between keys.
fn eval_keys(spec: &MaturationSpec, age: f32) -> ([f32; 4], f32) {
    let keys = &spec.keys;
    let Some(first) = keys.first() else {
        return ([0.0; 4], 0.0);
    };
    if age <= first.age_days {
        return (first.rgba, first.height_mm);
    }
    for w in keys.windows(2) {
        if age <= w[1].age_days {
            let span = w[1].age_days - w[0].age_days;
            let t = if span > 0.0 {
                (age - w[0].age_days) / span
            } else {
                1.0
            };
            let mut c = [0.0; 4];
            for (j, c) in c.iter_mut().enumerate() {
                *c = w[0].rgba[j] + (w[1].rgba[j] - w[0].rgba[j]) * t;
            }
            return (c, w[0].height_mm + (w[1].height_mm - w[0].height_mm) * t);
        }
    }
    let last = &keys[keys.len() - 1];
    (last.rgba, last.height_mm)
}

#[cfg(test)]
mod tests {
    use super::super::spec::MaturationKey;
    use super::*;

    #[test]
    fn ramp_follows_its_keys() {
        let spec = MaturationSpec {
            keys: vec![
                MaturationKey {
                    age_days: 0.0,
                    rgba: [1.0, 0.0, 0.0, 0.0],
                    height_mm: 0.0,
                },
                MaturationKey {
                    age_days: 2.0,
                    rgba: [0.0, 0.0, 1.0, 1.0],
                    height_mm: -1.0,
                },
            ],
            roughness: Some(0.8),
        };
        let r = Ramp::new(&spec, 100.0);
        assert_eq!(r.duration_days, 2.0);
        let sm = (1.0 - 0.8) * 255.0;
        assert_eq!(r.sample(0.0), (&[255.0, 0.0, 0.0, sm], 0.0, 0.0));
        let (_, mid_height, mid_opacity) = r.sample(1.0);
        assert!((mid_opacity - 0.5).abs() < 0.01 && (mid_height + 50.0).abs() < 1.0);
        assert_eq!(r.sample(9.0), (&[0.0, 0.0, 255.0, sm], -100.0, 1.0));
        assert_eq!(r.weights(), &[1.0; 4]);
        assert_eq!(
            (r.index(0.0), r.index(1.0), r.index(9.0)),
            (0, 128, RAMP_LEN - 1)
        );
        // A constant ramp: every entry alike, the index its last.
        let flat = Ramp::new(&MaturationSpec::default(), 1.0);
        assert_eq!(flat.index(3.0), RAMP_LEN - 1);
        assert!(flat.target.iter().all(|e| e == &flat.target[0]));
        assert_eq!(flat.weights(), &[1.0, 1.0, 1.0, 0.0]);
        assert_eq!(r.rgba8[RAMP_LEN - 1], [0, 0, 255, 255]);
        assert!(r.visible());
        assert!((r.smoothness().unwrap() - 51.0).abs() < 1e-3);
        assert_eq!(
            Ramp::new(&MaturationSpec::default(), 1.0).smoothness(),
            None
        );
        assert!(!Ramp::new(&MaturationSpec::default(), 1.0).visible());
    }
}
