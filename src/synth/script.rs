//! Scripts: what a clip shows — approach, posture, a sequence of activities, exit — independent
//! of the exact furniture. `bind` places a script in a concrete layout by querying its surfaces
//! and its scene, adapting activities the layout cannot host (issue 3 §4 rules). Binding the
//! same script to two layouts gives a source clip and its ground-truth target with the same
//! timings (paired execution).

use super::furniture::{Layout, LayoutKind, Surface, SurfaceRole};
use super::motion::body::{self, BodyTargets, FootTarget, HandTarget};
use super::motion::curve::GroundPath;
use super::motion::plan::{GazeGoal, HandGoal, HandMotion, LeanGoal, Plan, RootSegment};
use crate::scene::{Label, Scene};
use crate::sensing::root::wrap_angle;
use crate::skeleton::{CONTACT_SENSORS, GlobalPose, Joint, Skeleton};
use glam::{Vec2, Vec3};
use serde::{Deserialize, Serialize};
use std::f32::consts::PI;

/// One thing the character does at the furniture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Activity {
    /// Hands on the lap (seated) or hanging (standing): no hand contact.
    Rest,
    HandsOnArmrests,
    HandsOnDesk,
    /// The writing hand moves on the desk top, the other rests on it.
    WriteOnDesk,
    /// Seated, the back against the backrest.
    LeanBack,
    /// Sitting on the bed edge, hands on the mattress.
    HandsOnBed,
    WriteOnBoard,
    PointAtBoard,
}

/// Where the character comes from (or goes to): a position in the layout's free sector, so the
/// same script finds a sensible direction around any furniture.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Approach {
    /// Position within the layout's free sector, 0..1.
    pub sector: f32,
    /// Distance from the stand point, metres.
    pub distance: f32,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Step {
    pub activity: Activity,
    /// Seconds.
    pub duration: f32,
}

/// A script. All durations in seconds; they do not depend on the furniture.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Script {
    pub height: f32,
    pub approach: Approach,
    pub exit: Approach,
    pub walk_in: f32,
    pub turn: f32,
    /// Sit-down and stand-up duration (standing layouts stand still as long).
    pub transition: f32,
    pub walk_out: f32,
    pub steps: Vec<Step>,
    pub right_handed: bool,
    /// Writing stroke frequency, Hz.
    pub stroke_hz: f32,
}

impl Script {
    pub fn duration(&self) -> f32 {
        self.walk_in
            + 2.0 * self.turn
            + 2.0 * self.transition
            + self.walk_out
            + self.activity_time()
    }

    pub fn activity_time(&self) -> f32 {
        self.steps.iter().map(|s| s.duration).sum()
    }
}

/// Seated or standing while at the furniture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Posture {
    Sit,
    Stand,
}

/// A script placed in a layout.
#[derive(Clone, Debug)]
pub struct Bound {
    pub plan: Plan,
    pub posture: Posture,
    /// The activities as performed here (after adaptation), one per script step.
    pub activities: Vec<Activity>,
    /// Human-readable adaptation notes ("hands_on_armrests → rest: no armrests").
    pub adaptations: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BindError {
    #[error("script parameter {0} is out of range: {1}")]
    BadScript(&'static str, String),
    #[error("the seat surface is not where the layout says (no {0} under its centre)")]
    SeatNotFound(Label),
    #[error(
        "no room to stand in front of the furniture (a desk or the furniture itself is in the way)"
    )]
    NoRoomToStand,
    #[error("{activity:?}: the hands cannot reach the {what} even leaning {lean:.2} rad")]
    Unreachable {
        activity: Activity,
        what: &'static str,
        lean: f32,
    },
}

/// Offset of a resting wrist above a surface: the hand sphere overlaps it by ~1.2 cm.
fn wrist_rest(height: f32) -> f32 {
    sensor_radius(Joint::LeftHand, height) - 0.012
}

fn sensor_radius(j: Joint, height: f32) -> f32 {
    CONTACT_SENSORS
        .iter()
        .find(|s| s.joint == j)
        .map_or(0.07, |s| s.radius(height))
}

/// Unit vector in the ground plane at yaw `a` (0 = +Z, π/2 = +X).
fn dir(a: f32) -> Vec2 {
    Vec2::new(a.sin(), a.cos())
}

fn heading(v: Vec2) -> f32 {
    v.x.atan2(v.y)
}

/// Extent of a surface rectangle along world Z (half), and its near (−Z… toward the spot) edge.
fn z_half_extent(s: &Surface) -> f32 {
    s.half_u.z.abs() + s.half_v.z.abs()
}

/// Drop a ray onto the scene at (x, z) and return the hit, if it has `label`.
fn surface_point(scene: &Scene, x: f32, z: f32, label: Label) -> Option<Vec3> {
    scene
        .cast_ray(Vec3::new(x, 4.0, z), Vec3::NEG_Y)
        .filter(|h| h.label == label)
        .map(|h| h.point)
}

/// Free directions for the approach: yaw ranges (lo, hi) of the start seen from the stand
/// point, and how the final metre of the path comes in. A sector position u ∈ [0, 1] is spread
/// over the ranges in order.
fn sector(kind: LayoutKind) -> (&'static [(f32, f32)], FinalLeg) {
    const D: f32 = PI / 180.0;
    match kind {
        LayoutKind::Chair => (&[(-110.0 * D, 110.0 * D)], FinalLeg::Straight),
        LayoutKind::Sofa | LayoutKind::Bed => (&[(-60.0 * D, 60.0 * D)], FinalLeg::Straight),
        // The desk is in front: come from the sides or from behind the chair.
        LayoutKind::ChairDesk | LayoutKind::HighChairHighDesk => (
            &[(70.0 * D, 170.0 * D), (-170.0 * D, -70.0 * D)],
            FinalLeg::Lateral,
        ),
        LayoutKind::Desk | LayoutKind::HighDesk | LayoutKind::Board => {
            (&[(120.0 * D, 240.0 * D)], FinalLeg::Straight)
        }
        LayoutKind::Empty => (&[(-PI, PI)], FinalLeg::Straight),
    }
}

fn sector_angle(ranges: &[(f32, f32)], u: f32) -> f32 {
    let n = ranges.len() as f32;
    let x = (u.clamp(0.0, 1.0) * n).min(n - 1e-4);
    let (lo, hi) = ranges[x as usize];
    lo + (hi - lo) * x.fract()
}

#[derive(Clone, Copy)]
enum FinalLeg {
    /// Arrive along the start direction.
    Straight,
    /// Arrive sideways (between a chair and a desk).
    Lateral,
}

fn path_to(stand: Vec2, a: Approach, kind: LayoutKind) -> GroundPath {
    let (ranges, leg) = sector(kind);
    let ang = sector_angle(ranges, a.sector);
    let start = stand + dir(ang) * a.distance;
    let last = match leg {
        FinalLeg::Straight => dir(ang),
        FinalLeg::Lateral => Vec2::new(if ang.sin() >= 0.0 { 1.0 } else { -1.0 }, 0.0),
    };
    let p2 = stand + last * 0.8;
    let p1 = start.lerp(p2, 0.4);
    GroundPath::cubic(start, p1, p2, stand)
}

/// Place `script` in `layout` (whose scene is `scene`).
pub fn bind(script: &Script, layout: &Layout, scene: &Scene) -> Result<Bound, BindError> {
    validate(script)?;
    let h = script.height;
    let s = h / 1.8;
    let skel = Skeleton::new(h);
    let seat = layout.surface(SurfaceRole::Seat);
    let desk = layout.surface(SurfaceRole::DeskTop);
    let board = layout.surface(SurfaceRole::BoardFace);
    let posture = if seat.is_some() {
        Posture::Sit
    } else {
        Posture::Stand
    };
    let mut adaptations = Vec::new();

    // Where the character stands before sitting down or while standing at the furniture: the
    // nearest spot in front of it where every contact sphere is clear of the furniture for the
    // headings the turn passes through (a desk in front caps how far forward that can be).
    let (start_z, toward) = match (seat, desk, board) {
        (Some(seat), _, _) => (seat.center.z + z_half_extent(seat), 1.0),
        (None, Some(desk), _) => (desk.center.z - z_half_extent(desk) - 0.25 * s, -1.0),
        (None, None, Some(board)) => (board.center.z - 0.38 * s, -1.0),
        _ => (0.0, 1.0),
    };
    let x0 = seat.map_or(0.0, |s| s.center.x);
    let limit = if seat.is_some() {
        desk.map(|d| d.center.z - z_half_extent(d) - 0.04 * s)
    } else {
        None
    };
    // Clear to turn on the spot, and clear along the last 1.5 m of both the approach and the
    // exit path (feet apart in stride).
    let clear = |p: Vec2| {
        [script.approach, script.exit].iter().all(|&a| {
            let path = path_to(p, a, layout.kind);
            // The heading while on the path's last metre (arriving; leaving is the reverse,
            // whose turn passes the same angles).
            let arrive = heading(path.at(path.length()).1);
            let back = wrap_angle(arrive + PI);
            clear_to_stand(
                scene,
                &skel,
                p,
                &[arrive, 0.5 * arrive, back, 0.5 * back, 0.0],
                0.0,
            ) && (0..=10).all(|k| {
                let (q, tan) = path.at(path.length() - 0.15 * k as f32);
                clear_to_stand(scene, &skel, q, &[heading(tan)], 0.25 * s)
            })
        })
    };
    let stand = (0..40)
        .map(|k| Vec2::new(x0, start_z + toward * 0.015 * k as f32))
        .take_while(|p| limit.is_none_or(|l| p.y <= l))
        .find(|p| clear(*p))
        .ok_or(BindError::NoRoomToStand)?;
    let seated_hips = match seat {
        Some(seat) => {
            // At a desk people sit toward the front of the seat; elsewhere well back on it.
            let z = match desk {
                Some(_) => seat.center.z + (z_half_extent(seat) - 0.1).clamp(0.0, 0.12),
                None => seat.center.z - 0.02,
            };
            let top = surface_point(scene, seat.center.x, z, seat.label)
                .ok_or(BindError::SeatNotFound(seat.label))?;
            Some(top + Vec3::Y * (sensor_radius(Joint::Hips, h) - 0.01))
        }
        None => None,
    };

    // Timeline.
    let t_turn = script.walk_in;
    let t_down = t_turn + script.turn;
    let t_at = t_down + script.transition;
    let t_up = t_at + script.activity_time();
    let t_leave = t_up + script.transition;
    let t_walk = t_leave + script.turn;
    let t_end = t_walk + script.walk_out;

    let path_in = path_to(stand, script.approach, layout.kind);
    let arrive = heading(path_in.at(path_in.length()).1);
    let path_out = reverse(&path_to(stand, script.exit, layout.kind));
    let leave = heading(path_out.at(0.0).1);
    let mut root = vec![
        RootSegment::Walk {
            t0: 0.0,
            t1: t_turn,
            path: path_in,
            ramp: 0.8,
        },
        RootSegment::Turn {
            t0: t_turn,
            t1: t_down,
            at: stand,
            from: arrive,
            to: 0.0,
        },
    ];
    match seated_hips {
        Some(hips) => root.extend([
            RootSegment::SitDown {
                t0: t_down,
                t1: t_at,
                from: stand,
                seat: hips,
                yaw: 0.0,
            },
            RootSegment::Sit {
                t0: t_at,
                t1: t_up,
                seat: hips,
                yaw: 0.0,
            },
            RootSegment::StandUp {
                t0: t_up,
                t1: t_leave,
                seat: hips,
                to: stand,
                yaw: 0.0,
            },
        ]),
        None => root.push(RootSegment::Stand {
            t0: t_down,
            t1: t_leave,
            at: stand,
            yaw: 0.0,
        }),
    }
    root.extend([
        RootSegment::Turn {
            t0: t_leave,
            t1: t_walk,
            at: stand,
            from: 0.0,
            to: leave,
        },
        RootSegment::Walk {
            t0: t_walk,
            t1: t_end,
            path: path_out,
            ramp: 0.8,
        },
    ]);

    let mut plan = Plan {
        height: h,
        fps: 30.0,
        root,
        hands: [Vec::new(), Vec::new()],
        feet: [Vec::new(), Vec::new()],
        lean: Vec::new(),
        gaze: Vec::new(),
        seat_label: seat.map(|s| s.label),
    };
    // Seated: the hands rest on the thighs under everything else.
    let base_lean = if posture == Posture::Sit { 0.08 } else { 0.0 };
    let ctx = Reach {
        skel: &skel,
        scene,
        hips: seated_hips.unwrap_or(Vec3::new(stand.x, 0.93 * s, stand.y)),
        pelvis_pitch: if posture == Posture::Sit { -0.08 } else { 0.0 },
        base_lean,
        feet: [0usize, 1].map(|side| FootTarget {
            ankle: Vec3::new(
                stand.x + if side == 0 { 0.1 } else { -0.1 } * s,
                0.08 * s,
                stand.y,
            ),
            yaw: 0.0,
            pitch: 0.0,
        }),
    };
    let lap = seated_hips
        .map(|hips| [1.0f32, -1.0].map(|x| hips + Vec3::new(x * 0.11 * s, 0.10 * s, 0.27 * s)));
    if let Some(lap) = lap {
        for (goals, &at) in plan.hands.iter_mut().zip(&lap) {
            goals.push(HandGoal {
                t0: t_down + 0.2,
                t1: t_leave - 0.2,
                blend: 0.6,
                motion: HandMotion::Fixed(at),
                touches: None,
            });
        }
    }

    // Seated feet: on the floor below the knees if the legs reach it, else on the chair's
    // footrest, else dangling.
    if let (Some(hips), Some(seat)) = (seated_hips, seat) {
        let leg = 0.97
            * (skel.offsets[Joint::LeftLeg.index()].length()
                + skel.offsets[Joint::LeftFoot.index()].length());
        for (side, goals) in plan.feet.iter_mut().enumerate() {
            let sign = if side == 0 { 1.0 } else { -1.0 };
            let hip = hips + Vec3::new(sign * 0.09 * s, -0.05 * s, 0.0);
            let reaches = |a: Vec3| a.distance(hip) <= leg;
            // The first floor spot below and ahead of the knee where the foot and toe spheres
            // are clear of the furniture (a sofa's base reaches forward below the cushions).
            let foot_r = sensor_radius(Joint::LeftFoot, h) - 0.008;
            let toe_r = sensor_radius(Joint::LeftToeBase, h) - 0.008;
            let toe = Vec3::new(0.0, -0.06, 0.13) * s;
            let floor = (0..16)
                .map(|k| {
                    Vec3::new(
                        hip.x + sign * 0.01,
                        0.08 * s,
                        hips.z + (0.32 + 0.02 * k as f32) * s,
                    )
                })
                .find(|&a| {
                    scene.closest_furniture_point(a, foot_r).is_none()
                        && scene.closest_furniture_point(a + toe, toe_r).is_none()
                })
                .unwrap_or(Vec3::new(hip.x, 0.08 * s, hips.z + 0.36 * s));
            let rest = scene
                .cast_ray(
                    Vec3::new(hip.x, hips.y - 0.25 * s, hips.z + 0.22 * s),
                    Vec3::NEG_Y,
                )
                .filter(|h| h.label == seat.label && h.point.y > 0.15)
                .map(|h| h.point + Vec3::Y * (0.085 * s));
            let (at, touches) = if reaches(floor) {
                (floor, Some(Label::Ground))
            } else if let Some(r) = rest.filter(|r| reaches(*r)) {
                (r, Some(seat.label))
            } else {
                (hip + Vec3::new(0.0, -0.9 * leg, 0.35 * leg), None)
            };
            // Step there once the pelvis is nearly on the seat (earlier, the legs cannot
            // reach a spot below the knees), and back as it starts to rise.
            goals.push(HandGoal {
                t0: t_at - 0.3,
                t1: t_up + 0.3,
                blend: 0.5,
                motion: HandMotion::Fixed(at),
                touches,
            });
        }
    }

    let write_side = if script.right_handed { 1 } else { 0 };
    let hand_x = |side: usize| if side == 0 { 1.0 } else { -1.0 };
    let rest = wrist_rest(h);
    let mut activities = Vec::with_capacity(script.steps.len());
    let mut t = t_at;
    for step in &script.steps {
        let (t0, t1) = (t, t + step.duration);
        t = t1;
        let activity = adapt(step.activity, layout, posture, &mut adaptations);
        activities.push(activity);
        // Goals start a little before the step so hands arrive as it begins.
        let (g0, g1) = (t0 - 0.3, t1 + 0.3);
        let mut goals: [Option<(HandMotion, Label)>; 2] = [None, None];
        let mut gaze = None;
        match activity {
            Activity::Rest => {}
            Activity::HandsOnArmrests => {
                for (side, role) in [
                    (0, SurfaceRole::ArmrestLeft),
                    (1, SurfaceRole::ArmrestRight),
                ] {
                    if let Some(a) = layout.surface(role) {
                        let p = a.center + Vec3::Z * (0.3 * z_half_extent(a));
                        if let Some(top) = surface_point(scene, p.x, p.z, a.label) {
                            goals[side] = Some((HandMotion::Fixed(top + Vec3::Y * rest), a.label));
                        }
                    }
                }
            }
            Activity::HandsOnDesk | Activity::WriteOnDesk => {
                let d = desk.expect("adapt keeps desk activities only with a desk");
                let near = d.center.z - z_half_extent(d);
                let half_w = d.half_u.x.abs() + d.half_v.x.abs();
                for (side, goal) in goals.iter_mut().enumerate() {
                    let writing = activity == Activity::WriteOnDesk && side == write_side;
                    let x = (hand_x(side) * if writing { 0.1 } else { 0.18 } * s)
                        .clamp(-half_w + 0.08, half_w - 0.08);
                    let z = near + if writing { 0.1 } else { 0.08 } * s;
                    let Some(top) = surface_point(scene, x, z, d.label) else {
                        continue;
                    };
                    let wrist = top + Vec3::Y * rest;
                    let motion = if writing {
                        gaze = Some(top);
                        HandMotion::Strokes {
                            center: wrist,
                            u: Vec3::X * 0.035 * s,
                            v: Vec3::Z * 0.02 * s,
                            freq: script.stroke_hz,
                        }
                    } else {
                        HandMotion::Fixed(wrist)
                    };
                    *goal = Some((motion, d.label));
                }
                gaze = gaze.or(Some(d.center));
            }
            Activity::HandsOnBed => {
                if let Some(hips) = seated_hips {
                    for (side, goal) in goals.iter_mut().enumerate() {
                        let x = hips.x + hand_x(side) * 0.3 * s;
                        if let Some(top) = surface_point(scene, x, hips.z + 0.1 * s, Label::Bed) {
                            *goal = Some((HandMotion::Fixed(top + Vec3::Y * rest), Label::Bed));
                        }
                    }
                }
            }
            Activity::WriteOnBoard | Activity::PointAtBoard => {
                let b = board.expect("adapt keeps board activities only with a board");
                let n = b.normal;
                let on_board = |x: f32, y: f32| {
                    let origin = Vec3::new(x, y, stand.y);
                    scene
                        .cast_ray(origin, -n)
                        .filter(|h| h.label == b.label)
                        .map(|h| h.point + n * rest)
                };
                let side = write_side;
                let x = hand_x(side) * 0.12 * s;
                let y = 1.35 * s;
                if activity == Activity::WriteOnBoard {
                    if let Some(w) = on_board(x, y) {
                        gaze = Some(w);
                        goals[side] = Some((
                            HandMotion::Strokes {
                                center: w,
                                u: Vec3::X * 0.05 * s,
                                v: Vec3::Y * 0.03 * s,
                                freq: script.stroke_hz,
                            },
                            b.label,
                        ));
                    }
                } else {
                    let points: Vec<Vec3> = [(0.0, 0.1), (0.15, -0.05), (-0.1, -0.1)]
                        .iter()
                        .filter_map(|&(dx, dy)| on_board(x + hand_x(side) * dx * s, y + dy * s))
                        .collect();
                    if !points.is_empty() {
                        gaze = Some(points[0]);
                        goals[side] = Some((HandMotion::Points { points, dwell: 0.7 }, b.label));
                    }
                }
            }
            Activity::LeanBack => {
                let back = layout
                    .surface(SurfaceRole::Backrest)
                    .expect("adapt keeps lean-back only with a backrest");
                let lean = ctx.lean_to_touch(scene, back.label, lap.unwrap_or([ctx.hips; 2]));
                match lean {
                    Some(lean) => plan.lean.push(LeanGoal {
                        t0: g0,
                        t1: g1,
                        blend: 0.7,
                        lean: lean - base_lean,
                        hips_drop: 0.0,
                        touches: Some(back.label),
                    }),
                    None => {
                        adaptations.push("lean_back → rest: the backrest is out of reach".into())
                    }
                }
            }
        }
        let targets: Vec<(usize, Vec3)> = goals
            .iter()
            .enumerate()
            .filter_map(|(side, g)| g.as_ref().map(|(m, _)| (side, motion_center(m))))
            .collect();
        if !targets.is_empty() {
            match ctx.lean_to_reach(&targets, lap) {
                Some((lean, hips_drop)) => {
                    if lean > base_lean + 1e-3 || hips_drop > 0.0 {
                        plan.lean.push(LeanGoal {
                            t0: g0,
                            t1: g1,
                            blend: 0.6,
                            lean: lean - base_lean,
                            hips_drop,
                            touches: None,
                        });
                    }
                }
                // Armrests or a mattress out of reach: the hands stay on the thighs.
                None if matches!(activity, Activity::HandsOnArmrests | Activity::HandsOnBed) => {
                    adaptations.push(format!("{activity:?} → Rest: out of reach"));
                    *activities.last_mut().expect("pushed above") = Activity::Rest;
                    goals = [None, None];
                    gaze = None;
                }
                None => {
                    return Err(BindError::Unreachable {
                        activity,
                        what: "surface",
                        lean: MAX_REACH_LEAN,
                    });
                }
            }
        }
        const HAND_BLEND: f32 = 0.55;
        for (side, g) in goals.into_iter().enumerate() {
            if let Some((motion, label)) = g {
                // Hand over from the previous surface goal without dipping toward the idle arm:
                // the previous goal stays fully on until this one has blended in (the later goal
                // is layered over the earlier).
                if let Some(prev) = plan.hands[side].last_mut()
                    && prev.touches.is_some()
                    && prev.t1 >= g0
                {
                    prev.t1 = prev.t1.max(g0 + HAND_BLEND + prev.blend);
                }
                plan.hands[side].push(HandGoal {
                    t0: g0,
                    t1: g1,
                    blend: HAND_BLEND,
                    motion,
                    touches: Some(label),
                });
            }
        }
        if let Some(at) = gaze {
            plan.gaze.push(GazeGoal { t0: g0, t1: g1, at });
        }
    }
    Ok(Bound {
        plan,
        posture,
        activities,
        adaptations,
    })
}

/// The adaptation rules of issue 3 §4: use what the layout has.
fn adapt(a: Activity, layout: &Layout, posture: Posture, notes: &mut Vec<String>) -> Activity {
    let has = |r| layout.surface(r).is_some();
    let seated = posture == Posture::Sit;
    let out = match a {
        Activity::HandsOnArmrests
            if !(seated && has(SurfaceRole::ArmrestLeft) && has(SurfaceRole::ArmrestRight)) =>
        {
            Activity::Rest
        }
        Activity::LeanBack if !(seated && has(SurfaceRole::Backrest)) => Activity::Rest,
        Activity::HandsOnBed if !(seated && layout.kind == LayoutKind::Bed) => Activity::Rest,
        Activity::HandsOnDesk | Activity::WriteOnDesk if !has(SurfaceRole::DeskTop) => {
            if has(SurfaceRole::BoardFace) {
                Activity::WriteOnBoard
            } else {
                Activity::Rest
            }
        }
        Activity::WriteOnBoard | Activity::PointAtBoard if !has(SurfaceRole::BoardFace) => {
            if has(SurfaceRole::DeskTop) {
                Activity::WriteOnDesk
            } else {
                Activity::Rest
            }
        }
        other => other,
    };
    if out != a {
        notes.push(format!("{a:?} → {out:?}"));
    }
    out
}

fn validate(s: &Script) -> Result<(), BindError> {
    let check = |name: &'static str, v: f32, lo: f32, hi: f32| {
        if v.is_finite() && (lo..=hi).contains(&v) {
            Ok(())
        } else {
            Err(BindError::BadScript(
                name,
                format!("{v} not in [{lo}, {hi}]"),
            ))
        }
    };
    check("height", s.height, 1.3, 2.2)?;
    check("walk_in", s.walk_in, 1.0, 20.0)?;
    check("walk_out", s.walk_out, 1.0, 20.0)?;
    check("turn", s.turn, 0.4, 3.0)?;
    check("transition", s.transition, 0.6, 3.0)?;
    check("approach.distance", s.approach.distance, 1.0, 10.0)?;
    check("exit.distance", s.exit.distance, 1.0, 10.0)?;
    for st in &s.steps {
        check("steps.duration", st.duration, 0.5, 60.0)?;
    }
    Ok(())
}

fn motion_center(m: &HandMotion) -> Vec3 {
    match m {
        HandMotion::Fixed(p) => *p,
        HandMotion::Strokes { center, .. } => *center,
        HandMotion::Points { points, .. } => points[0],
    }
}

fn reverse(p: &GroundPath) -> GroundPath {
    p.reversed()
}

/// Whether a character at `at` with these headings, feet `stride` metres apart fore and aft
/// (both ways round), keeps every contact sphere clear of furniture.
fn clear_to_stand(scene: &Scene, skel: &Skeleton, at: Vec2, yaws: &[f32], stride: f32) -> bool {
    let s = skel.height / 1.8;
    let strides: &[f32] = if stride > 0.0 { &[1.0, -1.0] } else { &[0.0] };
    yaws.iter()
        .flat_map(|&y| strides.iter().map(move |&k| (y, k)))
        .all(|(yaw, k)| {
            let rot = glam::Quat::from_rotation_y(yaw);
            let feet = [1.0f32, -1.0].map(|side| {
                let fore = side * k * stride * 0.5;
                let mut ankle =
                    Vec3::new(at.x, 0.0, at.y) + rot * Vec3::new(side * 0.1 * s, 0.0, fore);
                ankle.y = 0.08 * s;
                FootTarget {
                    ankle,
                    yaw: yaw + side * 0.08,
                    pitch: 0.0,
                }
            });
            let t = BodyTargets {
                hips: Vec3::new(at.x, 0.93 * s, at.y),
                yaw,
                pelvis_pitch: 0.0,
                lean: 0.0,
                twist: 0.0,
                feet,
                hands: [HandTarget::NONE; 2],
                arm_swing: [0.0; 2],
                look_at: None,
            };
            let g = skel.forward(&body::solve(skel, &t, &mut GlobalPose::default()));
            CONTACT_SENSORS.iter().all(|c| {
                let r = c.radius(skel.height) - 0.008;
                scene
                    .closest_furniture_point(g.position(c.joint), r)
                    .is_none()
            })
        })
}

/// Largest forward lean the reach search tries, radians.
const MAX_REACH_LEAN: f32 = 0.85;

/// Deepest overlap a reach pose may have with furniture (the resting hand's own is 1.2 cm).
const REACH_PENETRATION: f32 = 0.015;

/// The body at the furniture, for reach queries.
struct Reach<'a> {
    skel: &'a Skeleton,
    scene: &'a Scene,
    hips: Vec3,
    pelvis_pitch: f32,
    base_lean: f32,
    feet: [FootTarget; 2],
}

impl Reach<'_> {
    /// Deepest contact-sphere overlap of a pose with furniture.
    fn penetration(&self, g: &GlobalPose) -> f32 {
        CONTACT_SENSORS
            .iter()
            .filter_map(|c| {
                let r = c.radius(self.skel.height);
                self.scene
                    .closest_furniture_point(g.position(c.joint), r)
                    .map(|p| r - p.distance)
            })
            .fold(0.0, f32::max)
    }

    fn pose(&self, lean: f32, hands: [HandTarget; 2]) -> GlobalPose {
        self.pose_at(lean, 0.0, hands)
    }

    fn pose_at(&self, lean: f32, drop: f32, hands: [HandTarget; 2]) -> GlobalPose {
        let t = BodyTargets {
            hips: self.hips - Vec3::Y * drop,
            yaw: 0.0,
            pelvis_pitch: self.pelvis_pitch,
            lean,
            twist: 0.0,
            feet: self.feet,
            hands,
            arm_swing: [0.0; 2],
            look_at: None,
        };
        let mut scratch = GlobalPose::default();
        self.skel.forward(&body::solve(self.skel, &t, &mut scratch))
    }

    /// Smallest lean (≥ base) — and, standing, the least knee bend — at which every target
    /// wrist is reached within 8 mm; hands without a target stay on the lap (or hang).
    fn lean_to_reach(
        &self,
        targets: &[(usize, Vec3)],
        lap: Option<[Vec3; 2]>,
    ) -> Option<(f32, f32)> {
        let drops: &[f32] = if lap.is_some() {
            &[0.0]
        } else {
            &[0.0, 0.04, 0.08, 0.12, 0.16]
        };
        drops
            .iter()
            .find_map(|&d| self.lean_at_drop(targets, lap, d).map(|l| (l, d)))
    }

    fn lean_at_drop(
        &self,
        targets: &[(usize, Vec3)],
        lap: Option<[Vec3; 2]>,
        drop: f32,
    ) -> Option<f32> {
        let mut hands = match lap {
            Some(l) => [HandTarget::at(l[0]), HandTarget::at(l[1])],
            None => [HandTarget::NONE; 2],
        };
        for &(side, p) in targets {
            hands[side] = HandTarget::at(p);
        }
        let mut lean = self.base_lean;
        while lean <= MAX_REACH_LEAN {
            let g = self.pose_at(lean, drop, hands);
            let ok = targets.iter().all(|&(side, p)| {
                let j = if side == 0 {
                    Joint::LeftHand
                } else {
                    Joint::RightHand
                };
                g.position(j).distance(p) < 0.008
            });
            // Reaching must not push an elbow or the trunk into the furniture.
            if ok && self.penetration(&g) <= REACH_PENETRATION {
                return Some(lean);
            }
            lean += 0.025;
        }
        None
    }

    /// Lean (negative: back) at which the Spine2 sphere overlaps a `label` surface by ~1.2 cm.
    fn lean_to_touch(&self, scene: &Scene, label: Label, lap: [Vec3; 2]) -> Option<f32> {
        let r = sensor_radius(Joint::Spine2, self.skel.height);
        let hands = [HandTarget::at(lap[0]), HandTarget::at(lap[1])];
        let mut lean = self.base_lean;
        while lean > -0.6 {
            let g = self.pose(lean, hands);
            if let Some(p) = scene.closest_furniture_point(g.position(Joint::Spine2), r)
                && p.label == label
                && r - p.distance >= 0.012
            {
                return Some(lean);
            }
            lean -= 0.01;
        }
        None
    }
}
