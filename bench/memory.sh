#!/usr/bin/env bash
# Server memory with a full scene cache and every session slot open (BENCHMARKS.md "Memory").
# Starts a server, reads its RSS idle, after uploading SCENES meshes of about TRIS triangles
# each (distinct bytes, so each is its own cache entry), then while SESSIONS streams are open
# (`interfacerays load` at a low FPS, so the machine is not saturated), and prints the growth
# per session. RSS is VmRSS from /proc; the peak is VmHWM.
#
# Usage: bench/memory.sh [extra serve flags...]
#   env: INTERFACERAYS_BIN (default target/release/interfacerays), SESSIONS (256), SCENES (8),
#        TRIS (100000), FPS (2), DURATION (20, seconds)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${INTERFACERAYS_BIN:-target/release/interfacerays}
SESSIONS=${SESSIONS:-256} SCENES=${SCENES:-8} TRIS=${TRIS:-100000} FPS=${FPS:-2} DURATION=${DURATION:-20}
HTTP=127.0.0.1:18097 GRPC=127.0.0.1:15097
dir=$(mktemp -d)
trap 'kill "$pid" 2> /dev/null || true; rm -rf "$dir"' EXIT

# A grid of TRIS triangles, lifted per scene so that the bytes differ.
python3 - "$dir" "$SCENES" "$TRIS" <<'PY'
import math, sys
out, scenes, tris = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
n = max(1, math.ceil(math.sqrt(tris / 2)))
for s in range(scenes):
    with open(f"{out}/scene-{s}.obj", "w") as f:
        f.write("o chair\n")
        for i in range(n + 1):
            for j in range(n + 1):
                f.write(f"v {i / n - 0.5:.6f} {0.45 + 0.001 * s:.6f} {j / n - 0.5:.6f}\n")
        for i in range(n):
            for j in range(n):
                a = i * (n + 1) + j + 1
                f.write(f"f {a} {a + 1} {a + n + 2}\nf {a} {a + n + 2} {a + n + 1}\n")
PY

"$BIN" serve --http-addr "$HTTP" --grpc-addr "$GRPC" --log-level warn "$@" &
pid=$!
for _ in $(seq 200); do curl -fs "http://$HTTP/readyz" > /dev/null 2>&1 && break; sleep 0.1; done
rss() { awk -v k="$1" '$1 == k":" { print $2 }' "/proc/$pid/status"; }
idle=$(rss VmRSS)
echo "idle: RSS $((idle / 1024)) MiB"
for f in "$dir"/scene-*.obj; do
    curl -fs -X POST --data-binary @"$f" -H 'content-type: model/obj' \
        "http://$HTTP/v1/scenes?label=chair" > /dev/null
done
scenes=$(rss VmRSS)
echo "$SCENES scenes of $(grep -c '^f' "$dir/scene-0.obj") triangles cached: RSS $((scenes / 1024)) MiB ($(((scenes - idle) / 1024 / SCENES)) MiB per scene)"
"$BIN" load --addr "http://$GRPC" --metrics "http://$HTTP/metrics" --server-pid "$pid" \
    --sessions "$SESSIONS" --fps "$FPS" --seconds "$DURATION" --require-all > "$dir/load.txt" &
load=$!
sleep $((DURATION * 3 / 4))
open=$(rss VmRSS)
wait "$load" || { cat "$dir/load.txt"; exit 1; }
after=$(rss VmRSS)
peak=$(rss VmHWM)
echo "$SESSIONS sessions open: RSS $((open / 1024)) MiB, $(((open - scenes) / SESSIONS)) KiB per session"
echo "after they closed: RSS $((after / 1024)) MiB; peak (VmHWM) $((peak / 1024)) MiB"
grep -A2 "^streams" "$dir/load.txt"
