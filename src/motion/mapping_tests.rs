//! The automatic joint mapping on one small BVH per naming family: written here (T-pose facing
//! +Z, centimetres, two frames), parsed, mapped without overrides, converted to canonical poses.

use super::bvh::{BvhImport, parse};
use super::clip::MotionClip;
use crate::skeleton::{Joint, JointSource, Skeleton};

/// One joint: name, parent name (`""` for the root), OFFSET in centimetres.
type Row = (&'static str, &'static str, [f32; 3]);

/// A test rig: centre joints, left-side joints (mirrored to the right by `mirror`, x negated),
/// and the expected (canonical, source) pairs for the centre and the left side.
struct Family {
    name: &'static str,
    prefix: &'static str,
    centre: &'static [Row],
    left: &'static [Row],
    mirror: fn(&str) -> String,
    want: &'static [(Joint, &'static str)],
}

struct Rig {
    names: Vec<String>,
    parents: Vec<Option<usize>>,
    offsets: Vec<[f32; 3]>,
}

impl Family {
    fn rig(&self) -> Rig {
        let mut rows: Vec<(String, String, [f32; 3])> = Vec::new();
        let is_left = |n: &str| self.left.iter().any(|r| r.0 == n);
        for &(n, p, o) in self.centre.iter().chain(self.left) {
            rows.push((n.to_string(), p.to_string(), o));
        }
        for &(n, p, [x, y, z]) in self.left {
            let parent = if is_left(p) {
                (self.mirror)(p)
            } else {
                p.to_string()
            };
            rows.push(((self.mirror)(n), parent, [-x, y, z]));
        }
        let prefixed = |s: &str| format!("{}{s}", self.prefix);
        let names: Vec<String> = rows.iter().map(|r| prefixed(&r.0)).collect();
        let parents = rows
            .iter()
            .map(|r| names.iter().position(|n| *n == prefixed(&r.1)))
            .collect();
        Rig {
            names,
            parents,
            offsets: rows.iter().map(|r| r.2).collect(),
        }
    }

    /// Expected source name per canonical joint; the right side mirrors the left.
    fn expected(&self) -> Vec<(Joint, String)> {
        let mut out = Vec::new();
        for &(j, src) in self.want {
            out.push((j, format!("{}{src}", self.prefix)));
            if let Some(side) = j.name().strip_prefix("Left") {
                let r = Joint::from_name(&format!("Right{side}")).unwrap();
                out.push((r, format!("{}{}", self.prefix, (self.mirror)(src))));
            }
        }
        out
    }
}

impl Rig {
    fn children(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        (0..self.names.len()).filter(move |&c| self.parents[c] == Some(i))
    }

    fn write_joint(&self, i: usize, depth: usize, out: &mut String, order: &mut Vec<usize>) {
        let pad = "  ".repeat(depth);
        let [x, y, z] = self.offsets[i];
        let (kind, channels) = match self.parents[i] {
            None => (
                "ROOT",
                "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
            ),
            Some(_) => ("JOINT", "3 Zrotation Xrotation Yrotation"),
        };
        *out += &format!("{pad}{kind} {}\n{pad}{{\n", self.names[i]);
        *out += &format!("{pad}  OFFSET {x} {y} {z}\n{pad}  CHANNELS {channels}\n");
        order.push(i);
        let mut leaf = true;
        for c in self.children(i) {
            leaf = false;
            self.write_joint(c, depth + 1, out, order);
        }
        if leaf {
            *out += &format!("{pad}  End Site\n{pad}  {{\n{pad}    OFFSET 0 5 0\n{pad}  }}\n");
        }
        *out += &format!("{pad}}}\n");
    }

    /// The BVH text: the hierarchy, a rest frame and a frame with every joint turned a little.
    fn bvh(&self) -> String {
        let mut text = String::from("HIERARCHY\n");
        let mut order = Vec::new();
        self.write_joint(0, 0, &mut text, &mut order);
        text += "MOTION\nFrames: 2\nFrame Time: 0.0333333\n";
        for f in 0..2 {
            let mut row = Vec::new();
            for &i in &order {
                if self.parents[i].is_none() {
                    let [x, y, z] = self.offsets[i];
                    row.extend([x + f as f32, y, z + 2.0 * f as f32]);
                }
                row.extend([3.0, -2.0, 4.0].map(|a| a * f as f32));
            }
            let row: Vec<String> = row.iter().map(|v| v.to_string()).collect();
            text += &row.join(" ");
            text += "\n";
        }
        text
    }
}

fn check(family: &Family) {
    let rig = family.rig();
    let text = rig.bvh();
    let file = parse(family.name, &text).unwrap_or_else(|e| panic!("{}: {e}\n{text}", family.name));
    let clip = MotionClip::from_bvh(&file, &BvhImport::CENTIMETRES);
    let map = clip
        .joint_map(&Default::default())
        .unwrap_or_else(|e| panic!("{}: {e}", family.name));
    let index = |n: &str| clip.joint_names.iter().position(|s| s == n).unwrap();
    let expected = family.expected();
    for j in Joint::ALL {
        let want = match expected.iter().find(|e| e.0 == j) {
            Some((_, src)) => JointSource::Mapped(index(src)),
            None => {
                assert!(
                    j.is_derivable(),
                    "{}: no expectation for {j:?}",
                    family.name
                );
                JointSource::Derived
            }
        };
        let got = map.sources[j.index()];
        let show = |s: JointSource| match s {
            JointSource::Mapped(i) => clip.joint_names[i].clone(),
            JointSource::Derived => "derived".into(),
        };
        assert_eq!(
            got,
            want,
            "{}: {j:?} is {}, want {}",
            family.name,
            show(got),
            show(want)
        );
    }
    let poses = clip.to_canonical_poses(&map);
    assert_eq!(poses.len(), 2);
    let s = Skeleton::default();
    for (f, p) in poses.iter().enumerate() {
        assert!(p.hips.is_finite(), "{}: frame {f}", family.name);
        assert!(
            p.rotations.iter().all(|r| r.is_finite()),
            "{}: frame {f}",
            family.name
        );
        if f > 0 {
            // Frame 1 turns every joint a little: along long chains that adds up.
            continue;
        }
        let g = s.forward(p);
        let y = |j: Joint| g.position(j).y;
        assert!(y(Joint::Head) > y(Joint::Spine2) && y(Joint::Spine2) > y(Joint::Hips));
        assert!(y(Joint::LeftFoot) < y(Joint::LeftLeg) && y(Joint::LeftLeg) < y(Joint::Hips));
        let x = |j: Joint| g.position(j).x;
        assert!(
            x(Joint::LeftHand) > 0.4 && x(Joint::RightHand) < -0.4,
            "{}",
            family.name
        );
    }
}

fn mirror_word(s: &str) -> String {
    s.replacen("Left", "Right", 1).replacen("left", "right", 1)
}

fn mirror_suffix(s: &str) -> String {
    format!("{}_r", s.strip_suffix("_l").unwrap_or(s))
}

/// CMU: the side letter first (`lfemur`, `LHipJoint`).
fn mirror_first(s: &str) -> String {
    match s.split_at_checked(1) {
        Some(("L", rest)) => format!("R{rest}"),
        Some(("l", rest)) => format!("r{rest}"),
        _ => s.to_string(),
    }
}

/// Left leg of the Mixamo / HumanIK / Perception Neuron naming.
macro_rules! upleg_leg_foot {
    ($hips:literal) => {
        [
            ("LeftUpLeg", $hips, [9.0, -5.0, 0.0]),
            ("LeftLeg", "LeftUpLeg", [0.0, -42.0, 0.0]),
            ("LeftFoot", "LeftLeg", [0.0, -40.0, 0.0]),
        ]
    };
}

const MIXAMO_CENTRE: &[Row] = &[
    ("Hips", "", [0.0, 95.0, 0.0]),
    ("Spine", "Hips", [0.0, 10.0, 0.0]),
    ("Spine1", "Spine", [0.0, 12.0, 0.0]),
    ("Spine2", "Spine1", [0.0, 12.0, 0.0]),
    ("Neck", "Spine2", [0.0, 16.0, 0.0]),
    ("Head", "Neck", [0.0, 11.0, 0.0]),
    ("HeadTop_End", "Head", [0.0, 24.0, 0.0]),
];

const MIXAMO_LEFT: &[Row] = &{
    let [a, b, c] = upleg_leg_foot!("Hips");
    [
        ("LeftShoulder", "Spine2", [4.0, 12.0, 0.0]),
        ("LeftArm", "LeftShoulder", [14.0, 2.0, 0.0]),
        ("LeftForeArm", "LeftArm", [28.0, 0.0, 0.0]),
        ("LeftHand", "LeftForeArm", [26.0, 0.0, 0.0]),
        ("LeftHandThumb1", "LeftHand", [3.0, 0.0, 3.0]),
        ("LeftHandMiddle1", "LeftHand", [10.0, 0.0, 0.0]),
        a,
        b,
        c,
        ("LeftToeBase", "LeftFoot", [0.0, -6.0, 13.0]),
        ("LeftToe_End", "LeftToeBase", [0.0, 0.0, 6.0]),
    ]
};

/// Every canonical joint under its own name (Mixamo, HumanIK, and our output).
const SAME_NAMES: &[(Joint, &str)] = &[
    (Joint::Hips, "Hips"),
    (Joint::Spine, "Spine"),
    (Joint::Spine1, "Spine1"),
    (Joint::Spine2, "Spine2"),
    (Joint::Neck, "Neck"),
    (Joint::Head, "Head"),
    (Joint::LeftShoulder, "LeftShoulder"),
    (Joint::LeftArm, "LeftArm"),
    (Joint::LeftForeArm, "LeftForeArm"),
    (Joint::LeftHand, "LeftHand"),
    (Joint::LeftUpLeg, "LeftUpLeg"),
    (Joint::LeftLeg, "LeftLeg"),
    (Joint::LeftFoot, "LeftFoot"),
];

#[test]
fn maps_mixamo() {
    const WANT: &[(Joint, &str)] = &{
        let mut w = [(Joint::Hips, ""); 16];
        let mut i = 0;
        while i < SAME_NAMES.len() {
            w[i] = SAME_NAMES[i];
            i += 1;
        }
        w[13] = (Joint::HeadEnd, "HeadTop_End");
        w[14] = (Joint::LeftHandEnd, "LeftHandMiddle1");
        w[15] = (Joint::LeftToeBase, "LeftToeBase");
        w
    };
    for prefix in ["mixamorig:", "mixamorig1:", "mixamorig_"] {
        check(&Family {
            name: "mixamo",
            prefix,
            centre: MIXAMO_CENTRE,
            left: MIXAMO_LEFT,
            mirror: mirror_word,
            want: WANT,
        });
    }
}

#[test]
fn maps_cmu_asf_names() {
    check(&Family {
        name: "cmu",
        prefix: "",
        centre: &[
            ("hip", "", [0.0, 95.0, 0.0]),
            ("lowerback", "hip", [0.0, 10.0, 0.0]),
            ("upperback", "lowerback", [0.0, 12.0, 0.0]),
            ("thorax", "upperback", [0.0, 12.0, 0.0]),
            ("lowerneck", "thorax", [0.0, 10.0, 0.0]),
            ("upperneck", "lowerneck", [0.0, 6.0, 0.0]),
            ("head", "upperneck", [0.0, 11.0, 0.0]),
        ],
        left: &[
            ("lclavicle", "thorax", [4.0, 10.0, 0.0]),
            ("lhumerus", "lclavicle", [14.0, 2.0, 0.0]),
            ("lradius", "lhumerus", [28.0, 0.0, 0.0]),
            ("lwrist", "lradius", [26.0, 0.0, 0.0]),
            ("lhand", "lwrist", [3.0, 0.0, 0.0]),
            ("lfingers", "lhand", [7.0, 0.0, 0.0]),
            ("lthumb", "lhand", [2.0, 0.0, 3.0]),
            ("lhipjoint", "hip", [4.0, -2.0, 0.0]),
            ("lfemur", "lhipjoint", [5.0, -3.0, 0.0]),
            ("ltibia", "lfemur", [0.0, -42.0, 0.0]),
            ("lfoot", "ltibia", [0.0, -40.0, 0.0]),
            ("ltoes", "lfoot", [0.0, -6.0, 13.0]),
        ],
        mirror: mirror_first,
        want: &[
            (Joint::Hips, "hip"),
            (Joint::Spine, "lowerback"),
            (Joint::Spine1, "upperback"),
            (Joint::Spine2, "thorax"),
            (Joint::Neck, "lowerneck"),
            (Joint::Head, "head"),
            (Joint::LeftShoulder, "lclavicle"),
            (Joint::LeftArm, "lhumerus"),
            (Joint::LeftForeArm, "lradius"),
            (Joint::LeftHand, "lwrist"),
            (Joint::LeftHandEnd, "lfingers"),
            (Joint::LeftUpLeg, "lfemur"),
            (Joint::LeftLeg, "ltibia"),
            (Joint::LeftFoot, "lfoot"),
            (Joint::LeftToeBase, "ltoes"),
        ],
    });
}

#[test]
fn maps_cmu_bvh_conversion_names() {
    check(&Family {
        name: "cmu-bvh",
        prefix: "",
        centre: &[
            ("Hips", "", [0.0, 95.0, 0.0]),
            ("LowerBack", "Hips", [0.0, 10.0, 0.0]),
            ("Spine", "LowerBack", [0.0, 12.0, 0.0]),
            ("Spine1", "Spine", [0.0, 12.0, 0.0]),
            ("Neck", "Spine1", [0.0, 10.0, 0.0]),
            ("Neck1", "Neck", [0.0, 6.0, 0.0]),
            ("Head", "Neck1", [0.0, 11.0, 0.0]),
        ],
        left: &[
            ("LeftShoulder", "Spine1", [4.0, 10.0, 0.0]),
            ("LeftArm", "LeftShoulder", [14.0, 2.0, 0.0]),
            ("LeftForeArm", "LeftArm", [28.0, 0.0, 0.0]),
            ("LeftHand", "LeftForeArm", [26.0, 0.0, 0.0]),
            ("LeftFingerBase", "LeftHand", [7.0, 0.0, 0.0]),
            ("LeftHandIndex1", "LeftFingerBase", [3.0, 0.0, 0.0]),
            ("LThumb", "LeftHand", [2.0, 0.0, 3.0]),
            ("LHipJoint", "Hips", [4.0, -2.0, 0.0]),
            ("LeftUpLeg", "LHipJoint", [5.0, -3.0, 0.0]),
            ("LeftLeg", "LeftUpLeg", [0.0, -42.0, 0.0]),
            ("LeftFoot", "LeftLeg", [0.0, -40.0, 0.0]),
            ("LeftToeBase", "LeftFoot", [0.0, -6.0, 13.0]),
        ],
        mirror: |s| mirror_first(&mirror_word(s)),
        want: &[
            (Joint::Hips, "Hips"),
            (Joint::Spine, "LowerBack"),
            (Joint::Spine1, "Spine"),
            (Joint::Spine2, "Spine1"),
            (Joint::Neck, "Neck"),
            (Joint::Head, "Head"),
            (Joint::LeftShoulder, "LeftShoulder"),
            (Joint::LeftArm, "LeftArm"),
            (Joint::LeftForeArm, "LeftForeArm"),
            (Joint::LeftHand, "LeftHand"),
            (Joint::LeftHandEnd, "LeftFingerBase"),
            (Joint::LeftUpLeg, "LeftUpLeg"),
            (Joint::LeftLeg, "LeftLeg"),
            (Joint::LeftFoot, "LeftFoot"),
            (Joint::LeftToeBase, "LeftToeBase"),
        ],
    });
}

#[test]
fn maps_unreal_mannequin_and_manny() {
    check(&Family {
        name: "unreal",
        prefix: "",
        centre: &[
            ("root", "", [0.0, 0.0, 0.0]),
            ("pelvis", "root", [0.0, 95.0, 0.0]),
            ("spine_01", "pelvis", [0.0, 6.0, 0.0]),
            ("spine_02", "spine_01", [0.0, 6.0, 0.0]),
            ("spine_03", "spine_02", [0.0, 6.0, 0.0]),
            ("spine_04", "spine_03", [0.0, 8.0, 0.0]),
            ("spine_05", "spine_04", [0.0, 8.0, 0.0]),
            ("neck_01", "spine_05", [0.0, 10.0, 0.0]),
            ("neck_02", "neck_01", [0.0, 6.0, 0.0]),
            ("head", "neck_02", [0.0, 11.0, 0.0]),
            ("ik_foot_root", "root", [0.0, 0.0, 0.0]),
            ("ik_hand_root", "root", [0.0, 0.0, 0.0]),
        ],
        left: &[
            ("clavicle_l", "spine_05", [4.0, 10.0, 0.0]),
            ("upperarm_l", "clavicle_l", [14.0, 2.0, 0.0]),
            ("upperarm_twist_01_l", "upperarm_l", [10.0, 0.0, 0.0]),
            ("lowerarm_l", "upperarm_l", [28.0, 0.0, 0.0]),
            ("lowerarm_twist_01_l", "lowerarm_l", [12.0, 0.0, 0.0]),
            ("hand_l", "lowerarm_l", [26.0, 0.0, 0.0]),
            ("middle_metacarpal_l", "hand_l", [3.0, 0.0, 0.0]),
            ("middle_01_l", "middle_metacarpal_l", [7.0, 0.0, 0.0]),
            ("thumb_01_l", "hand_l", [2.0, 0.0, 3.0]),
            ("thigh_l", "pelvis", [9.0, -5.0, 0.0]),
            ("thigh_twist_01_l", "thigh_l", [0.0, -20.0, 0.0]),
            ("calf_l", "thigh_l", [0.0, -42.0, 0.0]),
            ("foot_l", "calf_l", [0.0, -40.0, 0.0]),
            ("ball_l", "foot_l", [0.0, -6.0, 13.0]),
            ("ik_foot_l", "ik_foot_root", [9.0, 8.0, 0.0]),
            ("ik_hand_l", "ik_hand_root", [60.0, 140.0, 0.0]),
        ],
        mirror: mirror_suffix,
        want: &[
            (Joint::Hips, "pelvis"),
            (Joint::Spine, "spine_01"),
            (Joint::Spine1, "spine_03"),
            (Joint::Spine2, "spine_05"),
            (Joint::Neck, "neck_01"),
            (Joint::Head, "head"),
            (Joint::LeftShoulder, "clavicle_l"),
            (Joint::LeftArm, "upperarm_l"),
            (Joint::LeftForeArm, "lowerarm_l"),
            (Joint::LeftHand, "hand_l"),
            (Joint::LeftHandEnd, "middle_01_l"),
            (Joint::LeftUpLeg, "thigh_l"),
            (Joint::LeftLeg, "calf_l"),
            (Joint::LeftFoot, "foot_l"),
            (Joint::LeftToeBase, "ball_l"),
        ],
    });
}

#[test]
fn maps_unity_humanoid() {
    check(&Family {
        name: "unity",
        prefix: "",
        centre: &[
            ("Hips", "", [0.0, 95.0, 0.0]),
            ("Spine", "Hips", [0.0, 10.0, 0.0]),
            ("Chest", "Spine", [0.0, 12.0, 0.0]),
            ("UpperChest", "Chest", [0.0, 12.0, 0.0]),
            ("Neck", "UpperChest", [0.0, 16.0, 0.0]),
            ("Head", "Neck", [0.0, 11.0, 0.0]),
        ],
        left: &[
            ("LeftShoulder", "UpperChest", [4.0, 12.0, 0.0]),
            ("LeftUpperArm", "LeftShoulder", [14.0, 2.0, 0.0]),
            ("LeftLowerArm", "LeftUpperArm", [28.0, 0.0, 0.0]),
            ("LeftHand", "LeftLowerArm", [26.0, 0.0, 0.0]),
            ("LeftMiddleProximal", "LeftHand", [10.0, 0.0, 0.0]),
            ("LeftUpperLeg", "Hips", [9.0, -5.0, 0.0]),
            ("LeftLowerLeg", "LeftUpperLeg", [0.0, -42.0, 0.0]),
            ("LeftFoot", "LeftLowerLeg", [0.0, -40.0, 0.0]),
            ("LeftToes", "LeftFoot", [0.0, -6.0, 13.0]),
        ],
        mirror: mirror_word,
        want: &[
            (Joint::Hips, "Hips"),
            (Joint::Spine, "Spine"),
            (Joint::Spine1, "Chest"),
            (Joint::Spine2, "UpperChest"),
            (Joint::Neck, "Neck"),
            (Joint::Head, "Head"),
            (Joint::LeftShoulder, "LeftShoulder"),
            (Joint::LeftArm, "LeftUpperArm"),
            (Joint::LeftForeArm, "LeftLowerArm"),
            (Joint::LeftHand, "LeftHand"),
            (Joint::LeftHandEnd, "LeftMiddleProximal"),
            (Joint::LeftUpLeg, "LeftUpperLeg"),
            (Joint::LeftLeg, "LeftLowerLeg"),
            (Joint::LeftFoot, "LeftFoot"),
            (Joint::LeftToeBase, "LeftToes"),
        ],
    });
}

#[test]
fn maps_humanik_with_character_prefix() {
    const LEFT: &[Row] = &{
        let [a, b, c] = upleg_leg_foot!("Hips");
        [
            ("LeftShoulder", "Spine3", [4.0, 12.0, 0.0]),
            ("LeftArm", "LeftShoulder", [14.0, 2.0, 0.0]),
            ("LeftArmRoll", "LeftArm", [12.0, 0.0, 0.0]),
            ("LeftForeArm", "LeftArm", [28.0, 0.0, 0.0]),
            ("LeftForeArmRoll", "LeftForeArm", [12.0, 0.0, 0.0]),
            ("LeftHand", "LeftForeArm", [26.0, 0.0, 0.0]),
            a,
            ("LeftUpLegRoll", "LeftUpLeg", [0.0, -20.0, 0.0]),
            b,
            c,
            ("LeftToeBase", "LeftFoot", [0.0, -6.0, 13.0]),
        ]
    };
    check(&Family {
        name: "humanik",
        prefix: "Character1_",
        centre: &[
            ("Hips", "", [0.0, 95.0, 0.0]),
            ("Spine", "Hips", [0.0, 8.0, 0.0]),
            ("Spine1", "Spine", [0.0, 8.0, 0.0]),
            ("Spine2", "Spine1", [0.0, 8.0, 0.0]),
            ("Spine3", "Spine2", [0.0, 8.0, 0.0]),
            ("Neck", "Spine3", [0.0, 16.0, 0.0]),
            ("Head", "Neck", [0.0, 11.0, 0.0]),
        ],
        left: LEFT,
        mirror: mirror_word,
        want: &[
            (Joint::Hips, "Hips"),
            (Joint::Spine, "Spine"),
            (Joint::Spine1, "Spine1"),
            (Joint::Spine2, "Spine3"),
            (Joint::Neck, "Neck"),
            (Joint::Head, "Head"),
            (Joint::LeftShoulder, "LeftShoulder"),
            (Joint::LeftArm, "LeftArm"),
            (Joint::LeftForeArm, "LeftForeArm"),
            (Joint::LeftHand, "LeftHand"),
            (Joint::LeftUpLeg, "LeftUpLeg"),
            (Joint::LeftLeg, "LeftLeg"),
            (Joint::LeftFoot, "LeftFoot"),
            (Joint::LeftToeBase, "LeftToeBase"),
        ],
    });
}

#[test]
fn maps_rokoko() {
    check(&Family {
        name: "rokoko",
        prefix: "",
        centre: &[
            ("Hips", "", [0.0, 95.0, 0.0]),
            ("Spine1", "Hips", [0.0, 8.0, 0.0]),
            ("Spine2", "Spine1", [0.0, 8.0, 0.0]),
            ("Spine3", "Spine2", [0.0, 8.0, 0.0]),
            ("Spine4", "Spine3", [0.0, 8.0, 0.0]),
            ("Neck", "Spine4", [0.0, 16.0, 0.0]),
            ("Head", "Neck", [0.0, 11.0, 0.0]),
        ],
        left: &[
            ("LeftShoulder", "Spine4", [4.0, 12.0, 0.0]),
            ("LeftArm", "LeftShoulder", [14.0, 2.0, 0.0]),
            ("LeftForeArm", "LeftArm", [28.0, 0.0, 0.0]),
            ("LeftHand", "LeftForeArm", [26.0, 0.0, 0.0]),
            ("LeftThigh", "Hips", [9.0, -5.0, 0.0]),
            ("LeftShin", "LeftThigh", [0.0, -42.0, 0.0]),
            ("LeftFoot", "LeftShin", [0.0, -40.0, 0.0]),
            ("LeftToe", "LeftFoot", [0.0, -6.0, 13.0]),
            ("LeftToe_End", "LeftToe", [0.0, 0.0, 6.0]),
        ],
        mirror: mirror_word,
        want: &[
            (Joint::Hips, "Hips"),
            (Joint::Spine, "Spine1"),
            (Joint::Spine1, "Spine2"),
            (Joint::Spine2, "Spine4"),
            (Joint::Neck, "Neck"),
            (Joint::Head, "Head"),
            (Joint::LeftShoulder, "LeftShoulder"),
            (Joint::LeftArm, "LeftArm"),
            (Joint::LeftForeArm, "LeftForeArm"),
            (Joint::LeftHand, "LeftHand"),
            (Joint::LeftUpLeg, "LeftThigh"),
            (Joint::LeftLeg, "LeftShin"),
            (Joint::LeftFoot, "LeftFoot"),
            (Joint::LeftToeBase, "LeftToe"),
        ],
    });
}

#[test]
fn maps_xsens() {
    check(&Family {
        name: "xsens",
        prefix: "",
        centre: &[
            ("Pelvis", "", [0.0, 95.0, 0.0]),
            ("L5", "Pelvis", [0.0, 8.0, 0.0]),
            ("L3", "L5", [0.0, 8.0, 0.0]),
            ("T12", "L3", [0.0, 8.0, 0.0]),
            ("T8", "T12", [0.0, 8.0, 0.0]),
            ("Neck", "T8", [0.0, 16.0, 0.0]),
            ("Head", "Neck", [0.0, 11.0, 0.0]),
        ],
        left: &[
            ("LeftShoulder", "T8", [4.0, 12.0, 0.0]),
            ("LeftUpperArm", "LeftShoulder", [14.0, 2.0, 0.0]),
            ("LeftForeArm", "LeftUpperArm", [28.0, 0.0, 0.0]),
            ("LeftHand", "LeftForeArm", [26.0, 0.0, 0.0]),
            ("LeftUpperLeg", "Pelvis", [9.0, -5.0, 0.0]),
            ("LeftLowerLeg", "LeftUpperLeg", [0.0, -42.0, 0.0]),
            ("LeftFoot", "LeftLowerLeg", [0.0, -40.0, 0.0]),
            ("LeftToe", "LeftFoot", [0.0, -6.0, 13.0]),
        ],
        mirror: mirror_word,
        want: &[
            (Joint::Hips, "Pelvis"),
            (Joint::Spine, "L5"),
            (Joint::Spine1, "L3"),
            (Joint::Spine2, "T8"),
            (Joint::Neck, "Neck"),
            (Joint::Head, "Head"),
            (Joint::LeftShoulder, "LeftShoulder"),
            (Joint::LeftArm, "LeftUpperArm"),
            (Joint::LeftForeArm, "LeftForeArm"),
            (Joint::LeftHand, "LeftHand"),
            (Joint::LeftUpLeg, "LeftUpperLeg"),
            (Joint::LeftLeg, "LeftLowerLeg"),
            (Joint::LeftFoot, "LeftFoot"),
            (Joint::LeftToeBase, "LeftToe"),
        ],
    });
}

#[test]
fn maps_perception_neuron() {
    const LEFT: &[Row] = &{
        let [a, b, c] = upleg_leg_foot!("Hips");
        [
            ("LeftShoulder", "Spine3", [4.0, 12.0, 0.0]),
            ("LeftArm", "LeftShoulder", [14.0, 2.0, 0.0]),
            ("LeftForeArm", "LeftArm", [28.0, 0.0, 0.0]),
            ("LeftHand", "LeftForeArm", [26.0, 0.0, 0.0]),
            ("LeftHandMiddle1", "LeftHand", [10.0, 0.0, 0.0]),
            ("LeftHandMiddle2", "LeftHandMiddle1", [3.0, 0.0, 0.0]),
            a,
            b,
            c,
        ]
    };
    const WANT: &[(Joint, &str)] = &{
        let mut w = [(Joint::Hips, ""); 14];
        let mut i = 0;
        while i < SAME_NAMES.len() {
            w[i] = SAME_NAMES[i];
            i += 1;
        }
        w[3] = (Joint::Spine2, "Spine3");
        w[13] = (Joint::LeftHandEnd, "LeftHandMiddle1");
        w
    };
    check(&Family {
        name: "neuron",
        prefix: "",
        centre: &[
            ("Hips", "", [0.0, 95.0, 0.0]),
            ("Spine", "Hips", [0.0, 8.0, 0.0]),
            ("Spine1", "Spine", [0.0, 8.0, 0.0]),
            ("Spine2", "Spine1", [0.0, 8.0, 0.0]),
            ("Spine3", "Spine2", [0.0, 8.0, 0.0]),
            ("Neck", "Spine3", [0.0, 16.0, 0.0]),
            ("Head", "Neck", [0.0, 11.0, 0.0]),
        ],
        left: LEFT,
        mirror: mirror_word,
        want: WANT,
    });
}

#[test]
fn maps_vrm_humanoid_names() {
    check(&Family {
        name: "vrm",
        prefix: "",
        centre: &[
            ("hips", "", [0.0, 95.0, 0.0]),
            ("spine", "hips", [0.0, 10.0, 0.0]),
            ("chest", "spine", [0.0, 12.0, 0.0]),
            ("upperChest", "chest", [0.0, 12.0, 0.0]),
            ("neck", "upperChest", [0.0, 16.0, 0.0]),
            ("head", "neck", [0.0, 11.0, 0.0]),
        ],
        left: &[
            ("leftShoulder", "upperChest", [4.0, 12.0, 0.0]),
            ("leftUpperArm", "leftShoulder", [14.0, 2.0, 0.0]),
            ("leftLowerArm", "leftUpperArm", [28.0, 0.0, 0.0]),
            ("leftHand", "leftLowerArm", [26.0, 0.0, 0.0]),
            ("leftUpperLeg", "hips", [9.0, -5.0, 0.0]),
            ("leftLowerLeg", "leftUpperLeg", [0.0, -42.0, 0.0]),
            ("leftFoot", "leftLowerLeg", [0.0, -40.0, 0.0]),
            ("leftToes", "leftFoot", [0.0, -6.0, 13.0]),
        ],
        mirror: mirror_word,
        want: &[
            (Joint::Hips, "hips"),
            (Joint::Spine, "spine"),
            (Joint::Spine1, "chest"),
            (Joint::Spine2, "upperChest"),
            (Joint::Neck, "neck"),
            (Joint::Head, "head"),
            (Joint::LeftShoulder, "leftShoulder"),
            (Joint::LeftArm, "leftUpperArm"),
            (Joint::LeftForeArm, "leftLowerArm"),
            (Joint::LeftHand, "leftHand"),
            (Joint::LeftUpLeg, "leftUpperLeg"),
            (Joint::LeftLeg, "leftLowerLeg"),
            (Joint::LeftFoot, "leftFoot"),
            (Joint::LeftToeBase, "leftToes"),
        ],
    });
}

#[test]
fn maps_vrm_j_bip_names() {
    check(&Family {
        name: "vrm-jbip",
        prefix: "",
        centre: &[
            ("Root", "", [0.0, 0.0, 0.0]),
            ("J_Bip_C_Hips", "Root", [0.0, 95.0, 0.0]),
            ("J_Bip_C_Spine", "J_Bip_C_Hips", [0.0, 10.0, 0.0]),
            ("J_Bip_C_Chest", "J_Bip_C_Spine", [0.0, 12.0, 0.0]),
            ("J_Bip_C_UpperChest", "J_Bip_C_Chest", [0.0, 12.0, 0.0]),
            ("J_Bip_C_Neck", "J_Bip_C_UpperChest", [0.0, 16.0, 0.0]),
            ("J_Bip_C_Head", "J_Bip_C_Neck", [0.0, 11.0, 0.0]),
        ],
        left: &[
            ("J_Bip_L_Shoulder", "J_Bip_C_UpperChest", [4.0, 12.0, 0.0]),
            ("J_Bip_L_UpperArm", "J_Bip_L_Shoulder", [14.0, 2.0, 0.0]),
            ("J_Bip_L_LowerArm", "J_Bip_L_UpperArm", [28.0, 0.0, 0.0]),
            ("J_Bip_L_Hand", "J_Bip_L_LowerArm", [26.0, 0.0, 0.0]),
            ("J_Bip_L_Middle1", "J_Bip_L_Hand", [10.0, 0.0, 0.0]),
            ("J_Bip_L_UpperLeg", "J_Bip_C_Hips", [9.0, -5.0, 0.0]),
            ("J_Bip_L_LowerLeg", "J_Bip_L_UpperLeg", [0.0, -42.0, 0.0]),
            ("J_Bip_L_Foot", "J_Bip_L_LowerLeg", [0.0, -40.0, 0.0]),
            ("J_Bip_L_ToeBase", "J_Bip_L_Foot", [0.0, -6.0, 13.0]),
        ],
        mirror: |s| s.replacen("_L_", "_R_", 1),
        want: &[
            (Joint::Hips, "J_Bip_C_Hips"),
            (Joint::Spine, "J_Bip_C_Spine"),
            (Joint::Spine1, "J_Bip_C_Chest"),
            (Joint::Spine2, "J_Bip_C_UpperChest"),
            (Joint::Neck, "J_Bip_C_Neck"),
            (Joint::Head, "J_Bip_C_Head"),
            (Joint::LeftShoulder, "J_Bip_L_Shoulder"),
            (Joint::LeftArm, "J_Bip_L_UpperArm"),
            (Joint::LeftForeArm, "J_Bip_L_LowerArm"),
            (Joint::LeftHand, "J_Bip_L_Hand"),
            (Joint::LeftHandEnd, "J_Bip_L_Middle1"),
            (Joint::LeftUpLeg, "J_Bip_L_UpperLeg"),
            (Joint::LeftLeg, "J_Bip_L_LowerLeg"),
            (Joint::LeftFoot, "J_Bip_L_Foot"),
            (Joint::LeftToeBase, "J_Bip_L_ToeBase"),
        ],
    });
}

#[test]
fn maps_older_mocap_names() {
    // `LeftShoulder` is the upper arm here: the collar above it is the clavicle.
    check(&Family {
        name: "older",
        prefix: "",
        centre: &[
            ("Hips", "", [0.0, 95.0, 0.0]),
            ("Chest", "Hips", [0.0, 15.0, 0.0]),
            ("Chest2", "Chest", [0.0, 18.0, 0.0]),
            ("Neck", "Chest2", [0.0, 16.0, 0.0]),
            ("Head", "Neck", [0.0, 11.0, 0.0]),
        ],
        left: &[
            ("LeftCollar", "Chest2", [4.0, 12.0, 0.0]),
            ("LeftShoulder", "LeftCollar", [14.0, 2.0, 0.0]),
            ("LeftElbow", "LeftShoulder", [28.0, 0.0, 0.0]),
            ("LeftWrist", "LeftElbow", [26.0, 0.0, 0.0]),
            ("LeftHip", "Hips", [9.0, -5.0, 0.0]),
            ("LeftKnee", "LeftHip", [0.0, -42.0, 0.0]),
            ("LeftAnkle", "LeftKnee", [0.0, -40.0, 0.0]),
        ],
        mirror: mirror_word,
        want: &[
            (Joint::Hips, "Hips"),
            (Joint::Spine, "Chest"),
            (Joint::Spine2, "Chest2"),
            (Joint::Neck, "Neck"),
            (Joint::Head, "Head"),
            (Joint::LeftShoulder, "LeftCollar"),
            (Joint::LeftArm, "LeftShoulder"),
            (Joint::LeftForeArm, "LeftElbow"),
            (Joint::LeftHand, "LeftWrist"),
            (Joint::LeftUpLeg, "LeftHip"),
            (Joint::LeftLeg, "LeftKnee"),
            (Joint::LeftFoot, "LeftAnkle"),
        ],
    });
    check(&Family {
        name: "older-lowercase",
        prefix: "",
        centre: &[
            ("hips", "", [0.0, 95.0, 0.0]),
            ("spine", "hips", [0.0, 15.0, 0.0]),
            ("chest", "spine", [0.0, 18.0, 0.0]),
            ("neck", "chest", [0.0, 16.0, 0.0]),
            ("head", "neck", [0.0, 11.0, 0.0]),
        ],
        left: &[
            ("l_collar", "chest", [4.0, 12.0, 0.0]),
            ("l_shoulder", "l_collar", [14.0, 2.0, 0.0]),
            ("l_elbow", "l_shoulder", [28.0, 0.0, 0.0]),
            ("l_wrist", "l_elbow", [26.0, 0.0, 0.0]),
            ("l_hip", "hips", [9.0, -5.0, 0.0]),
            ("l_knee", "l_hip", [0.0, -42.0, 0.0]),
            ("l_ankle", "l_knee", [0.0, -40.0, 0.0]),
            ("l_toe", "l_ankle", [0.0, -6.0, 13.0]),
        ],
        mirror: |s| s.replacen("l_", "r_", 1),
        want: &[
            (Joint::Hips, "hips"),
            (Joint::Spine, "spine"),
            (Joint::Spine2, "chest"),
            (Joint::Neck, "neck"),
            (Joint::Head, "head"),
            (Joint::LeftShoulder, "l_collar"),
            (Joint::LeftArm, "l_shoulder"),
            (Joint::LeftForeArm, "l_elbow"),
            (Joint::LeftHand, "l_wrist"),
            (Joint::LeftUpLeg, "l_hip"),
            (Joint::LeftLeg, "l_knee"),
            (Joint::LeftFoot, "l_ankle"),
            (Joint::LeftToeBase, "l_toe"),
        ],
    });
}

#[test]
fn a_rig_without_arms_lists_the_arm_joints() {
    let family = Family {
        name: "no-arms",
        prefix: "",
        centre: MIXAMO_CENTRE,
        left: &MIXAMO_LEFT_LEGS,
        mirror: mirror_word,
        want: &[],
    };
    let rig = family.rig();
    let file = parse("no-arms.bvh", &rig.bvh()).unwrap();
    let clip = MotionClip::from_bvh(&file, &BvhImport::CENTIMETRES);
    let e = clip.joint_map(&Default::default()).unwrap_err();
    // Clavicles and wrists can be derived, upper arms and forearms cannot.
    assert_eq!(
        e.missing,
        ["LeftArm", "LeftForeArm", "RightArm", "RightForeArm"]
    );
}

const MIXAMO_LEFT_LEGS: [Row; 5] = {
    let [a, b, c] = upleg_leg_foot!("Hips");
    [
        a,
        b,
        c,
        ("LeftToeBase", "LeftFoot", [0.0, -6.0, 13.0]),
        ("LeftToe_End", "LeftToeBase", [0.0, 0.0, 6.0]),
    ]
};

#[test]
fn maps_a_sparse_rig_without_neck_clavicles_or_wrists() {
    // DeepMimic's humanoid: the arms hang from the one chest joint and end at the forearms.
    check(&Family {
        name: "sparse",
        prefix: "",
        centre: SPARSE_CENTRE,
        left: &SPARSE_LEFT,
        mirror: mirror_word,
        want: &[
            (Joint::Hips, "Hips"),
            (Joint::Spine, "Chest"),
            (Joint::Spine2, "Chest"),
            (Joint::Head, "Head"),
            (Joint::LeftArm, "LeftArm"),
            (Joint::LeftForeArm, "LeftForeArm"),
            (Joint::LeftUpLeg, "LeftUpLeg"),
            (Joint::LeftLeg, "LeftLeg"),
            (Joint::LeftFoot, "LeftFoot"),
        ],
    });
}

const SPARSE_CENTRE: &[Row] = &[
    ("Hips", "", [0.0, 95.0, 0.0]),
    ("Chest", "Hips", [0.0, 24.0, 0.0]),
    ("Head", "Chest", [0.0, 40.0, 0.0]),
];

const SPARSE_LEFT: [Row; 5] = [
    ("LeftArm", "Chest", [18.0, 24.0, 0.0]),
    ("LeftForeArm", "LeftArm", [28.0, 0.0, 0.0]),
    ("LeftUpLeg", "Hips", [9.0, -5.0, 0.0]),
    ("LeftLeg", "LeftUpLeg", [0.0, -42.0, 0.0]),
    ("LeftFoot", "LeftLeg", [0.0, -40.0, 0.0]),
];

/// A forearm with a joint below that no name calls a hand: the arm is not guessed to end at the
/// forearm (the wrist would be lost); the user names the hand.
#[test]
fn a_hand_the_names_do_not_tell_is_named_by_an_override() {
    let mut left = SPARSE_LEFT.to_vec();
    left.push(("LeftPaw", "LeftForeArm", [26.0, 0.0, 0.0]));
    let left: &'static [Row] = Box::leak(left.into_boxed_slice());
    let family = Family {
        name: "paws",
        prefix: "",
        centre: SPARSE_CENTRE,
        left,
        mirror: mirror_word,
        want: &[],
    };
    let file = parse("paws.bvh", &family.rig().bvh()).unwrap();
    let clip = MotionClip::from_bvh(&file, &BvhImport::CENTIMETRES);
    let e = clip.joint_map(&Default::default()).unwrap_err();
    assert_eq!(
        e.missing,
        ["LeftArm", "LeftForeArm", "RightArm", "RightForeArm"]
    );
    let named = clip
        .overrides([("LeftPaw", "LeftHand"), ("RightPaw", "RightHand")])
        .unwrap();
    let map = clip.joint_map(&named).unwrap();
    let paw = clip
        .joint_names
        .iter()
        .position(|n| n == "LeftPaw")
        .unwrap();
    assert_eq!(
        map.sources[Joint::LeftHand.index()],
        JointSource::Mapped(paw)
    );
}

/// The real DeepMimic walk (assets/real): on the canonical skeleton every frame keeps the
/// source's upper arms, its forearms (to the End Site the derived wrist replaces) and its trunk
/// (chest to head, through the derived neck) pointing the same way.
#[test]
fn a_real_sparse_rig_keeps_its_bone_directions() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/real/deepmimic_walk.bvh"
    );
    let file = parse(path, &std::fs::read_to_string(path).unwrap()).unwrap();
    let clip = MotionClip::from_bvh(&file, &BvhImport::CENTIMETRES);
    let map = clip.joint_map(&Default::default()).unwrap();
    let skeleton = Skeleton::new(clip.bind_height());
    let src = |name: &str| clip.joint_names.iter().position(|n| n == name).unwrap();
    let angle = |a: glam::Vec3, b: glam::Vec3| a.angle_between(b).to_degrees();
    let mut worst = 0.0f32;
    for (f, pose) in clip.to_canonical_poses(&map).iter().enumerate() {
        let g = skeleton.forward(pose);
        let at = |j: Joint| g.position(j);
        let s = |name: &str| clip.frames[f][src(name)].0;
        for (side, arm, fore, hand) in [
            ("Left", Joint::LeftArm, Joint::LeftForeArm, Joint::LeftHand),
            (
                "Right",
                Joint::RightArm,
                Joint::RightForeArm,
                Joint::RightHand,
            ),
        ] {
            let (a, fa) = (format!("{side}Arm"), format!("{side}ForeArm"));
            worst = worst.max(angle(at(fore) - at(arm), s(&fa) - s(&a)));
            let (_, r) = clip.frames[f][src(&fa)];
            let end_site = file.joints[src(&fa)].end_site.unwrap();
            worst = worst.max(angle(at(hand) - at(fore), r * end_site));
        }
        worst = worst.max(angle(
            at(Joint::Head) - at(Joint::Spine2),
            s("Head") - s("Chest"),
        ));
    }
    assert!(worst < 1.0, "worst bone direction difference {worst:.2}°");
}
