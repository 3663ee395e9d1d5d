#!/usr/bin/python3
"""Charts for `shadelab bench`: frame time against triangles (a sphere, and the bunny's levels of detail) and
against pixels, log-log, per variant:
the least-squares slope of log(ms) on log(x) (whole sweep and upper half), below 1 wherever a fixed
cost per frame weighs; the straight line ms = a + b*x fitted by least squares, with its R^2; and the
steepest log-log slope between two neighbouring points, above 1 where a step or a super-linear
region would be; and ms = a + b*x^k with a >= 0, whose exponent k is the log-log slope of the part above
the fixed cost a, 1 where that part is linear. Usage: bench_chart.py bench.json OUT_DIR
Each file is replaced whole or not at all (atomic_write.py); exit status 4 when one cannot be written."""
import json
import math
import os
import sys

from atomic_write import WriteError, write_atomic, write_text

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("bench_chart.py: matplotlib is missing (apt-get install python3-matplotlib)", file=sys.stderr)
    sys.exit(1)


def slope(xs, ys):
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    n = len(lx)
    mx, my = sum(lx) / n, sum(ly) / n
    sxx = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sxx if sxx > 0 else float("nan")


def linear_fit(xs, ys):
    """ms = a + b*x by least squares; returns a, b and R^2."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    a = my - b * mx
    ss_res = sum((y - (a + b * x)) ** 2 for x, y in zip(xs, ys))
    ss_tot = sum((y - my) ** 2 for y in ys)
    return a, b, 1 - ss_res / ss_tot if ss_tot > 0 else float("nan")


def power_fit(xs, ys):
    """ms = a + b*x^k with a >= 0, fitted by least squares in relative error (each point weighs
    as it does on log axes, so the largest frame does not outweigh the rest). For a given k the best a
    and b are a weighted linear fit; k is found by a scan and then a golden-section search, over 0.05..3.
    Returns a, b, k and the rms relative residual, or None for fewer than four points (three
    parameters would pass through any three)."""
    if len(xs) < 4:
        return None
    w = [1.0 / (y * y) for y in ys]
    sw = sum(w)
    my = sum(wi * y for wi, y in zip(w, ys)) / sw

    def fit(k):
        zs = [x ** k for x in xs]
        mz = sum(wi * z for wi, z in zip(w, zs)) / sw
        szz = sum(wi * (z - mz) ** 2 for wi, z in zip(w, zs))
        b = sum(wi * (z - mz) * (y - my) for wi, z, y in zip(w, zs, ys)) / szz
        a = my - b * mz
        if a < 0:  # a negative fixed cost is no cost at all: the best pure power law x^k instead
            a = 0.0
            b = sum(wi * z * y for wi, z, y in zip(w, zs, ys)) / sum(wi * z * z for wi, z in zip(w, zs))
        sse = sum(wi * (a + b * z - y) ** 2 for wi, z, y in zip(w, zs, ys))
        return sse, a, b

    grid = [0.05 + i * 0.01 for i in range(296)]
    best = min(range(len(grid)), key=lambda i: fit(grid[i])[0])
    lo, hi = grid[max(best - 1, 0)], grid[min(best + 1, len(grid) - 1)]
    g = (math.sqrt(5) - 1) / 2
    for _ in range(60):
        m1, m2 = hi - g * (hi - lo), lo + g * (hi - lo)
        if fit(m1)[0] < fit(m2)[0]:
            hi = m2
        else:
            lo = m1
    k = (lo + hi) / 2
    sse, a, b = fit(k)
    return a, b, k, math.sqrt(sse / len(xs))


def steepest_step(xs, ys):
    """The largest log-log slope between neighbouring points, and the pair it lies between."""
    steps = [(slope(xs[i:i + 2], ys[i:i + 2]), xs[i], xs[i + 1]) for i in range(len(xs) - 1)]
    return max(steps)


def series(results, group, key):
    out = {}
    for r in results:
        if r["group"] == group and r["wall_ms"]["median"] > 0:
            out.setdefault(r["shading"], []).append((r[key], r["wall_ms"]["median"], r["gpu_ms"]["median"]))
    return {s: sorted(v) for s, v in out.items()}


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1]) as f:
        data = json.load(f)
    out_dir = sys.argv[2]
    results = data["results"]
    panels = [("triangles", "triangles", "triangles (sphere, {size})"),
              ("detail", "triangles", "triangles (the bunny's levels of detail, {size})"),
              ("pixels", "pixels", "pixels (default scene, {sides})")]
    fig, axes = plt.subplots(1, 3, figsize=(18, 7.5))
    slopes = {}
    for ax, (group, key, label) in zip(axes, panels):
        # The axis says what this run swept, which --max-triangles and --max-size may have trimmed.
        rows = [r for r in results if r["group"] == group]
        sizes = sorted({(r["width"], r["height"]) for r in rows})
        label = label.format(size=", ".join(f"{w}x{h}" for w, h in sizes) or "none",
                             sides=f"{sizes[0][0]}^2 .. {sizes[-1][0]}^2" if sizes else "none")
        for shading, pts in series(results, group, key).items():
            if len(pts) < 2:
                continue
            xs = [p[0] for p in pts]
            ys = [p[1] for p in pts]
            k = slope(xs, ys)
            # The upper half of the sweep, where the fixed cost per frame weighs least; a sweep of two
            # points has no half with a slope of its own (None, null in slopes.json).
            half = pts[len(pts) // 2:]
            k_top = slope([p[0] for p in half], [p[1] for p in half]) if len(half) >= 2 else None
            top = f" (upper half {k_top:.2f})" if k_top is not None else ""
            a, b, r2 = linear_fit(xs, ys)
            step, step_from, step_to = steepest_step(xs, ys)
            power = power_fit(xs, ys)
            above = f"{power[0]:.2f} ms + b·x^{power[2]:.2f}; " if power else ""
            slopes.setdefault(group, {})[shading] = {
                "slope": k, "slope_upper_half": k_top,
                "linear_fit": {"fixed_ms": a, "ms_per_unit": b, "r2": r2},
                "power_fit": ({"fixed_ms": power[0], "coefficient": power[1], "exponent": power[2],
                               "rms_relative_residual": power[3]} if power else None),
                "steepest_step": {"slope": step, "from": step_from, "to": step_to}}
            line, = ax.loglog(xs, ys, "o-", label=f"{shading}: slope {k:.2f}{top}\n"
                                                 f"{above}{a:.2f} ms + linear, R² {r2:.3f}")
            # The fitted straight line, dashed: on log-log axes a + b*x bends from flat to slope 1. Drawn
            # only down to half the smallest measured time: with a negative a (a sweep that grows faster
            # than linearly) it would fall towards zero and stretch the axis far below the data.
            fine = [xs[0] * (xs[-1] / xs[0]) ** (i / 50) for i in range(51)]
            fitted = [(x, a + b * x) for x in fine if a + b * x >= 0.5 * min(ys)]
            ax.loglog([p[0] for p in fitted], [p[1] for p in fitted], "--", color=line.get_color(), alpha=0.5, linewidth=1)
        ax.set_xlabel(label)
        ax.set_ylabel("wall ms per frame (median)")
        ax.grid(True, which="both", alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            # Below the axes: four two-line entries would hide the small sweeps' points inside them.
            ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(0, -0.12))
        else:  # a run with --groups that left this sweep out (or gave it fewer than two points)
            ax.text(0.5, 0.5, "not swept in this run", ha="center", va="center", transform=ax.transAxes)
    machine = data.get("machine", {})
    fig.suptitle(f"shadelab bench on {machine.get('device', '?')}, {machine.get('hardware_concurrency', '?')} cores, "
                 f"LP_NUM_THREADS={machine.get('LP_NUM_THREADS') or 'unset'}, {data.get('frames')} frames per point", fontsize=10)
    fig.tight_layout()
    try:
        for ext in ("png", "svg"):
            write_atomic(os.path.join(out_dir, f"bench.{ext}"), lambda f: fig.savefig(f, format=ext, dpi=110))
        write_text(os.path.join(out_dir, "slopes.json"), json.dumps(slopes, indent=2))
    except WriteError as e:
        print(f"bench_chart.py: {e}", file=sys.stderr)
        return 4
    for group, per in slopes.items():
        for shading, s in per.items():
            st = s["steepest_step"]
            top = f" (upper half {s['slope_upper_half']:.3f})" if s["slope_upper_half"] is not None else ""
            pf = s["power_fit"]
            above = (f"; ms = {pf['fixed_ms']:.3f} + {pf['coefficient']:.3e} x^{pf['exponent']:.3f} "
                     f"(rms {100 * pf['rms_relative_residual']:.1f}%)") if pf else ""
            print(f"slope {group:9s} {shading:12s} {s['slope']:.3f}{top}; "
                  f"ms = {s['linear_fit']['fixed_ms']:.3f} + {s['linear_fit']['ms_per_unit']:.3e} x, "
                  f"R^2 {s['linear_fit']['r2']:.4f}; "
                  f"steepest step {st['slope']:.3f} ({st['from']:g} -> {st['to']:g}){above}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
