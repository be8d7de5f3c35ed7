//! Footsteps: planted feet stay locked in the world; a foot swings when the gait clock says so
//! and its planned landing spot differs from where it stands. Landing spots are predicted from
//! the root plan, so the same rule walks, turns in place and settles the feet when stopping.

use super::body::FootTarget;
use super::curve::{angle_delta, progress, smoothstep};
use super::plan::{Plan, RootState};
use crate::synth::style::GaitStyle;
use glam::{Quat, Vec3};

#[derive(Clone, Copy, Debug)]
enum FootState {
    Planted {
        ankle: Vec3,
        yaw: f32,
    },
    Swing {
        from: Vec3,
        from_yaw: f32,
        /// Toe roll at lift-off, unrolled during the first part of the swing.
        from_pitch: f32,
        to: Vec3,
        to_yaw: f32,
        t0: f32,
        t1: f32,
    },
}

/// What the gait adds to a frame.
#[derive(Clone, Copy, Debug)]
pub struct GaitFrame {
    pub feet: [FootTarget; 2],
    /// Whether each foot is planted (stance).
    pub planted: [bool; 2],
    /// Pelvis bob to add to the hips height.
    pub bob: f32,
    /// Forward swing of the hanging arms.
    pub arm_swing: [f32; 2],
}

/// Stateful foot planner; call `update` once per frame in time order.
#[derive(Clone, Debug)]
pub struct Gait {
    scale: f32,
    style: GaitStyle,
    feet: [FootState; 2],
    /// Gait cycles elapsed (unwrapped); the fraction is the position in the cycle.
    phase: f32,
    /// Time the root last wanted to step; the clock runs one cycle past it to settle the feet.
    last_active: f32,
    /// The root when it last wanted to step: settling steps land relative to it, not to a
    /// pelvis that has meanwhile started sitting down.
    last_root: Option<RootState>,
}

/// Stance width: ankle distance from the pelvis line, metres for a 1.8 m body.
const HALF_WIDTH: f32 = 0.1;
/// Ankle height of a planted foot, metres for a 1.8 m body (the rest pose's).
const ANKLE_HEIGHT: f32 = 0.08;
/// Toe roll at lift-off while walking, radians, and the share of the cycle it builds up over.
const MAX_ROLL: f32 = 0.45;
const ROLL_SHARE: f32 = 0.25;
/// Share of the cycle each foot spends in the air.
const SWING_SHARE: f32 = 0.42;

impl Gait {
    pub fn new(height: f32, root: &RootState, style: GaitStyle) -> Gait {
        let scale = height / 1.8;
        let mut g = Gait {
            scale,
            style,
            feet: [FootState::Planted {
                ankle: Vec3::ZERO,
                yaw: 0.0,
            }; 2],
            // Start just before the right foot's lift so the first step comes at once.
            phase: 0.45,
            last_active: f32::NEG_INFINITY,
            last_root: None,
        };
        for side in 0..2 {
            let (ankle, yaw) = g.neutral(side, root, 0.0);
            g.feet[side] = FootState::Planted { ankle, yaw };
        }
        g
    }

    /// Steps per second at a pelvis speed.
    fn cadence(&self, speed: f32) -> f32 {
        (1.7 + 0.45 * (speed / 1.3).min(1.0)) * self.style.cadence
    }

    /// Where a foot stands relative to the pelvis, `ahead` metres forward.
    fn neutral(&self, side: usize, root: &RootState, ahead: f32) -> (Vec3, f32) {
        let sign = if side == 0 { 1.0 } else { -1.0 };
        let rot = Quat::from_rotation_y(root.yaw);
        let local = Vec3::new(sign * HALF_WIDTH * self.scale, 0.0, ahead);
        let mut ankle = root.hips + rot * local;
        ankle.y = ANKLE_HEIGHT * self.scale;
        // Toes turn out a little.
        (ankle, root.yaw + sign * 0.08)
    }

    pub fn update(&mut self, t: f32, dt: f32, plan: &Plan, root: &RootState) -> GaitFrame {
        if root.locomotion {
            self.last_active = t;
            self.last_root = Some(*root);
        }
        let speed = root.speed;
        let cadence = self.cadence(speed);
        let cycle = 2.0 / cadence;
        let running = t - self.last_active <= cycle;
        if running {
            // Unwrapped clock: the left foot lifts at whole cycles, the right at half cycles.
            let before = self.phase;
            self.phase += dt / cycle;
            for (side, offset) in [(0usize, 0.0f32), (1, 0.5)] {
                if (self.phase - offset).floor() > (before - offset).floor() {
                    self.start_swing(side, t, cycle * SWING_SHARE, plan);
                }
            }
        }
        let mut frame = GaitFrame {
            feet: [FootTarget {
                ankle: Vec3::ZERO,
                yaw: 0.0,
                pitch: 0.0,
            }; 2],
            planted: [true; 2],
            bob: 0.0,
            arm_swing: [0.0; 2],
        };
        for side in 0..2 {
            if let FootState::Swing { to, to_yaw, t1, .. } = self.feet[side]
                && t >= t1
            {
                self.feet[side] = FootState::Planted {
                    ankle: to,
                    yaw: to_yaw,
                };
            }
            frame.feet[side] = match self.feet[side] {
                FootState::Planted { ankle, yaw } => {
                    let pitch = self.roll(side, speed, cycle);
                    FootTarget {
                        ankle: self.rolled(ankle, yaw, pitch),
                        yaw,
                        pitch,
                    }
                }
                FootState::Swing {
                    from,
                    from_yaw,
                    from_pitch,
                    to,
                    to_yaw,
                    t0,
                    t1,
                } => {
                    frame.planted[side] = false;
                    let u = progress(t, t0, t1);
                    // Lift, travel, set down: the foot only moves along the floor once its toe
                    // is clear of it (FS), at a speed profile with soft ends and a low peak.
                    let v = ((u - 0.12) / 0.7).clamp(0.0, 1.0);
                    let travel = 0.5 * v + 0.5 * smoothstep(v);
                    let dist = from.distance(to);
                    let lift = (0.3 * dist).clamp(0.06, 0.1) * self.scale;
                    let mut ankle = from.lerp(to, travel);
                    ankle.y =
                        from.y + (to.y - from.y) * travel + lift * (std::f32::consts::PI * u).sin();
                    FootTarget {
                        ankle,
                        yaw: from_yaw + angle_delta(from_yaw, to_yaw) * travel,
                        pitch: from_pitch * (1.0 - smoothstep(u / 0.35)),
                    }
                }
            };
        }
        let moving = (speed / 1.2).min(1.0);
        frame.bob = -0.012
            * self.scale
            * moving
            * (0.5 + 0.5 * (4.0 * std::f32::consts::PI * self.phase.fract()).cos());
        let left_leg_fwd = (std::f32::consts::TAU * (self.phase.fract() - 0.4)).cos();
        let amp = 0.12 * self.scale * moving * self.style.arm_swing;
        frame.arm_swing = [-left_leg_fwd * amp, left_leg_fwd * amp];
        frame
    }

    /// Toe-down roll of a planted foot: it peels off the floor heel first over the last
    /// quarter cycle before lift-off while walking (the toe stays put), so the swing starts
    /// from a rolled foot instead of snapping.
    fn roll(&self, side: usize, speed: f32, cycle: f32) -> f32 {
        let offset = if side == 0 { 0.0 } else { 0.5 };
        let x = self.phase - offset;
        let until_lift = (x.floor() + 1.0 - x) * cycle;
        let window = ROLL_SHARE * cycle;
        let walking = ((speed - 0.2) / 0.3).clamp(0.0, 1.0);
        MAX_ROLL * walking * smoothstep(1.0 - until_lift / window)
    }

    /// Ankle of a flat foot at `ankle` after rolling onto its toe by `pitch`.
    fn rolled(&self, ankle: Vec3, yaw: f32, pitch: f32) -> Vec3 {
        if pitch == 0.0 {
            return ankle;
        }
        let toe = Vec3::new(0.0, -0.06, 0.13) * self.scale;
        let flat = Quat::from_rotation_y(yaw);
        let rolled = flat * Quat::from_rotation_x(pitch);
        ankle + flat * toe - rolled * toe
    }

    fn start_swing(&mut self, side: usize, t: f32, duration: f32, plan: &Plan) {
        let FootState::Planted { ankle: flat, yaw } = self.feet[side] else {
            return;
        };
        let speed = plan.root_at(t).speed;
        let pitch = self
            .roll(side, speed, 2.0 / self.cadence(speed))
            .max(MAX_ROLL * ((speed - 0.2) / 0.3).clamp(0.0, 1.0));
        let ankle = self.rolled(flat, yaw, pitch);
        let land = match plan.root_at(t + duration) {
            r if r.locomotion => r,
            r => self.last_root.unwrap_or(r),
        };
        // Land half a step ahead of the pelvis (a step is speed / cadence long).
        let ahead = 0.5 * land.speed / self.cadence(land.speed);
        let (to, to_yaw) = self.neutral(side, &land, ahead);
        if to.distance(flat) < 0.03 * self.scale && angle_delta(yaw, to_yaw).abs() < 0.1 {
            return;
        }
        self.feet[side] = FootState::Swing {
            from: ankle,
            from_yaw: yaw,
            from_pitch: pitch,
            to,
            to_yaw,
            t0: t,
            t1: t + duration,
        };
    }
}
