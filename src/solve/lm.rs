//! Levenberg–Marquardt with analytic Jacobians of forward kinematics.
//!
//! Rotations are updated on the right, `R ← R · exp(δ)`, so the Jacobian column of a rotation
//! parameter is `ω × (p − p_joint)` for a position and `ω × v` for a frame axis, with `ω` the
//! joint's world-space rotation axis. No finite differences.

use super::linalg::cholesky_solve;
use crate::skeleton::{GlobalPose, JOINT_COUNT, Joint, JointFrame, KEY_JOINTS, Pose, Skeleton};
use glam::{Quat, Vec3};

/// Unknowns: hips translation (3) + one rotation vector per joint (25 × 3; the hips' is the
/// root rotation).
pub const PARAMS: usize = 3 + 3 * JOINT_COUNT;

/// Paper §4 settings (Theseus): at most 15 iterations, error tolerance 0.3, step size 0.7.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LmSettings {
    pub max_iterations: usize,
    /// Stop when an accepted step lowers the cost by less than this fraction.
    pub tolerance: f32,
    /// Fraction of the LM step applied.
    pub step: f32,
    /// Initial damping, relative to the diagonal of JᵀJ.
    pub damping: f64,
}

impl Default for LmSettings {
    fn default() -> Self {
        LmSettings {
            max_iterations: 15,
            tolerance: 0.3,
            step: 0.7,
            damping: 1e-3,
        }
    }
}

/// Cost weights. C_k weights the trunk higher than the limbs; ω_h below the key weights while
/// engaging with the furniture, above once engaged and moving the hands (the caller decides).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Weights {
    /// ω_i for trunk key joints (hips, hips joints, Spine2, Head).
    pub trunk: f32,
    /// ω_i for the other key joints.
    pub limbs: f32,
    /// Relative weight of a key joint's up/forward axes against its position.
    pub orientation: f32,
    /// ω_h for hand targets.
    pub hands: f32,
    /// ω_r: pull toward the previous pose (paper: 0.1).
    pub regularizer: f32,
}

impl Default for Weights {
    fn default() -> Self {
        Weights {
            trunk: 2.0,
            limbs: 1.0,
            orientation: 0.2,
            hands: 0.5,
            regularizer: 0.1,
        }
    }
}

/// What to fit: key-joint frames in the world, optional hand (wrist) targets, optional
/// previous pose.
#[derive(Clone, Copy, Debug)]
pub struct Targets<'a> {
    pub key: &'a [JointFrame; 15],
    /// `[left, right]` wrist targets.
    pub hands: [Option<Vec3>; 2],
    pub previous: Option<&'a Pose>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveReport {
    pub iterations: usize,
    pub initial_cost: f64,
    pub final_cost: f64,
}

/// Reusable solver state (normal equations, residuals, FK scratch).
pub struct Solver {
    jtj: Vec<f64>,
    jtr: Vec<f64>,
    system: Vec<f64>,
    delta: Vec<f64>,
    global: GlobalPose,
}

impl Default for Solver {
    fn default() -> Self {
        Solver {
            jtj: vec![0.0; PARAMS * PARAMS],
            jtr: vec![0.0; PARAMS],
            system: vec![0.0; PARAMS * PARAMS],
            delta: vec![0.0; PARAMS],
            global: GlobalPose::default(),
        }
    }
}

fn is_trunk(j: Joint) -> bool {
    matches!(
        j,
        Joint::Hips | Joint::LeftUpLeg | Joint::RightUpLeg | Joint::Spine2 | Joint::Head
    )
}

/// `j`'s ancestors and itself, as a bit set over joint indices.
fn chain(j: Joint) -> u32 {
    let mut bits = 0u32;
    let mut cur = Some(j);
    while let Some(c) = cur {
        bits |= 1 << c.index();
        cur = c.parent();
    }
    bits
}

/// Rotation vector of a unit quaternion (short way round).
fn log(q: Quat) -> Vec3 {
    let q = if q.w < 0.0 { -q } else { q };
    let (axis, angle) = q.to_axis_angle();
    if angle.abs() < 1e-9 {
        Vec3::ZERO
    } else {
        axis * angle
    }
}

fn exp(v: Vec3) -> Quat {
    let a = v.length();
    if a < 1e-12 {
        Quat::IDENTITY
    } else {
        Quat::from_axis_angle(v / a, a)
    }
}

impl Solver {
    /// Refine `pose` in place toward `targets`.
    pub fn solve(
        &mut self,
        skel: &Skeleton,
        pose: &mut Pose,
        targets: &Targets,
        w: &Weights,
        s: &LmSettings,
    ) -> SolveReport {
        let mut cost = self.linearize(skel, pose, targets, w);
        let initial = cost;
        let mut lambda = s.damping;
        let mut iterations = 0;
        while iterations < s.max_iterations {
            iterations += 1;
            let mut accepted = false;
            for _ in 0..8 {
                self.system.copy_from_slice(&self.jtj);
                for i in 0..PARAMS {
                    self.system[i * PARAMS + i] += lambda * self.jtj[i * PARAMS + i] + 1e-9;
                }
                for i in 0..PARAMS {
                    self.delta[i] = -self.jtr[i];
                }
                if !cholesky_solve(&mut self.system, &mut self.delta, PARAMS) {
                    lambda *= 10.0;
                    continue;
                }
                let mut trial = *pose;
                apply(&mut trial, &self.delta, s.step as f64);
                let trial_cost = self.cost(skel, &trial, targets, w);
                if trial_cost < cost {
                    *pose = trial;
                    let drop = (cost - trial_cost) / cost.max(1e-30);
                    cost = self.linearize(skel, pose, targets, w);
                    lambda = (lambda * 0.3).max(1e-9);
                    accepted = true;
                    if drop < s.tolerance as f64 {
                        return SolveReport {
                            iterations,
                            initial_cost: initial,
                            final_cost: cost,
                        };
                    }
                    break;
                }
                lambda *= 10.0;
            }
            if !accepted {
                break;
            }
        }
        SolveReport {
            iterations,
            initial_cost: initial,
            final_cost: cost,
        }
    }

    /// The cost at `pose` (FK only).
    fn cost(&mut self, skel: &Skeleton, pose: &Pose, t: &Targets, w: &Weights) -> f64 {
        skel.forward_into(pose, &mut self.global);
        let mut c = 0.0;
        residuals(&self.global, pose, t, w, |r, _, _| {
            c += (r as f64) * (r as f64)
        });
        c
    }

    /// Fill JᵀJ and Jᵀr at `pose`; returns the cost.
    fn linearize(&mut self, skel: &Skeleton, pose: &Pose, t: &Targets, w: &Weights) -> f64 {
        skel.forward_into(pose, &mut self.global);
        self.jtj.iter_mut().for_each(|x| *x = 0.0);
        self.jtr.iter_mut().for_each(|x| *x = 0.0);
        let g = self.global;
        let (jtj, jtr) = (&mut self.jtj, &mut self.jtr);
        let mut cost = 0.0;
        let mut row = [0.0f64; PARAMS];
        // World rotation axes of every joint, once per linearisation (columns of its matrix).
        let axes: [[Vec3; 3]; JOINT_COUNT] = std::array::from_fn(|a| {
            let m = glam::Mat3::from_quat(g.rotations[a]);
            [m.x_axis, m.y_axis, m.z_axis]
        });
        residuals(&g, pose, t, w, |r, kind, scale| {
            cost += (r as f64) * (r as f64);
            row.iter_mut().for_each(|x| *x = 0.0);
            let (lo, hi) = fill_row(&g, &axes, kind, scale, &mut row);
            // Upper triangle only, over the row's non-zero span: contiguous and vectorisable.
            for a in lo..hi {
                let ra = row[a];
                if ra == 0.0 {
                    continue;
                }
                jtr[a] += ra * r as f64;
                let dst = &mut jtj[a * PARAMS + a..a * PARAMS + hi];
                for (d, &rb) in dst.iter_mut().zip(&row[a..hi]) {
                    *d += ra * rb;
                }
            }
        });
        // Mirror the upper triangle.
        for a in 0..PARAMS {
            for b in 0..a {
                jtj[a * PARAMS + b] = jtj[b * PARAMS + a];
            }
        }
        cost
    }
}

/// Which quantity a residual measures, for its Jacobian row.
#[derive(Clone, Copy)]
enum Kind {
    /// Component `c` of joint `j`'s position.
    Position(Joint, usize),
    /// Component `c` of joint `j`'s axis (`Vec3::Y` up or `Vec3::Z` forward).
    Axis(Joint, Vec3, usize),
    /// Regularizer on parameter index `i`.
    Param(usize),
}

/// Visit every weighted residual `(value, kind, weight)`.
fn residuals(
    g: &GlobalPose,
    pose: &Pose,
    t: &Targets,
    w: &Weights,
    mut visit: impl FnMut(f32, Kind, f32),
) {
    for (i, &j) in KEY_JOINTS.iter().enumerate() {
        let wk = if is_trunk(j) { w.trunk } else { w.limbs }.sqrt();
        let wo = wk * w.orientation.sqrt();
        let want = t.key[i];
        let p = g.position(j) - want.position;
        let r = g.rotations[j.index()];
        let u = r * Vec3::Y - want.up;
        let f = r * Vec3::Z - want.forward;
        for c in 0..3 {
            visit(wk * p[c], Kind::Position(j, c), wk);
            visit(wo * u[c], Kind::Axis(j, Vec3::Y, c), wo);
            visit(wo * f[c], Kind::Axis(j, Vec3::Z, c), wo);
        }
    }
    for (side, hand) in [(0, Joint::LeftHand), (1, Joint::RightHand)] {
        if let Some(target) = t.hands[side] {
            let wh = w.hands.sqrt();
            let d = g.position(hand) - target;
            for c in 0..3 {
                visit(wh * d[c], Kind::Position(hand, c), wh);
            }
        }
    }
    if let Some(prev) = t.previous {
        let wr = w.regularizer.sqrt();
        let d = pose.hips - prev.hips;
        for c in 0..3 {
            visit(wr * d[c], Kind::Param(c), wr);
        }
        for j in 0..JOINT_COUNT {
            let d = log(prev.rotations[j].inverse() * pose.rotations[j]);
            for c in 0..3 {
                visit(wr * d[c], Kind::Param(3 + 3 * j + c), wr);
            }
        }
    }
}

/// One Jacobian row (times its weight); returns the half-open index span it may touch.
fn fill_row(
    g: &GlobalPose,
    axes: &[[Vec3; 3]; JOINT_COUNT],
    kind: Kind,
    scale: f32,
    row: &mut [f64; PARAMS],
) -> (usize, usize) {
    let s = scale as f64;
    match kind {
        Kind::Param(i) => {
            row[i] = s;
            (i, i + 1)
        }
        Kind::Position(j, c) => {
            row[c] = s;
            let p = g.position(j);
            let bits = chain(j);
            for a in 0..JOINT_COUNT {
                if bits & (1 << a) == 0 {
                    continue;
                }
                let d = p - g.positions[a];
                for (k, axis) in axes[a].iter().enumerate() {
                    row[3 + 3 * a + k] = s * axis.cross(d)[c] as f64;
                }
            }
            (0, 3 + 3 * (j.index() + 1))
        }
        Kind::Axis(j, local, c) => {
            let v = g.rotations[j.index()] * local;
            let bits = chain(j);
            for a in 0..JOINT_COUNT {
                if bits & (1 << a) == 0 {
                    continue;
                }
                for (k, axis) in axes[a].iter().enumerate() {
                    row[3 + 3 * a + k] = s * axis.cross(v)[c] as f64;
                }
            }
            (3, 3 + 3 * (j.index() + 1))
        }
    }
}

/// q ← q ⊕ step · δ.
fn apply(pose: &mut Pose, delta: &[f64], step: f64) {
    let v = |i: usize| {
        Vec3::new(delta[i] as f32, delta[i + 1] as f32, delta[i + 2] as f32) * step as f32
    };
    pose.hips += v(0);
    for j in 0..JOINT_COUNT {
        pose.rotations[j] = (pose.rotations[j] * exp(v(3 + 3 * j))).normalize();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key_of(skel: &Skeleton, pose: &Pose) -> [JointFrame; 15] {
        skel.forward(pose).key_frames()
    }

    fn target_pose(skel: &Skeleton) -> Pose {
        let mut p = skel.rest_pose();
        p.hips = Vec3::new(0.3, 0.6, -0.2);
        p.rotations[0] = Quat::from_rotation_y(0.8) * Quat::from_rotation_x(-0.1);
        p.rotations[Joint::Spine1.index()] = Quat::from_rotation_x(0.2);
        p.rotations[Joint::LeftUpLeg.index()] = Quat::from_rotation_x(-1.4);
        p.rotations[Joint::LeftLeg.index()] = Quat::from_rotation_x(1.5);
        p.rotations[Joint::RightUpLeg.index()] =
            Quat::from_rotation_x(-1.2) * Quat::from_rotation_z(0.1);
        p.rotations[Joint::RightLeg.index()] = Quat::from_rotation_x(1.3);
        p.rotations[Joint::LeftArm.index()] =
            Quat::from_rotation_z(-1.0) * Quat::from_rotation_y(-0.4);
        p.rotations[Joint::LeftForeArm.index()] = Quat::from_rotation_y(-1.1);
        p.rotations[Joint::RightArm.index()] = Quat::from_rotation_z(0.9);
        p.rotations[Joint::RightForeArm.index()] = Quat::from_rotation_y(0.9);
        p
    }

    #[test]
    fn recovers_a_pose_from_its_own_key_joints() {
        let skel = Skeleton::new(1.75);
        let truth = target_pose(&skel);
        let key = key_of(&skel, &truth);
        // Start from a perturbed pose.
        let mut pose = truth;
        pose.hips += Vec3::new(0.05, -0.04, 0.03);
        for (j, r) in pose.rotations.iter_mut().enumerate() {
            *r = (*r
                * Quat::from_rotation_x(0.15 * ((j % 3) as f32 - 1.0))
                * Quat::from_rotation_z(0.1))
            .normalize();
        }
        let settings = LmSettings {
            max_iterations: 50,
            tolerance: 0.0,
            ..Default::default()
        };
        let mut solver = Solver::default();
        let report = solver.solve(
            &skel,
            &mut pose,
            &Targets {
                key: &key,
                hands: [None; 2],
                previous: None,
            },
            &Weights::default(),
            &settings,
        );
        let (a, b) = (skel.forward(&pose), skel.forward(&truth));
        for &j in &KEY_JOINTS {
            let e = a.position(j).distance(b.position(j));
            assert!(e < 1e-3, "{j:?} off by {e} m ({report:?})");
        }
        assert!(report.final_cost < report.initial_cost * 1e-4, "{report:?}");
    }

    #[test]
    fn paper_settings_converge_and_hands_follow_their_targets() {
        let skel = Skeleton::default();
        let truth = target_pose(&skel);
        let key = key_of(&skel, &truth);
        let g = skel.forward(&truth);
        let hand = g.position(Joint::RightHand) + Vec3::new(0.0, 0.0, 0.08);
        let mut pose = truth;
        let mut solver = Solver::default();
        let w = Weights {
            hands: 20.0,
            ..Default::default()
        };
        let r = solver.solve(
            &skel,
            &mut pose,
            &Targets {
                key: &key,
                hands: [None, Some(hand)],
                previous: None,
            },
            &w,
            &LmSettings::default(),
        );
        assert!(r.iterations <= 15);
        let moved = skel.forward(&pose).position(Joint::RightHand);
        assert!(
            moved.distance(hand) < 0.02,
            "hand {moved} target {hand} {r:?}"
        );
    }

    #[test]
    fn regularizer_holds_the_previous_pose() {
        let skel = Skeleton::default();
        let prev = target_pose(&skel);
        // Key joints of a pose that differs from the previous one by a raised left arm.
        let mut other = prev;
        other.rotations[Joint::LeftArm.index()] = Quat::from_rotation_z(0.3);
        let key = key_of(&skel, &other);
        let run = |w_r: f32| {
            let mut pose = prev;
            let w = Weights {
                regularizer: w_r,
                ..Default::default()
            };
            Solver::default().solve(
                &skel,
                &mut pose,
                &Targets {
                    key: &key,
                    hands: [None; 2],
                    previous: Some(&prev),
                },
                &w,
                &LmSettings {
                    tolerance: 0.0,
                    max_iterations: 30,
                    ..Default::default()
                },
            );
            skel.forward(&pose)
                .position(Joint::LeftHand)
                .distance(skel.forward(&prev).position(Joint::LeftHand))
        };
        // A stronger pull to the previous pose moves the hand less.
        let (weak, strong) = (run(0.01), run(100.0));
        assert!(strong < 0.5 * weak, "weak {weak} strong {strong}");
    }
}
