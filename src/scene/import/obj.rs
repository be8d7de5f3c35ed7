//! Wavefront OBJ import through `tobj`: one `Mesh` per object/group, labelled by its name.
//!
//! The file is first reduced to the statements that carry geometry (`v` positions, `f` faces,
//! `o`/`g` names); every other line becomes blank, so line numbers are kept. That pass is also
//! where the file's own numbering is known, so it reports non-finite vertices by their OBJ index
//! and non-UTF-8 text by line (tobj would only say "read error"). Dropping `vt`/`vn` and vertex
//! colours also keeps tobj away from index arithmetic it does unchecked on those arrays.

use super::{ImportOptions, Imported, label_or_fallback};
use crate::scene::{Label, Mesh, SceneError};
use glam::{Affine3A, Vec3};
use std::fmt::Write as _;

const FORMAT: &str = "OBJ";

/// tobj's name for geometry before any `o` or `g` statement.
const UNNAMED: &str = "unnamed_object";

pub(super) fn load(file: &str, bytes: &[u8], opts: &ImportOptions) -> Result<Imported, SceneError> {
    let Reduced {
        text,
        primitives_skipped,
    } = reduce(file, bytes)?;
    let load_options = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
        ..Default::default()
    };
    // `mtllib` lines are blanked, so the material loader is never asked; materials are unused.
    let (models, _) = tobj::load_obj_buf(&mut text.as_bytes(), &load_options, |_| {
        Ok(Default::default())
    })
    .map_err(|e| SceneError::Parse {
        file: file.to_string(),
        format: FORMAT,
        message: e.to_string(),
    })?;
    let transform = opts.conversion().unwrap_or(Affine3A::IDENTITY);
    let mut meshes = Vec::with_capacity(models.len());
    for model in models {
        // tobj always closes a last model, even after a trailing `o`/`g` with no faces.
        if model.mesh.indices.is_empty() {
            continue;
        }
        let label = label_or_fallback(file, &model.name, Label::from_name(&model.name), opts)?;
        let mut m = Mesh::new(model.name, label);
        m.positions = model
            .mesh
            .positions
            .chunks_exact(3)
            .map(|p| Vec3::new(p[0], p[1], p[2]))
            .collect();
        m.triangles = model
            .mesh
            .indices
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]])
            .collect();
        m.transform = transform;
        meshes.push(m);
    }
    Ok(Imported {
        meshes,
        primitives_skipped,
    })
}

struct Reduced {
    text: String,
    /// `p` and `l` elements, and faces with fewer than three corners.
    primitives_skipped: usize,
}

fn reduce(file: &str, bytes: &[u8]) -> Result<Reduced, SceneError> {
    let mut text = String::with_capacity(bytes.len());
    let mut primitives_skipped = 0;
    let mut object = UNNAMED.to_string();
    let mut vertex = 0usize;
    for (n, raw) in bytes.split(|&b| b == b'\n').enumerate() {
        let line_no = n + 1;
        let raw = raw.trim_ascii();
        let keyword = raw.split(|b| b.is_ascii_whitespace()).next().unwrap_or(b"");
        match keyword {
            b"v" | b"f" | b"o" | b"g" => {
                let line = std::str::from_utf8(raw).map_err(|_| SceneError::NonUtf8 {
                    file: file.to_string(),
                    what: match keyword {
                        b"o" | b"g" => format!("object name on line {line_no}"),
                        _ => format!("line {line_no}"),
                    },
                })?;
                let mut words = line.split_whitespace();
                let _ = words.next();
                match keyword {
                    b"v" => {
                        check_vertex(file, &object, vertex, line)?;
                        vertex += 1;
                        // Only x y z [w]: colours after the position are dropped, so a file that
                        // colours some vertices and not others does not trip tobj.
                        let words: Vec<&str> = words.collect();
                        let keep = if words.len() == 4 { 4 } else { 3 };
                        text.push('v');
                        for w in words.iter().take(keep) {
                            let _ = write!(text, " {w}");
                        }
                    }
                    b"f" => {
                        let corners: Vec<&str> = words.collect();
                        if corners.len() < 3 {
                            primitives_skipped += 1;
                        } else {
                            text.push('f');
                            // Position index only: normals and texture coordinates are unused.
                            for c in corners {
                                let v = c.split('/').next().unwrap_or(c);
                                let _ = write!(text, " {}", if v.is_empty() { c } else { v });
                            }
                        }
                    }
                    _ => {
                        let name = line[1..].trim();
                        object = if name.is_empty() { UNNAMED } else { name }.to_string();
                        let _ = write!(text, "o {object}");
                    }
                }
            }
            b"p" | b"l" => primitives_skipped += 1,
            // Comments, normals, texture coordinates, materials, smoothing groups, unknown
            // statements: nothing the scene uses.
            _ => {}
        }
        text.push('\n');
    }
    Ok(Reduced {
        text,
        primitives_skipped,
    })
}

/// A `v` line whose position is NaN or infinite (also after division by `w`) is reported with
/// the vertex's 0-based index in the file's `v` list (its `f` reference minus one).
fn check_vertex(file: &str, object: &str, index: usize, line: &str) -> Result<(), SceneError> {
    let values: Vec<f32> = line
        .split_whitespace()
        .skip(1)
        .take(4)
        .map_while(|w| w.parse().ok())
        .collect();
    let finite = match values.as_slice() {
        [x, y, z, w] if line.split_whitespace().count() == 5 => {
            [x / w, y / w, z / w].iter().all(|c| c.is_finite()) || *w == 0.0
        }
        [x, y, z, ..] => [x, y, z].iter().all(|c| c.is_finite()),
        // Unparsable numbers are tobj's to report.
        _ => true,
    };
    if finite {
        Ok(())
    } else {
        Err(SceneError::NonFiniteVertex {
            file: file.to_string(),
            mesh: object.to_string(),
            index,
        })
    }
}
