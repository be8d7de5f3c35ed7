//! Per-frame training features of a clip in its scene (docs/DATA.md "Files"), every one computed by
//! `sensing` — the code the server runs — so training and serving cannot drift.

use crate::infer::Condition;
use crate::scene::Scene;
use crate::scene::label::LABEL_COUNT;
use crate::sensing::contact::ContactLabels;
use crate::sensing::cylinder::{CYLINDER_LEN, Cylinder};
use crate::sensing::history::History;
use crate::sensing::iiw::Iiw;
use crate::sensing::keypose::{KEY_POSE_LEN, KeyPose};
use crate::sensing::rays::{InterFaceRays, RAY_COUNT};
use crate::sensing::root::Root;
use crate::sensing::voxel::{VOXEL_LEN, Voxel};
use crate::skeleton::EFFECTOR_COUNT;
use crate::synth::motion::perform::Clip;

pub use crate::sensing::root::VELOCITY_HISTORY;

/// Every stored tensor of one frame, flat and row-major.
#[derive(Clone, Debug)]
pub struct FrameFeatures {
    pub ray_pos: Vec<f32>,
    pub ray_label: [u8; RAY_COUNT],
    pub iiw: Vec<f32>,
    pub contact_body: [u8; EFFECTOR_COUNT],
    pub contact_furniture: [u8; EFFECTOR_COUNT],
    pub key_pose: [f32; KEY_POSE_LEN],
    /// p^key of the previous frame, seen from this frame's root (the first frame repeats itself).
    pub prev_key_pose: [f32; KEY_POSE_LEN],
    /// Oldest first; (dx, dz, dyaw) of R_{τ-9..τ} each relative to the frame before; zeros
    /// before the clip starts.
    pub root_vel_hist: [f32; VELOCITY_HISTORY * 3],
    pub voxel: Vec<f32>,
    pub cylinder: Vec<f32>,
}

/// Features of every frame of `clip` in `scene`: the network condition built by the session's
/// own setters ([`Condition`]), stored compactly, with the frame's targets (IIW, key pose).
pub fn clip_features(clip: &Clip, scene: &Scene) -> Vec<FrameFeatures> {
    let h = clip.skeleton.height;
    let mut rays = InterFaceRays::default();
    let mut iiw = Iiw::default();
    let mut voxel = Voxel::default();
    let mut cylinder = Cylinder::default();
    let mut condition = Condition::default();
    let mut history = History::default();
    let mut out = Vec::with_capacity(clip.len());
    for i in 0..clip.len() {
        let g = clip.global(i);
        let root = Root::from_pose(&g);
        rays.sense_into(scene, &root);
        let contacts = ContactLabels::sense(scene, &g, h);
        iiw.sense_into(&rays, &g, &root, &contacts, h);
        voxel.sense_into(scene, &root);
        cylinder.sense_into(scene, &root);
        let key = KeyPose::from_global(&g, &root);
        let prev_key = history.enter(&root, &key);
        condition.set_rays(&rays);
        condition.set_contacts(&contacts);
        condition.set_history(&prev_key, &history);
        out.push(FrameFeatures {
            ray_pos: condition.ray_pos.clone(),
            ray_label: one_hot_indices(&condition.ray_label_onehot),
            iiw: iiw.flat(),
            contact_body: condition.contact_body.map(|b| u8::from(b > 0.5)),
            contact_furniture: one_hot_indices(&condition.contact_furniture_onehot),
            key_pose: key.to_array(),
            prev_key_pose: condition.prev_key_pose,
            root_vel_hist: condition.root_vel_hist,
            voxel: voxel.values.to_vec(),
            cylinder: cylinder.values.to_vec(),
        });
        debug_assert_eq!(out.last().map(|f| f.voxel.len()), Some(VOXEL_LEN));
        debug_assert_eq!(out.last().map(|f| f.cylinder.len()), Some(CYLINDER_LEN));
        history.leave(root, key);
    }
    out
}

/// The label index of each one-hot group of `LABEL_COUNT` (the dataset stores indices; the
/// training package expands them again, docs/DATA.md "Files").
fn one_hot_indices<const N: usize>(one_hot: &[f32]) -> [u8; N] {
    let mut out = [0; N];
    for (o, group) in out.iter_mut().zip(one_hot.chunks_exact(LABEL_COUNT)) {
        *o = group.iter().position(|&v| v == 1.0).unwrap_or(0) as u8;
    }
    out
}
