//! Skinned animation files in and out: the GLB writer read back by our own importer, bad glTF
//! and FBX files refused naming the node, FBX skeletons (ASCII and binary, written here in
//! other units and axes) and the public ufbx samples (tests/data/ufbx, docs/DATA.md).

use super::anim_file::{AnimFileError, AnimFileErrorKind as Kind};
use super::clip::MotionClip;
use super::{fbx_in, gltf_in, gltf_out};
use crate::scene::import::{Format, ImportOptions, load_bytes};
use crate::scene::{Label, Mesh};
use crate::skeleton::{JOINT_COUNT, Joint, Pose, Skeleton};
use glam::{Quat, Vec3, vec3};
use serde_json::{Value, json};

/// Angle between two rotations (either sign), accurate for small angles.
fn angle(a: Quat, b: Quat) -> f32 {
    2.0 * (a * b.conjugate()).xyz().length().min(1.0).asin()
}

/// `frames` poses of varied motion: every joint turning, the hips walking and bobbing.
pub(super) fn motion(skeleton: &Skeleton, frames: usize) -> Vec<Pose> {
    (0..frames)
        .map(|f| {
            let t = f as f32 / 30.0;
            let mut p = skeleton.rest_pose();
            p.hips += vec3(0.4 * t, 0.03 * (6.0 * t).sin(), 0.2 * t);
            for j in Joint::ALL {
                let k = j.index() as f32;
                p.rotations[j.index()] = Quat::from_euler(
                    glam::EulerRot::YXZ,
                    0.6 * (t * 2.0 + k).sin(),
                    0.5 * (t * 3.0 + 0.5 * k).cos(),
                    0.4 * (t + k).sin(),
                );
            }
            p
        })
        .collect()
}

pub(super) fn furniture() -> Vec<Mesh> {
    vec![Mesh::cuboid(
        "chair",
        Label::Chair,
        vec3(-0.25, 0.4, 0.2),
        vec3(0.25, 0.45, 0.7),
    )]
}

fn canonical(clip: &MotionClip) -> Vec<Pose> {
    let map = clip.joint_map(&Default::default()).unwrap();
    clip.to_canonical_poses(&map)
}

#[test]
fn glb_out_reads_back_through_our_importer() {
    let skeleton = Skeleton::new(1.7);
    let poses = motion(&skeleton, 24);
    let glb = gltf_out::write_glb(&skeleton, 30.0, &poses, &furniture()).unwrap();
    let clip = gltf_in::read("out.glb", &glb).unwrap();
    assert_eq!(clip.fps, 30.0);
    assert_eq!(clip.len(), poses.len());
    assert_eq!(clip.joint_names, Joint::NAMES.map(String::from));
    let back = canonical(&clip);
    for (f, (want, got)) in poses.iter().zip(&back).enumerate() {
        assert!((want.hips - got.hips).length() < 1e-4, "frame {f}: hips");
        for j in Joint::ALL {
            let e = angle(want.rotations[j.index()], got.rotations[j.index()]);
            assert!(e < 1e-3, "frame {f}, {}: {e} rad", j.name());
        }
    }
    // The furniture is there as the scene exporter writes it, and the file is one skin with
    // one animation of 26 channels (25 rotations, the hips' translation).
    let doc = gltf::Gltf::from_slice(&glb).unwrap();
    let chair = doc.nodes().find(|n| n.name() == Some("chair")).unwrap();
    assert!(chair.extras().as_ref().unwrap().get().contains("chair"));
    assert_eq!(doc.skins().count(), 1);
    let anim = doc.animations().next().unwrap();
    assert_eq!(anim.channels().count(), JOINT_COUNT + 1);
    assert_eq!(doc.skins().next().unwrap().joints().count(), JOINT_COUNT);
}

#[test]
fn glb_out_refuses_what_gltf_cannot_hold() {
    let s = Skeleton::default();
    let mut poses = motion(&s, 3);
    assert_eq!(
        gltf_out::write_glb(&s, 30.0, &[], &[]),
        Err(gltf_out::GltfWriteError::NoFrames)
    );
    assert!(matches!(
        gltf_out::write_glb(&s, 0.0, &poses, &[]),
        Err(gltf_out::GltfWriteError::Fps { .. })
    ));
    poses[2].rotations[Joint::Neck.index()] = Quat::from_xyzw(0.0, f32::NAN, 0.0, 1.0);
    assert_eq!(
        gltf_out::write_glb(&s, 30.0, &poses, &[]),
        Err(gltf_out::GltfWriteError::NonFinite {
            frame: 2,
            joint: "Neck",
            field: "rotation"
        })
    );
}

/// The JSON and binary chunks of a GLB.
pub(super) fn split_glb(glb: &[u8]) -> (Value, Vec<u8>) {
    let json_len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    let json = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin = glb[20 + json_len + 8..].to_vec();
    (json, bin)
}

pub(super) fn join_glb(json: &Value, bin: &[u8]) -> Vec<u8> {
    crate::scene::export::glb_container(&serde_json::to_vec(json).unwrap(), bin).unwrap()
}

fn sample_glb() -> Vec<u8> {
    let s = Skeleton::default();
    gltf_out::write_glb(&s, 30.0, &motion(&s, 5), &furniture()).unwrap()
}

fn node_index(doc: &Value, name: &str) -> usize {
    doc["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .position(|n| n["name"] == name)
        .unwrap()
}

fn gltf_err(bytes: &[u8]) -> AnimFileError {
    gltf_in::read("in.glb", bytes).unwrap_err()
}

#[test]
fn bad_gltf_clips_name_the_node() {
    // No skin: a furniture-only file.
    let plain = crate::scene::export::to_glb_bytes(&furniture()).unwrap();
    let e = gltf_err(&plain);
    assert!(matches!(e.kind, Kind::NoSkin { .. }), "{e}");
    assert!(e.to_string().starts_with("in.glb: no skin"), "{e}");

    // No animation.
    let (mut doc, bin) = split_glb(&sample_glb());
    doc.as_object_mut().unwrap().remove("animations");
    let e = gltf_err(&join_glb(&doc, &bin));
    assert!(matches!(e.kind, Kind::NoAnimation { .. }), "{e}");

    // A second skeleton: a prop bone with a skin of its own.
    let (mut doc, bin) = split_glb(&sample_glb());
    let prop = doc["nodes"].as_array().unwrap().len();
    doc["nodes"]
        .as_array_mut()
        .unwrap()
        .push(json!({ "name": "Sword" }));
    doc["scenes"][0]["nodes"]
        .as_array_mut()
        .unwrap()
        .push(json!(prop));
    doc["skins"]
        .as_array_mut()
        .unwrap()
        .push(json!({ "joints": [prop] }));
    let e = gltf_err(&join_glb(&doc, &bin));
    assert!(matches!(e.kind, Kind::SeveralSkeletons { .. }), "{e}");
    assert!(e.to_string().contains("'Hips' and 'Sword'"), "{e}");

    // Non-uniform scale on a joint, in the rest pose and in the animation.
    let (mut doc, bin) = split_glb(&sample_glb());
    let arm = node_index(&doc, "LeftArm");
    doc["nodes"][arm]["scale"] = json!([1.0, 2.0, 1.0]);
    let e = gltf_err(&join_glb(&doc, &bin));
    assert_eq!(e.node(), Some("LeftArm"), "{e}");
    assert!(e.to_string().contains("scale (1, 2, 1)"), "{e}");

    // Truncated anywhere: an error, never a panic.
    let glb = sample_glb();
    for cut in [
        0,
        5,
        11,
        12,
        30,
        glb.len() / 3,
        glb.len() / 2,
        glb.len() - 4,
    ] {
        let e = gltf_err(&glb[..cut]);
        assert!(matches!(e.kind, Kind::Parse { .. }), "cut {cut}: {e}");
    }
    let e = gltf_err(&glb[..glb.len() / 2]);
    assert!(e.to_string().contains("truncated"), "{e}");
}

/// Key interpolation as glTF 2.0 §3.11.2 / Appendix C define it, on a hand-written file.
#[test]
fn gltf_step_and_cubic_keys() {
    let (mut doc, mut bin) = split_glb(&sample_glb());
    let hips = node_index(&doc, "Hips");
    // One more sampler: the hips' translation as a CUBICSPLINE over keys at 0 and 1 s with
    // zero tangents (a smoothstep from x = 0 to x = 1); all other channels dropped.
    let floats: Vec<f32> = vec![
        0.0, 1.0, // times
        0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, // key 0: in, value, out
        0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, // key 1
    ];
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    let offset = bin.len();
    bin.extend(floats.iter().flat_map(|v| v.to_le_bytes()));
    let views = doc["bufferViews"].as_array_mut().unwrap();
    views.push(json!({ "buffer": 0, "byteOffset": offset, "byteLength": 8 }));
    views.push(json!({ "buffer": 0, "byteOffset": offset + 8, "byteLength": 72 }));
    let v = views.len();
    doc["buffers"][0]["byteLength"] = json!(bin.len());
    let accessors = doc["accessors"].as_array_mut().unwrap();
    accessors.push(
        json!({ "bufferView": v - 2, "componentType": 5126, "count": 2,
                           "type": "SCALAR", "min": [0.0], "max": [1.0] }),
    );
    accessors.push(
        json!({ "bufferView": v - 1, "componentType": 5126, "count": 6,
                           "type": "VEC3" }),
    );
    let a = accessors.len();
    doc["animations"][0] = json!({
        "samplers": [{ "input": a - 2, "output": a - 1, "interpolation": "CUBICSPLINE" }],
        "channels": [{ "sampler": 0, "target": { "node": hips, "path": "translation" } }],
    });
    let clip = gltf_in::read("cubic.glb", &join_glb(&doc, &bin)).unwrap();
    // Two keys 1 s apart give no rate: sampled at 30 FPS, 31 frames.
    assert_eq!((clip.fps, clip.len()), (30.0, 31));
    for (f, frame) in clip.frames.iter().enumerate() {
        let s = f as f32 / 30.0;
        let want = 3.0 * s * s - 2.0 * s * s * s;
        assert!((frame[0].0.x - want).abs() < 1e-5, "frame {f}");
        assert!((frame[0].0.y - 1.0).abs() < 1e-6);
    }
    doc["animations"][0]["samplers"][0]["interpolation"] = json!("STEP");
    // STEP reads the output as one value per key: give it a 2-key VEC3 view instead.
    let n = doc["accessors"].as_array().unwrap().len();
    doc["accessors"][n - 1]["count"] = json!(2);
    doc["bufferViews"][v - 1]["byteOffset"] = json!(offset + 8 + 12);
    doc["bufferViews"][v - 1]["byteLength"] = json!(24);
    let clip = gltf_in::read("step.glb", &join_glb(&doc, &bin)).unwrap();
    // Keys (0, 1, 0) at 0 s and (0, 0, 0) at 1 s: the first holds until the second.
    assert_eq!(clip.frames[29][0].0.y, 1.0);
    assert_eq!(clip.frames[30][0].0.y, 0.0);
}

// ---- FBX -------------------------------------------------------------------------------

/// A property of an FBX node record.
#[derive(Clone)]
enum P {
    I(i32),
    L(i64),
    D(f64),
    S(String),
    /// An object name: `Class::name` in ASCII, `name\0\x01Class` in binary.
    Name(&'static str, String),
    Ls(Vec<i64>),
    Fs(Vec<f32>),
    Is(Vec<i32>),
}

/// An FBX node record: the same tree is written as ASCII and as binary FBX 7.4.
struct N {
    name: &'static str,
    props: Vec<P>,
    children: Vec<N>,
}

fn n(name: &'static str, props: Vec<P>, children: Vec<N>) -> N {
    N {
        name,
        props,
        children,
    }
}

fn s(v: &str) -> P {
    P::S(v.to_string())
}

/// `P: "name", "type", "label", "flags", values…` inside `Properties70`.
fn prop(name: &str, ty: &str, values: &[f64]) -> N {
    let mut props = vec![s(name), s(ty), s(""), s("A")];
    props.extend(values.iter().map(|&v| P::D(v)));
    n("P", props, vec![])
}

fn prop_int(name: &str, value: i32) -> N {
    n(
        "P",
        vec![s(name), s("int"), s("Integer"), s(""), P::I(value)],
        vec![],
    )
}

fn ascii(nodes: &[N]) -> Vec<u8> {
    fn value(p: &P) -> String {
        let list = |v: Vec<String>| format!("*{} {{\n a: {}\n}}", v.len(), v.join(","));
        match p {
            P::I(v) => v.to_string(),
            P::L(v) => v.to_string(),
            P::D(v) => format!("{v:?}"),
            P::S(v) => format!("\"{v}\""),
            P::Name(class, name) => format!("\"{class}::{name}\""),
            P::Ls(v) => list(v.iter().map(|x| x.to_string()).collect()),
            P::Fs(v) => list(v.iter().map(|x| format!("{x:?}")).collect()),
            P::Is(v) => list(v.iter().map(|x| x.to_string()).collect()),
        }
    }
    fn write(out: &mut String, node: &N, depth: usize) {
        let pad = "\t".repeat(depth);
        let props: Vec<String> = node.props.iter().map(value).collect();
        out.push_str(&format!("{pad}{}: {}", node.name, props.join(", ")));
        if node.children.is_empty() {
            out.push('\n');
            return;
        }
        out.push_str(" {\n");
        for c in &node.children {
            write(out, c, depth + 1);
        }
        out.push_str(&format!("{pad}}}\n"));
    }
    let mut out = String::from("; FBX 7.4.0 project file\n");
    for node in nodes {
        write(&mut out, node, 0);
    }
    out.into_bytes()
}

/// Binary FBX 7.4 (32-bit record offsets), arrays uncompressed.
fn binary(nodes: &[N]) -> Vec<u8> {
    fn props(p: &P, out: &mut Vec<u8>) {
        fn array<T: Copy>(out: &mut Vec<u8>, code: u8, v: &[T], bytes: fn(T) -> Vec<u8>) {
            out.push(code);
            let data: Vec<u8> = v.iter().flat_map(|&x| bytes(x)).collect();
            out.extend((v.len() as u32).to_le_bytes());
            out.extend(0u32.to_le_bytes());
            out.extend((data.len() as u32).to_le_bytes());
            out.extend(data);
        }
        let string = |out: &mut Vec<u8>, v: &[u8]| {
            out.push(b'S');
            out.extend((v.len() as u32).to_le_bytes());
            out.extend(v);
        };
        match p {
            P::I(v) => {
                out.push(b'I');
                out.extend(v.to_le_bytes());
            }
            P::L(v) => {
                out.push(b'L');
                out.extend(v.to_le_bytes());
            }
            P::D(v) => {
                out.push(b'D');
                out.extend(v.to_le_bytes());
            }
            P::S(v) => string(out, v.as_bytes()),
            P::Name(class, name) => string(out, format!("{name}\0\x01{class}").as_bytes()),
            P::Ls(v) => array(out, b'l', v, |x| x.to_le_bytes().to_vec()),
            P::Fs(v) => array(out, b'f', v, |x| x.to_le_bytes().to_vec()),
            P::Is(v) => array(out, b'i', v, |x| x.to_le_bytes().to_vec()),
        }
    }
    fn record(out: &mut Vec<u8>, node: &N) {
        let start = out.len();
        out.extend([0u8; 12]);
        out.push(node.name.len() as u8);
        out.extend(node.name.as_bytes());
        let props_start = out.len();
        for p in &node.props {
            props(p, out);
        }
        let props_len = (out.len() - props_start) as u32;
        if !node.children.is_empty() {
            for c in &node.children {
                record(out, c);
            }
            out.extend([0u8; 13]);
        }
        let end = out.len() as u32;
        out[start..start + 4].copy_from_slice(&end.to_le_bytes());
        out[start + 4..start + 8].copy_from_slice(&(node.props.len() as u32).to_le_bytes());
        out[start + 8..start + 12].copy_from_slice(&props_len.to_le_bytes());
    }
    let mut out = b"Kaydara FBX Binary  \x00\x1a\x00".to_vec();
    out.extend(7400u32.to_le_bytes());
    for node in nodes {
        record(&mut out, node);
    }
    out.extend([0u8; 13]);
    out
}

/// FBX's time unit: ticks per second (FBX 7.x KTime).
const KTIME: i64 = 46_186_158_000;

/// The canonical skeleton as an FBX 7.4 document in centimetres, Y up or Z up (as Blender and
/// 3ds Max write it: front −Y), with one take: over 1 s the hips move 50 cm along the body's
/// left and the left arm turns 80° down about the forward axis. The file's bones carry only
/// what its own axes say, so reading it must undo both the units and the axes.
fn fbx_skeleton(z_up: bool) -> Vec<N> {
    let skeleton = Skeleton::default();
    // Service (x, y, z) → file: Z up stores (x, −z, y).
    let file = |v: Vec3| if z_up { vec3(v.x, -v.z, v.y) } else { v };
    let cm = |v: Vec3| file(v * 100.0);
    let (up, front, front_sign) = if z_up { (2, 1, -1) } else { (1, 2, 1) };
    let settings = n(
        "GlobalSettings",
        vec![],
        vec![
            n("Version", vec![P::I(1000)], vec![]),
            n(
                "Properties70",
                vec![],
                vec![
                    prop_int("UpAxis", up),
                    prop_int("UpAxisSign", 1),
                    prop_int("FrontAxis", front),
                    prop_int("FrontAxisSign", front_sign),
                    prop_int("CoordAxis", 0),
                    prop_int("CoordAxisSign", 1),
                    n(
                        "P",
                        vec![
                            s("UnitScaleFactor"),
                            s("double"),
                            s("Number"),
                            s(""),
                            P::D(1.0),
                        ],
                        vec![],
                    ),
                    n(
                        "P",
                        vec![s("TimeMode"), s("enum"), s(""), s(""), P::I(6)],
                        vec![],
                    ),
                ],
            ),
        ],
    );
    let model_id = |j: Joint| 1000 + j.index() as i64;
    let attr_id = |j: Joint| 2000 + j.index() as i64;
    let mut objects = Vec::new();
    let mut connections = Vec::new();
    let c = |kind: &str, child: i64, parent: i64| {
        n("C", vec![s(kind), P::L(child), P::L(parent)], vec![])
    };
    for j in Joint::ALL {
        let at = match j.parent() {
            None => skeleton.rest_pose().hips,
            Some(_) => skeleton.offsets[j.index()],
        };
        let t = cm(at);
        objects.push(n(
            "NodeAttribute",
            vec![
                P::L(attr_id(j)),
                P::Name("NodeAttribute", j.name().into()),
                s("LimbNode"),
            ],
            vec![n("TypeFlags", vec![s("Skeleton")], vec![])],
        ));
        objects.push(n(
            "Model",
            vec![
                P::L(model_id(j)),
                P::Name("Model", j.name().into()),
                s("LimbNode"),
            ],
            vec![
                n("Version", vec![P::I(232)], vec![]),
                n(
                    "Properties70",
                    vec![],
                    vec![prop(
                        "Lcl Translation",
                        "Lcl Translation",
                        &[t.x as f64, t.y as f64, t.z as f64],
                    )],
                ),
            ],
        ));
        connections.push(c("OO", attr_id(j), model_id(j)));
        connections.push(c("OO", model_id(j), j.parent().map_or(0, model_id)));
    }
    // The take: stack ← layer ← curve nodes (T on the hips, R on the left arm) ← curves.
    let curve = |id: i64, values: [f32; 2]| {
        n(
            "AnimationCurve",
            vec![P::L(id), P::Name("AnimCurve", String::new()), s("")],
            vec![
                n("Default", vec![P::D(values[0] as f64)], vec![]),
                n("KeyVer", vec![P::I(4009)], vec![]),
                n("KeyTime", vec![P::Ls(vec![0, KTIME])], vec![]),
                n("KeyValueFloat", vec![P::Fs(values.to_vec())], vec![]),
                // Linear keys (FBX key flag 0x4), one run covering both.
                n("KeyAttrFlags", vec![P::Is(vec![4])], vec![]),
                n("KeyAttrDataFloat", vec![P::Fs(vec![0.0; 4])], vec![]),
                n("KeyAttrRefCount", vec![P::Is(vec![2])], vec![]),
            ],
        )
    };
    objects.push(n(
        "AnimationStack",
        vec![P::L(500), P::Name("AnimStack", "Take 001".into()), s("")],
        vec![n(
            "Properties70",
            vec![],
            vec![
                n(
                    "P",
                    vec![s("LocalStart"), s("KTime"), s("Time"), s(""), P::L(0)],
                    vec![],
                ),
                n(
                    "P",
                    vec![s("LocalStop"), s("KTime"), s("Time"), s(""), P::L(KTIME)],
                    vec![],
                ),
            ],
        )],
    ));
    objects.push(n(
        "AnimationLayer",
        vec![P::L(501), P::Name("AnimLayer", "BaseLayer".into()), s("")],
        vec![],
    ));
    connections.push(c("OO", 501, 500));
    let hips = skeleton.rest_pose().hips * 100.0;
    let moved = hips + vec3(50.0, 0.0, 0.0);
    let (h0, h1) = (file(hips), file(moved));
    let curve_node = |id: i64, kind: &str, v: Vec3| {
        n(
            "AnimationCurveNode",
            vec![P::L(id), P::Name("AnimCurveNode", kind.into()), s("")],
            vec![n(
                "Properties70",
                vec![],
                vec![
                    n(
                        "P",
                        vec![s("d|X"), s("Number"), s(""), s("A"), P::D(v.x as f64)],
                        vec![],
                    ),
                    n(
                        "P",
                        vec![s("d|Y"), s("Number"), s(""), s("A"), P::D(v.y as f64)],
                        vec![],
                    ),
                    n(
                        "P",
                        vec![s("d|Z"), s("Number"), s(""), s("A"), P::D(v.z as f64)],
                        vec![],
                    ),
                ],
            )],
        )
    };
    objects.push(curve_node(600, "T", h0));
    connections.push(c("OO", 600, 501));
    connections.push(n(
        "C",
        vec![
            s("OP"),
            P::L(600),
            P::L(model_id(Joint::Hips)),
            s("Lcl Translation"),
        ],
        vec![],
    ));
    for (k, axis) in ["d|X", "d|Y", "d|Z"].iter().enumerate() {
        let id = 700 + k as i64;
        objects.push(curve(id, [h0[k], h1[k]]));
        connections.push(n("C", vec![s("OP"), P::L(id), P::L(600), s(axis)], vec![]));
    }
    // −80° about the service's forward axis (+Z): about the file's −Y when Z is up.
    let (axis, angle) = if z_up { ("d|Y", 80.0) } else { ("d|Z", -80.0) };
    objects.push(curve_node(601, "R", Vec3::ZERO));
    connections.push(c("OO", 601, 501));
    connections.push(n(
        "C",
        vec![
            s("OP"),
            P::L(601),
            P::L(model_id(Joint::LeftArm)),
            s("Lcl Rotation"),
        ],
        vec![],
    ));
    objects.push(curve(710, [0.0, angle]));
    connections.push(n("C", vec![s("OP"), P::L(710), P::L(601), s(axis)], vec![]));
    vec![
        n(
            "FBXHeaderExtension",
            vec![],
            vec![
                n("FBXHeaderVersion", vec![P::I(1003)], vec![]),
                n("FBXVersion", vec![P::I(7400)], vec![]),
            ],
        ),
        settings,
        n("Objects", vec![], objects),
        n("Connections", vec![], connections),
    ]
}

/// The motion [`fbx_skeleton`] describes, checked on a clip read from any of its files.
fn check_fbx_clip(clip: &MotionClip, what: &str) {
    assert_eq!(clip.fps, 30.0, "{what}");
    assert_eq!(clip.len(), 31, "{what}");
    let skeleton = Skeleton::default();
    let poses = canonical(clip);
    let hips = skeleton.rest_pose().hips;
    for (f, pose) in poses.iter().enumerate() {
        let s = f as f32 / 30.0;
        let want = hips + vec3(0.5 * s, 0.0, 0.0);
        assert!(
            (pose.hips - want).length() < 1e-3,
            "{what} frame {f}: {}",
            pose.hips
        );
        let arm = Quat::from_rotation_z((-80.0 * s).to_radians());
        let e = angle(pose.rotations[Joint::LeftArm.index()], arm);
        assert!(e < 2e-3, "{what} frame {f}: left arm off by {e} rad");
        let e = angle(pose.rotations[Joint::RightArm.index()], Quat::IDENTITY);
        assert!(e < 1e-3, "{what} frame {f}: right arm off by {e} rad");
    }
    let head = clip.frames[0][clip.joint_names.iter().position(|n| n == "Head").unwrap()].0;
    assert!(head.y > 1.4, "{what}: the head at {head} is not up");
}

#[test]
fn fbx_skeletons_in_ascii_and_binary_any_units_and_axes() {
    for z_up in [false, true] {
        let doc = fbx_skeleton(z_up);
        for (kind, bytes) in [("ascii", ascii(&doc)), ("binary", binary(&doc))] {
            let what = format!("{kind}, z_up {z_up}");
            let clip = fbx_in::read("rig.fbx", &bytes).unwrap_or_else(|e| panic!("{what}: {e}"));
            check_fbx_clip(&clip, &what);
        }
    }
}

#[test]
fn bad_fbx_clips_name_the_node() {
    // A public sample with an animated mesh and no skeleton (its scale is non-uniform too).
    let cube = include_bytes!("../../tests/data/ufbx/cube_anim.fbx");
    let e = fbx_in::read("cube_anim.fbx", cube).unwrap_err();
    assert!(matches!(e.kind, Kind::NoSkin { .. }), "{e}");

    // No take.
    let mut doc = fbx_skeleton(false);
    let objects = &mut doc[2].children;
    objects.retain(|o| !o.name.starts_with("Animation"));
    let e = fbx_in::read("still.fbx", &ascii(&doc)).unwrap_err();
    assert!(matches!(e.kind, Kind::NoAnimation { .. }), "{e}");

    // A second skeleton: a bone with no bone above it.
    let mut doc = fbx_skeleton(false);
    doc[2].children.push(n(
        "Model",
        vec![P::L(9000), P::Name("Model", "Sword".into()), s("LimbNode")],
        vec![],
    ));
    doc[2].children.push(n(
        "NodeAttribute",
        vec![
            P::L(9001),
            P::Name("NodeAttribute", "Sword".into()),
            s("LimbNode"),
        ],
        vec![n("TypeFlags", vec![s("Skeleton")], vec![])],
    ));
    for (child, parent) in [(9001, 9000), (9000, 0)] {
        doc[3]
            .children
            .push(n("C", vec![s("OO"), P::L(child), P::L(parent)], vec![]));
    }
    let e = fbx_in::read("two.fbx", &binary(&doc)).unwrap_err();
    assert!(e.to_string().contains("'Hips' and 'Sword'"), "{e}");

    // Non-uniform scale on a bone.
    let mut doc = fbx_skeleton(false);
    let arm = 1 + 2 * Joint::LeftForeArm.index();
    doc[2].children[arm].children[1].children.push(prop(
        "Lcl Scaling",
        "Lcl Scaling",
        &[1.0, 1.0, 3.0],
    ));
    let e = fbx_in::read("scaled.fbx", &ascii(&doc)).unwrap_err();
    assert_eq!(e.node(), Some("LeftForeArm"), "{e}");

    // Truncated, in both encodings.
    let doc = fbx_skeleton(false);
    for (bytes, tail) in [(ascii(&doc), false), (binary(&doc), true)] {
        let mut cuts = vec![0, 10, bytes.len() / 2];
        if tail {
            cuts.push(bytes.len() - 20);
        }
        for cut in cuts {
            let e = fbx_in::read("cut.fbx", &bytes[..cut]).unwrap_err();
            assert!(e.to_string().starts_with("cut.fbx: "), "{e}");
        }
    }
}

#[test]
fn fbx_furniture_scenes_from_the_public_samples() {
    let opts = ImportOptions::default().with_label(Label::Chair);
    // Binary FBX 7.x from Blender: its default cube, 2 m on a side.
    let blender = include_bytes!("../../tests/data/ufbx/blender_default.fbx");
    assert_eq!(Format::sniff(blender), Some(Format::Fbx));
    let scene = load_bytes("blender_default.fbx", blender, Format::Fbx, &opts).unwrap();
    let (lo, hi) = scene.bounds().unwrap();
    let size = hi - lo;
    assert!(
        (size - Vec3::splat(2.0)).abs().max_element() < 1e-3,
        "{size}"
    );
    // ASCII FBX 7.7 from Maya, in centimetres: a 1 cm cube becomes 1 cm in metres.
    let maya = include_bytes!("../../tests/data/ufbx/cube_anim.fbx");
    assert_eq!(Format::sniff(maya), Some(Format::Fbx));
    let scene = load_bytes("cube_anim.fbx", maya, Format::Fbx, &opts).unwrap();
    assert_eq!(scene.meshes()[0].name, "pCube1");
    let (lo, hi) = scene.bounds().unwrap();
    assert!((hi - lo).max_element() < 0.05, "{}", hi - lo);
    // Without a label, the node is named.
    let e = load_bytes(
        "cube_anim.fbx",
        maya,
        Format::Fbx,
        &ImportOptions::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("pCube1"), "{e}");
    // Truncated: an error naming the file.
    let e = load_bytes("cut.fbx", &blender[..9000], Format::Fbx, &opts).unwrap_err();
    assert!(
        e.to_string().starts_with("cut.fbx: not a valid FBX file"),
        "{e}"
    );
}

/// `tests/data/fbx/rig_z_up.bin.fbx`, the REST tests' FBX clip (tests/server.rs), is what
/// [`fbx_skeleton`] writes as binary FBX with Z up; regenerate with
/// `IR_UPDATE_FBX=1 cargo test --lib committed_fbx_rig_is_the_writers`.
#[test]
fn committed_fbx_rig_is_the_writers() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/fbx/rig_z_up.bin.fbx");
    let bytes = binary(&fbx_skeleton(true));
    if std::env::var_os("IR_UPDATE_FBX").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &bytes).unwrap();
    }
    let on_disk = std::fs::read(&path).unwrap_or_default();
    assert!(
        on_disk == bytes,
        "{} is not what fbx_skeleton(true) writes: regenerate it",
        path.display()
    );
    check_fbx_clip(
        &fbx_in::read("rig_z_up.bin.fbx", &on_disk).unwrap(),
        "committed",
    );
}
