//! `synth-clip`: make one synthesized clip and write it for a DCC tool: BVH (canonical skeleton,
//! centimetres, opens in Blender), JSON, the furniture as GLB, and a contact sheet.

use crate::synth::catalog::sample_script;
use crate::synth::check::check;
use crate::synth::furniture::{Layout, LayoutKind, Split};
use crate::synth::motion::perform::perform;
use crate::synth::script::bind;
use anyhow::{Context, bail};
use rand::SeedableRng;
use std::path::{Path, PathBuf};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Layout kind: chair, chair_desk, high_chair_high_desk, desk, high_desk, board, bed, sofa, empty.
    #[arg(long, default_value = "chair_desk")]
    pub kind: String,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Draw furniture shapes from the test ranges (unseen in training).
    #[arg(long)]
    pub test_split: bool,
    /// Output BVH file (the clip; centimetres, Y up, canonical 25-joint skeleton).
    #[arg(long)]
    pub out: PathBuf,
    /// Also write the clip as JSON (motion::json format).
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Also write the furniture as a .glb (labels in node extras).
    #[arg(long)]
    pub glb: Option<PathBuf>,
    /// Also write a contact sheet PNG of 6 frames.
    #[arg(long)]
    pub sheet: Option<PathBuf>,
}

fn write_atomic(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, bytes).with_context(|| tmp.display().to_string())?;
    std::fs::rename(&tmp, path).with_context(|| path.display().to_string())
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let Some(kind) = LayoutKind::ALL.into_iter().find(|k| k.name() == a.kind) else {
        bail!("--kind: unknown layout kind '{}'", a.kind);
    };
    let split = if a.test_split {
        Split::Test
    } else {
        Split::Train
    };
    // The first attempt that passes the plausibility checks, as the dataset writer does.
    let mut last = String::new();
    for attempt in 0..crate::synth::dataset::MAX_ATTEMPTS as u64 {
        let mut rng =
            rand_chacha::ChaCha8Rng::seed_from_u64(a.seed.wrapping_mul(1000).wrapping_add(attempt));
        let layout = Layout::sample(kind, split, &mut rng);
        let scene = layout.scene()?;
        let script = sample_script(kind, split, &mut rng);
        let bound = match bind(&script, &layout, &scene) {
            Ok(b) => b,
            Err(e) => {
                last = e.to_string();
                continue;
            }
        };
        let clip = perform(&bound.plan);
        let (report, _) = check(&clip, &scene);
        if let Some(f) = report.failures().first() {
            last = f.clone();
            continue;
        }
        let mut bvh = Vec::new();
        crate::motion::bvh::write_canonical(
            &clip.skeleton,
            clip.fps,
            &clip.poses,
            &mut bvh,
            100.0,
        )?;
        write_atomic(&a.out, &bvh)?;
        if let Some(p) = &a.json {
            let mut j = Vec::new();
            crate::motion::json::write(&clip.skeleton, clip.fps, &clip.poses, &mut j)?;
            write_atomic(p, &j)?;
        }
        if let Some(p) = &a.glb {
            write_atomic(p, &crate::scene::export::to_glb_bytes(&layout.meshes)?)?;
        }
        if let Some(p) = &a.sheet {
            let frames = crate::synth::preview::spread(&clip, 6);
            let cells =
                crate::synth::preview::clip_cells(&clip, &scene, &frames, 300, kind.name())?;
            write_atomic(p, &crate::synth::preview::sheet_png(&[cells], 3)?)?;
        }
        println!(
            "{}: {} frames at {} FPS, height {:.2} m, activities {:?}; penetration {:.3} m, FS {:.4}, contacts agree {:.1} %",
            a.out.display(),
            clip.len(),
            clip.fps,
            clip.skeleton.height,
            bound.activities,
            report.max_penetration,
            report.foot_sliding,
            100.0 * report.contact_agreement
        );
        return Ok(());
    }
    bail!(
        "no plausible {} clip for seed {} in {} attempts (last: {last})",
        a.kind,
        a.seed,
        crate::synth::dataset::MAX_ATTEMPTS
    )
}
