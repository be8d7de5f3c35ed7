//! E^label's one-hot block of a geometry encoder's first layer, taken out of the graph at load
//! and summed here from a table (docs/ARCHITECTURE.md, "Inference").
//!
//! The layer multiplies the normalised one-hot `(x − m) / s` (540 rays × 6 labels) by a
//! 3240-column block of its weights. That is `x · (W / s)` plus a constant `−(m / s) · W`, so the
//! block becomes a table of 3240 rows whose one-hot sum (540 of them, one per ray) is fed to the
//! graph as an input, and the constant goes into the bias. The answer is the same sum in another
//! order. Why: the two decoders' weights (15.5 MB) do not stay in this machine's cache together,
//! so each batch streams them in again; the block is 3.3 MB of them, and a frame reads about a
//! sixtieth of it ([`LabelTable`]; BENCHMARKS.md, "E^label's one-hot block folded into a table";
//! docs/ARCHITECTURE.md, "Inference").
//!
//! A graph of any other shape (another variant, another exporter) is left as it is.

use prost::Message;
use tract_onnx::pb::tensor_shape_proto::{Dimension, dimension};
use tract_onnx::pb::type_proto::{Tensor, Value};
use tract_onnx::pb::{
    AttributeProto, GraphProto, ModelProto, NodeProto, TensorProto, TensorShapeProto, TypeProto,
    ValueInfoProto,
};

/// The graph input the table replaces.
pub const ONEHOT_INPUT: &str = "ray_label_onehot";
/// The graph input it becomes: the table's sum per row, `[batch, width]`.
pub const SUM_INPUT: &str = "interfacerays.ray_label_sum";

/// ONNX `TensorProto.DataType.FLOAT`.
const FLOAT: i32 = 1;

/// `W / s` of the one-hot block, one row of `width` per one-hot entry, each ray's rows less the
/// row of its most frequent label (whose sum is in the bias).
///
/// A ray holds one label, and the normaliser's mean of each entry is that label's frequency over
/// the training rays (MODEL_CARD.md): 90 % of rays show their most frequent one, so a frame
/// reads about 55 rows of the table, not 540.
#[derive(Debug)]
pub struct LabelTable {
    width: usize,
    /// Labels per ray.
    labels: usize,
    /// Each ray's most frequent label.
    common: Vec<usize>,
    /// `T[ray, l] − T[ray, common]`.
    rows: Vec<f32>,
    /// `T[ray, common]`, for a ray whose entries do not sum to one.
    base: Vec<f32>,
}

impl LabelTable {
    /// Values per row: the encoder's first hidden layer.
    pub fn width(&self) -> usize {
        self.width
    }

    /// The shape of one row of its sum, `[width]`.
    pub fn shape(&self) -> &[usize] {
        std::slice::from_ref(&self.width)
    }

    /// One-hot entries the table covers (540 × 6).
    pub fn entries(&self) -> usize {
        self.common.len() * self.labels
    }

    /// `Σ_j x_j · T_j` (less the bias's share) into `out` (`width` values, overwritten), for any
    /// `x`: the zeros and each ray's common label cost nothing.
    pub fn sum_into(&self, x: &[f32], out: &mut [f32]) {
        out.fill(0.0);
        let (w, n) = (self.width, self.labels);
        let rays = x.chunks_exact(n).zip(self.rows.chunks_exact(w * n));
        for ((xs, rows), (&common, base)) in
            rays.zip(self.common.iter().zip(self.base.chunks_exact(w)))
        {
            let mut total = 0.0;
            for (l, (&xl, row)) in xs.iter().zip(rows.chunks_exact(w)).enumerate() {
                total += xl;
                if xl != 0.0 && l != common {
                    add(out, row, xl);
                }
            }
            if total != 1.0 {
                add(out, base, total - 1.0);
            }
        }
    }
}

/// `out += k · row`, eight lanes at a time (a shape the compiler keeps in vector registers).
#[inline(always)]
fn add(out: &mut [f32], row: &[f32], k: f32) {
    let mut o = out.chunks_exact_mut(8);
    let mut r = row.chunks_exact(8);
    for (o8, r8) in (&mut o).zip(&mut r) {
        let mut a = [0.0f32; 8];
        a.copy_from_slice(o8);
        for (a, &t) in a.iter_mut().zip(r8) {
            *a += k * t;
        }
        o8.copy_from_slice(&a);
    }
    for (a, &t) in o.into_remainder().iter_mut().zip(r.remainder()) {
        *a += k * t;
    }
}

/// The model at `bytes` with the one-hot block taken out, and its table; `None` where the graph
/// has not the exported shape (Sub → Div → Reshape → last input of a Concat → Gemm with
/// `transB`), which then runs as it is.
pub fn fold_label_block(bytes: &[u8]) -> Result<Option<(Vec<u8>, LabelTable)>, String> {
    let mut model = ModelProto::decode(bytes).map_err(|e| format!("not an ONNX model: {e}"))?;
    let Some(graph) = model.graph.as_mut() else {
        return Ok(None);
    };
    let Some(chain) = Chain::find(graph) else {
        return Ok(None);
    };
    let Some((table, weight, bias)) = chain.split(graph) else {
        return Ok(None);
    };
    chain.rewrite(graph, weight, bias, table.width);
    Ok(Some((model.encode_to_vec(), table)))
}

/// Node indices and tensor names of the pattern, found before anything changes.
struct Chain {
    sub: usize,
    div: usize,
    reshape: usize,
    concat: usize,
    gemm: usize,
    mean: String,
    std: String,
}

impl Chain {
    fn find(g: &GraphProto) -> Option<Chain> {
        g.input.iter().find(|i| i.name == ONEHOT_INPUT)?;
        let only = |name: &str| {
            let mut users = g.node.iter().enumerate();
            let (k, n) = users.find(|(_, n)| n.input.iter().any(|i| i == name))?;
            let more = users.any(|(_, n)| n.input.iter().any(|i| i == name));
            (!more && n.input.first().map(String::as_str) == Some(name)).then_some((k, n))
        };
        let (sub, n_sub) = only(ONEHOT_INPUT).filter(|(_, n)| n.op_type == "Sub")?;
        let (div, n_div) = only(n_sub.output.first()?).filter(|(_, n)| n.op_type == "Div")?;
        let (reshape, n_rs) =
            only(n_div.output.first()?).filter(|(_, n)| n.op_type == "Reshape")?;
        let rs_out = n_rs.output.first()?;
        let concat = g.node.iter().position(|n| {
            n.op_type == "Concat"
                && n.input.last() == Some(rs_out)
                && matches!(int_attr(n, "axis"), Some(1) | Some(-1))
        })?;
        let users = g.node.iter().filter(|n| n.input.contains(rs_out)).count();
        let (gemm, n_gemm) =
            only(g.node[concat].output.first()?).filter(|(_, n)| n.op_type == "Gemm")?;
        let plain = int_attr(n_gemm, "transA").unwrap_or(0) == 0
            && int_attr(n_gemm, "transB") == Some(1)
            && float_attr(n_gemm, "alpha").unwrap_or(1.0) == 1.0
            && float_attr(n_gemm, "beta").unwrap_or(1.0) == 1.0
            && n_gemm.input.len() == 3;
        (users == 1 && plain).then(|| Chain {
            sub,
            div,
            reshape,
            concat,
            gemm,
            mean: n_sub.input[1].clone(),
            std: n_div.input[1].clone(),
        })
    }

    /// The table, and the Gemm's weight without the block and its bias with the constant.
    fn split(&self, g: &GraphProto) -> Option<(LabelTable, TensorProto, TensorProto)> {
        let gemm = &g.node[self.gemm];
        let mean = floats(initializer(g, &self.mean)?)?;
        let std = floats(initializer(g, &self.std)?)?;
        let w_t = initializer(g, &gemm.input[1])?;
        let w = floats(w_t)?;
        let b = floats(initializer(g, &gemm.input[2])?)?;
        let [h, cols] = <[i64; 2]>::try_from(w_t.dims.as_slice()).ok()?;
        let (h, cols, n) = (
            usize::try_from(h).ok()?,
            usize::try_from(cols).ok()?,
            mean.len(),
        );
        // The normalisation must be per entry of the one-hot (not broadcast), and the block the
        // Concat's last `n` columns.
        let (rays, labels) = onehot_shape(g)?;
        let fits = n == rays * labels && std.len() == n && n <= cols;
        if !fits || b.len() != h || w.len() != h * cols {
            return None;
        }
        let keep = cols - n;
        let common: Vec<usize> = mean
            .chunks_exact(labels)
            .map(|m| (0..labels).fold(0, |best, l| if m[l] > m[best] { l } else { best }))
            .collect();
        let mut rows = vec![0.0f32; n * h];
        let mut kept = Vec::with_capacity(h * keep);
        let mut bias = b;
        for (r, wr) in w.chunks_exact(cols).enumerate() {
            kept.extend_from_slice(&wr[..keep]);
            let mut constant = 0.0f64;
            for (j, &wj) in wr[keep..].iter().enumerate() {
                rows[j * h + r] = wj / std[j];
                constant += f64::from(wj) * f64::from(mean[j] / std[j]);
            }
            bias[r] = (f64::from(bias[r]) - constant) as f32;
        }
        // Each ray's common row moves into the bias (a ray holds exactly one label).
        let mut base = Vec::with_capacity(rays * h);
        for (ray, &c) in rows.chunks_exact_mut(labels * h).zip(&common) {
            let at = base.len();
            base.extend_from_slice(&ray[c * h..(c + 1) * h]);
            for row in ray.chunks_exact_mut(h) {
                row.iter_mut().zip(&base[at..]).for_each(|(t, b)| *t -= b);
            }
        }
        for (r, bias) in bias.iter_mut().enumerate() {
            let common: f64 = base.chunks_exact(h).map(|t| f64::from(t[r])).sum();
            *bias = (f64::from(*bias) + common) as f32;
        }
        let table = LabelTable {
            width: h,
            labels,
            common,
            rows,
            base,
        };
        let name = |suffix: &str| format!("{}.{suffix}", gemm.input[1]);
        Some((
            table,
            tensor(name("without_label"), vec![h as i64, keep as i64], &kept),
            tensor(name("bias_with_label"), vec![h as i64], &bias),
        ))
    }

    fn rewrite(&self, g: &mut GraphProto, weight: TensorProto, bias: TensorProto, width: usize) {
        let out = g.node[self.gemm].output[0].clone();
        let partial = format!("{out}.without_label");
        // Every name the removed or changed nodes wrote or read: an initializer among them
        // that nothing reads any more goes (ONNX Runtime warns of each one it finds unused).
        let gone = [self.sub, self.div, self.reshape];
        let old: Vec<String> = [self.sub, self.div, self.reshape, self.concat, self.gemm]
            .iter()
            .flat_map(|&k| g.node[k].output.clone())
            .chain(gone.iter().flat_map(|&k| g.node[k].input.clone()))
            .chain(g.node[self.gemm].input[1..].iter().cloned())
            .collect();
        let gemm = &mut g.node[self.gemm];
        gemm.input[1] = weight.name.clone();
        gemm.input[2] = bias.name.clone();
        gemm.output[0] = partial.clone();
        g.node[self.concat].input.pop();
        g.node.insert(
            self.gemm + 1,
            NodeProto {
                input: vec![partial, SUM_INPUT.into()],
                output: vec![out],
                name: format!("{SUM_INPUT}.add"),
                op_type: "Add".into(),
                ..Default::default()
            },
        );
        let mut gone = gone;
        gone.sort_unstable();
        for k in gone.into_iter().rev() {
            g.node.remove(k);
        }
        g.initializer.extend([weight, bias]);
        let used = |name: &String| g.node.iter().any(|n| n.input.contains(name));
        let unused: Vec<String> = old.iter().filter(|n| !used(n)).cloned().collect();
        g.initializer.retain(|t| !unused.contains(&t.name));
        // Shapes recorded for what changed or went would contradict the new graph.
        g.value_info.retain(|v| !old.contains(&v.name));
        let input = g.input.iter_mut().find(|i| i.name == ONEHOT_INPUT);
        if let Some(i) = input {
            *i = sum_input(batch_dim(i), width);
        }
    }
}

/// The first (batch) dimension `input` declares, as the exporter named it.
fn batch_dim(input: &ValueInfoProto) -> Dimension {
    let declared = match input.r#type.as_ref().and_then(|t| t.value.as_ref()) {
        Some(Value::TensorType(t)) => t.shape.as_ref().and_then(|s| s.dim.first()).cloned(),
        _ => None,
    };
    declared.unwrap_or_default()
}

/// `[batch, width]` float, `batch` the one-hot input's own first dimension, so that every input
/// of the graph names its batch axis alike.
fn sum_input(batch: Dimension, width: usize) -> ValueInfoProto {
    let dim = |v| Dimension {
        value: Some(v),
        ..Default::default()
    };
    ValueInfoProto {
        name: SUM_INPUT.into(),
        r#type: Some(TypeProto {
            value: Some(Value::TensorType(Tensor {
                elem_type: FLOAT,
                shape: Some(TensorShapeProto {
                    dim: vec![batch, dim(dimension::Value::DimValue(width as i64))],
                }),
            })),
            ..Default::default()
        }),
        ..Default::default()
    }
}

/// Rays and labels per ray of the one-hot input (540, 6), from the graph's declared shape
/// `[batch, rays, labels]`.
fn onehot_shape(g: &GraphProto) -> Option<(usize, usize)> {
    let input = g.input.iter().find(|i| i.name == ONEHOT_INPUT)?;
    let Some(Value::TensorType(t)) = input.r#type.as_ref()?.value.as_ref() else {
        return None;
    };
    let dims: Vec<usize> = t
        .shape
        .as_ref()?
        .dim
        .get(1..)?
        .iter()
        .map(|d| match d.value {
            Some(dimension::Value::DimValue(v)) => usize::try_from(v).ok().filter(|&v| v > 0),
            _ => None,
        })
        .collect::<Option<_>>()?;
    match dims[..] {
        [rays, labels] => Some((rays, labels)),
        _ => None,
    }
}

fn attr<'a>(n: &'a NodeProto, name: &str) -> Option<&'a AttributeProto> {
    n.attribute.iter().find(|a| a.name == name)
}

fn int_attr(n: &NodeProto, name: &str) -> Option<i64> {
    attr(n, name).map(|a| a.i)
}

fn float_attr(n: &NodeProto, name: &str) -> Option<f32> {
    attr(n, name).map(|a| a.f)
}

fn initializer<'a>(g: &'a GraphProto, name: &str) -> Option<&'a TensorProto> {
    g.initializer.iter().find(|t| t.name == name)
}

/// A float tensor's values, from `raw_data` (little-endian) or `float_data`; `None` for any
/// other type or for data kept outside the file.
fn floats(t: &TensorProto) -> Option<Vec<f32>> {
    if t.data_type != FLOAT || t.data_location.unwrap_or(0) != 0 {
        return None;
    }
    if t.raw_data.is_empty() {
        return Some(t.float_data.clone());
    }
    let raw = t.raw_data.chunks_exact(4);
    (raw.remainder().is_empty()).then(|| {
        raw.map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect()
    })
}

fn tensor(name: String, dims: Vec<i64>, values: &[f32]) -> TensorProto {
    TensorProto {
        name,
        dims,
        data_type: FLOAT,
        raw_data: values.iter().flat_map(|v| v.to_le_bytes()).collect(),
        ..Default::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tract_onnx::pb::attribute_proto::AttributeType;

    /// Rays × labels of the small graph, and the other geometry input's width.
    const RAYS: usize = 2;
    const LABELS: usize = 3;
    const POS: usize = 2;
    const H: usize = 4;
    const N: usize = RAYS * LABELS;

    fn input(name: &str, dims: &[i64]) -> ValueInfoProto {
        let batch = Dimension {
            value: Some(dimension::Value::DimParam("n".into())),
            ..Default::default()
        };
        let mut v = sum_input(batch, 0);
        v.name = name.into();
        if let Some(Value::TensorType(t)) = v.r#type.as_mut().and_then(|t| t.value.as_mut()) {
            let shape = t.shape.as_mut().unwrap();
            shape.dim.truncate(1);
            for &d in dims {
                shape.dim.push(Dimension {
                    value: Some(dimension::Value::DimValue(d)),
                    ..Default::default()
                });
            }
        }
        v
    }

    fn node(op: &str, input: &[&str], output: &str, attrs: &[(&str, i64)]) -> NodeProto {
        NodeProto {
            op_type: op.into(),
            input: input.iter().map(|s| s.to_string()).collect(),
            output: vec![output.into()],
            attribute: attrs
                .iter()
                .map(|&(name, i)| AttributeProto {
                    name: name.into(),
                    i,
                    r#type: AttributeType::Int as i32,
                    ..Default::default()
                })
                .collect(),
            ..Default::default()
        }
    }

    /// Values that are not round numbers, so that a swapped index shows.
    fn values(n: usize, seed: f32) -> Vec<f32> {
        (0..n).map(|i| (seed + i as f32 * 0.37).sin()).collect()
    }

    /// The exporter's shape, small: `pos` [B, POS] and the one-hot [B, RAYS, LABELS], normalised,
    /// flattened, concatenated (`label_last` picks the order) and through a Gemm with `transB`.
    fn model(label_last: bool, trans_b: i64) -> ModelProto {
        let std: Vec<f32> = values(N, 2.0).iter().map(|v| 0.5 + v.abs()).collect();
        let concat = match label_last {
            true => ["pos", "flat"],
            false => ["flat", "pos"],
        };
        ModelProto {
            ir_version: 10,
            graph: Some(GraphProto {
                input: vec![
                    input("pos", &[POS as i64]),
                    input(ONEHOT_INPUT, &[RAYS as i64, LABELS as i64]),
                ],
                node: vec![
                    node("Sub", &[ONEHOT_INPUT, "mean"], "sub", &[]),
                    node("Div", &["sub", "std"], "div", &[]),
                    node("Reshape", &["div", "shape"], "flat", &[]),
                    node("Concat", &concat, "cat", &[("axis", -1)]),
                    node("Gemm", &["cat", "w", "b"], "y", &[("transB", trans_b)]),
                ],
                initializer: vec![
                    tensor(
                        "mean".into(),
                        vec![RAYS as i64, LABELS as i64],
                        &values(N, 1.0),
                    ),
                    tensor("std".into(), vec![RAYS as i64, LABELS as i64], &std),
                    tensor(
                        "w".into(),
                        vec![H as i64, (POS + N) as i64],
                        &values(H * (POS + N), 3.0),
                    ),
                    tensor("b".into(), vec![H as i64], &values(H, 4.0)),
                ],
                ..Default::default()
            }),
            ..Default::default()
        }
    }

    fn init(g: &GraphProto, name: &str) -> Vec<f32> {
        floats(initializer(g, name).unwrap()).unwrap()
    }

    #[test]
    fn the_folded_layer_gives_the_layer_s_answer_for_every_one_hot() {
        let m = model(true, 1);
        let g = m.graph.as_ref().unwrap();
        let (mean, std, w, b) = (init(g, "mean"), init(g, "std"), init(g, "w"), init(g, "b"));
        let (bytes, table) = fold_label_block(&m.encode_to_vec()).unwrap().unwrap();
        assert_eq!((table.width(), table.entries()), (H, N));
        let folded = ModelProto::decode(bytes.as_slice()).unwrap();
        let fg = folded.graph.as_ref().unwrap();
        let gemm = fg.node.iter().find(|n| n.op_type == "Gemm").unwrap();
        let (w2, b2) = (init(fg, &gemm.input[1]), init(fg, &gemm.input[2]));
        let pos = values(POS, 5.0);
        // Every one-hot of the two rays, and an all-zero ray (a row without a label).
        for labels in (0..=LABELS).flat_map(|a| (0..LABELS).map(move |b| [a, b])) {
            let mut x = vec![0.0f32; N];
            for (ray, &l) in labels.iter().enumerate() {
                if l < LABELS {
                    x[ray * LABELS + l] = 1.0;
                }
            }
            let mut sum = vec![0.0; H];
            table.sum_into(&x, &mut sum);
            for h in 0..H {
                let row = &w[h * (POS + N)..(h + 1) * (POS + N)];
                let norm = (0..N).map(|j| (x[j] - mean[j]) / std[j]);
                let want: f32 = b[h]
                    + pos.iter().zip(row).map(|(p, w)| p * w).sum::<f32>()
                    + norm.zip(&row[POS..]).map(|(v, w)| v * w).sum::<f32>();
                let got = b2[h]
                    + pos
                        .iter()
                        .zip(&w2[h * POS..])
                        .map(|(p, w)| p * w)
                        .sum::<f32>()
                    + sum[h];
                assert!(
                    (got - want).abs() < 1e-5,
                    "{labels:?} h {h}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn the_folded_graph_reads_the_sum_and_keeps_nothing_of_the_one_hot() {
        let (bytes, _) = fold_label_block(&model(true, 1).encode_to_vec())
            .unwrap()
            .unwrap();
        let g = ModelProto::decode(bytes.as_slice()).unwrap().graph.unwrap();
        let names: Vec<&str> = g.input.iter().map(|i| i.name.as_str()).collect();
        assert_eq!(names, ["pos", SUM_INPUT]);
        assert_eq!(
            batch_dim(&g.input[1]),
            batch_dim(&g.input[0]),
            "the sum names its batch axis as the other inputs do"
        );
        let ops: Vec<&str> = g.node.iter().map(|n| n.op_type.as_str()).collect();
        assert_eq!(ops, ["Concat", "Gemm", "Add"]);
        assert_eq!(g.node[0].input, ["pos"]);
        assert_eq!(g.node[2].output, ["y"], "the layer's output keeps its name");
        let inits: Vec<&str> = g.initializer.iter().map(|t| t.name.as_str()).collect();
        assert_eq!(inits, ["w.without_label", "w.bias_with_label"]);
        assert_eq!(g.initializer[0].dims, [H as i64, POS as i64]);
    }

    #[test]
    fn a_graph_of_another_shape_is_left_as_it_is() {
        for m in [model(false, 1), model(true, 0)] {
            assert!(fold_label_block(&m.encode_to_vec()).unwrap().is_none());
        }
        let mut m = model(true, 1);
        let g = m.graph.as_mut().unwrap();
        // The normalisation broadcast over the rays, not one value per entry.
        g.initializer[0] = tensor("mean".into(), vec![LABELS as i64], &values(LABELS, 1.0));
        assert!(fold_label_block(&m.encode_to_vec()).unwrap().is_none());
        assert!(fold_label_block(b"\xff\xff").is_err(), "not protobuf");
    }
}
