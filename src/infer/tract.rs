//! One decoder graph on tract, driven directly: the same parse and optimisation passes as through
//! an ONNX Runtime API shim, minus its per-run copies and plan lookups, and with a second plan
//! built for batch 1.
//!
//! Why batch 1 has its own plan: with the batch axis left symbolic, tract picks its matrix
//! kernels and sizes its scratch at run time; with every shape known it does so once, at load.
//! Measured on the shipped pair (2-core AMD EPYC guest, both decoders in turn, `decoders/tract/
//! pair/1`, BENCHMARKS.md "fifth sitting: tract driven directly"): 514–565 → 422–438 µs through
//! the shim and this way. Batch 1 is every `Session::step` (the CLI, the evaluation, REST clips) and a lone stream; a
//! plan per larger size would hold another copy of the packed weights (7.5 MB for the IIW
//! decoder alone) for a smaller gain. Both plans give the same answers, bit for bit
//! (`retarget::tests::a_row_alone_answers_as_inside_a_batch_on_tract`).

use std::collections::HashMap;
use std::sync::Arc;
use tract_onnx::prelude::*;

/// A loaded graph: its plans.
pub struct TractGraph {
    /// Any batch size: a fresh run state per batch (keeping one between runs made batches of 16
    /// and 32 rows 1–3 % slower).
    any: Arc<TypedSimplePlan>,
    /// Batch 1, its run state kept between runs (8 % faster than a fresh one); `None` where the
    /// graph's batch axis is not symbolic (a graph exported for one batch size).
    one: Option<TypedSimpleState>,
    inputs: Vec<String>,
    output: String,
}

impl TractGraph {
    /// Parse and optimise the ONNX graph `bytes` for any batch size and for batch 1.
    pub fn load(bytes: &[u8]) -> TractResult<TractGraph> {
        let typed = tract_onnx::onnx()
            .model_for_read(&mut &*bytes)?
            .into_typed()?;
        let inputs = typed
            .input_outlets()?
            .iter()
            .map(|o| typed.node(o.node).name.clone())
            .collect();
        let output = typed
            .output_outlets()?
            .first()
            .map(|o| {
                typed
                    .outlet_label(*o)
                    .unwrap_or(&typed.node(o.node).name)
                    .to_string()
            })
            .ok_or_else(|| anyhow::anyhow!("the graph has no output"))?;
        // The batch axis: the first input's first dimension, whatever the exporter named it.
        let batch = match typed.input_outlets()?.first() {
            Some(&o) => match typed.outlet_fact(o)?.shape.first() {
                Some(TDim::Sym(s)) => Some(s.clone()),
                _ => None,
            },
            None => None,
        };
        let one = match batch {
            Some(b) => {
                let one = typed.set_symbols(&HashMap::from([(b, TDim::Val(1))]))?;
                Some(one.into_optimized()?.into_runnable()?.spawn()?)
            }
            None => None,
        };
        Ok(TractGraph {
            any: typed.into_optimized()?.into_runnable()?,
            one,
            inputs,
            output,
        })
    }

    /// Input names, in the graph's order.
    pub fn inputs(&self) -> &[String] {
        &self.inputs
    }

    /// The first output's name.
    pub fn output(&self) -> &str {
        &self.output
    }

    /// Run one batch of `rows` rows: `inputs` are (shape of one row, the batch's values) in
    /// [`TractGraph::inputs`] order; the first output's values are appended to `out`.
    pub fn run<'a>(
        &mut self,
        rows: usize,
        inputs: impl Iterator<Item = (&'a [usize], &'a [f32])>,
        out: &mut Vec<f32>,
    ) -> TractResult<()> {
        let values = inputs
            .map(|(row, data)| {
                let shape: TVec<usize> = std::iter::once(rows).chain(row.iter().copied()).collect();
                Ok(Tensor::from_shape(&shape, data)?.into_tvalue())
            })
            .collect::<TractResult<TVec<TValue>>>()?;
        let outputs = match (&mut self.one, rows) {
            (Some(one), 1) => one.run(values)?,
            _ => self.any.run(values)?,
        };
        let first = outputs
            .first()
            .ok_or_else(|| anyhow::anyhow!("the graph returned no output"))?;
        out.extend_from_slice(first.try_as_plain_ram()?.as_slice::<f32>()?);
        Ok(())
    }
}
