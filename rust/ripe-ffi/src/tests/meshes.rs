use super::{last_error, preset_json};
use crate::mesh::*;
use crate::preset::*;
use crate::status::RipeStatus;

/// A small synthetic mesh with distinct values in every attribute.
fn synthetic(n: usize) -> ripe::Mesh {
    let f = |i: usize, k: usize| (i * 10 + k) as f32 + 0.5;
    ripe::Mesh {
        positions: (0..n).map(|i| [f(i, 0), f(i, 1), -f(i, 2)]).collect(),
        normals: (0..n).map(|i| [f(i, 3), f(i, 4), f(i, 5)]).collect(),
        tangents: (0..n).map(|i| [f(i, 6), f(i, 7), f(i, 8), -1.0]).collect(),
        uvs: (0..n).map(|i| [f(i, 9), 0.25]).collect(),
        indices: (0..n as u32).collect(),
        parts: Vec::new(),
    }
}

fn register(mesh: ripe::Mesh) -> RipeMesh {
    let info = RipeMeshInfo {
        seed: 7,
        deformity: 0.5,
        lod: 0,
        lod_count: 1,
        spawned_nodes: 2,
        deviation: 0.125,
    };
    RipeMesh {
        id: MESHES
            .insert(MeshEntry {
                mesh,
                info,
                deviation: Deviation::known(info.deviation),
                preset_hash: std::sync::Arc::from("synthetic"),
            })
            .expect("insert"),
    }
}

#[test]
fn attributes_copy_out_exactly() {
    let src = synthetic(6);
    let m = register(src.clone());
    let mut n = 0;
    let mut ni = 0;
    // SAFETY: every buffer below is live and sized as passed.
    unsafe {
        assert_eq!(ripe_mesh_vertex_count(m, &mut n), RipeStatus::Ok);
        assert_eq!(ripe_mesh_index_count(m, &mut ni), RipeStatus::Ok);
        assert_eq!((n, ni), (6, 6));
        let mut pos = vec![0f32; 3 * n];
        assert_eq!(
            ripe_mesh_copy_positions(m, pos.as_mut_ptr(), pos.len()),
            RipeStatus::Ok
        );
        assert_eq!(pos, src.positions.as_flattened());
        let mut nor = vec![0f32; 3 * n];
        assert_eq!(
            ripe_mesh_copy_normals(m, nor.as_mut_ptr(), nor.len()),
            RipeStatus::Ok
        );
        assert_eq!(nor, src.normals.as_flattened());
        let mut tan = vec![0f32; 4 * n];
        assert_eq!(
            ripe_mesh_copy_tangents(m, tan.as_mut_ptr(), tan.len()),
            RipeStatus::Ok
        );
        assert_eq!(tan, src.tangents.as_flattened());
        let mut uv = vec![0f32; 2 * n + 5];
        assert_eq!(
            ripe_mesh_copy_uvs(m, uv.as_mut_ptr(), uv.len()),
            RipeStatus::Ok
        );
        assert_eq!(&uv[..2 * n], src.uvs.as_flattened());
        assert!(
            uv[2 * n..].iter().all(|&x| x == 0.0),
            "nothing past the data"
        );
        let mut i16s = vec![0u16; ni];
        assert_eq!(
            ripe_mesh_copy_indices_u16(m, i16s.as_mut_ptr(), ni),
            RipeStatus::Ok
        );
        assert_eq!(i16s, [0, 1, 2, 3, 4, 5]);
        let mut i32s = vec![0u32; ni];
        assert_eq!(
            ripe_mesh_copy_indices_u32(m, i32s.as_mut_ptr(), ni),
            RipeStatus::Ok
        );
        assert_eq!(i32s, src.indices);
        let mut fits = 9;
        assert_eq!(ripe_mesh_fits_u16(m, &mut fits), RipeStatus::Ok);
        assert_eq!(fits, 1);
        let mut b = RipeAabb::default();
        assert_eq!(ripe_mesh_bounds(m, &mut b), RipeStatus::Ok);
        assert_eq!(b.min, src.bounds().min);
        assert_eq!(b.max, src.bounds().max);
        let mut d = 0.0;
        assert_eq!(ripe_mesh_deviation(m, &mut d), RipeStatus::Ok);
        assert_eq!(d, 0.125);
        let mut info = RipeMeshInfo::default();
        assert_eq!(ripe_mesh_info(m, &mut info), RipeStatus::Ok);
        assert_eq!((info.seed, info.spawned_nodes, info.lod_count), (7, 2, 1));
    }
    assert_eq!(ripe_mesh_free(m), RipeStatus::Ok);
}

#[test]
fn short_null_and_misaligned_buffers_write_nothing() {
    let m = register(synthetic(4));
    let mut buf = vec![7f32; 32];
    // SAFETY: every buffer below is live and at least as long as passed; the misaligned pointer
    // is never written through (the call rejects it).
    unsafe {
        assert_eq!(
            ripe_mesh_copy_positions(m, buf.as_mut_ptr(), 11),
            RipeStatus::BufferTooSmall
        );
        assert!(last_error().contains("12 are needed"), "{}", last_error());
        assert!(buf.iter().all(|&x| x == 7.0));
        assert_eq!(
            ripe_mesh_copy_tangents(m, std::ptr::null_mut(), 16),
            RipeStatus::NullPointer
        );
        let misaligned = buf.as_mut_ptr().cast::<u8>().add(1).cast::<f32>();
        assert_eq!(
            ripe_mesh_copy_normals(m, misaligned, 20),
            RipeStatus::InvalidArgument
        );
        assert!(last_error().contains("aligned"));
        assert!(buf.iter().all(|&x| x == 7.0));
        let mut idx = [9u16; 3];
        assert_eq!(
            ripe_mesh_copy_indices_u16(m, idx.as_mut_ptr(), 3),
            RipeStatus::BufferTooSmall
        );
        assert_eq!(idx, [9; 3]);
        assert_eq!(
            ripe_mesh_vertex_count(m, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_mesh_bounds(m, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
    }
    ripe_mesh_free(m);
}

#[test]
fn freed_stale_and_foreign_handles_are_invalid() {
    let m = register(synthetic(3));
    assert_eq!(ripe_mesh_free(m), RipeStatus::Ok);
    assert_eq!(ripe_mesh_free(m), RipeStatus::Ok);
    let mut n = 0;
    // SAFETY: `n` is writable.
    unsafe {
        assert_eq!(ripe_mesh_vertex_count(m, &mut n), RipeStatus::InvalidHandle);
        assert_eq!(
            ripe_mesh_vertex_count(RipeMesh { id: 0 }, &mut n),
            RipeStatus::InvalidHandle
        );
        let (st, p) = {
            let json = preset_json();
            let mut p = RipePreset::default();
            (
                ripe_preset_load_json(json.as_ptr().cast(), json.len(), &mut p),
                p,
            )
        };
        assert_eq!(st, RipeStatus::Ok);
        assert_eq!(
            ripe_mesh_vertex_count(RipeMesh { id: p.id }, &mut n),
            RipeStatus::InvalidHandle
        );
        assert_eq!(ripe_mesh_free(RipeMesh { id: p.id }), RipeStatus::Ok);
        let mut h = 0;
        assert_eq!(
            ripe_preset_content_hash(p, std::ptr::null_mut(), 0, &mut h),
            RipeStatus::Ok,
            "freeing a preset id as a mesh does nothing"
        );
        ripe_preset_free(p);
    }
    assert_eq!(n, 0);
}

#[test]
fn sixteen_bit_indices_refuse_big_meshes() {
    let n = 65_537;
    let m = register(synthetic(n));
    let mut idx = vec![1u16; n];
    let mut fits = 9;
    // SAFETY: buffers sized as passed.
    unsafe {
        assert_eq!(
            ripe_mesh_copy_indices_u16(m, idx.as_mut_ptr(), n),
            RipeStatus::IndexOverflow
        );
        assert!(idx.iter().all(|&i| i == 1));
        assert_eq!(ripe_mesh_fits_u16(m, &mut fits), RipeStatus::Ok);
    }
    assert_eq!(fits, 0);
    ripe_mesh_free(m);
}

#[test]
fn interleaved_layout_is_followed_byte_for_byte() {
    let src = synthetic(5);
    let m = register(src.clone());
    // Unity-like: position, normal, uv, then 4 bytes the caller keeps; tangents absent.
    let layout = RipeVertexLayout {
        stride: 36,
        position_offset: 0,
        normal_offset: 12,
        tangent_offset: -1,
        uv_offset: 24,
    };
    let mut buf = vec![0xAAu8; 36 * 5 + 3];
    // SAFETY: `buf` holds the length passed.
    let st = unsafe { ripe_mesh_copy_interleaved(m, &layout, buf.as_mut_ptr(), buf.len()) };
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    let float = |v: usize, off: usize| {
        let b = &buf[v * 36 + off..v * 36 + off + 4];
        f32::from_ne_bytes([b[0], b[1], b[2], b[3]])
    };
    for v in 0..5 {
        for k in 0..3 {
            assert_eq!(float(v, 4 * k), src.positions[v][k]);
            assert_eq!(float(v, 12 + 4 * k), src.normals[v][k]);
        }
        assert_eq!(float(v, 24), src.uvs[v][0]);
        assert_eq!(float(v, 28), src.uvs[v][1]);
        assert!(
            buf[v * 36 + 32..v * 36 + 36].iter().all(|&b| b == 0xAA),
            "gap untouched"
        );
    }
    assert!(buf[180..].iter().all(|&b| b == 0xAA));
    // A tangent-only stream at an odd offset (no alignment needed).
    let tangents = RipeVertexLayout {
        stride: 17,
        position_offset: -1,
        normal_offset: -1,
        tangent_offset: 1,
        uv_offset: -1,
    };
    let mut t = vec![0u8; 17 * 5];
    // SAFETY: as above.
    let st = unsafe { ripe_mesh_copy_interleaved(m, &tangents, t.as_mut_ptr(), t.len()) };
    assert_eq!(st, RipeStatus::Ok);
    let w = f32::from_ne_bytes([
        t[17 * 4 + 13],
        t[17 * 4 + 14],
        t[17 * 4 + 15],
        t[17 * 4 + 16],
    ]);
    assert_eq!(w, src.tangents[4][3]);
    ripe_mesh_free(m);
}

#[test]
fn bad_layouts_are_rejected_and_write_nothing() {
    let m = register(synthetic(2));
    let good = RipeVertexLayout {
        stride: 48,
        position_offset: 0,
        normal_offset: 12,
        tangent_offset: 24,
        uv_offset: 40,
    };
    let bad = [
        (RipeVertexLayout { stride: 0, ..good }, "stride"),
        (
            RipeVertexLayout {
                uv_offset: 41,
                ..good
            },
            "uv_offset",
        ),
        (
            RipeVertexLayout {
                normal_offset: 8,
                ..good
            },
            "overlaps",
        ),
        (
            RipeVertexLayout {
                tangent_offset: -2,
                ..good
            },
            "tangent_offset",
        ),
    ];
    let mut buf = vec![0x11u8; 200];
    for (layout, word) in bad {
        // SAFETY: `buf` holds the length passed.
        let st = unsafe { ripe_mesh_copy_interleaved(m, &layout, buf.as_mut_ptr(), buf.len()) };
        assert_eq!(st, RipeStatus::InvalidArgument, "{layout:?}");
        assert!(last_error().contains(word), "{}", last_error());
    }
    // SAFETY: as above; NULL layout is what is tested.
    unsafe {
        assert_eq!(
            ripe_mesh_copy_interleaved(m, &good, buf.as_mut_ptr(), 95),
            RipeStatus::BufferTooSmall
        );
        assert_eq!(
            ripe_mesh_copy_interleaved(m, std::ptr::null(), buf.as_mut_ptr(), 200),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_mesh_copy_interleaved(m, &good, buf.as_mut_ptr(), 96),
            RipeStatus::Ok
        );
    }
    assert!(buf[96..].iter().all(|&b| b == 0x11));
    ripe_mesh_free(m);
}

#[test]
fn generation_checks_its_floats_and_handles() {
    let json = preset_json();
    let mut p = RipePreset::default();
    let mut m = RipeMesh { id: 0xbad };
    // SAFETY: live inputs, writable outputs; NULL is what is tested.
    unsafe {
        assert_eq!(
            ripe_preset_load_json(json.as_ptr().cast(), json.len(), &mut p),
            RipeStatus::Ok
        );
        for d in [f32::NAN, f32::INFINITY, -0.01, 1.5] {
            assert_eq!(
                ripe_mesh_generate(p, 1, d, 0, &mut m),
                RipeStatus::InvalidArgument,
                "{d}"
            );
            assert!(last_error().contains("deformity"));
        }
        assert_eq!(
            ripe_mesh_generate(p, 1, 0.5, 0, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
        ripe_preset_free(p);
        assert_eq!(
            ripe_mesh_generate(p, 1, 0.5, 0, &mut m),
            RipeStatus::InvalidHandle
        );
    }
    assert_eq!(m.id, 0xbad);
}

#[test]
fn shelf_facts_equal_the_core_and_bad_input_is_refused() {
    let species = ripe::presets::builtin("banana").expect("built-in");
    let v = ripe::generate(&species, 2, 0.2).expect("generates");
    let m = register(v.lods[0].clone());
    let core = ripe::stages::shape::rest::shelf_facts(&v.lods[0]).unwrap();
    let mut f = RipeShelfFacts::default();
    // SAFETY: writable output.
    assert_eq!(
        unsafe { ripe_mesh_shelf_facts(m, &mut f) },
        RipeStatus::Ok,
        "{}",
        last_error()
    );
    assert_eq!(
        (f.rotation, f.rested_min, f.rested_max, f.volume_m3),
        (
            core.rotation,
            core.rested_min,
            core.rested_max,
            core.volume_m3
        )
    );
    assert_eq!(f.lying, 1, "a banana lies along the board: {f:?}");
    assert!(f.rested_max[0] - f.rested_min[0] > 2.0 * (f.rested_max[2] - f.rested_min[2]));
    let mut kept = RipeShelfFacts {
        volume_m3: -5.0,
        ..RipeShelfFacts::default()
    };
    // SAFETY: writable outputs, or NULL on purpose.
    unsafe {
        assert_eq!(
            ripe_mesh_shelf_facts(m, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
        assert!(last_error().contains("out_facts"), "{}", last_error());
        assert_eq!(
            ripe_mesh_shelf_facts(RipeMesh { id: 0 }, &mut kept),
            RipeStatus::InvalidHandle
        );
        let flat = register(synthetic(6));
        assert_eq!(ripe_mesh_shelf_facts(flat, &mut kept), RipeStatus::Geometry);
        ripe_mesh_free(flat);
    }
    assert_eq!(kept.volume_m3, -5.0, "nothing written on failure");
    ripe_mesh_free(m);
}

#[test]
fn rest_poses_equal_the_core_and_bad_input_is_refused() {
    let species = ripe::presets::builtin("banana").expect("built-in");
    let v = ripe::generate(&species, 2, 0.2).expect("generates");
    let m = register(v.lods[0].clone());
    for (mode, core) in [
        (
            RIPE_REST_PLACED,
            ripe::stages::shape::rest::rest_pose(&v.lods[0]).unwrap(),
        ),
        (
            RIPE_REST_DROPPED,
            ripe::stages::shape::rest::lowest_rest_pose(&v.lods[0]).unwrap(),
        ),
    ] {
        let mut pose = RipeRestPose::default();
        // SAFETY: writable output.
        assert_eq!(
            unsafe { ripe_mesh_rest_pose(m, mode, &mut pose) },
            RipeStatus::Ok,
            "{}",
            last_error()
        );
        assert_eq!(
            (pose.rotation, pose.down, pose.centroid),
            (core.rotation, core.down, core.centroid)
        );
        assert_eq!(pose.com_height_m, core.com_height_m);
        assert!(
            pose.down[1].abs() < 0.3,
            "a banana lies on its side: {pose:?}"
        );
    }
    let mut pose = RipeRestPose {
        com_height_m: -5.0,
        ..RipeRestPose::default()
    };
    // SAFETY: writable outputs, or NULL on purpose.
    unsafe {
        assert_eq!(
            ripe_mesh_rest_pose(m, 2, &mut pose),
            RipeStatus::InvalidArgument
        );
        assert!(last_error().contains("mode"), "{}", last_error());
        assert_eq!(
            ripe_mesh_rest_pose(m, RIPE_REST_PLACED, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_mesh_rest_pose(RipeMesh { id: 0 }, 0, &mut pose),
            RipeStatus::InvalidHandle
        );
        // An open strip encloses nothing.
        let flat = register(synthetic(6));
        assert_eq!(
            ripe_mesh_rest_pose(flat, 0, &mut pose),
            RipeStatus::Geometry
        );
        assert!(last_error().contains("rest pose"), "{}", last_error());
        ripe_mesh_free(flat);
    }
    assert_eq!(pose.com_height_m, -5.0, "nothing written on failure");
    ripe_mesh_free(m);
}
