//! Retargeted canonical poses put back on a client's own rig ([`RigPoser`]): the world
//! transform and local rotation of every joint of the rig a [`MotionClip`] was read from, as a
//! game engine drives its skeleton. It is the inverse of the read path of [`super::clip`],
//! for rigs given as world transforms (a gRPC skeleton) rather than as a BVH file
//! ([`super::rig`] writes those):
//! - a joint mapped by canonical joint j gets the world rotation `R_canonical_j · C_j⁻¹`
//!   (`C_j`: the rest correction; the first canonical joint in [`Joint::ALL`] order wins when
//!   several map to one joint);
//! - an unmapped joint (fingers, a twist bone, a prop, a `Reference` root) keeps its local
//!   transform from the client's frame being answered;
//! - positions come from the client frame's own bone offsets (its bone lengths, not the
//!   canonical ones), and the tree holding the Hips is moved so that the Hips land on the
//!   canonical Hips position; other trees keep their positions.
//!
//! On the client's own frame (an unchanged retarget) it returns that frame.

use super::clip::MotionClip;
use crate::skeleton::{GlobalPose, JOINT_COUNT, Joint, JointMap, JointSource};
use glam::{Quat, Vec3};

/// Why a rig cannot be posed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RigPoseError {
    #[error("joint {index} `{joint}`: its parents form a cycle")]
    Cycle { index: usize, joint: String },
    #[error("joint {index} `{joint}`: parent {parent} is not a joint of the rig")]
    Parent {
        index: usize,
        joint: String,
        parent: usize,
    },
    #[error("joint map sends {joint} to joint {index}, but the rig has {joints} joints")]
    MapOutOfRange {
        joint: &'static str,
        index: usize,
        joints: usize,
    },
    #[error("joint map has no rig joint for Hips")]
    HipsNotMapped,
}

/// A client rig's joint tree and how each joint is posed, checked once per session.
#[derive(Clone, Debug)]
pub struct RigPoser {
    parents: Vec<Option<usize>>,
    /// Every joint after its parent.
    order: Vec<usize>,
    canonical_of: Vec<Option<Joint>>,
    /// `C_j⁻¹` per canonical joint.
    uncorrect: [Quat; JOINT_COUNT],
    hips: usize,
    /// Whether the joint is in the tree that holds the Hips.
    with_hips: Vec<bool>,
}

/// One frame on the client's rig, in the clip's space (metres, Y up), joint order as read.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RigPose {
    /// World transform per joint.
    pub world: Vec<(Vec3, Quat)>,
    /// Rotation relative to the parent's world rotation; a root's is its world rotation.
    pub local: Vec<Quat>,
}

impl RigPose {
    /// World position of the root of the tree that holds the Hips: the rig's translation.
    pub fn root_position(&self, poser: &RigPoser) -> Vec3 {
        let mut j = poser.hips;
        while let Some(p) = poser.parents[j] {
            j = p;
        }
        self.world[j].0
    }
}

impl RigPoser {
    /// `clip`'s rig, read with `map` and its rest `correction`
    /// ([`MotionClip::rest_correction`]).
    pub fn new(
        clip: &MotionClip,
        map: &JointMap,
        correction: &[Quat; JOINT_COUNT],
    ) -> Result<RigPoser, RigPoseError> {
        let n = clip.parents.len();
        let order = parents_first(&clip.parents, &clip.joint_names)?;
        let mut canonical_of = vec![None; n];
        let mut uncorrect = [Quat::IDENTITY; JOINT_COUNT];
        for j in Joint::ALL {
            if let JointSource::Mapped(index) = map.sources[j.index()] {
                if index >= n {
                    return Err(RigPoseError::MapOutOfRange {
                        joint: j.name(),
                        index,
                        joints: n,
                    });
                }
                canonical_of[index].get_or_insert(j);
                uncorrect[j.index()] = correction[j.index()].normalize().inverse();
            }
        }
        let hips = match map.sources[Joint::Hips.index()] {
            JointSource::Mapped(i) => i,
            _ => return Err(RigPoseError::HipsNotMapped),
        };
        let tree_root = |mut j: usize| {
            while let Some(p) = clip.parents[j] {
                j = p;
            }
            j
        };
        let hips_root = tree_root(hips);
        let with_hips = (0..n).map(|j| tree_root(j) == hips_root).collect();
        Ok(RigPoser {
            parents: clip.parents.clone(),
            order,
            canonical_of,
            uncorrect,
            hips,
            with_hips,
        })
    }

    pub fn joint_count(&self) -> usize {
        self.parents.len()
    }

    /// `pose` (a canonical world pose) on the rig; `frame`: the client frame it answers
    /// (world transform per rig joint), whose unmapped joints and bone offsets are kept.
    pub fn pose_into(&self, pose: &GlobalPose, frame: &[(Vec3, Quat)], out: &mut RigPose) {
        let n = self.joint_count();
        debug_assert_eq!(frame.len(), n);
        out.world.clear();
        out.world.resize(n, (Vec3::ZERO, Quat::IDENTITY));
        out.local.clear();
        out.local.resize(n, Quat::IDENTITY);
        for &i in &self.order {
            let (sp, sq) = frame[i];
            let parent = self.parents[i].map(|p| (p, out.world[p], frame[p]));
            let rotation = match (self.canonical_of[i], parent) {
                (Some(j), _) => (pose.rotations[j.index()] * self.uncorrect[j.index()]).normalize(),
                (None, Some((_, (_, wq), (_, fq)))) => (wq * fq.inverse() * sq).normalize(),
                (None, None) => sq,
            };
            let position = match parent {
                Some((_, (wp, wq), (fp, fq))) => wp + wq * (fq.inverse() * (sp - fp)),
                None => sp,
            };
            out.world[i] = (position, rotation);
            out.local[i] = match parent {
                Some((_, (_, wq), _)) => (wq.inverse() * rotation).normalize(),
                None => rotation,
            };
        }
        let shift = pose.positions[Joint::Hips.index()] - out.world[self.hips].0;
        for (w, &moved) in out.world.iter_mut().zip(&self.with_hips) {
            if moved {
                w.0 += shift;
            }
        }
    }
}

/// Joint indices with every parent before its children, or the joint whose parents loop.
fn parents_first(parents: &[Option<usize>], names: &[String]) -> Result<Vec<usize>, RigPoseError> {
    let n = parents.len();
    let name = |i: usize| names.get(i).cloned().unwrap_or_default();
    let mut depth: Vec<Option<usize>> = vec![None; n];
    for start in 0..n {
        // Walk up to a joint of known depth (or a root), then fill the walked chain.
        let mut chain = Vec::new();
        let mut j = start;
        let base = loop {
            if let Some(d) = depth[j] {
                break d + 1;
            }
            if chain.len() > n {
                return Err(RigPoseError::Cycle {
                    index: start,
                    joint: name(start),
                });
            }
            chain.push(j);
            match parents[j] {
                None => break 0,
                Some(p) if p < n => j = p,
                Some(p) => {
                    return Err(RigPoseError::Parent {
                        index: j,
                        joint: name(j),
                        parent: p,
                    });
                }
            }
        };
        for (k, &c) in chain.iter().rev().enumerate() {
            depth[c] = Some(base + k);
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| depth[i]);
    Ok(order)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::bvh;

    /// A real recording's rig (fingers and end joints unmapped), under a turned `Reference`
    /// root, with a prop of its own as a second root.
    fn rig() -> (MotionClip, JointMap, [Quat; JOINT_COUNT]) {
        let text = include_str!("../../assets/real/sword_attack.bvh");
        let file = bvh::parse("sword_attack.bvh", text).unwrap();
        let mut clip = MotionClip::from_bvh(&file, &bvh::BvhImport::CENTIMETRES);
        clip.frames.truncate(40);
        let reference = (Vec3::new(0.3, 0.0, -0.2), Quat::from_rotation_y(1.1));
        let prop = (Vec3::new(1.0, 0.8, 0.0), Quat::from_rotation_x(0.3));
        clip.joint_names.insert(0, "Reference".into());
        clip.joint_names.push("Prop".into());
        let mut parents = vec![None];
        parents.extend(clip.parents.iter().map(|p| Some(p.map_or(0, |p| p + 1))));
        parents.push(None);
        clip.parents = parents;
        for f in clip.frames.iter_mut().chain([&mut clip.bind]) {
            f.insert(0, reference);
            f.push(prop);
        }
        let map = clip.joint_map(&Default::default()).unwrap();
        let correction = clip.rest_correction(&map);
        (clip, map, correction)
    }

    #[test]
    fn an_unchanged_pose_gives_back_the_clients_frame() {
        let (clip, map, correction) = rig();
        let poser = RigPoser::new(&clip, &map, &correction).unwrap();
        let canonical = clip.to_canonical(&map);
        let mut out = RigPose::default();
        for (f, pose) in canonical.iter().enumerate() {
            poser.pose_into(pose, &clip.frames[f], &mut out);
            for (i, (a, b)) in out.world.iter().zip(&clip.frames[f]).enumerate() {
                assert!(
                    a.0.distance(b.0) < 1e-5,
                    "frame {f} joint {i}: {a:?} vs {b:?}"
                );
                assert!(
                    a.1.angle_between(b.1) < 3e-3,
                    "frame {f} joint {i} {}: {}",
                    clip.joint_names[i],
                    a.1.angle_between(b.1)
                );
            }
            // Local rotations compose back to the world ones.
            for i in 0..poser.joint_count() {
                let world = match clip.parents[i] {
                    Some(p) => out.world[p].1 * out.local[i],
                    None => out.local[i],
                };
                assert!(world.angle_between(out.world[i].1) < 1e-3);
            }
        }
    }

    #[test]
    fn a_moved_pose_moves_the_rig_and_keeps_its_bones() {
        let (clip, map, correction) = rig();
        let poser = RigPoser::new(&clip, &map, &correction).unwrap();
        let mut pose = clip.to_canonical(&map)[0];
        let lift = Vec3::new(0.1, -0.2, 0.05);
        pose.positions[Joint::Hips.index()] += lift;
        let turn = Quat::from_rotation_y(0.4);
        let spine = Joint::Spine.index();
        pose.rotations[spine] = turn * pose.rotations[spine];
        let mut out = RigPose::default();
        poser.pose_into(&pose, &clip.frames[0], &mut out);
        let hips = match map.sources[Joint::Hips.index()] {
            JointSource::Mapped(i) => i,
            _ => unreachable!(),
        };
        let want = clip.frames[0][hips].0 + lift;
        assert!(out.world[hips].0.distance(want) < 1e-5);
        // Bone lengths are the rig's own.
        for i in 0..poser.joint_count() {
            if let Some(p) = clip.parents[i] {
                let before = clip.frames[0][i].0.distance(clip.frames[0][p].0);
                let after = out.world[i].0.distance(out.world[p].0);
                assert!((before - after).abs() < 1e-5, "joint {i}");
            }
        }
        assert!(
            out.root_position(&poser)
                .distance(clip.frames[0][0].0 + lift)
                < 1e-5
        );
        // The prop, a tree of its own, stays put.
        let prop = poser.joint_count() - 1;
        assert!(out.world[prop].0.distance(clip.frames[0][prop].0) < 1e-6);
    }

    #[test]
    fn looping_parents_are_refused() {
        let (mut clip, map, correction) = rig();
        clip.parents[2] = Some(3);
        clip.parents[3] = Some(2);
        let e = RigPoser::new(&clip, &map, &correction).unwrap_err();
        assert!(matches!(e, RigPoseError::Cycle { .. }), "{e}");
    }
}
