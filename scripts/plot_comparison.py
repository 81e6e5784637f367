#!/usr/bin/python3
"""Plate force vs gap reduction of the plate-press load-unload-reload test for three contact
laws in one SVG: the data-based plastic law (machines/plate-press/single-stem-plate.yaml) and
the classic linear and Hertz laws tuned to the same initial stiffness
(single-stem-compare-linear.yaml, single-stem-compare-hertz.yaml). Runs nothing itself; it
reads the sensors.csv of the three runs, e.g.

  stemsim run machines/plate-press/single-stem-plate.yaml          --out out/plastic
  stemsim run machines/plate-press/single-stem-compare-linear.yaml --out out/linear
  stemsim run machines/plate-press/single-stem-compare-hertz.yaml  --out out/hertz
  scripts/plot_comparison.py out/plastic out/linear out/hertz --out comparison.svg

Plain Python (no matplotlib needed): the SVG is written by hand; --png FILE also writes a
text-free PNG of the same axes and curves for a quick look. The force axis is clipped at
--force-max (default: 3x the plastic peak) so the crushed straw stays readable next to the
ever-stiffening classic laws; clipped parts are drawn at the top edge and said so.
"""
import argparse
import csv
import math
import struct
import sys
import zlib

COLOURS = {"plastic": "#c0392b", "linear": "#2471a3", "hertz": "#229954"}


def read_curve(run_dir, link):
    """(gap reduction mm, force N) of the link, force = the stems pushing it open."""
    path = f"{run_dir}/sensors.csv"
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or f"{link}.position" not in rows[0]:
        sys.exit(f"{path}: no column {link}.position")
    x = [-1e3 * float(r[f"{link}.position"]) for r in rows]
    y = [float(r[f"{link}.fz"]) for r in rows]
    return x, y


def nice_step(span, ticks=6):
    raw = span / ticks
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 2.5, 5, 10):
        if m * mag >= raw:
            return m * mag
    return 10 * mag


def svg_plot(curves, force_max, title):
    width, height = 760, 500
    left, right, top, bottom = 70, 180, 50, 60
    pw, ph = width - left - right, height - top - bottom
    x_max = max(max(x) for x, _ in curves.values())
    x_step, y_step = nice_step(x_max), nice_step(force_max)
    x_max = math.ceil(x_max / x_step) * x_step
    y_max = math.ceil(force_max / y_step) * y_step

    def px(x):
        return left + pw * x / x_max

    def py(y):
        return top + ph * (1.0 - min(y, y_max) / y_max)

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{left + pw / 2}" y="25" text-anchor="middle" font-size="15">{title}</text>']
    for i in range(int(round(x_max / x_step)) + 1):
        x = i * x_step
        out.append(f'<line x1="{px(x):.1f}" y1="{top}" x2="{px(x):.1f}" y2="{top + ph}" '
                   'stroke="#ddd"/>')
        out.append(f'<text x="{px(x):.1f}" y="{top + ph + 18}" text-anchor="middle">{x:g}</text>')
    for i in range(int(round(y_max / y_step)) + 1):
        y = i * y_step
        out.append(f'<line x1="{left}" y1="{py(y):.1f}" x2="{left + pw}" y2="{py(y):.1f}" '
                   'stroke="#ddd"/>')
        out.append(f'<text x="{left - 8}" y="{py(y) + 4:.1f}" text-anchor="end">{y:g}</text>')
    out.append(f'<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="none" '
               'stroke="black"/>')
    out.append(f'<text x="{left + pw / 2}" y="{height - 20}" text-anchor="middle">'
               'gap reduction (mm)</text>')
    out.append(f'<text x="18" y="{top + ph / 2}" text-anchor="middle" '
               f'transform="rotate(-90 18 {top + ph / 2})">plate force (N)</text>')
    for k, (name, (x, y)) in enumerate(curves.items()):
        colour = COLOURS.get(name, "black")
        points = " ".join(f"{px(a):.1f},{py(b):.1f}" for a, b in zip(x, y))
        out.append(f'<polyline points="{points}" fill="none" stroke="{colour}" '
                   'stroke-width="1.8"/>')
        clipped = max(y) > y_max
        peak = f" (peak {max(y):.0f} N, clipped)" if clipped else f" (peak {max(y):.1f} N)"
        label = name + peak
        ly = top + 20 + 22 * k
        out.append(f'<line x1="{left + pw + 12}" y1="{ly}" x2="{left + pw + 36}" y2="{ly}" '
                   f'stroke="{colour}" stroke-width="3"/>')
        out.append(f'<text x="{left + pw + 42}" y="{ly + 4}" font-size="11">{label}</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def write_png(path, curves, force_max, width=760, height=500):
    """The same axes and curves as a PNG without text (pure Python), for a quick look where
    no SVG viewer is at hand. Grid lines at the SVG's ticks; legend colours as in the SVG."""
    left, right, top, bottom = 70, 180, 50, 60
    pw, ph = width - left - right, height - top - bottom
    x_max = max(max(x) for x, _ in curves.values())
    x_step, y_step = nice_step(x_max), nice_step(force_max)
    x_max = math.ceil(x_max / x_step) * x_step
    y_max = math.ceil(force_max / y_step) * y_step
    img = bytearray(b"\xff" * (width * height * 3))

    def put(x, y, rgb):
        if 0 <= x < width and 0 <= y < height:
            i = 3 * (y * width + x)
            img[i:i + 3] = bytes(rgb)

    def line(x0, y0, x1, y1, rgb, thick=1):
        n = int(max(abs(x1 - x0), abs(y1 - y0))) + 1
        for k in range(n + 1):
            t = k / n
            x, y = round(x0 + t * (x1 - x0)), round(y0 + t * (y1 - y0))
            for dx in range(thick):
                for dy in range(thick):
                    put(x + dx, y + dy, rgb)

    def px(x):
        return left + pw * x / x_max

    def py(y):
        return top + ph * (1.0 - min(y, y_max) / y_max)

    grey, black = (221, 221, 221), (0, 0, 0)
    for i in range(int(round(x_max / x_step)) + 1):
        line(px(i * x_step), top, px(i * x_step), top + ph, grey)
    for i in range(int(round(y_max / y_step)) + 1):
        line(left, py(i * y_step), left + pw, py(i * y_step), grey)
    for a, b, c, d in ((left, top, left + pw, top), (left, top + ph, left + pw, top + ph),
                       (left, top, left, top + ph), (left + pw, top, left + pw, top + ph)):
        line(a, b, c, d, black)
    for k, (name, (x, y)) in enumerate(curves.items()):
        hexc = COLOURS.get(name, "#000000")
        rgb = tuple(int(hexc[i:i + 2], 16) for i in (1, 3, 5))
        for i in range(1, len(x)):
            line(px(x[i - 1]), py(y[i - 1]), px(x[i]), py(y[i]), rgb, 2)
        ly = top + 20 + 22 * k
        line(left + pw + 12, ly, left + pw + 36, ly, rgb, 3)
    raw = b"".join(b"\x00" + bytes(img[3 * width * r:3 * width * (r + 1)]) for r in range(height))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2,
                                                                  0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("plastic", help="run folder of single-stem-plate.yaml")
    p.add_argument("linear", help="run folder of single-stem-compare-linear.yaml")
    p.add_argument("hertz", help="run folder of single-stem-compare-hertz.yaml")
    p.add_argument("--link", default="top_plate")
    p.add_argument("--out", default="comparison.svg")
    p.add_argument("--png", default="",
                   help="also write a PNG without text (quick look, no matplotlib needed)")
    p.add_argument("--force-max", type=float, default=0.0,
                   help="N, top of the force axis (default 3x the plastic peak)")
    a = p.parse_args()
    curves = {name: read_curve(d, a.link)
              for name, d in (("plastic", a.plastic), ("linear", a.linear), ("hertz", a.hertz))}
    force_max = a.force_max or 3.0 * max(curves["plastic"][1])
    title = "Straw between plates, load-unload-reload: plastic vs classic laws"
    with open(a.out, "w") as f:
        f.write(svg_plot(curves, force_max, title))
    print(f"wrote {a.out}")
    if a.png:
        write_png(a.png, curves, force_max)
        print(f"wrote {a.png}")


if __name__ == "__main__":
    main()
