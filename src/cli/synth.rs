//! `synth`: generate the synthetic dataset (train, unseen-shape test split, paired set).

use crate::synth::dataset::{self, DatasetConfig, Progress};
use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use std::sync::Mutex;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output directory (must be empty or missing unless --force).
    #[arg(long)]
    pub out: PathBuf,
    /// Training split length in hours (216k frames per 2 h at 30 FPS).
    #[arg(long, default_value_t = 2.0)]
    pub hours: f32,
    /// Test split length in minutes: furniture shapes and approach directions unseen in training.
    #[arg(long, default_value_t = 20.0)]
    pub test_minutes: f32,
    /// Paired source/target clips (the same script in two layouts) for evaluation.
    #[arg(long, default_value_t = 60)]
    pub paired: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Frames per safetensors shard.
    #[arg(long, default_value_t = 8192)]
    pub shard_frames: usize,
    /// Replace the dataset files in a non-empty --out (other files are left alone).
    #[arg(long)]
    pub force: bool,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Perform every script in a drawn style: trunk lean from slouched to elbows on the knees,
    /// crossed or tucked legs, clasped or holding hands, turned to one side, asymmetric arms,
    /// and varied walking speed, cadence, arm swing and lean (docs/DATA.md "Variety"). Style
    /// draws come from their own RNG streams: layouts and scripts are those of the same seed
    /// without it. Off by default: the default dataset is the script average the shipped models
    /// were trained on.
    #[arg(long)]
    pub variety: bool,
    /// Also write a contact sheet PNG (one row per layout kind) here.
    #[arg(long)]
    pub sheet: Option<PathBuf>,
    /// Also write a PNG of the performance styles (one row per style) here.
    #[arg(long)]
    pub style_sheet: Option<PathBuf>,
    /// Also write a PNG of paired execution (source | target per adaptation rule) here.
    #[arg(long)]
    pub pair_sheet: Option<PathBuf>,
}

pub fn run(a: Args) -> anyhow::Result<()> {
    if let Some(n) = a.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("--threads")?;
    }
    let cfg = DatasetConfig {
        out: a.out.clone(),
        hours: a.hours,
        test_minutes: a.test_minutes,
        paired: a.paired,
        seed: a.seed,
        shard_frames: a.shard_frames,
        force: a.force,
        variety: a.variety,
    };
    let bar = Mutex::new(None::<(String, ProgressBar)>);
    let style = ProgressStyle::with_template(
        "{prefix:>7} [{bar:40}] {pos}/{len} frames {elapsed} eta {eta}",
    )
    .expect("valid template")
    .progress_chars("=> ");
    let progress = |p: Progress| {
        let Progress::Clip {
            split,
            frames,
            target,
        } = p;
        let mut b = bar.lock().expect("progress lock");
        if b.as_ref().is_none_or(|(s, _)| s != split) {
            if let Some((_, old)) = b.take() {
                old.finish();
            }
            let pb = ProgressBar::new(target.max(1) as u64)
                .with_style(style.clone())
                .with_prefix(split.to_string());
            *b = Some((split.to_string(), pb));
        }
        if let Some((_, pb)) = b.as_ref() {
            if target == 0 {
                pb.set_length(frames as u64);
            }
            pb.set_position(frames as u64);
        }
    };
    let summary = dataset::generate(&cfg, &progress)?;
    if let Some((_, pb)) = bar.lock().expect("progress lock").take() {
        pb.finish();
    }
    for (name, s) in &summary.splits {
        println!(
            "{name:>7}: {} clips, {} frames ({:.1} min), {} shards, {} dropped; rejected attempts {:?}",
            s.clips,
            s.frames,
            s.seconds / 60.0,
            s.shards.len(),
            s.dropped,
            s.rejected
        );
        let p = &s.plausibility;
        println!(
            "         penetration max {:.3} m mean {:.3}; FS max {:.4} mean {:.4}; seat gap max {:.3} m; contact agreement min {:.1} % mean {:.1} %",
            p.max_penetration,
            p.mean_penetration,
            p.max_foot_sliding,
            p.mean_foot_sliding,
            p.max_seat_gap,
            100.0 * p.min_contact_agreement,
            100.0 * p.mean_contact_agreement
        );
        println!("         per kind: {:?}", s.per_kind);
    }
    println!(
        "wrote {} in {:.1} s on {} threads",
        a.out.display(),
        summary.seconds_taken,
        summary.threads
    );
    let text = serde_json::to_string_pretty(&summary)?;
    std::fs::write(a.out.join("summary.json"), text)
        .with_context(|| format!("{}/summary.json", a.out.display()))?;
    if let Some(path) = a.sheet {
        let png = crate::synth::preview::catalog_sheet(a.seed, 4, 170)?;
        std::fs::write(&path, png).with_context(|| path.display().to_string())?;
        println!("wrote {}", path.display());
    }
    if let Some(path) = a.style_sheet {
        let png = crate::synth::preview::style_sheet(a.seed, 170)?;
        std::fs::write(&path, png).with_context(|| path.display().to_string())?;
        println!("wrote {}", path.display());
    }
    if let Some(path) = a.pair_sheet {
        let png = crate::synth::preview::pairs_sheet(a.seed, 170)?;
        std::fs::write(&path, png).with_context(|| path.display().to_string())?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
