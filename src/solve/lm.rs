//! Levenberg–Marquardt with analytic Jacobians of forward kinematics.
//!
//! Rotations are updated on the right, `R ← R · exp(δ)`, so the Jacobian column of a rotation
//! parameter is `ω × (p − p_joint)` for a position and `ω × v` for a frame axis, with `ω` the
//! joint's world-space rotation axis. No finite differences.

use super::linalg::profile_cholesky_solve;
use crate::skeleton::{
    GlobalPose, JOINT_COUNT, Joint, JointFrame, KEY_JOINTS, Pose, Skeleton, key_slot,
};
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
    /// ω_s: pull toward [`Targets::prior`], the source's own pose (not in the paper: 0).
    pub prior: f32,
}

impl Default for Weights {
    fn default() -> Self {
        Weights {
            trunk: 2.0,
            limbs: 1.0,
            orientation: 0.2,
            hands: 0.5,
            regularizer: 0.1,
            prior: 0.0,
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
    /// A pose to stay near with weight ω_s times a share per joint (the hips translation takes
    /// the hips' share): the source's, so the joints no key joint pins keep the performer's
    /// motion, and a joint group whose interaction changed (share 0) is free of it.
    pub prior: Option<(&'a Pose, &'a [f32; JOINT_COUNT])>,
}

/// Every joint at full weight (C_r).
const FULL: [f32; JOINT_COUNT] = [1.0; JOINT_COUNT];

impl Targets<'_> {
    /// The pose terms (C_r and the prior) with their weights.
    fn poses(&self, w: &Weights) -> [Option<(&Pose, f32, &[f32; JOINT_COUNT])>; 2] {
        [
            self.previous.map(|p| (p, w.regularizer, &FULL)),
            self.prior
                .filter(|_| w.prior > 0.0)
                .map(|(p, share)| (p, w.prior, share)),
        ]
    }
}

#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SolveReport {
    pub iterations: usize,
    pub initial_cost: f64,
    pub final_cost: f64,
}

/// Reusable solver state (normal equations, residuals, FK scratch).
///
/// Only the parameters on some key joint's chain are coupled (hips translation and the
/// rotations of every joint but the three end joints HeadEnd, LeftHandEnd, RightHandEnd, which
/// move nothing that is measured): their JᵀJ (`SYS × SYS`, system indices) is solved by Cholesky
/// over its profile (`SYS_START`). The others only meet the regulariser, so their JᵀJ is
/// diagonal (`jtj_free`).
pub struct Solver {
    /// JᵀJ of the coupled parameters, lower triangle inside the profile, system indices.
    jtj: Vec<f64>,
    /// JᵀJ of the uncoupled parameters (diagonal), parameter indices; zero for coupled ones.
    jtj_free: Vec<f64>,
    /// Jᵀr, parameter indices.
    jtr: Vec<f64>,
    system: Vec<f64>,
    rhs: Vec<f64>,
    delta: Vec<f64>,
    global: GlobalPose,
}

impl Default for Solver {
    fn default() -> Self {
        Solver {
            jtj: vec![0.0; SYS * SYS],
            jtj_free: vec![0.0; PARAMS],
            jtr: vec![0.0; PARAMS],
            system: vec![0.0; SYS * SYS],
            rhs: vec![0.0; SYS],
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

/// Longest root-to-joint chain among the key joints (Hips … LeftHand).
const MAX_CHAIN: usize = 8;
/// Columns of one key joint's Jacobian block: hips translation + 3 per chain joint.
const MAX_COLS: usize = 3 + 3 * MAX_CHAIN;
/// Residual rows of one key joint: position, up and forward, 3 each.
const GROUP_ROWS: usize = 9;

/// The joints whose parameters move joint `j` (its ancestors and itself), root first, and
/// their count: the non-zero column blocks of `j`'s Jacobian rows.
const fn chain_of(j: Joint) -> ([usize; MAX_CHAIN], usize) {
    let mut rev = [0usize; MAX_CHAIN];
    let mut n = 0;
    let mut cur = Some(j);
    while let Some(c) = cur {
        rev[n] = c.index();
        n += 1;
        cur = c.parent();
    }
    let mut out = [0usize; MAX_CHAIN];
    let mut i = 0;
    while i < n {
        out[i] = rev[n - 1 - i];
        i += 1;
    }
    (out, n)
}

/// Global parameter index of each compact column of a joint's Jacobian block.
const fn columns_of(j: Joint) -> ([usize; MAX_COLS], usize) {
    let (chain, n) = chain_of(j);
    let mut cols = [0usize; MAX_COLS];
    let mut p = 0;
    while p < 3 {
        cols[p] = p;
        p += 1;
    }
    let mut s = 0;
    while s < n {
        let mut k = 0;
        while k < 3 {
            cols[3 + 3 * s + k] = 3 + 3 * chain[s] + k;
            k += 1;
        }
        s += 1;
    }
    (cols, 3 + 3 * n)
}

/// Chains of the key joints, in `KEY_JOINTS` order (computed at compile time).
const KEY_CHAINS: [([usize; MAX_CHAIN], usize); 15] = {
    let mut out = [([0usize; MAX_CHAIN], 0usize); 15];
    let mut i = 0;
    while i < 15 {
        out[i] = chain_of(KEY_JOINTS[i]);
        i += 1;
    }
    out
};

/// Compact columns of the key joints, in `KEY_JOINTS` order.
const KEY_COLUMNS: [([usize; MAX_COLS], usize); 15] = {
    let mut out = [([0usize; MAX_COLS], 0usize); 15];
    let mut i = 0;
    while i < 15 {
        out[i] = columns_of(KEY_JOINTS[i]);
        i += 1;
    }
    out
};

/// Joints whose rotation moves some key joint (lie on a key joint's chain).
const COUPLED_JOINTS: [bool; JOINT_COUNT] = {
    let mut out = [false; JOINT_COUNT];
    let mut i = 0;
    while i < 15 {
        let (chain, n) = KEY_CHAINS[i];
        let mut s = 0;
        while s < n {
            out[chain[s]] = true;
            s += 1;
        }
        i += 1;
    }
    out
};

/// Index of each parameter in the coupled system (`usize::MAX` for uncoupled ones), and the
/// system's size. The parameters come in reverse: `Joint`'s order is depth first from the hips
/// (the hips translation before them), so reversed every joint follows all of its descendants
/// and the hips translation comes last. Two parameters meet in JᵀJ only on one chain, so row
/// `i`'s non-zeros left of the diagonal are its joint's subtree, one run of columns
/// ([`SYS_START`]), and Cholesky fills nothing outside it: about a sixth of the dense
/// factorisation's work (8.8k multiply-adds against 54.7k).
const SYS_INDEX_AND_SIZE: ([usize; PARAMS], usize) = {
    let mut out = [usize::MAX; PARAMS];
    let mut k = 0;
    let mut p = 0;
    while p < PARAMS {
        if p < 3 || COUPLED_JOINTS[(p - 3) / 3] {
            out[p] = k;
            k += 1;
        }
        p += 1;
    }
    let mut p = 0;
    while p < PARAMS {
        if out[p] != usize::MAX {
            out[p] = k - 1 - out[p];
        }
        p += 1;
    }
    (out, k)
};
const SYS_INDEX: [usize; PARAMS] = SYS_INDEX_AND_SIZE.0;
/// Unknowns of the dense Cholesky system (69 of the 78).
const SYS: usize = SYS_INDEX_AND_SIZE.1;
const _: () = assert!(
    SYS == PARAMS - 9,
    "only the three end joints' rotations are uncoupled"
);

/// The first column each row of the coupled system's JᵀJ may be non-zero in (its profile,
/// [`profile_cholesky_solve`]): the lowest system index any key joint's chain pairs it with.
const SYS_START: [usize; SYS] = {
    let mut start = [0usize; SYS];
    let mut i = 0;
    while i < SYS {
        start[i] = i;
        i += 1;
    }
    let mut k = 0;
    while k < 15 {
        let (cols, n) = KEY_COLUMNS[k];
        let mut p = 0;
        while p < n {
            let mut q = 0;
            while q < n {
                let (a, b) = (SYS_INDEX[cols[p]], SYS_INDEX[cols[q]]);
                if a > b && b < start[a] {
                    start[a] = b;
                }
                q += 1;
            }
            p += 1;
        }
        k += 1;
    }
    start
};

impl Solver {
    /// The profile of the coupled system's JᵀJ (`SYS_START`): each row's first column that may
    /// be non-zero (for benches of the factorisation alone).
    pub fn profile() -> &'static [usize] {
        &SYS_START
    }
}

/// One key joint's (or hand target's) weighted Jacobian block, column-major over its compact
/// columns, and its weighted residuals; unused rows stay zero.
struct Block {
    jac: [[f64; GROUP_ROWS]; MAX_COLS],
    res: [f64; GROUP_ROWS],
}

impl Block {
    const ZERO: Block = Block {
        jac: [[0.0; GROUP_ROWS]; MAX_COLS],
        res: [0.0; GROUP_ROWS],
    };

    /// Rows `row0..row0 + 3`: the weighted position of `j` minus `target`.
    fn position(
        &mut self,
        g: &GlobalPose,
        axes: &[[Vec3; 3]; JOINT_COUNT],
        j: Joint,
        target: Vec3,
        weight: f32,
        row0: usize,
    ) {
        let (chain, n) = KEY_CHAINS[key_slot_runtime(j)];
        let s = weight as f64;
        let p = g.position(j);
        let d = p - target;
        for c in 0..3 {
            self.res[row0 + c] = (weight * d[c]) as f64;
            for t in 0..3 {
                self.jac[t][row0 + c] = if t == c { s } else { 0.0 };
            }
        }
        for (slot, &a) in chain[..n].iter().enumerate() {
            let d = p - g.positions[a];
            for (k, axis) in axes[a].iter().enumerate() {
                let v = axis.cross(d);
                let col = &mut self.jac[3 + 3 * slot + k];
                for c in 0..3 {
                    col[row0 + c] = s * v[c] as f64;
                }
            }
        }
    }

    /// Rows `row0..row0 + 3`: the weighted world image of `local` (up or forward) of `j` minus
    /// `target`. The hips translation does not move an axis.
    #[allow(clippy::too_many_arguments)]
    fn axis(
        &mut self,
        g: &GlobalPose,
        axes: &[[Vec3; 3]; JOINT_COUNT],
        j: Joint,
        local: Vec3,
        target: Vec3,
        weight: f32,
        row0: usize,
    ) {
        let (chain, n) = KEY_CHAINS[key_slot_runtime(j)];
        let s = weight as f64;
        let v = g.rotations[j.index()] * local;
        let e = v - target;
        for c in 0..3 {
            self.res[row0 + c] = (weight * e[c]) as f64;
            for t in 0..3 {
                self.jac[t][row0 + c] = 0.0;
            }
        }
        for (slot, &a) in chain[..n].iter().enumerate() {
            for (k, axis) in axes[a].iter().enumerate() {
                let x = axis.cross(v);
                let col = &mut self.jac[3 + 3 * slot + k];
                for c in 0..3 {
                    col[row0 + c] = s * x[c] as f64;
                }
            }
        }
    }

    /// Add JᵀJ (lower triangle, system indices) and Jᵀr (parameter indices) of the block's
    /// columns to the normal equations; `cols` are the columns' parameter indices.
    fn accumulate(&self, cols: &[usize], jtj: &mut [f64], jtr: &mut [f64]) {
        for (p, &gp) in cols.iter().enumerate() {
            let cp = &self.jac[p];
            jtr[gp] += dot9(cp, &self.res);
            let sp = SYS_INDEX[gp];
            for (q, &gq) in cols.iter().enumerate().skip(p) {
                let sq = SYS_INDEX[gq];
                jtj[sp.max(sq) * SYS + sp.min(sq)] += dot9(cp, &self.jac[q]);
            }
        }
    }
}

#[inline(always)]
fn dot9(a: &[f64; GROUP_ROWS], b: &[f64; GROUP_ROWS]) -> f64 {
    let mut s = 0.0;
    for r in 0..GROUP_ROWS {
        s += a[r] * b[r];
    }
    s
}

#[inline]
fn key_slot_runtime(j: Joint) -> usize {
    const SLOTS: [usize; JOINT_COUNT] = {
        let mut out = [usize::MAX; JOINT_COUNT];
        let mut i = 0;
        while i < 15 {
            out[KEY_JOINTS[i] as usize] = key_slot(KEY_JOINTS[i]);
            i += 1;
        }
        out
    };
    SLOTS[j.index()]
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
        // `cost` leaves the FK of `pose` in `self.global`, which `linearize` reuses.
        let mut cost = self.cost(skel, pose, targets, w);
        self.linearize(pose, targets, w);
        let initial = cost;
        let mut lambda = s.damping;
        let mut iterations = 0;
        while iterations < s.max_iterations {
            iterations += 1;
            let mut accepted = false;
            for _ in 0..8 {
                // Only the profile of the lower triangle is read by the factorisation.
                for (i, &s0) in SYS_START.iter().enumerate() {
                    let row = i * SYS;
                    self.system[row + s0..=row + i].copy_from_slice(&self.jtj[row + s0..=row + i]);
                    self.system[row + i] += lambda * self.jtj[row + i] + 1e-9;
                }
                for (i, &k) in SYS_INDEX.iter().enumerate() {
                    if k != usize::MAX {
                        self.rhs[k] = -self.jtr[i];
                    }
                }
                if !profile_cholesky_solve(&mut self.system, &mut self.rhs, &SYS_START) {
                    lambda *= 10.0;
                    continue;
                }
                for (i, &k) in SYS_INDEX.iter().enumerate() {
                    self.delta[i] = if k != usize::MAX {
                        self.rhs[k]
                    } else {
                        let d = self.jtj_free[i];
                        -self.jtr[i] / (d + (lambda * d + 1e-9))
                    };
                }
                let mut trial = *pose;
                apply(&mut trial, &self.delta, s.step as f64);
                let trial_cost = self.cost(skel, &trial, targets, w);
                if trial_cost < cost {
                    *pose = trial;
                    let drop = (cost - trial_cost) / cost.max(1e-30);
                    cost = trial_cost;
                    lambda = (lambda * 0.3).max(1e-9);
                    accepted = true;
                    if drop < s.tolerance as f64 || iterations == s.max_iterations {
                        // Converged or out of iterations: no further step needs the
                        // linearisation at the new pose.
                        return SolveReport {
                            iterations,
                            initial_cost: initial,
                            final_cost: cost,
                        };
                    }
                    // `self.global` holds the FK of the accepted pose.
                    self.linearize(pose, targets, w);
                    break;
                }
                // Rejected: the linearisation at `pose` stays valid; only the damping grows.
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

    /// The cost of `pose` against `targets` (to pick a start among candidates).
    pub fn cost_of(&mut self, skel: &Skeleton, pose: &Pose, targets: &Targets, w: &Weights) -> f64 {
        self.cost(skel, pose, targets, w)
    }

    /// The cost at `pose`; leaves its FK in `self.global`.
    fn cost(&mut self, skel: &Skeleton, pose: &Pose, t: &Targets, w: &Weights) -> f64 {
        skel.forward_into(pose, &mut self.global);
        let mut c = 0.0;
        residuals(&self.global, pose, t, w, |r| c += (r as f64) * (r as f64));
        c
    }

    /// Fill the lower triangle of JᵀJ and Jᵀr at `pose`, whose FK is in `self.global`. Each key
    /// joint's rows only touch the hips translation and its chain's rotations, so JᵀJ is built
    /// from those dense blocks.
    fn linearize(&mut self, pose: &Pose, t: &Targets, w: &Weights) {
        for (i, &s0) in SYS_START.iter().enumerate() {
            self.jtj[i * SYS + s0..=i * SYS + i].fill(0.0);
        }
        self.jtj_free.iter_mut().for_each(|x| *x = 0.0);
        self.jtr.iter_mut().for_each(|x| *x = 0.0);
        let g = &self.global;
        let (jtj, jtj_free, jtr) = (&mut self.jtj, &mut self.jtj_free, &mut self.jtr);
        // World rotation axes of every joint, once per linearisation (columns of its matrix).
        let axes: [[Vec3; 3]; JOINT_COUNT] = std::array::from_fn(|a| {
            let m = glam::Mat3::from_quat(g.rotations[a]);
            [m.x_axis, m.y_axis, m.z_axis]
        });
        let mut block = Block::ZERO;
        for (i, &j) in KEY_JOINTS.iter().enumerate() {
            let wk = if is_trunk(j) { w.trunk } else { w.limbs }.sqrt();
            let wo = wk * w.orientation.sqrt();
            let want = t.key[i];
            block.position(g, &axes, j, want.position, wk, 0);
            block.axis(g, &axes, j, Vec3::Y, want.up, wo, 3);
            block.axis(g, &axes, j, Vec3::Z, want.forward, wo, 6);
            let (cols, n) = &KEY_COLUMNS[i];
            block.accumulate(&cols[..*n], jtj, jtr);
        }
        let mut block = Block::ZERO;
        for (side, hand) in [(0, Joint::LeftHand), (1, Joint::RightHand)] {
            if let Some(target) = t.hands[side] {
                block.position(g, &axes, hand, target, w.hands.sqrt(), 0);
                let (cols, n) = &KEY_COLUMNS[key_slot_runtime(hand)];
                block.accumulate(&cols[..*n], jtj, jtr);
            }
        }
        for (prev, weight, share) in t.poses(w).into_iter().flatten() {
            // A pose term's Jacobian is the identity (times its weight).
            let mut add = |i: usize, r: f32| {
                let wr = (weight * share[param_joint(i)]).sqrt();
                let s = wr as f64;
                match SYS_INDEX[i] {
                    usize::MAX => jtj_free[i] += s * s,
                    k => jtj[k * SYS + k] += s * s,
                }
                jtr[i] += s * (wr * r) as f64;
            };
            pose_residuals(pose, prev, &mut add);
        }
    }
}

/// The joint a parameter belongs to (the hips translation to the hips).
fn param_joint(i: usize) -> usize {
    i.saturating_sub(3) / 3
}

/// `pose ⊖ prev` per parameter: hips translation, then one rotation vector per joint.
fn pose_residuals(pose: &Pose, prev: &Pose, mut visit: impl FnMut(usize, f32)) {
    let d = pose.hips - prev.hips;
    for c in 0..3 {
        visit(c, d[c]);
    }
    for j in 0..JOINT_COUNT {
        let d = log(prev.rotations[j].inverse() * pose.rotations[j]);
        for c in 0..3 {
            visit(3 + 3 * j + c, d[c]);
        }
    }
}

/// Visit every weighted residual (the cost is the sum of their squares; `Solver::linearize`
/// builds the same residuals with their Jacobian).
fn residuals(g: &GlobalPose, pose: &Pose, t: &Targets, w: &Weights, mut visit: impl FnMut(f32)) {
    for (i, &j) in KEY_JOINTS.iter().enumerate() {
        let wk = if is_trunk(j) { w.trunk } else { w.limbs }.sqrt();
        let wo = wk * w.orientation.sqrt();
        let want = t.key[i];
        let p = g.position(j) - want.position;
        let r = g.rotations[j.index()];
        let u = r * Vec3::Y - want.up;
        let f = r * Vec3::Z - want.forward;
        for c in 0..3 {
            visit(wk * p[c]);
            visit(wo * u[c]);
            visit(wo * f[c]);
        }
    }
    for (side, hand) in [(0, Joint::LeftHand), (1, Joint::RightHand)] {
        if let Some(target) = t.hands[side] {
            let wh = w.hands.sqrt();
            let d = g.position(hand) - target;
            for c in 0..3 {
                visit(wh * d[c]);
            }
        }
    }
    for (prev, weight, share) in t.poses(w).into_iter().flatten() {
        pose_residuals(pose, prev, |i, r| {
            visit((weight * share[param_joint(i)]).sqrt() * r)
        });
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
                prior: None,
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
                prior: None,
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
    fn uncoupled_end_joints_follow_only_the_regularizer() {
        // HeadEnd/LeftHandEnd/RightHandEnd rotations move nothing measured: they stay put
        // without a previous pose and are pulled toward it with one.
        let skel = Skeleton::default();
        let truth = target_pose(&skel);
        let key = key_of(&skel, &truth);
        let mut start = truth;
        for j in [Joint::HeadEnd, Joint::LeftHandEnd, Joint::RightHandEnd] {
            start.rotations[j.index()] = Quat::from_rotation_x(0.5);
        }
        let angle =
            |p: &Pose, j: Joint| p.rotations[j.index()].angle_between(truth.rotations[j.index()]);
        for previous in [None, Some(&truth)] {
            let mut pose = start;
            Solver::default().solve(
                &skel,
                &mut pose,
                &Targets {
                    key: &key,
                    hands: [None; 2],
                    previous,
                    prior: None,
                },
                &Weights::default(),
                &LmSettings::default(),
            );
            for j in [Joint::HeadEnd, Joint::LeftHandEnd, Joint::RightHandEnd] {
                let (before, after) = (angle(&start, j), angle(&pose, j));
                if previous.is_none() {
                    assert!((after - before).abs() < 1e-5, "{j:?} {before} → {after}");
                } else {
                    assert!(after < 0.5 * before, "{j:?} {before} → {after}");
                }
            }
        }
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
                    prior: None,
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

    #[test]
    fn normal_equations_match_finite_differences_and_stay_in_the_profile() {
        // JᵀJ and Jᵀr from the analytic blocks against those of a central-difference Jacobian
        // of the residuals, entry by entry: entries outside the profile must be zero, since
        // the factorisation never reads them.
        let skel = Skeleton::default();
        let pose = target_pose(&skel);
        let mut other = pose;
        other.hips += Vec3::new(0.02, -0.03, 0.01);
        other.rotations[Joint::LeftArm.index()] = Quat::from_rotation_z(0.3);
        other.rotations[Joint::RightLeg.index()] = Quat::from_rotation_x(1.0);
        let key = key_of(&skel, &other);
        let g = skel.forward(&other);
        let shares = [0.7; JOINT_COUNT];
        let t = Targets {
            key: &key,
            hands: [
                Some(g.position(Joint::LeftHand)),
                Some(g.position(Joint::RightHand)),
            ],
            // At the pose itself the pose terms' Jacobian is exactly the identity the solver uses.
            previous: Some(&pose),
            prior: Some((&pose, &shares)),
        };
        let w = Weights {
            prior: 0.5,
            ..Default::default()
        };
        let mut solver = Solver::default();
        solver.cost(&skel, &pose, &t, &w);
        solver.linearize(&pose, &t, &w);
        let res = |q: &Pose| {
            let mut r = Vec::new();
            residuals(&skel.forward(q), q, &t, &w, |v| r.push(v as f64));
            r
        };
        let r0 = res(&pose);
        let h = 1e-3;
        let jac: Vec<Vec<f64>> = (0..PARAMS)
            .map(|p| {
                let mut d = [0.0; PARAMS];
                d[p] = 1.0;
                let (mut a, mut b) = (pose, pose);
                apply(&mut a, &d, h);
                apply(&mut b, &d, -h);
                res(&a)
                    .iter()
                    .zip(res(&b))
                    .map(|(x, y)| (x - y) / (2.0 * h))
                    .collect()
            })
            .collect();
        let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(a, b)| a * b).sum::<f64>();
        for p in 0..PARAMS {
            let jtr = dot(&jac[p], &r0);
            let tol = |x: f64| 5e-3 * (1.0 + x.abs());
            assert!(
                (solver.jtr[p] - jtr).abs() < tol(jtr),
                "Jᵀr[{p}] {} vs {jtr}",
                solver.jtr[p]
            );
            for q in 0..PARAMS {
                let want = dot(&jac[p], &jac[q]);
                let got = match (SYS_INDEX[p], SYS_INDEX[q]) {
                    (usize::MAX, _) | (_, usize::MAX) if p == q => solver.jtj_free[p],
                    (usize::MAX, _) | (_, usize::MAX) => 0.0,
                    (a, b) if a.min(b) < SYS_START[a.max(b)] => 0.0,
                    (a, b) => solver.jtj[a.max(b) * SYS + a.min(b)],
                };
                assert!(
                    (got - want).abs() < tol(want),
                    "JᵀJ[{p}][{q}] {got} vs {want}"
                );
            }
        }
    }
}
