//! Format-neutral clips: [`MotionClip`] (world transforms of any source rig, as imported) and
//! [`CanonicalClip`] (local poses of the canonical skeleton, as synthesized or solved).
//!
//! **From a source rig to the canonical skeleton.** Positions are simple: a mapped canonical
//! joint takes its source joint's world position, and the derived ones (end joints, Spine1, a
//! missing neck, clavicle or wrist) come from [`JointMap::derive_missing`]. Rotations need a
//! *rest-pose correction*: a source joint's world rotation is relative to the source's own bind
//! pose (for BVH: the pose the OFFSETs define, every rotation the identity, whatever shape that
//! is — A-pose, facing +X, lying in a Z-up world), while a canonical rotation is relative to the
//! canonical T-pose facing +Z. Copying source rotations would give key-joint up/forward vectors
//! (p^key) that disagree with the positions. So, per mapped canonical joint j, we compute once
//!
//! ```text
//! C_j = B_j⁻¹ · A_j        R_canonical_j(t) = R_source_j(t) · C_j
//! ```
//!
//! where `B_j` is the source joint's bind world rotation (identity for BVH, non-trivial for
//! rigs with oriented bones such as FBX/glTF) and `A_j` is the world rotation taking the
//! canonical rest bone of j onto the source's bind bone: its primary axis is the bone from j
//! toward its canonical child (Spine2 → Neck; the hips use the hip axis LeftUpLeg − RightUpLeg),
//! its twist is fixed by the body axis (from the hips: left, up = Neck − Hips, forward) most
//! perpendicular to the bone. Consequences:
//! - a source in its bind pose yields `A_j`: the identity when the bind pose is a T-pose facing
//!   +Z (Mixamo, CMU), whatever the source's own joint axes;
//! - in every frame `R_canonical_j · (canonical bone of j)` points along the source bone, so
//!   canonical forward kinematics of the corrected rotations reproduces the source's bone
//!   directions (exactly when no unmapped source joint sits between j and its child).
//!
//! The correction uses only the bind pose, never frame 0.

use super::bvh::{BvhFile, BvhImport};
use crate::skeleton::mapping::RigShape;
use crate::skeleton::{
    GlobalPose, JOINT_COUNT, Joint, JointMap, JointOverrides, JointSource, OverrideError, Pose,
    Proposal, Skeleton, UnmappedJoints,
};
use glam::{Mat3, Quat, Vec3};

/// Below this length (metres) a bone or axis is degenerate.
const MIN_LENGTH: f32 = 1e-6;

/// A clip of any rig: world transforms per source joint and frame, in metres, Y up.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionClip {
    pub fps: f32,
    pub joint_names: Vec<String>,
    /// Parent index per source joint (`None` for roots).
    pub parents: Vec<Option<usize>>,
    /// World transform of each source joint in the rig's bind pose.
    pub bind: Vec<(Vec3, Quat)>,
    /// `frames[f][i]`: world (position, rotation) of source joint i in frame f.
    pub frames: Vec<Vec<(Vec3, Quat)>>,
}

/// A clip of the canonical skeleton: local poses (hips world, others parent-relative).
#[derive(Clone, Debug, PartialEq)]
pub struct CanonicalClip {
    pub fps: f32,
    pub skeleton: Skeleton,
    pub poses: Vec<Pose>,
}

impl MotionClip {
    /// Evaluate every frame of a BVH file, converted to metres and Y up by `import`.
    pub fn from_bvh(file: &BvhFile, import: &BvhImport) -> MotionClip {
        let mut scratch = Vec::with_capacity(file.joints.len());
        let frames = (0..file.frames.len())
            .map(|f| {
                file.global_pose_into(f, &mut scratch);
                scratch.iter().map(|&t| import.apply(t)).collect()
            })
            .collect();
        MotionClip {
            fps: file.fps(),
            joint_names: file.joints.iter().map(|j| j.name.clone()).collect(),
            parents: file.joints.iter().map(|j| j.parent).collect(),
            bind: file
                .bind_pose()
                .into_iter()
                .map(|t| import.apply(t))
                .collect(),
            frames,
        }
    }

    /// A clip of one rig with one frame, all joints at the origin, for a caller that converts
    /// a live stream frame by frame: it writes each frame into `frames[0]`.
    pub fn live(
        fps: f32,
        joint_names: Vec<String>,
        parents: Vec<Option<usize>>,
        bind: Vec<(Vec3, Quat)>,
    ) -> MotionClip {
        let frame = vec![(Vec3::ZERO, Quat::IDENTITY); joint_names.len()];
        MotionClip {
            fps,
            joint_names,
            parents,
            bind,
            frames: vec![frame],
        }
    }

    pub fn len(&self) -> usize {
        self.frames.len()
    }

    /// Vertical extent of the bind pose's joints (metres): the character's height for rigs
    /// with a head-top joint, a little less without one.
    pub fn bind_height(&self) -> f32 {
        let (lo, hi) = self
            .bind
            .iter()
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), (p, _)| {
                (lo.min(p.y), hi.max(p.y))
            });
        if hi >= lo { hi - lo } else { 0.0 }
    }

    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// Read `SOURCE → CANONICAL` joint overrides against this clip's joint names.
    pub fn overrides<K: AsRef<str>, V: AsRef<str>>(
        &self,
        pairs: impl IntoIterator<Item = (K, V)>,
    ) -> Result<JointOverrides, OverrideError> {
        JointOverrides::parse(&self.joint_names, pairs)
    }

    /// The automatic mapping of this clip's rig with `overrides` applied, complete or not.
    pub fn propose_map(&self, overrides: &JointOverrides) -> Proposal {
        let positions: Vec<Vec3> = self.bind.iter().map(|b| b.0).collect();
        let rig = RigShape {
            names: &self.joint_names,
            parents: &self.parents,
            positions: &positions,
        };
        JointMap::propose(&rig, overrides)
    }

    /// Map this clip's rig onto the canonical skeleton (automatic, `overrides` winning).
    pub fn joint_map(&self, overrides: &JointOverrides) -> Result<JointMap, UnmappedJoints> {
        self.propose_map(overrides).into_map()
    }

    /// The source joint a canonical joint is taken from, if mapped and in range.
    fn source(&self, map: &JointMap, j: Joint) -> Option<usize> {
        match map.sources[j.index()] {
            JointSource::Mapped(i) if i < self.bind.len() => Some(i),
            _ => None,
        }
    }

    /// Per canonical joint, the rest-pose correction `C_j` (module doc); identity for
    /// joints that are not mapped.
    pub fn rest_correction(&self, map: &JointMap) -> [Quat; JOINT_COUNT] {
        let canonical = Skeleton::default();
        let can = canonical.forward(&canonical.rest_pose()).positions;
        let src: [Option<Vec3>; JOINT_COUNT] =
            Joint::ALL.map(|j| self.source(map, j).map(|i| self.bind[i].0));
        let pair = |a: Joint, b: Joint| match (src[a.index()], src[b.index()]) {
            (Some(pa), Some(pb)) => Some((can[b.index()] - can[a.index()], pb - pa)),
            _ => None,
        };
        // The body frame: canonical (X left, Y up, Z forward) onto the source's; up from the
        // head where the rig has no neck.
        let up = pair(Joint::Hips, Joint::Neck).or_else(|| pair(Joint::Hips, Joint::Head));
        let body = pair(Joint::RightUpLeg, Joint::LeftUpLeg)
            .zip(up)
            .and_then(|((lc, ls), (uc, us))| align(lc, uc, ls, us))
            .unwrap_or(Quat::IDENTITY);
        let mut out = [Quat::IDENTITY; JOINT_COUNT];
        for j in Joint::ALL {
            let Some(i) = self.source(map, j) else {
                continue;
            };
            let a = if j == Joint::Hips {
                body
            } else {
                bone_pair(j, &src)
                    .and_then(|(a, b)| pair(a, b))
                    .and_then(|(dc, ds)| {
                        let (dcn, dsn) = (dc.normalize_or_zero(), ds.normalize_or_zero());
                        // The body axis most perpendicular to the bone on both sides.
                        let e = [Vec3::Z, Vec3::X, Vec3::Y]
                            .into_iter()
                            .min_by(|&e1, &e2| {
                                let score = |e: Vec3| dcn.dot(e).abs().max(dsn.dot(body * e).abs());
                                score(e1).total_cmp(&score(e2))
                            })
                            .unwrap_or(Vec3::Z);
                        align(dc, e, ds, body * e)
                    })
                    .unwrap_or(body)
            };
            out[j.index()] = (self.bind[i].1.conjugate() * a).normalize();
        }
        out
    }

    /// Canonical world transforms of every frame (see the module doc for rotations).
    ///
    /// Panics if `map` refers to source joints this clip does not have (a map resolved from
    /// other names).
    pub fn to_canonical(&self, map: &JointMap) -> Vec<GlobalPose> {
        self.check_map(map);
        let correction = self.rest_correction(map);
        (0..self.frames.len())
            .map(|f| {
                let mut g = GlobalPose::default();
                self.canonical_frame_into(f, map, &correction, &mut g);
                g
            })
            .collect()
    }

    /// One frame of [`MotionClip::to_canonical`] into a caller-owned buffer, with a correction
    /// computed once by [`MotionClip::rest_correction`]. Unmapped joints that the map does
    /// not derive are left at the origin.
    pub fn canonical_frame_into(
        &self,
        frame: usize,
        map: &JointMap,
        correction: &[Quat; JOINT_COUNT],
        out: &mut GlobalPose,
    ) {
        *out = GlobalPose::default();
        let src = &self.frames[frame];
        for j in Joint::ALL {
            if let JointSource::Mapped(i) = map.sources[j.index()]
                && let Some(&(p, r)) = src.get(i)
            {
                out.positions[j.index()] = p;
                out.rotations[j.index()] = (r * correction[j.index()]).normalize();
            }
        }
        map.derive_missing(out);
    }

    /// Canonical local poses of every frame: the hips at the source hips, local rotations
    /// from the corrected world rotations. Forward kinematics on `skeleton` then keeps the
    /// source's bone directions with the canonical bone lengths.
    pub fn to_canonical_poses(&self, map: &JointMap) -> Vec<Pose> {
        self.to_canonical(map).iter().map(local_pose).collect()
    }

    fn check_map(&self, map: &JointMap) {
        for (j, s) in Joint::ALL.iter().zip(&map.sources) {
            if let JointSource::Mapped(i) = *s {
                assert!(
                    i < self.joint_names.len(),
                    "joint map sends {} to source joint {i}, but the clip has {} joints",
                    j.name(),
                    self.joint_names.len()
                );
            }
        }
    }
}

/// The local pose whose forward kinematics has these world rotations (hips at `g`'s hips).
pub fn local_pose(g: &GlobalPose) -> Pose {
    let mut pose = Pose::rest(g.positions[Joint::Hips.index()]);
    for j in Joint::ALL {
        let r = g.rotations[j.index()];
        pose.rotations[j.index()] = match j.parent() {
            None => r,
            Some(p) => (g.rotations[p.index()].conjugate() * r).normalize(),
        };
    }
    pose
}

/// The canonical bone (from, to) that defines joint j's primary axis, with both ends known in
/// the source: toward its child (Spine2 → Neck), walking down past derived joints; the bone
/// into j for joints without a known child (end joints, hands without a hand end).
fn bone_pair(j: Joint, src: &[Option<Vec3>; JOINT_COUNT]) -> Option<(Joint, Joint)> {
    let known = |k: Joint| src[k.index()].is_some();
    let mut child = main_child(j);
    while let Some(c) = child {
        if known(c) {
            return Some((j, c));
        }
        child = main_child(c);
    }
    j.parent().filter(|&p| known(p)).map(|p| (p, j))
}

/// The child that continues a joint's chain (none for the hips, which branch three ways).
fn main_child(j: Joint) -> Option<Joint> {
    match j {
        Joint::Hips => None,
        Joint::Spine2 => Some(Joint::Neck),
        _ => Joint::ALL.into_iter().find(|c| c.parent() == Some(j)),
    }
}

/// An orthonormal frame with its first axis along `primary` and its second in the plane of
/// `primary` and `secondary`; `None` when either is degenerate or they are parallel.
fn frame(primary: Vec3, secondary: Vec3) -> Option<Mat3> {
    if primary.length() < MIN_LENGTH {
        return None;
    }
    let p = primary.normalize();
    let s = secondary - p * p.dot(secondary);
    let sl = secondary.length();
    if sl < MIN_LENGTH || s.length() < 1e-3 * sl {
        return None;
    }
    let s = s.normalize();
    Some(Mat3::from_cols(p, s, p.cross(s)))
}

/// The rotation taking the frame of (p1, s1) onto the frame of (p2, s2).
fn align(p1: Vec3, s1: Vec3, p2: Vec3, s2: Vec3) -> Option<Quat> {
    let f1 = frame(p1, s1)?;
    let f2 = frame(p2, s2)?;
    Some(Quat::from_mat3(&(f2 * f1.transpose())).normalize())
}
