"""Training, export and tests for the InterFaceRays IIW and key-pose generators.

The Rust server only ships the decoders as ONNX; everything here exists to produce those files
from datasets written by the Rust `synth` tool (see docs/ARCHITECTURE.md, "The training side and
the data contract").
"""

LAYOUT_VERSION: int = 1
"""Feature-layout version this package understands; must equal the Rust server's."""

RAY_PATTERN: dict[str, int] = {"directions": 20, "radii": 7, "heights": 20}
"""Ray-pattern parameters the feature layout (540 rays) is built from."""

N_RAYS: int = 540
N_LABELS: int = 6
N_EFFECTORS: int = 6
N_KEY_JOINTS: int = 15
HIST_STEPS: int = 10
