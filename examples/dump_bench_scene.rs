//! Write the benchmark scene and its rays for the Embree comparison (`bench/embree_rays.py`).
//!
//! ```text
//! cargo run --release --example dump_bench_scene -- OUT.obj RAYS.json [TRIANGLES]
//! ```
//!
//! OUT.obj holds the chair+desk fixture (`scene::fixtures::chair_desk`, default 30 000 triangles)
//! in world space plus a 400 m ground quad at y = 0 (two triangles standing in for the ground
//! plane, so both sides hit the same surfaces). RAYS.json holds, for each root of
//! `fixtures::BENCH_ROOTS`, the 540 InterFaceRays in world space (origins, unit directions,
//! built exactly as `InterFaceRays::sense_into` builds them) and this crate's hit points in world space
//! (`null` for a miss), for checking agreement.

use anyhow::{Context, Result};
use interfacerays::scene::{Scene, SceneLimits, fixtures};
use interfacerays::sensing::rays::LOCAL_RAYS;
use interfacerays::sensing::root::Root;
use serde_json::json;
use std::fmt::Write as _;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (obj_path, rays_path) = match &args[..] {
        [o, r, ..] => (o.clone(), r.clone()),
        _ => anyhow::bail!("usage: dump_bench_scene OUT.obj RAYS.json [TRIANGLES]"),
    };
    let target: usize = match args.get(2) {
        Some(n) => n.parse().context("TRIANGLES must be a number")?,
        None => 30_000,
    };
    let scene = Scene::build(
        "fixture",
        fixtures::chair_desk(target),
        &SceneLimits::default(),
    )?;

    let mut obj = String::new();
    writeln!(
        obj,
        "# interfacerays chair_desk({target}): {} furniture triangles + 2 ground",
        scene.stats().triangles
    )?;
    let mut n = 0u32;
    let mut current = None;
    for ([a, b, c], label) in scene.triangles() {
        if current != Some(label) {
            writeln!(obj, "g {label}")?;
            current = Some(label);
        }
        for v in [a, b, c] {
            writeln!(obj, "v {} {} {}", v.x, v.y, v.z)?;
        }
        writeln!(obj, "f {} {} {}", n + 1, n + 2, n + 3)?;
        n += 3;
    }
    writeln!(obj, "g ground")?;
    for (x, z) in [
        (-200.0, -200.0),
        (200.0, -200.0),
        (200.0, 200.0),
        (-200.0, 200.0),
    ] {
        writeln!(obj, "v {x} 0 {z}")?;
    }
    writeln!(obj, "f {} {} {}", n + 1, n + 3, n + 2)?;
    writeln!(obj, "f {} {} {}", n + 1, n + 4, n + 3)?;
    std::fs::write(&obj_path, obj).with_context(|| format!("writing {obj_path}"))?;

    let mut roots = Vec::new();
    for &(x, z, yaw) in &fixtures::BENCH_ROOTS {
        let root = Root::new(x, z, yaw);
        let rot = root.rotation();
        let mut origins = Vec::new();
        let mut dirs = Vec::new();
        let mut hits = Vec::new();
        for ray in LOCAL_RAYS.iter() {
            let o = root.position + rot * ray.origin;
            let d = rot * ray.dir;
            origins.push(o.to_array());
            dirs.push(d.to_array());
            hits.push(scene.cast_ray(o, d).map(|h| h.point.to_array()));
        }
        roots.push(json!({
            "x": x, "z": z, "yaw": yaw,
            "origins": origins, "directions": dirs, "rust_hits": hits,
        }));
    }
    let doc = json!({
        "triangles": scene.stats().triangles,
        "scene_id": scene.id().to_string(),
        "roots": roots,
    });
    std::fs::write(&rays_path, serde_json::to_string(&doc)?)
        .with_context(|| format!("writing {rays_path}"))?;
    eprintln!(
        "wrote {obj_path} ({} triangles + 2 ground) and {rays_path} ({} roots × 540 rays)",
        scene.stats().triangles,
        fixtures::BENCH_ROOTS.len()
    );
    Ok(())
}
