//! Cylinder baseline sensor (paper Table 1; NSM's environment input, AI4Animation's
//! `CylinderMap(size 4, resolution 9, layers 9)`).
//!
//! **9 layers × 226 spheres = 2034 spheres of radius c·√2/2 ≈ 0.177 m**, c = 0.25 m, defined in the
//! root frame R and carried into the world with [`Root::to_world`]:
//! - layer y = 0..8 at height y·c (0 to 2 m);
//! - ring z = 0..8 at distance z·c from R's vertical axis (0 to 2 m), holding round(2πz)
//!   spheres: 0, 6, 13, 19, 25, 31, 38, 44, 50 (ring 0 is empty, as in AI4Animation);
//! - sphere x of a ring at yaw x/count·360° in R's frame, starting at R's forward (+Z) and turning
//!   toward +X (the same sense as the InterFaceRays directions).
//!
//! Index = layer·226 + (spheres of rings 1..z) + x: layer-major, then ring, then around the ring.
//!
//! Occupancy of a sphere = 1 − d/radius, with d the distance from its centre to the closest
//! *furniture* surface point, and 0 when no furniture surface is within the radius.
//!
//! **The ground does not count.** NSM senses its cylinder with the layer mask
//! `{Default, Interaction}`, which leaves out the `Ground` layer it uses for ground projection;
//! counting the floor would also saturate every layer-0 sphere (their centres lie on y = 0), so
//! the first layer would carry no information.

use super::root::Root;
use crate::scene::Scene;
use glam::Vec3;
use std::sync::LazyLock;

/// Layers of spheres (AI4Animation `layers`).
pub const CYLINDER_LAYERS: usize = 9;
/// Rings per layer including the empty ring 0 (AI4Animation `resolution`).
pub const CYLINDER_RINGS: usize = 9;
/// Spacing c between layers and between rings, metres: size / (resolution − 1) / 2 = 4 / 8 / 2.
pub const CYLINDER_SPACING: f32 = 0.25;
/// Sphere radius, metres: c·√2/2 (AI4Animation `Overlap = true`).
pub const CYLINDER_RADIUS: f32 = CYLINDER_SPACING * std::f32::consts::FRAC_1_SQRT_2;
/// Spheres per layer: Σ_{z=0..8} round(2πz) = 226.
pub const CYLINDER_SPHERES_PER_LAYER: usize = 226;
/// Values per frame: 9 × 226 = 2034.
pub const CYLINDER_LEN: usize = CYLINDER_LAYERS * CYLINDER_SPHERES_PER_LAYER;

/// Spheres on ring z: round(2πz).
pub fn ring_count(z: usize) -> usize {
    (std::f32::consts::TAU * z as f32).round() as usize
}

/// Index of the first sphere of ring `z` within a layer.
pub fn ring_start(z: usize) -> usize {
    (0..z).map(ring_count).sum()
}

/// Index of sphere `x` on ring `z` of layer `y`.
pub fn sphere_index(y: usize, z: usize, x: usize) -> usize {
    debug_assert!(x < ring_count(z));
    y * CYLINDER_SPHERES_PER_LAYER + ring_start(z) + x
}

/// Sphere centres in R's frame, in index order.
pub static CYLINDER_CENTRES: LazyLock<[Vec3; CYLINDER_LEN]> = LazyLock::new(|| {
    let mut c = [Vec3::ZERO; CYLINDER_LEN];
    let mut i = 0;
    for y in 0..CYLINDER_LAYERS {
        for z in 0..CYLINDER_RINGS {
            let count = ring_count(z);
            let d = z as f32 * CYLINDER_SPACING;
            for x in 0..count {
                let (s, co) = (std::f32::consts::TAU * x as f32 / count as f32).sin_cos();
                c[i] = Vec3::new(d * s, y as f32 * CYLINDER_SPACING, d * co);
                i += 1;
            }
        }
    }
    assert_eq!(i, CYLINDER_LEN);
    c
});

/// One frame of the cylinder sensor: 2034 occupancies in [0, 1], in index order.
#[derive(Clone, Debug, PartialEq)]
pub struct Cylinder {
    pub values: [f32; CYLINDER_LEN],
}

impl Default for Cylinder {
    fn default() -> Self {
        Cylinder {
            values: [0.0; CYLINDER_LEN],
        }
    }
}

impl Cylinder {
    /// Sense `scene` around `root`, overwriting this buffer (no allocation).
    pub fn sense_into(&mut self, scene: &Scene, root: &Root) {
        for (v, &local) in self.values.iter_mut().zip(CYLINDER_CENTRES.iter()) {
            let centre = root.to_world(local);
            *v = scene
                .closest_furniture_point(centre, CYLINDER_RADIUS)
                .map_or(0.0, |p| {
                    (1.0 - p.distance / CYLINDER_RADIUS).clamp(0.0, 1.0)
                });
        }
    }

    /// Convenience: a fresh buffer sensed once.
    pub fn sense(scene: &Scene, root: &Root) -> Cylinder {
        let mut c = Cylinder::default();
        c.sense_into(scene, root);
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Label, Mesh, SceneLimits};
    use glam::{Affine3A, Quat, vec3};

    #[test]
    fn counts_and_layout() {
        let counts: Vec<usize> = (0..CYLINDER_RINGS).map(ring_count).collect();
        assert_eq!(counts, [0, 6, 13, 19, 25, 31, 38, 44, 50]);
        assert_eq!(counts.iter().sum::<usize>(), CYLINDER_SPHERES_PER_LAYER);
        assert_eq!(CYLINDER_LEN, 2034);
        let c = &*CYLINDER_CENTRES;
        // First ring: 6 spheres at 0.25 m, the first straight ahead.
        assert!((c[0] - vec3(0.0, 0.0, 0.25)).length() < 1e-6);
        for centre in &c[0..6] {
            assert!((centre.length() - 0.25).abs() < 1e-6);
        }
        // Second sphere is 60° toward +X.
        assert!(c[1].x > 0.0);
        assert!((c[6].length() - 0.5).abs() < 1e-6);
        // Layer 1 starts one spacing up.
        let i = sphere_index(1, 1, 0);
        assert_eq!(i, 226);
        assert!((c[i] - vec3(0.0, 0.25, 0.25)).length() < 1e-6);
        // Last sphere: top layer, outer ring, just left of forward (toward −X).
        let last = c[CYLINDER_LEN - 1];
        assert!((last.y - 2.0).abs() < 1e-6 && (last.length_squared() - 8.0).abs() < 1e-4);
        assert!(last.x < 0.0 && last.z > 0.0);
        assert!((CYLINDER_RADIUS - 0.176_776_7).abs() < 1e-6);
    }

    /// A block whose top face (y = 0.5) passes through the sphere at layer 2, ring 2, forward.
    fn block() -> Mesh {
        Mesh::cuboid(
            "desk",
            Label::Desk,
            vec3(-0.3, 0.0, 0.3),
            vec3(0.3, 0.5, 0.7),
        )
    }

    #[test]
    fn box_occupies_nearby_spheres_only() {
        let scene = Scene::build("t", vec![block()], &SceneLimits::default()).unwrap();
        let c = Cylinder::sense(&scene, &Root::default());
        // Centre (0, 0.5, 0.5) lies on the top face.
        let on = sphere_index(2, 2, 0);
        assert!((CYLINDER_CENTRES[on] - vec3(0.0, 0.5, 0.5)).length() < 1e-6);
        assert!((c.values[on] - 1.0).abs() < 1e-5, "{}", c.values[on]);
        // One layer up the centre is 0.25 m above the face, beyond the radius.
        let above = sphere_index(3, 2, 0);
        assert_eq!(c.values[above], 0.0);
        // Far behind the root.
        let behind = sphere_index(2, 8, ring_count(8) / 2);
        assert_eq!(c.values[behind], 0.0);
        // Layer 0 is not saturated by the ground: only spheres near the block read > 0.
        let layer0 = &c.values[..CYLINDER_SPHERES_PER_LAYER];
        let occupied = layer0.iter().filter(|&&v| v > 0.0).count();
        assert!(occupied > 0 && occupied < 20, "{occupied}");
        assert!(c.values.iter().all(|v| (0.0..=1.0).contains(v)));
    }

    #[test]
    fn turning_the_root_is_turning_the_scene_back() {
        let yaw = 0.7;
        let at = vec3(0.4, 0.0, -0.2);
        let scene = Scene::build("t", vec![block()], &SceneLimits::default()).unwrap();
        // The same block seen from a root at `at` turned by `yaw`: move the block with the root.
        let moved = block().with_transform(Affine3A::from_rotation_translation(
            Quat::from_rotation_y(yaw),
            at,
        ));
        let moved = Scene::build("t", vec![moved], &SceneLimits::default()).unwrap();
        let a = Cylinder::sense(&scene, &Root::default());
        let b = Cylinder::sense(&moved, &Root::new(at.x, at.z, yaw));
        for (i, (x, y)) in a.values.iter().zip(&b.values).enumerate() {
            assert!((x - y).abs() < 1e-4, "sphere {i}: {x} vs {y}");
        }
        assert!(a.values.iter().any(|&v| v > 0.5));
        // Turning the root alone changes the pattern.
        let c = Cylinder::sense(&scene, &Root::new(0.0, 0.0, yaw));
        assert_ne!(a.values, c.values);
    }

    #[test]
    fn empty_scene_is_all_zero() {
        let c = Cylinder::sense(&Scene::empty(), &Root::new(1.0, 2.0, 0.3));
        assert!(c.values.iter().all(|&v| v == 0.0));
    }
}
