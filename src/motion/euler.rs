//! Euler angles, for the BVH reader and writers: one decomposition for every rotation order,
//! exact through gimbal lock, and the angle wrapping it needs.

use glam::{DMat3, DQuat, DVec3, Quat};

/// `q` in f64, where the decomposition works.
pub fn dquat(q: Quat) -> DQuat {
    DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64)
}

/// The rotation by `angle` radians about axis 0, 1 or 2.
pub fn axis_rotation(axis: usize, angle: f64) -> DQuat {
    DQuat::from_axis_angle(DVec3::AXES[axis], angle)
}

/// The quaternion component along axis 0, 1 or 2.
fn component(q: DQuat, axis: usize) -> f64 {
    [q.x, q.y, q.z][axis]
}

/// An angle in radians wrapped to (−π, π].
pub fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let a = a.rem_euclid(TAU);
    if a > PI { a - TAU } else { a }
}

/// Intrinsic Euler angles `[a, b, c]` in radians with `q = R_i(a) · R_j(b) · R_k(c)` for
/// `order = [i, j, k]`, three distinct axes (0 = X, 1 = Y, 2 = Z): b in [−π/2, π/2], a and c
/// in (−π, π].
///
/// Robust at and near gimbal lock (|b| = π/2, where only a ± c is defined and all of it goes
/// to a): b comes from a well-conditioned atan2, a from column k, and c from the residual
/// `R_j(−b) · R_i(−a) · q`, so an error in a is absorbed by c and the composed rotation
/// stays exact to f64 rounding.
pub fn euler(q: DQuat, order: [usize; 3]) -> [f64; 3] {
    let [i, j, k] = order;
    debug_assert!(i != j && j != k && i != k && i < 3 && j < 3 && k < 3);
    let q = q.normalize();
    let m = DMat3::from_quat(q);
    // Row r, column c.
    let e = |r: usize, c: usize| m.col(c)[r];
    // +1 for the cyclic orders XYZ, YZX, ZXY; −1 for the others.
    let s = if (j + 3 - i) % 3 == 1 { 1.0 } else { -1.0 };
    // Column k is R_i(a) · R_j(b) · e_k: (s·sin b) e_i − (s·sin a cos b) e_j + (cos a cos b) e_k.
    let cb = e(j, k).hypot(e(k, k));
    let b = (s * e(i, k)).atan2(cb);
    // Near lock the atan2 below is noisy (error ~ ε / cos b), but c absorbs it up to
    // (error in a) · cos b ~ ε. At lock itself (cos b at rounding level) only a ± c is
    // defined: take c = 0, then R_i(a) = q · R_j(−b), exact up to cos b.
    let a = if cb > 1e-14 {
        (-s * e(j, k)).atan2(e(k, k))
    } else {
        let r = q * axis_rotation(j, -b);
        wrap(2.0 * component(r, i).atan2(r.w))
    };
    let r = axis_rotation(j, -b) * axis_rotation(i, -a) * q;
    let c = wrap(2.0 * component(r, k).atan2(r.w));
    [a, b, c]
}

/// The first `count` Euler angles of `q` in `order`, in degrees, nearest to `reference`:
/// with all three channels, the nearer of the two equivalent triples `(a, b, c)` and
/// `(a + 180°, 180° − b, c + 180°)`; then each angle turned by the multiple of 360° nearest
/// to its reference.
pub fn decompose(q: DQuat, order: &[usize; 3], count: usize, reference: [f64; 3]) -> [f64; 3] {
    let [a, b, c] = euler(q, *order).map(f64::to_degrees);
    let near = |mut v: [f64; 3]| {
        for (x, r) in v.iter_mut().zip(reference).take(count) {
            *x += 360.0 * ((r - *x) / 360.0).round();
        }
        let distance: f64 = v
            .iter()
            .zip(reference)
            .take(count)
            .map(|(x, r)| (x - r).abs())
            .sum();
        (v, distance)
    };
    let (first, d1) = near([a, b, c]);
    if count < 3 {
        return first;
    }
    let (second, d2) = near([a + 180.0, 180.0 - b, c + 180.0]);
    if d2 < d1 { second } else { first }
}

/// Intrinsic Z-X-Y Euler angles `[z, x, y]` in degrees with `q = Rz(z) · Rx(x) · Ry(y)`, the
/// order the canonical BVH writer uses ([`euler`] with order `[2, 0, 1]`).
pub fn zxy_degrees(q: Quat) -> [f64; 3] {
    euler(dquat(q), [2, 0, 1]).map(f64::to_degrees)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    fn compose(order: [usize; 3], angles: [f64; 3]) -> DQuat {
        axis_rotation(order[0], angles[0])
            * axis_rotation(order[1], angles[1])
            * axis_rotation(order[2], angles[2])
    }

    /// Angle between two f64 rotations, accurate for small angles, either sign.
    fn angle(a: DQuat, b: DQuat) -> f64 {
        2.0 * (a * b.conjugate()).xyz().length()
    }

    /// A small deterministic generator (xorshift), uniform in [0, 1).
    pub(crate) struct Rng(pub(crate) u64);
    impl Rng {
        pub(crate) fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        pub(crate) fn range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
    }

    /// Decomposition in one order: recomposes to the same rotation (random, at and near gimbal
    /// lock, at the ±180° seams), recovers the angles away from lock, stays in range, and the
    /// continuity choice keeps the rotation.
    fn check_order(order: [usize; 3]) {
        use std::f64::consts::{FRAC_PI_2, PI};
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ (order[0] * 9 + order[1] * 3 + order[2]) as u64);
        let mut cases: Vec<[f64; 3]> = (0..2000)
            .map(|_| {
                [
                    rng.range(-PI, PI),
                    rng.range(-FRAC_PI_2, FRAC_PI_2),
                    rng.range(-PI, PI),
                ]
            })
            .collect();
        for b in [
            FRAC_PI_2,
            -FRAC_PI_2,
            FRAC_PI_2 - 1e-7,
            -FRAC_PI_2 + 1e-10,
            0.0,
        ] {
            for (a, c) in [
                (0.3, -1.1),
                (PI, 0.2),
                (-2.9, PI),
                (0.0, 0.0),
                (1e-9, -1e-9),
            ] {
                cases.push([a, b, c]);
            }
        }
        for angles in cases {
            let q = compose(order, angles);
            let got = euler(q, order);
            let err = angle(q, compose(order, got));
            assert!(
                err < 1e-12,
                "order {order:?}, angles {angles:?}: got {got:?}, error {err}"
            );
            assert!(got[1].abs() <= FRAC_PI_2 + 1e-12, "{order:?} {got:?}");
            assert!(
                got[0].abs() <= PI && got[2].abs() <= PI,
                "{order:?} {got:?}"
            );
            let seam = |x: f64| x.abs() > PI - 1e-6;
            if FRAC_PI_2 - angles[1].abs() > 1e-3 && !seam(angles[0]) && !seam(angles[2]) {
                for (g, a) in got.iter().zip(angles) {
                    assert!(
                        (g - a).abs() < 1e-9,
                        "order {order:?}: angles {angles:?}, got {got:?}"
                    );
                }
            }
            // Continuity: whatever the reference, the chosen triple is the same rotation.
            let reference = [rng.range(-720.0, 720.0), rng.range(-200.0, 200.0), 400.0];
            let near = decompose(q, &order, 3, reference).map(f64::to_radians);
            assert!(angle(q, compose(order, near)) < 1e-12, "{order:?}");
        }
        // A continuous turn about the first axis past ±180° stays continuous.
        let mut reference = [0.0; 3];
        for step in 0..100 {
            let a = (step as f64 * 5.0).to_radians();
            let q = compose(order, [a, 0.2, -0.1]);
            reference = decompose(q, &order, 3, reference);
            assert!(
                (reference[0] - step as f64 * 5.0).abs() < 1e-6,
                "{reference:?}"
            );
        }
    }

    #[test]
    fn euler_order_xyz() {
        check_order([0, 1, 2]);
    }
    #[test]
    fn euler_order_xzy() {
        check_order([0, 2, 1]);
    }
    #[test]
    fn euler_order_yxz() {
        check_order([1, 0, 2]);
    }
    #[test]
    fn euler_order_yzx() {
        check_order([1, 2, 0]);
    }
    #[test]
    fn euler_order_zxy() {
        check_order([2, 0, 1]);
    }
    #[test]
    fn euler_order_zyx() {
        check_order([2, 1, 0]);
    }
}
