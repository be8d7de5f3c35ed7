//! Hand targets from InterFaceRays correspondences (paper Eq. 12).
//!
//! For the label a hand touches in the source, the source and target ray points with that label
//! (after remapping, the target's label) at the same ray index are correspondences cp^src_j,
//! cp^tar_j. Nearer correspondences weigh more: with d_j = ‖hand − cp^src_j‖, m = mean(d),
//! dmin = min(d), r_j = 1 − (d_j − dmin)/(m − dmin) for dmin < d_j < m, else 0, normalised to sum 1.
//! Target hand = Σ r_j (hand − cp^src_j + cp^tar_j): the hand keeps its offset from the surface
//! points near it, carried over to where those points are in the target.

use crate::scene::{Label, Scene};
use crate::sensing::rays::{InterFaceRays, RAY_COUNT};
use crate::sensing::root::Root;
use glam::Vec3;

/// Correspondences farther than this from the hand are ignored: a hand on an armrest should follow
/// the armrest, not the seat 0.5 m away that has the same label.
pub const CORRESPONDENCE_RADIUS: f32 = 0.6;

/// The hand's target in world space, or `None` when no ray index sees `source_label` in the
/// source and `target_label` in the target within [`CORRESPONDENCE_RADIUS`] of the hand.
/// `scratch` is reused between calls (no allocation once grown).
#[allow(clippy::too_many_arguments)]
pub fn hand_target(
    hand: Vec3,
    source: &InterFaceRays,
    target: &InterFaceRays,
    root: &Root,
    source_label: Label,
    target_label: Label,
    radius: f32,
    scratch: &mut Vec<(f32, Vec3)>,
) -> Option<Vec3> {
    scratch.clear();
    for i in 0..RAY_COUNT {
        if source.labels[i] != source_label || target.labels[i] != target_label {
            continue;
        }
        let src = root.to_world(source.points[i]);
        let d = hand.distance(src);
        if d <= radius {
            let tar = root.to_world(target.points[i]);
            scratch.push((d, tar - src));
        }
    }
    eq12(scratch).map(|shift| hand + shift)
}

/// The hand's target when its surface changes kind (a remapped label: desk → board), where
/// Eq. 12 has nothing to pair: the same ray index does not see a desk top in one scene and a
/// board face in the other. The nearest point of the target's `label` surface within
/// [`CORRESPONDENCE_RADIUS`] of the hand, moved back toward the hand by `offset` (the hand's own
/// gap to the surface it touched in the source), so it touches the new surface as it did the old.
pub fn nearest_surface_target(
    hand: Vec3,
    target: &Scene,
    label: Label,
    offset: f32,
    radius: f32,
) -> Option<Vec3> {
    let q = target.closest_labelled_point(hand, label, radius)?;
    Some(q.point + (hand - q.point).normalize_or_zero() * offset)
}

/// A contact point lies on a top face (a desk top, an armrest, a seat) when a ray straight down
/// from this far above it meets the same surface again within [`TOP_FACE_TOLERANCE`]; on a
/// board's face or a desk's front edge it meets something lower, or nothing.
pub const TOP_FACE_PROBE: f32 = 0.05;
/// See [`TOP_FACE_PROBE`]: 1 cm, a mesh's own bevels and sensing noise.
pub const TOP_FACE_TOLERANCE: f32 = 0.01;

/// The faithful hand target on a surface of the same kind: the hand stays where the performer
/// put it, moved only up or down to the target's surface of `label` straight under the same
/// spot (a lower desk keeps the hand's place on the desk; the arm absorbs the height). `None`
/// when the source contact is not on a top face within `radius` of the hand, or the target has
/// no such surface under that spot within `radius` of its height: Eq. 12 answers then (a desk
/// moved away).
pub fn same_place_target(
    hand: Vec3,
    source: &Scene,
    target: &Scene,
    label: Label,
    radius: f32,
) -> Option<Vec3> {
    let down = Vec3::NEG_Y;
    let a = source.closest_labelled_point(hand, label, radius)?.point;
    let top = source.cast_ray(a + Vec3::Y * TOP_FACE_PROBE, down)?;
    if top.label != label || (top.point.y - a.y).abs() > TOP_FACE_TOLERANCE {
        return None;
    }
    let b = target.cast_ray(a + Vec3::Y * radius, down)?;
    let dy = b.point.y - a.y;
    if b.label != label || dy.abs() > radius {
        return None;
    }
    // The surface straight under the spot must be the target's nearest of that kind: a chair
    // whose armrest moved sideways has its seat under the old armrest spot, and the hand
    // belongs on the armrest.
    let nearest = target.closest_labelled_point(a, label, radius)?;
    (nearest.distance >= dy.abs() - TOP_FACE_TOLERANCE).then_some(hand + Vec3::Y * dy)
}

/// Σ r_j (cp^tar_j − cp^src_j) from (d_j, cp^tar_j − cp^src_j) pairs.
pub fn eq12(pairs: &[(f32, Vec3)]) -> Option<Vec3> {
    let (first, _) = *pairs.first()?;
    let (mut dmin, mut sum) = (first, 0.0);
    for &(d, _) in pairs {
        dmin = dmin.min(d);
        sum += d;
    }
    let m = sum / pairs.len() as f32;
    let mut total = 0.0;
    let mut acc = Vec3::ZERO;
    if m - dmin > 1e-6 {
        for &(d, shift) in pairs {
            // Eq. 12's open interval leaves the nearest point itself at 0; ties at dmin get the
            // full weight instead so a single nearest correspondence still counts.
            let r = if d <= dmin + 1e-6 {
                1.0
            } else if d < m {
                1.0 - (d - dmin) / (m - dmin)
            } else {
                0.0
            };
            total += r;
            acc += shift * r;
        }
    }
    if total <= 0.0 {
        // All correspondences equally far: plain mean.
        let n = pairs.len() as f32;
        return Some(pairs.iter().map(|p| p.1).sum::<Vec3>() / n);
    }
    Some(acc / total)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensing::rays::MISS_POINT;

    /// [`hand_target`] at the default root and correspondence radius.
    fn target(
        hand: Vec3,
        src: &InterFaceRays,
        tar: &InterFaceRays,
        from: Label,
        to: Label,
    ) -> Option<Vec3> {
        let root = Root::default();
        hand_target(
            hand,
            src,
            tar,
            &root,
            from,
            to,
            CORRESPONDENCE_RADIUS,
            &mut Vec::new(),
        )
    }

    fn rays(points: &[(usize, Vec3, Label)]) -> InterFaceRays {
        let mut r = InterFaceRays {
            points: [MISS_POINT; RAY_COUNT],
            labels: [Label::Null; RAY_COUNT],
        };
        for &(i, p, l) in points {
            r.points[i] = p;
            r.labels[i] = l;
        }
        r
    }

    #[test]
    fn a_hand_moved_to_a_surface_of_another_kind_keeps_its_gap() {
        use crate::scene::{Mesh, SceneLimits};
        let board = Mesh::cuboid(
            "board",
            Label::Board,
            Vec3::new(-0.5, 0.9, 1.0),
            Vec3::new(0.5, 1.8, 1.02),
        );
        let scene = Scene::build("board", vec![board], &SceneLimits::default()).unwrap();
        // A hand writing 3 cm above a desk top, 0.4 m in front of the board face.
        let hand = Vec3::new(0.1, 1.2, 0.6);
        let t = nearest_surface_target(hand, &scene, Label::Board, 0.03, CORRESPONDENCE_RADIUS)
            .unwrap();
        assert!((t - Vec3::new(0.1, 1.2, 0.97)).length() < 1e-5, "{t}");
        // Out of reach, or no such surface: no target.
        let far = Vec3::new(0.1, 1.2, 1.0 - CORRESPONDENCE_RADIUS - 0.05);
        assert!(
            nearest_surface_target(far, &scene, Label::Board, 0.03, CORRESPONDENCE_RADIUS)
                .is_none()
        );
        assert!(
            nearest_surface_target(hand, &scene, Label::Desk, 0.03, CORRESPONDENCE_RADIUS)
                .is_none()
        );
    }

    #[test]
    fn a_raised_desk_raises_the_hand_by_the_same_amount() {
        let pts: Vec<_> = (0..5)
            .map(|i| (i, Vec3::new(0.1 * i as f32, 0.75, 0.5), Label::Desk))
            .collect();
        let up: Vec<_> = pts
            .iter()
            .map(|&(i, p, l)| (i, p + Vec3::Y * 0.2, l))
            .collect();
        let hand = Vec3::new(0.12, 0.78, 0.5);
        let t = target(hand, &rays(&pts), &rays(&up), Label::Desk, Label::Desk).unwrap();
        assert!((t - (hand + Vec3::Y * 0.2)).length() < 1e-5, "{t}");
    }

    #[test]
    fn nearer_correspondences_dominate() {
        // d = 0.1 (shift +x), 0.3 (shift +z), 0.5 (shift −x): m = 0.3, so only the nearest counts.
        let pairs = [(0.1, Vec3::X), (0.3, Vec3::Z), (0.5, -Vec3::X)];
        assert_eq!(eq12(&pairs), Some(Vec3::X));
        let pairs = [(0.1, Vec3::X), (0.2, Vec3::Z), (0.6, -Vec3::X)];
        // m = 0.3: r = 1, 0.5, 0 → (X + 0.5 Z)/1.5
        let t = eq12(&pairs).unwrap();
        assert!((t - (Vec3::X + Vec3::Z * 0.5) / 1.5).length() < 1e-5);
    }

    #[test]
    fn remapped_labels_pair_desk_with_board_and_nothing_else() {
        let src = rays(&[(3, Vec3::new(0.0, 0.75, 0.4), Label::Desk)]);
        let tar = rays(&[(3, Vec3::new(0.0, 1.2, 0.6), Label::Board)]);
        let hand = Vec3::new(0.0, 0.8, 0.4);
        assert!(target(hand, &src, &tar, Label::Desk, Label::Desk).is_none());
        let t = target(hand, &src, &tar, Label::Desk, Label::Board).unwrap();
        assert!((t - Vec3::new(0.0, 1.25, 0.6)).length() < 1e-5);
    }

    #[test]
    fn nothing_near_the_hand_gives_no_target() {
        let src = rays(&[(0, Vec3::new(2.0, 0.75, 0.0), Label::Desk)]);
        assert!(target(Vec3::ZERO, &src, &src, Label::Desk, Label::Desk).is_none());
        assert!(eq12(&[]).is_none());
    }

    fn scene(meshes: Vec<crate::scene::Mesh>) -> Scene {
        Scene::build("t", meshes, &crate::scene::SceneLimits::default()).unwrap()
    }

    fn desk(top: f32, z: (f32, f32)) -> crate::scene::Mesh {
        crate::scene::Mesh::cuboid(
            "desk",
            Label::Desk,
            Vec3::new(-0.6, top - 0.04, z.0),
            Vec3::new(0.6, top, z.1),
        )
    }

    #[test]
    fn a_hand_keeps_its_place_on_a_lower_desk_and_lets_go_of_a_moved_one() {
        let hand = Vec3::new(0.1, 0.78, 0.45);
        let src = scene(vec![desk(0.75, (0.3, 0.9))]);
        let r = CORRESPONDENCE_RADIUS;
        // The same desk: the hand stays exactly where it is.
        assert_eq!(
            same_place_target(hand, &src, &src, Label::Desk, r),
            Some(hand)
        );
        // 12 cm lower, same place: straight down by 12 cm.
        let lower = scene(vec![desk(0.63, (0.3, 0.9))]);
        let t = same_place_target(hand, &src, &lower, Label::Desk, r).unwrap();
        assert!((t - (hand - Vec3::Y * 0.12)).length() < 1e-4, "{t}");
        // Moved 40 cm away: nothing under the hand's place, Eq. 12 answers.
        let away = scene(vec![desk(0.75, (0.7, 1.3))]);
        assert_eq!(same_place_target(hand, &src, &away, Label::Desk, r), None);
        // A board's face is no top face: the rule does not apply.
        let board = crate::scene::Mesh::cuboid(
            "board",
            Label::Board,
            Vec3::new(-0.6, 0.5, 0.5),
            Vec3::new(0.6, 1.8, 0.52),
        );
        let b = scene(vec![board]);
        let at = Vec3::new(0.0, 1.2, 0.48);
        assert_eq!(same_place_target(at, &b, &b, Label::Board, r), None);
    }

    #[test]
    fn a_hand_on_an_armrest_that_moved_sideways_is_left_to_eq12() {
        use crate::scene::Mesh;
        let (r, chair) = (CORRESPONDENCE_RADIUS, Label::Chair);
        let seat = || {
            Mesh::cuboid(
                "seat",
                chair,
                Vec3::new(-0.25, 0.40, -0.25),
                Vec3::new(0.25, 0.45, 0.25),
            )
        };
        let armrest = |x: f32| {
            Mesh::cuboid(
                "arm",
                chair,
                Vec3::new(x - 0.03, 0.62, -0.2),
                Vec3::new(x + 0.03, 0.65, 0.2),
            )
        };
        let hand = Vec3::new(0.22, 0.70, 0.0);
        let src = scene(vec![seat(), armrest(0.22)]);
        // The same armrest 3 cm lower: straight down.
        let lower = scene(vec![
            seat(),
            Mesh::cuboid(
                "arm",
                chair,
                Vec3::new(0.19, 0.59, -0.2),
                Vec3::new(0.25, 0.62, 0.2),
            ),
        ]);
        let t = same_place_target(hand, &src, &lower, chair, r).unwrap();
        assert!((t - (hand - Vec3::Y * 0.03)).length() < 1e-4, "{t}");
        // The armrest 10 cm farther out: the seat is under the old spot, 20 cm down, but the
        // armrest is nearer; the hand is not sent down onto the seat.
        let wider = scene(vec![seat(), armrest(0.32)]);
        assert_eq!(same_place_target(hand, &src, &wider, chair, r), None);
    }
}
