//! `retarget`: move a clip recorded against one scene onto another, offline.
//! BVH (any mapped rig), a skinned and animated glTF/GLB or FBX, or our JSON clip in; BVH on
//! the input rig (canonical for the others), or a skinned GLB with the target furniture
//! (`--out x.glb`: a glTF input's own character, else the canonical skeleton), out; optional renders of source | retargeted frames. Nothing is written
//! unless every frame retargets, and every file is written whole or not at all.

use super::scene_args::SceneArgs;
use crate::infer::{Backend, Generator, Models};
use crate::motion::bvh::{self, BvhImport};
use crate::motion::clip::MotionClip;
use crate::render;
use crate::retarget::{Method, SessionOptions, StepOutput, retarget_clip};
use crate::scene::Scene;
use crate::skeleton::{GlobalPose, JointMap, Pose, Skeleton};
use anyhow::{Context, bail};
use std::path::{Path, PathBuf};
use std::sync::Arc;

#[derive(Debug, clap::Args)]
#[command(
    after_help = "Session defaults (the same over gRPC and REST, proto RetargetOptions): \
method faithful; foot lock on; z = 0 unless --seed; height measured from the bind pose (joints \
and End Sites) when that lies in 0.5-3 m, else 1.8 m; fps from the clip, 10-240; solver weights \
trunk 2, limbs 1, orientation 0.2, hands 0.5, regularizer (omega_r) 0.01."
)]
pub struct Args {
    /// Source motion: a .bvh file (Mixamo, CMU, Unreal/Unity exports, our own), a skinned and
    /// animated .glb/.gltf or .fbx (units and axes from the file), or a .json clip
    /// (docs/SENSING.md pose format, canonical skeleton). docs/FORMATS.md has the details.
    #[arg(long)]
    pub source_clip: PathBuf,
    /// Scene the source was performed in (.glb/.gltf/.obj or builtin:NAME).
    #[arg(long)]
    pub source_scene: String,
    /// Scene to retarget onto.
    #[arg(long)]
    pub target_scene: String,
    /// Output, by extension: .glb writes a skinned glTF 2.0 with one animation and the target
    /// furniture (a .glb/.gltf input's own character, else the canonical skeleton); anything
    /// else a BVH (the input's own rig for BVH input, else the canonical skeleton,
    /// centimetres).
    #[arg(long)]
    pub out: PathBuf,
    /// Which skeleton the output is on: input (a BVH input's own rig in a BVH, a glTF input's
    /// own nodes, meshes and skin in a GLB; the canonical skeleton otherwise) or canonical
    /// (always the 25-joint canonical skeleton).
    #[arg(long, default_value = "input", value_parser = ["input", "canonical"])]
    pub rig: String,
    /// Also write the result as a JSON clip.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write PNG renders (source | retargeted) of every --render-every-th frame here.
    #[arg(long)]
    pub render: Option<PathBuf>,
    #[arg(long, default_value_t = 30)]
    pub render_every: usize,
    /// Label rules FROM=TO, comma separated or repeated: desk=board, chair=null, …
    #[arg(long = "map", value_name = "FROM=TO")]
    pub map: Vec<String>,
    /// Joint mapping overrides SRC=CANONICAL (source joint name = canonical joint name, the
    /// canonical name in any case), comma separated or repeated, e.g. `pelvis=Hips`. Usually
    /// not needed: the mapping is found from the hierarchy and names (`skeleton --clip` shows
    /// it); an override wins over it.
    #[arg(long = "joint", value_name = "SRC=CANONICAL", value_delimiter = ',')]
    pub joints: Vec<String>,
    #[arg(long, help = super::models::MODELS_HELP)]
    pub models: Option<PathBuf>,
    /// Inference backend: tract (built in) or onnxruntime (native, see --ort-dylib).
    #[arg(long, default_value = "tract", env = "IR_BACKEND")]
    pub backend: String,
    /// libonnxruntime.so for --backend onnxruntime (else ORT_DYLIB_PATH).
    #[arg(long, env = "ORT_DYLIB_PATH")]
    pub ort_dylib: Option<PathBuf>,
    /// BVH length unit: cm (Mixamo, ours), m, or fit (scale the bind pose to --height).
    #[arg(long, default_value = "cm")]
    pub bvh_unit: String,
    /// The BVH file is Z up.
    #[arg(long)]
    pub bvh_z_up: bool,
    /// Character height in metres, 0.5 to 3 (default: measured from the clip's bind pose when
    /// that lies in 0.5 to 3 m, else 1.8; a JSON clip's own height).
    #[arg(long)]
    pub height: Option<f32>,
    /// Sample z from this seed instead of z = 0.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Let planted feet follow the key pose instead of pinning them (foot locking is on by
    /// default: no foot sliding).
    #[arg(long)]
    pub no_foot_lock: bool,
    /// faithful: keep the performer's pose wherever the new furniture allows it (default);
    /// paper: the generated key pose leads (the paper's pipeline, for comparison).
    #[arg(long, default_value = "faithful", value_parser = ["faithful", "paper"])]
    pub method: String,
    /// The method's own numbers, a JSON file naming only what changes, e.g.
    /// `{"hand_follow": 0.3}` (`retarget::Tuning`; every field, its default and the measurement
    /// behind it: docs/ARCHITECTURE.md "Method numbers", `GET /v1/info`).
    #[arg(long)]
    pub tuning: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Poses, fps, implied height, the input's own rig: what [`read_clip`] returns.
type ReadClip = (Vec<Pose>, f32, Option<f32>, Option<InputRig>);

/// The input's own rig, to answer on.
enum InputRig {
    /// A BVH file's joints, offsets and channels.
    Bvh(Box<crate::motion::rig::SourceRig>),
    /// A skinned glTF's nodes, meshes and skin.
    Gltf(Box<crate::motion::gltf_rig::GltfRig>),
}

/// `clip` mapped onto the canonical skeleton with the `--joint` overrides, and the map.
fn canonical_poses(
    clip: &MotionClip,
    name: &str,
    a: &Args,
) -> anyhow::Result<(Vec<Pose>, JointMap)> {
    let overrides = clip
        .overrides(parse_joint_flags(&a.joints)?)
        .with_context(|| format!("{name}: --joint"))?;
    let map = clip
        .joint_map(&overrides)
        .map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    Ok((clip.to_canonical_poses(&map), map))
}

/// The source clip as canonical poses, its fps and the character height it implies (`None`:
/// the default), plus the rig for BVH input.
fn read_clip(a: &Args) -> anyhow::Result<ReadClip> {
    let path = &a.source_clip;
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    if matches!(ext.as_str(), "glb" | "gltf" | "fbx") {
        let name = path.display().to_string();
        let bytes = std::fs::read(path).with_context(|| name.clone())?;
        let height = |clip: &MotionClip| crate::server::wire::plausible_height(clip.bind_height());
        if ext == "fbx" {
            let clip = crate::motion::fbx_in::read(&name, &bytes)?;
            return Ok((
                canonical_poses(&clip, &name, a)?.0,
                clip.fps,
                height(&clip),
                None,
            ));
        }
        let (clip, nodes) = crate::motion::gltf_in::read_rig(&name, &bytes)?;
        let (poses, map) = canonical_poses(&clip, &name, a)?;
        let rig = crate::motion::gltf_rig::GltfRig::new(&name, &bytes, &clip, nodes, &map)?;
        let rig = Some(InputRig::Gltf(Box::new(rig)));
        return Ok((poses, clip.fps, height(&clip), rig));
    }
    let text = std::fs::read_to_string(path).with_context(|| path.display().to_string())?;
    if ext == "json" {
        let clip = crate::motion::json::read(&text).with_context(|| path.display().to_string())?;
        return Ok((clip.poses, clip.fps, Some(clip.skeleton.height), None));
    }
    let name = path.display().to_string();
    let file = bvh::parse(&name, &text)?;
    let import = match a.bvh_unit.as_str() {
        "cm" => BvhImport {
            scale: 0.01,
            z_up: a.bvh_z_up,
        },
        "m" => BvhImport {
            scale: 1.0,
            z_up: a.bvh_z_up,
        },
        "fit" => BvhImport::fit_height(&file, a.height.unwrap_or(1.8), a.bvh_z_up),
        u => bail!("--bvh-unit: '{u}' is not cm, m or fit"),
    };
    let clip = MotionClip::from_bvh(&file, &import);
    let (poses, map) = canonical_poses(&clip, &name, a)?;
    // Measured as the server measures a BVH or a gRPC skeleton, so all build one session.
    let height = crate::server::wire::bvh_height(&file, &import);
    let fps = file.fps();
    let rig = crate::motion::rig::SourceRig::new(file, import, &clip, map);
    Ok((poses, fps, height, Some(InputRig::Bvh(Box::new(rig)))))
}

/// `--joint SRC=CANONICAL` values as (source, canonical) pairs, in the order given.
pub fn parse_joint_flags(items: &[String]) -> anyhow::Result<Vec<(String, String)>> {
    items
        .iter()
        .filter(|s| !s.trim().is_empty())
        .map(|s| {
            s.split_once('=')
                .filter(|(a, b)| !a.trim().is_empty() && !b.trim().is_empty())
                .map(|(a, b)| (a.trim().to_string(), b.trim().to_string()))
                .with_context(|| format!("--joint {s}: expected SRC=CANONICAL, e.g. pelvis=Hips"))
        })
        .collect()
}

fn write_atomic(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, bytes).with_context(|| tmp.display().to_string())?;
    std::fs::rename(&tmp, path).with_context(|| path.display().to_string())
}

/// A `--tuning` file: a JSON object naming the `Tuning` fields it changes, validated; none:
/// the defaults. The error names the file and the field.
pub fn tuning_file(path: Option<&std::path::Path>) -> anyhow::Result<crate::retarget::Tuning> {
    let Some(path) = path else {
        return Ok(Default::default());
    };
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("--tuning {}: cannot read", path.display()))?;
    crate::retarget::Tuning::from_json(&text)
        .with_context(|| format!("--tuning {}", path.display()))
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let dir = super::models::resolve(a.models.as_deref())?;
    let (poses, fps, measured, rig) = read_clip(&a)?;
    let source = Arc::new(SceneArgs::new(a.source_scene.clone()).load()?);
    let target = Arc::new(SceneArgs::new(a.target_scene.clone()).load()?);
    let backend = Backend::parse(&a.backend, a.ort_dylib.clone(), 1)?;
    let models = Models::load(&dir, &backend)?;
    let cfg = SessionOptions {
        height: a.height.or(measured),
        fps: Some(fps),
        label_rules: a.map.join(","),
        seed: a.seed,
        foot_lock: !a.no_foot_lock,
        tuning: tuning_file(a.tuning.as_deref())?,
        method: Method::parse(&a.method)?,
        ..SessionOptions::default()
    }
    .build(source.clone(), target.clone())?;
    let bar = (!a.quiet).then(|| {
        indicatif::ProgressBar::new(poses.len() as u64).with_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} frames {per_sec} eta {eta}",
            )
            .expect("valid template"),
        )
    });
    let height = cfg.height;
    let unseated = crate::retarget::seated_without_seat(&cfg, &poses);
    let out = retarget_clip(cfg, &poses, &models, |done, _| {
        if let Some(b) = &bar {
            b.set_position(done as u64);
        }
    })
    .with_context(|| a.source_clip.display().to_string())?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let skeleton = Skeleton::new(height);
    let result: Vec<Pose> = out.iter().map(|o| o.pose).collect();
    let glb_out = a
        .out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("glb"));
    let mut out_bytes = Vec::new();
    let globals: Vec<GlobalPose> = out.iter().map(|o| o.global).collect();
    match rig.as_ref().filter(|_| a.rig == "input") {
        // glTF in: the user's own character out (nodes, meshes, skin, materials).
        Some(InputRig::Gltf(r)) if glb_out => {
            out_bytes = r.write_glb(&globals, fps, target.meshes())?;
        }
        _ if glb_out => {
            out_bytes =
                crate::motion::gltf_out::write_glb(&skeleton, fps, &result, target.meshes())?;
        }
        // BVH in: the same rig out (names, hierarchy, OFFSETs, channels), so DCC tools re-use it.
        Some(InputRig::Bvh(r)) => r.write(&globals, fps)?.write(&mut out_bytes)?,
        _ => bvh::write_canonical(&skeleton, fps, &result, &mut out_bytes, 100.0)?,
    }
    let mut json_bytes = Vec::new();
    if a.json.is_some() {
        crate::motion::json::write(&skeleton, fps, &result, &mut json_bytes)?;
    }
    let renders = match &a.render {
        Some(_) => render_frames(&source, &target, &skeleton, &poses, &out, a.render_every)?,
        None => Vec::new(),
    };
    write_atomic(&a.out, &out_bytes)?;
    if let Some(p) = &a.json {
        write_atomic(p, &json_bytes)?;
    }
    if let Some(dir) = &a.render {
        std::fs::create_dir_all(dir).with_context(|| dir.display().to_string())?;
        for (i, png) in renders {
            write_atomic(&dir.join(format!("frame-{i:05}.png")), &png)?;
        }
    }
    let (sens, inf, sol) = out.iter().fold((0.0, 0.0, 0.0), |acc, o| {
        (
            acc.0 + o.timings.sensing.as_secs_f64(),
            acc.1 + o.timings.inference.as_secs_f64(),
            acc.2 + o.timings.solve.as_secs_f64(),
        )
    });
    let n = out.len() as f64 / 1000.0;
    println!(
        "{}: {} frames at {fps:.2} FPS onto {} ({} backend, variant {}, models {}); per frame: sensing {:.2} ms, inference {:.2} ms, solve {:.2} ms",
        a.out.display(),
        out.len(),
        a.target_scene,
        models.info().backend,
        models.info().variant,
        dir.display(),
        sens / n,
        inf / n,
        sol / n
    );
    if let Some(w) = crate::retarget::seat_warning(&unseated) {
        eprintln!("warning: {w}");
    }
    Ok(())
}

/// Source (left) and retargeted (right) views of every `every`-th frame, rays coloured by the
/// IIW each pose measures in its own scene.
fn render_frames(
    source: &Scene,
    target: &Scene,
    skeleton: &Skeleton,
    poses: &[Pose],
    out: &[StepOutput],
    every: usize,
) -> anyhow::Result<Vec<(usize, Vec<u8>)>> {
    let h = skeleton.height;
    let mut pngs = Vec::new();
    for i in (0..out.len()).step_by(every.max(1)) {
        let cell = |scene: &Scene, g: &GlobalPose, title: String| {
            render::pose_cell(scene, g, h, title, 360)
        };
        let src = cell(source, &skeleton.forward(&poses[i]), format!("source f{i}"))?;
        let tar = cell(target, &out[i].global, format!("retargeted f{i}"))?;
        pngs.push((i, render::sheet::tile_png(&[src, tar], 2)?));
    }
    Ok(pngs)
}
