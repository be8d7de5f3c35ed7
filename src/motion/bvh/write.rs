//! The BVH writer: any parsed file back to text, and the canonical skeleton as a file.

use super::{BvhFile, BvhJoint, Channel};
use crate::skeleton::{Joint, Pose, Skeleton};
use glam::Vec3;
use std::io::{self, Write};

impl BvhFile {
    /// Write the file back as BVH text. Numbers are printed as the shortest decimal that
    /// reads back to the same `f32`, so `parse(write(file)) == file`.
    ///
    /// `InvalidInput` errors: joints not in hierarchy order (each joint must follow its
    /// parent's subtree so far, as [`super::parse`] produces them), more than 6 or repeated channels,
    /// a row whose length is not [`BvhFile::channel_count`], non-finite numbers, or a
    /// Frame Time that is not positive.
    pub fn write<W: Write>(&self, w: W) -> io::Result<()> {
        if !(self.frame_time.is_finite() && self.frame_time > 0.0) {
            return Err(invalid(format!(
                "Frame Time must be positive, got {}",
                self.frame_time
            )));
        }
        let width = self.channel_count();
        for (f, row) in self.frames.iter().enumerate() {
            if row.len() != width {
                return Err(invalid(format!(
                    "frame {f}: {} values, expected {width}",
                    row.len()
                )));
            }
            if let Some(c) = row.iter().position(|v| !v.is_finite()) {
                return Err(invalid(format!("frame {f}, channel {c}: not finite")));
            }
        }
        let mut w = io::BufWriter::new(w);
        writeln!(w, "HIERARCHY")?;
        // Open joints, innermost last.
        let mut stack: Vec<usize> = Vec::new();
        for (i, j) in self.joints.iter().enumerate() {
            while stack.last().is_some() && stack.last().copied() != j.parent {
                let open = stack.pop().unwrap_or_default();
                self.close_joint(&mut w, open, stack.len())?;
            }
            if stack.last().copied() != j.parent {
                return Err(invalid(format!(
                    "joint {i} `{}`: not in hierarchy order after its parent",
                    j.name
                )));
            }
            let distinct = j
                .channels
                .iter()
                .enumerate()
                .all(|(k, c)| !j.channels[..k].contains(c));
            if j.channels.len() > 6 || !distinct {
                return Err(invalid(format!("joint `{}`: invalid channel list", j.name)));
            }
            if !(j.offset.is_finite() && j.end_site.is_none_or(|e| e.is_finite())) {
                return Err(invalid(format!("joint `{}`: non-finite offset", j.name)));
            }
            let pad = "\t".repeat(stack.len());
            let keyword = if j.parent.is_none() { "ROOT" } else { "JOINT" };
            writeln!(w, "{pad}{keyword} {}", j.name)?;
            writeln!(w, "{pad}{{")?;
            writeln!(w, "{pad}\tOFFSET {}", fmt_vec(j.offset))?;
            write!(w, "{pad}\tCHANNELS {}", j.channels.len())?;
            for c in &j.channels {
                write!(w, " {c}")?;
            }
            writeln!(w)?;
            stack.push(i);
        }
        while let Some(open) = stack.pop() {
            self.close_joint(&mut w, open, stack.len())?;
        }
        writeln!(w, "MOTION")?;
        writeln!(w, "Frames: {}", self.frames.len())?;
        writeln!(w, "Frame Time: {}", self.frame_time)?;
        let mut line = String::new();
        for row in &self.frames {
            use std::fmt::Write as _;
            line.clear();
            for (k, v) in row.iter().enumerate() {
                let sep = if k == 0 { "" } else { " " };
                let _ = write!(line, "{sep}{v}");
            }
            writeln!(w, "{line}")?;
        }
        w.flush()
    }

    fn close_joint<W: Write>(&self, w: &mut W, i: usize, depth: usize) -> io::Result<()> {
        let pad = "\t".repeat(depth);
        if let Some(e) = self.joints[i].end_site {
            writeln!(w, "{pad}\tEnd Site")?;
            writeln!(w, "{pad}\t{{")?;
            writeln!(w, "{pad}\t\tOFFSET {}", fmt_vec(e))?;
            writeln!(w, "{pad}\t}}")?;
        }
        writeln!(w, "{pad}}}")
    }
}

fn fmt_vec(v: Vec3) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

fn invalid(msg: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, msg)
}

/// Centimetres per metre: the default `unit_scale` of [`write_canonical`].
pub const CENTIMETRES_PER_METRE: f32 = 100.0;

/// Rotation channels of every canonical joint (the last three of the root).
pub const CANONICAL_ROTATION_ORDER: [Channel; 3] =
    [Channel::Zrotation, Channel::Xrotation, Channel::Yrotation];

/// Where a written end joint's `End Site` sits (metres, the joint's frame): a toe's tip half
/// its bone forward and down on the floor; the `*End` joints are tips already, so their End
/// Site sits on them. A reader that measures the bind pose with End Sites
/// (`BvhFile::bind_height`, as for CMU or Mixamo rigs) then gets the skeleton's own height,
/// floor to head top (it got 5.6 % more with the End Site beyond HeadEnd).
fn end_site_offset(skeleton: &Skeleton, j: Joint) -> Vec3 {
    let o = skeleton.offsets[j.index()];
    match j {
        Joint::LeftToeBase | Joint::RightToeBase => {
            // The toe joint's height over the floor in the bind pose (no rotations).
            let mut above = 0.0;
            let mut k = Some(j);
            while let Some(i) = k {
                above += skeleton.offsets[i.index()].y;
                k = i.parent();
            }
            Vec3::new(0.0, -above, 0.5 * o.length())
        }
        _ => Vec3::ZERO,
    }
}

/// The canonical hierarchy and frames as a [`BvhFile`] (what [`write_canonical`] writes).
pub fn canonical_file(
    skeleton: &Skeleton,
    fps: f32,
    poses: &[Pose],
    unit_scale: f32,
) -> io::Result<BvhFile> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(invalid(format!(
            "fps must be positive and finite, got {fps}"
        )));
    }
    if !(unit_scale.is_finite() && unit_scale > 0.0) {
        return Err(invalid(format!(
            "unit_scale must be positive and finite, got {unit_scale}"
        )));
    }
    let [c0, c1, c2] = CANONICAL_ROTATION_ORDER;
    let joints = Joint::ALL
        .map(|j| {
            let root = j == Joint::Hips;
            BvhJoint {
                name: j.name().to_string(),
                parent: j.parent().map(Joint::index),
                offset: if root {
                    Vec3::ZERO
                } else {
                    skeleton.offsets[j.index()] * unit_scale
                },
                channels: if root {
                    vec![
                        Channel::Xposition,
                        Channel::Yposition,
                        Channel::Zposition,
                        c0,
                        c1,
                        c2,
                    ]
                } else {
                    vec![c0, c1, c2]
                },
                end_site: j
                    .is_end()
                    .then(|| end_site_offset(skeleton, j) * unit_scale),
            }
        })
        .to_vec();
    let mut frames = Vec::with_capacity(poses.len());
    for (f, pose) in poses.iter().enumerate() {
        if !pose.hips.is_finite() {
            return Err(invalid(format!("frame {f}: hips position is not finite")));
        }
        let h = pose.hips * unit_scale;
        let mut row = Vec::with_capacity(3 + 3 * Joint::ALL.len());
        row.extend([h.x, h.y, h.z]);
        for j in Joint::ALL {
            let q = pose.rotations[j.index()];
            if !q.is_finite() || q.length_squared() < 1e-12 {
                return Err(invalid(format!(
                    "frame {f}, joint {}: rotation is not a finite non-zero quaternion",
                    j.name()
                )));
            }
            row.extend(crate::motion::euler::zxy_degrees(q).map(|a| a as f32));
        }
        frames.push(row);
    }
    Ok(BvhFile {
        joints,
        frame_time: 1.0 / fps,
        frames,
    })
}

/// Write poses of the canonical skeleton as a BVH file.
///
/// The hierarchy is the canonical one: 25 joints named and ordered as [`Joint::NAMES`].
/// `ROOT Hips` has `OFFSET 0 0 0` and 6 channels `Xposition Yposition Zposition Zrotation
/// Xrotation Yrotation` holding the hips' absolute world position (so readers that add the
/// root OFFSET and readers that replace it agree); every other joint has 3 channels
/// `Zrotation Xrotation Yrotation` (its local rotation, [`CANONICAL_ROTATION_ORDER`]). The end
/// joints (HeadEnd, the hand ends, the toes) are JOINTs too, so their rotations survive a round
/// trip (the toes are key joints), and each ends in an `End Site` (toes: forward by half the
/// toe length; the others: half their bone further on) so that Blender gives every bone a
/// length. OFFSETs are `skeleton.offsets × unit_scale` (100 = centimetres,
/// [`CENTIMETRES_PER_METRE`], as Mixamo and CMU files use); read back with
/// `BvhImport { scale: 1 / unit_scale, z_up: false }`. Euler angles are decomposed in f64
/// and stay exact through gimbal lock ([`crate::motion::euler::zxy_degrees`]). `Frame Time` is
/// 1 / fps.
/// Non-finite poses, fps or scale are `InvalidInput` errors naming frame and joint.
pub fn write_canonical<W: Write>(
    skeleton: &Skeleton,
    fps: f32,
    poses: &[Pose],
    w: W,
    unit_scale: f32,
) -> io::Result<()> {
    canonical_file(skeleton, fps, poses, unit_scale)?.write(w)
}
