//! Interaction Intensity Weights (paper Eq. 3, §3.2): per ray point a and effector i, the mean
//! over i's indicator joints of a distance falloff; hands and feet are masked by their contact.

use super::contact::ContactLabels;
use super::rays::{InterFaceRays, RAY_COUNT};
use super::root::Root;
use crate::scene::Label;
use crate::skeleton::{EFFECTOR_COUNT, Effector, GlobalPose};

/// l_b of Eq. 3: closer than this, full weight (metres).
pub const LOWER_BOUND: f32 = 0.1;
/// u_b of Eq. 3 as a fraction of character height (h/4).
pub const UPPER_BOUND_PER_HEIGHT: f32 = 0.25;

/// Eq. 3: w = 1 if d < l_b; 0 if d > l_b + u_b; else (l_b + u_b) / (d + u_b).
#[inline]
pub fn weight(d: f32, upper_bound: f32) -> f32 {
    if d < LOWER_BOUND {
        1.0
    } else if d > LOWER_BOUND + upper_bound {
        0.0
    } else {
        (LOWER_BOUND + upper_bound) / (d + upper_bound)
    }
}

/// E^IIW: 540 × 6 weights in [0, 1], effector columns in `Effector` order.
#[derive(Clone, Debug, PartialEq)]
pub struct Iiw {
    pub w: [[f32; EFFECTOR_COUNT]; RAY_COUNT],
}

impl Default for Iiw {
    fn default() -> Self {
        Iiw {
            w: [[0.0; EFFECTOR_COUNT]; RAY_COUNT],
        }
    }
}

impl Iiw {
    /// Compute E^IIW in place from the frame's rays, pose, root and contacts. A hand or foot
    /// column is zero where the effector is not in contact or the ray hit a different label.
    pub fn sense_into(
        &mut self,
        rays: &InterFaceRays,
        pose: &GlobalPose,
        root: &Root,
        contacts: &ContactLabels,
        height: f32,
    ) {
        let ub = UPPER_BOUND_PER_HEIGHT * height;
        // Indicator joints in R's frame, where the ray points live.
        let mut joints = [[glam::Vec3::ZERO; 3]; EFFECTOR_COUNT];
        for e in Effector::ALL {
            for (slot, j) in joints[e.index()].iter_mut().zip(e.joints()) {
                *slot = root.to_local(pose.position(*j));
            }
        }
        for (a, row) in self.w.iter_mut().enumerate() {
            let p = rays.points[a];
            let label = rays.labels[a];
            for e in Effector::ALL {
                let i = e.index();
                let masked = e.is_masked() && (!contacts.body[i] || label != contacts.furniture[i]);
                // A miss sits at MISS_POINT, metres beyond l_b + u_b: its weight is 0 anyway.
                row[i] = if masked || label == Label::Null {
                    0.0
                } else {
                    let js = &joints[i][..e.joints().len()];
                    js.iter().map(|&j| weight(p.distance(j), ub)).sum::<f32>() / js.len() as f32
                };
            }
        }
    }

    pub fn sense(
        rays: &InterFaceRays,
        pose: &GlobalPose,
        root: &Root,
        contacts: &ContactLabels,
        height: f32,
    ) -> Iiw {
        let mut w = Iiw::default();
        w.sense_into(rays, pose, root, contacts, height);
        w
    }

    /// Row-major [540 × 6].
    pub fn flat(&self) -> Vec<f32> {
        self.w.iter().flatten().copied().collect()
    }
}

#[cfg(test)]
mod tests;
