//! Closed primitives beyond `Mesh::push_box`: oriented boxes and upright cylinders. Triangles
//! are counter-clockwise seen from outside, like `push_box`.

use crate::scene::Mesh;
use glam::Vec3;

// Corner i has bit0 = u, bit1 = v, bit2 = n (as in `Mesh::push_box`).
use crate::scene::mesh::BOX_FACES;

pub(super) trait MeshShapes {
    /// A box centred at `center` with edges along the orthonormal, right-handed `axes`
    /// (`axes[0] × axes[1] = axes[2]`) and half extents `half` along them.
    fn push_oriented_box(&mut self, center: Vec3, axes: [Vec3; 3], half: Vec3);

    /// An upright (Y) cylinder standing on `base`, capped at both ends, with `segments` sides.
    fn push_cylinder(&mut self, base: Vec3, radius: f32, height: f32, segments: u32);
}

impl MeshShapes for Mesh {
    fn push_oriented_box(&mut self, center: Vec3, axes: [Vec3; 3], half: Vec3) {
        debug_assert!(
            axes[0].cross(axes[1]).dot(axes[2]) > 0.99,
            "axes must be right-handed"
        );
        let base = self.positions.len() as u32;
        let [u, v, n] = [axes[0] * half.x, axes[1] * half.y, axes[2] * half.z];
        for i in 0..8u32 {
            let s = |bit: u32| if i & bit == 0 { -1.0 } else { 1.0 };
            self.positions.push(center + u * s(1) + v * s(2) + n * s(4));
        }
        for [a, b, c, d] in BOX_FACES {
            self.triangles.push([base + a, base + b, base + c]);
            self.triangles.push([base + a, base + c, base + d]);
        }
    }

    fn push_cylinder(&mut self, base: Vec3, radius: f32, height: f32, segments: u32) {
        let first = self.positions.len() as u32;
        let n = segments.max(3);
        for ring in 0..2 {
            let y = base.y + ring as f32 * height;
            for i in 0..n {
                let a = std::f32::consts::TAU * i as f32 / n as f32;
                self.positions.push(Vec3::new(
                    base.x + radius * a.cos(),
                    y,
                    base.z + radius * a.sin(),
                ));
            }
        }
        let (bottom_c, top_c) = (first + 2 * n, first + 2 * n + 1);
        self.positions.push(base);
        self.positions.push(base + Vec3::Y * height);
        for i in 0..n {
            let j = (i + 1) % n;
            let (b0, b1, t0, t1) = (first + i, first + j, first + n + i, first + n + j);
            self.triangles.push([b0, t1, b1]);
            self.triangles.push([b0, t0, t1]);
            self.triangles.push([top_c, t1, t0]);
            self.triangles.push([bottom_c, b0, b1]);
        }
    }
}
