//! The style stage of `bind` (docs/DATA.md "Variety"): during a rest step, the script's style
//! layers its trunk lean and turn, hands, feet and gaze over the resting body.

use super::proportions::STYLE_POSES as SP;
use super::{Binder, P, SEATED_LEAN, Spots, StyleKind, side_sign, surface_point, wrist_rest};
use crate::scene::Label;
use crate::synth::motion::plan::{GazeGoal, HandGoal, HandMotion, LeanGoal, Plan};
use glam::{Quat, Vec3};

/// Style goals blend in and out over this long, seconds (slower than a reach: a settling).
const STYLE_BLEND: f32 = 0.8;

impl Binder<'_> {
    /// Layer the style over one rest step spanning `(t0, t1)`.
    pub(super) fn style_goals(&self, plan: &mut Plan, at: &Spots, span: (f32, f32)) {
        let style = self.script.style;
        let elbows_down = f32::from(u8::from(style.kind == StyleKind::ElbowsOnKnees));
        let hips = at.reach.hips;
        let mut hands = self.style_hands(hips, at);
        let lean = self.style_lean(at) + self.lean_to_touch(&mut hands, at);
        if lean != 0.0 || style.turn != 0.0 {
            plan.lean.push(LeanGoal {
                t0: span.0,
                t1: span.1,
                blend: STYLE_BLEND,
                lean,
                twist: style.turn,
                elbows_down,
                hips_drop: 0.0,
                touches: None,
            });
        }
        for (side, h) in hands.into_iter().enumerate() {
            if let Some((p, touches)) = h {
                plan.hands[side].push(goal(span, p, touches));
            }
        }
        if let Some(hips) = at.seated_hips {
            for (side, p) in self.style_feet(hips).into_iter().enumerate() {
                if let Some((p, touches)) = p {
                    plan.feet[side].push(goal(span, p, touches));
                }
            }
        }
        if let Some(look) = self.style_gaze(hips, &hands) {
            plan.gaze.push(GazeGoal {
                t0: span.0,
                t1: span.1,
                at: look,
            });
        }
    }

    /// The lean a hand that touches furniture (on the seat beside the hip) needs to reach it;
    /// a hand out of reach even leaning is dropped (it stays on the thigh).
    fn lean_to_touch(&self, hands: &mut [Option<(Vec3, Option<Label>)>; 2], at: &Spots) -> f32 {
        let mut lean = 0.0f32;
        for (side, h) in hands.iter_mut().enumerate() {
            let Some((p, Some(_))) = *h else { continue };
            match at.reach.lean_to_reach(&[(side, p)], at.lap) {
                Some((l, _)) => lean = lean.max(l - at.reach.base_lean),
                None => *h = None,
            }
        }
        lean
    }

    /// The style's extra lean; slouching stops where the back meets a backrest.
    fn style_lean(&self, at: &Spots) -> f32 {
        let lean = self.script.style.lean;
        let back = self
            .layout
            .surface(crate::synth::furniture::SurfaceRole::Backrest);
        match (back, at.lap) {
            (Some(back), Some(lap)) if lean < 0.0 => at
                .reach
                .lean_to_touch(self.scene, back.label, lap)
                // Stop 2 cm of lean short of the touch (the Spine2 sphere stays clear).
                .map_or(lean, |touch| lean.max(touch - SEATED_LEAN + 0.02)),
            _ => lean,
        }
    }

    /// Wrist spots of the style, per hand (`None`: the hand keeps its resting goal), with what
    /// the hand touches.
    fn style_hands(&self, hips: Vec3, at: &Spots) -> [Option<(Vec3, Option<Label>)>; 2] {
        let style = self.script.style;
        let s = self.s;
        let mirrored =
            |v: Vec3, side: usize| hips + Vec3::new(side_sign(side) * v.x * s, v.y * s, v.z * s);
        let both = |v: Vec3| [0, 1].map(|side| Some((mirrored(v, side), None)));
        let mut one = [None, None];
        match style.kind {
            StyleKind::Clasped | StyleKind::Slouched if at.seated_hips.is_some() => {
                both(SP.clasped)
            }
            StyleKind::Forward => both(SP.forward),
            StyleKind::ElbowsOnKnees => both(SP.elbows_on_knees),
            StyleKind::Holding => {
                one[style.side] = Some((mirrored(SP.holding, style.side), None));
                one
            }
            StyleKind::Asymmetric => {
                one[style.side] = self.seat_hand(hips, style.side);
                one
            }
            _ => one,
        }
    }

    /// A wrist resting on the seat (or an armrest) beside the hip: the outermost spot from
    /// `seat_hand` inward where a ray finds the seat near the hips' height.
    fn seat_hand(&self, hips: Vec3, side: usize) -> Option<(Vec3, Option<Label>)> {
        let (s, label) = (self.s, self.seat?.label);
        (0..5).find_map(|k| {
            let x = hips.x + side_sign(side) * (SP.seat_hand.x - 0.015 * k as f32) * s;
            surface_point(self.scene, x, hips.z + SP.seat_hand.y * s, label)
                .filter(|q| (q.y - hips.y).abs() < 0.2 * s)
                .map(|q| (q + Vec3::Y * wrist_rest(self.h), Some(label)))
        })
    }

    /// Ankle spots of the style while seated, per foot, with what the foot touches.
    fn style_feet(&self, hips: Vec3) -> [Option<(Vec3, Option<Label>)>; 2] {
        let style = self.script.style;
        let s = self.s;
        let hip = |side: usize| {
            hips + Vec3::new(side_sign(side) * P.hip_joint.x * s, -P.hip_joint.y * s, 0.0)
        };
        match style.kind {
            StyleKind::CrossedLegs => {
                let (c, o) = (style.side, 1 - style.side);
                let other = self.floor_spot(hips, hip(o), side_sign(o));
                let a = SP.crossed_ankle;
                // Across the middle toward the other leg (the other side's sign), lifted.
                let ankle = Vec3::new(hips.x + side_sign(o) * a.x * s, a.y * s, other.z + a.z * s);
                let mut out = [None, None];
                out[c] = Some((ankle, None));
                out
            }
            StyleKind::TuckedFeet => [0, 1].map(|side| {
                let floor = self.floor_spot(hips, hip(side), side_sign(side));
                self.tucked_spot(hips, hip(side), floor)
                    .map(|p| (p, Some(Label::Ground)))
            }),
            _ => [None, None],
        }
    }

    /// The first floor spot from `tuck_start` forward of the hips where the foot and toe
    /// spheres are clear of the furniture, if it is at least `tuck_min` behind `floor`.
    fn tucked_spot(&self, hips: Vec3, hip: Vec3, floor: Vec3) -> Option<Vec3> {
        let (s, h, scene) = (self.s, self.h, self.scene);
        let foot_r = super::sensor_radius(crate::skeleton::Joint::LeftFoot, h) - 0.008;
        let toe_r = super::sensor_radius(crate::skeleton::Joint::LeftToeBase, h) - 0.008;
        let toe = P.toe * s;
        (0..12)
            .map(|k| {
                Vec3::new(
                    hip.x,
                    SP.tuck_ankle * s,
                    hips.z + (SP.tuck_start + P.floor_foot_step * k as f32) * s,
                )
            })
            .take_while(|a| a.z <= floor.z - SP.tuck_min * s)
            .find(|&a| {
                scene.closest_furniture_point(a, foot_r).is_none()
                    && scene.closest_furniture_point(a + toe, toe_r).is_none()
            })
    }

    /// Where the eyes go: the held thing, or off to the turned side.
    fn style_gaze(&self, hips: Vec3, hands: &[Option<(Vec3, Option<Label>)>; 2]) -> Option<Vec3> {
        let style = self.script.style;
        match style.kind {
            StyleKind::Holding => hands[style.side].map(|(p, _)| p),
            StyleKind::Turned => {
                let yaw = SP.turned_gaze_gain * style.turn;
                let d = Quat::from_rotation_y(yaw) * Vec3::Z * SP.turned_gaze.x;
                Some(hips + d + Vec3::Y * SP.turned_gaze.y * self.s)
            }
            _ => None,
        }
    }
}

fn goal((t0, t1): (f32, f32), p: Vec3, touches: Option<Label>) -> HandGoal {
    HandGoal {
        t0,
        t1,
        blend: STYLE_BLEND,
        motion: HandMotion::Fixed(p),
        touches,
    }
}
