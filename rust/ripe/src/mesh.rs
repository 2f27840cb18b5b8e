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
        let mut min = [f32::INFINITY; 3];
        let mut max = [f32::NEG_INFINITY; 3];
        for p in &self.positions {
            for k in 0..3 {
                min[k] = min[k].min(p[k]);
                max[k] = max[k].max(p[k]);
            }
        }
        if self.positions.is_empty() {
            min = [0.0; 3];
            max = [0.0; 3];
        }
        Aabb { min, max }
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
    /// extent (see `shape::deviation` for the exact definition).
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
