"""Dynamic int8 quantization of exported decoders (ONNX Runtime's `quantize_dynamic`).

    python -m interfacerays_training.quantize --models assets/models   # -> assets/models/int8/
    python -m interfacerays_training.quantize --models M --keypose-layers encoders --out DIR
    python -m interfacerays_training.quantize --onnx iiw.onnx --out int8/iiw.onnx

The weights of the chosen MatMul and Gemm layers become QInt8 (per tensor); their activations
are quantized per batch at run time (DynamicQuantizeLinear + MatMulInteger), so no calibration
data is needed. The pair goes to its own model directory under the same file names (`iiw.onnx`,
`keypose.onnx`), so anything that takes a model directory (`--models`, `IR_MODELS`) runs it
unchanged; a quantized file's `metadata_props` are the f32 file's plus `precision` =
`int8-dynamic` and `quantized_from_sha256`. Prints sizes, the largest |int8 − f32| output
difference on random inputs and the single-thread ONNX Runtime latency of both.

Which layers (`LAYERS`, by the weight names of models.py): the IIW decoder whole; the key-pose
decoder not at all by default. With its first encoder layers in int8 (`encoders`: G.0 and I.0,
61 % of its weights) the faithful method's FS on the paired set rose 15 %, with every layer
(`all`) the paper method's FS on the test set 16 % and its FMD 6 % (assets/models/MODEL_CARD.md
"Int8": no choice kept every docs/EVAL.md metric within 2 %, so none ships). Dynamic scales also
make a row's answer depend on the rows batched with it, which a batching server cannot take;
`bench/int8_check.py` measures that and the static (calibrated) alternative.
"""

from __future__ import annotations

import argparse
import hashlib
import shutil
import tempfile
from pathlib import Path

import numpy as np
import onnx

from .export import median_run_ms

PRECISION = "int8-dynamic"
# Weight-name prefixes of the layers to quantize: None every MatMul and Gemm, () none.
LAYERS: dict[str, tuple[str, ...] | None] = {"all": None, "encoders": ("G.0.", "I.0."), "none": ()}
# What the Rust server loads from a model directory (src/infer/mod.rs), and their defaults.
DEFAULT_LAYERS = {"iiw.onnx": "all", "keypose.onnx": "none"}


def quantize_decoder(src: Path, dst: Path, layers: str = "all") -> Path:
    """Write the dynamic-int8 version of the decoder `src` to `dst`, quantizing `LAYERS[layers]`
    (`none`: a plain copy)."""
    from onnxruntime.quantization import QuantType, quantize_dynamic

    dst = Path(dst)
    dst.parent.mkdir(parents=True, exist_ok=True)
    if LAYERS[layers] == ():
        shutil.copyfile(src, dst)
        return dst
    model = onnx.load(str(src))
    props = {p.key: p.value for p in model.metadata_props}
    nodes = quantized_nodes(model, LAYERS[layers])
    # The exporter's intermediate shapes (value_info) disagree with ONNX shape inference on the
    # expert blend's reshapes, which the quantizer runs first; they are only hints, so drop them.
    del model.graph.value_info[:]
    with tempfile.TemporaryDirectory() as tmp:
        bare = Path(tmp) / "f32.onnx"
        onnx.save(model, str(bare))
        quantize_dynamic(
            str(bare),
            str(dst),
            weight_type=QuantType.QInt8,
            op_types_to_quantize=["MatMul", "Gemm"],
            nodes_to_quantize=nodes,
        )
    q = onnx.load(str(dst))
    props.update(
        precision=PRECISION, quantized_from_sha256=hashlib.sha256(src.read_bytes()).hexdigest()
    )
    del q.metadata_props[:]
    for k, v in props.items():
        p = q.metadata_props.add()
        p.key, p.value = k, v
    onnx.checker.check_model(q)
    onnx.save(q, str(dst))
    return dst


def quantized_nodes(model: onnx.ModelProto, prefixes: tuple[str, ...] | None) -> list[str] | None:
    """Names of the MatMul/Gemm nodes whose weight starts with one of `prefixes` (None: all)."""
    if prefixes is None:
        return None
    names = []
    for n in model.graph.node:
        if n.op_type in ("MatMul", "Gemm") and any(i.startswith(prefixes) for i in n.input):
            # The quantizer first splits a Gemm into MatMul + Add, named after the Gemm.
            names += [n.name, f"{n.name}_MatMul"]
    if not names:
        raise ValueError(f"no MatMul/Gemm weights start with {prefixes}")
    return names


def session(path: Path, threads: int = 1):
    """A CPU session with the server's threading (no torch needed, unlike `export`)."""
    import onnxruntime as ort

    so = ort.SessionOptions()
    so.intra_op_num_threads = threads
    so.inter_op_num_threads = 1
    return ort.InferenceSession(str(path), so, providers=["CPUExecutionProvider"])


def random_feed(sess, batch: int, seed: int = 0) -> dict[str, np.ndarray]:
    """Inputs of the right shapes: one-hots where the name says so, [0, 1] for `iiw` and the
    contact flags, normal elsewhere."""
    rng = np.random.default_rng(seed)
    feed = {}
    for i in sess.get_inputs():
        shape = [batch, *i.shape[1:]]
        if i.name.endswith("onehot"):
            width = 6
            x = np.eye(width, dtype=np.float32)[
                rng.integers(0, width, int(np.prod(shape)) // width)
            ]
            feed[i.name] = x.reshape(shape)
        elif i.name in ("iiw", "contact_body"):
            feed[i.name] = rng.random(shape, dtype=np.float32)
        elif i.name == "z":
            feed[i.name] = np.zeros(shape, np.float32)
        else:
            feed[i.name] = rng.standard_normal(shape, dtype=np.float32)
    return feed


def max_difference(f32: Path, int8: Path, batches: tuple[int, ...] = (1, 7)) -> float:
    """Largest |int8 − f32| output difference over random inputs."""
    a, b = session(f32), session(int8)
    worst = 0.0
    for n in batches:
        feed = random_feed(a, n, seed=n)
        worst = max(worst, float(np.abs(a.run(None, feed)[0] - b.run(None, feed)[0]).max()))
    return worst


def latency_ms(path: Path, runs: int = 300) -> float:
    """Median single-thread ONNX Runtime latency at batch 1, in milliseconds."""
    sess = session(path)
    return median_run_ms(sess, random_feed(sess, 1), warmup=30, runs=runs)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--models", type=Path, help="model directory: both decoders")
    ap.add_argument("--out", type=Path, help="output directory (--models) or file (--onnx)")
    ap.add_argument("--onnx", type=Path, help="one decoder to quantize (all its layers)")
    for name, default in DEFAULT_LAYERS.items():
        kind = name.removesuffix(".onnx")
        ap.add_argument(
            f"--{kind}-layers", choices=list(LAYERS), default=default, help=f"default {default}"
        )
    args = ap.parse_args(argv)
    jobs: list[tuple[Path, Path, str]] = []
    if args.onnx:
        jobs.append((args.onnx, args.out or args.onnx.with_suffix(".int8.onnx"), "all"))
    if args.models:
        out = args.out or args.models / "int8"
        for name in DEFAULT_LAYERS:
            if (args.models / name).exists():
                layers = getattr(args, f"{name.removesuffix('.onnx')}_layers")
                jobs.append((args.models / name, out / name, layers))
    if not jobs:
        raise SystemExit("nothing to quantize: pass --models DIR or --onnx FILE")
    for src, dst, layers in jobs:
        quantize_decoder(src, dst, layers)
        print(
            f"{dst} (layers in int8: {layers}): {src.stat().st_size / 1e6:.2f} MB -> "
            f"{dst.stat().st_size / 1e6:.2f} MB, max |int8 - f32| {max_difference(src, dst):.2e}, "
            f"latency b=1 1 thread f32 {latency_ms(src):.3f} ms / int8 {latency_ms(dst):.3f} ms"
        )


if __name__ == "__main__":
    main()
