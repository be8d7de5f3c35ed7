use super::*;
use glam::{Affine3A, Quat, vec3};
use obvhs::triangle::Triangle;

fn box_scene() -> Scene {
    // A 1 m cube, top at y = 1, centred at z = 3.
    let m = Mesh::cuboid(
        "desk",
        Label::Desk,
        vec3(-0.5, 0.0, 2.5),
        vec3(0.5, 1.0, 3.5),
    );
    Scene::build("test", vec![m], &SceneLimits::default()).unwrap()
}

#[test]
fn ray_hits_box_at_known_distance() {
    let s = box_scene();
    let h = s
        .cast_ray(vec3(0.0, 0.5, 0.0), vec3(0.0, 0.0, 1.0))
        .unwrap();
    assert!((h.t - 2.5).abs() < 1e-5, "t = {}", h.t);
    assert_eq!(h.label, Label::Desk);
    // From above onto the top face.
    let h = s
        .cast_ray(vec3(0.1, 100.0, 3.0), vec3(0.0, -1.0, 0.0))
        .unwrap();
    assert!((h.point.y - 1.0).abs() < 1e-4);
    assert_eq!(h.label, Label::Desk);
}

#[test]
fn ground_and_misses() {
    let s = box_scene();
    let h = s
        .cast_ray(vec3(5.0, 100.0, 0.0), vec3(0.0, -1.0, 0.0))
        .unwrap();
    assert_eq!(h.label, Label::Ground);
    assert!(h.point.y.abs() < 1e-5);
    assert!(
        s.cast_ray(vec3(0.0, 0.5, 0.0), vec3(0.0, 0.0, -1.0))
            .is_none()
    );
    assert!(
        s.cast_ray(vec3(0.0, 2.0, 0.0), vec3(0.0, 1.0, 0.0))
            .is_none()
    );
}

#[test]
fn closest_point_prefers_nearest_surface() {
    let s = box_scene();
    // 0.05 above the top face: desk, not ground.
    let c = s.closest_point(vec3(0.0, 1.05, 3.0), 0.1).unwrap();
    assert_eq!(c.label, Label::Desk);
    assert!((c.distance - 0.05).abs() < 1e-5);
    // Near the floor far from the box: ground.
    let c = s.closest_point(vec3(3.0, 0.05, 0.0), 0.1).unwrap();
    assert_eq!(c.label, Label::Ground);
    // Nothing within reach.
    assert!(s.closest_point(vec3(3.0, 1.0, 0.0), 0.1).is_none());
    assert!(s.sphere_contact(vec3(0.0, 1.2, 3.0), 0.15).is_none());
    assert!(s.sphere_contact(vec3(0.0, 1.1, 3.0), 0.15).is_some());
}

#[test]
fn closest_labelled_point_skips_other_labels() {
    // A board face (z = 1) right behind a nearer desk top.
    let desk = Mesh::cuboid(
        "desk",
        Label::Desk,
        vec3(-0.5, 0.0, 0.2),
        vec3(0.5, 0.75, 0.8),
    );
    let board = Mesh::cuboid(
        "board",
        Label::Board,
        vec3(-0.5, 0.9, 1.0),
        vec3(0.5, 1.8, 1.02),
    );
    let s = Scene::build("test", vec![desk, board], &SceneLimits::default()).unwrap();
    let hand = vec3(0.0, 0.8, 0.5);
    assert_eq!(
        s.closest_furniture_point(hand, 1.0).unwrap().label,
        Label::Desk
    );
    let b = s.closest_labelled_point(hand, Label::Board, 1.0).unwrap();
    assert_eq!(b.label, Label::Board);
    assert!(
        (b.point - vec3(0.0, 0.9, 1.0)).length() < 1e-5,
        "{}",
        b.point
    );
    assert!(s.closest_labelled_point(hand, Label::Board, 0.5).is_none());
    assert!(s.closest_labelled_point(hand, Label::Bed, 10.0).is_none());
}

#[test]
fn transforms_are_applied() {
    let m = Mesh::cuboid(
        "chair",
        Label::Chair,
        vec3(-0.2, 0.0, -0.2),
        vec3(0.2, 0.45, 0.2),
    )
    .with_transform(Affine3A::from_rotation_translation(
        Quat::from_rotation_y(0.3),
        vec3(2.0, 0.0, 0.0),
    ));
    let s = Scene::build("t", vec![m], &SceneLimits::default()).unwrap();
    let h = s
        .cast_ray(vec3(2.0, 10.0, 0.0), vec3(0.0, -1.0, 0.0))
        .unwrap();
    assert_eq!(h.label, Label::Chair);
    assert!((h.point.y - 0.45).abs() < 1e-5);
}

#[test]
fn id_ignores_order_and_start_vertex() {
    let a = Mesh::cuboid("a", Label::Chair, vec3(0., 0., 0.), vec3(1., 1., 1.));
    let b = Mesh::cuboid("b", Label::Desk, vec3(2., 0., 0.), vec3(3., 1., 1.));
    let s1 = Scene::build("1", vec![a.clone(), b.clone()], &SceneLimits::default()).unwrap();
    let mut a2 = a.clone();
    a2.triangles.reverse();
    for t in &mut a2.triangles {
        t.rotate_left(1);
    }
    let s2 = Scene::build("2", vec![b.clone(), a2], &SceneLimits::default()).unwrap();
    assert_eq!(s1.id(), s2.id());
    // A label change is a different scene.
    let mut a3 = a.clone();
    a3.label = Label::Bed;
    let s3 = Scene::build("3", vec![a3, b], &SceneLimits::default()).unwrap();
    assert_ne!(s1.id(), s3.id());
    assert!(SceneId::parse(s1.id().as_str()).is_some());
    assert!(SceneId::parse("xyz").is_none());
}

#[test]
fn bad_meshes_are_named_errors() {
    let lim = SceneLimits::default();
    let mut m = Mesh::cuboid("seat", Label::Chair, vec3(0., 0., 0.), vec3(1., 1., 1.));
    m.positions[3].y = f32::NAN;
    let e = Scene::build("f.glb", vec![m], &lim)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("f.glb") && e.contains("'seat'") && e.contains("vertex 3"),
        "{e}"
    );

    let mut m = Mesh::cuboid("seat", Label::Chair, vec3(0., 0., 0.), vec3(1., 1., 1.));
    m.triangles[5][1] = 99;
    let e = Scene::build("f.glb", vec![m], &lim)
        .unwrap_err()
        .to_string();
    assert!(e.contains("triangle 5"), "{e}");

    let e = Scene::build("f.glb", vec![Mesh::new("void", Label::Desk)], &lim).unwrap_err();
    assert!(matches!(e, SceneError::EmptyMesh { .. }), "{e}");

    let m = Mesh::cuboid("x", Label::Null, vec3(0., 0., 0.), vec3(1., 1., 1.));
    assert!(matches!(
        Scene::build("f", vec![m], &lim),
        Err(SceneError::NullLabel { .. })
    ));

    let m = Mesh::cuboid("x", Label::Desk, vec3(0., 0., 0.), vec3(1., 1., 1.));
    let small = SceneLimits {
        max_triangles: 11,
        ..lim
    };
    assert!(matches!(
        Scene::build("f", vec![m], &small),
        Err(SceneError::TooManyTriangles { .. })
    ));
}

#[test]
fn degenerate_triangles_are_skipped_and_counted() {
    let mut m = Mesh::cuboid("desk", Label::Desk, vec3(0., 0., 0.), vec3(1., 1., 1.));
    m.triangles.push([0, 0, 1]);
    m.positions.push(vec3(0.5, 0.5, 0.5));
    m.triangles.push([0, 8, 7]); // collinear: 0, centre, far corner
    let s = Scene::build("f", vec![m], &SceneLimits::default()).unwrap();
    assert_eq!(s.stats().degenerate_skipped, 2);
    assert_eq!(s.stats().triangles, 12);
}

#[test]
fn empty_scene_is_ground_only() {
    let s = Scene::empty();
    assert_eq!(
        s.cast_ray(vec3(0., 100., 0.), vec3(0., -1., 0.))
            .unwrap()
            .label,
        Label::Ground
    );
    assert!(s.cast_ray(vec3(0., 1., 0.), vec3(1., 0., 0.)).is_none());
    assert!(s.bounds().is_none());
}

/// As many triangles as the mesh has vertices, over random vertex triples (a deterministic
/// LCG from `seed`): degenerate ones included, as real soups have them.
pub(crate) fn push_random_triangles(m: &mut Mesh, seed: u64) {
    let n = m.positions.len() as u64;
    let mut s = seed;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 33) % n) as u32
    };
    for _ in 0..n {
        m.triangles.push([next(), next(), next()]);
    }
}

mod properties {
    use super::*;
    use proptest::prelude::*;

    fn arb_label() -> impl Strategy<Value = Label> {
        prop_oneof![
            Just(Label::Chair),
            Just(Label::Desk),
            Just(Label::Bed),
            Just(Label::Board)
        ]
    }

    fn arb_mesh() -> impl Strategy<Value = Mesh> {
        (
            arb_label(),
            prop::collection::vec(prop::array::uniform3(-2.0f32..2.0), 3..24),
            any::<u64>(),
        )
            .prop_map(|(label, pts, seed)| {
                let mut m = Mesh::new("m", label);
                m.positions = pts
                    .into_iter()
                    .map(|p| Vec3::from_array(p) + Vec3::Y * 2.0)
                    .collect();
                push_random_triangles(&mut m, seed);
                m
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// Every reported hit lies on a triangle of the label it reports, and is the nearest hit.
        #[test]
        fn hits_lie_on_triangles_of_their_label(
            meshes in prop::collection::vec(arb_mesh(), 1..4),
            origin in prop::array::uniform3(-3.0f32..3.0),
            dirs in prop::collection::vec(prop::array::uniform3(-1.0f32..1.0), 16),
        ) {
            let Ok(scene) = Scene::build("prop", meshes, &SceneLimits::default()) else {
                // Every triangle was degenerate: an empty mesh list is not what this tests.
                return Ok(());
            };
            let origin = Vec3::from_array(origin) + Vec3::Y * 2.0;
            let tris: Vec<([Vec3; 3], Label)> = scene.triangles().collect();
            for d in dirs {
                let Some(dir) = Vec3::from_array(d).try_normalize() else { continue };
                // Brute force over all triangles with the same intersection test.
                let ray = obvhs::ray::Ray::new_inf(origin.into(), dir.into());
                let nearest = tris
                    .iter()
                    .map(|(t, _)| Triangle { v0: t[0].into(), v1: t[1].into(), v2: t[2].into() }.intersect(&ray))
                    .fold(f32::INFINITY, f32::min);
                let Some(hit) = scene.cast_ray(origin, dir) else {
                    prop_assert!(nearest.is_infinite(), "missed a triangle at t = {}", nearest);
                    continue;
                };
                if hit.label == Label::Ground {
                    prop_assert!(hit.point.y.abs() < 1e-4);
                    prop_assert!(nearest >= hit.t - 1e-4, "ground reported behind a triangle");
                    continue;
                }
                let on_tri = tris.iter().any(|(t, l)| {
                    let q = geom::closest_point_on_triangle(hit.point.into(), t[0].into(), t[1].into(), t[2].into());
                    *l == hit.label && (Vec3::from(q) - hit.point).length() < 1e-3
                });
                prop_assert!(on_tri, "hit {:?} not on a {:?} triangle", hit.point, hit.label);
                prop_assert!((nearest - hit.t).abs() < 1e-4, "nearest {} vs {}", nearest, hit.t);
            }
        }
    }
}
