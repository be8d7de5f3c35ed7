use super::*;
use glam::{Affine3A, Quat, vec3};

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
