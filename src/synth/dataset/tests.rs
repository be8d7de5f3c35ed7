use super::*;
use crate::scene::LABEL_COUNT;
use crate::sensing::cylinder::CYLINDER_LEN;
use crate::sensing::rays::{PATTERN, RAY_COUNT};
use crate::sensing::voxel::VOXEL_LEN;
use crate::skeleton::EFFECTOR_COUNT;
use std::time::Instant;

fn tiny(out: &Path, seed: u64) -> DatasetConfig {
    DatasetConfig {
        out: out.to_path_buf(),
        hours: 0.002,
        test_minutes: 0.1,
        paired: 1,
        seed,
        shard_frames: 300,
        force: false,
        variety: false,
    }
}

fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect()
}

/// A value as JSON through text, as the manifest holds it (f32 → f64 directly prints other
/// digits).
fn via_text<T: Serialize>(v: &T) -> serde_json::Value {
    serde_json::from_str(&serde_json::to_string(v).unwrap()).unwrap()
}

#[test]
fn same_seed_same_bytes_and_layout_matches_sensing() {
    let a = tempfile::tempdir().unwrap();
    let b = tempfile::tempdir().unwrap();
    let t = Instant::now();
    let sa = generate(&tiny(a.path(), 7), &|_| {}).unwrap();
    eprintln!("tiny dataset in {:?}", t.elapsed());
    generate(&tiny(b.path(), 7), &|_| {}).unwrap();
    let (fa, fb) = (files(a.path()), files(b.path()));
    assert_eq!(fa.keys().collect::<Vec<_>>(), fb.keys().collect::<Vec<_>>());
    for (name, bytes) in &fa {
        if name == "manifest.json" {
            // Wall-clock time is the only field allowed to differ.
            continue;
        }
        assert!(bytes == &fb[name], "{name} differs between runs");
    }
    assert!(fa.keys().all(|k| !k.ends_with(".tmp")));

    // Manifest layout = the code's constants.
    let m: serde_json::Value = serde_json::from_slice(&fa["manifest.json"]).unwrap();
    assert_eq!(m["layout_version"], PATTERN.layout_version);
    assert_eq!(m["ray_pattern"]["directions"], 20);
    assert_eq!(m["labels"].as_array().unwrap().len(), LABEL_COUNT);
    assert_eq!(m["effectors"][2], "right_hand");
    assert_eq!(m["key_joints"].as_array().unwrap().len(), 15);

    // Shards hold the declared tensors with consistent frame counts.
    for split in ["train", "test", "paired"] {
        let s = &sa.splits[split];
        assert!(s.clips >= 1, "{split}");
        let mut frames = 0;
        for shard in &s.shards {
            let st = safetensors::SafeTensors::deserialize(&fa[&shard.file]).unwrap();
            let n = shard.frames;
            assert_eq!(st.tensor("ray_pos").unwrap().shape(), &[n, RAY_COUNT, 3]);
            assert_eq!(
                st.tensor("iiw").unwrap().shape(),
                &[n, RAY_COUNT, EFFECTOR_COUNT]
            );
            assert_eq!(st.tensor("key_pose").unwrap().shape(), &[n, 15, 9]);
            assert_eq!(st.tensor("voxel").unwrap().shape(), &[n, VOXEL_LEN]);
            assert_eq!(st.tensor("cylinder").unwrap().shape(), &[n, CYLINDER_LEN]);
            assert_eq!(st.tensor("root_vel_hist").unwrap().shape(), &[n, 10, 3]);
            frames += n;
        }
        assert_eq!(frames, s.frames);
    }
    // The pair shares its script and timings.
    let clips = m["clips"].as_array().unwrap();
    let pair: Vec<&serde_json::Value> = clips.iter().filter(|c| c["split"] == "paired").collect();
    assert_eq!(pair.len(), 2);
    assert_eq!(pair[0]["script"], pair[1]["script"]);
    assert_eq!(pair[0]["frames"], pair[1]["frames"]);
    assert_eq!(pair[0]["pair"]["role"], "source");
    assert_eq!(pair[1]["pair"]["role"], "target");
    // Every accepted clip met the plausibility bounds.
    for c in clips {
        let r = &c["report"];
        assert!(
            r["max_penetration"].as_f64().unwrap()
                <= crate::synth::check::MAX_PENETRATION as f64 + 1e-6
        );
        assert!(
            r["foot_sliding"].as_f64().unwrap()
                <= crate::synth::check::MAX_FOOT_SLIDING as f64 + 1e-6
        );
    }

    // Evaluation regenerates the test and paired splits clip for clip.
    let test = regenerate_test(7, 0.1, None).unwrap();
    let pairs = regenerate_pairs(7, 1, None).unwrap();
    for (split, made) in [
        ("test", test.iter().collect::<Vec<_>>()),
        ("paired", pairs.iter().flatten().collect()),
    ] {
        let in_manifest: Vec<&serde_json::Value> =
            clips.iter().filter(|c| c["split"] == split).collect();
        assert_eq!(made.len(), in_manifest.len(), "{split}");
        // Through text, as the manifest was (f32 → f64 directly prints other digits).
        for (r, c) in made.iter().zip(in_manifest) {
            assert_eq!(via_text(&r.meta.script), c["script"]);
            assert_eq!(r.clip.len() as u64, c["frames"].as_u64().unwrap());
            assert_eq!(via_text(&r.meta.layout_params), c["layout_params"]);
        }
    }
    assert_eq!(regenerate_test(7, 0.1, Some(1)).unwrap().len(), 1);
}

#[test]
fn impossible_configs_fail_before_work() {
    let d = tempfile::tempdir().unwrap();
    let mut c = tiny(d.path(), 1);
    c.hours = 0.0;
    assert!(matches!(generate(&c, &|_| {}), Err(DatasetError::Hours(_))));
    c.hours = -1.0;
    assert!(matches!(generate(&c, &|_| {}), Err(DatasetError::Hours(_))));
    c.hours = f32::NAN;
    assert!(matches!(generate(&c, &|_| {}), Err(DatasetError::Hours(_))));
    let mut c = tiny(d.path(), 1);
    c.test_minutes = -2.0;
    assert!(matches!(
        generate(&c, &|_| {}),
        Err(DatasetError::TestMinutes(_))
    ));
    std::fs::write(d.path().join("notes.txt"), "keep me").unwrap();
    let c = tiny(d.path(), 1);
    let e = generate(&c, &|_| {}).unwrap_err();
    assert!(e.to_string().contains("--force"), "{e}");
    // Nothing was written.
    assert_eq!(files(d.path()).len(), 1);
}
