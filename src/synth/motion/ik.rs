//! Analytic limb solvers for the synthesizer: two-bone IK with a pole vector (the core's,
//! `solve::feet`), and rotations built from target axes.

use glam::{Mat3, Quat, Vec3};

pub use crate::solve::feet::{bend_direction, two_bone};

/// The rotation whose local +X, +Y, +Z land on `x`, `y`, `z` (orthonormalised, Y kept exact).
pub fn from_yz(y: Vec3, z_hint: Vec3) -> Quat {
    let y = y.normalize();
    let z = bend_direction(y, z_hint);
    let x = y.cross(z);
    Quat::from_mat3(&Mat3::from_cols(x, y, z)).normalize()
}

/// The rotation whose local +Y lands on `y` exactly and local +X as close to `x_hint` as it can.
pub fn from_yx(y: Vec3, x_hint: Vec3) -> Quat {
    let y = y.normalize();
    let x = bend_direction(y, x_hint);
    let z = x.cross(y);
    Quat::from_mat3(&Mat3::from_cols(x, y, z)).normalize()
}

/// The rotation whose local +X lands on `x` exactly and local +Y as close to `y_hint` as it can.
pub fn from_xy(x: Vec3, y_hint: Vec3) -> Quat {
    let x = x.normalize();
    let y = bend_direction(x, y_hint);
    let z = x.cross(y);
    Quat::from_mat3(&Mat3::from_cols(x, y, z)).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_bone_reaches_and_bends_toward_pole() {
        let root = Vec3::new(0.0, 1.0, 0.0);
        let target = Vec3::new(0.0, 0.3, 0.2);
        let (mid, end) = two_bone(root, target, 0.42, 0.40, Vec3::Z);
        assert!((end - target).length() < 1e-5);
        assert!(((mid - root).length() - 0.42).abs() < 1e-4);
        assert!(((end - mid).length() - 0.40).abs() < 1e-4);
        assert!(mid.z > 0.2, "knee forward: {mid}");
        // Out of reach: straight toward it.
        let (_, end) = two_bone(root, Vec3::new(0.0, -1.0, 0.0), 0.42, 0.40, Vec3::Z);
        assert!((end.y - (1.0 - 0.82 * 0.9995)).abs() < 1e-4);
    }

    #[test]
    fn axis_frames() {
        let q = from_yz(Vec3::Y, Vec3::Z);
        assert!(q.angle_between(Quat::IDENTITY) < 1e-5);
        let q = from_xy(Vec3::Z, Vec3::Y);
        assert!((q * Vec3::X - Vec3::Z).length() < 1e-5);
        assert!((q * Vec3::Y - Vec3::Y).length() < 1e-5);
    }
}
