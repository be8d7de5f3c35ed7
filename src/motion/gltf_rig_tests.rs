//! Retargeted motion on a glTF input's own character (`gltf_rig`): a user's file, written
//! here, comes back with its own joints, mesh, skin and material, playing the motion.

use super::anim_tests::{furniture, join_glb, motion, split_glb};
use super::gltf_rig::GltfRig;
use super::{gltf_in, gltf_out};
use crate::skeleton::{JOINT_COUNT, Joint, Pose, Skeleton};
use glam::{Affine3A, Mat4, Quat, Vec3, vec3};
use serde_json::{Value, json};

/// The byte offset of an accessor's data in the GLB buffer.
fn data_at(doc: &Value, accessor: usize) -> usize {
    let a = &doc["accessors"][accessor];
    let view = &doc["bufferViews"][a["bufferView"].as_u64().unwrap() as usize];
    (view["byteOffset"].as_u64().unwrap_or(0) + a["byteOffset"].as_u64().unwrap_or(0)) as usize
}

fn read_f32s(bin: &[u8], at: usize, n: usize) -> Vec<f32> {
    (0..n)
        .map(|i| f32::from_le_bytes(bin[at + 4 * i..at + 4 * i + 4].try_into().unwrap()))
        .collect()
}

fn write_f32s(bin: &mut [u8], at: usize, values: &[f32]) {
    for (i, v) in values.iter().enumerate() {
        bin[at + 4 * i..at + 4 * i + 4].copy_from_slice(&v.to_le_bytes());
    }
}

/// Append `values` as a new view and accessor; returns the accessor.
fn push_floats(
    doc: &mut Value,
    bin: &mut Vec<u8>,
    values: &[f32],
    ty: &str,
    count: usize,
) -> usize {
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let views = doc["bufferViews"].as_array_mut().unwrap();
    views.push(json!({ "buffer": 0, "byteOffset": bin.len(), "byteLength": 4 * values.len() }));
    let view = views.len() - 1;
    bin.extend(values.iter().flat_map(|v| v.to_le_bytes()));
    doc["buffers"][0]["byteLength"] = json!(bin.len());
    let accessors = doc["accessors"].as_array_mut().unwrap();
    accessors
        .push(json!({ "bufferView": view, "componentType": 5126, "count": count, "type": ty }));
    accessors.len() - 1
}

/// A user's character as a DCC tool exports it: `mixamorig:` joint names in centimetres under
/// an `Armature` node that scales them to metres and turns and moves them, a finger joint the
/// canonical skeleton lacks (animated), a material on the skinned mesh, and a `Lamp` that is no
/// part of the character. `poses` (of `skeleton`, 30 FPS) are its animation.
fn user_glb(skeleton: &Skeleton, poses: &[Pose]) -> Vec<u8> {
    let (mut doc, mut bin) = split_glb(&gltf_out::write_glb(skeleton, 30.0, poses, &[]).unwrap());
    // Nodes 0..25 are the joints in canonical order.
    let hand = Joint::LeftHand.index();
    assert_eq!(doc["nodes"][hand]["name"], "LeftHand");
    for j in 0..JOINT_COUNT {
        let node = &mut doc["nodes"][j];
        node["name"] = json!(format!("mixamorig:{}", node["name"].as_str().unwrap()));
        let t: Vec<f32> = serde_json::from_value(node["translation"].clone()).unwrap();
        node["translation"] = json!(t.iter().map(|v| v * 100.0).collect::<Vec<_>>());
    }
    // The hips' keys in centimetres too (sampler 0 is the hips' translation).
    let out = doc["animations"][0]["samplers"][0]["output"]
        .as_u64()
        .unwrap() as usize;
    let (at, n) = (data_at(&doc, out), 3 * poses.len());
    let cm: Vec<f32> = read_f32s(&bin, at, n).iter().map(|v| v * 100.0).collect();
    write_f32s(&mut bin, at, &cm);

    // The finger: half the hand's bone on from it, turning about its own Z.
    let finger = doc["nodes"].as_array().unwrap().len();
    let hand_t: Vec<f32> =
        serde_json::from_value(doc["nodes"][hand]["translation"].clone()).unwrap();
    let finger_t = Vec3::from_slice(&hand_t) * 0.5;
    let mut children = doc["nodes"][hand]["children"]
        .as_array()
        .cloned()
        .unwrap_or_default();
    children.push(json!(finger));
    doc["nodes"][hand]["children"] = json!(children);
    let nodes = doc["nodes"].as_array_mut().unwrap();
    nodes.push(json!({ "name": "mixamorig:LeftHandIndex1", "translation": finger_t.to_array() }));
    let armature = nodes.len();
    let a_rt =
        Affine3A::from_rotation_translation(Quat::from_rotation_y(0.4), vec3(0.3, 0.0, -0.2));
    let (_, a_r, a_t) = a_rt.to_scale_rotation_translation();
    nodes.push(json!({
        "name": "Armature", "children": [0], "translation": a_t.to_array(),
        "rotation": a_r.to_array(), "scale": [0.01, 0.01, 0.01],
    }));
    nodes.push(json!({ "name": "Lamp", "translation": [2.0, 3.0, 0.0] }));
    let roots = doc["scenes"][0]["nodes"].as_array_mut().unwrap();
    roots.retain(|r| r != 0);
    roots.extend([json!(armature), json!(armature + 1)]);

    // Inverse bind matrices of the moved, scaled joints: S(100) · IBM · A⁻¹, and the finger's.
    let skin_ibm = doc["skins"][0]["inverseBindMatrices"].as_u64().unwrap() as usize;
    let old = read_f32s(&bin, data_at(&doc, skin_ibm), 16 * JOINT_COUNT);
    let mut ibms: Vec<Mat4> = old
        .chunks_exact(16)
        .map(|m| {
            Mat4::from_scale(Vec3::splat(100.0))
                * Mat4::from_cols_slice(m)
                * Mat4::from(a_rt.inverse())
        })
        .collect();
    ibms.push(Mat4::from_translation(-finger_t) * ibms[hand]);
    let flat: Vec<f32> = ibms.iter().flat_map(|m| m.to_cols_array()).collect();
    let ibm = push_floats(&mut doc, &mut bin, &flat, "MAT4", ibms.len());
    doc["skins"][0]["inverseBindMatrices"] = json!(ibm);
    doc["skins"][0]["joints"]
        .as_array_mut()
        .unwrap()
        .push(json!(finger));
    doc["skins"][0]["skeleton"] = json!(0);

    // The finger's own animation, on the clip's key times.
    let times = doc["animations"][0]["samplers"][0]["input"].clone();
    let curl: Vec<f32> = (0..poses.len())
        .flat_map(|f| Quat::from_rotation_z(0.5 * (f as f32 * 0.2).sin()).to_array())
        .collect();
    let curl = push_floats(&mut doc, &mut bin, &curl, "VEC4", poses.len());
    let anim = &mut doc["animations"][0];
    let s = anim["samplers"].as_array().unwrap().len();
    anim["samplers"]
        .as_array_mut()
        .unwrap()
        .push(json!({ "input": times, "output": curl, "interpolation": "LINEAR" }));
    anim["channels"]
        .as_array_mut()
        .unwrap()
        .push(json!({ "sampler": s, "target": { "node": finger, "path": "rotation" } }));

    doc["materials"] = json!([{
        "name": "Skin", "pbrMetallicRoughness": { "baseColorFactor": [0.8, 0.6, 0.5, 1.0] },
    }]);
    doc["meshes"][0]["primitives"][0]["material"] = json!(0);
    join_glb(&doc, &bin)
}

fn json_of(glb: &[u8]) -> Value {
    split_glb(glb).0
}

fn count(doc: &Value, key: &str) -> usize {
    doc[key].as_array().map_or(0, Vec::len)
}

/// Every joint of `got` within `tol` metres of `want`'s, frame by frame.
fn same_motion(want: &super::clip::MotionClip, got: &super::clip::MotionClip, tol: f32) {
    assert_eq!(got.joint_names, want.joint_names);
    assert_eq!(got.parents, want.parents);
    assert_eq!(got.len(), want.len());
    for (f, (a, b)) in want.frames.iter().zip(&got.frames).enumerate() {
        for (j, (p, q)) in a.iter().zip(b).enumerate() {
            let d = p.0.distance(q.0);
            assert!(d < tol, "frame {f}, {}: {d} m", want.joint_names[j]);
        }
    }
}

/// The input's own rig written back with the input's own motion reads back as the input.
#[test]
fn own_character_written_back_reads_back_as_the_input() {
    let skeleton = Skeleton::new(1.7);
    let input = user_glb(&skeleton, &motion(&skeleton, 20));
    let (clip, nodes) = gltf_in::read_rig("user.glb", &input).unwrap();
    assert_eq!(clip.joint_names.len(), JOINT_COUNT + 1);
    let map = clip.joint_map(&Default::default()).unwrap();
    let rig = GltfRig::new("user.glb", &input, &clip, nodes, &map).unwrap();
    let out = rig
        .write_glb(&clip.to_canonical(&map), clip.fps, &furniture())
        .unwrap();
    let back = gltf_in::read("out.glb", &out).unwrap();
    assert_eq!(back.fps, clip.fps);
    same_motion(&clip, &back, 1e-4);

    // The user's mesh, skin, material and nodes are there, with the furniture and without the
    // lamp; one animation.
    let (a, b) = (json_of(&input), json_of(&out));
    assert_eq!(count(&b, "meshes"), count(&a, "meshes") + 1);
    assert_eq!(count(&b, "skins"), 1);
    assert_eq!(b["skins"][0]["joints"], a["skins"][0]["joints"]);
    assert_eq!(b["materials"], a["materials"]);
    assert_eq!(count(&b, "animations"), 1);
    let scene: Vec<String> = b["scenes"][0]["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| {
            b["nodes"][n.as_u64().unwrap() as usize]["name"]
                .as_str()
                .unwrap()
                .to_string()
        })
        .collect();
    assert_eq!(scene, ["Character", "Armature", "chair"]);
    assert_eq!(b["nodes"][JOINT_COUNT]["mesh"], 0);
    assert_eq!(b["nodes"][JOINT_COUNT]["skin"], 0);
}

/// A texture file beside the input cannot travel in the answer: refused, naming the image.
#[test]
fn an_external_texture_is_refused_naming_the_image() {
    let skeleton = Skeleton::new(1.7);
    let (mut doc, bin) = split_glb(&user_glb(&skeleton, &motion(&skeleton, 3)));
    doc["images"] = json!([{ "name": "skin_diffuse", "uri": "textures/skin.png" }]);
    let input = join_glb(&doc, &bin);
    let (clip, nodes) = gltf_in::read_rig("user.glb", &input).unwrap();
    let map = clip.joint_map(&Default::default()).unwrap();
    let rig = GltfRig::new("user.glb", &input, &clip, nodes, &map).unwrap();
    let e = rig
        .write_glb(&clip.to_canonical(&map), clip.fps, &[])
        .unwrap_err();
    let text = e.to_string();
    assert!(
        text.starts_with(
            "user.glb: image 0 'skin_diffuse': its texture is the file 'textures/skin.png'"
        ),
        "{text}"
    );
}

/// Retargeted onto its own scene by the shipped models, a user's clip comes back as itself on
/// its own joints (the faithful method's identity, docs/EVAL.md).
#[test]
fn own_scene_retarget_of_a_user_glb_is_the_input() {
    use crate::synth::furniture::{LayoutKind, Split};
    let s = crate::synth::sample::sample_clip(LayoutKind::Chair, Split::Train, 11).unwrap();
    let skeleton = s.clip.skeleton;
    let poses: Vec<Pose> = s.clip.poses.iter().step_by(3).take(40).copied().collect();
    let input = user_glb(&skeleton, &poses);
    let (clip, nodes) = gltf_in::read_rig("user.glb", &input).unwrap();
    let map = clip.joint_map(&Default::default()).unwrap();
    let rig = GltfRig::new("user.glb", &input, &clip, nodes, &map).unwrap();
    // The Armature moves the character off the synthesised seat: on its own scene, the clip
    // is still its own answer.
    let scene = std::sync::Arc::new(s.scene);
    let cfg = crate::retarget::SessionOptions {
        height: Some(skeleton.height),
        fps: Some(clip.fps),
        ..Default::default()
    }
    .build(scene.clone(), scene.clone())
    .unwrap();
    let out = crate::retarget::retarget_clip(
        cfg,
        &clip.to_canonical_poses(&map),
        crate::retarget::tests::shipped_models(),
        |_, _| {},
    )
    .unwrap();
    let globals: Vec<_> = out.iter().map(|o| o.global).collect();
    let glb = rig.write_glb(&globals, clip.fps, scene.meshes()).unwrap();
    let back = gltf_in::read("out.glb", &glb).unwrap();
    same_motion(&clip, &back, 1e-3);
    if let Some(dir) = std::env::var_os("IR_GLTF_RIG_OUT") {
        std::fs::write(std::path::Path::new(&dir).join("user.glb"), &input).unwrap();
        std::fs::write(std::path::Path::new(&dir).join("user-retargeted.glb"), &glb).unwrap();
    }
}
