//! glTF 2.0 (JSON and GLB) import: walk the node tree, compose transforms, one `Mesh` per
//! node-primitive, labels from `extras.label` or names.
//!
//! The `gltf` crate trusts validated documents and panics on some inputs that pass its
//! validation (out-of-range POSITION index in its own validator, zero-count accessors, index
//! accessors of float type, strides below the element size, a GLB length under 12). Every such
//! case is checked here first, so a malformed file is a `SceneError`, never a panic.

use super::{ImportOptions, Imported, label_or_fallback};
use crate::scene::{Label, Mesh, SceneError, UnknownLabel};
use ::gltf::accessor::{DataType, Dimensions};
use ::gltf::mesh::Mode;
use ::gltf::{Accessor, Document, Gltf, Semantic};
use glam::{Affine3A, Mat4, Vec3, Vec4};
use serde_json::value::RawValue;
use std::io::Read;
use std::path::{Path, PathBuf};

const FORMAT: &str = "glTF";

pub(super) fn load(
    file: &str,
    bytes: &[u8],
    base: Option<&Path>,
    opts: &ImportOptions,
) -> Result<Imported, SceneError> {
    let parse = |message: String| SceneError::Parse {
        file: file.to_string(),
        format: FORMAT,
        message,
    };
    check_glb_header(bytes).map_err(parse)?;
    let Gltf { document, blob } =
        Gltf::from_slice_without_validation(bytes).map_err(|e| parse(e.to_string()))?;
    check_position_indices(&document).map_err(parse)?;
    let document =
        Document::from_json(document.into_json()).map_err(|e| parse(e.to_string()))?;
    let buffers = load_buffers(file, &document, blob, base, bytes.len() as u64, opts)?;

    let mut walk = Walk {
        file,
        opts,
        buffers: &buffers,
        conversion: opts.conversion(),
        meshes: Vec::new(),
        primitives_skipped: 0,
        visited: vec![false; document.nodes().len()],
    };
    for roots in root_sets(&document) {
        walk.visited.fill(false);
        for root in roots {
            walk.tree(root)?;
        }
    }
    Ok(Imported {
        meshes: walk.meshes,
        primitives_skipped: walk.primitives_skipped,
    })
}

/// The gltf crate subtracts the header size from the declared length unchecked.
fn check_glb_header(bytes: &[u8]) -> Result<(), String> {
    if !bytes.starts_with(b"glTF") {
        return Ok(());
    }
    let Some(length) = bytes.get(8..12) else {
        return Err(format!(
            "truncated GLB: {} bytes, shorter than the 12-byte header",
            bytes.len()
        ));
    };
    let length = u32::from_le_bytes([length[0], length[1], length[2], length[3]]) as usize;
    if length < 20 {
        return Err(format!(
            "GLB header declares {length} bytes, too short for a JSON chunk"
        ));
    }
    if length > bytes.len() {
        return Err(format!(
            "truncated GLB: header declares {length} bytes but only {} are present",
            bytes.len()
        ));
    }
    Ok(())
}

/// The crate's own validator indexes the accessor list with the POSITION index unchecked.
fn check_position_indices(document: &Document) -> Result<(), String> {
    let json = document.as_json();
    for (m, mesh) in json.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            for (semantic, index) in &prim.attributes {
                if index.value() >= json.accessors.len() {
                    return Err(format!(
                        "meshes[{m}].primitives[{p}].attributes[{semantic:?}]: accessor {} does \
                         not exist ({} accessors)",
                        index.value(),
                        json.accessors.len()
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Which node trees make up the scene: the default scene, else every scene, else (a file with
/// nodes but no scenes) every node that is nobody's child.
fn root_sets(document: &Document) -> Vec<Vec<::gltf::Node<'_>>> {
    if let Some(scene) = document.default_scene() {
        return vec![scene.nodes().collect()];
    }
    if document.scenes().len() > 0 {
        return document.scenes().map(|s| s.nodes().collect()).collect();
    }
    let mut is_child = vec![false; document.nodes().len()];
    for node in document.nodes() {
        for child in node.children() {
            is_child[child.index()] = true;
        }
    }
    vec![
        document
            .nodes()
            .filter(|n| !is_child[n.index()])
            .collect(),
    ]
}

fn load_buffers(
    file: &str,
    document: &Document,
    mut blob: Option<Vec<u8>>,
    base: Option<&Path>,
    file_bytes: u64,
    opts: &ImportOptions,
) -> Result<Vec<Vec<u8>>, SceneError> {
    let parse = |message: String| SceneError::Parse {
        file: file.to_string(),
        format: FORMAT,
        message,
    };
    // External buffers are part of the upload's weight: they share the byte limit.
    let mut total = file_bytes;
    let mut out = Vec::with_capacity(document.buffers().len());
    for buffer in document.buffers() {
        let i = buffer.index();
        let data = match buffer.source() {
            ::gltf::buffer::Source::Bin => blob.take().ok_or_else(|| {
                parse(format!(
                    "buffer {i} refers to the GLB binary chunk, which is missing"
                ))
            })?,
            source @ ::gltf::buffer::Source::Uri(uri) if uri.starts_with("data:") => {
                ::gltf::buffer::Data::from_source(source, None)
                    .map_err(|e| parse(format!("buffer {i}: {e}")))?
                    .0
            }
            ::gltf::buffer::Source::Uri(uri) => {
                let Some(base) = base else {
                    return Err(SceneError::Unsupported {
                        file: file.to_string(),
                        message: format!(
                            "buffer {i} refers to the external file '{uri}'; uploads must embed \
                             their buffers (GLB, or data: URIs)"
                        ),
                    });
                };
                let path = resolve_uri(file, i, uri, base)?;
                read_limited(file, &path, &mut total, opts.limits.max_bytes)?
            }
        };
        if data.len() < buffer.length() {
            return Err(parse(format!(
                "buffer {i} declares {} bytes but holds {}",
                buffer.length(),
                data.len()
            )));
        }
        out.push(data);
    }
    Ok(out)
}

/// A buffer URI as a path: `file:` URIs as given, relative references percent-decoded and
/// joined to the glTF file's folder; other schemes (http, ...) are refused.
fn resolve_uri(file: &str, buffer: usize, uri: &str, base: &Path) -> Result<PathBuf, SceneError> {
    if let Some(path) = uri
        .strip_prefix("file://")
        .or_else(|| uri.strip_prefix("file:"))
    {
        return Ok(PathBuf::from(path));
    }
    if uri.contains(':') {
        return Err(SceneError::Unsupported {
            file: file.to_string(),
            message: format!("buffer {buffer}: URI scheme of '{uri}' is not supported"),
        });
    }
    let decoded = String::from_utf8(percent_decode(uri)).map_err(|_| SceneError::NonUtf8 {
        file: file.to_string(),
        what: format!("buffer {buffer} URI '{uri}' (percent-decoded)"),
    })?;
    Ok(base.join(decoded))
}

fn percent_decode(s: &str) -> Vec<u8> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = bytes
            .get(i + 1..i + 3)
            .and_then(|h| std::str::from_utf8(h).ok())
            .and_then(|h| u8::from_str_radix(h, 16).ok());
        match (bytes[i], hex) {
            (b'%', Some(b)) => {
                out.push(b);
                i += 3;
            }
            (b, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    out
}

fn read_limited(
    file: &str,
    path: &Path,
    total: &mut u64,
    limit: u64,
) -> Result<Vec<u8>, SceneError> {
    let name = format!("{file} (buffer {})", path.display());
    let io_err = |e: std::io::Error| SceneError::Io {
        file: name.clone(),
        message: e.to_string(),
    };
    let handle = std::fs::File::open(path).map_err(io_err)?;
    let size = handle.metadata().map_err(io_err)?.len();
    let left = limit.saturating_sub(*total);
    if size > left {
        return Err(SceneError::TooLarge {
            file: name,
            size: total.saturating_add(size),
            limit,
        });
    }
    let mut data = Vec::with_capacity(size as usize);
    handle
        .take(left.saturating_add(1))
        .read_to_end(&mut data)
        .map_err(io_err)?;
    if data.len() as u64 > left {
        return Err(SceneError::TooLarge {
            file: name,
            size: total.saturating_add(data.len() as u64),
            limit,
        });
    }
    *total += data.len() as u64;
    Ok(data)
}

/// The label `extras.label` asks for, if the extras are an object with that key.
fn extras_label(
    file: &str,
    node: &str,
    extras: &Option<Box<RawValue>>,
) -> Result<Option<Label>, SceneError> {
    let unknown = |text: String| SceneError::UnknownLabel {
        file: file.to_string(),
        node: node.to_string(),
        label: UnknownLabel(text),
    };
    let Some(raw) = extras else { return Ok(None) };
    // Extras are free-form application data: anything but an object is simply not ours.
    let Ok(serde_json::Value::Object(map)) = serde_json::from_str(raw.get()) else {
        return Ok(None);
    };
    match map.get("label") {
        None | Some(serde_json::Value::Null) => Ok(None),
        Some(serde_json::Value::String(s)) => s.parse().map(Some).map_err(|_| unknown(s.clone())),
        Some(other) => Err(unknown(other.to_string())),
    }
}

struct Walk<'a> {
    file: &'a str,
    opts: &'a ImportOptions,
    buffers: &'a [Vec<u8>],
    conversion: Option<Affine3A>,
    meshes: Vec<Mesh>,
    primitives_skipped: usize,
    /// Nodes seen in the current scene, to refuse cycles and shared children.
    visited: Vec<bool>,
}

impl Walk<'_> {
    /// Depth-first over one node tree with an explicit stack: a hostile file may nest deeply.
    fn tree(&mut self, root: ::gltf::Node<'_>) -> Result<(), SceneError> {
        // (node, parent's world transform, label inherited from the nearest labelled ancestor)
        let mut stack = vec![(root, None, None)];
        while let Some((node, parent, inherited)) = stack.pop() {
            let index = node.index();
            if std::mem::replace(&mut self.visited[index], true) {
                return Err(SceneError::Parse {
                    file: self.file.to_string(),
                    format: FORMAT,
                    message: format!(
                        "node {index} is reached twice: the node hierarchy must be a tree"
                    ),
                });
            }
            let name = match (node.name(), node.mesh().and_then(|m| m.name())) {
                (Some(n), _) | (None, Some(n)) => n.to_string(),
                (None, None) => format!("node[{index}]"),
            };
            let world = self.world(&name, &node, parent)?;
            let own = extras_label(self.file, &name, node.extras())?;
            let named = node.name().and_then(Label::from_name);
            if let Some(mesh) = node.mesh() {
                let mesh_label = extras_label(self.file, &name, mesh.extras())?;
                let found = own
                    .or(mesh_label)
                    .or(named)
                    .or(mesh.name().and_then(Label::from_name))
                    .or(inherited);
                self.mesh(&name, &mesh, world, found)?;
            }
            let inherited = own.or(named).or(inherited);
            for child in node.children() {
                stack.push((child, Some(world), inherited));
            }
        }
        Ok(())
    }

    fn world(
        &self,
        name: &str,
        node: &::gltf::Node,
        parent: Option<Affine3A>,
    ) -> Result<Affine3A, SceneError> {
        let local = Mat4::from_cols_array_2d(&node.transform().matrix());
        let bad = || SceneError::BadTransform {
            file: self.file.to_string(),
            node: name.to_string(),
        };
        // A projective bottom row would be silently dropped by the affine conversion.
        if !local.is_finite() || local.row(3) != Vec4::W {
            return Err(bad());
        }
        let local = Affine3A::from_mat4(local);
        let world = parent.map_or(local, |p| p * local);
        if !world.is_finite() {
            return Err(bad());
        }
        Ok(world)
    }

    fn mesh(
        &mut self,
        name: &str,
        mesh: &::gltf::Mesh,
        world: Affine3A,
        found: Option<Label>,
    ) -> Result<(), SceneError> {
        let several = mesh.primitives().len() > 1;
        for prim in mesh.primitives() {
            let Some(triangles) = self.triangles(name, &prim)? else {
                self.primitives_skipped += 1;
                continue;
            };
            let label = label_or_fallback(self.file, name, found, self.opts)?;
            let mesh_name = if several {
                format!("{name} (primitive {})", prim.index())
            } else {
                name.to_string()
            };
            let mut m = Mesh::new(mesh_name, label);
            m.positions = self.positions(name, &prim)?;
            m.triangles = triangles;
            m.transform = self.conversion.map_or(world, |c| c * world);
            self.meshes.push(m);
        }
        Ok(())
    }

    fn parse_err(&self, name: &str, prim: &::gltf::Primitive, message: String) -> SceneError {
        SceneError::Parse {
            file: self.file.to_string(),
            format: FORMAT,
            message: format!("node '{name}' primitive {}: {message}", prim.index()),
        }
    }

    fn positions(&self, name: &str, prim: &::gltf::Primitive) -> Result<Vec<Vec3>, SceneError> {
        let accessor = prim
            .get(&Semantic::Positions)
            .ok_or_else(|| self.parse_err(name, prim, "no POSITION attribute".into()))?;
        if accessor.dimensions() != Dimensions::Vec3
            || accessor.data_type() != DataType::F32
            || accessor.normalized()
        {
            return Err(SceneError::Unsupported {
                file: self.file.to_string(),
                message: format!(
                    "node '{name}' primitive {}: POSITION must be float VEC3 (quantized \
                     positions are not supported)",
                    prim.index()
                ),
            });
        }
        self.check_accessor(name, prim, &accessor, 12)?;
        let reader = prim.reader(|b| self.buffers.get(b.index()).map(Vec::as_slice));
        let positions = reader
            .read_positions()
            .ok_or_else(|| self.parse_err(name, prim, "POSITION data unreadable".into()))?;
        Ok(positions.map(Vec3::from).collect())
    }

    /// Triangle list of a primitive, `None` for points and lines.
    fn triangles(
        &self,
        name: &str,
        prim: &::gltf::Primitive,
    ) -> Result<Option<Vec<[u32; 3]>>, SceneError> {
        let mode = prim.mode();
        if !matches!(
            mode,
            Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
        ) {
            return Ok(None);
        }
        let indices: Vec<u32> = match prim.indices() {
            Some(accessor) => {
                let size = match (accessor.dimensions(), accessor.data_type()) {
                    (Dimensions::Scalar, DataType::U8) => 1,
                    (Dimensions::Scalar, DataType::U16) => 2,
                    (Dimensions::Scalar, DataType::U32) => 4,
                    (d, t) => {
                        return Err(self.parse_err(
                            name,
                            prim,
                            format!("indices must be unsigned integer scalars, not {t:?} {d:?}"),
                        ));
                    }
                };
                self.check_accessor(name, prim, &accessor, size)?;
                let reader = prim.reader(|b| self.buffers.get(b.index()).map(Vec::as_slice));
                reader
                    .read_indices()
                    .ok_or_else(|| self.parse_err(name, prim, "indices unreadable".into()))?
                    .into_u32()
                    .collect()
            }
            None => {
                let count = prim.get(&Semantic::Positions).map_or(0, |a| a.count());
                (0..count as u32).collect()
            }
        };
        let tris = match mode {
            Mode::Triangles => {
                if indices.len() % 3 != 0 {
                    return Err(self.parse_err(
                        name,
                        prim,
                        format!("{} indices is not a whole number of triangles", indices.len()),
                    ));
                }
                indices
                    .chunks_exact(3)
                    .map(|t| [t[0], t[1], t[2]])
                    .collect()
            }
            // glTF 2.0 §3.7.2.1: strip triangle i is (v_i, v_{i+1+i%2}, v_{i+2-i%2}).
            Mode::TriangleStrip => indices
                .windows(3)
                .enumerate()
                .map(|(i, w)| {
                    if i % 2 == 0 {
                        [w[0], w[1], w[2]]
                    } else {
                        [w[0], w[2], w[1]]
                    }
                })
                .collect(),
            // glTF 2.0 §3.7.2.1: fan triangle i is (v_{i+1}, v_{i+2}, v_0).
            _ => match indices.split_first() {
                Some((&first, rest)) => rest.windows(2).map(|w| [w[0], w[1], first]).collect(),
                None => Vec::new(),
            },
        };
        Ok(Some(tris))
    }

    /// Everything the crate's accessor iterator assumes: a buffer view, at least one element,
    /// a stride no smaller than the element, and the whole range inside view and buffer.
    fn check_accessor(
        &self,
        name: &str,
        prim: &::gltf::Primitive,
        accessor: &Accessor,
        element: usize,
    ) -> Result<(), SceneError> {
        let err = |what: String| {
            self.parse_err(name, prim, format!("accessor {}: {what}", accessor.index()))
        };
        if accessor.sparse().is_some() {
            return Err(SceneError::Unsupported {
                file: self.file.to_string(),
                message: format!(
                    "node '{name}' primitive {}: sparse accessor {} is not supported",
                    prim.index(),
                    accessor.index()
                ),
            });
        }
        let view = accessor
            .view()
            .ok_or_else(|| err("has no buffer view".into()))?;
        let count = accessor.count();
        if count == 0 {
            return Err(err("has no elements".into()));
        }
        let stride = view.stride().unwrap_or(element);
        if stride < element {
            return Err(err(format!(
                "stride {stride} is smaller than its {element}-byte elements"
            )));
        }
        let buffer_len = self.buffers.get(view.buffer().index()).map_or(0, Vec::len);
        let view_end = view.offset().checked_add(view.length());
        if view_end.is_none_or(|end| end > buffer_len) {
            return Err(err(format!(
                "buffer view {} runs past the end of buffer {} ({buffer_len} bytes)",
                view.index(),
                view.buffer().index()
            )));
        }
        let end = (count - 1)
            .checked_mul(stride)
            .and_then(|n| n.checked_add(element))
            .and_then(|n| n.checked_add(accessor.offset()));
        if end.is_none_or(|end| end > view.length()) {
            return Err(err(format!(
                "{count} elements run past the end of buffer view {} ({} bytes)",
                view.index(),
                view.length()
            )));
        }
        Ok(())
    }
}
