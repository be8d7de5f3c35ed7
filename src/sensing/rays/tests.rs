use super::*;
use crate::scene::{Mesh, SceneLimits};
use glam::vec3;
use std::f32::consts::FRAC_PI_2;

#[test]
fn pattern_layout() {
    assert_eq!(RAY_COUNT, 540);
    assert_eq!(VERTICAL_RAYS, 140);
    let r = &*LOCAL_RAYS;
    // Direction 0 is forward (+Z); radius index 6 is 1 m.
    assert!((r[vertical_index(0, 6)].origin - vec3(0.0, 100.0, 1.0)).length() < 1e-5);
    assert!((r[vertical_index(0, 0)].origin.z - 1.0 / 7.0).abs() < 1e-6);
    // Direction 5 is 90°: +X.
    assert!((r[horizontal_index(5, 0)].dir - vec3(1.0, 0.0, 0.0)).length() < 1e-6);
    assert!((r[horizontal_index(0, 19)].origin.y - 2.5).abs() < 1e-6);
    assert!((r[horizontal_index(0, 0)].origin.y - 0.125).abs() < 1e-6);
    assert_eq!(horizontal_index(19, 19), 539);
}

#[test]
fn empty_scene_ground_below_nothing_around() {
    let rays = InterFaceRays::sense(&Scene::empty(), &Root::new(3.0, -2.0, 0.7));
    for i in 0..VERTICAL_RAYS {
        assert_eq!(rays.labels[i], Label::Ground);
        assert!(rays.points[i].y.abs() < 1e-4);
        assert!((rays.points[i] - LOCAL_RAYS[i].origin.with_y(0.0)).length() < 1e-4);
    }
    for i in VERTICAL_RAYS..RAY_COUNT {
        assert_eq!(rays.labels[i], Label::Null);
        assert_eq!(rays.points[i], MISS_POINT);
    }
}

fn seat_scene() -> Scene {
    // A 0.45 m seat, 1.2 m wide, under the root (covers the whole 1 m vertical disc).
    let seat = Mesh::cuboid(
        "chair",
        Label::Chair,
        vec3(-1.2, 0.0, -1.2),
        vec3(1.2, 0.45, 1.2),
    );
    Scene::build("t", vec![seat], &SceneLimits::default()).unwrap()
}

#[test]
fn seat_under_root_gives_vertical_hits_at_seat_height() {
    let rays = InterFaceRays::sense(&seat_scene(), &Root::default());
    for i in 0..VERTICAL_RAYS {
        assert_eq!(rays.labels[i], Label::Chair, "ray {i}");
        assert!(
            (rays.points[i].y - 0.45).abs() < 1e-5,
            "ray {i}: {}",
            rays.points[i]
        );
    }
    // Horizontal rays start inside the box up to 0.45 m; above it they miss.
    for d in 0..DIRECTIONS {
        for k in 0..HEIGHTS {
            let i = horizontal_index(d, k);
            let y = LOCAL_RAYS[i].origin.y;
            assert_eq!(rays.is_hit(i), y < 0.45, "ray {i} at y {y}");
        }
    }
}

#[test]
fn ray_hits_box_wall_at_known_distance() {
    // A board 2 m ahead: face at z = 2.
    let board = Mesh::cuboid(
        "board",
        Label::Board,
        vec3(-1.0, 0.0, 2.0),
        vec3(1.0, 2.0, 2.05),
    );
    let scene = Scene::build("t", vec![board], &SceneLimits::default()).unwrap();
    let rays = InterFaceRays::sense(&scene, &Root::default());
    let i = horizontal_index(0, 7);
    assert_eq!(rays.labels[i], Label::Board);
    assert!(
        (rays.points[i] - vec3(0.0, 1.0, 2.0)).length() < 1e-5,
        "{}",
        rays.points[i]
    );
    // Behind the character: nothing.
    assert!(!rays.is_hit(horizontal_index(10, 7)));
}

#[test]
fn yawing_the_root_rotates_the_pattern() {
    // The same board, now to the world +X; a root turned to face +X sees it straight ahead.
    let board = Mesh::cuboid(
        "board",
        Label::Board,
        vec3(2.0, 0.0, -1.0),
        vec3(2.05, 2.0, 1.0),
    );
    let scene = Scene::build("t", vec![board], &SceneLimits::default()).unwrap();
    let turned = InterFaceRays::sense(&scene, &Root::new(0.0, 0.0, FRAC_PI_2));
    let i = horizontal_index(0, 7);
    assert_eq!(turned.labels[i], Label::Board);
    assert!((turned.points[i] - vec3(0.0, 1.0, 2.0)).length() < 1e-5);
    // And the unturned root sees it on direction 5 (90°), in its own frame at +X.
    let straight = InterFaceRays::sense(&scene, &Root::default());
    let j = horizontal_index(5, 7);
    assert_eq!(straight.labels[j], Label::Board);
    assert!((straight.points[j] - vec3(2.0, 1.0, 0.0)).length() < 1e-5);
    // Root-frame results are invariant under moving the scene and root together.
    let moved = Mesh::cuboid(
        "board",
        Label::Board,
        vec3(2.0, 0.0, -1.0),
        vec3(2.05, 2.0, 1.0),
    )
    .with_transform(glam::Affine3A::from_translation(vec3(5.0, 0.0, 5.0)));
    let moved = Scene::build("t", vec![moved], &SceneLimits::default()).unwrap();
    let m = InterFaceRays::sense(&moved, &Root::new(5.0, 5.0, FRAC_PI_2));
    for k in 0..RAY_COUNT {
        assert_eq!(m.labels[k], turned.labels[k]);
        assert!((m.points[k] - turned.points[k]).length() < 1e-4);
    }
}
