//! Body proportions the script binder places the body with, for a 1.8 m body (the canonical
//! skeleton's height); `bind` multiplies each by `height / 1.8`. They were chosen on the
//! canonical skeleton so the contact spheres sit as docs/DATA.md describes (a resting hand
//! overlaps its surface by ~1.2 cm, feet are flat at the rest pose's ankle height) and every
//! clip passes `synth::check`.

use glam::{Vec2, Vec3};

/// Metres for a 1.8 m body unless marked otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyProportions {
    /// Hips height standing: slightly below the rest pose's, so the knees keep a little bend.
    pub standing_hips: f32,
    /// Ankle distance from the pelvis line standing (the gait's stance half-width).
    pub stance_half_width: f32,
    /// Ankle height of a flat foot (the rest pose's).
    pub ankle_height: f32,
    /// Stand spot in front of a desk one stands at: this far back from its near edge.
    pub desk_stand_back: f32,
    /// Stand spot in front of a board: this far from its face.
    pub board_stand_back: f32,
    /// Before sitting at a desk, the stand spot keeps this far behind the desk's near edge.
    pub desk_knee_room: f32,
    /// Feet apart fore and aft when checking the last metres of a path (one stride).
    pub path_stride: f32,
    /// A wrist resting on the thigh: (sideways, up, forward) from the seated hips.
    pub lap_wrist: Vec3,
    /// Hip joint from the seated hips centre: (sideways, down).
    pub hip_joint: Vec2,
    /// Toe (ToeBase) from the ankle of a flat foot.
    pub toe: Vec3,
    /// Seated feet: the floor spot search starts this far forward of the hips, in these steps.
    pub floor_foot_start: f32,
    pub floor_foot_step: f32,
    /// Seated feet: where the foot goes when no spot ahead of the knee is clear.
    pub floor_foot_fallback: f32,
    /// A footrest is looked for below the thigh: (down, forward) from the hips.
    pub footrest_probe: Vec2,
    /// Ankle height above a footrest.
    pub footrest_ankle: f32,
    /// Hands on a desk: wrist sideways from the middle, (resting, writing).
    pub desk_hand_x: (f32, f32),
    /// Hands on a desk: wrist in from the near edge, (resting, writing).
    pub desk_hand_in: (f32, f32),
    /// Writing strokes on a desk: half extents across and along.
    pub desk_stroke: Vec2,
    /// Hands on a mattress: (sideways, forward) from the hips.
    pub bed_hand: Vec2,
    /// Writing or pointing at a board: wrist (sideways, height).
    pub board_hand: Vec2,
    /// Writing strokes on a board: half extents across and up.
    pub board_stroke: Vec2,
    /// Pointing at a board: the points visited, (sideways outward, up) from the writing spot.
    pub board_points: [(f32, f32); 3],
}

/// The canonical proportions (1.8 m body).
pub const PROPORTIONS: BodyProportions = BodyProportions {
    standing_hips: 0.93,
    stance_half_width: 0.1,
    ankle_height: 0.08,
    desk_stand_back: 0.25,
    board_stand_back: 0.38,
    desk_knee_room: 0.04,
    path_stride: 0.25,
    lap_wrist: Vec3::new(0.11, 0.10, 0.27),
    hip_joint: Vec2::new(0.09, 0.05),
    toe: Vec3::new(0.0, -0.06, 0.13),
    floor_foot_start: 0.32,
    floor_foot_step: 0.02,
    floor_foot_fallback: 0.36,
    footrest_probe: Vec2::new(0.25, 0.22),
    footrest_ankle: 0.085,
    desk_hand_x: (0.18, 0.1),
    desk_hand_in: (0.08, 0.1),
    desk_stroke: Vec2::new(0.035, 0.02),
    bed_hand: Vec2::new(0.3, 0.1),
    board_hand: Vec2::new(0.12, 1.35),
    board_stroke: Vec2::new(0.05, 0.03),
    board_points: [(0.0, 0.1), (0.15, -0.05), (-0.1, -0.1)],
};

/// Seated trunk posture, radians: the trunk leans forward a little and the pelvis rolls back
/// (sitting on the sit bones).
pub const SEATED_LEAN: f32 = 0.08;
pub const SEATED_PELVIS_PITCH: f32 = -0.08;

/// Seated hips on the seat, metres (not scaled: seats are furniture sizes): at a desk people sit
/// toward the front, `DESK_SEAT_FRONT` in from the front edge but at most `DESK_SEAT_MAX`
/// forward of the middle; elsewhere `SEAT_BACK` behind the middle.
pub const DESK_SEAT_FRONT: f32 = 0.1;
pub const DESK_SEAT_MAX: f32 = 0.12;
pub const SEAT_BACK: f32 = 0.02;

/// Wrist and foot spots of the performance styles (docs/DATA.md "Variety"), for a 1.8 m body:
/// (sideways, up, forward) from the hips, the sideways part mirrored per side. Chosen on the
/// canonical skeleton by eye on the contact sheet (docs/synth-variety.png) and so that the
/// elbow joint lands within 10 cm of the knee joint for `elbows_on_knees` (8 cm measured by
/// `style::tests`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StylePoses {
    /// Hands clasped on the lap (the wrists almost touch).
    pub clasped: Vec3,
    /// Leaning forward: the hands slide along the thighs toward the knees.
    pub forward: Vec3,
    /// Elbows on the knees: the wrists in front of the knees, together.
    pub elbows_on_knees: Vec3,
    /// Holding something in front of the chest.
    pub holding: Vec3,
    /// A hand on the seat beside the thigh: (sideways, forward) from the hips; tried inward in
    /// 1.5 cm steps (narrow seats).
    pub seat_hand: Vec2,
    /// The crossing ankle: sideways past the body's middle (toward the other leg), up off the
    /// floor, and forward of the other foot.
    pub crossed_ankle: Vec3,
    /// Tucked feet: the ankles are tried from this far forward of the hips on, in steps of
    /// `floor_foot_step`, and tucked only if at least `tuck_min` behind the floor spot.
    pub tuck_start: f32,
    pub tuck_min: f32,
    /// Tucked ankles are raised (heels up, the toe spheres still on the floor), so the toes
    /// clear the floor while the feet move back (no foot sliding).
    pub tuck_ankle: f32,
    /// Turned: the eyes go to a point this far away and up from the hips, and turn this many
    /// times as far as the trunk.
    pub turned_gaze: Vec2,
    pub turned_gaze_gain: f32,
}

pub const STYLE_POSES: StylePoses = StylePoses {
    clasped: Vec3::new(0.035, 0.12, 0.30),
    forward: Vec3::new(0.12, 0.10, 0.40),
    elbows_on_knees: Vec3::new(0.06, 0.08, 0.66),
    holding: Vec3::new(0.06, 0.40, 0.32),
    seat_hand: Vec2::new(0.21, 0.16),
    crossed_ankle: Vec3::new(0.03, 0.20, 0.05),
    tuck_start: 0.08,
    tuck_min: 0.12,
    tuck_ankle: 0.11,
    turned_gaze: Vec2::new(1.5, 0.55),
    turned_gaze_gain: 1.8,
};
