//! The output mesh of the shape pipeline, and a variant (one generated item with its LOD chain).
//!
//! Layout is glTF's: metres, +Y up, right-handed, counter-clockwise front faces, tangents with the
//! bitangent sign in `w`. UVs are in the canonical atlas space of [`crate::atlas`].

/// An axis-aligned bounding box in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// Smallest corner.
    pub min: [f32; 3],
    /// Largest corner.
    pub max: [f32; 3],
}

impl Aabb {
    /// The box around `positions` (all zero when there is none).
    pub fn of(positions: &[[f32; 3]]) -> Aabb {
        let mut min = [f32::INFINITY; 3];
        let mut max = [f32::NEG_INFINITY; 3];
        for p in positions {
            for k in 0..3 {
                min[k] = min[k].min(p[k]);
                max[k] = max[k].max(p[k]);
            }
        }
        if positions.is_empty() {
            min = [0.0; 3];
            max = [0.0; 3];
        }
        Aabb { min, max }
    }

    /// The box's extent along each axis.
    pub fn size(&self) -> [f32; 3] {
        [
            self.max[0] - self.min[0],
            self.max[1] - self.min[1],
            self.max[2] - self.min[2],
        ]
    }
}

/// A triangle mesh with per-vertex attributes, ready for a GPU.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    /// Vertex positions in metres.
    pub positions: Vec<[f32; 3]>,
    /// Unit vertex normals, pointing outwards.
    pub normals: Vec<[f32; 3]>,
    /// Unit tangents along +u with the bitangent sign in `w` (±1), as glTF specifies.
    pub tangents: Vec<[f32; 4]>,
    /// Texture coordinates in the canonical atlas, inside `[0, 1]`.
    pub uvs: Vec<[f32; 2]>,
    /// Triangle list, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
    /// The parts after the skin (stalks, sepals), each a closed surface of its own: the skin is
    /// `indices[..skin_index_count()]`, part `k` is `indices[first_index..first_index +
    /// index_count]`. Vertices of a part follow the skin's and are used by that part only.
    pub parts: Vec<PartRange>,
}

/// What kind of part an index range is, which also names its atlas region
/// ([`crate::stages::atlas::part_rect`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PartKind {
    /// A stalk-like tube (stalk, banana neck and blossom tip, carrot crown stub).
    Stalk,
    /// One sepal of a calyx.
    Calyx,
}

impl PartKind {
    /// The kind's name as exported (`"stalk"`, `"calyx"`).
    pub fn name(self) -> &'static str {
        match self {
            PartKind::Stalk => "stalk",
            PartKind::Calyx => "calyx",
        }
    }
}

/// A part's triangles within a [`Mesh`]'s index list.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PartRange {
    /// What it is.
    pub kind: PartKind,
    /// First index of the part in `indices` (a multiple of 3).
    pub first_index: u32,
    /// Number of indices (a multiple of 3).
    pub index_count: u32,
}

impl Mesh {
    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// The bounding box of the positions; a zero box at the origin for an empty mesh.
    pub fn bounds(&self) -> Aabb {
        Aabb::of(&self.positions)
    }

    /// Number of indices of the skin (the indices before the first part).
    pub fn skin_index_count(&self) -> usize {
        self.parts
            .first()
            .map_or(self.indices.len(), |p| p.first_index as usize)
    }

    /// A copy of the triangles `indices[first..first + count]` with only the vertices they use
    /// (in first-use order), for checking one part or the skin alone. Out-of-range bounds are
    /// clamped.
    pub fn sub_mesh(&self, first: usize, count: usize) -> Mesh {
        let end = (first + count).min(self.indices.len());
        let first = first.min(end);
        let range = &self.indices[first..end];
        let mut out = Mesh::default();
        let (Some(&lo), Some(&hi)) = (range.iter().min(), range.iter().max()) else {
            return out;
        };
        // A dense map over the range's vertex span (parts and the skin use contiguous blocks);
        // an index past the vertices gets a NaN vertex of its own, which a check reports.
        let valid_hi = hi.min((self.positions.len() as u32).saturating_sub(1));
        let mut map = vec![u32::MAX; valid_hi.saturating_sub(lo) as usize + 1];
        let mut stray;
        for &i in range {
            let slot = if i <= valid_hi && (i as usize) < self.positions.len() {
                &mut map[(i - lo) as usize]
            } else {
                stray = u32::MAX;
                &mut stray
            };
            if *slot == u32::MAX {
                *slot = out.positions.len() as u32;
                let v = i as usize;
                out.positions
                    .push(self.positions.get(v).copied().unwrap_or([f32::NAN; 3]));
                out.normals
                    .push(self.normals.get(v).copied().unwrap_or([0.0; 3]));
                out.tangents
                    .push(self.tangents.get(v).copied().unwrap_or([0.0; 4]));
                out.uvs.push(self.uvs.get(v).copied().unwrap_or([0.0; 2]));
            }
            out.indices.push(*slot);
        }
        out
    }

    /// Whether 16-bit indices can address every vertex.
    pub fn fits_u16(&self) -> bool {
        self.positions.len() <= usize::from(u16::MAX) + 1
    }
}

/// One generated item: the LOD chain of a (species, seed, deformity) and what defines it.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    /// Species id of the preset (`granny_smith`).
    pub species_id: String,
    /// Content hash of the preset ([`crate::Species::content_hash`]).
    pub preset_hash: String,
    /// The seed the variant was sampled with.
    pub seed: u64,
    /// The deformity in `[0, 1]` it was sampled with.
    pub deformity: f32,
    /// The LOD chain, one mesh per triangle target of the preset, LOD 0 (most detailed) first.
    pub lods: Vec<Mesh>,
    /// Shape deviation from the species' base shape: the area-weighted RMS surface distance
    /// between the variant's skin (growths included, parts excluded) and the base skin after
    /// factoring out uniform scale and aligning them rigidly, divided by the base's largest
    /// extent (see `shape::deviation` for the exact definition). NaN, with
    /// [`Variant::deviation_max`] and [`Variant::scale`], in a variant made without measuring
    /// (`stages::shape::pipeline::generate_unmeasured`).
    pub deviation: f32,
    /// The largest surface distance of the same alignment, divided by the base's largest extent.
    pub deviation_max: f32,
    /// The variant's linear size relative to the base shape (cube root of the volume ratio),
    /// the uniform scale that [`Variant::deviation`] leaves out.
    pub scale: f32,
    /// Number of skeleton nodes that were spawned at random (growths, forks).
    pub spawned_nodes: usize,
    /// The malformations the item has (kind, label, strength at its deformity), in pick order;
    /// empty at deformity 0.
    pub malformations: Vec<crate::stages::shape::malform::Applied>,
}
