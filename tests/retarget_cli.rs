//! `retarget` end to end on the shipped models: a synthesized clip (BVH) from one chair scene
//! onto another, output on the input rig; bad input exits non-zero and writes nothing. Also
//! `skeleton` (the joint mapping retarget uses), `--joint SRC=CANONICAL`, and where an installed
//! binary finds its models.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The binary under test: `INTERFACERAYS_BIN` (as `.ci/run` and the Python client tests set
/// it), else Cargo's.
fn exe() -> PathBuf {
    std::env::var_os("INTERFACERAYS_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| env!("CARGO_BIN_EXE_interfacerays").into())
}

fn bin(args: &[&str]) -> Output {
    Command::new(exe()).args(args).output().expect("runs")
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

/// Native ONNX Runtime (the container's backend) against the embedded tract backend on the same
/// clip: both run, and the retargeted hips agree to 1 cm. Needs IR_ORT_DYLIB (`.ci/run` sets it
/// to the wheel's libonnxruntime.so.1.31.1); without it the test says so and passes only when
/// IR_REQUIRE_ORT is unset.
#[test]
fn onnxruntime_backend_matches_tract() {
    let Some(dylib) = common::ort_dylib("compare backends") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let (src_bvh, src_glb) = synth_clip(dir.path(), "chair", "5", "src");
    let run = |backend: &str| {
        let out = dir
            .path()
            .join(format!("{backend}.bvh"))
            .display()
            .to_string();
        let json = dir.path().join(format!("{backend}.json"));
        ok(&[
            "retarget",
            "--source-clip",
            &src_bvh,
            "--source-scene",
            &src_glb,
            "--target-scene",
            &src_glb,
            "--out",
            &out,
            "--json",
            json.to_str().unwrap(),
            "--backend",
            backend,
            "--ort-dylib",
            &dylib,
            "--quiet",
        ]);
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
        v
    };
    let (a, b) = (run("tract"), run("onnxruntime"));
    let hips = |v: &serde_json::Value| -> Vec<[f64; 3]> {
        v["frames"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| {
                let h = &f["hips"];
                [
                    h[0].as_f64().unwrap(),
                    h[1].as_f64().unwrap(),
                    h[2].as_f64().unwrap(),
                ]
            })
            .collect()
    };
    let (ha, hb) = (hips(&a), hips(&b));
    assert_eq!(ha.len(), hb.len());
    let worst = ha
        .iter()
        .zip(&hb)
        .map(|(p, q)| {
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        })
        .fold(0.0, f64::max);
    assert!(
        worst < 0.01,
        "hips differ by up to {worst} m between backends"
    );
}

/// A small Mixamo-style rig (centimetres, T-pose facing +Z) whose head joint is called `head`,
/// with two frames.
fn rig_bvh(head: &str) -> String {
    let arm = |s: &str, x: f32| {
        format!(
            "JOINT {s}Shoulder {{ OFFSET {} 12 0 CHANNELS 3 Zrotation Xrotation Yrotation
             JOINT {s}Arm {{ OFFSET {} 2 0 CHANNELS 3 Zrotation Xrotation Yrotation
             JOINT {s}ForeArm {{ OFFSET {} 0 0 CHANNELS 3 Zrotation Xrotation Yrotation
             JOINT {s}Hand {{ OFFSET {} 0 0 CHANNELS 3 Zrotation Xrotation Yrotation
             End Site {{ OFFSET {} 0 0 }} }} }} }} }}\n",
            4.0 * x,
            14.0 * x,
            28.0 * x,
            26.0 * x,
            10.0 * x
        )
    };
    let leg = |s: &str, x: f32| {
        format!(
            "JOINT {s}UpLeg {{ OFFSET {} -5 0 CHANNELS 3 Zrotation Xrotation Yrotation
             JOINT {s}Leg {{ OFFSET 0 -42 0 CHANNELS 3 Zrotation Xrotation Yrotation
             JOINT {s}Foot {{ OFFSET 0 -40 0 CHANNELS 3 Zrotation Xrotation Yrotation
             JOINT {s}ToeBase {{ OFFSET 0 -6 13 CHANNELS 3 Zrotation Xrotation Yrotation
             End Site {{ OFFSET 0 0 6 }} }} }} }} }}\n",
            9.0 * x
        )
    };
    let hierarchy = format!(
        "HIERARCHY
ROOT Hips {{ OFFSET 0 95 0 CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
JOINT Spine {{ OFFSET 0 10 0 CHANNELS 3 Zrotation Xrotation Yrotation
JOINT Spine1 {{ OFFSET 0 12 0 CHANNELS 3 Zrotation Xrotation Yrotation
JOINT Spine2 {{ OFFSET 0 12 0 CHANNELS 3 Zrotation Xrotation Yrotation
JOINT Neck {{ OFFSET 0 16 0 CHANNELS 3 Zrotation Xrotation Yrotation
JOINT {head} {{ OFFSET 0 11 0 CHANNELS 3 Zrotation Xrotation Yrotation
End Site {{ OFFSET 0 24 0 }} }} }}
{}{}}} }} }}
{}{}}}
",
        arm("Left", 1.0),
        arm("Right", -1.0),
        leg("Left", 1.0),
        leg("Right", -1.0)
    );
    let joints = hierarchy.matches("JOINT ").count();
    let row = |f: f32| {
        let mut v = vec![f, 95.0, 2.0 * f];
        v.extend(std::iter::repeat_n(0.0, 3 + 3 * joints));
        v.iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    format!(
        "{hierarchy}MOTION\nFrames: 2\nFrame Time: 0.0333333\n{}\n{}\n",
        row(0.0),
        row(1.0)
    )
}

fn write_rig(dir: &Path, head: &str) -> String {
    let path = dir.join(format!("{head}.bvh"));
    std::fs::write(&path, rig_bvh(head)).unwrap();
    path.display().to_string()
}

/// The line of `skeleton`'s table for a canonical joint.
fn mapping_line<'a>(stdout: &'a str, joint: &str) -> &'a str {
    stdout
        .lines()
        .find(|l| l.split_whitespace().next() == Some(joint))
        .unwrap_or_else(|| panic!("no line for {joint}:\n{stdout}"))
}

#[test]
fn skeleton_prints_the_mapping_and_what_is_derived() {
    let dir = tempfile::tempdir().unwrap();
    let clip = write_rig(dir.path(), "Head");
    let stdout = ok(&["skeleton", "--clip", &clip]);
    for (joint, source) in [
        ("Hips", "<- Hips"),
        ("Spine1", "<- Spine1"),
        ("LeftArm", "<- LeftArm"),
        ("RightToeBase", "<- RightToeBase"),
        ("HeadEnd", "derived"),
        ("LeftHandEnd", "derived"),
    ] {
        let line = mapping_line(&stdout, joint);
        assert!(line.ends_with(source), "{line}");
    }
    assert!(!stdout.contains("missing"), "{stdout}");
}

#[test]
fn skeleton_lists_missing_joints_and_fails() {
    let dir = tempfile::tempdir().unwrap();
    let clip = write_rig(dir.path(), "skull");
    let o = bin(&["skeleton", "--clip", &clip]);
    let (stdout, stderr) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    assert!(!o.status.success());
    assert!(
        stderr.contains("missing canonical joints Spine, Spine2, Head"),
        "{stderr}"
    );
    assert!(
        mapping_line(&stdout, "Head").ends_with("MISSING"),
        "{stdout}"
    );
    let unused = stdout.lines().find(|l| l.starts_with("not used:"));
    assert!(unused.is_some_and(|l| l.ends_with(", skull")), "{stdout}");
}

/// `--joint SRC=CANONICAL`, as `retarget --help` says: the source name first; the canonical
/// name in any case. The reverse order names no canonical joint and says so.
#[test]
fn joint_overrides_read_source_equals_canonical() {
    let dir = tempfile::tempdir().unwrap();
    let clip = write_rig(dir.path(), "skull");
    let stdout = ok(&["skeleton", "--clip", &clip, "--joint", "skull=head"]);
    assert!(mapping_line(&stdout, "Head").ends_with("<- skull (--joint)"));
    assert!(mapping_line(&stdout, "Spine2").ends_with("<- Spine2"));
    for (flag, want) in [
        ("Head=skull", "`skull` is not a canonical joint"),
        ("jaw=Head", "the skeleton has no joint `jaw`"),
        ("skull", "expected SRC=CANONICAL"),
    ] {
        let o = bin(&["skeleton", "--clip", &clip, "--joint", flag]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(want), "{flag}: {err}");
    }
    // retarget reads the flag the same way.
    let out = dir.path().join("out.bvh");
    let retarget = |extra: &[&str]| {
        let mut args = vec![
            "retarget",
            "--source-clip",
            &clip,
            "--source-scene",
            "builtin:empty",
            "--target-scene",
            "builtin:empty",
            "--out",
            out.to_str().unwrap(),
            "--quiet",
        ];
        args.extend_from_slice(extra);
        bin(&args)
    };
    let r = retarget(&[]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success() && err.contains("Spine2"), "{err}");
    let r = retarget(&["--joint", "skull=Head"]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert_eq!(joint_names(out.to_str().unwrap())[5], "skull");
}

/// A copy of the binary in a directory of its own, run from another: `bin/interfacerays` under
/// a fresh prefix.
fn installed_binary() -> (tempfile::TempDir, PathBuf) {
    let root = tempfile::tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    let bin_dir = root.path().join("bin");
    std::fs::create_dir_all(&bin_dir).unwrap();
    let exe = bin_dir.join("interfacerays");
    let built = self::exe();
    if std::fs::hard_link(&built, &exe).is_err() {
        std::fs::copy(&built, &exe).unwrap();
    }
    (root, exe)
}

/// Models are found wherever the binary runs: the checkout it was built from (baked in),
/// `IR_MODELS` alone when set, and `<prefix>/share/interfacerays/models` before the checkout.
#[test]
fn models_are_found_beside_an_installed_binary() {
    let (root, exe) = installed_binary();
    let work = tempfile::tempdir().unwrap();
    let clip = write_rig(work.path(), "Head");
    let run = |env: Option<&str>| {
        let mut c = Command::new(&exe);
        c.current_dir(work.path())
            .env_remove("IR_MODELS")
            .args(["retarget", "--source-clip", &clip])
            .args([
                "--source-scene",
                "builtin:empty",
                "--target-scene",
                "builtin:empty",
            ])
            .args(["--out", "out.bvh", "--quiet"]);
        if let Some(e) = env {
            c.env("IR_MODELS", e);
        }
        c.output().unwrap()
    };
    let o = run(None);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let checkout = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models");
    assert!(
        stdout.contains(&format!("models {}", checkout.display())),
        "{stdout}"
    );

    let bogus = work.path().join("no-such-models");
    let o = run(Some(bogus.to_str().unwrap()));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{err}");
    assert!(
        err.contains("searched, in order")
            && err.contains(&format!("1. IR_MODELS: {}", bogus.display())),
        "{err}"
    );
    assert!(err.contains("does not exist"), "{err}");

    let share = root.path().join("share/interfacerays/models");
    std::fs::create_dir_all(&share).unwrap();
    for f in ["iiw.onnx", "keypose.onnx"] {
        std::fs::copy(checkout.join(f), share.join(f)).unwrap();
    }
    let o = run(None);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        stdout.contains(&format!("models {}", share.display())),
        "{stdout}"
    );
}
