//! From file units and axes to the service's metres, Y up ([`BvhImport`]), and the world
//! transforms of a parsed file's joints ([`BvhFile::global_pose`]).

use super::{BvhFile, Channel};
use glam::{Quat, Vec3};

/// Units and axes of an imported file.
///
/// `scale` converts file units to metres (0.01 for centimetres, as in Mixamo exports and in
/// what [`super::write_canonical`] writes by default; 1.0 for metres). `z_up` says the file is Z up
/// (3ds Max, Blender without axis conversion, with the character facing −Y): it is turned to
/// the service's Y up by −90° about X, `(x, y, z) → (x, z, −y)`, so that −Y forward becomes +Z
/// and +X stays the character's left. Both apply to positions and offsets; rotations are
/// conjugated by the same axis change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BvhImport {
    pub scale: f32,
    pub z_up: bool,
}

impl BvhImport {
    /// Metres, Y up.
    pub const METRES: BvhImport = BvhImport {
        scale: 1.0,
        z_up: false,
    };
    /// Centimetres, Y up.
    pub const CENTIMETRES: BvhImport = BvhImport {
        scale: 0.01,
        z_up: false,
    };

    /// A Y-up import scaled so that the file's bind pose is `height` metres tall (for files
    /// in unknown units, such as the CMU conversions).
    pub fn fit_height(file: &BvhFile, height: f32, z_up: bool) -> BvhImport {
        let tall = file.bind_height(z_up);
        let scale = if tall > 0.0 && tall.is_finite() {
            height / tall
        } else {
            1.0
        };
        BvhImport { scale, z_up }
    }

    /// The axis change as a rotation (identity for Y-up files).
    pub fn axes(&self) -> Quat {
        if self.z_up {
            Quat::from_rotation_x(-std::f32::consts::FRAC_PI_2)
        } else {
            Quat::IDENTITY
        }
    }

    /// A file-space world transform in the service's metres, Y up.
    pub fn apply(&self, (p, r): (Vec3, Quat)) -> (Vec3, Quat) {
        if self.z_up {
            (
                Vec3::new(p.x, p.z, -p.y) * self.scale,
                self.axes() * r * self.axes().conjugate(),
            )
        } else {
            (p * self.scale, r)
        }
    }
}

impl Default for BvhImport {
    /// Centimetres, Y up.
    fn default() -> Self {
        BvhImport::CENTIMETRES
    }
}

impl BvhFile {
    /// Total channels per frame row.
    pub fn channel_count(&self) -> usize {
        self.joints.iter().map(|j| j.channels.len()).sum()
    }

    /// Index of the joint with this exact name.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Frames per second (1 / Frame Time).
    pub fn fps(&self) -> f32 {
        1.0 / self.frame_time
    }

    /// World transform (position, rotation) of every joint in frame `frame`, in file units
    /// and axes. Panics if `frame >= frames.len()`, like slice indexing.
    pub fn global_pose(&self, frame: usize) -> Vec<(Vec3, Quat)> {
        let mut out = Vec::with_capacity(self.joints.len());
        self.global_pose_into(frame, &mut out);
        out
    }

    /// [`BvhFile::global_pose`] into a caller-owned buffer.
    pub fn global_pose_into(&self, frame: usize, out: &mut Vec<(Vec3, Quat)>) {
        self.pose_into(Some(&self.frames[frame]), out);
    }

    /// The bind pose defined by the OFFSETs alone: every rotation the identity, every joint at
    /// its OFFSET from its parent (position channels ignored), in file units and axes.
    pub fn bind_pose(&self) -> Vec<(Vec3, Quat)> {
        let mut out = Vec::with_capacity(self.joints.len());
        self.pose_into(None, &mut out);
        out
    }

    /// Vertical extent of the bind pose, end sites included, in file units (Z for a Z-up file).
    pub fn bind_height(&self, z_up: bool) -> f32 {
        let bind = self.bind_pose();
        let up = |v: Vec3| if z_up { v.z } else { v.y };
        let mut lo = f32::INFINITY;
        let mut hi = f32::NEG_INFINITY;
        for (j, (p, _)) in self.joints.iter().zip(&bind) {
            for v in std::iter::once(*p).chain(j.end_site.map(|e| *p + e)) {
                lo = lo.min(up(v));
                hi = hi.max(up(v));
            }
        }
        if hi >= lo { hi - lo } else { 0.0 }
    }

    fn pose_into(&self, values: Option<&[f32]>, out: &mut Vec<(Vec3, Quat)>) {
        out.clear();
        let mut k = 0;
        for j in &self.joints {
            let mut t = j.offset;
            let mut r = Quat::IDENTITY;
            for &c in &j.channels {
                let v = values.and_then(|vals| vals.get(k).copied());
                k += 1;
                let Some(v) = v else { continue };
                match c {
                    Channel::Xposition => t.x = v,
                    Channel::Yposition => t.y = v,
                    Channel::Zposition => t.z = v,
                    Channel::Xrotation => r *= Quat::from_rotation_x(v.to_radians()),
                    Channel::Yrotation => r *= Quat::from_rotation_y(v.to_radians()),
                    Channel::Zrotation => r *= Quat::from_rotation_z(v.to_radians()),
                }
            }
            let (pp, pr) = j
                .parent
                .and_then(|p| out.get(p).copied())
                .unwrap_or((Vec3::ZERO, Quat::IDENTITY));
            out.push((pp + pr * t, (pr * r).normalize()));
        }
    }
}
