//! Run a plan: sample the root, step the feet, place the hands, solve the body — frame by frame.

use super::body::{self, BodyTargets, HandTarget};
use super::gait::Gait;
use super::plan::Plan;
use crate::scene::Label;
use crate::skeleton::{EFFECTOR_COUNT, Effector, GlobalPose, Pose, Skeleton};

/// A synthesized clip on the canonical skeleton.
#[derive(Clone, Debug)]
pub struct Clip {
    pub fps: f32,
    pub skeleton: Skeleton,
    pub poses: Vec<Pose>,
    /// What the script means each effector to touch in each frame (`None`: no contact).
    pub intended: Vec<[Option<Label>; EFFECTOR_COUNT]>,
    /// Root segment name per frame ("walk", "sit", …).
    pub segments: Vec<&'static str>,
}

impl Clip {
    pub fn len(&self) -> usize {
        self.poses.len()
    }

    pub fn is_empty(&self) -> bool {
        self.poses.is_empty()
    }

    pub fn global(&self, frame: usize) -> GlobalPose {
        self.skeleton.forward(&self.poses[frame])
    }
}

/// Perform a plan on a skeleton of the plan's height.
pub fn perform(plan: &Plan) -> Clip {
    let skeleton = Skeleton::new(plan.height);
    let n = plan.frame_count();
    let dt = 1.0 / plan.fps;
    let mut gait = Gait::new(plan.height, &plan.root_at(0.0), plan.gait);
    let mut scratch = GlobalPose::default();
    let mut clip = Clip {
        fps: plan.fps,
        skeleton: skeleton.clone(),
        poses: Vec::with_capacity(n),
        intended: Vec::with_capacity(n),
        segments: Vec::with_capacity(n),
    };
    for i in 0..n {
        let t = i as f32 * dt;
        let root = plan.root_at(t);
        let g = gait.update(t, dt, plan, &root);
        let extra = plan.lean_at(t);
        let mut hands = [HandTarget::NONE; 2];
        let mut intended = [None; EFFECTOR_COUNT];
        for (side, effector) in [(0, Effector::LeftHand), (1, Effector::RightHand)] {
            let (p, w, touches) = plan.hand_at(side, t);
            hands[side] = HandTarget {
                position: p,
                weight: w,
            };
            if w > 0.9 {
                intended[effector.index()] = touches;
            }
        }
        // Seated foot goals (floor spot, footrest, dangling) layer over the planted feet.
        let mut feet = g.feet;
        for (side, foot) in feet.iter_mut().enumerate() {
            let (p, w, _) = plan.foot_at(side, t);
            if w > 0.0 {
                foot.ankle = super::curve::step(foot.ankle, p, w, 0.07 * plan.height / 1.8);
            }
        }
        let mut hips = root.hips;
        hips.y += g.bob - extra.hips_drop * (1.0 - root.seated);
        let targets = BodyTargets {
            hips,
            yaw: root.yaw,
            pelvis_pitch: root.pelvis_pitch,
            lean: root.lean + extra.lean,
            twist: extra.twist,
            feet,
            hands,
            arm_swing: g.arm_swing,
            look_at: plan.gaze_at(t),
            elbows_down: extra.elbows_down,
        };
        clip.poses
            .push(body::solve(&skeleton, &targets, &mut scratch));
        if root.seated > 0.5 {
            intended[Effector::Base.index()] = plan.seat_label;
        }
        if let Some((w, label)) = extra.touch
            && w > 0.9
        {
            intended[Effector::Spine.index()] = Some(label);
        }
        for (side, effector) in [(0, Effector::LeftFoot), (1, Effector::RightFoot)] {
            let (_, w, touches) = plan.foot_at(side, t);
            let low = feet[side].ankle.y < 0.1 * plan.height / 1.8;
            intended[effector.index()] = if w > 0.9 {
                touches
            } else if g.planted[side] && w < 0.1 || low {
                Some(Label::Ground)
            } else {
                None
            };
        }
        clip.intended.push(intended);
        clip.segments.push(root.segment);
    }
    clip
}
