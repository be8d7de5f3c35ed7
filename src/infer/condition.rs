//! The network condition of one frame, and the one place it is filled from the sensors: the
//! dataset writer (`synth::features`) and `retarget::Session` both call these setters, so the
//! rows a model was trained on and the rows it is served are built the same way.

use super::ROOT_VEL_LEN;
use crate::scene::label::LABEL_COUNT;
use crate::sensing::contact::ContactLabels;
use crate::sensing::history::History;
use crate::sensing::keypose::{KEY_POSE_LEN, KeyPose};
use crate::sensing::rays::InterFaceRays;
use crate::skeleton::EFFECTOR_COUNT;

/// Raw inputs of one frame, exactly the decoders' ONNX inputs (flat, row-major, raw units: the
/// normalisation is inside the graphs).
#[derive(Clone, Debug)]
pub struct Condition {
    /// E^pos, 540 × 3, root frame.
    pub ray_pos: Vec<f32>,
    /// E^label one-hot, 540 × 6.
    pub ray_label_onehot: Vec<f32>,
    /// Baseline sensors, filled only when the loaded variant reads them (else empty).
    pub voxel: Vec<f32>,
    pub cylinder: Vec<f32>,
    pub contact_body: [f32; EFFECTOR_COUNT],
    pub contact_furniture_onehot: [f32; EFFECTOR_COUNT * LABEL_COUNT],
    /// The previous generated key pose, seen from this frame's root.
    pub prev_key_pose: [f32; KEY_POSE_LEN],
    pub root_vel_hist: [f32; ROOT_VEL_LEN],
    /// Latents; empty means z = 0 (the deterministic default).
    pub z_iiw: Vec<f32>,
    pub z_key: Vec<f32>,
}

impl Default for Condition {
    fn default() -> Self {
        Condition {
            ray_pos: Vec::new(),
            ray_label_onehot: Vec::new(),
            voxel: Vec::new(),
            cylinder: Vec::new(),
            contact_body: [0.0; EFFECTOR_COUNT],
            contact_furniture_onehot: [0.0; EFFECTOR_COUNT * LABEL_COUNT],
            prev_key_pose: [0.0; KEY_POSE_LEN],
            root_vel_hist: [0.0; ROOT_VEL_LEN],
            z_iiw: Vec::new(),
            z_key: Vec::new(),
        }
    }
}

impl Condition {
    /// Become a copy of `o`, in the buffers this one already has (`clone` would allocate new
    /// ones): a batched frame's row is refilled from its session each frame.
    pub fn copy_from(&mut self, o: &Condition) {
        let Condition {
            ray_pos,
            ray_label_onehot,
            voxel,
            cylinder,
            contact_body,
            contact_furniture_onehot,
            prev_key_pose,
            root_vel_hist,
            z_iiw,
            z_key,
        } = o;
        self.ray_pos.clone_from(ray_pos);
        self.ray_label_onehot.clone_from(ray_label_onehot);
        self.voxel.clone_from(voxel);
        self.cylinder.clone_from(cylinder);
        self.contact_body = *contact_body;
        self.contact_furniture_onehot = *contact_furniture_onehot;
        self.prev_key_pose = *prev_key_pose;
        self.root_vel_hist = *root_vel_hist;
        self.z_iiw.clone_from(z_iiw);
        self.z_key.clone_from(z_key);
    }

    /// E^pos and the E^label one-hot from the rays cast at this frame's root.
    pub fn set_rays(&mut self, rays: &InterFaceRays) {
        self.ray_pos.clear();
        self.ray_pos
            .extend(rays.points.iter().flat_map(|p| p.to_array()));
        self.ray_label_onehot.clear();
        self.ray_label_onehot
            .resize(rays.labels.len() * LABEL_COUNT, 0.0);
        for (i, l) in rays.labels.iter().enumerate() {
            self.ray_label_onehot[i * LABEL_COUNT + l.index()] = 1.0;
        }
    }

    /// c^b and the c^f one-hot.
    pub fn set_contacts(&mut self, c: &ContactLabels) {
        self.contact_body = c.body.map(|b| if b { 1.0 } else { 0.0 });
        self.contact_furniture_onehot = c.furniture_one_hot();
    }

    /// h: the previous key pose (already seen from this frame's root, as [`History::enter`]
    /// returns it) and the root velocities.
    pub fn set_history(&mut self, prev_key: &KeyPose, h: &History) {
        self.prev_key_pose = prev_key.to_array();
        self.root_vel_hist = h.velocities_flat();
    }
}
