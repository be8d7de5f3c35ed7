//! Voxel baseline sensor (paper Table 1; SAMP / NSM's cuboid geometry input, AI4Animation's
//! `CuboidMap(8, 8, 8)`).
//!
//! **8 × 8 × 8 = 512 cubic cells of 0.25 m** filling a 2 m cube in the root frame R: x, z ∈ [−1, 1]
//! (centred on the root horizontally), y ∈ [0, 2] (from the ground up). Each cell reports its
//! centre in R's frame and an occupancy: 512 × (x, y, z, occ) = 2048 values.
//!
//! Index of cell (ix, iy, iz) = (iy·8 + ix)·8 + iz (y-major, then x, then z, as AI4Animation's
//! `CuboidMap`); its values sit at 4·index .. 4·index + 4. +X is R's left (glTF), +Z its forward.
//!
//! Occupancy = clamp(1 − d/r, 0, 1), with d the distance from the cell centre to the closest
//! *furniture* surface point and r = 0.25·√3/2 ≈ 0.217 m the cell's half-diagonal. It is > 0
//! exactly when a surface comes within the cell's circumscribed sphere (so every surface crossing
//! the cell counts) and 1 when a surface passes through the centre. This is the closest-point
//! occupancy of `CuboidMap` (1 − d/range) made rotation-invariant by using a sphere instead of the
//! cell box. It measures *surface* occupancy: a cell deep inside a solid thicker than 2r, with no
//! surface within r, reads 0 — the same as for a non-convex mesh collider in Unity, and harmless
//! for furniture made of boards a few centimetres thick.
//!
//! **The ground does not count**: SAMP/NSM sense the interaction geometry only (`Interaction`
//! layer), and counting it would saturate the bottom layer (its centres are 0.125 m above y = 0).

use super::root::Root;
use crate::scene::Scene;
use glam::Vec3;
use std::sync::LazyLock;

/// Cells per axis.
pub const VOXEL_RES: usize = 8;
/// Edge of the sensed cube, metres.
pub const VOXEL_SIZE: f32 = 2.0;
/// Edge of one cell, metres: 0.25.
pub const VOXEL_CELL: f32 = VOXEL_SIZE / VOXEL_RES as f32;
/// Cells: 512.
pub const VOXEL_CELLS: usize = VOXEL_RES * VOXEL_RES * VOXEL_RES;
/// Values per cell: centre x, y, z (R's frame) and occupancy.
pub const VOXEL_STRIDE: usize = 4;
/// Values per frame: 2048.
pub const VOXEL_LEN: usize = VOXEL_CELLS * VOXEL_STRIDE;
/// Occupancy falloff radius: the cell's half-diagonal, 0.25·√3/2 m.
pub const VOXEL_RADIUS: f32 = VOXEL_CELL * 0.866_025_4;

/// Index of cell (ix, iy, iz).
pub const fn cell_index(ix: usize, iy: usize, iz: usize) -> usize {
    (iy * VOXEL_RES + ix) * VOXEL_RES + iz
}

/// Cell centres in R's frame, in index order.
pub static VOXEL_CENTRES: LazyLock<[Vec3; VOXEL_CELLS]> = LazyLock::new(|| {
    let mut c = [Vec3::ZERO; VOXEL_CELLS];
    let at = |i: usize| (i as f32 + 0.5) * VOXEL_CELL;
    for iy in 0..VOXEL_RES {
        for ix in 0..VOXEL_RES {
            for iz in 0..VOXEL_RES {
                c[cell_index(ix, iy, iz)] =
                    Vec3::new(at(ix) - VOXEL_SIZE / 2.0, at(iy), at(iz) - VOXEL_SIZE / 2.0);
            }
        }
    }
    c
});

/// One frame of the voxel sensor: 512 × (x, y, z, occupancy), in index order.
#[derive(Clone, Debug, PartialEq)]
pub struct Voxel {
    pub values: [f32; VOXEL_LEN],
}

impl Default for Voxel {
    /// Cell centres filled in, occupancies 0.
    fn default() -> Self {
        let mut values = [0.0; VOXEL_LEN];
        for (cell, c) in values
            .chunks_exact_mut(VOXEL_STRIDE)
            .zip(VOXEL_CENTRES.iter())
        {
            cell[..3].copy_from_slice(&c.to_array());
        }
        Voxel { values }
    }
}

impl Voxel {
    /// Occupancy of cell `i`.
    pub fn occupancy(&self, i: usize) -> f32 {
        self.values[i * VOXEL_STRIDE + 3]
    }

    /// Sense `scene` around `root`, overwriting this buffer (no allocation).
    pub fn sense_into(&mut self, scene: &Scene, root: &Root) {
        for (cell, &local) in self
            .values
            .chunks_exact_mut(VOXEL_STRIDE)
            .zip(VOXEL_CENTRES.iter())
        {
            let centre = root.to_world(local);
            let occ = scene
                .closest_furniture_point(centre, VOXEL_RADIUS)
                .map_or(0.0, |p| (1.0 - p.distance / VOXEL_RADIUS).clamp(0.0, 1.0));
            cell.copy_from_slice(&[local.x, local.y, local.z, occ]);
        }
    }

    /// Convenience: a fresh buffer sensed once.
    pub fn sense(scene: &Scene, root: &Root) -> Voxel {
        let mut v = Voxel::default();
        v.sense_into(scene, root);
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Label, Mesh, SceneLimits};
    use glam::{Affine3A, Quat, vec3};

    #[test]
    fn layout() {
        assert_eq!(VOXEL_LEN, 2048);
        let v = Voxel::default();
        // First cell: lowest layer, −x, −z corner.
        assert_eq!(&v.values[..4], &[-0.875, 0.125, -0.875, 0.0]);
        // z runs fastest, then x, then y.
        assert_eq!(VOXEL_CENTRES[1], vec3(-0.875, 0.125, -0.625));
        assert_eq!(VOXEL_CENTRES[8], vec3(-0.625, 0.125, -0.875));
        assert_eq!(VOXEL_CENTRES[64], vec3(-0.875, 0.375, -0.875));
        assert_eq!(VOXEL_CENTRES[VOXEL_CELLS - 1], vec3(0.875, 1.875, 0.875));
    }

    /// A block whose top face (y = 0.625) passes through the centre of cell (4, 2, 5) at
    /// (0.125, 0.625, 0.375).
    fn block() -> Mesh {
        Mesh::cuboid(
            "chair",
            Label::Chair,
            vec3(-0.2, 0.0, 0.2),
            vec3(0.4, 0.625, 0.6),
        )
    }

    #[test]
    fn box_occupies_nearby_cells_only() {
        let scene = Scene::build("t", vec![block()], &SceneLimits::default()).unwrap();
        let v = Voxel::sense(&scene, &Root::default());
        let on = cell_index(4, 2, 5);
        assert_eq!(VOXEL_CENTRES[on], vec3(0.125, 0.625, 0.375));
        assert!((v.occupancy(on) - 1.0).abs() < 1e-5);
        // Two layers up, 0.5 m above the face.
        assert_eq!(v.occupancy(cell_index(4, 4, 5)), 0.0);
        // Far corner behind the root.
        assert_eq!(v.occupancy(cell_index(0, 0, 0)), 0.0);
        // Bottom layer far from the block: the ground does not count.
        assert_eq!(v.occupancy(cell_index(7, 0, 0)), 0.0);
        // Centres are reported in R's frame whatever the scene.
        assert_eq!(&v.values[..3], &[-0.875, 0.125, -0.875]);
        assert!((0..VOXEL_CELLS).all(|i| (0.0..=1.0).contains(&v.occupancy(i))));
    }

    #[test]
    fn turning_the_root_is_turning_the_scene_back() {
        let yaw = -1.1;
        let at = vec3(-0.3, 0.0, 0.8);
        let scene = Scene::build("t", vec![block()], &SceneLimits::default()).unwrap();
        let moved = block().with_transform(Affine3A::from_rotation_translation(
            Quat::from_rotation_y(yaw),
            at,
        ));
        let moved = Scene::build("t", vec![moved], &SceneLimits::default()).unwrap();
        let a = Voxel::sense(&scene, &Root::default());
        let b = Voxel::sense(&moved, &Root::new(at.x, at.z, yaw));
        for (i, (x, y)) in a.values.iter().zip(&b.values).enumerate() {
            assert!((x - y).abs() < 1e-4, "value {i}: {x} vs {y}");
        }
        let c = Voxel::sense(&scene, &Root::new(0.0, 0.0, yaw));
        assert_ne!(a.values, c.values);
    }

    #[test]
    fn empty_scene_is_all_zero() {
        let v = Voxel::sense(&Scene::empty(), &Root::new(1.0, 2.0, 0.3));
        assert!((0..VOXEL_CELLS).all(|i| v.occupancy(i) == 0.0));
        assert_eq!(v, Voxel::default());
    }
}
