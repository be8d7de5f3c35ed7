//! A labelled triangle mesh as it comes from a file or the synthesizer, before validation.

use super::Label;
use glam::{Affine3A, Vec3};

/// The six quads of a box whose corner i has bit0 = x, bit1 = y, bit2 = z (min or max), each
/// counter-clockwise seen from outside: −x, +x, −y, +y, −z, +z.
pub const BOX_FACES: [[u32; 4]; 6] = [
    [0, 4, 6, 2],
    [1, 3, 7, 5],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 2, 3, 1],
    [4, 5, 7, 6],
];

/// One labelled triangle mesh with its transform into the scene (metres, Y up).
#[derive(Clone, Debug)]
pub struct Mesh {
    /// Node or object name, used in error messages and pictures.
    pub name: String,
    pub label: Label,
    /// Local-space vertex positions.
    pub positions: Vec<Vec3>,
    /// Triangles as indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
    /// Local → scene transform.
    pub transform: Affine3A,
}

impl Mesh {
    pub fn new(name: impl Into<String>, label: Label) -> Self {
        Mesh {
            name: name.into(),
            label,
            positions: Vec::new(),
            triangles: Vec::new(),
            transform: Affine3A::IDENTITY,
        }
    }

    /// Append an axis-aligned box (12 outward-facing triangles) given its min and max corners.
    pub fn push_box(&mut self, min: Vec3, max: Vec3) {
        let base = self.positions.len() as u32;
        for i in 0..8u32 {
            self.positions.push(Vec3::new(
                if i & 1 == 0 { min.x } else { max.x },
                if i & 2 == 0 { min.y } else { max.y },
                if i & 4 == 0 { min.z } else { max.z },
            ));
        }
        for [a, b, c, d] in BOX_FACES {
            self.triangles.push([base + a, base + b, base + c]);
            self.triangles.push([base + a, base + c, base + d]);
        }
    }

    /// A box mesh in one call.
    pub fn cuboid(name: impl Into<String>, label: Label, min: Vec3, max: Vec3) -> Self {
        let mut m = Mesh::new(name, label);
        m.push_box(min, max);
        m
    }

    pub fn with_transform(mut self, transform: Affine3A) -> Self {
        self.transform = transform;
        self
    }
}
