"""Build a ghz data file for the streaming call interfacerays.v1.Retargeter/Retarget.

    python deploy/ghz/make_data.py --bvh clip.bvh --source-scene a.glb --target-scene b.glb \
        --frames 90 --out deploy/ghz/retarget-data.json

The file is a JSON array of RetargetRequest messages in protobuf's JSON mapping: first a
`start` (both scenes inline, so no PutScene is needed beforehand; the skeleton from the BVH),
then one `frame` per source frame. ghz sends them in order, one per --stream-interval.
Uses the Python client's BVH reader and stubs (clients/python; pip install -r
clients/python/requirements.txt).
"""

from __future__ import annotations

import argparse
import json
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "clients", "python"))

import bvh  # noqa: E402
import retarget_client as rc  # noqa: E402
from google.protobuf import json_format  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bvh", required=True)
    ap.add_argument("--bvh-scale", type=float, default=0.01, help="metres per BVH unit")
    ap.add_argument("--source-scene", required=True)
    ap.add_argument("--target-scene", required=True)
    ap.add_argument("--frames", type=int, default=90, help="frames per stream (90 = 3 s at 30 FPS)")
    ap.add_argument("--first-frame", type=int, default=0, help="clip frame to start from")
    ap.add_argument("--height", type=float, default=0.0, help="character height in metres (0: 1.8)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()

    clip = bvh.load(a.bvh, a.bvh_scale)
    last = min(len(clip.frames), a.first_frame + a.frames)
    start = rc.start_message(
        rc.scene_upload_from_file(a.source_scene),
        rc.scene_upload_from_file(a.target_scene),
        clip,
        height=a.height,
    )
    messages = [rc.pb.RetargetRequest(start=start)]
    for n, i in enumerate(range(a.first_frame, last)):
        messages.append(rc.pb.RetargetRequest(frame=rc.source_frame(n, clip.world(i))))

    def rounded(v):
        # float32 values: 6 significant digits keep them to ~1e-6 relative, and the file small.
        if isinstance(v, float):
            return float(f"{v:.6g}")
        if isinstance(v, dict):
            return {k: rounded(x) for k, x in v.items()}
        if isinstance(v, list):
            return [rounded(x) for x in v]
        return v

    def js(m):
        return rounded(json_format.MessageToDict(m))

    with open(a.out, "w", encoding="utf-8") as f:
        f.write("[\n")
        f.write(",\n".join(json.dumps(js(m), separators=(",", ":")) for m in messages))
        f.write("\n]\n")
    print(f"{a.out}: start + {len(messages) - 1} frames", file=sys.stderr)


if __name__ == "__main__":
    main()
