//! Plausibility limits on motion input, one check for every interface (gRPC frames and
//! skeletons, REST clips): positions finite and inside a world bound, rotations finite
//! quaternions of norm 1 within a tolerance. Finite but absurd values (a hips at 1e30 m) would
//! otherwise be accepted and carried by an autoregressive session into every later frame.

use crate::skeleton::Pose;
use glam::{Quat, Vec3};

/// Default world bound: ±1 km from the origin on every axis, far beyond any room.
pub const DEFAULT_WORLD_BOUND: f32 = 1000.0;
/// A rotation's quaternion norm may differ from 1 by this much and is normalised; beyond it
/// the values are not a rotation (Euler angles, an uninitialised buffer). Float rounding of a
/// unit quaternion in any engine stays below 1e-6.
pub const QUAT_NORM_TOLERANCE: f32 = 0.1;

/// Why a value is refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LimitError {
    #[error("position {0} is not finite (NaN or Inf)")]
    NonFinitePosition(Vec3),
    #[error("position {position} is outside the world bound of ±{bound} m on each axis")]
    OutsideWorld { position: Vec3, bound: f32 },
    #[error("rotation {0} is not finite (NaN or Inf)")]
    NonFiniteRotation(Quat),
    #[error(
        "rotation {rotation} has norm {norm}: a rotation quaternion's norm must be 1 ± {QUAT_NORM_TOLERANCE}"
    )]
    NotUnit { rotation: Quat, norm: f32 },
    #[error("world bound must be finite and positive, got {0}")]
    Bound(f32),
}

/// A pose of a clip outside the limits: which frame and which part.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("frame {frame}: `{field}`: {error}")]
pub struct PoseLimitError {
    pub frame: usize,
    /// `hips` or `rotations[j]` (canonical joint order).
    pub field: String,
    pub error: LimitError,
}

/// The limits a server applies (`serve --world-bound`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionLimits {
    world_bound: f32,
}

impl Default for MotionLimits {
    fn default() -> Self {
        MotionLimits {
            world_bound: DEFAULT_WORLD_BOUND,
        }
    }
}

impl MotionLimits {
    /// Positions within ±`world_bound` metres.
    pub fn new(world_bound: f32) -> Result<MotionLimits, LimitError> {
        if !(world_bound.is_finite() && world_bound > 0.0) {
            return Err(LimitError::Bound(world_bound));
        }
        Ok(MotionLimits { world_bound })
    }

    pub fn world_bound(&self) -> f32 {
        self.world_bound
    }

    /// A position (metres, server frame) inside the bound.
    pub fn position(&self, p: Vec3) -> Result<Vec3, LimitError> {
        if !p.is_finite() {
            return Err(LimitError::NonFinitePosition(p));
        }
        if p.abs().max_element() > self.world_bound {
            return Err(LimitError::OutsideWorld {
                position: p,
                bound: self.world_bound,
            });
        }
        Ok(p)
    }

    /// A rotation within the norm tolerance, normalised.
    pub fn rotation(&self, q: Quat) -> Result<Quat, LimitError> {
        if !q.is_finite() {
            return Err(LimitError::NonFiniteRotation(q));
        }
        let norm = q.length();
        if (norm - 1.0).abs() > QUAT_NORM_TOLERANCE {
            return Err(LimitError::NotUnit { rotation: q, norm });
        }
        Ok(q / norm)
    }

    /// Every pose's hips inside the bound and rotations finite (poses hold unit quaternions).
    pub fn poses(&self, poses: &[Pose]) -> Result<(), PoseLimitError> {
        for (frame, p) in poses.iter().enumerate() {
            let at = |field: String, error| PoseLimitError {
                frame,
                field,
                error,
            };
            self.position(p.hips).map_err(|e| at("hips".into(), e))?;
            for (j, &q) in p.rotations.iter().enumerate() {
                self.rotation(q)
                    .map_err(|e| at(format!("rotations[{j}]"), e))?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_inside_the_bound_rotations_near_unit() {
        let l = MotionLimits::default();
        assert!(l.position(Vec3::new(999.0, -999.0, 0.5)).is_ok());
        assert!(matches!(
            l.position(Vec3::new(1e30, 0.0, 0.0)),
            Err(LimitError::OutsideWorld { .. })
        ));
        assert!(matches!(
            l.position(Vec3::new(0.0, f32::NAN, 0.0)),
            Err(LimitError::NonFinitePosition(_))
        ));
        let q = l.rotation(Quat::from_xyzw(0.0, 0.0, 0.0, 1.05)).unwrap();
        assert!((q.length() - 1.0).abs() < 1e-6);
        assert!(matches!(
            l.rotation(Quat::from_xyzw(0.0, 0.0, 0.0, 2.0)),
            Err(LimitError::NotUnit { .. })
        ));
        assert!(l.rotation(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)).is_err());
        assert!(MotionLimits::new(0.0).is_err());
        assert!(MotionLimits::new(f32::INFINITY).is_err());
    }

    #[test]
    fn clip_errors_name_the_frame_and_part() {
        let l = MotionLimits::new(10.0).unwrap();
        let mut poses = vec![Pose::rest(Vec3::Y); 3];
        assert!(l.poses(&poses).is_ok());
        poses[2].hips.x = 11.0;
        let e = l.poses(&poses).unwrap_err();
        assert_eq!((e.frame, e.field.as_str()), (2, "hips"));
    }
}
