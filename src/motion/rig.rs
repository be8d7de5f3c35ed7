//! Retargeted motion written back onto the *input* rig of a BVH file ([`onto_source_rig`]), so
//! that the output opens in Blender with the input's joint names, hierarchy, OFFSETs, channel
//! layout and end sites — only the frames are new.
//!
//! It inverts the read path of [`super::clip`] (see its module doc for the rest-pose
//! correction `C_j`):
//!
//! ```text
//! read:   R_canonical_j(t) = A · R_file_i(t) · A⁻¹ · C_j        (A: BvhImport::axes)
//! write:  R_file_i(t)      = A⁻¹ · R_canonical_j(t) · C_j⁻¹ · A
//! ```
//!
//! for a source joint i mapped by canonical joint j (the first canonical joint, in
//! [`Joint::ALL`] order, when several map to the same source joint). Per output frame and
//! source joint, parents first:
//! - **rotation**: a mapped joint gets the world rotation above; its local rotation is
//!   `parent_world⁻¹ · world`, taken against the parent's world rotation *as the written
//!   channels evaluate* (so rounding never accumulates down a chain), decomposed in f64 into
//!   the joint's own rotation channel order (`Zrotation Xrotation Yrotation` means
//!   `Rz · Rx · Ry`; all six orders, exact through gimbal lock) and kept continuous with the
//!   previous frame (the equivalent angle triple and the 360° turn nearest to it; frame 0 is
//!   kept near the source's frame 0). A joint with fewer than three rotation channels gets
//!   the listed angles of a full decomposition (the rest of the rotation is lost). An
//!   unmapped joint (fingers, a `LHipJoint`, a prop) keeps its channel values — its local
//!   transform — from the source frame with the same index, clamped to the source's last
//!   frame, or its bind pose (OFFSET, no rotation) when the source has no frames.
//! - **translation**: the canonical Hips world position, brought back to file units and axes
//!   (the inverse of [`BvhImport::apply`]), is carried by the Hips joint's position channels,
//!   or, when it has none, by its nearest ancestor with position channels (a `Reference`
//!   root), solved so that the Hips land there. Other position channels of mapped joints
//!   keep their OFFSET values. Components without a channel cannot move: a rig with no
//!   position channels on the Hips or above plays in place.
//!
//! Only the canonical Hips position and the mapped joints' rotations are read from the
//! poses; their other positions (canonical bone lengths) are not used, the source's OFFSETs
//! are. Pure: no I/O, write the result with [`BvhFile::write`].

use super::bvh::{BvhFile, BvhImport, Channel};
use super::clip::MotionClip;
use super::euler::{decompose, dquat};
use crate::skeleton::{GlobalPose, JOINT_COUNT, Joint, JointMap, JointSource};
use glam::{Quat, Vec3};

/// Why [`onto_source_rig`] could not write the motion. Frame indices are 0-based output
/// frames (source frames for [`RigError::SourceRow`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RigError {
    #[error("fps must be positive and finite, got {fps}")]
    Fps { fps: f32 },
    #[error("import scale must be positive and finite, got {scale}")]
    Scale { scale: f32 },
    #[error("frame {frame}, joint {joint}: {field} is not finite")]
    NonFinite {
        frame: usize,
        /// Canonical joint name.
        joint: &'static str,
        /// `"position"` or `"rotation"` (a zero quaternion counts as non-finite).
        field: &'static str,
    },
    #[error("rest correction of joint {joint} is not a finite non-zero quaternion")]
    Correction { joint: &'static str },
    #[error("frame {frame}, joint `{joint}`: the written channels are not finite")]
    NonFiniteOutput {
        frame: usize,
        /// Source joint name.
        joint: String,
    },
    #[error("joint map sends {joint} to source joint {index}, but the file has {joints} joints")]
    MapOutOfRange {
        joint: &'static str,
        index: usize,
        joints: usize,
    },
    #[error("joint map has no source joint for Hips")]
    HipsNotMapped,
    #[error("source joint {index} `{joint}`: its parent does not precede it")]
    Hierarchy { index: usize, joint: String },
    #[error("source joint `{joint}`: a channel is listed twice")]
    RepeatedChannel { joint: String },
    #[error("source frame {frame}: {found} values, expected {expected} (one per channel)")]
    SourceRow {
        frame: usize,
        expected: usize,
        found: usize,
    },
}

/// A BVH file's rig as it was read: all that writing motion back onto it needs.
#[derive(Clone, Debug)]
pub struct SourceRig {
    pub file: BvhFile,
    pub import: BvhImport,
    pub map: JointMap,
    pub correction: [Quat; JOINT_COUNT],
}

impl SourceRig {
    /// The rig of `file` as read by `import` into `clip`, mapped by `map` (from
    /// [`MotionClip::joint_map`]); the rest correction is the clip's own
    /// ([`MotionClip::rest_correction`]), so writing back undoes exactly what reading did.
    pub fn new(file: BvhFile, import: BvhImport, clip: &MotionClip, map: JointMap) -> SourceRig {
        let correction = clip.rest_correction(&map);
        SourceRig {
            file,
            import,
            map,
            correction,
        }
    }

    /// `poses` on this rig ([`onto_source_rig`]).
    pub fn write(&self, poses: &[GlobalPose], fps: f32) -> Result<BvhFile, RigError> {
        onto_source_rig(
            &self.file,
            &self.import,
            &self.map,
            &self.correction,
            poses,
            fps,
        )
    }
}

/// Write `poses` onto `source`'s rig.
///
/// `source`: the parsed input file; `import`: how it was read (units/axes); `map` +
/// `correction`: as used to read it ([`super::clip::MotionClip::joint_map`],
/// [`super::clip::MotionClip::rest_correction`]); `poses`: the retargeted canonical world
/// poses (one [`GlobalPose`] per output frame, service space: metres, Y up); `fps`: output
/// frame rate. Returns a [`BvhFile`] with `source`'s joints (names, parents, offsets,
/// channels, end sites) and new frames; see the module doc for how each channel is filled.
pub fn onto_source_rig(
    source: &BvhFile,
    import: &BvhImport,
    map: &JointMap,
    correction: &[Quat; JOINT_COUNT],
    poses: &[GlobalPose],
    fps: f32,
) -> Result<BvhFile, RigError> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(RigError::Fps { fps });
    }
    if !(import.scale.is_finite() && import.scale > 0.0) {
        return Err(RigError::Scale {
            scale: import.scale,
        });
    }
    let rig = Rig::new(source, map, correction)?;
    let width = source.channel_count();
    for (frame, row) in source.frames.iter().enumerate() {
        if row.len() != width {
            return Err(RigError::SourceRow {
                frame,
                expected: width,
                found: row.len(),
            });
        }
    }
    let axes = import.axes();
    // Continuity reference per joint: the rotation channel values last written, in degrees,
    // starting from the source's frame 0.
    let mut reference: Vec<[f64; 3]> = rig
        .layout
        .iter()
        .map(|l| {
            let mut r = [0.0; 3];
            if let Some(row) = source.frames.first() {
                for (k, &(slot, _)) in l.rotations.iter().enumerate() {
                    r[k] = row[slot] as f64;
                }
            }
            r
        })
        .collect();
    let mut frames = Vec::with_capacity(poses.len());
    let mut world: Vec<(Vec3, Quat)> = Vec::with_capacity(source.joints.len());
    for (f, pose) in poses.iter().enumerate() {
        let hips_target = pose.positions[Joint::Hips.index()];
        if !hips_target.is_finite() {
            return Err(RigError::NonFinite {
                frame: f,
                joint: Joint::Hips.name(),
                field: "position",
            });
        }
        // The Hips in file units and axes: the inverse of `BvhImport::apply`.
        let hips_target = axes.conjugate() * hips_target / import.scale;
        let src_row = source
            .frames
            .get(f.min(source.frames.len().saturating_sub(1)))
            .map(Vec::as_slice);
        let mut row = vec![0.0f32; width];
        world.clear();
        for (i, joint) in source.joints.iter().enumerate() {
            let l = &rig.layout[i];
            let (pp, pr) = joint
                .parent
                .map_or((Vec3::ZERO, Quat::IDENTITY), |p| world[p]);
            // Translation: OFFSET components replaced by position channels, as `parse` reads.
            let mut t = joint.offset;
            for &(slot, axis) in &l.positions {
                let v = match (rig.canonical_of[i], src_row) {
                    (None, Some(src)) => src[slot],
                    _ => joint.offset[axis],
                };
                row[slot] = v;
                t[axis] = v;
            }
            // Rotation channels.
            match rig.canonical_of[i] {
                Some(j) => {
                    let r = pose.rotations[j.index()];
                    if !(r.is_finite() && r.length_squared() > 1e-12) {
                        return Err(RigError::NonFinite {
                            frame: f,
                            joint: j.name(),
                            field: "rotation",
                        });
                    }
                    if !l.rotations.is_empty() {
                        let w = dquat(axes).conjugate()
                            * dquat(r).normalize()
                            * dquat(correction[j.index()]).normalize().conjugate()
                            * dquat(axes);
                        let local = (dquat(pr).conjugate() * w).normalize();
                        let angles = decompose(local, &l.order, l.rotations.len(), reference[i]);
                        for (k, &(slot, _)) in l.rotations.iter().enumerate() {
                            row[slot] = angles[k] as f32;
                        }
                    }
                }
                None => {
                    for &(slot, _) in &l.rotations {
                        row[slot] = src_row.map_or(0.0, |src| src[slot]);
                    }
                }
            }
            for (k, &(slot, _)) in l.rotations.iter().enumerate() {
                reference[i][k] = row[slot] as f64;
            }
            // The local rotation exactly as readers evaluate the written channels.
            let r = l.rotations.iter().fold(Quat::IDENTITY, |r, &(slot, axis)| {
                r * Quat::from_axis_angle(Vec3::AXES[axis], row[slot].to_radians())
            });
            world.push((pp + pr * t, (pr * r).normalize()));
        }
        // Move the carrier so that the Hips land on the target; rotations, and the path from
        // the carrier down to the Hips, do not depend on the carrier's translation.
        if let Some(c) = rig.carrier {
            let pr = source.joints[c]
                .parent
                .map_or(Quat::IDENTITY, |p| world[p].1);
            let delta = pr.conjugate() * (hips_target - world[rig.hips].0);
            for &(slot, axis) in &rig.layout[c].positions {
                row[slot] += delta[axis];
            }
        }
        if let Some(i) =
            (0..source.joints.len()).find(|&i| rig.layout[i].slots().any(|s| !row[s].is_finite()))
        {
            return Err(RigError::NonFiniteOutput {
                frame: f,
                joint: source.joints[i].name.clone(),
            });
        }
        frames.push(row);
    }
    Ok(BvhFile {
        joints: source.joints.clone(),
        frame_time: 1.0 / fps,
        frames,
    })
}

/// Where one source joint's channels sit in a frame row.
struct Layout {
    /// (slot in the row, axis 0..3) of each position channel.
    positions: Vec<(usize, usize)>,
    /// (slot in the row, axis 0..3) of each rotation channel, in listed order.
    rotations: Vec<(usize, usize)>,
    /// The listed rotation axes followed by the missing ones (ascending): the order the
    /// joint's rotation is decomposed in.
    order: [usize; 3],
}

impl Layout {
    fn slots(&self) -> impl Iterator<Item = usize> + '_ {
        self.positions
            .iter()
            .chain(&self.rotations)
            .map(|&(s, _)| s)
    }
}

/// What the writer needs to know about the source rig, checked once.
struct Rig {
    layout: Vec<Layout>,
    /// The canonical joint each source joint is written from (the first that maps to it).
    canonical_of: Vec<Option<Joint>>,
    hips: usize,
    /// The joint whose position channels carry the Hips position: the Hips or the nearest
    /// ancestor with position channels.
    carrier: Option<usize>,
}

impl Rig {
    fn new(
        source: &BvhFile,
        map: &JointMap,
        correction: &[Quat; JOINT_COUNT],
    ) -> Result<Rig, RigError> {
        let n = source.joints.len();
        let mut layout = Vec::with_capacity(n);
        let mut slot = 0;
        for (index, joint) in source.joints.iter().enumerate() {
            if joint.parent.is_some_and(|p| p >= index) {
                return Err(RigError::Hierarchy {
                    index,
                    joint: joint.name.clone(),
                });
            }
            let mut positions = Vec::new();
            let mut rotations = Vec::new();
            for (k, &c) in joint.channels.iter().enumerate() {
                if joint.channels[..k].contains(&c) {
                    return Err(RigError::RepeatedChannel {
                        joint: joint.name.clone(),
                    });
                }
                let (axis, list) = match c {
                    Channel::Xposition => (0, &mut positions),
                    Channel::Yposition => (1, &mut positions),
                    Channel::Zposition => (2, &mut positions),
                    Channel::Xrotation => (0, &mut rotations),
                    Channel::Yrotation => (1, &mut rotations),
                    Channel::Zrotation => (2, &mut rotations),
                };
                list.push((slot, axis));
                slot += 1;
            }
            let mut order = [0; 3];
            let listed = rotations.iter().map(|&(_, a)| a);
            let missing = (0..3).filter(|a| !rotations.iter().any(|&(_, b)| b == *a));
            for (o, a) in order.iter_mut().zip(listed.chain(missing)) {
                *o = a;
            }
            layout.push(Layout {
                positions,
                rotations,
                order,
            });
        }
        let mut canonical_of = vec![None; n];
        for j in Joint::ALL {
            if let JointSource::Mapped(index) = map.sources[j.index()] {
                if index >= n {
                    return Err(RigError::MapOutOfRange {
                        joint: j.name(),
                        index,
                        joints: n,
                    });
                }
                let c = correction[j.index()];
                if !(c.is_finite() && c.length_squared() > 1e-12) {
                    return Err(RigError::Correction { joint: j.name() });
                }
                canonical_of[index].get_or_insert(j);
            }
        }
        let JointSource::Mapped(hips) = map.sources[Joint::Hips.index()] else {
            return Err(RigError::HipsNotMapped);
        };
        let mut carrier = Some(hips);
        while let Some(c) = carrier
            && layout[c].positions.is_empty()
        {
            carrier = source.joints[c].parent;
        }
        Ok(Rig {
            layout,
            canonical_of,
            hips,
            carrier,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::bvh::{BvhJoint, parse};
    use crate::motion::clip::MotionClip;
    use crate::motion::euler::tests::Rng;

    /// Angle between two rotations, accurate for small angles.
    fn rotation_error(a: Quat, b: Quat) -> f32 {
        let d = a * b.conjugate();
        2.0 * d.xyz().length().atan2(d.w.abs())
    }

    /// The order of a `CHANNELS` rotation list agrees with how the parser composes it.
    #[test]
    fn decomposition_matches_parsed_channels() {
        use Channel::*;
        let orders = [
            [Xrotation, Yrotation, Zrotation],
            [Xrotation, Zrotation, Yrotation],
            [Yrotation, Xrotation, Zrotation],
            [Yrotation, Zrotation, Xrotation],
            [Zrotation, Xrotation, Yrotation],
            [Zrotation, Yrotation, Xrotation],
        ];
        let q = Quat::from_euler(glam::EulerRot::XYZ, 0.7, -0.4, 2.5);
        for channels in orders {
            let text = format!(
                "HIERARCHY\nROOT A\n{{\n OFFSET 0 0 0\n CHANNELS 3 {} {} {}\n}}\nMOTION\nFrames: 0\nFrame Time: 0.1\n",
                channels[0], channels[1], channels[2]
            );
            let file = parse("t", &text).unwrap();
            let layout = &Rig::new(&file, &only_hips(), &[Quat::IDENTITY; JOINT_COUNT])
                .unwrap()
                .layout[0];
            let angles = decompose(dquat(q), &layout.order, 3, [0.0; 3]);
            let row: Vec<f32> = angles.iter().map(|&a| a as f32).collect();
            let file = BvhFile {
                frames: vec![row],
                ..file
            };
            let got = file.global_pose(0)[0].1;
            assert!(rotation_error(got, q) < 1e-5, "{channels:?}");
        }
    }

    /// A map with only the hips (joint 0) mapped, for single-joint files.
    fn only_hips() -> JointMap {
        let mut sources = [JointSource::Derived; JOINT_COUNT];
        sources[0] = JointSource::Mapped(0);
        JointMap {
            convention: crate::skeleton::RigConvention::Canonical,
            sources,
        }
    }

    /// A Mixamo-named rig in A-pose (arms 35° down, so the rest correction is not the
    /// identity), centimetres, Y up, with every rotation order somewhere, position channels on
    /// Spine (non-root), and unmapped joints: a hip joint between Hips and LeftUpLeg (CMU
    /// style, animated) and both thumbs.
    const RIG: &str = "HIERARCHY
ROOT mixamorig:Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT mixamorig:Spine
  {
    OFFSET 0 9.5 0.5
    CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation
    JOINT mixamorig:Spine1 { OFFSET 0 11.4 0 CHANNELS 3 Yrotation Xrotation Zrotation
      JOINT mixamorig:Spine2 { OFFSET 0 11.4 0 CHANNELS 3 Yrotation Zrotation Xrotation
        JOINT mixamorig:Neck { OFFSET 0 15.2 1 CHANNELS 3 Zrotation Yrotation Xrotation
          JOINT mixamorig:Head { OFFSET 0 10.45 0 CHANNELS 3 Xrotation Zrotation Yrotation
            JOINT mixamorig:HeadTop_End { OFFSET 0 22.8 0 CHANNELS 3 Zrotation Xrotation Yrotation
              End Site { OFFSET 0 5 0 }
            }
          }
        }
        JOINT mixamorig:LeftShoulder { OFFSET 3.8 11.4 0 CHANNELS 3 Zrotation Xrotation Yrotation
          JOINT mixamorig:LeftArm { OFFSET 13.3 1.9 0 CHANNELS 3 Xrotation Yrotation Zrotation
            JOINT mixamorig:LeftForeArm { OFFSET 21.8 -15.3 0 CHANNELS 3 Xrotation Yrotation Zrotation
              JOINT mixamorig:LeftHand { OFFSET 20.2 -14.2 0 CHANNELS 3 Zrotation Xrotation Yrotation
                JOINT mixamorig:LeftHandThumb1 { OFFSET 2 -1 3 CHANNELS 3 Zrotation Xrotation Yrotation
                  End Site { OFFSET 2 -1 2 }
                }
                JOINT mixamorig:LeftHandMiddle1 { OFFSET 7.8 -5.4 0 CHANNELS 3 Zrotation Xrotation Yrotation
                  End Site { OFFSET 3 -2 0 }
                }
              }
            }
          }
        }
        JOINT mixamorig:RightShoulder { OFFSET -3.8 11.4 0 CHANNELS 3 Zrotation Xrotation Yrotation
          JOINT mixamorig:RightArm { OFFSET -13.3 1.9 0 CHANNELS 3 Xrotation Yrotation Zrotation
            JOINT mixamorig:RightForeArm { OFFSET -21.8 -15.3 0 CHANNELS 3 Xrotation Yrotation Zrotation
              JOINT mixamorig:RightHand { OFFSET -20.2 -14.2 0 CHANNELS 3 Zrotation Xrotation Yrotation
                JOINT mixamorig:RightHandThumb1 { OFFSET -2 -1 3 CHANNELS 3 Zrotation Xrotation Yrotation
                  End Site { OFFSET -2 -1 2 }
                }
              }
            }
          }
        }
      }
    }
  }
  JOINT mixamorig:LeftHipJoint { OFFSET 4 -2 0 CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT mixamorig:LeftUpLeg { OFFSET 4.55 -2.75 0 CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT mixamorig:LeftLeg { OFFSET 0 -39.9 0 CHANNELS 3 Zrotation Xrotation Yrotation
        JOINT mixamorig:LeftFoot { OFFSET 0 -38 0 CHANNELS 3 Zrotation Xrotation Yrotation
          JOINT mixamorig:LeftToeBase { OFFSET 0 -5.7 12.35 CHANNELS 3 Zrotation Xrotation Yrotation
            End Site { OFFSET 0 0 6 }
          }
        }
      }
    }
  }
  JOINT mixamorig:RightUpLeg { OFFSET -8.55 -4.75 0 CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT mixamorig:RightLeg { OFFSET 0 -39.9 0 CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT mixamorig:RightFoot { OFFSET 0 -38 0 CHANNELS 3 Zrotation Xrotation Yrotation
        JOINT mixamorig:RightToeBase { OFFSET 0 -5.7 12.35 CHANNELS 3 Zrotation Xrotation Yrotation
          End Site { OFFSET 0 0 6 }
        }
      }
    }
  }
}
MOTION
Frames: 0
Frame Time: 0.0333333
";

    /// `rig` with `frames` frames of varied motion: large rotations (past ±90° on the first
    /// and last axes), a frame in gimbal lock on every joint, a moving root, and the non-root
    /// position channels at their OFFSET (as exporters write them). Written and parsed back,
    /// as a file on disk would be.
    fn animate(rig: BvhFile, frames: usize) -> BvhFile {
        let mut rng = Rng(0x1234_5678_9abc_def1);
        let rows = (0..frames)
            .map(|f| {
                let mut row = Vec::new();
                for j in &rig.joints {
                    let mut k = 0;
                    for &c in &j.channels {
                        let v = if c.is_rotation() {
                            k += 1;
                            match (k, f) {
                                (2, 3) => 90.0,
                                (2, _) => rng.range(-85.0, 85.0),
                                _ => rng.range(-170.0, 170.0),
                            }
                        } else if j.parent.is_none() {
                            match c {
                                Channel::Xposition => 100.0 * (f as f64 * 0.3).sin(),
                                Channel::Yposition => 90.0 + 5.0 * (f as f64).cos(),
                                _ => 7.0 * f as f64 - 20.0,
                            }
                        } else {
                            let axis = match c {
                                Channel::Xposition => 0,
                                Channel::Yposition => 1,
                                _ => 2,
                            };
                            j.offset[axis] as f64
                        };
                        row.push(v as f32);
                    }
                }
                row
            })
            .collect();
        let file = BvhFile {
            frames: rows,
            ..rig
        };
        let mut text = Vec::new();
        file.write(&mut text).unwrap();
        parse("input.bvh", std::str::from_utf8(&text).unwrap()).unwrap()
    }

    fn base_rig() -> BvhFile {
        parse("rig.bvh", RIG).unwrap()
    }

    /// World positions of joints and end sites (metres, Y up) and world rotations (Y up).
    fn world(file: &BvhFile, import: &BvhImport, f: usize) -> Vec<(Vec3, Quat)> {
        let g = file.global_pose(f);
        let mut out: Vec<(Vec3, Quat)> = g.iter().map(|&t| import.apply(t)).collect();
        for (j, &(p, r)) in file.joints.iter().zip(&g) {
            if let Some(e) = j.end_site {
                out.push(import.apply((p + r * e, r)));
            }
        }
        out
    }

    /// Read `input` to canonical, write it back with `onto_source_rig`, parse the written
    /// text: same hierarchy, same world positions (1 mm) and rotations per frame.
    fn round_trip(input: &BvhFile, import: BvhImport) -> (BvhFile, [Quat; JOINT_COUNT]) {
        let clip = MotionClip::from_bvh(input, &import);
        let map = clip.joint_map(&Default::default()).unwrap();
        let correction = clip.rest_correction(&map);
        let poses = clip.to_canonical(&map);
        let out = onto_source_rig(input, &import, &map, &correction, &poses, clip.fps).unwrap();
        let mut text = Vec::new();
        out.write(&mut text).unwrap();
        let out = parse("output.bvh", std::str::from_utf8(&text).unwrap()).unwrap();
        assert_eq!(
            out.joints, input.joints,
            "hierarchy, offsets, channels, end sites"
        );
        assert_eq!(out.frames.len(), input.frames.len());
        assert!((out.frame_time - input.frame_time).abs() < 1e-9);
        for f in 0..input.frames.len() {
            let (want, got) = (world(input, &import, f), world(&out, &import, f));
            for (k, (w, g)) in want.iter().zip(&got).enumerate() {
                let d = (w.0 - g.0).length();
                assert!(d < 1e-3, "frame {f}, point {k}: {} vs {} ({d} m)", w.0, g.0);
                let e = rotation_error(w.1, g.1);
                assert!(e < 1e-3, "frame {f}, point {k}: rotation off by {e} rad");
            }
        }
        (out, correction)
    }

    #[test]
    fn round_trip_mixamo_like_rig() {
        let input = animate(base_rig(), 12);
        let (out, correction) = round_trip(&input, BvhImport::CENTIMETRES);
        // The A-pose arms need a correction, so the test exercises C_j⁻¹.
        let arm = correction[Joint::LeftArm.index()];
        assert!(rotation_error(arm, Quat::IDENTITY) > 0.5, "{arm}");
        // The unmapped joints keep their channel values; Spine's positions stay its OFFSET.
        for name in ["LeftHandThumb1", "RightHandThumb1", "LeftHipJoint"] {
            let i = input.joint_index(&format!("mixamorig:{name}")).unwrap();
            let start: usize = input.joints[..i].iter().map(|j| j.channels.len()).sum();
            for f in 0..input.frames.len() {
                assert_eq!(
                    out.frames[f][start..start + 3],
                    input.frames[f][start..start + 3]
                );
            }
        }
        let spine = &out.frames[5][6..9];
        assert_eq!(spine, &[0.0, 9.5, 0.5]);
    }

    /// The same rig lying in a Z-up world (3ds Max / Blender without axis conversion),
    /// centimetres.
    #[test]
    fn round_trip_z_up_centimetres() {
        let mut rig = base_rig();
        // Service (x, y, z) is file (x, −z, y).
        let to_z_up = |v: Vec3| Vec3::new(v.x, -v.z, v.y);
        for j in &mut rig.joints {
            j.offset = to_z_up(j.offset);
            j.end_site = j.end_site.map(to_z_up);
        }
        let input = animate(rig, 10);
        let import = BvhImport {
            scale: 0.01,
            z_up: true,
        };
        let (_, correction) = round_trip(&input, import);
        // Read as Z up, the bind pose stands upright: the hips' correction is small, so the
        // axis change (not C_j) is what a writer must undo here.
        assert!(rotation_error(correction[Joint::Hips.index()], Quat::IDENTITY) < 0.1);
    }

    /// A `Reference` root above the Hips carries the translation when the Hips have only
    /// rotation channels; the rig is in metres.
    #[test]
    fn round_trip_translation_on_an_ancestor() {
        let mut rig = base_rig();
        for j in &mut rig.joints {
            j.parent = Some(j.parent.map_or(0, |p| p + 1));
            j.offset /= 100.0;
            j.end_site = j.end_site.map(|e| e / 100.0);
        }
        rig.joints[0].channels.drain(..3);
        rig.joints[0].offset = Vec3::new(0.0, 0.9, 0.0);
        rig.joints.insert(
            0,
            BvhJoint {
                name: "Reference".to_string(),
                parent: None,
                offset: Vec3::new(0.1, 0.0, -0.2),
                channels: vec![
                    Channel::Xposition,
                    Channel::Yposition,
                    Channel::Zposition,
                    Channel::Yrotation,
                    Channel::Xrotation,
                    Channel::Zrotation,
                ],
                end_site: None,
            },
        );
        let input = animate(rig, 6);
        round_trip(&input, BvhImport::METRES);
    }

    /// Frames past the source's last take the unmapped joints from the last source frame;
    /// a source without frames gives them their bind pose.
    #[test]
    fn unmapped_joints_clamp_to_the_last_source_frame() {
        let input = animate(base_rig(), 4);
        let import = BvhImport::CENTIMETRES;
        let clip = MotionClip::from_bvh(&input, &import);
        let map = clip.joint_map(&Default::default()).unwrap();
        let correction = clip.rest_correction(&map);
        let mut poses = clip.to_canonical(&map);
        poses.extend([poses[3], poses[0]]);
        let out = onto_source_rig(&input, &import, &map, &correction, &poses, 60.0).unwrap();
        assert_eq!(out.frames.len(), 6);
        assert!((out.fps() - 60.0).abs() < 1e-3);
        let thumb = input.joint_index("mixamorig:RightHandThumb1").unwrap();
        let start: usize = input.joints[..thumb].iter().map(|j| j.channels.len()).sum();
        for f in 3..6 {
            assert_eq!(
                out.frames[f][start..start + 3],
                input.frames[3][start..start + 3]
            );
        }
        // Frame 4 repeats frame 3 exactly, so every joint is where it was.
        let (a, b) = (world(&out, &import, 3), world(&out, &import, 4));
        for (x, y) in a.iter().zip(&b) {
            assert!((x.0 - y.0).length() < 1e-4);
        }
        let bare = BvhFile {
            frames: Vec::new(),
            ..input.clone()
        };
        let out = onto_source_rig(&bare, &import, &map, &correction, &poses, 30.0).unwrap();
        assert_eq!(out.frames[2][start..start + 3], [0.0, 0.0, 0.0]);
    }

    #[test]
    fn errors_name_frame_and_joint() {
        let input = animate(base_rig(), 4);
        let import = BvhImport::CENTIMETRES;
        let clip = MotionClip::from_bvh(&input, &import);
        let map = clip.joint_map(&Default::default()).unwrap();
        let correction = clip.rest_correction(&map);
        let poses = clip.to_canonical(&map);
        let run = |poses: &[GlobalPose], fps: f32| {
            onto_source_rig(&input, &import, &map, &correction, poses, fps)
        };
        for fps in [0.0, -30.0, f32::NAN, f32::INFINITY] {
            assert!(
                matches!(run(&poses, fps), Err(RigError::Fps { .. })),
                "{fps}"
            );
        }
        let mut bad = poses.clone();
        bad[2].rotations[Joint::LeftArm.index()].x = f32::NAN;
        let e = run(&bad, 30.0).unwrap_err();
        assert_eq!(
            e,
            RigError::NonFinite {
                frame: 2,
                joint: "LeftArm",
                field: "rotation"
            }
        );
        assert_eq!(
            e.to_string(),
            "frame 2, joint LeftArm: rotation is not finite"
        );
        let mut bad = poses.clone();
        bad[1].rotations[Joint::Head.index()] = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        assert!(matches!(
            run(&bad, 30.0),
            Err(RigError::NonFinite {
                frame: 1,
                joint: "Head",
                ..
            })
        ));
        let mut bad = poses.clone();
        bad[3].positions[Joint::Hips.index()].y = f32::INFINITY;
        assert!(matches!(
            run(&bad, 30.0),
            Err(RigError::NonFinite {
                frame: 3,
                joint: "Hips",
                field: "position"
            })
        ));
        // Derived joints are not read: junk there is harmless.
        let mut junk = poses.clone();
        junk[0].rotations[Joint::RightHandEnd.index()] = Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0);
        assert!(run(&junk, 30.0).is_ok());
        let tiny = BvhImport {
            scale: 0.0,
            z_up: false,
        };
        assert!(matches!(
            onto_source_rig(&input, &tiny, &map, &correction, &poses, 30.0),
            Err(RigError::Scale { .. })
        ));
        let huge = BvhImport {
            scale: f32::from_bits(1),
            z_up: false,
        };
        assert!(matches!(
            onto_source_rig(&input, &huge, &map, &correction, &poses, 30.0),
            Err(RigError::NonFiniteOutput { frame: 0, .. })
        ));
        let mut c = correction;
        c[Joint::Neck.index()] = Quat::from_xyzw(0.0, f32::NAN, 0.0, 1.0);
        assert_eq!(
            onto_source_rig(&input, &import, &map, &c, &poses, 30.0),
            Err(RigError::Correction { joint: "Neck" })
        );
        let mut m = map.clone();
        m.sources[Joint::Hips.index()] = JointSource::Derived;
        assert_eq!(
            onto_source_rig(&input, &import, &m, &correction, &poses, 30.0),
            Err(RigError::HipsNotMapped)
        );
        m.sources[Joint::Hips.index()] = JointSource::Mapped(99);
        assert!(matches!(
            onto_source_rig(&input, &import, &m, &correction, &poses, 30.0),
            Err(RigError::MapOutOfRange {
                joint: "Hips",
                index: 99,
                ..
            })
        ));
        let mut short = input.clone();
        short.frames[1].pop();
        assert!(matches!(
            onto_source_rig(&short, &import, &map, &correction, &poses, 30.0),
            Err(RigError::SourceRow { frame: 1, .. })
        ));
        // No frames is a valid (empty) clip.
        let empty = onto_source_rig(&input, &import, &map, &correction, &[], 30.0).unwrap();
        assert!(empty.frames.is_empty());
    }
}
