#!/usr/bin/env python3
"""Plot a throughput sweep as SVG (standard library only).

    python3 bench/plot_sweep.py [--out docs/scaling.svg] [FILE.json ...]
    (default: bench/sweep-tract.json bench/sweep-onnxruntime.json)

Each FILE is what `interfacerays load --sweep 8,16,32,64 --json FILE` writes (one backend per
file; its name is the file's "backend" field, else the file stem). Left: per-frame latency p50
(solid) and p99 (dashed) against the number of streams, log scales, with the one-frame budget
at the target FPS. Right: the achieved FPS as a share of what the streams asked for.
"""

import argparse
import json
import math
import os
import sys

COLORS = ["#d9822b", "#2b6cb0", "#2f855a", "#9b2c2c"]
W, H = 760, 330
TOP, BOTTOM = 46, 62
PANELS = [(62, 390), (470, 740)]  # x ranges of the two plot areas


def load(path):
    with open(path) as f:
        doc = json.load(f)
    steps = doc.get("steps")
    if not isinstance(steps, list) or not steps:
        sys.exit(f"{path}: no `steps` list (is it `load --json` output?)")
    fps = doc.get("target_fps_per_stream")
    if not isinstance(fps, (int, float)) or fps <= 0:
        sys.exit(f"{path}: `target_fps_per_stream` must be a positive number")
    rows = []
    for i, s in enumerate(steps):
        try:
            lat = s["latency_ms"]
            n = int(s["streams"])
            rows.append(
                (n, float(lat["p50"]), float(lat["p99"]), s["achieved_fps_total"] / (n * fps))
            )
        except (KeyError, TypeError, ValueError, ZeroDivisionError) as e:
            sys.exit(f"{path}: steps[{i}]: {e!r}")
    name = doc.get("backend") or os.path.splitext(os.path.basename(path))[0]
    return name, float(fps), sorted(rows)


def ticks_log(lo, hi):
    """1-2-5 ticks between lo and hi (inclusive)."""
    out, d = [], 10 ** math.floor(math.log10(lo))
    while d <= hi:
        for m in (1, 2, 5):
            if lo <= m * d <= hi:
                out.append(m * d)
        d *= 10
    return out


def fmt(v):
    return f"{v:g}"


class Plot:
    def __init__(self):
        self.parts = []

    def add(self, s):
        self.parts.append(s)

    def text(self, x, y, s, size=11, anchor="middle", color="#333", extra=""):
        s = s.replace("&", "&amp;").replace("<", "&lt;")
        self.add(
            f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" text-anchor="{anchor}" '
            f'fill="{color}"{extra}>{s}</text>'
        )

    def line(self, x1, y1, x2, y2, color="#ccc", width=1.0, dash=None):
        d = f' stroke-dasharray="{dash}"' if dash else ""
        self.add(
            f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" '
            f'stroke="{color}" stroke-width="{width}"{d}/>'
        )

    def polyline(self, pts, color, dash=None):
        d = f' stroke-dasharray="{dash}"' if dash else ""
        p = " ".join(f"{x:.1f},{y:.1f}" for x, y in pts)
        self.add(f'<polyline points="{p}" fill="none" stroke="{color}" stroke-width="2"{d}/>')

    def marker(self, x, y, color, square, tip):
        shape = (
            f'<rect x="{x - 3.5:.1f}" y="{y - 3.5:.1f}" width="7" height="7"'
            if square
            else f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.8"'
        )
        self.add(f'{shape} fill="{color}"><title>{tip}</title></{shape.split()[0][1:]}>')


def axes(p, x0, x1, streams, ys, ymap, ylabel, title):
    """Grid, ticks and labels of one panel; returns the x mapping."""
    lo, hi = math.log2(min(streams)), math.log2(max(streams))
    pad = 0.3

    def xmap(n):
        return x0 + (math.log2(n) - lo + pad) / (hi - lo + 2 * pad) * (x1 - x0)

    y_top, y_bot = TOP, H - BOTTOM
    for v in ys:
        y = ymap(v)
        p.line(x0, y, x1, y)
        p.text(x0 - 6, y + 4, fmt(v), anchor="end", size=10, color="#555")
    last = -math.inf
    for n in streams:
        x = xmap(n)
        p.line(x, y_top, x, y_bot, color="#eee")
        # On the log axis, high stream counts crowd together: label those that fit.
        if x - last >= 22:
            p.text(x, y_bot + 15, str(n), size=10, color="#555")
            last = x
    p.line(x0, y_bot, x1, y_bot, color="#666")
    p.line(x0, y_top, x0, y_bot, color="#666")
    p.text((x0 + x1) / 2, y_bot + 32, "streams (each at the target FPS)", size=11)
    p.text((x0 + x1) / 2, TOP - 12, title, size=13, extra=' font-weight="bold"')
    p.text(
        x0 - 44,
        (y_top + y_bot) / 2,
        ylabel,
        size=11,
        extra=f' transform="rotate(-90 {x0 - 44:.1f} {(y_top + y_bot) / 2:.1f})"',
    )
    return xmap


def render(series, caption):
    p = Plot()
    p.add(
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
        f'viewBox="0 0 {W} {H}" font-family="Helvetica, Arial, sans-serif">'
    )
    p.add(f'<rect width="{W}" height="{H}" fill="white"/>')
    streams = sorted({r[0] for _, _, rows in series for r in rows})
    y_top, y_bot = TOP, H - BOTTOM

    # Latency panel, log scale.
    lats = [v for _, _, rows in series for r in rows for v in r[1:3]]
    budget = 1000.0 / series[0][1]
    lo = 10 ** math.floor(math.log10(min(lats)))
    hi = 10 ** math.ceil(math.log10(max(max(lats), budget)))

    def ylat(v):
        return y_bot - (math.log10(v) - math.log10(lo)) / (math.log10(hi) - math.log10(lo)) * (
            y_bot - y_top
        )

    x0, x1 = PANELS[0]
    xmap = axes(p, x0, x1, streams, ticks_log(lo, hi), ylat, "latency per frame (ms)", "Latency")
    p.line(x0, ylat(budget), x1, ylat(budget), color="#c53030", width=1.2, dash="5 4")
    p.text(
        x0 + 4,
        ylat(budget) - 5,
        f"one frame at {fmt(series[0][1])} FPS ({budget:.1f} ms)",
        size=10,
        anchor="start",
        color="#c53030",
    )
    for k, (name, _, rows) in enumerate(series):
        c = COLORS[k % len(COLORS)]
        for col, dash, square, what in ((1, None, False, "p50"), (2, "6 4", True, "p99")):
            pts = [(xmap(r[0]), ylat(r[col])) for r in rows]
            p.polyline(pts, c, dash)
            for r, (x, y) in zip(rows, pts):
                p.marker(x, y, c, square, f"{name} {r[0]} streams {what} {fmt(r[col])} ms")

    # Achieved share panel, linear.
    shares = [r[3] * 100 for _, _, rows in series for r in rows]
    s_lo = min(90.0, math.floor(min(shares) / 10) * 10)

    def yshare(v):
        return y_bot - (v - s_lo) / (100.0 - s_lo) * (y_bot - y_top)

    x0, x1 = PANELS[1]
    step = 2 if 100 - s_lo <= 10 else 10
    ys = [s_lo + i * step for i in range(int((100 - s_lo) / step) + 1)]
    xmap = axes(p, x0, x1, streams, ys, yshare, "achieved FPS / target (%)", "Throughput")
    for k, (name, _, rows) in enumerate(series):
        c = COLORS[k % len(COLORS)]
        pts = [(xmap(r[0]), yshare(r[3] * 100)) for r in rows]
        p.polyline(pts, c)
        for r, (x, y) in zip(rows, pts):
            p.marker(x, y, c, False, f"{name} {r[0]} streams {r[3] * 100:.2f} %")

    # Legend and caption.
    x = PANELS[0][0]
    for k, (name, _, _) in enumerate(series):
        c = COLORS[k % len(COLORS)]
        p.line(x, 16, x + 22, 16, color=c, width=2)
        p.text(x + 27, 20, name, size=11, anchor="start")
        x += 40 + 7 * len(name)
    p.line(x + 10, 16, x + 32, 16, color="#555", width=2)
    p.text(x + 37, 20, "p50", size=11, anchor="start")
    p.line(x + 70, 16, x + 92, 16, color="#555", width=2, dash="6 4")
    p.text(x + 97, 20, "p99", size=11, anchor="start")
    p.text(W / 2, H - 8, caption, size=10, color="#666")
    p.add("</svg>")
    return "\n".join(p.parts) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "files", nargs="*", default=["bench/sweep-tract.json", "bench/sweep-onnxruntime.json"]
    )
    ap.add_argument("--out", default="docs/scaling.svg")
    ap.add_argument(
        "--caption",
        default="interfacerays load → serve, release, 2 shared cores (BENCHMARKS.md, the service under load)",
    )
    a = ap.parse_args()
    series = [load(f) for f in a.files]
    if len({s[1] for s in series}) > 1:
        sys.exit("the files were measured at different target FPS; plot them separately")
    svg = render(series, a.caption)
    with open(a.out, "w") as f:
        f.write(svg)
    print(f"{a.out}: {len(series)} series, {sum(len(s[2]) for s in series)} points")


if __name__ == "__main__":
    main()
