//! The key pose p^key (paper §3.2): 15 key joints × (position, up, forward), in a root frame.

use super::root::Root;
use crate::skeleton::{FRAME_DIM, GlobalPose, JointFrame, KEY_JOINTS};

/// Number of key joints (k = 15).
pub const KEY_JOINT_COUNT: usize = KEY_JOINTS.len();
/// Numbers in one key pose: 15 × 9.
pub const KEY_POSE_LEN: usize = KEY_JOINT_COUNT * FRAME_DIM;

/// p^key: the key joints' frames expressed in a root frame R.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct KeyPose {
    pub joints: [JointFrame; KEY_JOINT_COUNT],
}

impl KeyPose {
    /// Key joints of a world pose, seen from `root`.
    pub fn from_global(g: &GlobalPose, root: &Root) -> KeyPose {
        let inv = root.rotation().inverse();
        KeyPose {
            joints: KEY_JOINTS.map(|j| {
                let f = g.frame(j);
                JointFrame {
                    position: root.to_local(f.position),
                    up: inv * f.up,
                    forward: inv * f.forward,
                }
            }),
        }
    }

    /// The same key pose seen from another root: `self` is in `from`'s frame.
    pub fn reframe(&self, from: &Root, to: &Root) -> KeyPose {
        let rel = to.rotation().inverse() * from.rotation();
        KeyPose {
            joints: self.joints.map(|f| JointFrame {
                position: to.to_local(from.to_world(f.position)),
                up: rel * f.up,
                forward: rel * f.forward,
            }),
        }
    }

    /// Row-major [15 × 9].
    pub fn to_array(&self) -> [f32; KEY_POSE_LEN] {
        let mut out = [0.0; KEY_POSE_LEN];
        for (i, f) in self.joints.iter().enumerate() {
            out[i * FRAME_DIM..(i + 1) * FRAME_DIM].copy_from_slice(&f.to_array());
        }
        out
    }

    pub fn from_array(a: &[f32; KEY_POSE_LEN]) -> KeyPose {
        KeyPose {
            joints: std::array::from_fn(|i| {
                let mut f = [0.0; FRAME_DIM];
                f.copy_from_slice(&a[i * FRAME_DIM..(i + 1) * FRAME_DIM]);
                JointFrame::from_array(f)
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skeleton::Skeleton;
    use glam::{Quat, Vec3};

    #[test]
    fn key_pose_is_root_relative() {
        let s = Skeleton::default();
        let mut pose = s.rest_pose();
        pose.hips = Vec3::new(2.0, 0.95, -1.0);
        pose.rotations[0] = Quat::from_rotation_y(1.0);
        let g = s.forward(&pose);
        let root = Root::from_pose(&g);
        let k = KeyPose::from_global(&g, &root);
        // In its own root frame the hips sit straight above the origin and face +Z.
        assert!((k.joints[0].position - Vec3::new(0.0, 0.95, 0.0)).length() < 1e-5);
        assert!((k.joints[0].forward - Vec3::Z).length() < 1e-5);
        // Reframing into another root equals computing there directly.
        let other = Root::new(0.5, 0.3, -0.4);
        let a = k.reframe(&root, &other);
        let b = KeyPose::from_global(&g, &other);
        for (x, y) in a.to_array().iter().zip(b.to_array()) {
            assert!((x - y).abs() < 1e-5);
        }
        assert_eq!(KeyPose::from_array(&k.to_array()), k);
    }
}
