//! Biovision Hierarchy (BVH) motion files: read any rig, write the canonical skeleton.
//!
//! Not to be confused with the bounding-volume hierarchy of `scene`: this is the mocap file
//! format opened by Blender, MotionBuilder and the CMU database.
//!
//! **Reading** ([`parse`]) accepts any hierarchy: `ROOT` (one or more), `JOINT`, `End Site`,
//! `OFFSET`, and `CHANNELS` with any subset (at most one of each) of `Xposition Yposition
//! Zposition Xrotation Yrotation Zrotation` in any order; then `MOTION`, `Frames:`,
//! `Frame Time:` and one line of numbers per frame. Keywords are case-sensitive as written
//! by every exporter; channel names are not. A joint name is the rest of its line.
//!
//! Semantics ([`BvhFile::global_pose`]), as in Blender's importer and most research code:
//! - a joint's rotation is the product of its rotation channels *in listed order*, each an
//!   intrinsic rotation about the joint's own axis, in degrees (`Zrotation Xrotation
//!   Yrotation` means `Rz · Rx · Ry`);
//! - a position channel *replaces* that component of the joint's OFFSET (the OFFSET is the
//!   rest value of the same translation); components without a channel keep the OFFSET;
//! - world = parent world · translate(local position) · rotate(local rotation).
//!
//! Positions come back in file units and axes; [`BvhImport`] (used by
//! [`crate::motion::clip::MotionClip::from_bvh`]) converts them to the service's metres, Y up.
//!
//! **Writing** ([`write_canonical`]) produces the canonical 25-joint hierarchy; see its doc.
//!
//! Errors ([`BvhError`]) carry the file name, the 1-based line and what is wrong (the token,
//! joint, frame or channel). Frame indices in errors are 0-based. The parser never panics,
//! whatever the input, and keeps no recursion (deeply nested files cannot overflow the stack).

mod import;
mod parse;
mod write;

pub use import::BvhImport;
pub use parse::parse;
pub use write::{CANONICAL_ROTATION_ORDER, CENTIMETRES_PER_METRE, canonical_file, write_canonical};

use glam::Vec3;

/// One animation channel of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Channel {
    Xposition,
    Yposition,
    Zposition,
    Xrotation,
    Yrotation,
    Zrotation,
}

impl Channel {
    pub const ALL: [Channel; 6] = [
        Channel::Xposition,
        Channel::Yposition,
        Channel::Zposition,
        Channel::Xrotation,
        Channel::Yrotation,
        Channel::Zrotation,
    ];

    /// The name as written in files (`Xposition`, …, `Zrotation`).
    pub const fn name(self) -> &'static str {
        match self {
            Channel::Xposition => "Xposition",
            Channel::Yposition => "Yposition",
            Channel::Zposition => "Zposition",
            Channel::Xrotation => "Xrotation",
            Channel::Yrotation => "Yrotation",
            Channel::Zrotation => "Zrotation",
        }
    }

    /// Parse a channel name, ignoring ASCII case.
    pub fn from_name(s: &str) -> Option<Channel> {
        Channel::ALL
            .into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(s))
    }

    pub const fn is_rotation(self) -> bool {
        matches!(
            self,
            Channel::Xrotation | Channel::Yrotation | Channel::Zrotation
        )
    }
}

impl std::fmt::Display for Channel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One joint of the hierarchy, in file order (parents precede children).
#[derive(Clone, Debug, PartialEq)]
pub struct BvhJoint {
    pub name: String,
    /// Index of the parent joint; `None` for a ROOT.
    pub parent: Option<usize>,
    /// Rest translation relative to the parent, in file units.
    pub offset: Vec3,
    /// Channels in file order; their values are consecutive in each frame row.
    pub channels: Vec<Channel>,
    /// The `End Site` offset, if the joint has one.
    pub end_site: Option<Vec3>,
}

/// A parsed BVH file.
#[derive(Clone, Debug, PartialEq)]
pub struct BvhFile {
    pub joints: Vec<BvhJoint>,
    /// Seconds per frame (`Frame Time:`), > 0.
    pub frame_time: f32,
    /// One row per frame, one value per channel of every joint in joint order.
    pub frames: Vec<Vec<f32>>,
}

/// A BVH parse error: where (file, 1-based line) and what.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {kind}")]
pub struct BvhError {
    pub file: String,
    pub line: usize,
    pub kind: BvhErrorKind,
}

/// What is wrong in a BVH file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BvhErrorKind {
    #[error("unknown keyword `{token}`")]
    UnknownKeyword { token: String },
    #[error("expected {expected}, found `{found}`")]
    Expected {
        expected: &'static str,
        found: String,
    },
    #[error("unexpected end of file: expected {expected}")]
    UnexpectedEof { expected: &'static str },
    #[error("missing `}}` closing joint `{joint}`")]
    MissingBrace { joint: String },
    #[error("`}}` without an open joint")]
    UnmatchedBrace,
    #[error("{keyword} without a joint name")]
    MissingName { keyword: &'static str },
    #[error("ROOT `{joint}` inside joint `{parent}` (missing `}}`?)")]
    RootInsideJoint { joint: String, parent: String },
    #[error("{keyword} outside any joint")]
    OutsideJoint { keyword: &'static str },
    #[error("duplicate joint name `{joint}` (first on line {first_line})")]
    DuplicateJoint { joint: String, first_line: usize },
    #[error("joint `{joint}` has a second {field}")]
    DuplicateField { joint: String, field: &'static str },
    #[error("joint `{joint}` has no OFFSET")]
    MissingOffset { joint: String },
    #[error("{field}: `{token}` is not a finite number")]
    BadNumber { field: String, token: String },
    #[error("joint `{joint}`: CHANNELS count `{token}` is not 0..=6")]
    ChannelCount { joint: String, token: String },
    #[error("joint `{joint}`: unknown channel `{token}`")]
    UnknownChannel { joint: String, token: String },
    #[error("joint `{joint}`: channel {channel} listed twice")]
    DuplicateChannel { joint: String, channel: Channel },
    #[error("no ROOT joint in HIERARCHY")]
    NoRoot,
    #[error("no MOTION section")]
    MissingMotion,
    #[error("frame {frame}: {found} values, expected {expected} (one per channel)")]
    RowLength {
        frame: usize,
        expected: usize,
        found: usize,
    },
    #[error("frame {frame}, channel {channel} ({joint} {kind}): `{token}` is not a number")]
    BadValue {
        frame: usize,
        channel: usize,
        joint: String,
        kind: Channel,
        token: String,
    },
    #[error("frame {frame}, channel {channel} ({joint} {kind}): `{token}` is not finite")]
    NonFiniteValue {
        frame: usize,
        channel: usize,
        joint: String,
        kind: Channel,
        token: String,
    },
    #[error("Frames: {declared}, but the file has {found} frame rows")]
    FrameCount { declared: usize, found: usize },
    #[error("Frame Time must be a positive number of seconds, got `{token}`")]
    FrameTime { token: String },
}

#[cfg(test)]
mod tests;
