//! The bridge from the core library to the commands: variants from the shape pipeline, their
//! textures from the ageing manager (live) or bake, and glTF materials made from those textures.

use ripe::export::gltf::Material;
use ripe::export::png;
use ripe::{Mesh, Species, Variant};

use crate::Failure;

/// An item's textures at one time: RGBA8 albedo and 16-bit height, `size × size`.
pub struct Look {
    /// Texture edge in texels.
    pub size: u32,
    /// RGBA8 sRGB, row 0 at atlas `v = 0`.
    pub albedo: Vec<u8>,
    /// Height: 32768 undisplaced, `h` means `(h − 32768) / 32767 × height_scale_mm` mm outwards.
    pub height: Vec<u16>,
    /// Millimetres of displacement at height 65535.
    pub height_scale_mm: f32,
}

/// Generates `(seed, deformity)` variants on `threads` workers (byte-identical to one thread).
pub fn variants(
    species: &Species,
    items: &[(u64, f32)],
    threads: usize,
    progress: &(dyn Fn(usize, usize) -> bool + Sync),
) -> Result<Vec<Variant>, Failure> {
    Ok(ripe::generate_batch(species, items, threads, progress)?)
}

/// What every item of a species shares at one texture size (the texel grid on the base shape,
/// the base texture, the ramps): built once per species, then cheap per item.
pub struct Prep {
    prepared: std::sync::Arc<ripe::PreparedAgeing>,
    size: u32,
}

impl Prep {
    /// Prepares the ageing of `species` at `size` texels.
    pub fn new(species: &Species, size: u32) -> Result<Prep, Failure> {
        let metric = ripe::stages::shape::surface_metric(species, size)?;
        let prepared =
            ripe::PreparedAgeing::new(&species.ageing, &metric, &ripe::Limits::default())?;
        Ok(Prep { prepared, size })
    }

    /// The live ageing of item `seed`, whose LOD 0 mesh is `mesh`, at its start (its base
    /// albedo: [`Live::look`]): over the item's own base where a spawned branch joins its body
    /// ([`ripe::PreparedAgeing::item_base`]), the species' otherwise, with its spots on its own
    /// skin ([`ripe::PreparedAgeing::item_skin`]).
    pub fn start(&self, seed: u64, mesh: &Mesh) -> Result<Live, Failure> {
        let item = self.prepared.item_skin(mesh)?;
        let manager = ripe::AgeingManager::from_prepared_for_item(&self.prepared, seed, &item)?;
        Ok(Live {
            manager,
            size: self.size,
        })
    }

    /// The baked ageing of item `seed`, whose LOD 0 mesh is `mesh` (over its own base, as
    /// [`Prep::start`]).
    pub fn baked(&self, seed: u64, mesh: &Mesh) -> Result<Baked, Failure> {
        let item = self.prepared.item_skin(mesh)?;
        Ok(Baked {
            bake: ripe::Bake::from_prepared_for_item(&self.prepared, seed, &item)?,
            size: self.size,
        })
    }
}

/// A live ageing run (the manager stepping its p-systems), for day-by-day output.
pub struct Live {
    manager: ripe::AgeingManager,
    size: u32,
}

impl Live {
    /// Starts the ageing of `(species, seed)` at `size` texels.
    pub fn new(species: &Species, seed: u64, size: u32) -> Result<Live, Failure> {
        Ok(Live {
            manager: ripe::AgeingManager::new(species, seed, size)?,
            size,
        })
    }

    /// First day of the ageing.
    pub fn start_time(&self) -> f32 {
        self.manager.start_time()
    }

    /// Last day of the ageing.
    pub fn end_time(&self) -> f32 {
        self.manager.end_time()
    }

    /// The textures now.
    pub fn look(&self) -> Look {
        Look {
            size: self.size,
            albedo: self.manager.albedo().to_vec(),
            height: self.manager.height().to_vec(),
            height_scale_mm: self.manager.height_scale_mm(),
        }
    }

    /// The grade of `variant` (this run's item) where the run stands, under its species'
    /// standard, or `None` when no committed standard grades the species.
    pub fn grade(
        &self,
        species: &Species,
        variant: &Variant,
    ) -> Result<Option<(String, ripe::grading::Grade)>, Failure> {
        let Some(standard) = species_standard(species)? else {
            return Ok(None);
        };
        let g = ripe::grading::grade_now(species, variant, &self.manager, &standard)?;
        Ok(Some((standard.id, g)))
    }

    /// Moves to day `t` and returns the textures there.
    pub fn seek(&mut self, t: f32) -> Result<Look, Failure> {
        self.manager.seek(t)?;
        Ok(self.look())
    }
}

/// The ageing time range `(start, end)` in days of a species.
pub fn time_range(species: &Species, seed: u64) -> Result<(f32, f32), Failure> {
    let m = Live::new(species, seed, 16)?;
    Ok((m.start_time(), m.end_time()))
}

/// A baked ageing run: the textures at any time, as a pure function of the time.
pub struct Baked {
    bake: ripe::Bake,
    size: u32,
}

impl Baked {
    /// The grade of `variant` (this bake's item) at day `t` under its species' standard, or
    /// `None` when no committed standard grades the species.
    pub fn grade(
        &self,
        species: &Species,
        variant: &Variant,
        t: f32,
    ) -> Result<Option<(String, ripe::grading::Grade)>, Failure> {
        let Some(standard) = species_standard(species)? else {
            return Ok(None);
        };
        let mut g = ripe::grading::grade(species, variant, &self.bake, &standard, &[t])?;
        Ok(g.pop().map(|g| (standard.id, g)))
    }

    /// The textures at time `t` days.
    pub fn at(&self, t: f32) -> Result<Look, Failure> {
        let n = self.size as usize * self.size as usize;
        let mut albedo = vec![0u8; n * 4];
        let mut height = vec![0u16; n];
        self.bake.composite(t, &mut albedo, &mut height)?;
        Ok(Look {
            size: self.size,
            albedo,
            height,
            height_scale_mm: self.bake.height_scale_mm(),
        })
    }
}

/// The committed standard that grades `species`, or `None` when none does.
fn species_standard(species: &Species) -> Result<Option<ripe::grading::Standard>, Failure> {
    match ripe::grading::standard_for(species, None) {
        Ok(s) => Ok(Some(s)),
        Err(ripe::Error::Unknown { .. }) => Ok(None),
        Err(e) => Err(e.into()),
    }
}

/// Millimetres per texel of a `size` atlas on `mesh`: the square root of the skin's surface area
/// over the texels its UVs cover (the triangles' UV area), whatever the species' atlas layout.
pub fn mm_per_texel(mesh: &Mesh, size: u32) -> f32 {
    let (mut area, mut uv_area) = (0.0f64, 0.0f64);
    for t in mesh.indices[..mesh.skin_index_count()].chunks_exact(3) {
        let p: [[f64; 3]; 3] =
            std::array::from_fn(|k| mesh.positions[t[k] as usize].map(f64::from));
        let (e1, e2) = (
            [p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]],
            [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]],
        );
        let c = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        area += 0.5 * (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        let q: [[f64; 2]; 3] = std::array::from_fn(|k| mesh.uvs[t[k] as usize].map(f64::from));
        uv_area += 0.5
            * ((q[1][0] - q[0][0]) * (q[2][1] - q[0][1])
                - (q[2][0] - q[0][0]) * (q[1][1] - q[0][1]))
                .abs();
    }
    let texels = f64::from(size) * f64::from(size) * uv_area.max(1e-9);
    ((area * 1e6 / texels).sqrt() as f32).max(1e-3)
}

/// A glTF material over a look: the albedo (opaque) as the base colour texture, a normal map
/// from the height at its physical scale (`mm_per_texel` from [`mm_per_texel`]), and the
/// roughness the albedo's alpha carries as the `metallicRoughnessTexture` (factors 1 and 0:
/// the texture holds the species' gloss and what ageing did to it; no metal).
pub fn material(name: &str, look: &Look, mm_per_texel: f32) -> Result<Material, Failure> {
    let normal = png::normal_map_from_height(&look.height, look.size, relief(look, mm_per_texel))?;
    let mr = png::metallic_roughness_from_albedo(&look.albedo)?;
    Ok(Material {
        name: name.to_owned(),
        base_color_factor: [1.0; 4],
        base_color_png: Some(png::rgba8(
            look.size,
            look.size,
            &png::opaque_albedo(&look.albedo),
        )?),
        normal_png: Some(png::rgb8(look.size, look.size, &normal)?),
        metallic_roughness_png: Some(png::rgb8(look.size, look.size, &mr)?),
        metallic: 0.0,
        roughness: 1.0,
    })
}

/// Mean perceptual roughness of a look's texels (from the albedo's alpha), for OBJ's `Pr`.
pub fn mean_roughness(look: &Look) -> f32 {
    let n = (look.albedo.len() / 4).max(1);
    let sum: u64 = look
        .albedo
        .chunks_exact(4)
        .map(|p| u64::from(255 - p[3]))
        .sum();
    sum as f32 / n as f32 / 255.0
}

/// The height, in texels, that the full 16-bit range stands for.
pub fn relief(look: &Look, mm_per_texel: f32) -> f32 {
    2.0 * look.height_scale_mm / mm_per_texel
}
