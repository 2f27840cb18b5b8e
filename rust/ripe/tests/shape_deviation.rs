//! The surface deviation (`shape::deviation`) on constructed shapes: a sphere moved, turned and
//! scaled deviates by nothing and reports its scale; a round bump of known height and width
//! gives the expected maximum and RMS; bad surfaces are refused by name.

use glam::{Quat, Vec3};
use ripe::stages::shape::deviation::{Reference, closest_on_triangle, surface_deviation};

const R: f32 = 0.04;
const LAT: usize = 64;
const LON: usize = 128;

/// A latitude–longitude sphere of radius `radius(dir)` around the origin (outward-wound).
fn sphere(radius: impl Fn(Vec3) -> f32) -> (Vec<[f32; 3]>, Vec<u32>) {
    let mut p = vec![[0.0, R, 0.0]];
    p[0] = (Vec3::Y * radius(Vec3::Y)).to_array();
    for j in 1..LAT {
        let th = j as f32 * std::f32::consts::PI / LAT as f32;
        for i in 0..LON {
            let ph = i as f32 * std::f32::consts::TAU / LON as f32;
            let d = Vec3::new(
                libm::sinf(th) * libm::cosf(ph),
                libm::cosf(th),
                libm::sinf(th) * libm::sinf(ph),
            );
            p.push((d * radius(d)).to_array());
        }
    }
    p.push((-Vec3::Y * radius(-Vec3::Y)).to_array());
    let south = (p.len() - 1) as u32;
    let at = |j: usize, i: usize| (1 + (j - 1) * LON + i % LON) as u32;
    let mut t = Vec::new();
    for i in 0..LON {
        t.extend([0, at(1, i + 1), at(1, i)]);
        t.extend([at(LAT - 1, i), at(LAT - 1, i + 1), south]);
    }
    for j in 1..LAT - 1 {
        for i in 0..LON {
            t.extend([at(j, i), at(j, i + 1), at(j + 1, i)]);
            t.extend([at(j, i + 1), at(j + 1, i + 1), at(j + 1, i)]);
        }
    }
    (p, t)
}

/// Bump profile: `cos²(π α / 2w)` for the angle `α < w` from the bump's axis, else 0.
fn bump(axis: Vec3, w: f32) -> impl Fn(Vec3) -> f32 {
    move |d: Vec3| {
        let a = d.angle_between(axis);
        if a < w {
            {
                let c = libm::cosf(std::f32::consts::FRAC_PI_2 * a / w);
                c * c
            }
        } else {
            0.0
        }
    }
}

/// RMS of `h b(α)` over the sphere, both surfaces counted (the base has b = 0 distance to the
/// variant's surface where the bump is, to first order the same): the area integral of b² over
/// the sphere's area, by the midpoint rule in α.
fn expected_rms(h: f32, w: f32) -> f32 {
    let n = 10_000;
    let b = bump(Vec3::X, w);
    let mut num = 0.0f64;
    for k in 0..n {
        let a = (k as f64 + 0.5) / n as f64 * std::f64::consts::PI;
        let d = Vec3::new(libm::cos(a) as f32, libm::sin(a) as f32, 0.0);
        num += f64::from(b(d)) * f64::from(b(d)) * libm::sin(a) * (std::f64::consts::PI / n as f64);
    }
    // ∫ b² sin α dα / ∫ sin α dα, with ∫ sin α dα = 2.
    (f64::from(h) * (num / 2.0).sqrt()) as f32
}

#[test]
fn moved_turned_scaled_sphere_deviates_by_nothing() {
    let (p, t) = sphere(|_| R);
    let base = Reference::new(&p, &t).expect("reference");
    assert!((base.size() - 2.0 * R).abs() < 1e-4);
    let same = surface_deviation(&base, &p, &t).expect("same");
    assert!(same.rms < 1e-5 && same.max < 1e-5, "{same:?}");
    assert!((same.scale - 1.0).abs() < 1e-5, "{same:?}");

    let q = Quat::from_euler(glam::EulerRot::XYZ, 0.3, -0.2, 0.15);
    let moved: Vec<[f32; 3]> = p
        .iter()
        .map(|&x| (q * Vec3::from(x) * 1.3 + Vec3::new(0.05, -0.02, 0.01)).to_array())
        .collect();
    let m = surface_deviation(&base, &moved, &t).expect("moved");
    assert!((m.scale - 1.3).abs() < 1e-3, "{m:?}");
    assert!(m.rms < 2e-4 && m.max < 1e-3, "{m:?}");
}

#[test]
fn a_bump_of_known_height_and_width_gives_the_expected_figures() {
    let w = 0.5; // angular half-width in radians (about 20 mm of arc on a 40 mm radius)
    let mut last = (0.0, 0.0);
    for h in [0.002f32, 0.004, 0.008] {
        let b = bump(Vec3::X, w);
        let (p, t) = sphere(|d| R + h * b(d));
        let (bp, bt) = sphere(|_| R);
        let base = Reference::new(&bp, &bt).expect("reference");
        let dev = surface_deviation(&base, &p, &t).expect("bump");
        let max = h / (2.0 * R);
        let rms = expected_rms(h, w) / (2.0 * R);
        eprintln!(
            "h {h}: max {} (expected {max}), rms {} (expected {rms})",
            dev.max, dev.rms
        );
        assert!(
            (dev.max - max).abs() < 0.1 * max,
            "h {h}: max {} expected {max}",
            dev.max
        );
        assert!(
            (dev.rms - rms).abs() < 0.15 * rms,
            "h {h}: rms {} expected {rms}",
            dev.rms
        );
        assert!(dev.rms > last.0 && dev.max > last.1, "grows with the bump");
        last = (dev.rms, dev.max);
        // A bump is no size change: the scale stays within the bump's share of the volume.
        assert!((dev.scale - 1.0).abs() < 0.02, "{dev:?}");
    }
}

#[test]
fn closest_point_regions() {
    let (a, b, c) = (Vec3::ZERO, Vec3::X, Vec3::Y);
    let near = |p: Vec3, q: Vec3| closest_on_triangle(p, a, b, c).distance(q) < 1e-6;
    assert!(near(Vec3::new(0.2, 0.2, 1.0), Vec3::new(0.2, 0.2, 0.0)));
    assert!(near(Vec3::new(-1.0, -1.0, 0.0), a));
    assert!(near(Vec3::new(2.0, -0.1, 0.3), b));
    assert!(near(Vec3::new(0.5, -1.0, 0.0), Vec3::new(0.5, 0.0, 0.0)));
    assert!(near(Vec3::new(1.0, 1.0, 0.0), Vec3::new(0.5, 0.5, 0.0)));
}

#[test]
fn bad_surfaces_are_refused_by_name() {
    let (p, t) = sphere(|_| R);
    let e = Reference::new(&p, &[]).unwrap_err().to_string();
    assert!(e.contains("reference") && e.contains("indices"), "{e}");
    let e = Reference::new(&p, &[0, 1, 99_999]).unwrap_err().to_string();
    assert!(e.contains("past"), "{e}");
    let inside_out: Vec<u32> = t.chunks(3).flat_map(|c| [c[0], c[2], c[1]]).collect();
    let e = Reference::new(&p, &inside_out).unwrap_err().to_string();
    assert!(e.contains("volume"), "{e}");
    let base = Reference::new(&p, &t).expect("reference");
    let mut nan = p.clone();
    nan[3][1] = f32::NAN;
    let e = surface_deviation(&base, &nan, &t).unwrap_err().to_string();
    assert!(e.contains("item") && e.contains("non-finite"), "{e}");
}
