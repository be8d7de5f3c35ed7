//! `Session`: the per-character pipeline of docs/ARCHITECTURE.md, one frame at a time.
//!
//! Synchronous and I/O-free; buffers are allocated once. A frame runs in two stages so a server
//! can batch inference across sessions: [`Session::prepare`] senses (rays on both scenes,
//! contacts, label remapping, hand targets) and fills the network [`Condition`];
//! [`Session::finish`] takes the generators' output, solves the whole-body pose, seats the
//! pelvis ([`super::seat`]) and pins planted feet ([`FootLock`]).
//! [`Session::step`] does both with a batch of one.

use super::foot_lock::FootLock;
use super::options::{MODEL_FPS, Method, check_fps, check_height, default_weights};
use super::rate::Clock;
use super::seat::{plant_seated_feet, raise_trunk, settle_on_seat};
use super::tuning::Tuning;
use super::{LabelRules, RetargetError};
use crate::infer::{Condition, Generated, Generator, ModelInfo, Row};
use crate::scene::{LABEL_COUNT, Label, Scene};
use crate::sensing::contact::ContactLabels;
use crate::sensing::cylinder::Cylinder;
use crate::sensing::history::History;
use crate::sensing::keypose::{KEY_POSE_LEN, KeyPose};
use crate::sensing::rays::{InterFaceRays, RAY_COUNT};
use crate::sensing::root::Root;
use crate::sensing::voxel::Voxel;
use crate::skeleton::{
    DEFAULT_HEIGHT, Effector, GlobalPose, JOINT_COUNT, Joint, JointFrame, KEY_JOINTS, Pose,
    Skeleton, key_slot,
};
use crate::solve::feet::{Leg, shift_foot};
use crate::solve::hands::{hand_target, nearest_surface_target, same_place_target};
use crate::solve::{LmSettings, SolveReport, Solver, Targets, Weights};
use glam::Vec3;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Frames of continuous hand contact after which the hand counts as engaged (0.5 s at 30 FPS):
/// before, ω_h < ω_i so the key pose leads the reach; after, ω_h > ω_i so the hand stays on the
/// surface while it writes or points (paper §3.4).
pub const ENGAGE_FRAMES: u32 = 15;
/// ω_h once engaged, as a multiple of the engaging ω_h (0.5 → 2.0, above ω_i = 1).
pub const ENGAGED_HAND_FACTOR: f32 = 4.0;

/// How fast the trunk follows the base target (share of the remaining gap closed per frame):
/// a contact that starts or ends moves the pelvis over a few frames, not in one jump.
pub const BASE_FOLLOW: f32 = 0.5;
/// How fast a targeted hand's key joints follow its target, per frame: 90 % of the way in about
/// 15 frames (ENGAGE_FRAMES), so a reach to a surface of another kind is a reach, not a pop.
pub const HAND_FOLLOW: f32 = 0.15;

/// ω_r of the session solve. The paper's 0.1 multiplies a norm; on our squared residuals it held
/// the body back: fed the TRUE key poses of a walking clip, feet lagged by 8–9 cm (test
/// `true_key_poses_reproduce_the_source_body`); 0.01 gives 1.6 cm worst, 0.7 mm mean.
pub const REGULARIZER: f32 = 0.01;

/// ω_s of the faithful method: every local rotation (and the hips) stays near the source's, so
/// what no key joint pins (twists, the spine's bend between Hips and Spine2, the neck) keeps the
/// performer's motion. Small against the key joints (1–2): 0.1 rad costs what 7 mm of a limb
/// key joint does. Measured on the paired set (docs/EVAL.md): at 0.02 a hand reaching for a
/// board moved 17 cm stopped 5 cm short (paired BI 0.039); at 0.005 BI 0.029, root-frame
/// key-joint error 2.73 → 2.76 cm; identity is exact at any value.
pub const PRIOR_WEIGHT: f32 = 0.005;
/// How fast a joint group changes hands between the source and the generated key pose when its
/// interaction changes (share of the gap closed per frame: 90 % in 10 frames, a third of a
/// second at 30 FPS), so a contact that appears or goes away blends instead of popping.
pub const FIDELITY_FOLLOW: f32 = 0.2;

/// Everything a session needs besides the models.
#[derive(Clone, Debug)]
pub struct SessionConfig {
    pub source: Arc<Scene>,
    pub target: Arc<Scene>,
    /// Character height in metres (contact sphere radii and IIW bounds scale with it).
    pub height: f32,
    pub fps: f32,
    pub rules: LabelRules,
    pub weights: Weights,
    pub lm: LmSettings,
    /// `None`: z = 0 (deterministic). `Some(seed)`: z ~ N(0, I) from this seed.
    pub seed: Option<u64>,
    /// Pin planted toes after the solve ([`FootLock`]); on by default.
    pub foot_lock: bool,
    pub method: Method,
    /// The method's own numbers ([`Tuning`]); validated by [`Session::new`].
    pub tuning: Tuning,
}

impl SessionConfig {
    /// The defaults of [`SessionOptions`](super::SessionOptions) over two scenes.
    pub fn new(source: Arc<Scene>, target: Arc<Scene>) -> SessionConfig {
        SessionConfig {
            source,
            target,
            height: DEFAULT_HEIGHT,
            fps: MODEL_FPS,
            rules: LabelRules::default(),
            weights: default_weights(),
            lm: LmSettings::default(),
            seed: None,
            foot_lock: true,
            method: Method::default(),
            tuning: Tuning::default(),
        }
    }
}

/// Wall time of each stage of one frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StageTimings {
    pub sensing: Duration,
    pub inference: Duration,
    pub solve: Duration,
}

/// One answered frame.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct StepOutput {
    pub index: u64,
    /// The optimised whole-body pose q (hips translation + local rotations), world space.
    pub pose: Pose,
    pub global: GlobalPose,
    /// p̂^key as generated, in `root`'s frame.
    pub key_pose: KeyPose,
    pub root: Root,
    /// What the source frame touches in the source scene.
    pub source_contacts: ContactLabels,
    /// Those contacts after label remapping: what the network was asked to touch in the target.
    pub remapped: ContactLabels,
    /// Eq. 12 hand targets (left, right), world space.
    pub hand_targets: [Option<Vec3>; 2],
    pub solve: SolveReport,
    pub timings: StageTimings,
}

/// Per-stream state: the autoregressive history and every buffer the pipeline reuses.
pub struct Session {
    cfg: SessionConfig,
    skeleton: Skeleton,
    needs_rays: bool,
    needs_voxel: bool,
    needs_cylinder: bool,
    iiw_latent: usize,
    key_latent: usize,
    rng: Option<ChaCha8Rng>,
    source_global: GlobalPose,
    source_rays: Box<InterFaceRays>,
    target_rays: Box<InterFaceRays>,
    voxel: Box<Voxel>,
    cylinder: Box<Cylinder>,
    /// The frame's row: the condition `prepare` fills and the generator's answer; `None` while
    /// a batched generator holds it (`take_row`).
    row: Option<Box<Row>>,
    /// The generator's output buffer for `step` (its answer is swapped into the row).
    generated: Vec<Generated>,
    scratch: Vec<(f32, Vec3)>,
    solver: Solver,
    // Per-frame results of `prepare`, read by `finish`.
    pending: Option<Pending>,
    // History.
    frames: u64,
    history: History,
    prev_pose: Option<Pose>,
    hand_frames: [u32; 2],
    /// Current shift of the trunk key joints toward the base target (world).
    base_shift: Vec3,
    /// The same per hand (left, right), for the hand and (half) forearm key joints.
    hand_shift: [Vec3; 2],
    /// Faithful: the upper trunk's lean toward hand targets beyond the source arm's reach.
    reach_shift: Vec3,
    /// Shoulder-to-wrist length of the skeleton (metres).
    arm_length: f32,
    /// Hip-to-ankle length of the skeleton (metres).
    leg_length: f32,
    feet: FootLock,
    /// The skeleton's rest pose, forward (the rest heights of the feet for seat planting).
    rest: GlobalPose,
    /// Faithful method: how much each joint group follows the source (1) or the generated key
    /// pose (0), smoothed over frames; `None` before the first frame.
    fidelity: Option<Fidelity>,
    /// The client's frames (at `cfg.fps`) to model ticks and back ([`rate`](super::rate)).
    clock: Clock,
    /// Source poses of the ticks the last pushed frame calls for.
    ticks: Vec<Pose>,
}

/// What a session carries from one frame to the next: its history, not its setup or buffers.
/// [`Session::state`] takes it between frames; [`Session::restore`] puts it into a new session
/// of the same [`SessionConfig`], which then answers the next frames as the old one would.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct SessionState {
    frames: u64,
    /// Position of the latent sampler in its stream (`None`: z = 0).
    rng_word_pos: Option<u128>,
    history: History,
    prev_pose: Option<Pose>,
    hand_frames: [u32; 2],
    base_shift: Vec3,
    hand_shift: [Vec3; 2],
    reach_shift: Vec3,
    feet: FootLock,
    fidelity: Option<Fidelity>,
    clock: Clock,
}

impl SessionState {
    /// Client frames answered so far: the index of the next one.
    pub fn frames(&self) -> u64 {
        self.clock.frames()
    }
}

#[derive(Clone, Copy)]
struct Pending {
    root: Root,
    source_pose: Pose,
    source_contacts: ContactLabels,
    remapped: ContactLabels,
    hand_targets: [Option<Vec3>; 2],
    base_target: Option<Vec3>,
    /// The source's key joints, world frames.
    source_key: [JointFrame; 15],
    /// Per joint group, whether the source's interaction is kept in the target.
    kept: Fidelity,
    sensing: Duration,
}

/// One share per key-joint group: base (hips and thighs), spine (Spine2, head), arms and feet
/// (left, right).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct Fidelity {
    base: f32,
    spine: f32,
    arms: [f32; 2],
    feet: [f32; 2],
}

impl Fidelity {
    /// Which groups keep the source's interaction: a group lets go when its effector's contact
    /// changes kind or goes away, and with it everything it carries (the trunk carries the arms,
    /// the base carries everything).
    fn kept(source: &ContactLabels, remapped: &ContactLabels) -> Fidelity {
        let same = |e: Effector| f32::from(u8::from(source.touches(e) == remapped.touches(e)));
        let base = same(Effector::Base);
        let spine = base * same(Effector::Spine);
        Fidelity {
            base,
            spine,
            arms: [
                spine * same(Effector::LeftHand),
                spine * same(Effector::RightHand),
            ],
            feet: [
                base * same(Effector::LeftFoot),
                base * same(Effector::RightFoot),
            ],
        }
    }

    fn follow(&mut self, to: &Fidelity, rate: f32) {
        let step = |a: &mut f32, b: f32| *a += (b - *a) * rate;
        step(&mut self.base, to.base);
        step(&mut self.spine, to.spine);
        for s in 0..2 {
            step(&mut self.arms[s], to.arms[s]);
            step(&mut self.feet[s], to.feet[s]);
        }
    }

    fn min(&self) -> f32 {
        [
            self.base,
            self.spine,
            self.arms[0],
            self.arms[1],
            self.feet[0],
            self.feet[1],
        ]
        .into_iter()
        .fold(1.0, f32::min)
    }

    /// The share of any joint's local rotation: the group that moves it.
    fn of_joint(&self, j: Joint) -> f32 {
        use Joint::*;
        match j {
            Hips => self.base,
            LeftUpLeg | LeftLeg | LeftFoot | LeftToeBase => self.feet[0],
            RightUpLeg | RightLeg | RightFoot | RightToeBase => self.feet[1],
            LeftShoulder | LeftArm | LeftForeArm | LeftHand | LeftHandEnd => self.arms[0],
            RightShoulder | RightArm | RightForeArm | RightHand | RightHandEnd => self.arms[1],
            _ => self.spine,
        }
    }

    /// The share of key joint `j`.
    fn of(&self, j: Joint) -> f32 {
        use Joint::*;
        match j {
            Hips | LeftUpLeg | RightUpLeg => self.base,
            LeftArm | LeftForeArm | LeftHand => self.arms[0],
            RightArm | RightForeArm | RightHand => self.arms[1],
            LeftFoot | LeftToeBase => self.feet[0],
            RightFoot | RightToeBase => self.feet[1],
            _ => self.spine,
        }
    }
}

/// (effector, hand joint) for the LM's hand slots: index 0 left, 1 right.
const HANDS: [(Effector, Joint); 2] = [
    (Effector::LeftHand, Joint::LeftHand),
    (Effector::RightHand, Joint::RightHand),
];
/// Key-pose slots of each hand and its forearm, in `HANDS` order.
const HAND_KEY_SLOTS: [(usize, usize); 2] = {
    let mut out = [(0, 0); 2];
    let mut i = 0;
    while i < HANDS.len() {
        let hand = HANDS[i].1;
        let Some(fore) = hand.parent() else {
            panic!("a hand hangs from its forearm")
        };
        out[i] = (key_slot(hand), key_slot(fore));
        i += 1;
    }
    out
};

/// Upper arms in `HANDS` order.
const SHOULDERS: [Joint; 2] = [Joint::LeftArm, Joint::RightArm];
/// The share of the arm's length a reach may use before the trunk leans: a fully straight arm
/// is a locked elbow, which no performer holds while writing or pointing.
pub const REACH_SHARE: f32 = 0.9;

fn untargeted(t: Option<Vec3>) -> f32 {
    if t.is_some() { 0.0 } else { 1.0 }
}

/// Hip-to-ankle distance, as shares of the thigh plus the shin, between which a faithful foot
/// hands over to the generated leg once a seat has moved the pelvis: a leg straighter than the
/// first share (a knee near locking, a stool too high for the floor) starts to let go and is
/// generated by the second; a source seated on an ordinary chair uses about 0.7. A knee folded
/// tighter than the first of `LEG_FOLD` (about 60°, a seat far lower) lets go likewise by the
/// second. Both bounds widen to what the source leg itself does. Between them the performer's
/// own feet stay where they were: the knee bends or straightens, as a sitter's does on a lower
/// or higher seat.
pub const LEG_STRETCH: (f32, f32) = (0.95, 0.99);
/// See [`LEG_STRETCH`].
pub const LEG_FOLD: (f32, f32) = (0.5, 0.4);

fn smoothstep(a: f32, b: f32, x: f32) -> f32 {
    let t = ((x - a) / (b - a)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Length of a bone chain of `s` (each joint's offset from its parent, summed).
fn chain_length(s: &Skeleton, joints: &[Joint]) -> f32 {
    joints.iter().map(|j| s.offsets[j.index()].length()).sum()
}

impl Session {
    pub fn new(cfg: SessionConfig, info: &ModelInfo) -> Result<Session, RetargetError> {
        check_height(cfg.height)?;
        check_fps(cfg.fps)?;
        cfg.tuning.validate()?;
        let condition = Condition {
            ray_pos: vec![0.0; RAY_COUNT * 3],
            ray_label_onehot: vec![0.0; RAY_COUNT * LABEL_COUNT],
            ..Condition::default()
        };
        let row = Box::new(Row {
            condition,
            generated: Generated::default(),
        });
        let skeleton = Skeleton::new(cfg.height);
        let arm = chain_length(&skeleton, &[Joint::LeftForeArm, Joint::LeftHand]);
        let leg = chain_length(&skeleton, &[Joint::LeftLeg, Joint::LeftFoot]);
        Ok(Session {
            rest: skeleton.forward(&skeleton.rest_pose()),
            skeleton,
            needs_rays: info.needs_rays,
            needs_voxel: info.needs_voxel,
            needs_cylinder: info.needs_cylinder,
            iiw_latent: info.iiw_latent,
            key_latent: info.key_latent,
            rng: cfg.seed.map(ChaCha8Rng::seed_from_u64),
            source_global: GlobalPose::default(),
            source_rays: Box::default(),
            target_rays: Box::default(),
            voxel: Box::default(),
            cylinder: Box::default(),
            row: Some(row),
            generated: Vec::with_capacity(1),
            scratch: Vec::with_capacity(RAY_COUNT),
            solver: Solver::default(),
            pending: None,
            frames: 0,
            history: History::default(),
            prev_pose: None,
            hand_frames: [0; 2],
            base_shift: Vec3::ZERO,
            hand_shift: [Vec3::ZERO; 2],
            reach_shift: Vec3::ZERO,
            arm_length: arm,
            leg_length: leg,
            feet: FootLock::default(),
            fidelity: None,
            clock: Clock::new(cfg.fps),
            ticks: Vec::with_capacity(8),
            cfg,
        })
    }

    pub fn config(&self) -> &SessionConfig {
        &self.cfg
    }

    pub fn skeleton(&self) -> &Skeleton {
        &self.skeleton
    }

    /// Model ticks run so far.
    pub fn frames_done(&self) -> u64 {
        self.frames
    }

    /// Client frames taken so far ([`Session::push`]): the index of the next one.
    pub fn frames_pushed(&self) -> u64 {
        self.clock.frames()
    }

    /// The row of the prepared frame (after [`Session::prepare`]: its condition), for a batched
    /// generator (`server::engine`) to answer and give back: its buffers are the session's,
    /// reused frame after frame and freed with the session.
    pub fn take_row(&mut self) -> Box<Row> {
        self.row.take().unwrap_or_default()
    }

    /// Give back the row [`Session::take_row`] lent, answered.
    pub fn give_row(&mut self, row: Box<Row>) {
        self.row = Some(row);
    }

    /// The history to resume this session from, between frames.
    pub fn state(&self) -> SessionState {
        SessionState {
            frames: self.frames,
            rng_word_pos: self.rng.as_ref().map(|r| r.get_word_pos()),
            history: self.history,
            prev_pose: self.prev_pose,
            hand_frames: self.hand_frames,
            base_shift: self.base_shift,
            hand_shift: self.hand_shift,
            reach_shift: self.reach_shift,
            feet: self.feet.clone(),
            fidelity: self.fidelity,
            clock: self.clock.clone(),
        }
    }

    /// Continue from `state` (taken from a session of the same configuration).
    pub fn restore(&mut self, state: SessionState) {
        if let (Some(rng), Some(pos)) = (self.rng.as_mut(), state.rng_word_pos) {
            rng.set_word_pos(pos);
        }
        self.frames = state.frames;
        self.history = state.history;
        self.prev_pose = state.prev_pose;
        self.hand_frames = state.hand_frames;
        self.base_shift = state.base_shift;
        self.hand_shift = state.hand_shift;
        self.reach_shift = state.reach_shift;
        self.feet = state.feet;
        self.fidelity = state.fidelity;
        self.clock = state.clock;
        self.pending = None;
    }

    /// Takes the client's next frame (at `cfg.fps`) and returns how many model ticks it calls
    /// for; run each with [`Session::tick`], [`Session::prepare`] and [`Session::finish`],
    /// then read the frame's answer with [`Session::answer`]. At 30 FPS every frame is one
    /// tick.
    pub fn push(&mut self, frame: &Pose) -> Result<usize, RetargetError> {
        // Checked here, normalised once in `prepare` (as a 30 FPS session always was).
        checked(frame, self.clock.frames())?;
        self.clock.push(frame, &mut self.ticks);
        Ok(self.ticks.len())
    }

    /// The source pose of tick `i` of the last pushed frame.
    pub fn tick(&self, i: usize) -> Option<Pose> {
        self.ticks.get(i).copied()
    }

    /// What the network saw and said on the last model tick, for display (paper Fig. 5): the
    /// target scene's InterFaceRays (in that tick's [`StepOutput::root`] frame) and the IIW
    /// generator's Ê^IIW for them (540 × 6, ray-major, columns in `Effector` order; empty for
    /// a variant without an IIW generator, and while the row is lent, [`Session::take_row`]).
    pub fn target_iiw(&self) -> (&InterFaceRays, &[f32]) {
        let iiw = self
            .row
            .as_ref()
            .map_or(&[][..], |r| r.generated.iiw.as_slice());
        (&self.target_rays, iiw)
    }

    /// The answer to the last pushed frame, once its ticks are finished.
    pub fn answer(&self) -> Result<StepOutput, RetargetError> {
        self.clock
            .answer(&self.skeleton)
            .ok_or(RetargetError::Order)
    }

    /// Stage 1 of a model tick: sense the source frame (canonical pose, world space, metres, Y up) and fill the
    /// network condition. Calling it twice without `finish` replaces the pending frame.
    pub fn prepare(&mut self, frame: &Pose) -> Result<&Condition, RetargetError> {
        let t0 = Instant::now();
        let frame = checked(frame, self.frames)?;
        self.skeleton.forward_into(&frame, &mut self.source_global);
        let g = &self.source_global;
        let root = Root::from_pose(g);
        let (src, tar) = (&*self.cfg.source, &*self.cfg.target);
        let source_contacts = ContactLabels::sense(src, g, self.cfg.height);
        let mut remapped = self.cfg.rules.apply(&source_contacts, tar);
        self.source_rays.sense_into(src, &root);
        self.target_rays.sense_into(tar, &root);

        // Eq. 12 targets for the hands, and for the hips on a seat (the pelvis keeps its offset
        // from the surface the same way); across a remapped label, the nearest point of the new
        // surface. Contacts with the floor keep to the key pose.
        let (src_rays, tar_rays, scratch) =
            (&self.source_rays, &self.target_rays, &mut self.scratch);
        let faithful = self.cfg.method == Method::Faithful;
        let tuning = &self.cfg.tuning;
        let radius = tuning.correspondence_radius;
        let mut surface_shift = |at: Vec3, from: Label, to: Label, hand: bool| {
            // Faithful, a hand on a surface of the same kind keeps its place on it where the
            // target's surface is under that place; Eq. 12 would carry it to where the same ray
            // meets the new surface, farther off on a lower desk, and the trunk would lean.
            if faithful
                && hand
                && from == to
                && tuning.same_place_hands
                && let Some(t) = same_place_target(at, src, tar, from, radius)
            {
                return Some(t);
            }
            hand_target(at, src_rays, tar_rays, &root, from, to, radius, scratch).or_else(|| {
                if from == to {
                    // No ray lands near the contact (a narrow armrest between rays): the
                    // faithful method pairs the nearest points of the two surfaces instead, so
                    // the contact is kept exactly where the surface is unchanged.
                    if !faithful {
                        return None;
                    }
                    let a = src.closest_labelled_point(at, from, radius)?;
                    let b = tar.closest_labelled_point(at, to, radius)?;
                    return Some(at + (b.point - a.point));
                }
                // A surface of another kind (desk → board): no ray index pairs the two.
                let gap = src
                    .closest_labelled_point(at, from, radius)
                    .map_or(0.0, |q| q.distance);
                nearest_surface_target(at, tar, to, gap, radius)
            })
        };
        let mut surface_target = |eff: Effector, joint: Joint, remapped: &ContactLabels| {
            let at = g.position(joint);
            let (from, to) = (source_contacts.touches(eff)?, remapped.touches(eff)?);
            if to == Label::Ground {
                return None;
            }
            surface_shift(at, from, to, eff != Effector::Base)
        };
        let mut hand_targets = [None; 2];
        for (slot, &(eff, joint)) in HANDS.iter().enumerate() {
            hand_targets[slot] = surface_target(eff, joint, &remapped);
            // A hand with no matching surface near it in the target is free.
            if hand_targets[slot].is_none()
                && remapped.touches(eff).is_some_and(|to| to != Label::Ground)
            {
                remapped.body[eff.index()] = false;
                remapped.furniture[eff.index()] = Label::Null;
            }
        }
        let base_target = surface_target(Effector::Base, Joint::Hips, &remapped);

        // Condition: geometry of the TARGET scene at the source root, state, history.
        let c = &mut self.row.get_or_insert_with(Box::default).condition;
        if self.needs_rays {
            c.set_rays(&self.target_rays);
        }
        if self.needs_voxel {
            self.voxel.sense_into(tar, &root);
            c.voxel.clear();
            c.voxel.extend_from_slice(&self.voxel.values);
        }
        if self.needs_cylinder {
            self.cylinder.sense_into(tar, &root);
            c.cylinder.clear();
            c.cylinder.extend_from_slice(&self.cylinder.values);
        }
        c.set_contacts(&remapped);
        let prev_key = self.history.enter(&root, &KeyPose::from_global(g, &root));
        c.set_history(&prev_key, &self.history);
        if let Some(rng) = &mut self.rng {
            fill_normal(rng, &mut c.z_iiw, self.iiw_latent);
            fill_normal(rng, &mut c.z_key, self.key_latent);
        }
        self.pending = Some(Pending {
            root,
            source_pose: frame,
            source_contacts,
            remapped,
            hand_targets,
            base_target,
            source_key: g.key_frames(),
            kept: Fidelity::kept(&source_contacts, &remapped),
            sensing: t0.elapsed(),
        });
        Ok(c)
    }

    /// Stage 2: hand weights, whole-body LM, history update.
    pub fn finish(&mut self, out: &Generated) -> Result<StepOutput, RetargetError> {
        let p = self.pending.take().ok_or(RetargetError::Order)?;
        if let Some(i) = out.key_pose.iter().position(|v| !v.is_finite()) {
            return Err(RetargetError::Model(format!(
                "frame {}: the key-pose generator returned a non-finite value at {i}",
                self.frames
            )));
        }
        let t0 = Instant::now();
        let key = KeyPose::from_array(&out.key_pose);
        let mut world: [JointFrame; 15] = key.joints.map(|f| JointFrame {
            position: p.root.to_world(f.position),
            up: p.root.dir_to_world(f.up).normalize_or_zero(),
            forward: p.root.dir_to_world(f.forward).normalize_or_zero(),
        });
        let faithful = self.cfg.method == Method::Faithful;
        if faithful {
            self.follow_source(&mut world, &p);
        }
        // The trunk and arms follow the base target; the legs keep the key pose's feet.
        let desired = p.base_target.map_or(Vec3::ZERO, |t| t - world[0].position);
        let tuning = self.cfg.tuning;
        self.base_shift = self.base_shift.lerp(desired, tuning.base_follow);
        for (f, j) in world.iter_mut().zip(KEY_JOINTS) {
            if !matches!(
                j,
                Joint::LeftFoot | Joint::LeftToeBase | Joint::RightFoot | Joint::RightToeBase
            ) {
                f.position += self.base_shift;
            }
        }
        // A targeted hand's key joints follow its target likewise (the forearm half as far): the
        // key pose answers the surface label, not the spot Eq. 12 picks, and left alone its hand
        // joint holds the hand back from C_h (a desk → board reach stopped halfway).
        for (slot, &(h, f)) in HAND_KEY_SLOTS.iter().enumerate() {
            let desired = p.hand_targets[slot].map_or(Vec3::ZERO, |t| t - world[h].position);
            self.hand_shift[slot] = self.hand_shift[slot].lerp(desired, tuning.hand_follow);
            world[h].position += self.hand_shift[slot];
            world[f].position += 0.5 * self.hand_shift[slot];
        }
        if let (true, Some(share)) = (faithful, self.fidelity) {
            self.lean_to_reach(&mut world, &p, share.spine);
        }
        let mut weights = self.cfg.weights;
        for (slot, (eff, _)) in HANDS.iter().enumerate() {
            let on = p.hand_targets[slot].is_some() && p.remapped.body[eff.index()];
            self.hand_frames[slot] = if on { self.hand_frames[slot] + 1 } else { 0 };
        }
        // One weight for both hands (the LM has one ω_h): engaged when every targeted hand is.
        let mut targeted = (0..2).filter(|&s| p.hand_targets[s].is_some()).peekable();
        let any = targeted.peek().is_some();
        if any && targeted.all(|s| self.hand_frames[s] >= tuning.engage_frames) {
            weights.hands *= tuning.engaged_hand_factor;
        }
        // Faithful: the source pose, carried by the hips' target, is both the start and the
        // prior; on its own scene every target is the source's, so the solve starts at its
        // minimum and returns the input.
        let mut prior = None;
        if faithful {
            let mut q = p.source_pose;
            q.hips += world[0].position - p.source_key[0].position;
            prior = Some(q);
        }
        if let (true, Some(share)) = (faithful, self.fidelity) {
            weights.prior = tuning.prior_weight;
            // C_r smooths the generated key pose's jitter; where the source is kept its own
            // motion is smooth already, and C_r would only make the body lag it.
            weights.regularizer *= 1.0 - share.min();
        }
        let shares = self
            .fidelity
            .map_or([1.0; JOINT_COUNT], |f| Joint::ALL.map(|j| f.of_joint(j)));
        let targets = Targets {
            key: &world,
            hands: p.hand_targets,
            previous: self.prev_pose.as_ref(),
            prior: prior.as_ref().map(|q| (q, &shares)),
        };
        // Start from whichever of the prior and the previous answer fits better: the prior
        // where the source is kept, the previous pose where a generated one leads (standing up
        // from a chair the target lacks is too far from the source for 15 iterations).
        let mut pose = match (prior, self.prev_pose) {
            (Some(a), Some(b)) => {
                let ca = self.solver.cost_of(&self.skeleton, &a, &targets, &weights);
                let cb = self.solver.cost_of(&self.skeleton, &b, &targets, &weights);
                if ca <= cb { a } else { b }
            }
            (a, b) => a.or(b).unwrap_or(p.source_pose),
        };
        let report = self
            .solver
            .solve(&self.skeleton, &mut pose, &targets, &weights, &self.cfg.lm);
        let mut global = self.skeleton.forward(&pose);
        // Faithful, the base kept: the pelvis ends exactly at its Eq. 12 target height, the
        // source's own offset over the seat (the solve trades a few centimetres of it against
        // the kept feet and rotations).
        if let (true, Some(_), Some(share)) = (faithful, p.base_target, self.fidelity) {
            let dy = world[0].position.y - global.position(Joint::Hips).y;
            if share.base > 1.0 - 1e-3 && dy.abs() > 1e-4 {
                raise_trunk(&self.skeleton, &mut pose, &mut global, dy);
            }
        }
        // The faithful method keeps the source's own seat offset (the Eq. 12 base target) and
        // its own feet; settling and planting answer the generated key pose's errors.
        let seat_fix = !faithful || self.fidelity.is_some_and(|f| f.min() < 1.0 - 1e-3);
        if let Some(seat) = p.remapped.touches(Effector::Base)
            && !matches!(seat, Label::Ground | Label::Null)
            && seat_fix
        {
            settle_on_seat(
                &self.cfg.target,
                &self.skeleton,
                seat,
                &mut pose,
                &mut global,
                &self.cfg.tuning,
            );
            plant_seated_feet(
                &self.skeleton,
                &self.rest,
                &p.remapped,
                &mut pose,
                &mut global,
                &self.cfg.tuning,
            );
        }
        // Faithful: a foot that follows the source keeps the source's own steps exactly (the
        // solve leaves it a fraction of a millimetre off, which already reads as sliding).
        let keep = match (faithful, self.fidelity) {
            (true, Some(f)) => f.feet.map(|a| a > 1.0 - 1e-3),
            _ => [false; 2],
        };
        for (leg, kept) in Leg::BOTH.into_iter().zip(keep) {
            let want = p.source_key[key_slot(leg.toe())].position;
            let shift = want - global.position(leg.toe());
            if kept && shift.length_squared() > 1e-12 {
                shift_foot(&self.skeleton, &mut pose, &mut global, leg, shift);
            }
        }
        if faithful {
            ground_generated_feet(&self.skeleton, &p, keep, &mut pose, &mut global);
        }
        if self.cfg.foot_lock {
            self.feet.apply(
                &self.skeleton,
                &mut pose,
                &mut global,
                MODEL_FPS,
                keep,
                &self.cfg.tuning,
            );
        }
        let index = self.frames;
        self.frames += 1;
        self.history.leave(p.root, key);
        self.prev_pose = Some(pose);
        let out = StepOutput {
            index,
            pose,
            global,
            key_pose: key,
            root: p.root,
            source_contacts: p.source_contacts,
            remapped: p.remapped,
            hand_targets: p.hand_targets,
            solve: report,
            timings: StageTimings {
                sensing: p.sensing,
                inference: Duration::ZERO,
                solve: t0.elapsed(),
            },
        };
        self.clock.ticked(p.source_pose, out.clone());
        Ok(out)
    }

    /// Faithful: the key-joint targets move from the generated key pose to the source's own,
    /// group by group, as far as each group keeps its interaction ([`Fidelity`]).
    fn follow_source(&mut self, world: &mut [JointFrame; 15], p: &Pending) {
        // A seat that moves the pelvis keeps the performer's feet as long as the leg still
        // reaches them comfortably from the moved hip; beyond that the generated legs take over.
        let mut kept = p.kept;
        if let Some(t) = p.base_target {
            let moved = t - p.source_key[0].position;
            for (leg, s) in Leg::BOTH.into_iter().zip(0..) {
                let [hip, _, ankle, _] = leg.chain();
                let at = |j: Joint| p.source_key[key_slot(j)].position;
                let r = (at(hip) + moved).distance(at(ankle)) / self.leg_length;
                // Only beyond what the source itself did: a leg the performer stretched out
                // (or folded) stays as it was.
                let r0 = at(hip).distance(at(ankle)) / self.leg_length;
                let ([s0, s1], [f0, f1]) = (self.cfg.tuning.leg_stretch, self.cfg.tuning.leg_fold);
                let (a, b) = (s0.max(r0), f0.min(r0));
                let reach =
                    (1.0 - smoothstep(a, a + s1 - s0, r)) * (1.0 - smoothstep(b, b + f1 - f0, r));
                kept.feet[s] *= reach;
            }
        }
        let share = self.fidelity.get_or_insert(kept);
        share.follow(&kept, self.cfg.tuning.fidelity_follow);
        for ((f, src), j) in world.iter_mut().zip(&p.source_key).zip(KEY_JOINTS) {
            let a = share.of(j);
            f.position = f.position.lerp(src.position, a);
            f.up = f.up.lerp(src.up, a).normalize_or(src.up);
            f.forward = f.forward.lerp(src.forward, a).normalize_or(src.forward);
        }
    }

    /// How far the arm of hand `slot` may reach before the trunk must lean: the source's own
    /// shoulder-to-hand distance, or [`REACH_SHARE`] of the arm, whichever is longer.
    fn reach_of(&self, p: &Pending, slot: usize) -> f32 {
        let (hand, arm) = (HAND_KEY_SLOTS[slot].0, key_slot(SHOULDERS[slot]));
        let used = p.source_key[hand]
            .position
            .distance(p.source_key[arm].position);
        used.max(self.cfg.tuning.reach_share * self.arm_length)
    }

    /// Faithful: a hand target farther from the (kept) shoulder than the arm reaches leans the
    /// upper trunk toward it (Spine2, head and the arms move; the hips and legs stay), as a
    /// performer reaching for a desk or board set farther away would.
    /// Only while the trunk is the source's (`kept`, its share), and only beyond the reach the
    /// source itself used, so an arm the performer stretched stays as it was.
    fn lean_to_reach(&mut self, world: &mut [JointFrame; 15], p: &Pending, kept: f32) {
        let targets = &p.hand_targets;
        let mut want = Vec3::ZERO;
        let mut n = 0.0;
        for (slot, t) in targets.iter().enumerate() {
            let Some(t) = t else { continue };
            let shoulder = world[key_slot(SHOULDERS[slot])].position;
            let gap = t.distance(shoulder) - self.reach_of(p, slot);
            want += (*t - shoulder).normalize_or_zero() * gap.max(0.0);
            n += 1.0;
        }
        if n > 0.0 {
            want *= kept / n;
        }
        self.reach_shift = self.reach_shift.lerp(want, self.cfg.tuning.hand_follow);
        for (i, j) in KEY_JOINTS.iter().enumerate() {
            let carried = match j {
                Joint::Spine2 | Joint::Head | Joint::LeftArm | Joint::RightArm => 1.0,
                Joint::LeftForeArm | Joint::LeftHand => untargeted(targets[0]),
                Joint::RightForeArm | Joint::RightHand => untargeted(targets[1]),
                _ => 0.0,
            };
            world[i].position += carried * self.reach_shift;
        }
    }

    /// One client frame (at `cfg.fps`): its model ticks, each with inference as a batch of
    /// one, then its answer.
    pub fn step(&mut self, frame: &Pose, g: &dyn Generator) -> Result<StepOutput, RetargetError> {
        let mut inference = Duration::ZERO;
        for i in 0..self.push(frame)? {
            let tick = self.ticks[i];
            inference += self.step_tick(&tick, g)?.timings.inference;
        }
        let mut out = self.answer()?;
        out.timings.inference = inference;
        Ok(out)
    }

    /// One model tick, inference as a batch of one.
    fn step_tick(&mut self, frame: &Pose, g: &dyn Generator) -> Result<StepOutput, RetargetError> {
        self.prepare(frame)?;
        let t = Instant::now();
        // The row and the output buffer are reused frame to frame (taken out so `finish` can
        // borrow self); the answer goes into the row, as a batched generator's does.
        let mut row = self.take_row();
        let mut out = std::mem::take(&mut self.generated);
        let run = g.generate(&[&row.condition], &mut out);
        let inference = t.elapsed();
        let res = run
            .map_err(RetargetError::from)
            .and_then(|()| match out.first_mut() {
                Some(first) => {
                    std::mem::swap(&mut row.generated, first);
                    self.finish(&row.generated)
                }
                None => Err(RetargetError::Model(
                    "the generator returned no row for the frame".into(),
                )),
            });
        self.give_row(row);
        self.generated = out;
        let mut res = res?;
        res.timings.inference = inference;
        Ok(res)
    }
}

/// Faithful: a generated foot (not `kept`) whose source foot stands on the ground stands at the
/// source toe's height. The generator's feet hover or sink a few centimetres, which loses the
/// ground contact the target keeps (the floor is in every scene); where it steps stays its own.
fn ground_generated_feet(
    skeleton: &Skeleton,
    p: &Pending,
    kept: [bool; 2],
    pose: &mut Pose,
    global: &mut GlobalPose,
) {
    for (leg, kept) in Leg::BOTH.into_iter().zip(kept) {
        let foot = match leg {
            Leg::Left => Effector::LeftFoot,
            Leg::Right => Effector::RightFoot,
        };
        let grounded = |c: &ContactLabels| c.touches(foot) == Some(Label::Ground);
        if kept || !grounded(&p.source_contacts) || !grounded(&p.remapped) {
            continue;
        }
        let want = p.source_key[key_slot(leg.toe())].position.y;
        let dy = want - global.position(leg.toe()).y;
        if dy.abs() > 1e-6 {
            shift_foot(skeleton, pose, global, leg, Vec3::new(0.0, dy, 0.0));
        }
    }
}

/// |q| within this of 1 counts as unit: a few f32 ulps, far below any rotation error that shows.
const UNIT_TOLERANCE: f32 = 1e-6;

/// The frame with unit rotations, or an error naming the joint that is not finite.
pub(super) fn checked(frame: &Pose, index: u64) -> Result<Pose, RetargetError> {
    if !frame.hips.is_finite() {
        return Err(RetargetError::Frame {
            index,
            msg: format!("hips position {} is not finite", frame.hips),
        });
    }
    let mut out = *frame;
    for j in 0..JOINT_COUNT {
        let q = frame.rotations[j];
        let n = q.length();
        if !q.is_finite() || n < 1e-6 {
            let name = Joint::ALL[j].name();
            return Err(RetargetError::Frame {
                index,
                msg: format!("joint {name} rotation {q} is not a finite non-zero quaternion"),
            });
        }
        // Only off-unit quaternions are rescaled: q / |q| is not idempotent in f32, and a unit
        // input passing through unchanged keeps the session's forward pass bit for bit the
        // dataset's (`the_dataset_and_the_session_build_the_same_condition`).
        if (n - 1.0).abs() > UNIT_TOLERANCE {
            out.rotations[j] = q / n;
        }
    }
    Ok(out)
}

fn fill_normal(rng: &mut ChaCha8Rng, z: &mut Vec<f32>, n: usize) {
    z.clear();
    while z.len() < n {
        // Box–Muller: two normals per pair of uniforms.
        let u1: f32 = rng.random::<f32>().max(1e-7);
        let u2: f32 = rng.random();
        let r = (-2.0 * u1.ln()).sqrt();
        let a = std::f32::consts::TAU * u2;
        z.push(r * a.cos());
        if z.len() < n {
            z.push(r * a.sin());
        }
    }
}

const _: () = assert!(KEY_POSE_LEN == 135);
