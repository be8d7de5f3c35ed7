"""The training package's network inputs against the Rust session's, for one dataset row.

`condition.json` holds a row as the Rust dataset writer stores it (labels as integers) and the
condition `retarget::Session` builds for the same frame (one-hots as floats). The Rust test
`the_dataset_and_the_session_build_the_same_condition` checks that the fixture is what the code
gives; this test checks that `build_features` turns the row into exactly that condition, so the
label order and the one-hot layouts cannot drift between training and serving.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch
from interfacerays_training.data import EXPECTED_TENSORS, FEATURE_KEYS, Frames, build_features

FIXTURE = Path(__file__).parent / "condition.json"


def _row_frames(row: dict[str, list[float]]) -> Frames:
    """One-frame `Frames` from the fixture's row, the tensors it does not hold as zeros."""
    t = {}
    for name, (dtype, shape) in EXPECTED_TENSORS.items():
        if name in row:
            arr = np.asarray(row[name], dtype=np.float32 if dtype.startswith("F") else np.int64)
        else:
            arr = np.zeros(shape, dtype=np.float32 if dtype.startswith("F") else np.int64)
        t[name] = torch.from_numpy(arr.reshape(1, *shape))
    return Frames(t)


def test_build_features_gives_the_sessions_condition() -> None:
    fixture = json.loads(FIXTURE.read_text())
    features = build_features(_row_frames(fixture["row"]))
    condition = fixture["condition"]
    # The features but the baseline sensors (voxel, cylinder) and the target (key_pose).
    assert set(condition) == set(FEATURE_KEYS) - {"voxel", "cylinder", "key_pose"}
    for name, want in condition.items():
        got = features[name].reshape(-1)
        want = torch.tensor(want, dtype=torch.float32)
        assert got.shape == want.shape, name
        assert torch.equal(got, want), f"{name}: first difference at {(got != want).nonzero()[0]}"
