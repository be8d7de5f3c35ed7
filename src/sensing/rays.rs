//! InterFaceRays (paper §3.1, Fig. 3): 540 rays cast from the root R each frame.
//!
//! - 140 vertical rays: 20 directions × 7 radii, dropped from y = 100 m straight down.
//!   Index = dir·7 + j.
//! - 400 horizontal rays: 20 directions × 20 heights, from the root's vertical axis outward.
//!   Index = 140 + dir·20 + k.
//!
//! Direction `d` is at yaw d·18° in R's frame; direction 0 is R's forward (+Z). Hits are stored in
//! R's frame; a ray that hits nothing reports `MISS_POINT` with label `null`.

use super::root::Root;
use crate::scene::{Label, Scene};
use glam::Vec3;
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

/// Version of the feature layout shared with datasets and ONNX metadata. Bump on any change to
/// the ray pattern, index order, label order or tensor shapes.
pub const LAYOUT_VERSION: u32 = 1;
/// Directions around the vertical axis (18° apart).
pub const DIRECTIONS: usize = 20;
/// Radii of the vertical rays per direction.
pub const RADII: usize = 7;
/// Heights of the horizontal rays per direction.
pub const HEIGHTS: usize = 20;
/// Vertical rays: 140.
pub const VERTICAL_RAYS: usize = DIRECTIONS * RADII;
/// Horizontal rays: 400.
pub const HORIZONTAL_RAYS: usize = DIRECTIONS * HEIGHTS;
/// n = 540 (paper §3.1).
pub const RAY_COUNT: usize = VERTICAL_RAYS + HORIZONTAL_RAYS;
/// Outer radius of the vertical-ray disc, metres: r_j = MAX_RADIUS·(j+1)/RADII.
pub const MAX_RADIUS: f32 = 1.0;
/// Top of the horizontal-ray cylinder, metres: y_k = MAX_HEIGHT·(k+1)/HEIGHTS.
pub const MAX_HEIGHT: f32 = 2.5;
/// Height the vertical rays start from, metres.
pub const VERTICAL_START_Y: f32 = 100.0;
/// Root-frame point reported for a ray that hits nothing (paper: "maximum collision distance").
pub const MISS_POINT: Vec3 = Vec3::splat(10.0);

/// The ray pattern's parameters, as written into dataset manifests and ONNX metadata.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RayPatternParams {
    pub layout_version: u32,
    pub directions: usize,
    pub radii: usize,
    pub heights: usize,
    pub max_radius: f32,
    pub max_height: f32,
    pub vertical_start_y: f32,
    pub miss_point: [f32; 3],
}

pub const PATTERN: RayPatternParams = RayPatternParams {
    layout_version: LAYOUT_VERSION,
    directions: DIRECTIONS,
    radii: RADII,
    heights: HEIGHTS,
    max_radius: MAX_RADIUS,
    max_height: MAX_HEIGHT,
    vertical_start_y: VERTICAL_START_Y,
    miss_point: [10.0, 10.0, 10.0],
};

/// One ray in R's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalRay {
    pub origin: Vec3,
    pub dir: Vec3,
}

/// The 540 rays in R's frame, computed once.
pub static LOCAL_RAYS: LazyLock<[LocalRay; RAY_COUNT]> = LazyLock::new(|| {
    let mut rays = [LocalRay {
        origin: Vec3::ZERO,
        dir: Vec3::NEG_Y,
    }; RAY_COUNT];
    for d in 0..DIRECTIONS {
        let (s, c) = (d as f32 * std::f32::consts::TAU / DIRECTIONS as f32).sin_cos();
        let out = Vec3::new(s, 0.0, c);
        for j in 0..RADII {
            let r = MAX_RADIUS * (j + 1) as f32 / RADII as f32;
            rays[vertical_index(d, j)] = LocalRay {
                origin: out * r + Vec3::Y * VERTICAL_START_Y,
                dir: Vec3::NEG_Y,
            };
        }
        for k in 0..HEIGHTS {
            let y = MAX_HEIGHT * (k + 1) as f32 / HEIGHTS as f32;
            rays[horizontal_index(d, k)] = LocalRay {
                origin: Vec3::new(0.0, y, 0.0),
                dir: out,
            };
        }
    }
    rays
});

/// Index of vertical ray (direction d, radius j).
pub const fn vertical_index(d: usize, j: usize) -> usize {
    d * RADII + j
}

/// Index of horizontal ray (direction d, height k).
pub const fn horizontal_index(d: usize, k: usize) -> usize {
    VERTICAL_RAYS + d * HEIGHTS + k
}

/// E^pos and E^label of one frame: ray hit points in R's frame and what they hit.
#[derive(Clone, Debug, PartialEq)]
pub struct InterFaceRays {
    pub points: [Vec3; RAY_COUNT],
    pub labels: [Label; RAY_COUNT],
}

impl Default for InterFaceRays {
    fn default() -> Self {
        InterFaceRays {
            points: [MISS_POINT; RAY_COUNT],
            labels: [Label::Null; RAY_COUNT],
        }
    }
}

impl InterFaceRays {
    /// Cast all 540 rays on `scene` from `root`, overwriting this buffer (no allocation).
    pub fn sense_into(&mut self, scene: &Scene, root: &Root) {
        // Only the 20 directions need rotating: vertical rays go straight down (exactly, so the
        // scene answers them from its column grid) from points along those directions, and
        // horizontal rays start on the root's vertical axis. A hit in R's frame is the local
        // ray's origin + t · direction, so no hit is rotated back either.
        let rot = root.rotation();
        let local = &*LOCAL_RAYS;
        let world: [Vec3; DIRECTIONS] =
            std::array::from_fn(|d| rot * local[horizontal_index(d, 0)].dir);
        let mut set = |i: usize, hit: Option<crate::scene::RayHit>, l: &LocalRay| match hit {
            Some(h) => {
                self.points[i] = l.origin + l.dir * h.t;
                self.labels[i] = h.label;
            }
            None => {
                self.points[i] = MISS_POINT;
                self.labels[i] = Label::Null;
            }
        };
        for (d, w) in world.iter().enumerate() {
            for j in 0..RADII {
                let i = vertical_index(d, j);
                let l = &local[i];
                let r = MAX_RADIUS * (j + 1) as f32 / RADII as f32;
                let origin = root.position + *w * r + Vec3::Y * VERTICAL_START_Y;
                set(i, scene.cast_ray(origin, Vec3::NEG_Y), l);
            }
        }
        for (d, w) in world.iter().enumerate() {
            for k in 0..HEIGHTS {
                let i = horizontal_index(d, k);
                let l = &local[i];
                set(
                    i,
                    scene.cast_ray(root.position + Vec3::Y * l.origin.y, *w),
                    l,
                );
            }
        }
    }

    /// Convenience: a fresh buffer cast once.
    pub fn sense(scene: &Scene, root: &Root) -> InterFaceRays {
        let mut r = InterFaceRays::default();
        r.sense_into(scene, root);
        r
    }

    pub fn is_hit(&self, i: usize) -> bool {
        self.labels[i] != Label::Null
    }

    /// E^pos flattened row-major [540 × 3].
    pub fn pos_flat(&self) -> Vec<f32> {
        self.points.iter().flat_map(|p| p.to_array()).collect()
    }

    /// E^label as label indices, one per ray (540).
    pub fn label_indices(&self) -> [u8; RAY_COUNT] {
        self.labels.map(|l| l as u8)
    }
}

#[cfg(test)]
mod tests;
