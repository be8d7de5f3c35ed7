//! Scripts: what a clip shows — approach, posture, a sequence of activities, exit — independent
//! of the exact furniture. `bind` places a script in a concrete layout by querying its surfaces
//! and its scene, adapting activities the layout cannot host (docs/DATA.md "What is
//! generated"). Binding the same script to two layouts gives a source clip and its ground-truth
//! target with the same timings (paired execution).

use super::furniture::{Layout, LayoutKind, Surface, SurfaceRole};
use super::motion::body::{self, BodyTargets, FootTarget, HandTarget};
use super::motion::curve::GroundPath;
use super::motion::plan::{GazeGoal, HandGoal, HandMotion, LeanGoal, Plan, RootSegment};
use super::style::{Style, StyleKind};
use crate::scene::{Label, Scene};
use crate::sensing::root::wrap_angle;
use crate::skeleton::{CONTACT_SENSORS, GlobalPose, Joint, Skeleton};
use glam::{Vec2, Vec3};
use serde::{Deserialize, Serialize};
use std::f32::consts::PI;

mod proportions;
mod styled;
pub use proportions::{BodyProportions, PROPORTIONS, STYLE_POSES, StylePoses};
use proportions::{
    DESK_SEAT_FRONT, DESK_SEAT_MAX, PROPORTIONS as P, SEAT_BACK, SEATED_LEAN, SEATED_PELVIS_PITCH,
};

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
    /// How the performer carries themselves at rest and walks (docs/DATA.md "Variety"); the
    /// default, the script average, is left out of the manifest.
    #[serde(default, skip_serializing_if = "Style::is_default")]
    pub style: Style,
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

/// Place `script` in `layout` (whose scene is `scene`): a pipeline of named stages over one
/// `Binder` (the script, the furniture and the body): where to stand, where to sit, the root
/// timeline, the resting hands and feet, then each activity's goals.
pub fn bind(script: &Script, layout: &Layout, scene: &Scene) -> Result<Bound, BindError> {
    validate(script)?;
    let b = Binder::new(script, layout, scene);
    let stand = b.stand_spot()?;
    let seated_hips = b.seated_hips()?;
    let tl = Timeline::of(script);
    let mut plan = Plan {
        height: b.h,
        fps: 30.0,
        root: b.root_segments(&tl, stand, seated_hips),
        hands: [Vec::new(), Vec::new()],
        feet: [Vec::new(), Vec::new()],
        lean: Vec::new(),
        gaze: Vec::new(),
        seat_label: b.seat.map(|s| s.label),
        gait: script.style.gait,
    };
    let reach = b.reach(stand, seated_hips);
    let lap = seated_hips.map(|hips| b.lap(hips));
    if let Some(lap) = lap {
        plan.hands = b.lap_goals(&tl, lap);
    }
    if let (Some(hips), Some(seat)) = (seated_hips, b.seat) {
        plan.feet = b.seated_feet(&tl, hips, seat);
    }
    let mut adaptations = Vec::new();
    let activities = b.perform_steps(
        &mut plan,
        &mut adaptations,
        &Spots {
            tl: &tl,
            stand,
            seated_hips,
            lap,
            reach: &reach,
        },
    )?;
    Ok(Bound {
        plan,
        posture: b.posture,
        activities,
        adaptations,
    })
}

/// What every stage of `bind` reads: the script, the furniture and the body.
struct Binder<'a> {
    script: &'a Script,
    layout: &'a Layout,
    scene: &'a Scene,
    skel: Skeleton,
    /// Body height, and the proportions' scale (height / 1.8).
    h: f32,
    s: f32,
    seat: Option<&'a Surface>,
    desk: Option<&'a Surface>,
    board: Option<&'a Surface>,
    posture: Posture,
}

/// The script's timeline: the instants between its root segments.
struct Timeline {
    /// Walking ends, the turn to face the furniture begins.
    turn: f32,
    /// Sitting down (or standing still) begins.
    down: f32,
    /// Seated (or standing) at the furniture: the activities begin.
    at: f32,
    /// The activities end: standing up begins.
    up: f32,
    /// On foot again: the turn away begins.
    leave: f32,
    /// Walking away begins.
    walk: f32,
    end: f32,
}

impl Timeline {
    fn of(script: &Script) -> Timeline {
        let turn = script.walk_in;
        let down = turn + script.turn;
        let at = down + script.transition;
        let up = at + script.activity_time();
        let leave = up + script.transition;
        let walk = leave + script.turn;
        Timeline {
            turn,
            down,
            at,
            up,
            leave,
            walk,
            end: walk + script.walk_out,
        }
    }
}

/// Where the body is at the furniture, shared by the activity stages.
struct Spots<'a> {
    tl: &'a Timeline,
    stand: Vec2,
    seated_hips: Option<Vec3>,
    /// Resting wrists on the thighs (seated).
    lap: Option<[Vec3; 2]>,
    reach: &'a Reach<'a>,
}

/// Hand goals of one activity step: wrist motion and the surface touched, per hand, and where
/// the eyes go.
#[derive(Default)]
struct StepGoals {
    hands: [Option<(HandMotion, Label)>; 2],
    gaze: Option<Vec3>,
}

/// Sideways sign of a hand or foot: +X for the left, −X for the right.
fn side_sign(side: usize) -> f32 {
    if side == 0 { 1.0 } else { -1.0 }
}

/// Wrist goals blend over this long, seconds.
const HAND_BLEND: f32 = 0.55;

impl<'a> Binder<'a> {
    fn new(script: &'a Script, layout: &'a Layout, scene: &'a Scene) -> Binder<'a> {
        let h = script.height;
        let seat = layout.surface(SurfaceRole::Seat);
        Binder {
            script,
            layout,
            scene,
            skel: Skeleton::new(h),
            h,
            s: h / 1.8,
            seat,
            desk: layout.surface(SurfaceRole::DeskTop),
            board: layout.surface(SurfaceRole::BoardFace),
            posture: if seat.is_some() {
                Posture::Sit
            } else {
                Posture::Stand
            },
        }
    }

    /// Where the character stands before sitting down or while standing at the furniture: the
    /// nearest spot in front of it where every contact sphere is clear of the furniture for the
    /// headings the turn passes through (a desk in front caps how far forward that can be).
    fn stand_spot(&self) -> Result<Vec2, BindError> {
        let s = self.s;
        let (start_z, toward) = match (self.seat, self.desk, self.board) {
            (Some(seat), _, _) => (seat.center.z + z_half_extent(seat), 1.0),
            (None, Some(desk), _) => (
                desk.center.z - z_half_extent(desk) - P.desk_stand_back * s,
                -1.0,
            ),
            (None, None, Some(board)) => (board.center.z - P.board_stand_back * s, -1.0),
            _ => (0.0, 1.0),
        };
        let x0 = self.seat.map_or(0.0, |s| s.center.x);
        let limit = if self.seat.is_some() {
            self.desk
                .map(|d| d.center.z - z_half_extent(d) - P.desk_knee_room * s)
        } else {
            None
        };
        (0..40)
            .map(|k| Vec2::new(x0, start_z + toward * 0.015 * k as f32))
            .take_while(|p| limit.is_none_or(|l| p.y <= l))
            .find(|p| self.clear_spot(*p))
            .ok_or(BindError::NoRoomToStand)
    }

    /// Clear to turn on the spot, and clear along the last 1.5 m of both the approach and the
    /// exit path (feet apart in stride).
    fn clear_spot(&self, p: Vec2) -> bool {
        let (scene, skel) = (self.scene, &self.skel);
        [self.script.approach, self.script.exit].iter().all(|&a| {
            let path = path_to(p, a, self.layout.kind);
            // The heading while on the path's last metre (arriving; leaving is the reverse,
            // whose turn passes the same angles).
            let arrive = heading(path.at(path.length()).1);
            let back = wrap_angle(arrive + PI);
            clear_to_stand(
                scene,
                skel,
                p,
                &[arrive, 0.5 * arrive, back, 0.5 * back, 0.0],
                0.0,
            ) && (0..=10).all(|k| {
                let (q, tan) = path.at(path.length() - 0.15 * k as f32);
                clear_to_stand(scene, skel, q, &[heading(tan)], P.path_stride * self.s)
            })
        })
    }

    /// The hips on the seat: at a desk people sit toward the front of the seat; elsewhere well
    /// back on it.
    fn seated_hips(&self) -> Result<Option<Vec3>, BindError> {
        let Some(seat) = self.seat else {
            return Ok(None);
        };
        let z = match self.desk {
            Some(_) => {
                seat.center.z + (z_half_extent(seat) - DESK_SEAT_FRONT).clamp(0.0, DESK_SEAT_MAX)
            }
            None => seat.center.z - SEAT_BACK,
        };
        let top = surface_point(self.scene, seat.center.x, z, seat.label)
            .ok_or(BindError::SeatNotFound(seat.label))?;
        Ok(Some(
            top + Vec3::Y * (sensor_radius(Joint::Hips, self.h) - 0.01),
        ))
    }

    /// Walk in, turn to face +Z, sit (or stand) through the activities, rise, turn, walk out.
    fn root_segments(&self, tl: &Timeline, stand: Vec2, hips: Option<Vec3>) -> Vec<RootSegment> {
        let kind = self.layout.kind;
        let path_in = path_to(stand, self.script.approach, kind);
        let arrive = heading(path_in.at(path_in.length()).1);
        let path_out = reverse(&path_to(stand, self.script.exit, kind));
        let leave = heading(path_out.at(0.0).1);
        let mut root = vec![
            RootSegment::Walk {
                t0: 0.0,
                t1: tl.turn,
                path: path_in,
                ramp: 0.8,
            },
            RootSegment::Turn {
                t0: tl.turn,
                t1: tl.down,
                at: stand,
                from: arrive,
                to: 0.0,
            },
        ];
        match hips {
            Some(seat) => root.extend([
                RootSegment::SitDown {
                    t0: tl.down,
                    t1: tl.at,
                    from: stand,
                    seat,
                    yaw: 0.0,
                },
                RootSegment::Sit {
                    t0: tl.at,
                    t1: tl.up,
                    seat,
                    yaw: 0.0,
                },
                RootSegment::StandUp {
                    t0: tl.up,
                    t1: tl.leave,
                    seat,
                    to: stand,
                    yaw: 0.0,
                },
            ]),
            None => root.push(RootSegment::Stand {
                t0: tl.down,
                t1: tl.leave,
                at: stand,
                yaw: 0.0,
            }),
        }
        root.extend([
            RootSegment::Turn {
                t0: tl.leave,
                t1: tl.walk,
                at: stand,
                from: 0.0,
                to: leave,
            },
            RootSegment::Walk {
                t0: tl.walk,
                t1: tl.end,
                path: path_out,
                ramp: 0.8,
            },
        ]);
        root
    }

    /// The body at the furniture for reach queries: seated on the seat, or standing at the spot.
    fn reach(&self, stand: Vec2, seated_hips: Option<Vec3>) -> Reach<'_> {
        let (s, sit) = (self.s, self.posture == Posture::Sit);
        Reach {
            skel: &self.skel,
            scene: self.scene,
            hips: seated_hips.unwrap_or(Vec3::new(stand.x, P.standing_hips * s, stand.y)),
            pelvis_pitch: if sit { SEATED_PELVIS_PITCH } else { 0.0 },
            base_lean: if sit { SEATED_LEAN } else { 0.0 },
            feet: [0usize, 1].map(|side| FootTarget {
                ankle: Vec3::new(
                    stand.x + side_sign(side) * P.stance_half_width * s,
                    P.ankle_height * s,
                    stand.y,
                ),
                yaw: 0.0,
                pitch: 0.0,
            }),
        }
    }

    /// Resting wrists on the thighs, `[left, right]`.
    fn lap(&self, hips: Vec3) -> [Vec3; 2] {
        let (s, w) = (self.s, P.lap_wrist);
        [1.0f32, -1.0].map(|x| hips + Vec3::new(x * w.x * s, w.y * s, w.z * s))
    }

    /// Seated: the hands rest on the thighs under everything else.
    fn lap_goals(&self, tl: &Timeline, lap: [Vec3; 2]) -> [Vec<HandGoal>; 2] {
        lap.map(|at| {
            vec![HandGoal {
                t0: tl.down + 0.2,
                t1: tl.leave - 0.2,
                blend: 0.6,
                motion: HandMotion::Fixed(at),
                touches: None,
            }]
        })
    }

    /// Seated feet: on the floor below the knees if the legs reach it, else on the chair's
    /// footrest, else dangling.
    fn seated_feet(&self, tl: &Timeline, hips: Vec3, seat: &Surface) -> [Vec<HandGoal>; 2] {
        let (s, skel) = (self.s, &self.skel);
        let leg = 0.97
            * (skel.offsets[Joint::LeftLeg.index()].length()
                + skel.offsets[Joint::LeftFoot.index()].length());
        [0usize, 1].map(|side| {
            let sign = side_sign(side);
            let hip = hips + Vec3::new(sign * P.hip_joint.x * s, -P.hip_joint.y * s, 0.0);
            let reaches = |a: Vec3| a.distance(hip) <= leg;
            let floor = self.floor_spot(hips, hip, sign);
            let (at, touches) = if reaches(floor) {
                (floor, Some(Label::Ground))
            } else if let Some(r) = self.footrest(hips, hip, seat).filter(|r| reaches(*r)) {
                (r, Some(seat.label))
            } else {
                (hip + Vec3::new(0.0, -0.9 * leg, 0.35 * leg), None)
            };
            // Step there once the pelvis is nearly on the seat (earlier, the legs cannot
            // reach a spot below the knees), and back as it starts to rise.
            vec![HandGoal {
                t0: tl.at - 0.3,
                t1: tl.up + 0.3,
                blend: 0.5,
                motion: HandMotion::Fixed(at),
                touches,
            }]
        })
    }

    /// The first floor spot below and ahead of the knee where the foot and toe spheres are
    /// clear of the furniture (a sofa's base reaches forward below the cushions).
    fn floor_spot(&self, hips: Vec3, hip: Vec3, sign: f32) -> Vec3 {
        let (s, h, scene) = (self.s, self.h, self.scene);
        let foot_r = sensor_radius(Joint::LeftFoot, h) - 0.008;
        let toe_r = sensor_radius(Joint::LeftToeBase, h) - 0.008;
        let toe = P.toe * s;
        (0..16)
            .map(|k| {
                Vec3::new(
                    hip.x + sign * 0.01,
                    P.ankle_height * s,
                    hips.z + (P.floor_foot_start + P.floor_foot_step * k as f32) * s,
                )
            })
            .find(|&a| {
                scene.closest_furniture_point(a, foot_r).is_none()
                    && scene.closest_furniture_point(a + toe, toe_r).is_none()
            })
            .unwrap_or(Vec3::new(
                hip.x,
                P.ankle_height * s,
                hips.z + P.floor_foot_fallback * s,
            ))
    }

    /// The ankle on the chair's footrest below the thigh, if it has one.
    fn footrest(&self, hips: Vec3, hip: Vec3, seat: &Surface) -> Option<Vec3> {
        let s = self.s;
        self.scene
            .cast_ray(
                Vec3::new(
                    hip.x,
                    hips.y - P.footrest_probe.x * s,
                    hips.z + P.footrest_probe.y * s,
                ),
                Vec3::NEG_Y,
            )
            .filter(|h| h.label == seat.label && h.point.y > 0.15)
            .map(|h| h.point + Vec3::Y * (P.footrest_ankle * s))
    }

    /// Each script step in turn: adapt it to the layout, place its hand goals, lean to reach
    /// them, and layer them over the plan. Returns the activities as performed.
    fn perform_steps(
        &self,
        plan: &mut Plan,
        adaptations: &mut Vec<String>,
        at: &Spots,
    ) -> Result<Vec<Activity>, BindError> {
        let mut activities = Vec::with_capacity(self.script.steps.len());
        let mut t = at.tl.at;
        for step in &self.script.steps {
            let (t0, t1) = (t, t + step.duration);
            t = t1;
            let mut activity = adapt(step.activity, self.layout, self.posture, adaptations);
            // Goals start a little before the step so hands arrive as it begins.
            let (g0, g1) = (t0 - 0.3, t1 + 0.3);
            let mut goals = self.step_goals(activity, at);
            if activity == Activity::LeanBack {
                self.lean_back(plan, adaptations, at, (g0, g1));
            }
            if let Some(lean) = self.lean_to_reach(&mut activity, &mut goals, adaptations, at)? {
                plan.lean.push(LeanGoal {
                    t0: g0,
                    t1: g1,
                    ..lean
                });
            }
            if activity == Activity::Rest && !self.script.style.is_default() {
                self.style_goals(plan, at, (g0, g1));
            }
            activities.push(activity);
            push_hand_goals(plan, goals.hands, (g0, g1));
            if let Some(at) = goals.gaze {
                plan.gaze.push(GazeGoal { t0: g0, t1: g1, at });
            }
        }
        Ok(activities)
    }

    /// Where the hands and eyes go for one activity.
    fn step_goals(&self, activity: Activity, at: &Spots) -> StepGoals {
        match activity {
            Activity::Rest | Activity::LeanBack => StepGoals::default(),
            Activity::HandsOnArmrests => self.armrest_goals(),
            Activity::HandsOnDesk | Activity::WriteOnDesk => self.desk_goals(activity),
            Activity::HandsOnBed => at
                .seated_hips
                .map_or_else(StepGoals::default, |hips| self.bed_goals(hips)),
            Activity::WriteOnBoard | Activity::PointAtBoard => self.board_goals(activity, at.stand),
        }
    }

    fn armrest_goals(&self) -> StepGoals {
        let mut g = StepGoals::default();
        for (side, role) in [
            (0, SurfaceRole::ArmrestLeft),
            (1, SurfaceRole::ArmrestRight),
        ] {
            if let Some(a) = self.layout.surface(role) {
                let p = a.center + Vec3::Z * (0.3 * z_half_extent(a));
                if let Some(top) = surface_point(self.scene, p.x, p.z, a.label) {
                    g.hands[side] = Some((HandMotion::Fixed(top + Vec3::Y * self.rest()), a.label));
                }
            }
        }
        g
    }

    /// Both hands on the desk's near edge; writing, the writing hand strokes on it.
    fn desk_goals(&self, activity: Activity) -> StepGoals {
        let s = self.s;
        let d = self
            .desk
            .expect("adapt keeps desk activities only with a desk");
        let near = d.center.z - z_half_extent(d);
        let half_w = d.half_u.x.abs() + d.half_v.x.abs();
        let mut g = StepGoals::default();
        for side in 0..2 {
            let writing = activity == Activity::WriteOnDesk && side == self.write_side();
            let (x, z) = if writing {
                (P.desk_hand_x.1, P.desk_hand_in.1)
            } else {
                (P.desk_hand_x.0, P.desk_hand_in.0)
            };
            let x = (side_sign(side) * x * s).clamp(-half_w + 0.08, half_w - 0.08);
            let Some(top) = surface_point(self.scene, x, near + z * s, d.label) else {
                continue;
            };
            let wrist = top + Vec3::Y * self.rest();
            let motion = if writing {
                g.gaze = Some(top);
                HandMotion::Strokes {
                    center: wrist,
                    u: Vec3::X * P.desk_stroke.x * s,
                    v: Vec3::Z * P.desk_stroke.y * s,
                    freq: self.script.stroke_hz,
                }
            } else {
                HandMotion::Fixed(wrist)
            };
            g.hands[side] = Some((motion, d.label));
        }
        g.gaze = g.gaze.or(Some(d.center));
        g
    }

    /// Hands on the mattress beside the hips.
    fn bed_goals(&self, hips: Vec3) -> StepGoals {
        let s = self.s;
        let mut g = StepGoals::default();
        for side in 0..2 {
            let x = hips.x + side_sign(side) * P.bed_hand.x * s;
            if let Some(top) = surface_point(self.scene, x, hips.z + P.bed_hand.y * s, Label::Bed) {
                g.hands[side] = Some((HandMotion::Fixed(top + Vec3::Y * self.rest()), Label::Bed));
            }
        }
        g
    }

    /// The writing hand strokes on the board, or points at a few spots on it.
    fn board_goals(&self, activity: Activity, stand: Vec2) -> StepGoals {
        let (s, rest) = (self.s, self.rest());
        let b = self
            .board
            .expect("adapt keeps board activities only with a board");
        let n = b.normal;
        let on_board = |x: f32, y: f32| {
            self.scene
                .cast_ray(Vec3::new(x, y, stand.y), -n)
                .filter(|h| h.label == b.label)
                .map(|h| h.point + n * rest)
        };
        let side = self.write_side();
        let x = side_sign(side) * P.board_hand.x * s;
        let y = P.board_hand.y * s;
        let mut g = StepGoals::default();
        if activity == Activity::WriteOnBoard {
            if let Some(w) = on_board(x, y) {
                g.gaze = Some(w);
                g.hands[side] = Some((
                    HandMotion::Strokes {
                        center: w,
                        u: Vec3::X * P.board_stroke.x * s,
                        v: Vec3::Y * P.board_stroke.y * s,
                        freq: self.script.stroke_hz,
                    },
                    b.label,
                ));
            }
        } else {
            let points: Vec<Vec3> = P
                .board_points
                .iter()
                .filter_map(|&(dx, dy)| on_board(x + side_sign(side) * dx * s, y + dy * s))
                .collect();
            if !points.is_empty() {
                g.gaze = Some(points[0]);
                g.hands[side] = Some((HandMotion::Points { points, dwell: 0.7 }, b.label));
            }
        }
        g
    }

    /// Lean back until the upper back touches the backrest (or note that it cannot).
    fn lean_back(
        &self,
        plan: &mut Plan,
        adaptations: &mut Vec<String>,
        at: &Spots,
        (t0, t1): (f32, f32),
    ) {
        let back = self
            .layout
            .surface(SurfaceRole::Backrest)
            .expect("adapt keeps lean-back only with a backrest");
        let r = at.reach;
        match r.lean_to_touch(self.scene, back.label, at.lap.unwrap_or([r.hips; 2])) {
            Some(lean) => plan.lean.push(LeanGoal {
                t0,
                t1,
                blend: 0.7,
                lean: lean - r.base_lean,
                twist: 0.0,
                elbows_down: 0.0,
                hips_drop: 0.0,
                touches: Some(back.label),
            }),
            None => adaptations.push("lean_back → rest: the backrest is out of reach".into()),
        }
    }

    /// The lean (and, standing, knee bend) that brings the wrists to their goals, as a lean goal
    /// whose span the caller sets; `None` when no extra lean is needed. Armrests or a mattress
    /// out of reach turn the step into a rest (the hands stay on the thighs).
    fn lean_to_reach(
        &self,
        activity: &mut Activity,
        goals: &mut StepGoals,
        adaptations: &mut Vec<String>,
        at: &Spots,
    ) -> Result<Option<LeanGoal>, BindError> {
        let targets: Vec<(usize, Vec3)> = goals
            .hands
            .iter()
            .enumerate()
            .filter_map(|(side, g)| g.as_ref().map(|(m, _)| (side, motion_center(m))))
            .collect();
        if targets.is_empty() {
            return Ok(None);
        }
        let base = at.reach.base_lean;
        match at.reach.lean_to_reach(&targets, at.lap) {
            Some((lean, hips_drop)) => {
                Ok((lean > base + 1e-3 || hips_drop > 0.0).then_some(LeanGoal {
                    t0: 0.0,
                    t1: 0.0,
                    blend: 0.6,
                    lean: lean - base,
                    twist: 0.0,
                    elbows_down: 0.0,
                    hips_drop,
                    touches: None,
                }))
            }
            None if matches!(activity, Activity::HandsOnArmrests | Activity::HandsOnBed) => {
                adaptations.push(format!("{activity:?} → Rest: out of reach"));
                *activity = Activity::Rest;
                *goals = StepGoals::default();
                Ok(None)
            }
            None => Err(BindError::Unreachable {
                activity: *activity,
                what: "surface",
                lean: MAX_REACH_LEAN,
            }),
        }
    }

    fn write_side(&self) -> usize {
        if self.script.right_handed { 1 } else { 0 }
    }

    /// Offset of a resting wrist above a surface.
    fn rest(&self) -> f32 {
        wrist_rest(self.h)
    }
}

/// Layer one step's surface goals over each hand's earlier goals.
fn push_hand_goals(plan: &mut Plan, hands: [Option<(HandMotion, Label)>; 2], (g0, g1): (f32, f32)) {
    for (side, g) in hands.into_iter().enumerate() {
        let Some((motion, label)) = g else { continue };
        // Hand over from the previous surface goal without dipping toward the idle arm: the
        // previous goal stays fully on until this one has blended in (the later goal is
        // layered over the earlier).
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

/// The adaptation rules (docs/DATA.md "What is generated"): use what the layout has.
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
    let s = skel.scale();
    let strides: &[f32] = if stride > 0.0 { &[1.0, -1.0] } else { &[0.0] };
    yaws.iter()
        .flat_map(|&y| strides.iter().map(move |&k| (y, k)))
        .all(|(yaw, k)| {
            let rot = glam::Quat::from_rotation_y(yaw);
            let feet = [1.0f32, -1.0].map(|side| {
                let fore = side * k * stride * 0.5;
                let mut ankle = Vec3::new(at.x, 0.0, at.y)
                    + rot * Vec3::new(side * P.stance_half_width * s, 0.0, fore);
                ankle.y = P.ankle_height * s;
                FootTarget {
                    ankle,
                    yaw: yaw + side * 0.08,
                    pitch: 0.0,
                }
            });
            let t = BodyTargets {
                hips: Vec3::new(at.x, P.standing_hips * s, at.y),
                yaw,
                pelvis_pitch: 0.0,
                lean: 0.0,
                twist: 0.0,
                feet,
                hands: [HandTarget::NONE; 2],
                arm_swing: [0.0; 2],
                look_at: None,
                elbows_down: 0.0,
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
            elbows_down: 0.0,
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
