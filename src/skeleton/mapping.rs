//! Automatic mapping of a source rig onto the canonical joints, from the hierarchy plus name
//! fragments, so that common rigs (Mixamo, CMU, Unreal, Unity, HumanIK, Rokoko, Xsens,
//! Perception Neuron, VRM, older mocap namings) need no flags.
//!
//! The walk: the feet are found by name and the hips are where the two legs meet; the head is
//! found by name, and the path from the hips up to it is the spine chain; the hands are found by
//! name, and their paths up to the spine chain are the arms. Along each chain, joints are
//! placed by their fragments and, where a name says nothing, by their place in the chain (the
//! joint above the forearm is the upper arm); a rig without hands ends its arms at the
//! forearms. Spine joints are spread onto Spine / Spine1 / Spine2: Spine is the first above the
//! hips, Spine2 the one the arms hang from, Spine1 the middle of those in between (derived when
//! there are none). Helper bones (IK, twist, roll) never take part.

use super::names::{self, NameInfo, Part, Side};
use super::{JOINT_COUNT, Joint};
use glam::Vec3;

/// A source rig as the mapper sees it.
#[derive(Clone, Copy, Debug)]
pub struct RigShape<'a, S> {
    pub names: &'a [S],
    /// Parent index per joint (`None` for roots); out-of-range parents count as roots.
    pub parents: &'a [Option<usize>],
    /// Bind-pose world positions (metres, Y up), used only to tell left from right when the
    /// names do not; may be empty.
    pub positions: &'a [Vec3],
}

/// The tree with each joint's name read.
struct Tree {
    info: Vec<NameInfo>,
    parent: Vec<Option<usize>>,
    depth: Vec<usize>,
    positions: Vec<Vec3>,
}

impl Tree {
    fn new<S: AsRef<str>>(rig: &RigShape<'_, S>) -> Tree {
        let n = rig.names.len();
        let parent: Vec<Option<usize>> = (0..n)
            .map(|i| {
                rig.parents
                    .get(i)
                    .copied()
                    .flatten()
                    .filter(|&p| p < n && p != i)
            })
            .collect();
        // Depth by walking up, bounded so that a cyclic parent list cannot hang.
        let depth = (0..n)
            .map(|i| {
                let mut d = 0;
                let mut c = parent[i];
                while let Some(p) = c
                    && d < n
                {
                    d += 1;
                    c = parent[p];
                }
                d
            })
            .collect();
        Tree {
            info: rig.names.iter().map(|s| names::read(s.as_ref())).collect(),
            parent,
            depth,
            positions: rig.positions.to_vec(),
        }
    }

    fn len(&self) -> usize {
        self.info.len()
    }

    fn part(&self, i: usize) -> Option<Part> {
        self.info[i].part
    }

    /// `i` and its ancestors, nearest first.
    fn up(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        let mut cur = Some(i);
        let mut steps = 0;
        std::iter::from_fn(move || {
            let c = cur.filter(|_| steps <= self.len())?;
            steps += 1;
            cur = self.parent[c];
            Some(c)
        })
    }

    /// Whether a child of `i` passes `keep`.
    fn has_child(&self, i: usize, keep: impl Fn(usize) -> bool) -> bool {
        (0..self.len()).any(|c| self.parent[c] == Some(i) && keep(c))
    }

    fn is_below(&self, i: usize, ancestor: usize) -> bool {
        self.up(i).skip(1).any(|a| a == ancestor)
    }

    /// Joints strictly below `top` down to `bottom` (inclusive), top first, helpers left out;
    /// `None` when `bottom` is not below `top`.
    fn chain(&self, top: usize, bottom: usize) -> Option<Vec<usize>> {
        if !self.is_below(bottom, top) {
            return None;
        }
        let mut path: Vec<usize> = self.up(bottom).take_while(|&a| a != top).collect();
        path.retain(|&i| i == bottom || self.part(i) != Some(Part::Helper));
        path.reverse();
        Some(path)
    }

    /// The shallowest joint passing `keep` (lowest index on ties).
    fn shallowest(&self, keep: impl Fn(usize) -> bool) -> Option<usize> {
        (0..self.len())
            .filter(|&i| keep(i))
            .min_by_key(|&i| (self.depth[i], i))
    }

    /// The shallowest joint below `top` passing `keep`, at most `levels` below it.
    fn below(&self, top: usize, levels: usize, keep: impl Fn(usize) -> bool) -> Option<usize> {
        self.shallowest(|i| {
            self.depth[i] <= self.depth[top] + levels && self.is_below(i, top) && keep(i)
        })
    }

    /// Left and right joints of `part`: by the names' sides, else (two joints, no sides) by
    /// their bind positions (+X is the character's left).
    fn pair(&self, part: Part, keep: impl Fn(usize) -> bool) -> [Option<usize>; 2] {
        let of = |side: Side| {
            self.shallowest(|i| self.info[i].side == side && self.part(i) == Some(part) && keep(i))
        };
        let sided = [of(Side::Left), of(Side::Right)];
        if sided != [None, None] || self.positions.len() != self.len() {
            return sided;
        }
        let centre: Vec<usize> = (0..self.len())
            .filter(|&i| self.part(i) == Some(part) && keep(i))
            .collect();
        match centre[..] {
            [a, b] if self.positions[a].x != self.positions[b].x => {
                if self.positions[a].x > self.positions[b].x {
                    [Some(a), Some(b)]
                } else {
                    [Some(b), Some(a)]
                }
            }
            _ => sided,
        }
    }
}

/// The last joint before `end` in `chain` whose part is one of `parts`, else the one just before
/// `end`.
fn place(tree: &Tree, chain: &[usize], end: usize, parts: &[Part]) -> Option<usize> {
    let by_name = chain[..end]
        .iter()
        .rposition(|&i| tree.part(i).is_some_and(|p| parts.contains(&p)));
    by_name.or(end.checked_sub(1))
}

/// Canonical joint → source joint, as far as the walk gets. `fixed` (from explicit overrides)
/// anchors the walk: a fixed hips, head, hand or foot is used instead of the one found by name.
pub fn propose<S: AsRef<str>>(
    rig: &RigShape<'_, S>,
    fixed: &[Option<usize>; JOINT_COUNT],
) -> [Option<usize>; JOINT_COUNT] {
    let tree = Tree::new(rig);
    let mut out = [None; JOINT_COUNT];
    let get = |j: Joint| fixed[j.index()];
    let usable = |i: usize| !matches!(tree.part(i), Some(Part::Helper | Part::End));
    let found = tree.pair(Part::Foot, usable);
    let feet = [
        get(Joint::LeftFoot).or(found[0]),
        get(Joint::RightFoot).or(found[1]),
    ];
    let hips = get(Joint::Hips)
        .or_else(|| meeting_point(&tree, feet))
        .or_else(|| tree.shallowest(|i| tree.part(i) == Some(Part::Hips)));
    let Some(hips) = hips else {
        // Without hips there is no tree to walk; a head found by name is still worth saying.
        out[Joint::Head.index()] =
            get(Joint::Head).or_else(|| tree.shallowest(|i| tree.part(i) == Some(Part::Head)));
        return out;
    };
    out[Joint::Hips.index()] = Some(hips);
    let mut legs = Vec::new();
    for (foot, side) in feet.into_iter().zip([Side::Left, Side::Right]) {
        if let Some(chain) = foot.and_then(|f| tree.chain(hips, f)) {
            place_leg(&tree, &chain, side, &mut out);
            legs.push(chain[0]);
        }
    }
    let in_body =
        |i: usize| tree.is_below(i, hips) && !legs.iter().any(|&l| i == l || tree.is_below(i, l));
    let head = get(Joint::Head)
        .or_else(|| tree.shallowest(|i| tree.part(i) == Some(Part::Head) && in_body(i)));
    let spine = head.and_then(|h| tree.chain(hips, h)).unwrap_or_default();
    let on_spine = |i: usize| i == hips || spine.contains(&i);
    let limb = |i: usize| usable(i) && in_body(i) && !on_spine(i);
    let found = tree.pair(Part::Hand, limb);
    // A rig without wrists (DeepMimic) ends its arms at the forearm; the hand is derived. A
    // forearm with a joint below it has a hand the names did not tell: that stays missing.
    let fore = tree.pair(Part::ForeArm, |i| limb(i) && !tree.has_child(i, usable));
    let ends =
        [(Joint::LeftHand, 0), (Joint::RightHand, 1)].map(|(j, s)| match get(j).or(found[s]) {
            Some(hand) => Some(ArmEnd::Hand(hand)),
            None => fore[s].map(ArmEnd::ForeArm),
        });
    let branch = place_arms(&tree, ends, &spine, on_spine, &mut out);
    place_spine(&tree, &spine, branch, &mut out);
    out
}

/// The lowest joint of an arm chain: the hand, or the forearm of a rig without wrists.
#[derive(Clone, Copy)]
enum ArmEnd {
    Hand(usize),
    ForeArm(usize),
}

/// Both arms, each the path from its end up to the nearest spine joint; returns the index in
/// `spine` the arms hang from (the higher of the two).
fn place_arms(
    tree: &Tree,
    ends: [Option<ArmEnd>; 2],
    spine: &[usize],
    on_spine: impl Fn(usize) -> bool,
    out: &mut [Option<usize>; JOINT_COUNT],
) -> Option<usize> {
    let mut branch = None;
    for (end, side) in ends.into_iter().zip([Side::Left, Side::Right]) {
        let Some(end) = end else { continue };
        let (ArmEnd::Hand(last) | ArmEnd::ForeArm(last)) = end;
        let Some(top) = tree.up(last).skip(1).find(|&a| on_spine(a)) else {
            continue;
        };
        if let Some(chain) = tree.chain(top, last) {
            match end {
                ArmEnd::Hand(_) => place_arm(tree, &chain, side, out),
                ArmEnd::ForeArm(_) => place_upper_arm(tree, &chain, chain.len() - 1, side, out),
            }
            branch = branch.max(spine.iter().position(|&s| s == top));
        }
    }
    branch
}

/// Where the two leg chains meet: the hips.
fn meeting_point(tree: &Tree, feet: [Option<usize>; 2]) -> Option<usize> {
    let [Some(l), Some(r)] = feet else {
        return None;
    };
    let left: Vec<usize> = tree.up(l).collect();
    tree.up(r)
        .find(|a| left.contains(a))
        .filter(|&m| m != l && m != r)
}

fn sided(side: Side, left: Joint, right: Joint) -> usize {
    (if side == Side::Left { left } else { right }).index()
}

/// Thigh, knee, foot and toe on one leg chain (hips excluded, foot last).
fn place_leg(tree: &Tree, chain: &[usize], side: Side, out: &mut [Option<usize>; JOINT_COUNT]) {
    use Joint::*;
    let foot = chain.len() - 1;
    out[sided(side, LeftFoot, RightFoot)] = Some(chain[foot]);
    let knee = place(tree, chain, foot, &[Part::Knee, Part::Leg]);
    if let Some(k) = knee {
        out[sided(side, LeftLeg, RightLeg)] = Some(chain[k]);
        let thigh = place(tree, chain, k, &[Part::Thigh, Part::Hip, Part::Leg]);
        out[sided(side, LeftUpLeg, RightUpLeg)] = thigh.map(|t| chain[t]);
    }
    let toe = tree.below(chain[foot], 2, |i| tree.part(i) == Some(Part::Toe));
    out[sided(side, LeftToeBase, RightToeBase)] = toe;
}

/// Clavicle, upper arm, forearm, hand and hand end on one arm chain (spine excluded, hand
/// last).
fn place_arm(tree: &Tree, chain: &[usize], side: Side, out: &mut [Option<usize>; JOINT_COUNT]) {
    use Joint::*;
    let hand = chain.len() - 1;
    out[sided(side, LeftHand, RightHand)] = Some(chain[hand]);
    out[sided(side, LeftHandEnd, RightHandEnd)] = hand_end(tree, chain[hand]);
    if let Some(fore) = place(tree, chain, hand, &[Part::ForeArm]) {
        place_upper_arm(tree, chain, fore, side, out);
    }
}

/// Forearm (at `fore` in `chain`), upper arm and clavicle above it.
fn place_upper_arm(
    tree: &Tree,
    chain: &[usize],
    fore: usize,
    side: Side,
    out: &mut [Option<usize>; JOINT_COUNT],
) {
    use Joint::*;
    let upper = place(
        tree,
        chain,
        fore,
        &[Part::UpperArm, Part::Arm, Part::Shoulder],
    );
    let clavicle = upper.and_then(|u| place(tree, chain, u, &[Part::Clavicle, Part::Shoulder]));
    out[sided(side, LeftForeArm, RightForeArm)] = Some(chain[fore]);
    out[sided(side, LeftArm, RightArm)] = upper.map(|i| chain[i]);
    out[sided(side, LeftShoulder, RightShoulder)] = clavicle.map(|i| chain[i]);
}

/// The joint that ends the hand: the middle finger's first joint (about as far from the wrist
/// as the canonical hand end), else a finger base (CMU), else an end marker.
fn hand_end(tree: &Tree, hand: usize) -> Option<usize> {
    let core = |i: usize| tree.info[i].core.as_str();
    let middle = |i: usize| tree.part(i) == Some(Part::Finger) && core(i).contains("middle");
    let first = |i: usize| {
        let c = core(i);
        !c.contains("metacarpal") && (c.ends_with('1') || c.contains("proximal"))
    };
    tree.below(hand, 2, |i| middle(i) && first(i))
        .or_else(|| tree.below(hand, 2, middle))
        .or_else(|| tree.below(hand, 2, |i| core(i).contains("finger")))
        .or_else(|| tree.below(hand, 1, |i| tree.part(i) == Some(Part::End)))
}

/// Spine, Spine1, Spine2, Neck, Head and HeadEnd on the spine chain (hips excluded, head last);
/// `branch`: the chain index the arms hang from.
fn place_spine(
    tree: &Tree,
    chain: &[usize],
    branch: Option<usize>,
    out: &mut [Option<usize>; JOINT_COUNT],
) {
    use Joint::*;
    let Some(&head) = chain.last() else { return };
    out[Head.index()] = Some(head);
    out[HeadEnd.index()] = tree.below(head, 1, |i| tree.part(i) == Some(Part::End));
    let body = &chain[..chain.len() - 1];
    let neck = body
        .iter()
        .position(|&i| tree.part(i) == Some(Part::Neck))
        .or_else(|| branch.map(|b| b + 1).filter(|&n| n < body.len()));
    let torso = &body[..neck.unwrap_or(body.len())];
    out[Neck.index()] = neck.map(|n| body[n]);
    if torso.is_empty() {
        return;
    }
    let top = branch
        .filter(|&b| b < torso.len())
        .unwrap_or(torso.len() - 1);
    out[Spine.index()] = Some(torso[0]);
    out[Spine2.index()] = Some(torso[top]);
    // With no joint between Spine and Spine2, Spine1 is derived.
    out[Spine1.index()] = (top >= 2).then(|| torso[top / 2]);
}
