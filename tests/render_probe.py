#!/usr/bin/python3
"""`render --probe X,Y` end to end: for each variant, the JSON's value is the PNG's pixel at (X, Y),
row 0 at the top; its terms (Gouraud: its weighted vertex colours) add up to that value, clamped; and
with --stats, stdout holds one object with both. Usage: render_probe.py SHADELAB SCENE OUT_DIR"""
import json
import os
import subprocess
import sys

from png_read import read_png


def clamp(v):
    return [min(max(x, 0.0), 1.0) for x in v]


def main():
    shadelab, scene, out = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    failures = []
    # Above and below the middle: a probe that counted rows from the bottom would read another pixel.
    pixels = [(80, 40), (62, 75), (95, 52)]
    for shading in ["flat", "gouraud", "phong", "blinn-phong"]:
        for x, y in pixels:
            png = os.path.join(out, f"probe-{shading}-{x}-{y}.png")
            run = subprocess.run([shadelab, "render", scene, "--shading", shading, "--size", "160x120", "--probe", f"{x},{y}",
                                  "--output", png], capture_output=True, text=True)
            where = f"{shading} at {x},{y}"
            if run.returncode != 0:
                failures.append(f"{where}: exit {run.returncode}: {run.stderr.strip()}")
                continue
            probe = json.loads(run.stdout)
            gpu = probe["gpu"]
            if probe["pixel"] != [x, y] or probe["shading"] != shading:
                failures.append(f"{where}: the JSON names {probe['pixel']} in {probe['shading']}")
            # The value the GPU wrote is the PNG's pixel (linear: round(255 I)).
            got = read_png(png)[y][x][:3]
            want = [255 * c for c in gpu["value"]]
            if any(abs(g - w) > 0.5 + 1e-6 for g, w in zip(got, want)):
                failures.append(f"{where}: the PNG has {got}, the probe wrote {want} / 255")
            if shading == "gouraud":
                w = gpu["weights"]
                total = [sum(w[i] * gpu["vertex_colors"][i][k] for i in range(3)) for k in range(3)]
                tolerance = 1e-3  # lavapipe's 1/256-pixel vertex snapping against the oracle's weights
            else:
                total = [sum(l[t][k] for l in gpu["lights"] for t in ("ambient", "diffuse", "specular")) for k in range(3)]
                tolerance = 1e-5  # float rounding of the shader's own sum
            if any(abs(a - b) > tolerance for a, b in zip(clamp(total), gpu["value"])):
                failures.append(f"{where}: the terms add up to {clamp(total)}, the value is {gpu['value']}")
            diff = probe["difference_255"]
            if any(abs(d) > 2 for d in diff):
                failures.append(f"{where}: GPU and oracle differ by {diff} / 255")
    # With --stats, one object: the statistics and the probe under "probe".
    png = os.path.join(out, "probe-stats.png")
    run = subprocess.run([shadelab, "render", scene, "--size", "160x120", "--probe", "80,60", "--stats", "--frames", "3",
                          "--output", png], capture_output=True, text=True)
    if run.returncode != 0:
        failures.append(f"--stats: exit {run.returncode}: {run.stderr.strip()}")
    else:
        both = json.loads(run.stdout)
        if "nan_pixels" not in both or both.get("probe", {}).get("pixel") != [80, 60]:
            failures.append(f"--stats: not one object with both: {sorted(both)}")
        elif both["probe"]["fragments"] < 1:
            failures.append("--stats: the probe of the last of 3 frames saw no fragment")
    for f in failures:
        print(f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
