//! Performance style (docs/DATA.md "Variety"): how a performer carries themselves on top of a
//! script's activities — trunk lean from slouched to elbows on the knees, crossed or tucked
//! legs, clasped or holding hands, a turn to one side, asymmetric arms, and the walk. The
//! default style is the script average every clip had before styles existed, and binds to the
//! same plan bit for bit; `sample_style` draws the others from its own RNG stream.

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

/// What a varied clip shows while seated (or standing) at rest. Each is one style's main trait;
/// the walk varies in every style.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum StyleKind {
    /// The script average: upright, hands on the thighs, feet below the knees.
    #[default]
    Neutral,
    /// Slouched back, the pelvis rolled under.
    Slouched,
    /// Leaning forward, the hands near the knees.
    Forward,
    /// Leaning far forward, the elbows on the knees, the hands clasped in front of them.
    ElbowsOnKnees,
    /// One ankle crossed over the other, lifted off the floor.
    CrossedLegs,
    /// Both feet pulled back under the seat.
    TuckedFeet,
    /// The hands clasped together on the lap.
    Clasped,
    /// One hand holds something (a phone, a cup) in front of the chest; the eyes on it.
    Holding,
    /// The trunk and head turned to one side.
    Turned,
    /// One hand on the thigh, the other on the seat beside the hip.
    Asymmetric,
}

impl StyleKind {
    /// Every varied kind (not `Neutral`), in the order `sample_style` draws from.
    pub const VARIED: [StyleKind; 9] = [
        StyleKind::Slouched,
        StyleKind::Forward,
        StyleKind::ElbowsOnKnees,
        StyleKind::CrossedLegs,
        StyleKind::TuckedFeet,
        StyleKind::Clasped,
        StyleKind::Holding,
        StyleKind::Turned,
        StyleKind::Asymmetric,
    ];

    pub fn name(self) -> &'static str {
        match self {
            StyleKind::Neutral => "neutral",
            StyleKind::Slouched => "slouched",
            StyleKind::Forward => "forward",
            StyleKind::ElbowsOnKnees => "elbows_on_knees",
            StyleKind::CrossedLegs => "crossed_legs",
            StyleKind::TuckedFeet => "tucked_feet",
            StyleKind::Clasped => "clasped",
            StyleKind::Holding => "holding",
            StyleKind::Turned => "turned",
            StyleKind::Asymmetric => "asymmetric",
        }
    }

    /// Whether the kind needs a seat (the rest need only the body).
    pub fn seated_only(self) -> bool {
        !matches!(
            self,
            StyleKind::Neutral | StyleKind::Holding | StyleKind::Turned
        )
    }
}

/// How the walk differs from the average (multipliers are 1 and offsets 0 by default).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GaitStyle {
    /// Walking speed, m/s, replacing the script's (`None`: the script's own).
    pub speed: Option<f32>,
    /// Steps per second × this (longer, slower strides below 1).
    pub cadence: f32,
    /// Arm swing amplitude × this.
    pub arm_swing: f32,
    /// Extra forward trunk lean at full walking speed, radians (a hunched walk).
    pub lean: f32,
}

impl Default for GaitStyle {
    fn default() -> GaitStyle {
        GaitStyle {
            speed: None,
            cadence: 1.0,
            arm_swing: 1.0,
            lean: 0.0,
        }
    }
}

/// A performance style. `Style::default()` is the script average.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Style {
    pub kind: StyleKind,
    /// Extra seated trunk lean at rest, radians (negative: back).
    pub lean: f32,
    /// Trunk turn at rest, radians (positive: toward +X, the body's left).
    pub turn: f32,
    /// Which side does the one-sided things (the crossing leg, the holding hand): 0 left,
    /// 1 right.
    pub side: usize,
    pub gait: GaitStyle,
}

impl Style {
    pub fn is_default(&self) -> bool {
        *self == Style::default()
    }
}

/// Ranges the style draws from, radians and m/s. Chosen so the sampled poses span the lean of
/// seated people (measured at rest on 53 varied pairs, docs/DATA.md "Variety": slouched 6–9°
/// back of upright, forward 15–24°, elbows on the knees 49–54°) and every kind passes
/// `synth::check` within the attempt budget.
pub const SLOUCH_LEAN: (f32, f32) = (-0.30, -0.15);
pub const FORWARD_LEAN: (f32, f32) = (0.25, 0.45);
pub const ELBOWS_LEAN: (f32, f32) = (0.95, 1.1);
pub const TURN: (f32, f32) = (0.35, 0.65);
/// Walking speed: a stroll to a brisk walk (the scripts' own range is 0.9–1.35 m/s).
pub const WALK_SPEED: (f32, f32) = (0.6, 1.7);
pub const CADENCE: (f32, f32) = (0.85, 1.15);
pub const ARM_SWING: (f32, f32) = (0.3, 1.7);
pub const WALK_LEAN: (f32, f32) = (-0.02, 0.15);

/// Draw a style: one kind uniformly among those the layout allows (`seated`: it has a seat),
/// its parameters, and a walk.
pub fn sample_style(seated: bool, rng: &mut impl Rng) -> Style {
    let kinds: Vec<StyleKind> = StyleKind::VARIED
        .into_iter()
        .filter(|k| seated || !k.seated_only())
        .collect();
    let kind = kinds[rng.random_range(0..kinds.len())];
    style_of(kind, rng)
}

/// Draw the parameters of a style of `kind`, and a walk.
pub fn style_of(kind: StyleKind, rng: &mut impl Rng) -> Style {
    let mut range = |(lo, hi): (f32, f32)| rng.random_range(lo..hi);
    let lean = match kind {
        StyleKind::Slouched => range(SLOUCH_LEAN),
        StyleKind::Forward => range(FORWARD_LEAN),
        StyleKind::ElbowsOnKnees => range(ELBOWS_LEAN),
        _ => 0.0,
    };
    let turn = match kind {
        StyleKind::Turned => range(TURN),
        _ => 0.0,
    };
    let gait = GaitStyle {
        speed: Some(range(WALK_SPEED)),
        cadence: range(CADENCE),
        arm_swing: range(ARM_SWING),
        lean: range(WALK_LEAN),
    };
    let side = usize::from(rng.random_bool(0.5));
    Style {
        kind,
        lean,
        turn: if side == 0 { turn } else { -turn },
        side,
        gait,
    }
}

/// Signed trunk lean of a pose, degrees: the angle of Neck − Hips from vertical, negative when
/// the neck is behind the hips along the root's facing (slouched back).
pub fn signed_lean(g: &crate::skeleton::GlobalPose) -> f32 {
    use crate::skeleton::Joint;
    let d = g.position(Joint::Neck) - g.position(Joint::Hips);
    let fwd = crate::sensing::root::Root::from_pose(g).dir_to_world(glam::Vec3::Z);
    let ahead = d.dot(fwd);
    let up = d.y;
    ahead.atan2(up).to_degrees()
}

#[cfg(test)]
mod tests;
