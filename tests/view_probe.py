#!/usr/bin/python3
"""The viewer's probe on the picture: `view --probe X,Y --screenshot` draws the arrows' colours (N, L,
V, R) within a few pixels of the probe's point, and the same view without the probe has none of them.
Run under Xvfb. Usage: view_probe.py SHADELAB OUT_DIR SCENE SHADING X,Y"""
import os
import subprocess
import sys

from png_read import read_png

# As src/view/probe_view.cpp draws them.
COLOURS = {"N": (255, 255, 0), "L0": (255, 128, 0), "V": (0, 200, 255), "R": (255, 0, 255)}
RADIUS = 24  # pixels around the probe's point: where each arrow starts
SIZE = "800x600"


def count(rows, colour, centre=None):
    n = 0
    for y, row in enumerate(rows):
        for x, p in enumerate(row):
            if centre and (x - centre[0]) ** 2 + (y - centre[1]) ** 2 > RADIUS ** 2:
                continue
            n += all(abs(a - b) <= 12 for a, b in zip(p[:3], colour))
    return n


def main():
    shadelab, out, scene, shading, pixel = sys.argv[1:6]
    os.makedirs(out, exist_ok=True)
    x, y = (int(v) for v in pixel.split(","))
    shots = {}
    for name, extra in (("probe", ["--probe", pixel]), ("plain", [])):
        shots[name] = os.path.join(out, f"view-probe-{shading}-{name}.png")
        run = subprocess.run([shadelab, "view", scene, "--shading", shading, "--size", SIZE, "--frames", "4",
                              "--screenshot", shots[name]] + extra, capture_output=True, text=True)
        if run.returncode != 0:
            print(f"{name}: exit {run.returncode}: {run.stderr.strip()}")
            return 1
    probed, plain = read_png(shots["probe"]), read_png(shots["plain"])
    failures = []
    for label, colour in COLOURS.items():
        near = count(probed, colour, (x, y))
        if near < 5:
            failures.append(f"{label} {colour}: {near} pixels within {RADIUS} of {x},{y} with the probe")
        without = count(plain, colour)
        if without:
            failures.append(f"{label} {colour}: {without} pixels in the picture without the probe")
    for f in failures:
        print(f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
