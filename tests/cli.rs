//! The real `interfacerays` binary: `rays` and `render` on built-in scenes and on scene files
//! written here (OBJ by hand, GLB through the exporter), and how bad input is refused.

use interfacerays::scene::{Label, Mesh, export};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_interfacerays"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Run, expect success, return stdout as JSON.
fn json(args: &[&str]) -> Value {
    let o = bin(args);
    assert!(o.status.success(), "{args:?} failed: {}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("stdout is one JSON object")
}

/// Run, expect failure, return stderr.
fn fails(args: &[&str]) -> String {
    let o = bin(args);
    assert!(!o.status.success(), "{args:?} should fail");
    assert!(
        o.stdout.is_empty(),
        "{args:?} printed output before failing"
    );
    stderr(&o)
}

/// An OBJ box: group `name`, corners `min`, `max` (file units), 12 triangles.
fn obj_box(name: &str, min: [f32; 3], max: [f32; 3]) -> String {
    let mut s = format!("# test box\ng {name}\n");
    for i in 0..8 {
        let c = |axis: usize| {
            if i >> axis & 1 == 0 {
                min[axis]
            } else {
                max[axis]
            }
        };
        s += &format!("v {} {} {}\n", c(0), c(1), c(2));
    }
    // Corner i has bit0 = x, bit1 = y, bit2 = z (1-based in OBJ).
    for [a, b, c, d] in interfacerays::scene::mesh::BOX_FACES {
        s += &format!("f {} {} {}\n", a + 1, b + 1, c + 1);
        s += &format!("f {} {} {}\n", a + 1, c + 1, d + 1);
    }
    s
}

fn write(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> String {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path.display().to_string()
}

/// A seat box 0.5 × 0.5 m, top at 0.45 m, centred on the origin, labelled by its group name.
fn seat_obj(dir: &Path) -> String {
    write(
        dir,
        "seat.obj",
        obj_box("chair", [-0.25, 0.4, -0.25], [0.25, 0.45, 0.25]),
    )
}

fn ray(v: &Value, i: usize) -> &Value {
    &v["rays"][i]
}

fn point(v: &Value, i: usize) -> [f64; 3] {
    let p = ray(v, i)["point"].as_array().unwrap();
    [0, 1, 2].map(|k| p[k].as_f64().unwrap())
}

/// `render` a scene (plus `extra` flags) to a small PNG at `png` and check it was written.
fn render_ok(png: &Path, scene: &str, extra: &[&str]) {
    let mut args = vec![
        "render",
        "--scene",
        scene,
        "--size",
        "120",
        "--out",
        png.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = bin(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_png(png);
}

fn assert_png(path: &Path) {
    let bytes = std::fs::read(path).expect("the picture was written");
    assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "not a PNG");
}

#[test]
fn rays_on_the_empty_scene() {
    let v = json(&[
        "rays",
        "--scene",
        "builtin:empty",
        "--root",
        "0,0,0",
        "--json",
    ]);
    assert_eq!(v["layout_version"], 1);
    assert_eq!(v["scene_id"].as_str().unwrap().len(), 64);
    assert_eq!(v["root"]["yaw_deg"], 0.0);
    let rays = v["rays"].as_array().unwrap();
    assert_eq!(rays.len(), 540);
    assert!(v.get("iiw").is_none() && v.get("contacts").is_none());
    for (i, r) in rays.iter().enumerate() {
        assert_eq!(r["index"], i);
        let p = point(&v, i);
        if i < 140 {
            assert_eq!(r["kind"], "vertical");
            assert_eq!(r["label"], "ground", "ray {i}");
            assert!(p[1].abs() < 1e-5, "ray {i} hits the ground at y = {}", p[1]);
            let radius = r["radius_or_height"].as_f64().unwrap();
            assert!(((p[0] * p[0] + p[2] * p[2]).sqrt() - radius).abs() < 1e-4);
            assert_eq!(r["dir"], i / 7);
        } else {
            assert_eq!(r["kind"], "horizontal");
            assert_eq!(r["label"], "null", "ray {i}");
            assert_eq!(p, [10.0; 3], "ray {i}");
            assert_eq!(r["dir"], (i - 140) / 20);
        }
    }
    // Direction 0 is the root's forward (+Z); a turned root reports in its own frame.
    assert!(point(&v, 6)[2] > 0.99);
    let turned = json(&[
        "rays",
        "--scene",
        "builtin:empty",
        "--root",
        "3,-2,90",
        "--json",
    ]);
    for k in 0..3 {
        assert!((point(&turned, 6)[k] - point(&v, 6)[k]).abs() < 1e-5);
    }
    assert_eq!(turned["root"]["x"], 3.0);
    assert_eq!(turned["root"]["z"], -2.0);
}

#[test]
fn rays_with_a_pose_add_contacts_iiw_and_key_pose() {
    let pose = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/pose-seated.json");
    for pose in [pose, "builtin:seated"] {
        let v = json(&[
            "rays",
            "--scene",
            "builtin:chair_desk",
            "--pose",
            pose,
            "--json",
        ]);
        let c = &v["contacts"];
        assert_eq!(c["effectors"][0], "base");
        assert_eq!(c["body"].as_array().unwrap().len(), 6);
        assert_eq!(c["furniture"][0], "chair", "{pose}");
        assert_eq!(c["furniture"][2], "desk", "{pose}");
        let iiw = v["iiw"].as_array().unwrap();
        assert_eq!(iiw.len(), 540);
        assert!(iiw.iter().all(|row| row.as_array().unwrap().len() == 6));
        let key = v["key_pose"].as_array().unwrap();
        assert_eq!(key.len(), 15);
        assert!(key.iter().all(|row| row.as_array().unwrap().len() == 9));
        // The root came from the pose: the pelvis sits above the root-frame origin.
        assert!(key[0][0].as_f64().unwrap().abs() < 1e-5);
        assert!(key[0][2].as_f64().unwrap().abs() < 1e-5);
        assert_eq!(v["height"].as_f64().unwrap() as f32, 1.8);
    }
    let o = bin(&[
        "rays",
        "--scene",
        "builtin:chair_desk",
        "--pose",
        "builtin:seated",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("contacts: base=chair"), "{text}");
    assert!(text.contains("top IIW rays"), "{text}");
}

#[test]
fn obj_file_loads_in_rays_and_render() {
    let dir = tempfile::tempdir().unwrap();
    let obj = seat_obj(dir.path());
    let v = json(&["rays", "--scene", &obj, "--root", "0,0,0", "--json"]);
    for d in 0..20 {
        // The innermost vertical ray (r = 1/7 m) of every direction lands on the seat.
        let i = d * 7;
        assert_eq!(ray(&v, i)["label"], "chair", "ray {i}");
        assert!((point(&v, i)[1] - 0.45).abs() < 1e-5, "ray {i}");
        assert_eq!(ray(&v, i + 6)["label"], "ground", "ray {}", i + 6);
    }
    render_ok(
        &dir.path().join("seat.png"),
        &obj,
        &["--pose", "builtin:standing"],
    );
}

#[test]
fn glb_file_loads_in_rays_and_render() {
    let dir = tempfile::tempdir().unwrap();
    let desk = Mesh::cuboid(
        "top",
        Label::Desk,
        glam::vec3(-0.6, 0.72, 0.3),
        glam::vec3(0.6, 0.75, 1.0),
    );
    let glb = write(
        dir.path(),
        "desk.glb",
        export::to_glb_bytes(&[desk]).unwrap(),
    );
    let v = json(&["rays", "--scene", &glb, "--root", "0,0,0", "--json"]);
    // Direction 0, r = 4/7 m: under the desk top.
    assert_eq!(ray(&v, 3)["label"], "desk");
    assert!((point(&v, 3)[1] - 0.75).abs() < 1e-5);
    // Direction 0, y = 0.75 m: the horizontal ray grazes the top's top face at z = 0.3 or
    // beyond; y = 0.625 m passes under it.
    assert_eq!(ray(&v, 140 + 4)["label"], "null");
    render_ok(&dir.path().join("desk.png"), &glb, &["--root", "0,0,0"]);
}

#[test]
fn unit_and_up_axis_convert_to_metres_y_up() {
    let dir = tempfile::tempdir().unwrap();
    let cm = write(
        dir.path(),
        "seat_cm.obj",
        obj_box("chair", [-25.0, 40.0, -25.0], [25.0, 45.0, 25.0]),
    );
    let v = json(&[
        "rays", "--scene", &cm, "--unit", "cm", "--root", "0,0,0", "--json",
    ]);
    assert_eq!(ray(&v, 0)["label"], "chair");
    assert!((point(&v, 0)[1] - 0.45).abs() < 1e-5);
    assert_eq!(ray(&v, 6)["label"], "ground");
    // Read as metres the same file is a 50 m slab 45 m up.
    let m = json(&["rays", "--scene", &cm, "--root", "0,0,0", "--json"]);
    assert!((point(&m, 0)[1] - 45.0).abs() < 1e-3);
    assert_eq!(ray(&m, 6)["label"], "chair");
    assert_ne!(v["scene_id"], m["scene_id"]);

    // Z up: the file's z is the height and its +y is the scene's −Z (behind the root).
    let z_up = write(
        dir.path(),
        "seat_z.obj",
        obj_box("chair", [-0.25, 0.0, 0.4], [0.25, 0.5, 0.45]),
    );
    let z = json(&[
        "rays", "--scene", &z_up, "--up", "z", "--root", "0,0,0", "--json",
    ]);
    let behind = 10 * 7; // direction 10 (180°), r = 1/7 m
    assert_eq!(ray(&z, behind)["label"], "chair");
    assert!((point(&z, behind)[1] - 0.45).abs() < 1e-5);
    assert_eq!(ray(&z, 0)["label"], "ground");
}

#[test]
fn label_flag_labels_unnamed_meshes_and_skips_are_reported() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = obj_box("thing", [-0.25, 0.4, -0.25], [0.25, 0.45, 0.25]);
    text += "f 1 1 2\nl 1 2\n";
    let obj = write(dir.path(), "thing.obj", text);
    let err = fails(&["rays", "--scene", &obj, "--root", "0,0,0", "--json"]);
    assert!(
        err.contains("thing.obj") && err.contains("no label"),
        "{err}"
    );
    let o = bin(&[
        "rays", "--scene", &obj, "--label", "bed", "--root", "0,0,0", "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(ray(&v, 0)["label"], "bed");
    let err = stderr(&o);
    assert!(
        err.contains("thing.obj: skipped 1 degenerate triangle, 1 non-triangle primitive"),
        "{err}"
    );
    let err = fails(&[
        "rays", "--scene", &obj, "--label", "sofa", "--root", "0,0,0",
    ]);
    assert!(err.contains("--label") && err.contains("sofa"), "{err}");
}

#[test]
fn bad_scene_files_are_refused_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing.obj").display().to_string();
    let fbx = write(dir.path(), "chair.fbx", b"Kaydara FBX Binary");
    let nan = write(
        dir.path(),
        "nan.obj",
        "o chair\nv 0 0 0\nv nan 0 0\nv 0 0 1\nf 1 2 3\n",
    );
    for (file, name) in [
        (&missing, "missing.obj"),
        (&fbx, "chair.fbx"),
        (&nan, "nan.obj"),
    ] {
        let err = fails(&["rays", "--scene", file, "--root", "0,0,0", "--json"]);
        assert!(err.contains(name), "{err}");
        let out = dir.path().join("never.png");
        let err = fails(&["render", "--scene", file, "--out", out.to_str().unwrap()]);
        assert!(err.contains(name), "{err}");
        assert!(!out.exists(), "render left a picture after failing");
    }
    let err = fails(&["rays", "--scene", "builtin:sofa", "--root", "0,0,0"]);
    assert!(err.contains("builtin:sofa"), "{err}");
    let tiny = seat_obj(dir.path());
    let err = fails(&[
        "rays",
        "--scene",
        &tiny,
        "--max-triangles",
        "4",
        "--root",
        "0,0,0",
    ]);
    assert!(err.contains("seat.obj") && err.contains("limit"), "{err}");
    let err = fails(&[
        "rays",
        "--scene",
        &tiny,
        "--max-bytes",
        "10",
        "--root",
        "0,0,0",
    ]);
    assert!(err.contains("seat.obj") && err.contains("limit"), "{err}");
}

#[test]
fn bad_flags_are_refused_naming_the_flag() {
    let err = fails(&["rays", "--scene", "builtin:empty", "--json"]);
    assert!(err.contains("--root") && err.contains("--pose"), "{err}");
    for bad in ["1,2", "1,x,3", "1,2,nan", ""] {
        let err = fails(&["rays", "--scene", "builtin:empty", "--root", bad]);
        assert!(err.contains("--root"), "{bad}: {err}");
    }
    let err = fails(&[
        "rays",
        "--scene",
        "builtin:empty",
        "--root",
        "0,0,0",
        "--unit",
        "ft",
    ]);
    assert!(err.contains("--unit") && err.contains("ft"), "{err}");
    let err = fails(&[
        "rays",
        "--scene",
        "builtin:empty",
        "--root",
        "0,0,0",
        "--up",
        "x",
    ]);
    assert!(err.contains("--up"), "{err}");
    let err = fails(&[
        "rays",
        "--scene",
        "builtin:empty",
        "--pose",
        "builtin:seated",
        "--height",
        "0",
    ]);
    assert!(err.contains("--height"), "{err}");
}

#[test]
fn render_leaves_no_file_when_the_pose_is_bad() {
    let dir = tempfile::tempdir().unwrap();
    let pose = write(
        dir.path(),
        "pose.json",
        r#"{"hips": [0, 1, 0], "rotations": {"Elbow": [0,0,0,1]}}"#,
    );
    let out: PathBuf = dir.path().join("frame.png");
    let err = fails(&[
        "render",
        "--scene",
        "builtin:chair",
        "--pose",
        &pose,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(err.contains("pose.json"), "{err}");
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, ["pose.json"], "nothing but the pose file");
}

#[test]
fn docs_worked_example_holds() {
    let v = json(&[
        "rays",
        "--scene",
        "builtin:chair",
        "--root",
        "0,0,0",
        "--json",
    ]);
    assert_eq!(ray(&v, 0)["label"], "chair");
    assert!((point(&v, 0)[1] - 0.45).abs() < 1e-5);
    assert_eq!(ray(&v, 1)["label"], "ground");
    assert_eq!(ray(&v, 143)["label"], "null");
    let t = json(&[
        "rays",
        "--scene",
        "builtin:empty",
        "--root",
        "1,2,90",
        "--json",
    ]);
    assert_eq!(t["root"]["yaw_deg"], 90.0);
    let p = point(&t, 3);
    assert!(p[0].abs() < 1e-5 && p[1].abs() < 1e-5 && (p[2] - 4.0 / 7.0).abs() < 1e-5);
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/SENSING.md")).unwrap();
    assert!(doc.contains("0.44999695") && doc.contains("0.57142854"));
}
