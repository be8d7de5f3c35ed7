//! One ONNX decoder on either backend: tract, compiled in and driven directly (the default,
//! builds anywhere; `infer/tract.rs`), or a native ONNX Runtime loaded at run time behind `ort`.
//! ONNX Runtime is process-global (ort keeps one API table per process): it is loaded once, at
//! start-up, from one library.

use super::fold::{self, LabelTable};
use super::metadata::DecoderMeta;
use super::tract::TractGraph;
use super::{Condition, InferError};
use crate::scene::label::LABEL_COUNT;
use crate::sensing::cylinder::CYLINDER_LEN;
use crate::sensing::keypose::KEY_POSE_LEN;
use crate::sensing::rays::RAY_COUNT;
use crate::sensing::voxel::VOXEL_LEN;
use crate::skeleton::EFFECTOR_COUNT;
use ort::session::builder::GraphOptimizationLevel;
use ort::session::{Session, SessionInputValue};
use ort::value::{Shape, TensorRef};
use smallvec::SmallVec;
use std::borrow::Cow;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

/// Which ONNX implementation runs the decoders.
#[derive(Clone, Debug, PartialEq)]
pub enum Backend {
    /// tract, compiled in (the embedded default).
    Tract,
    /// Native ONNX Runtime (1.31), loaded from `dylib` or else `ORT_DYLIB_PATH`.
    OnnxRuntime {
        dylib: Option<PathBuf>,
        /// Intra-op threads per session (1 is best on a busy box: batching gives the throughput).
        threads: usize,
    },
}

impl Backend {
    pub fn name(&self) -> &'static str {
        match self {
            Backend::Tract => "tract",
            Backend::OnnxRuntime { .. } => "onnxruntime",
        }
    }

    /// `tract` or `onnxruntime` (`ort` also accepted), as on the command line.
    pub fn parse(
        name: &str,
        dylib: Option<PathBuf>,
        threads: usize,
    ) -> Result<Backend, InferError> {
        match name {
            "tract" => Ok(Backend::Tract),
            "onnxruntime" | "ort" => Ok(Backend::OnnxRuntime { dylib, threads }),
            other => Err(InferError::Backend(format!(
                "unknown backend `{other}` (expected `tract` or `onnxruntime`)"
            ))),
        }
    }
}

/// The outcome of loading ONNX Runtime, the one attempt per process.
static ORT_INIT: OnceLock<Result<(), String>> = OnceLock::new();
static ENV: OnceLock<ort::environment::Environment> = OnceLock::new();

/// Make `backend` ready in this process. tract needs nothing. ONNX Runtime is loaded by the first
/// call, from its library; later calls reuse it, whatever library they name (ort's API table
/// cannot be swapped).
pub fn init(backend: &Backend) -> Result<(), InferError> {
    let Backend::OnnxRuntime { dylib, .. } = backend else {
        return Ok(());
    };
    ORT_INIT
        .get_or_init(|| init_ort(dylib.as_deref()))
        .clone()
        .map_err(InferError::Backend)
}

/// Load ONNX Runtime from `dylib`, else from `ORT_DYLIB_PATH`.
fn init_ort(dylib: Option<&Path>) -> Result<(), String> {
    let path = match dylib {
        Some(p) => p.to_path_buf(),
        None => std::env::var_os("ORT_DYLIB_PATH")
            .map(PathBuf::from)
            .ok_or(
                "the onnxruntime backend needs --ort-dylib or ORT_DYLIB_PATH (the PyPI wheel \
             onnxruntime==1.31.1 ships onnxruntime/capi/libonnxruntime.so.1.31.1)",
            )?,
    };
    if !path.is_file() {
        return Err(format!(
            "ONNX Runtime library {} does not exist",
            path.display()
        ));
    }
    let env = ort::init_from(&path)
        .map_err(|e| format!("cannot load ONNX Runtime from {}: {e}", path.display()))?
        .with_name("interfacerays")
        .build()
        .map_err(|e| format!("ONNX Runtime environment: {e}"))?;
    let _ = ENV.set(env);
    Ok(())
}

/// A decoder input, by the name the training package exports (`ModelConfig.input_names`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    RayPos,
    RayLabel,
    /// E^label through the folded one-hot block: its table's sum per row (`infer::fold`).
    RayLabelSum,
    Voxel,
    Cylinder,
    ContactBody,
    ContactFurniture,
    PrevKeyPose,
    RootVelHist,
    Iiw,
    Z,
}

impl Input {
    pub fn from_name(name: &str) -> Option<Input> {
        Some(match name {
            "ray_pos" => Input::RayPos,
            "ray_label_onehot" => Input::RayLabel,
            fold::SUM_INPUT => Input::RayLabelSum,
            "voxel" => Input::Voxel,
            "cylinder" => Input::Cylinder,
            "contact_body" => Input::ContactBody,
            "contact_furniture_onehot" => Input::ContactFurniture,
            "prev_key_pose" => Input::PrevKeyPose,
            "root_vel_hist" => Input::RootVelHist,
            "iiw" => Input::Iiw,
            "z" => Input::Z,
            _ => return None,
        })
    }

    /// Per-row shape (without the batch axis); empty for `z`.
    fn row_shape(self) -> &'static [usize] {
        // Static tables so the shapes can be borrowed without allocating per run.
        const RAYS3: [usize; 2] = [RAY_COUNT, 3];
        const RAYSL: [usize; 2] = [RAY_COUNT, LABEL_COUNT];
        const RAYSE: [usize; 2] = [RAY_COUNT, EFFECTOR_COUNT];
        const VOX: [usize; 1] = [VOXEL_LEN];
        const CYL: [usize; 1] = [CYLINDER_LEN];
        const CB: [usize; 1] = [EFFECTOR_COUNT];
        const CF: [usize; 1] = [EFFECTOR_COUNT * LABEL_COUNT];
        const KP: [usize; 1] = [KEY_POSE_LEN];
        const RV: [usize; 1] = [30];
        match self {
            Input::RayPos => &RAYS3,
            Input::RayLabel => &RAYSL,
            Input::Voxel => &VOX,
            Input::Cylinder => &CYL,
            Input::ContactBody => &CB,
            Input::ContactFurniture => &CF,
            Input::PrevKeyPose => &KP,
            Input::RootVelHist => &RV,
            Input::Iiw => &RAYSE,
            // The widths of z and of the label sum come from the model (`Decoder::row_len`).
            Input::Z | Input::RayLabelSum => &[],
        }
    }
}

/// A decoder graph loaded on its backend.
enum Graph {
    Ort(Session),
    Tract(Box<TractGraph>),
}

impl Graph {
    /// Load the ONNX graph `bytes` on `backend`; with its input names (in its order) and its
    /// first output's name.
    fn open(bytes: &[u8], backend: &Backend) -> Result<(Graph, Vec<String>, String), String> {
        let threads = match backend {
            Backend::Tract => {
                let g =
                    TractGraph::load(bytes).map_err(|e| format!("cannot load the graph: {e}"))?;
                let (inputs, output) = (g.inputs().to_vec(), g.output().to_string());
                return Ok((Graph::Tract(Box::new(g)), inputs, output));
            }
            Backend::OnnxRuntime { threads, .. } => (*threads).max(1),
        };
        let env = ENV
            .get()
            .ok_or("the inference backend is not initialised")?;
        let options = |e: ort::Error| format!("session options: {e}");
        let session = Session::builder(env)
            .map_err(options)?
            .with_optimization_level(GraphOptimizationLevel::Level3)
            .map_err(|e| options(e.into()))?
            .with_intra_threads(threads)
            .map_err(|e| options(e.into()))?
            .with_inter_threads(1)
            .map_err(|e| options(e.into()))?
            // Spinning threads steal the cores the solver and other sessions need.
            .with_intra_op_spinning(false)
            .map_err(|e| options(e.into()))?
            .commit_from_memory(bytes)
            .map_err(|e| format!("cannot load the graph: {e}"))?;
        let inputs = session
            .inputs()
            .iter()
            .map(|o| o.name().to_string())
            .collect();
        let output = session
            .outputs()
            .first()
            .map(|o| o.name().to_string())
            .ok_or("has no output")?;
        Ok((Graph::Ort(session), inputs, output))
    }
}

struct Running {
    graph: Graph,
    /// One batch buffer per input, reused across runs.
    buffers: Vec<Vec<f32>>,
}

/// One loaded decoder (IIW or key pose).
pub struct Decoder {
    pub file: PathBuf,
    pub meta: DecoderMeta,
    pub inputs: Vec<(String, Input)>,
    pub output: String,
    pub output_len: usize,
    pub bytes: usize,
    /// The one-hot block of E^label taken out of the graph at load, if it had one.
    label_table: Option<LabelTable>,
    running: Mutex<Running>,
}

impl Decoder {
    /// Load `path` on the (already initialised) backend and check its metadata and signature,
    /// with E^label's one-hot block folded into a table where the graph has one (`infer::fold`).
    pub fn load(path: &Path, backend: &Backend, expect_kind: &str) -> Result<Decoder, InferError> {
        Decoder::load_with(path, backend, expect_kind, true)
    }

    /// The graph exactly as exported, nothing folded: the reference the folded one is checked
    /// against.
    pub fn load_as_exported(
        path: &Path,
        backend: &Backend,
        expect_kind: &str,
    ) -> Result<Decoder, InferError> {
        Decoder::load_with(path, backend, expect_kind, false)
    }

    fn load_with(
        path: &Path,
        backend: &Backend,
        expect_kind: &str,
        fold_labels: bool,
    ) -> Result<Decoder, InferError> {
        init(backend)?;
        let file = path.display().to_string();
        let bad = |msg: String| InferError::Model {
            file: file.clone(),
            msg,
        };
        let bytes = std::fs::read(path).map_err(|e| bad(format!("cannot read: {e}")))?;
        let meta = DecoderMeta::parse(path, &bytes)?;
        if meta.kind != expect_kind {
            return Err(bad(format!(
                "is a `{}` model, expected `{expect_kind}`",
                meta.kind
            )));
        }
        let folded = match fold_labels {
            true => fold::fold_label_block(&bytes).map_err(bad)?,
            false => None,
        };
        let (graph, label_table) = match folded {
            Some((graph, table)) => (Cow::Owned(graph), Some(table)),
            None => (Cow::Borrowed(bytes.as_slice()), None),
        };
        let (graph, names, output) = Graph::open(&graph, backend).map_err(bad)?;
        let mut inputs = Vec::new();
        for name in names {
            let input = Input::from_name(&name).ok_or_else(|| {
                bad(format!(
                    "unknown input `{name}` (not a feature this server computes)"
                ))
            })?;
            inputs.push((name, input));
        }
        if label_table.is_none() && inputs.iter().any(|(_, i)| *i == Input::RayLabelSum) {
            return Err(bad(format!(
                "input `{}` is the server's own, made by folding `{}`",
                fold::SUM_INPUT,
                fold::ONEHOT_INPUT
            )));
        }
        if !inputs.iter().any(|(_, i)| *i == Input::Z) {
            return Err(bad("has no `z` input".into()));
        }
        let output_len = match expect_kind {
            "iiw" => RAY_COUNT * EFFECTOR_COUNT,
            _ => KEY_POSE_LEN,
        };
        let buffers = vec![Vec::new(); inputs.len()];
        Ok(Decoder {
            file: path.to_path_buf(),
            meta,
            inputs,
            output,
            output_len,
            bytes: bytes.len(),
            label_table,
            running: Mutex::new(Running { graph, buffers }),
        })
    }

    /// Whether the graph reads `input` (the folded label sum counts as E^label).
    pub fn needs(&self, input: Input) -> bool {
        let reads = |i: Input| match i {
            Input::RayLabelSum => Input::RayLabel,
            other => other,
        };
        self.inputs.iter().any(|(_, i)| reads(*i) == input)
    }

    /// E^label's one-hot block, where it was folded into a table at load.
    pub fn label_table(&self) -> Option<&LabelTable> {
        self.label_table.as_ref()
    }

    /// The shape of one row of `input`; z and the label sum take theirs from the model.
    fn row_shape(&self, input: Input) -> &[usize] {
        match input {
            Input::Z => std::slice::from_ref(&self.meta.latent_dim),
            // `load` refuses this input without a table.
            Input::RayLabelSum => self.label_table.as_ref().map_or(&[0], LabelTable::shape),
            _ => input.row_shape(),
        }
    }

    /// The batch's values of `input`, row after row, into `buf`.
    fn pack(
        &self,
        input: Input,
        rows: &[&Condition],
        iiw: &[f32],
        z: impl Fn(&Condition) -> &[f32],
        buf: &mut Vec<f32>,
    ) -> Result<(), String> {
        let len: usize = self.row_shape(input).iter().product();
        buf.clear();
        buf.reserve(rows.len() * len);
        for (r, row) in rows.iter().enumerate() {
            let src: &[f32] = match input {
                Input::RayLabelSum => {
                    let (x, start) = (&row.ray_label_onehot, buf.len());
                    // `load` refuses this input without a table.
                    let t = self.label_table.as_ref().ok_or("no label table")?;
                    if x.len() != t.entries() {
                        return Err(format!(
                            "row {r}: input RayLabel has {} values, the model takes {}",
                            x.len(),
                            t.entries()
                        ));
                    }
                    buf.resize(start + len, 0.0);
                    t.sum_into(x, &mut buf[start..]);
                    continue;
                }
                Input::RayPos => &row.ray_pos,
                Input::RayLabel => &row.ray_label_onehot,
                Input::Voxel => &row.voxel,
                Input::Cylinder => &row.cylinder,
                Input::ContactBody => &row.contact_body,
                Input::ContactFurniture => &row.contact_furniture_onehot,
                Input::PrevKeyPose => &row.prev_key_pose,
                Input::RootVelHist => &row.root_vel_hist,
                Input::Iiw => iiw.get(r * len..(r + 1) * len).unwrap_or(&[]),
                Input::Z => z(row),
            };
            if input == Input::Z && src.is_empty() {
                buf.resize(buf.len() + len, 0.0); // z = 0: the deterministic default
            } else if src.len() != len {
                return Err(format!(
                    "row {r}: input {input:?} has {} values, the model takes {len}",
                    src.len()
                ));
            } else {
                buf.extend_from_slice(src);
            }
        }
        Ok(())
    }

    /// Run a batch. `iiw` holds the rows' Ê^IIW back to back, as the IIW decoder writes them
    /// (only read if this decoder takes it); `z` picks the latent of each row. Writes
    /// `rows.len() × output_len` values to `out`.
    pub fn run(
        &self,
        rows: &[&Condition],
        iiw: &[f32],
        z: impl Fn(&Condition) -> &[f32],
        out: &mut Vec<f32>,
    ) -> Result<(), InferError> {
        let b = rows.len();
        out.clear();
        if b == 0 {
            return Ok(());
        }
        let err = |msg: String| InferError::Run {
            file: self.file.display().to_string(),
            msg,
        };
        let mut guard = self
            .running
            .lock()
            .map_err(|_| err("decoder poisoned by a panic".into()))?;
        let Running { graph, buffers } = &mut *guard;
        for ((_, input), buf) in self.inputs.iter().zip(buffers.iter_mut()) {
            self.pack(*input, rows, iiw, &z, buf).map_err(err)?;
        }
        let shapes = self.inputs.iter().map(|(_, input)| self.row_shape(*input));
        let inputs = shapes.zip(buffers.iter().map(Vec::as_slice));
        let ran = match graph {
            Graph::Tract(g) => g.run(b, inputs, out).map_err(|e| e.to_string()),
            Graph::Ort(session) => run_ort(session, b, inputs, out).map_err(|e| e.to_string()),
        };
        ran.map_err(|e| err(format!("inference failed: {e}")))?;
        if out.len() != b * self.output_len {
            return Err(err(format!(
                "output {} has {} values, expected {b} × {}",
                self.output,
                out.len(),
                self.output_len
            )));
        }
        Ok(())
    }
}

/// One batch on ONNX Runtime: inputs positional, in the session's own order (no names to look
/// up), their values borrowed; the first output appended to `out`.
fn run_ort<'a>(
    session: &mut Session,
    rows: usize,
    inputs: impl Iterator<Item = (&'a [usize], &'a [f32])>,
    out: &mut Vec<f32>,
) -> Result<(), ort::Error> {
    let mut values: SmallVec<[SessionInputValue<'_>; 8]> = SmallVec::new();
    for (row, buf) in inputs {
        // [batch, row shape...]: `Shape` keeps up to four dimensions inline, no allocation.
        let shape = Shape::new(
            std::iter::once(rows)
                .chain(row.iter().copied())
                .map(|d| d as i64),
        );
        values.push(TensorRef::from_array_view((shape, buf))?.into());
    }
    let outputs = session.run(&values[..])?;
    let (_, data) = outputs[0].try_extract_tensor::<f32>()?;
    out.extend_from_slice(data);
    Ok(())
}
