//! `synth-clip`: make one synthesized clip and write it for a DCC tool: BVH (canonical skeleton,
//! centimetres, opens in Blender), JSON, the furniture as GLB, and a contact sheet.

use crate::synth::furniture::{LayoutKind, Split};
use anyhow::{Context, bail};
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
    let sampled =
        crate::synth::sample::sample_clip(kind, split, a.seed).map_err(anyhow::Error::msg)?;
    let (layout, scene, clip, report) = (
        &sampled.layout,
        &sampled.scene,
        &sampled.clip,
        &sampled.report,
    );
    {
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
            let frames = crate::synth::preview::spread(clip, 6);
            let cells = crate::synth::preview::clip_cells(clip, scene, &frames, 300, kind.name())?;
            write_atomic(p, &crate::synth::preview::sheet_png(&[cells], 3)?)?;
        }
        println!(
            "{}: {} frames at {} FPS, height {:.2} m, activities {:?}; penetration {:.3} m, FS {:.4}, contacts agree {:.1} %",
            a.out.display(),
            clip.len(),
            clip.fps,
            clip.skeleton.height,
            sampled.activities,
            report.max_penetration,
            report.foot_sliding,
            100.0 * report.contact_agreement
        );
    }
    Ok(())
}
