//! A concrete plan in one scene: where the pelvis goes when (root segments), and what the hands,
//! trunk and gaze do on top (goals). `perform` turns a plan into frames.

use super::curve::{GroundPath, angle_delta, progress, smoothstep, window};
use crate::scene::Label;
use crate::synth::style::GaitStyle;
use glam::{Vec2, Vec3};

/// What the pelvis does over one time span. Segments are contiguous and in order.
#[derive(Clone, Debug)]
pub enum RootSegment {
    /// Walk along a ground path, speeding up and slowing down over `ramp` seconds; the heading
    /// follows the path.
    Walk {
        t0: f32,
        t1: f32,
        path: GroundPath,
        ramp: f32,
    },
    /// Turn in place.
    Turn {
        t0: f32,
        t1: f32,
        at: Vec2,
        from: f32,
        to: f32,
    },
    /// Stand still.
    Stand {
        t0: f32,
        t1: f32,
        at: Vec2,
        yaw: f32,
    },
    /// Lower the pelvis from standing at `from` onto the seat point `seat` (hips position).
    SitDown {
        t0: f32,
        t1: f32,
        from: Vec2,
        seat: Vec3,
        yaw: f32,
    },
    /// Stay seated.
    Sit {
        t0: f32,
        t1: f32,
        seat: Vec3,
        yaw: f32,
    },
    /// Rise from the seat to standing at `to`.
    StandUp {
        t0: f32,
        t1: f32,
        seat: Vec3,
        to: Vec2,
        yaw: f32,
    },
}

impl RootSegment {
    pub fn span(&self) -> (f32, f32) {
        match *self {
            RootSegment::Walk { t0, t1, .. }
            | RootSegment::Turn { t0, t1, .. }
            | RootSegment::Stand { t0, t1, .. }
            | RootSegment::SitDown { t0, t1, .. }
            | RootSegment::Sit { t0, t1, .. }
            | RootSegment::StandUp { t0, t1, .. } => (t0, t1),
        }
    }

    pub fn name(&self) -> &'static str {
        match self {
            RootSegment::Walk { .. } => "walk",
            RootSegment::Turn { .. } => "turn",
            RootSegment::Stand { .. } => "stand",
            RootSegment::SitDown { .. } => "sit_down",
            RootSegment::Sit { .. } => "sit",
            RootSegment::StandUp { .. } => "stand_up",
        }
    }
}

/// How a hand goal moves while held.
#[derive(Clone, Debug, PartialEq)]
pub enum HandMotion {
    /// Rest on a point.
    Fixed(Vec3),
    /// Small strokes on a surface (writing): centre plus a Lissajous figure in the (u, v) plane.
    Strokes {
        center: Vec3,
        u: Vec3,
        v: Vec3,
        freq: f32,
    },
    /// Move between points, dwelling at each (pointing, tapping).
    Points { points: Vec<Vec3>, dwell: f32 },
}

/// A wrist goal over [t0, t1], blended in and out over `blend` seconds.
#[derive(Clone, Debug, PartialEq)]
pub struct HandGoal {
    pub t0: f32,
    pub t1: f32,
    pub blend: f32,
    pub motion: HandMotion,
    /// What the hand touches while held (`None`: no furniture contact, e.g. the lap).
    pub touches: Option<Label>,
}

/// An extra trunk lean (radians, positive forward), trunk twist (radians, positive toward the
/// body's left) and knee bend (hips lowered, metres; on foot only) over [t0, t1].
#[derive(Clone, Debug, PartialEq)]
pub struct LeanGoal {
    pub t0: f32,
    pub t1: f32,
    pub blend: f32,
    pub lean: f32,
    pub twist: f32,
    /// Elbows dropped onto the knees (`BodyTargets::elbows_down`).
    pub elbows_down: f32,
    pub hips_drop: f32,
    /// What the back touches while held (`Some(Chair)` for leaning on a backrest).
    pub touches: Option<Label>,
}

/// Where the eyes go over [t0, t1].
#[derive(Clone, Debug, PartialEq)]
pub struct GazeGoal {
    pub t0: f32,
    pub t1: f32,
    pub at: Vec3,
}

/// A whole plan in one scene.
#[derive(Clone, Debug)]
pub struct Plan {
    pub height: f32,
    pub fps: f32,
    pub root: Vec<RootSegment>,
    /// `[left, right]` hand goals, each list non-overlapping.
    pub hands: [Vec<HandGoal>; 2],
    /// `[left, right]` ankle goals while seated (floor spot, footrest, or dangling), layered
    /// over the gait's planted feet like hand goals.
    pub feet: [Vec<HandGoal>; 2],
    pub lean: Vec<LeanGoal>,
    pub gaze: Vec<GazeGoal>,
    /// Label of the seat used by Sit segments (chair, bed).
    pub seat_label: Option<Label>,
    /// How the walk differs from the average.
    pub gait: GaitStyle,
}

/// Lean goals summed at one instant (`Plan::lean_at`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LeanState {
    pub lean: f32,
    pub twist: f32,
    pub elbows_down: f32,
    pub hips_drop: f32,
    /// The label the back touches and the weight of that goal, if one is held.
    pub touch: Option<(f32, Label)>,
}

/// The pelvis state at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RootState {
    /// Hips position; y is the standing height while on foot (the gait adds the bob).
    pub hips: Vec3,
    pub yaw: f32,
    /// Base trunk lean from the segment (sitting down leans forward).
    pub lean: f32,
    pub pelvis_pitch: f32,
    /// Ground speed of the pelvis, m/s.
    pub speed: f32,
    /// Whether the feet should step (walking or turning).
    pub locomotion: bool,
    /// 1 when resting on the seat, 0 when on foot.
    pub seated: f32,
    pub segment: &'static str,
}

impl Plan {
    pub fn duration(&self) -> f32 {
        self.root.last().map_or(0.0, |s| s.span().1)
    }

    pub fn frame_count(&self) -> usize {
        (self.duration() * self.fps).floor() as usize + 1
    }

    fn standing_hips(&self) -> f32 {
        // Slightly below the rest-pose hips so the knees keep a little bend.
        0.93 * self.height / 1.8
    }

    /// The pelvis at time t.
    pub fn root_at(&self, t: f32) -> RootState {
        let seg = self
            .root
            .iter()
            .find(|s| t <= s.span().1)
            .or(self.root.last())
            .expect("a plan has at least one root segment");
        let stand_y = self.standing_hips();
        let on_foot = |at: Vec2, yaw: f32, speed: f32, locomotion: bool, name| RootState {
            hips: Vec3::new(at.x, stand_y, at.y),
            yaw,
            lean: 0.0,
            pelvis_pitch: 0.0,
            speed,
            locomotion,
            seated: 0.0,
            segment: name,
        };
        match seg {
            RootSegment::Walk { t0, t1, path, ramp } => {
                let (s, v) = walk_arc(t - t0, t1 - t0, *ramp, path.length());
                let (p, tan) = path.at(s);
                let mut st = on_foot(p, tan.x.atan2(tan.y), v, true, "walk");
                st.lean = (WALK_LEAN + self.gait.lean) * (v / 1.2).min(1.0);
                st
            }
            RootSegment::Turn {
                t0,
                t1,
                at,
                from,
                to,
            } => {
                let u = smoothstep(progress(t, *t0, *t1));
                on_foot(*at, from + angle_delta(*from, *to) * u, 0.0, true, "turn")
            }
            RootSegment::Stand { at, yaw, .. } => on_foot(*at, *yaw, 0.0, false, "stand"),
            RootSegment::SitDown {
                t0,
                t1,
                from,
                seat,
                yaw,
            } => sit_blend(
                progress(t, *t0, *t1),
                *from,
                *seat,
                stand_y,
                *yaw,
                "sit_down",
            ),
            RootSegment::Sit { seat, yaw, .. } => {
                sit_blend(1.0, Vec2::new(seat.x, seat.z), *seat, stand_y, *yaw, "sit")
            }
            RootSegment::StandUp {
                t0,
                t1,
                seat,
                to,
                yaw,
            } => sit_blend(
                1.0 - progress(t, *t0, *t1),
                *to,
                *seat,
                stand_y,
                *yaw,
                "stand_up",
            ),
        }
    }

    /// Wrist goal of one hand at t: (position, weight, label touched when held). Goals are
    /// layered in list order: a later goal blends over the earlier ones (a background "hands on
    /// the lap" goal under the activities of a seated span).
    pub fn hand_at(&self, side: usize, t: f32) -> (Vec3, f32, Option<Label>) {
        goal_at(&self.hands[side], t)
    }

    /// Ankle goal of one foot at t, layered like `hand_at`.
    pub fn foot_at(&self, side: usize, t: f32) -> (Vec3, f32, Option<Label>) {
        goal_at(&self.feet[side], t)
    }

    /// Extra lean, twist and hips drop at t, and the label the back touches if a lean goal is
    /// held.
    pub fn lean_at(&self, t: f32) -> LeanState {
        let mut s = LeanState::default();
        for g in &self.lean {
            if t >= g.t0 && t <= g.t1 {
                let w = window(t, g.t0, g.t1, g.blend);
                s.lean += w * g.lean;
                s.twist += w * g.twist;
                s.elbows_down += w * g.elbows_down;
                s.hips_drop += w * g.hips_drop;
                if let Some(l) = g.touches {
                    s.touch = Some((w, l));
                }
            }
        }
        s
    }

    /// Gaze target at t with its blend weight: goals fade in and out over 0.5 s, and
    /// overlapping goals blend, so the head never snaps to a new target.
    pub fn gaze_at(&self, t: f32) -> Option<(Vec3, f32)> {
        let mut sum = Vec3::ZERO;
        let mut total = 0.0f32;
        let mut weight = 0.0f32;
        for g in self.gaze.iter().filter(|g| t >= g.t0 && t <= g.t1) {
            let w = window(t, g.t0, g.t1, 0.5);
            sum += g.at * w;
            total += w;
            weight = weight.max(w);
        }
        (total > 1e-6).then(|| (sum / total, weight))
    }
}

/// Forward trunk lean at full walking speed, radians.
const WALK_LEAN: f32 = 0.05;

/// Layered goals at t: a later goal blends over the earlier ones.
fn goal_at(goals: &[HandGoal], t: f32) -> (Vec3, f32, Option<Label>) {
    let mut pos = Vec3::ZERO;
    let mut weight = 0.0f32;
    let mut touches = None;
    for g in goals {
        if t < g.t0 || t > g.t1 {
            continue;
        }
        let w = window(t, g.t0, g.t1, g.blend);
        let local = t - g.t0;
        let p = match &g.motion {
            HandMotion::Fixed(p) => *p,
            HandMotion::Strokes { center, u, v, freq } => {
                let a = std::f32::consts::TAU * freq * local;
                *center + *u * a.sin() + *v * (0.85 * a).sin()
            }
            HandMotion::Points { points, dwell } => points_at(points, *dwell, local),
        };
        pos = if weight > 0.0 {
            super::curve::arc(pos, p, w)
        } else {
            p
        };
        weight = weight + (1.0 - weight) * w;
        if w > 0.9 {
            touches = g.touches;
        } else if w > 0.1 {
            // Mid-blend: neither the old nor the new surface is meant to be touched.
            touches = None;
        }
    }
    (pos, weight, touches)
}

/// Arc length and speed after `tau` seconds of a walk of `len` metres lasting `dur` seconds with
/// smoothstep speed ramps of `ramp` seconds at both ends (trapezoid-like profile).
fn walk_arc(tau: f32, dur: f32, ramp: f32, len: f32) -> (f32, f32) {
    let ramp = ramp.min(dur * 0.5).max(1e-3);
    let vmax = len / (dur - ramp).max(1e-3);
    // ∫ smoothstep = u³ − u⁴/2 over one ramp (in ramp units).
    let s1 = |u: f32| u * u * u - 0.5 * u * u * u * u;
    let tau = tau.clamp(0.0, dur);
    if tau < ramp {
        (vmax * ramp * s1(tau / ramp), vmax * smoothstep(tau / ramp))
    } else if tau > dur - ramp {
        let r = (dur - tau) / ramp;
        (len - vmax * ramp * s1(r), vmax * smoothstep(r))
    } else {
        (vmax * (ramp * 0.5 + tau - ramp), vmax)
    }
}

/// Standing (u = 0) to seated (u = 1): the pelvis moves back first, then down; the trunk leans
/// forward through the middle of the move to keep balance over the feet.
fn sit_blend(
    u: f32,
    stand: Vec2,
    seat: Vec3,
    stand_y: f32,
    yaw: f32,
    name: &'static str,
) -> RootState {
    // Onto a seat at or above standing hip height the pelvis rises first, then moves back;
    // onto a lower seat it moves back first, then drops (so it never cuts the seat's edge).
    let (horiz, down) = if seat.y > stand_y - 0.1 {
        (smoothstep((u - 0.3) / 0.7), smoothstep(u / 0.6))
    } else {
        (smoothstep(u), smoothstep((u - 0.15) / 0.85))
    };
    let xz = stand.lerp(Vec2::new(seat.x, seat.z), horiz);
    let bend = (std::f32::consts::PI * u).sin();
    RootState {
        hips: Vec3::new(xz.x, stand_y + (seat.y - stand_y) * down, xz.y),
        yaw,
        lean: 0.55 * bend * bend + 0.08 * horiz,
        pelvis_pitch: 0.25 * bend * bend - 0.08 * horiz,
        speed: 0.0,
        locomotion: false,
        seated: smoothstep((u - 0.85) / 0.15),
        segment: name,
    }
}

/// Position along a list of points, dwelling `dwell` seconds at each and moving between them.
fn points_at(points: &[Vec3], dwell: f32, t: f32) -> Vec3 {
    let Some(&first) = points.first() else {
        return Vec3::ZERO;
    };
    let move_time = 0.5;
    let period = dwell + move_time;
    let k = (t / period).floor() as usize;
    let f = (t - k as f32 * period - dwell) / move_time;
    let a = points[k % points.len()];
    let b = points[(k + 1) % points.len()];
    if f <= 0.0 {
        if k == 0 { first } else { a }
    } else {
        a.lerp(b, smoothstep(f))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walk_profile_covers_the_length_smoothly() {
        let (s0, v0) = walk_arc(0.0, 4.0, 0.8, 4.0);
        let (s1, v1) = walk_arc(4.0, 4.0, 0.8, 4.0);
        assert_eq!((s0, v0), (0.0, 0.0));
        assert!((s1 - 4.0).abs() < 1e-4 && v1.abs() < 1e-4);
        // Continuous across the ramp boundaries.
        for t in [0.8f32, 3.2] {
            let (a, _) = walk_arc(t - 1e-3, 4.0, 0.8, 4.0);
            let (b, _) = walk_arc(t + 1e-3, 4.0, 0.8, 4.0);
            assert!((a - b).abs() < 5e-3);
        }
    }
}
