//! glTF 2.0 binary writer (Khronos glTF 2.0 specification, §3 concepts and §4.4 GLB container).
//!
//! One scene, one node per item, each node with a mesh of one triangle primitive and a
//! metallic-roughness material whose textures are PNG images embedded in the binary chunk.
//!
//! Layout rules the Khronos validator checks, and how they are met here:
//! * every bufferView starts on a 4-byte boundary and holds one attribute, tightly packed
//!   (no `byteStride`), with `target` set for vertex and index data and absent for images;
//! * every accessor carries `min`/`max`, computed from the exact `f32` values written and
//!   printed as the `f64` of that `f32`, so they compare equal after parsing;
//! * normals are unit length and tangents have a unit `xyz` and `w = ±1` (renormalised here;
//!   a zero or non-finite vector is an error, not a silent fix);
//! * indices are `u16` when every vertex fits, else `u32`; every index is checked in range;
//! * the JSON chunk is padded with spaces and the BIN chunk with zeros to 4 bytes.
//!
//! Units and axes are glTF's and the core's: metres, +Y up, right-handed, counter-clockwise
//! front faces. Texture row 0 is `v = 0`, so no UV flip.

use serde_json::{Map, Value, json};

use crate::{Error, Mesh, Result};

const GLB_MAGIC: u32 = 0x4654_6C67;
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
const FLOAT: u32 = 5126;
const UNSIGNED_SHORT: u32 = 5123;
const UNSIGNED_INT: u32 = 5125;

/// A metallic-roughness material (glTF §3.9.2).
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Material name.
    pub name: String,
    /// Linear RGBA multiplier of the base colour (`[1, 1, 1, 1]` with a texture).
    pub base_color_factor: [f32; 4],
    /// PNG bytes of the base colour (albedo) texture, sRGB, or `None` for a plain colour.
    pub base_color_png: Option<Vec<u8>>,
    /// PNG bytes of a tangent-space normal map ([`super::png::normal_map_from_height`]), or `None`.
    pub normal_png: Option<Vec<u8>>,
    /// PNG bytes of the `metallicRoughnessTexture` (roughness in G, metalness in B;
    /// [`super::png::metallic_roughness_from_albedo`]), multiplied by the factors below, or `None`.
    pub metallic_roughness_png: Option<Vec<u8>>,
    /// Metalness in `[0, 1]` (produce: 0).
    pub metallic: f32,
    /// Perceptual roughness in `[0, 1]` (the factor over the texture's green when there is one).
    pub roughness: f32,
}

impl Material {
    /// A plain, untextured dielectric of the given linear colour and roughness.
    pub fn plain(name: impl Into<String>, rgba: [f32; 4], roughness: f32) -> Self {
        Material {
            name: name.into(),
            base_color_factor: rgba,
            base_color_png: None,
            normal_png: None,
            metallic_roughness_png: None,
            metallic: 0.0,
            roughness,
        }
    }
}

/// One item of the scene: a node carrying a mesh with one material.
#[derive(Debug, Clone)]
pub struct Node<'a> {
    /// Node name (shown by viewers and used as the label by `ripe render`).
    pub name: String,
    /// The mesh; nodes that pass the same `&Mesh` with the same material share one glTF mesh.
    pub mesh: &'a Mesh,
    /// Index into [`Scene::materials`].
    pub material: usize,
    /// Translation in metres.
    pub translation: [f32; 3],
    /// Rotation as a unit quaternion `[x, y, z, w]`.
    pub rotation: [f32; 4],
    /// Application data stored in the node's `extras` (seed, deformity...), or `None`.
    pub extras: Option<Value>,
}

/// A scene to write: nodes in order, and the materials they refer to.
#[derive(Debug, Clone, Default)]
pub struct Scene<'a> {
    /// Scene name.
    pub name: String,
    /// The nodes, all roots of the scene, in this order.
    pub nodes: Vec<Node<'a>>,
    /// The materials.
    pub materials: Vec<Material>,
    /// Application data stored in the scene's `extras`, or `None`.
    pub extras: Option<Value>,
}

/// Collects bufferViews in the binary chunk, each 4-byte aligned.
#[derive(Default)]
struct Bin {
    bytes: Vec<u8>,
    views: Vec<Value>,
}

impl Bin {
    fn push(&mut self, data: &[u8], target: Option<u32>) -> usize {
        while self.bytes.len() % 4 != 0 {
            self.bytes.push(0);
        }
        let mut view = Map::new();
        view.insert("buffer".into(), json!(0));
        view.insert("byteOffset".into(), json!(self.bytes.len()));
        view.insert("byteLength".into(), json!(data.len()));
        if let Some(t) = target {
            view.insert("target".into(), json!(t));
        }
        self.bytes.extend_from_slice(data);
        self.views.push(Value::Object(view));
        self.views.len() - 1
    }
}

/// The parts of a mesh as the mesh's `extras`: `{"ripe_skin_index_count": n, "ripe_parts":
/// [{"kind": "stalk", "first_index": i, "index_count": c}, …]}`, index ranges into the one
/// primitive's indices. The item stays one primitive with one material (one draw call); an
/// importer that wants a part on its own cuts its range out. `None` for a skin alone.
fn parts_extras(mesh: &Mesh) -> Option<Value> {
    if mesh.parts.is_empty() {
        return None;
    }
    let parts: Vec<Value> = mesh
        .parts
        .iter()
        .map(|p| {
            json!({
                "kind": p.kind.name(),
                "first_index": p.first_index,
                "index_count": p.index_count,
            })
        })
        .collect();
    Some(json!({
        "ripe_skin_index_count": mesh.skin_index_count(),
        "ripe_parts": parts,
    }))
}

fn f32_json(x: f32) -> Value {
    json!(f64::from(x))
}

/// A float accessor over `N`-component vectors with exact min/max.
fn float_accessor<const N: usize>(
    bin: &mut Bin,
    accessors: &mut Vec<Value>,
    data: &[[f32; N]],
    kind: &str,
) -> usize {
    let mut min = [f32::INFINITY; N];
    let mut max = [f32::NEG_INFINITY; N];
    let mut bytes = Vec::with_capacity(data.len() * N * 4);
    for v in data {
        for k in 0..N {
            min[k] = min[k].min(v[k]);
            max[k] = max[k].max(v[k]);
            bytes.extend_from_slice(&v[k].to_le_bytes());
        }
    }
    let view = bin.push(&bytes, Some(ARRAY_BUFFER));
    accessors.push(json!({
        "bufferView": view,
        "componentType": FLOAT,
        "count": data.len(),
        "type": kind,
        "min": min.iter().map(|&x| f32_json(x)).collect::<Vec<_>>(),
        "max": max.iter().map(|&x| f32_json(x)).collect::<Vec<_>>(),
    }));
    accessors.len() - 1
}

fn all_finite(what: &str, node: &str, values: impl Iterator<Item = f32>) -> Result<()> {
    for (i, x) in values.enumerate() {
        if !x.is_finite() {
            return Err(Error::Geometry(format!(
                "glTF export of `{node}`: {what} component {i} is not finite ({x})"
            )));
        }
    }
    Ok(())
}

fn unit3(v: [f32; 3]) -> Option<[f32; 3]> {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    (l.is_finite() && l > 1e-12).then(|| [v[0] / l, v[1] / l, v[2] / l])
}

/// Checks a mesh and returns its normals and tangents in the form glTF requires.
#[allow(clippy::type_complexity)]
fn checked_attributes(mesh: &Mesh, node: &str) -> Result<(Vec<[f32; 3]>, Vec<[f32; 4]>)> {
    let n = mesh.positions.len();
    let geo = |m: String| Error::Geometry(format!("glTF export of `{node}`: {m}"));
    if n == 0 || mesh.indices.is_empty() {
        return Err(geo("the mesh is empty".into()));
    }
    if mesh.indices.len() % 3 != 0 {
        return Err(geo(format!(
            "{} indices is not a whole number of triangles",
            mesh.indices.len()
        )));
    }
    for (name, len) in [
        ("normals", mesh.normals.len()),
        ("tangents", mesh.tangents.len()),
        ("uvs", mesh.uvs.len()),
    ] {
        if len != 0 && len != n {
            return Err(geo(format!("{len} {name} for {n} positions")));
        }
    }
    if let Some(&bad) = mesh.indices.iter().find(|&&i| i as usize >= n) {
        return Err(geo(format!("index {bad} is out of range for {n} vertices")));
    }
    all_finite("position", node, mesh.positions.iter().flatten().copied())?;
    all_finite("uv", node, mesh.uvs.iter().flatten().copied())?;
    let mut normals = Vec::with_capacity(mesh.normals.len());
    for (i, &v) in mesh.normals.iter().enumerate() {
        normals.push(unit3(v).ok_or_else(|| geo(format!("normal {i} is zero or not finite")))?);
    }
    let mut tangents = Vec::with_capacity(mesh.tangents.len());
    for (i, t) in mesh.tangents.iter().enumerate() {
        let u = unit3([t[0], t[1], t[2]])
            .ok_or_else(|| geo(format!("tangent {i} is zero or not finite")))?;
        if !t[3].is_finite() {
            return Err(geo(format!("tangent {i} has a non-finite w")));
        }
        tangents.push([u[0], u[1], u[2], if t[3] < 0.0 { -1.0 } else { 1.0 }]);
    }
    Ok((normals, tangents))
}

fn index_accessor(bin: &mut Bin, accessors: &mut Vec<Value>, mesh: &Mesh) -> usize {
    let min = mesh.indices.iter().copied().min().unwrap_or(0);
    let max = mesh.indices.iter().copied().max().unwrap_or(0);
    let (bytes, component): (Vec<u8>, u32) = if mesh.fits_u16() {
        let b = mesh
            .indices
            .iter()
            .flat_map(|&i| (i as u16).to_le_bytes())
            .collect();
        (b, UNSIGNED_SHORT)
    } else {
        (
            mesh.indices.iter().flat_map(|&i| i.to_le_bytes()).collect(),
            UNSIGNED_INT,
        )
    };
    let view = bin.push(&bytes, Some(ELEMENT_ARRAY_BUFFER));
    accessors.push(json!({
        "bufferView": view,
        "componentType": component,
        "count": mesh.indices.len(),
        "type": "SCALAR",
        "min": [min],
        "max": [max],
    }));
    accessors.len() - 1
}

/// Adds (or finds, when the bytes repeat) an embedded PNG image and a texture over it.
fn texture(bin: &mut Bin, images: &mut Vec<(Vec<u8>, Value)>, png: &[u8]) -> usize {
    if let Some(i) = images.iter().position(|(b, _)| b == png) {
        return i;
    }
    let view = bin.push(png, None);
    images.push((
        png.to_vec(),
        json!({ "bufferView": view, "mimeType": "image/png" }),
    ));
    images.len() - 1
}

fn check_unit_range(what: &str, name: &str, x: f32) -> Result<()> {
    if (0.0..=1.0).contains(&x) {
        Ok(())
    } else {
        Err(Error::argument(
            "material",
            format!("`{name}`: {what} must be in [0, 1] (got {x})"),
        ))
    }
}

/// Writes the scene as a glTF 2.0 binary (`.glb`) and returns its bytes.
///
/// Fails with [`Error::Geometry`] for an empty mesh, mismatched attribute counts, indices out of
/// range, non-finite values or zero normals/tangents; with [`Error::Argument`] for a material
/// index out of range or factors outside `[0, 1]`; with [`Error::Limit`] past 4 GiB.
pub fn to_glb(scene: &Scene) -> Result<Vec<u8>> {
    let mut bin = Bin::default();
    let mut accessors = Vec::new();
    let mut images: Vec<(Vec<u8>, Value)> = Vec::new();

    // Materials and their textures (images deduplicated by content).
    let mut materials = Vec::with_capacity(scene.materials.len());
    for m in &scene.materials {
        for (what, x) in [("metallic", m.metallic), ("roughness", m.roughness)] {
            check_unit_range(what, &m.name, x)?;
        }
        for &c in &m.base_color_factor {
            check_unit_range("base_color_factor", &m.name, c)?;
        }
        let mut pbr = Map::new();
        pbr.insert(
            "baseColorFactor".into(),
            Value::Array(m.base_color_factor.iter().map(|&x| f32_json(x)).collect()),
        );
        pbr.insert("metallicFactor".into(), f32_json(m.metallic));
        pbr.insert("roughnessFactor".into(), f32_json(m.roughness));
        if let Some(png) = &m.base_color_png {
            pbr.insert(
                "baseColorTexture".into(),
                json!({ "index": texture(&mut bin, &mut images, png) }),
            );
        }
        if let Some(png) = &m.metallic_roughness_png {
            pbr.insert(
                "metallicRoughnessTexture".into(),
                json!({ "index": texture(&mut bin, &mut images, png) }),
            );
        }
        let mut mat = Map::new();
        mat.insert("name".into(), json!(m.name));
        mat.insert("pbrMetallicRoughness".into(), Value::Object(pbr));
        if let Some(png) = &m.normal_png {
            mat.insert(
                "normalTexture".into(),
                json!({ "index": texture(&mut bin, &mut images, png) }),
            );
        }
        materials.push(Value::Object(mat));
    }

    // Meshes (shared when a node repeats a mesh and material) and nodes.
    let mut meshes: Vec<Value> = Vec::new();
    let mut mesh_keys: Vec<(*const Mesh, usize)> = Vec::new();
    let mut nodes = Vec::with_capacity(scene.nodes.len());
    for node in &scene.nodes {
        if node.material >= scene.materials.len() {
            return Err(Error::argument(
                "node.material",
                format!(
                    "`{}` refers to material {} of {}",
                    node.name,
                    node.material,
                    scene.materials.len()
                ),
            ));
        }
        all_finite("translation", &node.name, node.translation.iter().copied())?;
        let q = node.rotation;
        let ql = (q.iter().map(|x| x * x).sum::<f32>()).sqrt();
        if !ql.is_finite() || (ql - 1.0).abs() > 1e-3 {
            return Err(Error::argument(
                "node.rotation",
                format!("`{}`: not a unit quaternion {q:?}", node.name),
            ));
        }
        let key = (node.mesh as *const Mesh, node.material);
        let mesh_index = match mesh_keys.iter().position(|k| *k == key) {
            Some(i) => i,
            None => {
                let (normals, tangents) = checked_attributes(node.mesh, &node.name)?;
                let mut attributes = Map::new();
                let pos = float_accessor(&mut bin, &mut accessors, &node.mesh.positions, "VEC3");
                attributes.insert("POSITION".into(), json!(pos));
                if !normals.is_empty() {
                    let a = float_accessor(&mut bin, &mut accessors, &normals, "VEC3");
                    attributes.insert("NORMAL".into(), json!(a));
                }
                if !tangents.is_empty() {
                    let a = float_accessor(&mut bin, &mut accessors, &tangents, "VEC4");
                    attributes.insert("TANGENT".into(), json!(a));
                }
                if !node.mesh.uvs.is_empty() {
                    let a = float_accessor(&mut bin, &mut accessors, &node.mesh.uvs, "VEC2");
                    attributes.insert("TEXCOORD_0".into(), json!(a));
                }
                let indices = index_accessor(&mut bin, &mut accessors, node.mesh);
                let mut mesh_obj = json!({
                    "name": node.name,
                    "primitives": [{
                        "attributes": attributes,
                        "indices": indices,
                        "material": node.material,
                        "mode": 4,
                    }],
                });
                if let Some(parts) = parts_extras(node.mesh) {
                    mesh_obj["extras"] = parts;
                }
                meshes.push(mesh_obj);
                mesh_keys.push(key);
                meshes.len() - 1
            }
        };
        let mut n = Map::new();
        n.insert("name".into(), json!(node.name));
        n.insert("mesh".into(), json!(mesh_index));
        if node.translation != [0.0; 3] {
            n.insert(
                "translation".into(),
                Value::Array(node.translation.iter().map(|&x| f32_json(x)).collect()),
            );
        }
        if node.rotation != [0.0, 0.0, 0.0, 1.0] {
            n.insert(
                "rotation".into(),
                Value::Array(q.iter().map(|&x| f32_json(x / ql)).collect()),
            );
        }
        if let Some(e) = &node.extras {
            n.insert("extras".into(), e.clone());
        }
        nodes.push(Value::Object(n));
    }

    // The document.
    let mut scene_obj = Map::new();
    scene_obj.insert("name".into(), json!(scene.name));
    scene_obj.insert("nodes".into(), json!((0..nodes.len()).collect::<Vec<_>>()));
    if let Some(e) = &scene.extras {
        scene_obj.insert("extras".into(), e.clone());
    }
    while bin.bytes.len() % 4 != 0 {
        bin.bytes.push(0);
    }
    let mut doc = Map::new();
    doc.insert(
        "asset".into(),
        json!({ "version": "2.0", "generator": format!("ripe {}", crate::VERSION) }),
    );
    doc.insert("scene".into(), json!(0));
    doc.insert("scenes".into(), json!([Value::Object(scene_obj)]));
    doc.insert("nodes".into(), Value::Array(nodes));
    doc.insert("meshes".into(), Value::Array(meshes));
    doc.insert("materials".into(), Value::Array(materials));
    doc.insert("accessors".into(), Value::Array(accessors));
    doc.insert(
        "bufferViews".into(),
        Value::Array(std::mem::take(&mut bin.views)),
    );
    doc.insert("buffers".into(), json!([{ "byteLength": bin.bytes.len() }]));
    if !images.is_empty() {
        let textures: Vec<Value> = (0..images.len())
            .map(|i| json!({ "sampler": 0, "source": i }))
            .collect();
        doc.insert(
            "images".into(),
            Value::Array(images.into_iter().map(|(_, v)| v).collect()),
        );
        doc.insert("textures".into(), Value::Array(textures));
        // Linear filtering with mipmaps; u wraps around the cross-section, v clamps at the ends.
        doc.insert(
            "samplers".into(),
            json!([{ "magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 33071 }]),
        );
    }
    let mut json_bytes = serde_json::to_vec(&Value::Object(doc))
        .map_err(|e| Error::Geometry(format!("glTF JSON: {e}")))?;
    while json_bytes.len() % 4 != 0 {
        json_bytes.push(b' ');
    }

    // The GLB container: header, JSON chunk, BIN chunk.
    let total = 12 + 8 + json_bytes.len() as u64 + 8 + bin.bytes.len() as u64;
    Error::check_limit("glb bytes", total, u64::from(u32::MAX))?;
    let mut out = Vec::with_capacity(total as usize);
    out.extend_from_slice(&GLB_MAGIC.to_le_bytes());
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json_bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(&CHUNK_JSON.to_le_bytes());
    out.extend_from_slice(&json_bytes);
    out.extend_from_slice(&(bin.bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(&CHUNK_BIN.to_le_bytes());
    out.extend_from_slice(&bin.bytes);
    Ok(out)
}

/// The two chunks of a GLB file: the parsed JSON document and the binary chunk.
#[derive(Debug, Clone, PartialEq)]
pub struct Glb {
    /// The glTF JSON document.
    pub json: Value,
    /// The BIN chunk (empty when absent).
    pub bin: Vec<u8>,
}

/// Splits a GLB file into its JSON document and binary chunk, checking the header and chunk
/// lengths (glTF §4.4). Fails with [`Error::Json`] naming what is wrong.
pub fn read_glb(bytes: &[u8]) -> Result<Glb> {
    let bad = |m: &str| Error::Json {
        path: String::new(),
        message: format!("not a glTF binary: {m}"),
    };
    let word = |at: usize| -> Result<u32> {
        bytes
            .get(at..at + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .ok_or_else(|| bad("truncated"))
    };
    if word(0)? != GLB_MAGIC {
        return Err(bad("wrong magic"));
    }
    if word(4)? != 2 {
        return Err(bad("version is not 2"));
    }
    if word(8)? as usize != bytes.len() {
        return Err(bad("header length differs from the file length"));
    }
    let json_len = word(12)? as usize;
    if word(16)? != CHUNK_JSON {
        return Err(bad("first chunk is not JSON"));
    }
    let json_text = bytes
        .get(20..20 + json_len)
        .ok_or_else(|| bad("truncated JSON chunk"))?;
    let json: Value = serde_json::from_slice(json_text).map_err(|e| Error::Json {
        path: String::new(),
        message: format!("glTF JSON chunk: {e}"),
    })?;
    let mut bin = Vec::new();
    let at = 20 + json_len;
    if at < bytes.len() {
        let len = word(at)? as usize;
        if word(at + 4)? != CHUNK_BIN {
            return Err(bad("second chunk is not BIN"));
        }
        bin = bytes
            .get(at + 8..at + 8 + len)
            .ok_or_else(|| bad("truncated BIN chunk"))?
            .to_vec();
    }
    Ok(Glb { json, bin })
}
