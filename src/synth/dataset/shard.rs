//! The shard writer: frames accumulate column by column and are written as one safetensors file
//! every `shard_frames`, under a temporary name renamed when complete; and the output directory
//! it owns.

use super::*;
use crate::sensing::cylinder::CYLINDER_LEN;
use crate::sensing::keypose::KEY_JOINT_COUNT;
use crate::sensing::rays::RAY_COUNT;
use crate::sensing::voxel::VOXEL_LEN;
use crate::skeleton::{EFFECTOR_COUNT, FRAME_DIM};
use crate::synth::features::{FrameFeatures, VELOCITY_HISTORY};
use safetensors::{Dtype, tensor::TensorView};
use sha2::{Digest, Sha256};

/// Accumulates frames and writes a shard every `shard_frames`.
pub(super) struct ShardWriter {
    dir: PathBuf,
    split: &'static str,
    shard_frames: usize,
    frames: usize,
    cols: Columns,
    shards: Vec<ShardMeta>,
}

#[derive(Default)]
struct Columns {
    ray_pos: Vec<u8>,
    ray_label: Vec<u8>,
    iiw: Vec<u8>,
    contact_body: Vec<u8>,
    contact_furniture: Vec<u8>,
    key_pose: Vec<u8>,
    prev_key_pose: Vec<u8>,
    root_vel_hist: Vec<u8>,
    voxel: Vec<u8>,
    cylinder: Vec<u8>,
    clip_id: Vec<u8>,
    frame: Vec<u8>,
}

fn put_f32(buf: &mut Vec<u8>, xs: &[f32]) {
    for x in xs {
        buf.extend_from_slice(&x.to_le_bytes());
    }
}

fn put_f16(buf: &mut Vec<u8>, xs: &[f32]) {
    for x in xs {
        buf.extend_from_slice(&half::f16::from_f32(*x).to_le_bytes());
    }
}

impl ShardWriter {
    pub(super) fn push(
        &mut self,
        clip_id: u32,
        frame: u32,
        f: &FrameFeatures,
    ) -> Result<(), DatasetError> {
        let c = &mut self.cols;
        put_f32(&mut c.ray_pos, &f.ray_pos);
        c.ray_label.extend_from_slice(&f.ray_label);
        put_f32(&mut c.iiw, &f.iiw);
        c.contact_body.extend_from_slice(&f.contact_body);
        c.contact_furniture.extend_from_slice(&f.contact_furniture);
        put_f32(&mut c.key_pose, &f.key_pose);
        put_f32(&mut c.prev_key_pose, &f.prev_key_pose);
        put_f32(&mut c.root_vel_hist, &f.root_vel_hist);
        put_f16(&mut c.voxel, &f.voxel);
        put_f16(&mut c.cylinder, &f.cylinder);
        c.clip_id.extend_from_slice(&clip_id.to_le_bytes());
        c.frame.extend_from_slice(&frame.to_le_bytes());
        self.frames += 1;
        if self.frames == self.shard_frames {
            self.flush()?;
        }
        Ok(())
    }

    /// Write the last, partial shard and hand over the list of shards written.
    pub(super) fn finish(&mut self) -> Result<Vec<ShardMeta>, DatasetError> {
        self.flush()?;
        Ok(std::mem::take(&mut self.shards))
    }

    fn flush(&mut self) -> Result<(), DatasetError> {
        if self.frames == 0 {
            return Ok(());
        }
        let n = self.frames;
        let name = format!("{}-{:05}.safetensors", self.split, self.shards.len());
        let path = self.dir.join(&name);
        let tmp = self.dir.join(format!("{name}.tmp"));
        let c = std::mem::take(&mut self.cols);
        let werr = |e: safetensors::SafeTensorError| DatasetError::Write {
            path: path.clone(),
            message: e.to_string(),
        };
        let tensors = vec![
            (
                "ray_pos",
                TensorView::new(Dtype::F32, vec![n, RAY_COUNT, 3], &c.ray_pos).map_err(werr)?,
            ),
            (
                "ray_label",
                TensorView::new(Dtype::U8, vec![n, RAY_COUNT], &c.ray_label).map_err(werr)?,
            ),
            (
                "iiw",
                TensorView::new(Dtype::F32, vec![n, RAY_COUNT, EFFECTOR_COUNT], &c.iiw)
                    .map_err(werr)?,
            ),
            (
                "contact_body",
                TensorView::new(Dtype::U8, vec![n, EFFECTOR_COUNT], &c.contact_body)
                    .map_err(werr)?,
            ),
            (
                "contact_furniture",
                TensorView::new(Dtype::U8, vec![n, EFFECTOR_COUNT], &c.contact_furniture)
                    .map_err(werr)?,
            ),
            (
                "key_pose",
                TensorView::new(Dtype::F32, vec![n, KEY_JOINT_COUNT, FRAME_DIM], &c.key_pose)
                    .map_err(werr)?,
            ),
            (
                "prev_key_pose",
                TensorView::new(
                    Dtype::F32,
                    vec![n, KEY_JOINT_COUNT, FRAME_DIM],
                    &c.prev_key_pose,
                )
                .map_err(werr)?,
            ),
            (
                "root_vel_hist",
                TensorView::new(Dtype::F32, vec![n, VELOCITY_HISTORY, 3], &c.root_vel_hist)
                    .map_err(werr)?,
            ),
            (
                "voxel",
                TensorView::new(Dtype::F16, vec![n, VOXEL_LEN], &c.voxel).map_err(werr)?,
            ),
            (
                "cylinder",
                TensorView::new(Dtype::F16, vec![n, CYLINDER_LEN], &c.cylinder).map_err(werr)?,
            ),
            (
                "clip_id",
                TensorView::new(Dtype::U32, vec![n], &c.clip_id).map_err(werr)?,
            ),
            (
                "frame",
                TensorView::new(Dtype::U32, vec![n], &c.frame).map_err(werr)?,
            ),
        ];
        // No free-form metadata: safetensors writes it from a HashMap, whose order would make
        // the bytes differ between runs. The manifest carries it instead.
        let bytes = safetensors::serialize(tensors, None).map_err(werr)?;
        std::fs::write(&tmp, &bytes).map_err(io(&tmp))?;
        std::fs::rename(&tmp, &path).map_err(io(&path))?;
        self.shards.push(ShardMeta {
            file: name,
            frames: n,
            sha256: hex::encode(Sha256::digest(&bytes)),
        });
        self.frames = 0;
        Ok(())
    }
}

/// Files this writer owns in an output directory (what `--force` may remove).
fn ours(name: &str) -> bool {
    name == "manifest.json"
        || name == "summary.json"
        || name.ends_with(".safetensors")
        || name.ends_with(".safetensors.tmp")
        || name == "manifest.json.tmp"
}

pub(super) fn prepare_dir(cfg: &DatasetConfig) -> Result<(), DatasetError> {
    let dir = &cfg.out;
    if dir.exists() {
        let entries: Vec<_> = std::fs::read_dir(dir)
            .map_err(io(dir))?
            .collect::<Result<_, _>>()
            .map_err(io(dir))?;
        if !entries.is_empty() {
            if !cfg.force {
                return Err(DatasetError::NotEmpty(dir.clone()));
            }
            for e in entries {
                let name = e.file_name().to_string_lossy().into_owned();
                if ours(&name) {
                    std::fs::remove_file(e.path()).map_err(io(&e.path()))?;
                }
            }
        }
    } else {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
    }
    Ok(())
}

pub(super) fn writer(cfg: &DatasetConfig, split: &'static str) -> ShardWriter {
    ShardWriter {
        dir: cfg.out.clone(),
        split,
        shard_frames: cfg.shard_frames,
        frames: 0,
        cols: Columns::default(),
        shards: Vec::new(),
    }
}
