//! Analytic limb solvers for the synthesizer: two-bone IK with a pole vector, and rotations
//! built from target axes.

use glam::{Mat3, Quat, Vec3};

/// Where the middle joint (knee, elbow) of a two-bone chain goes.
///
/// `root` is the hip/shoulder, `target` the ankle/wrist, `l1`, `l2` the bone lengths and `pole`
/// the direction the middle joint should bend toward. Unreachable targets are pulled onto the
/// reachable shell; the returned end point is where the chain actually ends.
pub fn two_bone(root: Vec3, target: Vec3, l1: f32, l2: f32, pole: Vec3) -> (Vec3, Vec3) {
    let to = target - root;
    let dist = to.length();
    let u = if dist > 1e-6 { to / dist } else { Vec3::NEG_Y };
    // Keep a little bend so the knee/elbow direction stays defined.
    let max = (l1 + l2) * 0.9995;
    let min = (l1 - l2).abs() + 1e-4;
    let d = dist.clamp(min, max);
    let end = root + u * d;
    let cos_a = ((l1 * l1 + d * d - l2 * l2) / (2.0 * l1 * d)).clamp(-1.0, 1.0);
    let sin_a = (1.0 - cos_a * cos_a).max(0.0).sqrt();
    let v = bend_direction(u, pole);
    (root + u * (l1 * cos_a) + v * (l1 * sin_a), end)
}

/// `pole` made orthogonal to the unit vector `u` (a fallback keeps it defined when parallel).
pub fn bend_direction(u: Vec3, pole: Vec3) -> Vec3 {
    let v = pole - u * pole.dot(u);
    v.try_normalize()
        .unwrap_or_else(|| u.any_orthonormal_vector())
}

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
