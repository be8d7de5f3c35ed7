#!/usr/bin/env python3
"""Two questions about int8 decoders that the evaluation alone does not answer (MODEL_CARD "Int8").

1. Does a row's answer depend on the other rows of its batch? The server batches rows from many
   streams (`infer::Batcher`), so it must not: a streamed session would drift from a stepped one.
   Dynamic quantization (`interfacerays_training.quantize`) picks the activations' scale per
   batch, so it can; static quantization fixes the scales at calibration, so it cannot.
2. How far from the f32 decoder is each, on real conditions (a dataset's test split), and how
   fast is it (ONNX Runtime, one thread)?

Conditions come from a dataset the Rust side writes (docs/DATA.md), calibration from its training
split, the comparison from its test split:

    interfacerays synth --out /tmp/q/data --hours 0.05 --test-minutes 1 --paired 1 --seed 1
    python bench/int8_check.py --data /tmp/q/data --model assets/models/iiw.onnx --out /tmp/q

`--layers` names the MatMul/Gemm nodes to quantize (default: all). Needs numpy, onnx,
onnxruntime (with its quantization tools) and safetensors.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
from onnxruntime.quantization import (
    CalibrationDataReader,
    CalibrationMethod,
    QuantFormat,
    QuantType,
    quantize_dynamic,
    quantize_static,
)
from safetensors.numpy import load_file

LABELS = 6
LATENT = 32


def conditions(shard: Path, names: list[str], n: int | None = None) -> dict[str, np.ndarray]:
    """The decoder's raw inputs for the frames of one dataset shard (`n`: a random subset)."""
    d = load_file(str(shard))
    rows = np.arange(d["ray_pos"].shape[0])
    if n is not None and n < len(rows):
        rows = np.random.default_rng(0).choice(rows, n, replace=False)
    eye = np.eye(LABELS, dtype=np.float32)
    b = len(rows)
    feats = {
        "ray_pos": d["ray_pos"][rows],
        "ray_label_onehot": eye[d["ray_label"][rows]],
        "contact_body": d["contact_body"][rows].astype(np.float32),
        "contact_furniture_onehot": eye[d["contact_furniture"][rows]].reshape(b, -1),
        "prev_key_pose": d["prev_key_pose"][rows].reshape(b, -1),
        "root_vel_hist": d["root_vel_hist"][rows].reshape(b, -1),
        "iiw": d["iiw"][rows],
        "z": np.zeros((b, LATENT), np.float32),
    }
    return {k: feats[k] for k in names}


def rows_of(x: dict[str, np.ndarray], lo: int, hi: int) -> dict[str, np.ndarray]:
    return {k: v[lo:hi] for k, v in x.items()}


class Calibration(CalibrationDataReader):
    def __init__(self, x: dict[str, np.ndarray], batch: int = 16) -> None:
        n = len(next(iter(x.values())))
        self.batches = iter([rows_of(x, i, i + batch) for i in range(0, n, batch)])

    def get_next(self):
        return next(self.batches, None)


def session(path: Path) -> ort.InferenceSession:
    so = ort.SessionOptions()
    so.intra_op_num_threads = so.inter_op_num_threads = 1
    return ort.InferenceSession(str(path), so, providers=["CPUExecutionProvider"])


def answers(s: ort.InferenceSession, x: dict[str, np.ndarray], batch: int) -> np.ndarray:
    n = len(next(iter(x.values()))) // batch * batch
    return np.concatenate([s.run(None, rows_of(x, i, i + batch))[0] for i in range(0, n, batch)])


def latency_ms(s: ort.InferenceSession, x: dict[str, np.ndarray], batch: int) -> float:
    feed = rows_of(x, 0, batch)
    for _ in range(20):
        s.run(None, feed)
    t = []
    for _ in range(200):
        t0 = time.perf_counter()
        s.run(None, feed)
        t.append(time.perf_counter() - t0)
    return float(np.median(t)) * 1e3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--data", type=Path, required=True, help="dataset directory (synth --out)")
    ap.add_argument("--model", type=Path, required=True, help="an f32 decoder (iiw.onnx, ...)")
    ap.add_argument("--out", type=Path, required=True, help="where the int8 files go")
    ap.add_argument("--layers", help="comma-separated MatMul/Gemm node names (default: all)")
    ap.add_argument("--calibration-rows", type=int, default=1024)
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    nodes = args.layers.split(",") if args.layers else None

    model = onnx.load(str(args.model))
    # The exporter's value_info disagrees with shape inference on the expert blend's reshapes.
    del model.graph.value_info[:]
    bare = args.out / f"{args.model.stem}.f32.onnx"
    onnx.save(model, str(bare))
    names = [i.name for i in model.graph.input]
    calib = conditions(args.data / "train-00000.safetensors", names, args.calibration_rows)
    test = conditions(args.data / "test-00000.safetensors", names)

    files = {"f32": args.model}
    files["dynamic"] = args.out / f"{args.model.stem}.dynamic.onnx"
    quantize_dynamic(
        str(bare),
        str(files["dynamic"]),
        weight_type=QuantType.QInt8,
        op_types_to_quantize=["MatMul", "Gemm"],
        nodes_to_quantize=nodes,
    )
    for method, cm in [("minmax", CalibrationMethod.MinMax), ("pct", CalibrationMethod.Percentile)]:
        files[f"static-{method}"] = args.out / f"{args.model.stem}.static-{method}.onnx"
        quantize_static(
            str(bare),
            str(files[f"static-{method}"]),
            Calibration(calib),
            quant_format=QuantFormat.QDQ,
            per_channel=True,
            activation_type=QuantType.QUInt8,
            weight_type=QuantType.QInt8,
            op_types_to_quantize=["MatMul", "Gemm"],
            nodes_to_quantize=nodes,
            calibrate_method=cm,
        )

    n = len(next(iter(test.values())))
    print(f"{args.model.name}: {n} test rows, calibration {args.calibration_rows} training rows")
    reference = answers(session(files["f32"]), test, 1)
    for name, path in files.items():
        s = session(path)
        alone, batched = answers(s, test, 1), answers(s, test, 8)
        m = len(batched)
        dep = np.abs(alone[:m] - batched)
        err = np.abs(alone - reference)
        speed = " / ".join(f"{latency_ms(s, test, b):.3f}" for b in (1, 8, 32))
        print(
            f"  {name:15s} vs f32 mean {err.mean():.2e} max {err.max():.3f}; alone vs in a batch "
            f"of 8: max {dep.max():.3f}, rows differing {int((dep.reshape(m, -1).max(1) > 0).sum())}"
            f" of {m}; batch 1 / 8 / 32 {speed} ms"
        )


if __name__ == "__main__":
    main()
