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

#[cfg(test)]
mod tests {
    use super::super::{Format, ImportOptions, UpAxis, load_bytes, load_path};
    use crate::scene::{Label, SceneError};
    use glam::{Vec3, vec3};

    /// A box as OBJ text: 8 `v` lines and 6 quads, vertices numbered from `first` (1-based).
    fn obj_box(name_line: &str, min: Vec3, max: Vec3, first: usize) -> String {
        let mut s = format!("{name_line}\n");
        for i in 0..8 {
            let c = |bit: usize, lo: f32, hi: f32| if i & bit == 0 { lo } else { hi };
            s += &format!(
                "v {} {} {}\n",
                c(1, min.x, max.x),
                c(2, min.y, max.y),
                c(4, min.z, max.z)
            );
        }
        for f in crate::scene::mesh::BOX_FACES {
            let [a, b, c, d] = f.map(|k| k as usize + first);
            // Texture/normal references point nowhere: they are dropped before tobj sees them.
            s += &format!("f {a}/1/1 {b}/1/1 {c}/1/1 {d}/1/1\n");
        }
        s
    }

    fn room() -> String {
        let mut s = String::from("# two pieces\nmtllib missing.mtl\n");
        s += &obj_box(
            "o Chair_01",
            vec3(-0.25, 0.0, -0.25),
            vec3(0.25, 0.45, 0.25),
            1,
        );
        s += "usemtl wood\n";
        s += &obj_box(
            "g office_desk",
            vec3(1.0, 0.0, -0.5),
            vec3(2.0, 0.75, 0.5),
            9,
        );
        s += "l 1 2\np 3\n";
        s
    }

    fn down(scene: &crate::scene::Scene, x: f32, z: f32) -> (f32, Label) {
        let hit = scene.cast_ray(vec3(x, 10.0, z), Vec3::NEG_Y).unwrap();
        (hit.point.y, hit.label)
    }

    #[test]
    fn two_groups_give_two_labels() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("room.obj");
        std::fs::write(&path, room()).unwrap();
        let scene = load_path(&path, &ImportOptions::default()).unwrap();
        let names: Vec<(&str, Label)> = scene
            .meshes()
            .iter()
            .map(|m| (m.name.as_str(), m.label))
            .collect();
        assert_eq!(
            names,
            [("Chair_01", Label::Chair), ("office_desk", Label::Desk)]
        );
        let (y, l) = down(&scene, 0.1, 0.1);
        assert!((y - 0.45).abs() < 1e-6 && l == Label::Chair, "{y} {l}");
        let (y, l) = down(&scene, 1.5, 0.1);
        assert!((y - 0.75).abs() < 1e-6 && l == Label::Desk, "{y} {l}");
        let stats = scene.stats();
        assert_eq!((stats.triangles, stats.primitives_skipped), (24, 2));
    }

    #[test]
    fn z_up_and_inches() {
        // A seat 18 in up along +Z: 0.4572 m up in Y.
        let obj = obj_box("o stool", vec3(-5.0, -5.0, 17.0), vec3(5.0, 5.0, 18.0), 1);
        let opts = ImportOptions::default()
            .with_unit(super::super::Unit::Inch)
            .with_up_axis(UpAxis::Z);
        let scene = load_bytes("s.obj", obj.as_bytes(), Format::Obj, &opts).unwrap();
        let (y, l) = down(&scene, 0.0, 0.0);
        assert!((y - 0.4572).abs() < 1e-5 && l == Label::Chair, "{y} {l}");
    }

    #[test]
    fn label_falls_back_to_options_then_errors() {
        let obj = obj_box("o Lamp", Vec3::ZERO, Vec3::ONE, 1);
        let err = load_bytes(
            "lamp.obj",
            obj.as_bytes(),
            Format::Obj,
            &ImportOptions::default(),
        )
        .unwrap_err();
        assert!(
            matches!(&err, SceneError::MissingLabel { node, .. } if node == "Lamp"),
            "{err}"
        );
        assert!(
            err.to_string().starts_with("lamp.obj: node 'Lamp'"),
            "{err}"
        );
        let opts = ImportOptions::default().with_label(Label::Bed);
        let scene = load_bytes("lamp.obj", obj.as_bytes(), Format::Obj, &opts).unwrap();
        assert_eq!(scene.meshes()[0].label, Label::Bed);
        // No `o`/`g` at all: tobj's default name, still labelled by the option.
        let bare = obj_box("", Vec3::ZERO, Vec3::ONE, 1);
        let scene = load_bytes("bare.obj", bare.as_bytes(), Format::Obj, &opts).unwrap();
        assert_eq!(scene.meshes()[0].name, "unnamed_object");
    }

    #[test]
    fn nan_vertex_names_object_and_index() {
        let mut obj = room();
        // The desk's third vertex (file index 10, 0-based) becomes NaN.
        let lines: Vec<String> = obj.lines().map(String::from).collect();
        let v = lines
            .iter()
            .enumerate()
            .filter(|(_, l)| l.starts_with("v "))
            .nth(10)
            .unwrap()
            .0;
        obj = lines
            .iter()
            .enumerate()
            .map(|(i, l)| {
                if i == v {
                    "v 1.0 nan 0.5".to_string()
                } else {
                    l.clone()
                }
            })
            .collect::<Vec<_>>()
            .join("\n");
        let err = load_bytes(
            "nan.obj",
            obj.as_bytes(),
            Format::Obj,
            &ImportOptions::default(),
        )
        .unwrap_err();
        assert!(
            matches!(&err, SceneError::NonFiniteVertex { mesh, index: 10, .. } if mesh == "office_desk"),
            "{err}"
        );
        assert_eq!(
            err.to_string(),
            "nan.obj: mesh 'office_desk' vertex 10 is not finite (NaN or Inf)"
        );
        // Infinity, and a finite position made infinite by its w.
        for bad in ["v inf 0 0", "v 1 1 1 1e-45"] {
            let obj = format!("o chair\n{bad}\nv 0 0 1\nv 1 0 0\nf 1 2 3\n");
            let err = load_bytes(
                "inf.obj",
                obj.as_bytes(),
                Format::Obj,
                &ImportOptions::default(),
            )
            .unwrap_err();
            assert!(
                matches!(err, SceneError::NonFiniteVertex { index: 0, .. }),
                "{bad}: {err}"
            );
        }
    }

    #[test]
    fn non_utf8_object_name_is_reported() {
        let mut obj = b"o chair\n".to_vec();
        obj.extend_from_slice(b"v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\ng desk_\xff\xfe\nf 1 3 2\n");
        let err = load_bytes("bad.obj", &obj, Format::Obj, &ImportOptions::default()).unwrap_err();
        assert!(matches!(err, SceneError::NonUtf8 { .. }), "{err}");
        assert_eq!(
            err.to_string(),
            "bad.obj: object name on line 6 is not valid UTF-8"
        );
        // Non-UTF-8 in a comment or material name is not geometry: ignored.
        let mut obj = b"# caf\xe9\nusemtl \xff\n".to_vec();
        obj.extend_from_slice(b"o chair\nv 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n");
        assert!(load_bytes("c.obj", &obj, Format::Obj, &ImportOptions::default()).is_ok());
    }

    #[test]
    fn malformed_obj_is_an_error_not_a_panic() {
        let opts = ImportOptions::default().with_label(Label::Chair);
        for (what, text) in [
            ("index past end", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 9\n"),
            ("index zero", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 0 1 2\n"),
            (
                "huge negative",
                "v 0 0 0\nv 1 0 0\nv 0 0 1\nf -99999999999 1 2\n",
            ),
            ("bad number", "v 0 zero 0\n"),
            ("bad face", "v 0 0 0\nf 1 x 2\n"),
            ("w zero", "v 0 0 0 0\n"),
            (
                "vt index zero",
                "v 0 0 0\nv 1 0 0\nv 0 0 1\nvt 0 0\nf 1/0 2/0 3/-999\n",
            ),
        ] {
            match load_bytes("m.obj", text.as_bytes(), Format::Obj, &opts) {
                // Out-of-range texture references are harmless: texture coordinates are dropped.
                Ok(_) => assert_eq!(what, "vt index zero"),
                Err(e) => assert!(e.to_string().starts_with("m.obj: "), "{what}: {e}"),
            }
        }
        // Nothing but comments: no meshes.
        let err = load_bytes("e.obj", b"# empty\n", Format::Obj, &opts).unwrap_err();
        assert!(matches!(err, SceneError::NoMeshes { .. }), "{err}");
    }
}
