#!/usr/bin/env bash
# The scaling curve of one backend: a fresh release server, then `interfacerays load --sweep`
# against it on the same machine, its CPU and RSS read from /proc (BENCHMARKS.md "Scaling").
#
# Usage: bench/sweep.sh OUT.json [extra serve flags...]
#   env: INTERFACERAYS_BIN (default target/release/interfacerays), SWEEP (16,32,48,64,80,96,128),
#        SECONDS_PER_STEP (10), PAUSE (3)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: bench/sweep.sh OUT.json [serve flags...]}
shift
BIN=${INTERFACERAYS_BIN:-target/release/interfacerays}
SWEEP=${SWEEP:-16,32,48,64,80,96,128} STEP=${SECONDS_PER_STEP:-10} PAUSE=${PAUSE:-3}
HTTP=127.0.0.1:18098 GRPC=127.0.0.1:15098
"$BIN" serve --http-addr "$HTTP" --grpc-addr "$GRPC" --log-level warn "$@" &
pid=$!
# Wait for it to exit, so that a sweep run right after this one can bind the same ports.
trap 'kill "$pid" 2> /dev/null && wait "$pid" 2> /dev/null || true' EXIT
for _ in $(seq 300); do curl -fs "http://$HTTP/readyz" > /dev/null 2>&1 && break; sleep 0.1; done
curl -fs "http://$HTTP/readyz" > /dev/null || { echo "the server did not become ready" >&2; exit 1; }
"$BIN" load --addr "http://$GRPC" --metrics "http://$HTTP/metrics" --server-pid "$pid" \
    --sweep "$SWEEP" --seconds "$STEP" --pause "$PAUSE" --json "$out"
