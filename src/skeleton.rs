//! The canonical 25-joint skeleton (paper §3, docs/ARCHITECTURE.md "Method numbers"): names,
//! hierarchy, rest offsets, forward kinematics, 9-D joint frames, key joints, contact sensors,
//! effectors, and the name maps that bring other rigs onto it (automatic, from the hierarchy and
//! name fragments: [`mapping`]).
//!
//! Conventions: metres, Y up, right-handed; the rest pose is a T-pose facing +Z, so the
//! character's left is +X (as in glTF).

use glam::{Quat, Vec3};
use serde::{Deserialize, Serialize};

pub mod mapping;
pub mod names;

pub use names::strip_namespace;

/// Number of canonical joints.
pub const JOINT_COUNT: usize = 25;
/// Default character height in metres (paper §3.2).
pub const DEFAULT_HEIGHT: f32 = 1.8;

macro_rules! joints {
    ($($name:ident),* $(,)?) => {
        /// A canonical joint; the discriminant is its index.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
        #[repr(usize)]
        pub enum Joint { $($name),* }
        impl Joint {
            pub const ALL: [Joint; JOINT_COUNT] = [$(Joint::$name),*];
            pub const NAMES: [&'static str; JOINT_COUNT] = [$(stringify!($name)),*];
        }
    };
}

joints!(
    Hips,
    Spine,
    Spine1,
    Spine2,
    Neck,
    Head,
    HeadEnd,
    LeftShoulder,
    LeftArm,
    LeftForeArm,
    LeftHand,
    LeftHandEnd,
    RightShoulder,
    RightArm,
    RightForeArm,
    RightHand,
    RightHandEnd,
    LeftUpLeg,
    LeftLeg,
    LeftFoot,
    LeftToeBase,
    RightUpLeg,
    RightLeg,
    RightFoot,
    RightToeBase,
);

use Joint::*;

impl Joint {
    pub const fn index(self) -> usize {
        self as usize
    }

    pub const fn name(self) -> &'static str {
        Joint::NAMES[self as usize]
    }

    pub fn from_name(name: &str) -> Option<Joint> {
        Joint::NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| Joint::ALL[i])
    }

    /// [`Joint::from_name`] ignoring ASCII case (`hips`, `LEFTFOOT`).
    pub fn from_name_ignore_case(name: &str) -> Option<Joint> {
        Joint::NAMES
            .iter()
            .position(|n| n.eq_ignore_ascii_case(name))
            .map(|i| Joint::ALL[i])
    }

    /// Parent joint; `None` for the hips (the root).
    pub const fn parent(self) -> Option<Joint> {
        Some(match self {
            Hips => return None,
            Spine => Hips,
            Spine1 => Spine,
            Spine2 => Spine1,
            Neck => Spine2,
            Head => Neck,
            HeadEnd => Head,
            LeftShoulder => Spine2,
            LeftArm => LeftShoulder,
            LeftForeArm => LeftArm,
            LeftHand => LeftForeArm,
            LeftHandEnd => LeftHand,
            RightShoulder => Spine2,
            RightArm => RightShoulder,
            RightForeArm => RightArm,
            RightHand => RightForeArm,
            RightHandEnd => RightHand,
            LeftUpLeg => Hips,
            LeftLeg => LeftUpLeg,
            LeftFoot => LeftLeg,
            LeftToeBase => LeftFoot,
            RightUpLeg => Hips,
            RightLeg => RightUpLeg,
            RightFoot => RightLeg,
            RightToeBase => RightFoot,
        })
    }

    /// End joints carry no rotation of their own and may be missing from input rigs.
    pub const fn is_end(self) -> bool {
        matches!(
            self,
            HeadEnd | LeftHandEnd | RightHandEnd | LeftToeBase | RightToeBase
        )
    }

    /// Joints a source rig may lack: [`JointMap::derive_missing`] places them. Besides the
    /// end joints and Spine1, sparse rigs (DeepMimic's 13 joints, some mocap exports) have no
    /// neck, no clavicles or no wrists: those are carried rigidly by their parent.
    pub const fn is_derivable(self) -> bool {
        self.is_end()
            || matches!(
                self,
                Spine1 | Neck | LeftShoulder | RightShoulder | LeftHand | RightHand
            )
    }
}

/// Rest offsets (joint relative to parent, parent's frame) for a 1.8 m character in T-pose.
/// The hips entry is the pelvis position above the ground. HeadEnd reaches exactly 1.8 m.
const REST_OFFSETS_1P8: [[f32; 3]; JOINT_COUNT] = [
    [0.0, 0.95, 0.0],    // Hips
    [0.0, 0.10, 0.0],    // Spine
    [0.0, 0.12, 0.0],    // Spine1
    [0.0, 0.12, 0.0],    // Spine2
    [0.0, 0.16, 0.0],    // Neck
    [0.0, 0.11, 0.0],    // Head
    [0.0, 0.24, 0.0],    // HeadEnd
    [0.04, 0.12, 0.0],   // LeftShoulder
    [0.14, 0.02, 0.0],   // LeftArm
    [0.28, 0.0, 0.0],    // LeftForeArm
    [0.26, 0.0, 0.0],    // LeftHand
    [0.10, 0.0, 0.0],    // LeftHandEnd
    [-0.04, 0.12, 0.0],  // RightShoulder
    [-0.14, 0.02, 0.0],  // RightArm
    [-0.28, 0.0, 0.0],   // RightForeArm
    [-0.26, 0.0, 0.0],   // RightHand
    [-0.10, 0.0, 0.0],   // RightHandEnd
    [0.09, -0.05, 0.0],  // LeftUpLeg
    [0.0, -0.42, 0.0],   // LeftLeg
    [0.0, -0.40, 0.0],   // LeftFoot
    [0.0, -0.06, 0.13],  // LeftToeBase
    [-0.09, -0.05, 0.0], // RightUpLeg
    [0.0, -0.42, 0.0],   // RightLeg
    [0.0, -0.40, 0.0],   // RightFoot
    [0.0, -0.06, 0.13],  // RightToeBase
];

/// The 15 key joints of p^key, in network order (paper §3.2, k = 15).
pub const KEY_JOINTS: [Joint; 15] = [
    Hips,
    LeftUpLeg,
    RightUpLeg,
    Spine2,
    Head,
    LeftArm,
    LeftForeArm,
    LeftHand,
    RightArm,
    RightForeArm,
    RightHand,
    LeftFoot,
    LeftToeBase,
    RightFoot,
    RightToeBase,
];

/// Index of `j` in [`KEY_JOINTS`]; panics (at compile time where used in a const) for a joint
/// that is not a key joint.
pub const fn key_slot(j: Joint) -> usize {
    let mut i = 0;
    while i < KEY_JOINTS.len() {
        if KEY_JOINTS[i] as usize == j as usize {
            return i;
        }
        i += 1;
    }
    panic!("not a key joint")
}
/// Numbers per joint frame: position, up, forward.
pub const FRAME_DIM: usize = 9;

/// The six effector parts of c^b, c^f and the IIW columns, in column order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[repr(usize)]
pub enum Effector {
    Base = 0,
    Spine = 1,
    RightHand = 2,
    LeftHand = 3,
    RightFoot = 4,
    LeftFoot = 5,
}

/// Number of effectors.
pub const EFFECTOR_COUNT: usize = 6;

impl Effector {
    pub const ALL: [Effector; EFFECTOR_COUNT] = [
        Effector::Base,
        Effector::Spine,
        Effector::RightHand,
        Effector::LeftHand,
        Effector::RightFoot,
        Effector::LeftFoot,
    ];

    pub const fn index(self) -> usize {
        self as usize
    }

    pub const fn name(self) -> &'static str {
        match self {
            Effector::Base => "base",
            Effector::Spine => "spine",
            Effector::RightHand => "right_hand",
            Effector::LeftHand => "left_hand",
            Effector::RightFoot => "right_foot",
            Effector::LeftFoot => "left_foot",
        }
    }

    /// Indicator joints: the joints of this effector's contact sensors (paper §3.2).
    pub const fn joints(self) -> &'static [Joint] {
        match self {
            Effector::Base => &[Hips, LeftUpLeg, RightUpLeg],
            Effector::Spine => &[Spine2],
            Effector::RightHand => &[RightForeArm, RightHand],
            Effector::LeftHand => &[LeftForeArm, LeftHand],
            Effector::RightFoot => &[RightFoot, RightToeBase],
            Effector::LeftFoot => &[LeftFoot, LeftToeBase],
        }
    }

    /// Hands and feet have their IIW masked by contact and label; base and spine do not.
    pub const fn is_masked(self) -> bool {
        !matches!(self, Effector::Base | Effector::Spine)
    }
}

/// One contact sensor: a sphere on a joint, radius given for a 1.83 m body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSensor {
    pub joint: Joint,
    pub effector: Effector,
    pub radius_1p83: f32,
}

/// Height the sensor radii are quoted for; radii scale by h / 1.83.
pub const SENSOR_REFERENCE_HEIGHT: f32 = 1.83;

/// The 12 contact sensors (paper §3.2).
pub const CONTACT_SENSORS: [ContactSensor; 12] = {
    const fn s(joint: Joint, effector: Effector, radius_1p83: f32) -> ContactSensor {
        ContactSensor {
            joint,
            effector,
            radius_1p83,
        }
    }
    [
        s(Hips, Effector::Base, 0.15),
        s(LeftUpLeg, Effector::Base, 0.10),
        s(RightUpLeg, Effector::Base, 0.10),
        s(Spine2, Effector::Spine, 0.10),
        s(RightForeArm, Effector::RightHand, 0.07),
        s(RightHand, Effector::RightHand, 0.07),
        s(LeftForeArm, Effector::LeftHand, 0.07),
        s(LeftHand, Effector::LeftHand, 0.07),
        s(RightFoot, Effector::RightFoot, 0.10),
        s(RightToeBase, Effector::RightFoot, 0.07),
        s(LeftFoot, Effector::LeftFoot, 0.10),
        s(LeftToeBase, Effector::LeftFoot, 0.07),
    ]
};

impl ContactSensor {
    /// Sphere radius for a character of height `h` metres.
    pub fn radius(&self, height: f32) -> f32 {
        self.radius_1p83 * height / SENSOR_REFERENCE_HEIGHT
    }
}

/// A canonical skeleton of a given height: rest offsets scaled from the 1.8 m reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Skeleton {
    pub height: f32,
    pub offsets: [Vec3; JOINT_COUNT],
}

impl Default for Skeleton {
    fn default() -> Self {
        Skeleton::new(DEFAULT_HEIGHT)
    }
}

/// A pose: the hips' world position and rotation, and every other joint's rotation relative to
/// its parent (the whole-body unknowns q of Eq. 9: root + 24 local rotations).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Hips position in the world.
    pub hips: Vec3,
    /// `rotations[Hips]` is the hips' world rotation; the rest are parent-relative.
    pub rotations: [Quat; JOINT_COUNT],
}

impl Pose {
    /// The rest T-pose with the hips at `hips`.
    pub fn rest(hips: Vec3) -> Pose {
        Pose {
            hips,
            rotations: [Quat::IDENTITY; JOINT_COUNT],
        }
    }
}

/// World transforms of all joints, the output of forward kinematics.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GlobalPose {
    pub positions: [Vec3; JOINT_COUNT],
    pub rotations: [Quat; JOINT_COUNT],
}

impl Default for GlobalPose {
    fn default() -> Self {
        GlobalPose {
            positions: [Vec3::ZERO; JOINT_COUNT],
            rotations: [Quat::IDENTITY; JOINT_COUNT],
        }
    }
}

impl GlobalPose {
    pub fn position(&self, j: Joint) -> Vec3 {
        self.positions[j.index()]
    }

    /// The 9-D frame of a joint: position, up (local +Y) and forward (local +Z) in the world.
    pub fn frame(&self, j: Joint) -> JointFrame {
        let r = self.rotations[j.index()];
        JointFrame {
            position: self.positions[j.index()],
            up: r * Vec3::Y,
            forward: r * Vec3::Z,
        }
    }

    /// The key pose p^key as 15 frames.
    pub fn key_frames(&self) -> [JointFrame; 15] {
        KEY_JOINTS.map(|j| self.frame(j))
    }
}

/// Position, up and forward of one joint: the 9 numbers per joint of p^key.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointFrame {
    pub position: Vec3,
    pub up: Vec3,
    pub forward: Vec3,
}

impl JointFrame {
    pub fn to_array(&self) -> [f32; FRAME_DIM] {
        let (p, u, f) = (self.position, self.up, self.forward);
        [p.x, p.y, p.z, u.x, u.y, u.z, f.x, f.y, f.z]
    }

    pub fn from_array(a: [f32; FRAME_DIM]) -> JointFrame {
        JointFrame {
            position: Vec3::new(a[0], a[1], a[2]),
            up: Vec3::new(a[3], a[4], a[5]),
            forward: Vec3::new(a[6], a[7], a[8]),
        }
    }
}

impl Skeleton {
    /// The canonical skeleton scaled to `height` metres (top of head).
    pub fn new(height: f32) -> Skeleton {
        let s = height / DEFAULT_HEIGHT;
        Skeleton {
            height,
            offsets: REST_OFFSETS_1P8.map(|o| Vec3::from_array(o) * s),
        }
    }

    /// This skeleton's size against the 1.8 m one every length constant is given for.
    pub fn scale(&self) -> f32 {
        self.height / DEFAULT_HEIGHT
    }

    /// Hips height above the ground in the rest pose.
    pub fn hips_height(&self) -> f32 {
        self.offsets[Hips.index()].y
    }

    /// Forward kinematics into a caller-owned buffer (no allocation).
    pub fn forward_into(&self, pose: &Pose, out: &mut GlobalPose) {
        out.positions[0] = pose.hips;
        out.rotations[0] = pose.rotations[0];
        // Joint order is topological: every parent precedes its children.
        for j in &Joint::ALL[1..] {
            let i = j.index();
            let p = j.parent().map_or(0, Joint::index);
            let pr = out.rotations[p];
            out.positions[i] = out.positions[p] + pr * self.offsets[i];
            out.rotations[i] = pr * pose.rotations[i];
        }
    }

    pub fn forward(&self, pose: &Pose) -> GlobalPose {
        let mut g = GlobalPose::default();
        self.forward_into(pose, &mut g);
        g
    }

    /// The rest pose standing on the ground at (x, z), facing +Z.
    pub fn rest_pose(&self) -> Pose {
        Pose::rest(Vec3::new(0.0, self.hips_height(), 0.0))
    }
}

/// The naming family a rig's joint names look like; informational (the mapping itself reads the
/// hierarchy and name fragments, see [`mapping`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RigConvention {
    /// Our own names (also Mixamo without its prefix, HumanIK, Rokoko) or none recognised.
    Canonical,
    Mixamo,
    Cmu,
    UnrealMannequin,
    UnityHumanoid,
}

/// How a canonical joint is obtained from a source rig.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointSource {
    /// Taken from the source joint at this index.
    Mapped(usize),
    /// Not in the source: placed from its parent (end joints) or between neighbours (Spine1).
    Derived,
}

/// A resolved mapping from a source rig's joints onto the canonical skeleton.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JointMap {
    pub convention: RigConvention,
    pub sources: [JointSource; JOINT_COUNT],
}

/// Canonical joints that a source rig does not provide and that cannot be derived.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "skeleton cannot be mapped: missing canonical joints {missing:?} (name them with \
     SOURCE=CANONICAL joint overrides, e.g. pelvis=Hips)"
)]
pub struct UnmappedJoints {
    pub convention: RigConvention,
    pub missing: Vec<&'static str>,
}

/// A joint override that names no joint.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum OverrideError {
    #[error(
        "joint override `{joint}={canonical}`: `{canonical}` is not a canonical joint \
         (one of {})",
        Joint::NAMES.join(", ")
    )]
    UnknownCanonical { joint: String, canonical: String },
    #[error("joint override `{joint}={canonical}`: the skeleton has no joint `{joint}`")]
    UnknownSource { joint: String, canonical: String },
    #[error("joint overrides `{first}` and `{second}` both map to {canonical}")]
    Duplicate {
        canonical: &'static str,
        first: String,
        second: String,
    },
}

/// Explicit source joint → canonical joint choices; they win over the automatic mapping.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct JointOverrides {
    /// (source joint index, canonical joint).
    pairs: Vec<(usize, Joint)>,
}

impl JointOverrides {
    /// Read `SOURCE → CANONICAL` pairs against a rig's joint names. The source name matches
    /// exactly, else ignoring case and namespace; the canonical name ignores case.
    pub fn parse<S, K, V>(
        names: &[S],
        pairs: impl IntoIterator<Item = (K, V)>,
    ) -> Result<JointOverrides, OverrideError>
    where
        S: AsRef<str>,
        K: AsRef<str>,
        V: AsRef<str>,
    {
        let mut out: Vec<(usize, Joint)> = Vec::new();
        for (k, v) in pairs {
            let (joint, canonical) = (k.as_ref().trim(), v.as_ref().trim());
            let Some(j) = Joint::from_name_ignore_case(canonical) else {
                return Err(OverrideError::UnknownCanonical {
                    joint: joint.into(),
                    canonical: canonical.into(),
                });
            };
            let exact = names.iter().position(|n| n.as_ref() == joint);
            let loose = || {
                names.iter().position(|n| {
                    let n = n.as_ref();
                    n.eq_ignore_ascii_case(joint) || strip_namespace(n).eq_ignore_ascii_case(joint)
                })
            };
            let Some(i) = exact.or_else(loose) else {
                return Err(OverrideError::UnknownSource {
                    joint: joint.into(),
                    canonical: canonical.into(),
                });
            };
            if let Some(&(prev, _)) = out.iter().find(|&&(_, c)| c == j) {
                return Err(OverrideError::Duplicate {
                    canonical: j.name(),
                    first: names[prev].as_ref().to_string(),
                    second: names[i].as_ref().to_string(),
                });
            }
            out.push((i, j));
        }
        Ok(JointOverrides { pairs: out })
    }

    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// (source joint index, canonical joint) pairs.
    pub fn pairs(&self) -> &[(usize, Joint)] {
        &self.pairs
    }
}

impl RigConvention {
    /// Guess the naming family from the names present.
    pub fn detect<S: AsRef<str>>(names: &[S]) -> RigConvention {
        let has = |n: &str| {
            names
                .iter()
                .any(|s| strip_namespace(s.as_ref()).eq_ignore_ascii_case(n))
        };
        if names
            .iter()
            .any(|s| s.as_ref().to_ascii_lowercase().starts_with("mixamorig"))
        {
            RigConvention::Mixamo
        } else if has("LowerBack") || has("LHipJoint") {
            RigConvention::Cmu
        } else if has("pelvis") && has("thigh_l") {
            RigConvention::UnrealMannequin
        } else if has("LeftUpperLeg") || has("UpperChest") {
            RigConvention::UnityHumanoid
        } else {
            RigConvention::Canonical
        }
    }
}

/// The automatic mapping plus overrides, before checking that it is complete: what the
/// `skeleton` command prints.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Proposal {
    pub convention: RigConvention,
    /// `None`: missing (neither found nor derivable).
    pub sources: [Option<JointSource>; JOINT_COUNT],
    /// Which canonical joints an override chose.
    pub overridden: [bool; JOINT_COUNT],
}

impl Proposal {
    /// Canonical joints that are neither mapped nor derivable, in canonical order.
    pub fn missing(&self) -> Vec<&'static str> {
        Joint::ALL
            .into_iter()
            .filter(|j| self.sources[j.index()].is_none())
            .map(Joint::name)
            .collect()
    }

    pub fn into_map(self) -> Result<JointMap, UnmappedJoints> {
        let missing = self.missing();
        if !missing.is_empty() {
            return Err(UnmappedJoints {
                convention: self.convention,
                missing,
            });
        }
        Ok(JointMap {
            convention: self.convention,
            sources: self.sources.map(|s| s.unwrap_or(JointSource::Derived)),
        })
    }
}

impl JointMap {
    /// Propose a mapping of a source rig onto the canonical skeleton ([`mapping`]), with
    /// `overrides` winning: an overridden source joint leaves any other canonical joint the
    /// automatic mapping gave it. [`Joint::is_derivable`] joints are derived when not found.
    pub fn propose<S: AsRef<str>>(
        rig: &mapping::RigShape<'_, S>,
        overrides: &JointOverrides,
    ) -> Proposal {
        let mut fixed = [None; JOINT_COUNT];
        for &(i, j) in overrides.pairs() {
            fixed[j.index()] = Some(i);
        }
        let mut found = mapping::propose(rig, &fixed);
        let mut overridden = [false; JOINT_COUNT];
        for &(i, j) in overrides.pairs() {
            for (slot, o) in found.iter_mut().zip(&overridden) {
                if *slot == Some(i) && !o {
                    *slot = None;
                }
            }
            found[j.index()] = Some(i);
            overridden[j.index()] = true;
        }
        let sources = Joint::ALL.map(|j| match found[j.index()] {
            Some(i) => Some(JointSource::Mapped(i)),
            None if j.is_derivable() => Some(JointSource::Derived),
            None => None,
        });
        Proposal {
            convention: RigConvention::detect(rig.names),
            sources,
            overridden,
        }
    }

    /// [`JointMap::propose`], complete or an error listing every missing canonical joint.
    pub fn resolve<S: AsRef<str>>(
        rig: &mapping::RigShape<'_, S>,
        overrides: &JointOverrides,
    ) -> Result<JointMap, UnmappedJoints> {
        JointMap::propose(rig, overrides).into_map()
    }

    /// Fill derived joints of a canonical-order global pose from their neighbours: Spine1
    /// halfway between Spine and Spine2, a neck or a clavicle on the line from Spine2 to the
    /// head or upper arm (at the canonical share of that length), a wrist one canonical
    /// forearm (scaled as the upper arm) along the forearm's rotation, end joints continuing
    /// the parent bone (toes: forward and down from the ankle, forward taken from the hips).
    /// Rotations are copied from the parent: a derived joint turns rigidly with it.
    pub fn derive_missing(&self, g: &mut GlobalPose) {
        let p = |g: &GlobalPose, j: Joint| g.positions[j.index()];
        let set = |g: &mut GlobalPose, j: Joint, pos: Vec3| {
            g.positions[j.index()] = pos;
            if let Some(parent) = j.parent() {
                g.rotations[j.index()] = g.rotations[parent.index()];
            }
        };
        let derived = |j: Joint| self.sources[j.index()] == JointSource::Derived;
        let r = |j: Joint| Vec3::from_array(REST_OFFSETS_1P8[j.index()]).length();
        if derived(Spine1) {
            let m = (p(g, Spine) + p(g, Spine2)) * 0.5;
            set(g, Spine1, m);
        }
        for (joint, child) in [
            (Neck, Head),
            (LeftShoulder, LeftArm),
            (RightShoulder, RightArm),
        ] {
            if derived(joint) {
                let share = r(joint) / (r(joint) + r(child));
                set(g, joint, p(g, Spine2).lerp(p(g, child), share));
            }
        }
        for (hand, fore, upper) in [
            (LeftHand, LeftForeArm, LeftArm),
            (RightHand, RightForeArm, RightArm),
        ] {
            if derived(hand) {
                let s = (p(g, fore) - p(g, upper)).length() / r(fore);
                let offset = Vec3::from_array(REST_OFFSETS_1P8[hand.index()]) * s;
                let pos = p(g, fore) + g.rotations[fore.index()] * offset;
                set(g, hand, pos);
            }
        }
        for (end, parent, grand) in [
            (HeadEnd, Head, Neck),
            (LeftHandEnd, LeftHand, LeftForeArm),
            (RightHandEnd, RightHand, RightForeArm),
        ] {
            if derived(end) {
                let bone = p(g, parent) - p(g, grand);
                let pos = p(g, parent) + bone * (r(end) / r(parent));
                set(g, end, pos);
            }
        }
        let left = (p(g, LeftUpLeg) - p(g, RightUpLeg)).normalize_or(Vec3::X);
        // Facing +Z with left = +X and up = +Y: forward = left × up.
        let fwd = left.cross(Vec3::Y).normalize_or(Vec3::Z);
        for (toe, foot, knee) in [
            (LeftToeBase, LeftFoot, LeftLeg),
            (RightToeBase, RightFoot, RightLeg),
        ] {
            if derived(toe) {
                let s = (p(g, foot) - p(g, knee)).length() / r(foot);
                let o = REST_OFFSETS_1P8[toe.index()];
                let pos = p(g, foot) + (fwd * o[2] + Vec3::Y * o[1]) * s;
                set(g, toe, pos);
            }
        }
    }
}

#[cfg(test)]
mod tests;
