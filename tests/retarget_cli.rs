//! `retarget` end to end on the shipped models: a synthesized clip (BVH) from one chair scene
//! onto another, output on the input rig; bad input exits non-zero and writes nothing.

use std::path::Path;
use std::process::{Command, Output};

fn bin(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_interfacerays"))
        .args(args)
        .output()
        .expect("runs")
}

fn ok(args: &[&str]) -> String {
    let o = bin(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn synth_clip(dir: &Path, kind: &str, seed: &str, stem: &str) -> (String, String) {
    let bvh = dir.join(format!("{stem}.bvh")).display().to_string();
    let glb = dir.join(format!("{stem}.glb")).display().to_string();
    ok(&[
        "synth-clip",
        "--kind",
        kind,
        "--seed",
        seed,
        "--out",
        &bvh,
        "--glb",
        &glb,
    ]);
    (bvh, glb)
}

fn joint_names(bvh: &str) -> Vec<String> {
    std::fs::read_to_string(bvh)
        .unwrap()
        .lines()
        .filter_map(|l| {
            let t = l.trim();
            t.strip_prefix("ROOT ")
                .or_else(|| t.strip_prefix("JOINT "))
                .map(str::to_string)
        })
        .collect()
}

#[test]
fn retargets_a_bvh_clip_onto_another_scene_on_the_input_rig() {
    let dir = tempfile::tempdir().unwrap();
    let (src_bvh, src_glb) = synth_clip(dir.path(), "chair", "3", "src");
    let (_, tar_glb) = synth_clip(dir.path(), "chair_desk", "8", "tar");
    let out = dir.path().join("out.bvh").display().to_string();
    let json = dir.path().join("out.json").display().to_string();
    let renders = dir.path().join("renders");
    let stdout = ok(&[
        "retarget",
        "--source-clip",
        &src_bvh,
        "--source-scene",
        &src_glb,
        "--target-scene",
        &tar_glb,
        "--out",
        &out,
        "--json",
        &json,
        "--render",
        renders.to_str().unwrap(),
        "--render-every",
        "90",
        "--quiet",
    ]);
    assert!(
        stdout.contains("FPS onto") && stdout.contains("variant ours"),
        "{stdout}"
    );
    assert_eq!(joint_names(&out), joint_names(&src_bvh));
    let src_frames = std::fs::read_to_string(&src_bvh).unwrap();
    let out_frames = std::fs::read_to_string(&out).unwrap();
    let count = |t: &str| {
        t.lines()
            .find_map(|l| l.strip_prefix("Frames:"))
            .map(|n| n.trim().to_string())
    };
    assert_eq!(count(&src_frames), count(&out_frames));
    assert!(std::fs::read_dir(&renders).unwrap().count() >= 2);
    assert!(Path::new(&json).is_file());
}

#[test]
fn bad_input_exits_non_zero_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let (src_bvh, src_glb) = synth_clip(dir.path(), "chair", "3", "src");
    let out = dir.path().join("out.bvh");
    let o = out.to_str().unwrap();
    // Onto an empty room: nothing to sit on.
    let r = bin(&[
        "retarget",
        "--source-clip",
        &src_bvh,
        "--source-scene",
        &src_glb,
        "--target-scene",
        "builtin:empty",
        "--out",
        o,
        "--quiet",
    ]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        !r.status.success() && err.contains("no surface") && err.contains("chair"),
        "{err}"
    );
    assert!(!out.exists());
    // A bad label rule names the rule.
    let r = bin(&[
        "retarget",
        "--source-clip",
        &src_bvh,
        "--source-scene",
        &src_glb,
        "--target-scene",
        &src_glb,
        "--out",
        o,
        "--map",
        "chair=sofa",
        "--quiet",
    ]);
    assert!(String::from_utf8_lossy(&r.stderr).contains("chair=sofa"));
    assert!(!out.exists());
    // A BVH that is not one.
    let junk = dir.path().join("junk.bvh");
    std::fs::write(&junk, "HIERARCHY\nROOT Hips\n{\n").unwrap();
    let r = bin(&[
        "retarget",
        "--source-clip",
        junk.to_str().unwrap(),
        "--source-scene",
        &src_glb,
        "--target-scene",
        &src_glb,
        "--out",
        o,
        "--quiet",
    ]);
    assert!(!r.status.success() && String::from_utf8_lossy(&r.stderr).contains("junk.bvh"));
    assert!(!out.exists());
}
