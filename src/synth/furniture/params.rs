//! The sampled dimensions of a layout (serialisable for the dataset manifest) and their
//! validation. Every length is in metres, every angle in degrees; positions follow the
//! placement convention of the module (interaction spot at the origin, facing +Z).

use super::LayoutKind;
use super::ranges::{
    BED_SEAT_HALF_WIDTH, CHAIR_DESK_GAP, LEG_ROOM_AHEAD, LEG_ROOM_CLEARANCE, LEG_ROOM_RISE,
    SEAT_TO_DESK_MIN,
};
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// All dimensions of one layout; the variant is the layout's kind.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum LayoutParams {
    Chair {
        chair: ChairParams,
    },
    ChairDesk {
        chair: ChairParams,
        desk: DeskParams,
    },
    HighChairHighDesk {
        chair: ChairParams,
        desk: DeskParams,
    },
    Desk {
        desk: DeskParams,
    },
    HighDesk {
        desk: DeskParams,
    },
    Board {
        board: BoardParams,
    },
    Bed {
        bed: BedParams,
    },
    Sofa {
        sofa: SofaParams,
    },
    Empty,
}

impl LayoutParams {
    pub fn kind(&self) -> LayoutKind {
        match self {
            LayoutParams::Chair { .. } => LayoutKind::Chair,
            LayoutParams::ChairDesk { .. } => LayoutKind::ChairDesk,
            LayoutParams::HighChairHighDesk { .. } => LayoutKind::HighChairHighDesk,
            LayoutParams::Desk { .. } => LayoutKind::Desk,
            LayoutParams::HighDesk { .. } => LayoutKind::HighDesk,
            LayoutParams::Board { .. } => LayoutKind::Board,
            LayoutParams::Bed { .. } => LayoutKind::Bed,
            LayoutParams::Sofa { .. } => LayoutKind::Sofa,
            LayoutParams::Empty => LayoutKind::Empty,
        }
    }

    /// Check every dimension and the constraints between pieces; the error names the parameter
    /// by its path in the serialised form (`chair.seat_height`, `desk.near_edge`, ...).
    pub fn validate(&self) -> Result<(), FurnitureError> {
        match self {
            LayoutParams::Chair { chair } => chair.validate(),
            LayoutParams::ChairDesk { chair, desk }
            | LayoutParams::HighChairHighDesk { chair, desk } => {
                chair.validate()?;
                desk.validate()?;
                validate_seated_desk(chair, desk)
            }
            LayoutParams::Desk { desk } | LayoutParams::HighDesk { desk } => desk.validate(),
            LayoutParams::Board { board } => board.validate(),
            LayoutParams::Bed { bed } => bed.validate(),
            LayoutParams::Sofa { sofa } => sofa.validate(),
            LayoutParams::Empty => Ok(()),
        }
    }
}

/// Which range family a chair was drawn from (informational; geometry follows the fields).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ChairClass {
    /// Seat 0.38–0.55 m.
    Standard,
    /// High chair / stool, seat 0.60–0.80 m.
    High,
}

/// What holds a seat up.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ChairBase {
    /// Four square posts under the seat corners, `inset` in from the seat edges.
    Posts { thickness: f32, inset: f32 },
    /// A central column on a round foot plate (office chair, bar stool).
    Pedestal {
        column_radius: f32,
        foot_radius: f32,
        foot_thickness: f32,
    },
}

/// A backrest panel behind the seat (−Z), leaning back by `tilt_deg`, held by two uprights.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BackrestParams {
    /// Panel length along its slope.
    pub height: f32,
    pub thickness: f32,
    /// Lean back from vertical; 0 ≤ tilt < 45.
    pub tilt_deg: f32,
    /// Gap between the seat top and the bottom of the panel.
    pub gap: f32,
}

/// Two armrest bars at ±X, outside the seat, each on a front and a rear support.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArmrestParams {
    /// Bar top above the seat top.
    pub height: f32,
    /// Bar width (X).
    pub bar_width: f32,
    /// Bar thickness (Y).
    pub bar_thickness: f32,
    /// Bar length (Z), from the seat's rear edge forward; at most the seat depth.
    pub length: f32,
}

/// A chair or stool, seat centred on the spot: seat top-centre at (0, seat_height, 0).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChairParams {
    pub class: ChairClass,
    /// Seat top above the floor.
    pub seat_height: f32,
    /// Seat extent along X.
    pub seat_width: f32,
    /// Seat extent along Z.
    pub seat_depth: f32,
    pub seat_thickness: f32,
    pub base: ChairBase,
    /// Top of the footrest (stretchers between posts, or a ring on a pedestal) above the floor.
    pub footrest_height: Option<f32>,
    pub backrest: Option<BackrestParams>,
    pub armrests: Option<ArmrestParams>,
}

/// Thickness of a footrest ring (pedestal) and the largest stretcher (posts).
pub(super) const FOOTREST_BAR: f32 = 0.02;

impl ChairParams {
    /// The largest z any part of the chair reaches (the desk must start in front of it).
    pub fn front_z(&self) -> f32 {
        let seat = self.seat_depth / 2.0;
        match self.base {
            ChairBase::Posts { .. } => seat,
            ChairBase::Pedestal { foot_radius, .. } => seat.max(foot_radius),
        }
    }

    fn validate(&self) -> Result<(), FurnitureError> {
        positive("chair.seat_height", self.seat_height)?;
        positive("chair.seat_width", self.seat_width)?;
        positive("chair.seat_depth", self.seat_depth)?;
        positive("chair.seat_thickness", self.seat_thickness)?;
        let bottom = self.seat_height - self.seat_thickness;
        if bottom <= 0.0 {
            return invalid(
                "chair.seat_thickness",
                self.seat_thickness,
                format!("must be less than chair.seat_height = {}", self.seat_height),
            );
        }
        let narrow = self.seat_width.min(self.seat_depth);
        let mut foot_top = 0.0;
        match self.base {
            ChairBase::Posts { thickness, inset } => {
                positive("chair.base.thickness", thickness)?;
                non_negative("chair.base.inset", inset)?;
                if 2.0 * (thickness + inset) >= narrow {
                    return invalid(
                        "chair.base.thickness",
                        thickness,
                        format!("two legs plus insets must fit in the seat ({narrow} m)"),
                    );
                }
            }
            ChairBase::Pedestal {
                column_radius,
                foot_radius,
                foot_thickness,
            } => {
                positive("chair.base.column_radius", column_radius)?;
                positive("chair.base.foot_radius", foot_radius)?;
                positive("chair.base.foot_thickness", foot_thickness)?;
                if 2.0 * column_radius >= narrow {
                    return invalid(
                        "chair.base.column_radius",
                        column_radius,
                        format!("the column must fit under the seat ({narrow} m)"),
                    );
                }
                if foot_radius <= column_radius {
                    return invalid(
                        "chair.base.foot_radius",
                        foot_radius,
                        format!("must exceed chair.base.column_radius = {column_radius}"),
                    );
                }
                if foot_thickness >= bottom {
                    return invalid(
                        "chair.base.foot_thickness",
                        foot_thickness,
                        format!("must be below the seat bottom at {bottom} m"),
                    );
                }
                foot_top = foot_thickness;
            }
        }
        if let Some(f) = self.footrest_height {
            positive("chair.footrest_height", f)?;
            if f - FOOTREST_BAR <= foot_top || f >= bottom - FOOTREST_BAR {
                return invalid(
                    "chair.footrest_height",
                    f,
                    format!(
                        "must lie between {} m and the seat bottom at {bottom} m",
                        foot_top + FOOTREST_BAR
                    ),
                );
            }
        }
        if let Some(b) = &self.backrest {
            positive("chair.backrest.height", b.height)?;
            positive("chair.backrest.thickness", b.thickness)?;
            non_negative("chair.backrest.gap", b.gap)?;
            angle("chair.backrest.tilt_deg", b.tilt_deg)?;
        }
        if let Some(a) = &self.armrests {
            finite("chair.armrests.height", a.height)?;
            if a.height <= 0.0 {
                return Err(FurnitureError::ArmrestBelowSeat {
                    param: "chair.armrests.height",
                    value: a.height,
                });
            }
            positive("chair.armrests.bar_width", a.bar_width)?;
            positive("chair.armrests.bar_thickness", a.bar_thickness)?;
            positive("chair.armrests.length", a.length)?;
            if a.bar_thickness >= a.height + self.seat_thickness {
                return invalid(
                    "chair.armrests.bar_thickness",
                    a.bar_thickness,
                    "the bar would reach below the seat bottom".to_string(),
                );
            }
            if a.length > self.seat_depth {
                return invalid(
                    "chair.armrests.length",
                    a.length,
                    format!("must not exceed chair.seat_depth = {}", self.seat_depth),
                );
            }
        }
        Ok(())
    }
}

/// What holds a desk top up; both leave the space under the top free for the legs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum DeskBase {
    /// Four square legs at the corners, `inset` in from the top's edges.
    Legs { thickness: f32, inset: f32 },
    /// Two side panels plus a short back panel under the far edge.
    Panels { thickness: f32 },
}

/// A desk in front of the spot: top from z = near_edge to near_edge + depth, centred on x = 0.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DeskParams {
    /// Top surface above the floor.
    pub top_height: f32,
    /// Along X.
    pub width: f32,
    /// Along Z.
    pub depth: f32,
    pub top_thickness: f32,
    /// z of the edge nearest the spot.
    pub near_edge: f32,
    pub base: DeskBase,
}

impl DeskParams {
    fn validate(&self) -> Result<(), FurnitureError> {
        positive("desk.top_height", self.top_height)?;
        positive("desk.width", self.width)?;
        positive("desk.depth", self.depth)?;
        positive("desk.top_thickness", self.top_thickness)?;
        finite("desk.near_edge", self.near_edge)?;
        if self.top_thickness >= self.top_height {
            return invalid(
                "desk.top_thickness",
                self.top_thickness,
                format!("must be less than desk.top_height = {}", self.top_height),
            );
        }
        match self.base {
            DeskBase::Legs { thickness, inset } => {
                positive("desk.base.thickness", thickness)?;
                non_negative("desk.base.inset", inset)?;
                let narrow = self.width.min(self.depth);
                if 2.0 * (thickness + inset) >= narrow {
                    return invalid(
                        "desk.base.thickness",
                        thickness,
                        format!("two legs plus insets must fit under the top ({narrow} m)"),
                    );
                }
            }
            DeskBase::Panels { thickness } => {
                positive("desk.base.thickness", thickness)?;
                if 2.0 * thickness >= self.width || 2.0 * thickness >= self.depth {
                    return invalid(
                        "desk.base.thickness",
                        thickness,
                        "the panels must fit under the top".to_string(),
                    );
                }
            }
        }
        Ok(())
    }

    /// The desk top as an axis-aligned box (min, max).
    pub(super) fn top_box(&self) -> (Vec3, Vec3) {
        (
            Vec3::new(
                -self.width / 2.0,
                self.top_height - self.top_thickness,
                self.near_edge,
            ),
            Vec3::new(
                self.width / 2.0,
                self.top_height,
                self.near_edge + self.depth,
            ),
        )
    }
}

/// Where the thighs of a character seated on `chair` are (the leg-room probe).
pub fn leg_room_probe(chair: &ChairParams) -> Vec3 {
    Vec3::new(0.0, chair.seat_height + LEG_ROOM_RISE, LEG_ROOM_AHEAD)
}

/// Distance from the leg-room probe to the desk top.
pub(super) fn leg_room(chair: &ChairParams, desk: &DeskParams) -> f32 {
    let p = leg_room_probe(chair);
    let (lo, hi) = desk.top_box();
    (lo - p).max(p - hi).max(Vec3::ZERO).length()
}

fn validate_seated_desk(chair: &ChairParams, desk: &DeskParams) -> Result<(), FurnitureError> {
    if desk.top_height < chair.seat_height + SEAT_TO_DESK_MIN {
        return Err(FurnitureError::SeatAboveDesk {
            seat_height: chair.seat_height,
            desk_top: desk.top_height,
            min_gap: SEAT_TO_DESK_MIN,
        });
    }
    let front = chair.front_z() + CHAIR_DESK_GAP;
    if desk.near_edge < front {
        return invalid(
            "desk.near_edge",
            desk.near_edge,
            format!("the chair reaches z = {front} m (with the gap kept to the desk)"),
        );
    }
    let room = leg_room(chair, desk);
    if room < LEG_ROOM_CLEARANCE {
        return invalid(
            "desk.near_edge",
            desk.near_edge,
            format!(
                "the desk top is {room:.3} m from a seated character's thighs; \
                 {LEG_ROOM_CLEARANCE} m is needed"
            ),
        );
    }
    Ok(())
}

/// A bed: the spot is on its long front edge (along X); the bed extends toward −Z.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BedParams {
    /// Mattress top above the floor.
    pub mattress_top: f32,
    /// Along X.
    pub length: f32,
    /// Along Z (from the front edge toward −Z).
    pub width: f32,
    pub mattress_thickness: f32,
    /// Legs under the frame; 0 puts the frame on the floor.
    pub leg_height: f32,
    /// z of the mattress's front edge (the spot is this far in from it).
    pub edge_setback: f32,
    /// x of the bed's centre.
    pub offset_x: f32,
    /// Headboard top above the mattress top, at the −X end.
    pub headboard_height: Option<f32>,
}

impl BedParams {
    fn validate(&self) -> Result<(), FurnitureError> {
        positive("bed.mattress_top", self.mattress_top)?;
        positive("bed.length", self.length)?;
        positive("bed.width", self.width)?;
        positive("bed.mattress_thickness", self.mattress_thickness)?;
        non_negative("bed.leg_height", self.leg_height)?;
        positive("bed.edge_setback", self.edge_setback)?;
        finite("bed.offset_x", self.offset_x)?;
        let frame_top = self.mattress_top - self.mattress_thickness;
        if frame_top <= 0.0 {
            return invalid(
                "bed.mattress_thickness",
                self.mattress_thickness,
                format!("must be less than bed.mattress_top = {}", self.mattress_top),
            );
        }
        if self.leg_height > frame_top - 0.02 {
            return invalid(
                "bed.leg_height",
                self.leg_height,
                format!("leaves no frame under the mattress (frame top at {frame_top} m)"),
            );
        }
        if 2.0 * self.edge_setback > self.width {
            return invalid(
                "bed.edge_setback",
                self.edge_setback,
                format!("must be at most half of bed.width = {}", self.width),
            );
        }
        if self.offset_x.abs() + BED_SEAT_HALF_WIDTH > self.length / 2.0 {
            return invalid(
                "bed.offset_x",
                self.offset_x,
                format!("the spot must be on the bed (bed.length = {})", self.length),
            );
        }
        if let Some(h) = self.headboard_height {
            positive("bed.headboard_height", h)?;
        }
        Ok(())
    }
}

/// A sofa: `cushion_count` seat cushions between two arms, the spot on cushion `sit_index`
/// (counted from −X), `sit_setback` in front of the back cushions.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SofaParams {
    /// Seat cushion top above the floor.
    pub seat_height: f32,
    /// From the back cushions' face to the front edge.
    pub seat_depth: f32,
    pub cushion_count: u32,
    /// Per cushion, along X.
    pub cushion_width: f32,
    pub cushion_thickness: f32,
    pub sit_index: u32,
    /// Spot distance in front of the back cushions' face.
    pub sit_setback: f32,
    /// Back top above the seat top.
    pub back_height: f32,
    /// Back frame plus back cushion (half each), along Z.
    pub back_thickness: f32,
    pub back_tilt_deg: f32,
    /// Arm top above the seat top.
    pub arm_height: f32,
    pub arm_width: f32,
    pub leg_height: f32,
}

/// Most seat cushions a sofa may have.
const SOFA_MAX_CUSHIONS: u32 = 8;
/// How far the back cushions stop below the back frame's top.
pub(super) const SOFA_BACK_CUSHION_DROP: f32 = 0.03;

impl SofaParams {
    /// Length of a back cushion along its slope.
    pub(super) fn back_cushion_length(&self) -> f32 {
        (self.back_height - SOFA_BACK_CUSHION_DROP) / self.back_tilt_deg.to_radians().cos()
    }

    fn validate(&self) -> Result<(), FurnitureError> {
        positive("sofa.seat_height", self.seat_height)?;
        positive("sofa.seat_depth", self.seat_depth)?;
        positive("sofa.cushion_width", self.cushion_width)?;
        positive("sofa.cushion_thickness", self.cushion_thickness)?;
        positive("sofa.sit_setback", self.sit_setback)?;
        positive("sofa.back_thickness", self.back_thickness)?;
        angle("sofa.back_tilt_deg", self.back_tilt_deg)?;
        finite("sofa.arm_height", self.arm_height)?;
        if self.arm_height <= 0.0 {
            return Err(FurnitureError::ArmrestBelowSeat {
                param: "sofa.arm_height",
                value: self.arm_height,
            });
        }
        positive("sofa.arm_width", self.arm_width)?;
        non_negative("sofa.leg_height", self.leg_height)?;
        if !(1..=SOFA_MAX_CUSHIONS).contains(&self.cushion_count) {
            return invalid(
                "sofa.cushion_count",
                self.cushion_count as f32,
                format!("must be 1 to {SOFA_MAX_CUSHIONS}"),
            );
        }
        if self.sit_index >= self.cushion_count {
            return invalid(
                "sofa.sit_index",
                self.sit_index as f32,
                format!(
                    "must be less than sofa.cushion_count = {}",
                    self.cushion_count
                ),
            );
        }
        if self.sit_setback >= self.seat_depth {
            return invalid(
                "sofa.sit_setback",
                self.sit_setback,
                format!("must be less than sofa.seat_depth = {}", self.seat_depth),
            );
        }
        if self.seat_height - self.cushion_thickness - self.leg_height < 0.02 {
            return invalid(
                "sofa.cushion_thickness",
                self.cushion_thickness,
                "cushion and legs leave no base under the seat".to_string(),
            );
        }
        positive("sofa.back_height", self.back_height)?;
        if self.back_height <= SOFA_BACK_CUSHION_DROP {
            return invalid(
                "sofa.back_height",
                self.back_height,
                format!("must exceed {SOFA_BACK_CUSHION_DROP} m to hold a back cushion"),
            );
        }
        let lean = self.back_cushion_length() * self.back_tilt_deg.to_radians().sin();
        if lean > self.back_thickness / 2.0 {
            return invalid(
                "sofa.back_tilt_deg",
                self.back_tilt_deg,
                "the back cushions would lean out through the back frame".to_string(),
            );
        }
        Ok(())
    }
}

/// How a whiteboard is held up.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum BoardMount {
    /// Two square posts beside the frame, each on a foot along Z.
    Stand {
        post_thickness: f32,
        foot_length: f32,
    },
    /// A wall slab right behind the board, labelled `board` like the board itself.
    Wall {
        /// How far the wall reaches past the frame on each side.
        margin: f32,
        height: f32,
        thickness: f32,
    },
}

/// A whiteboard facing the spot: writing face in the plane z = distance, facing −Z.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoardParams {
    /// z of the writing face.
    pub distance: f32,
    /// Writing face along X.
    pub width: f32,
    /// Bottom edge of the writing face above the floor.
    pub bottom: f32,
    /// Top edge of the writing face above the floor.
    pub top: f32,
    pub thickness: f32,
    /// Frame around the writing face.
    pub frame_width: f32,
    /// A marker tray under the face.
    pub tray: bool,
    pub mount: BoardMount,
}

/// Depth (toward the character) and height of the marker tray.
pub(super) const TRAY_DEPTH: f32 = 0.07;
pub(super) const TRAY_HEIGHT: f32 = 0.02;

impl BoardParams {
    fn validate(&self) -> Result<(), FurnitureError> {
        positive("board.distance", self.distance)?;
        positive("board.width", self.width)?;
        positive("board.bottom", self.bottom)?;
        positive("board.top", self.top)?;
        positive("board.thickness", self.thickness)?;
        positive("board.frame_width", self.frame_width)?;
        if self.bottom >= self.top {
            return Err(FurnitureError::BoardBottomAboveTop {
                bottom: self.bottom,
                top: self.top,
            });
        }
        if self.bottom - self.frame_width - TRAY_HEIGHT <= 0.0 {
            return invalid(
                "board.bottom",
                self.bottom,
                "the frame and tray would reach below the floor".to_string(),
            );
        }
        if self.tray && self.distance <= TRAY_DEPTH {
            return invalid(
                "board.distance",
                self.distance,
                format!("the tray ({TRAY_DEPTH} m deep) would reach behind the spot"),
            );
        }
        match self.mount {
            BoardMount::Stand {
                post_thickness,
                foot_length,
            } => {
                positive("board.mount.post_thickness", post_thickness)?;
                positive("board.mount.foot_length", foot_length)?;
            }
            BoardMount::Wall {
                margin,
                height,
                thickness,
            } => {
                non_negative("board.mount.margin", margin)?;
                positive("board.mount.thickness", thickness)?;
                finite("board.mount.height", height)?;
                if height < self.top + self.frame_width {
                    return invalid(
                        "board.mount.height",
                        height,
                        format!(
                            "the wall must reach the top of the frame at {} m",
                            self.top + self.frame_width
                        ),
                    );
                }
            }
        }
        Ok(())
    }
}

/// Why a set of furniture parameters is impossible. Every variant names the parameter at fault
/// by its path in the serialised [`LayoutParams`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FurnitureError {
    #[error("{param} = {value}: not a finite number")]
    NotFinite { param: &'static str, value: f32 },
    #[error("{param} = {value} m: must be greater than zero")]
    NotPositive { param: &'static str, value: f32 },
    #[error("{param} = {value} m: must not be negative")]
    Negative { param: &'static str, value: f32 },
    #[error(
        "desk.top_height = {desk_top} m: must be at least {min_gap} m above chair.seat_height = {seat_height} m"
    )]
    SeatAboveDesk {
        seat_height: f32,
        desk_top: f32,
        min_gap: f32,
    },
    #[error("{param} = {value} m: the armrest top must be above the seat")]
    ArmrestBelowSeat { param: &'static str, value: f32 },
    #[error("board.bottom = {bottom} m: must be below board.top = {top} m")]
    BoardBottomAboveTop { bottom: f32, top: f32 },
    #[error("{param} = {value}: {reason}")]
    Invalid {
        param: &'static str,
        value: f32,
        reason: String,
    },
}

impl FurnitureError {
    /// The parameter at fault, as a path into the serialised [`LayoutParams`].
    pub fn param(&self) -> &'static str {
        match self {
            FurnitureError::NotFinite { param, .. }
            | FurnitureError::NotPositive { param, .. }
            | FurnitureError::Negative { param, .. }
            | FurnitureError::ArmrestBelowSeat { param, .. }
            | FurnitureError::Invalid { param, .. } => param,
            FurnitureError::SeatAboveDesk { .. } => "desk.top_height",
            FurnitureError::BoardBottomAboveTop { .. } => "board.bottom",
        }
    }
}

fn finite(param: &'static str, value: f32) -> Result<(), FurnitureError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(FurnitureError::NotFinite { param, value })
    }
}

fn positive(param: &'static str, value: f32) -> Result<(), FurnitureError> {
    finite(param, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(FurnitureError::NotPositive { param, value })
    }
}

fn non_negative(param: &'static str, value: f32) -> Result<(), FurnitureError> {
    finite(param, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(FurnitureError::Negative { param, value })
    }
}

fn angle(param: &'static str, value: f32) -> Result<(), FurnitureError> {
    finite(param, value)?;
    if (0.0..45.0).contains(&value) {
        Ok(())
    } else {
        invalid(
            param,
            value,
            "must be at least 0° and below 45°".to_string(),
        )
    }
}

fn invalid(param: &'static str, value: f32, reason: String) -> Result<(), FurnitureError> {
    Err(FurnitureError::Invalid {
        param,
        value,
        reason,
    })
}
