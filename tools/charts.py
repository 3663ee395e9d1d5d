#!/usr/bin/python3
"""Charts and the HTML report of `shadelab compare`, from DIR/results.json.

Run with Debian's Python (/usr/bin/python3, python3-matplotlib):  charts.py DIR
Writes DIR/error_vs_time.{png,svg}, DIR/error_vs_triangles.{png,svg}, DIR/stability.{png,svg} and
DIR/report.html (self-contained: charts and images are embedded as base64).
"""
import base64
import html
import json
import math
import os
import sys
import textwrap

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None

COLOURS = {"flat": "#1f77b4", "gouraud": "#d62728", "phong": "#2ca02c", "blinn-phong": "#9467bd"}


def colour(name):
    return COLOURS.get(name, "#ff7f0e")


def by_scene(rows):
    scenes = {}
    for r in rows:
        scenes.setdefault(r["scene"], []).append(r)
    return scenes


def series(rows):
    out = {}
    for r in sorted(rows, key=lambda r: (r["triangles"], r.get("tessellation") or 0, r.get("detail") or 0)):
        out.setdefault(r["shading"], []).append(r)
    return out


def share(d):
    """A share of the authored triangles as the command line writes it: 1, 1/4, or 0.3."""
    if d >= 1:
        return "1"
    inv = 1 / d
    return f"1/{round(inv)}" if abs(inv - round(inv)) < 1e-9 * inv else f"{d:.4g}"


def level(r):
    """A row's level: "t16", "detail 1/4", or both, as its scene has primitives, meshes from files, or both."""
    parts = []
    if r.get("tessellation"):
        parts.append(f"t{r['tessellation']}")
    if r.get("detail"):
        parts.append(f"detail {share(r['detail'])}")
    return ", ".join(parts)


def is_mesh_scene(rows):
    """A scene whose meshes come from files only: its axis is the level of detail."""
    return all(r.get("detail") and not r.get("tessellation") for r in rows)


def own_reference(r):
    """Phong (or Blinn-Phong) on the mesh as authored is the reference itself: error 0 by construction."""
    return r.get("detail") == 1 and not r.get("tessellation") and r["shading"] in ("phong", "blinn-phong") and r["rmse"] == 0


def floor_err(x):
    # RMSE 0 (an exact match) cannot sit on a log axis: draw it at 1e-7, below anything measured.
    return max(x, 1e-7)


def reference_floor(rows):
    """Where a panel draws the rows that are their own reference: a quarter below its least other error."""
    errs = [r["rmse"] for r in rows if r["rmse"] > 0 and not own_reference(r)]
    return min(errs) / 4 if errs else 1e-7


def plotted_err(r, rows):
    return reference_floor(rows) if own_reference(r) else floor_err(r["rmse"])


def pareto(rows):
    """Points no other point beats in both time and error: the cheapest way to each accuracy."""
    pts = sorted(((r["wall_ms"], plotted_err(r, rows)) for r in rows))
    front, best = [], math.inf
    for t, e in pts:
        if e < best:
            front.append((t, e))
            best = e
    return front


def spread(rows):
    """The bars from each median to its frames' 10th and 90th percentiles; none for results without them."""
    lo = [r["wall_ms"] - r.get("wall_ms_p10", r["wall_ms"]) for r in rows]
    hi = [r.get("wall_ms_p90", r["wall_ms"]) - r["wall_ms"] for r in rows]
    return [lo, hi]


def slope(rows):
    xs = [math.log(r["triangles"]) for r in rows if r["rmse"] > 0]
    ys = [math.log(r["rmse"]) for r in rows if r["rmse"] > 0]
    if len(xs) < 2:
        return None
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx else None


def grid(n):
    cols = min(4, n)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat)


def title(fig, text):
    # Wrapped to the figure's width: a sweep of one scene is one panel wide, narrower than the title.
    fig.suptitle(textwrap.fill(text, int(fig.get_figwidth() * 12)), fontsize=10)


def save(fig, out, name):
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110)
    plt.close(fig)


def chart_error_vs_time(doc, out):
    scenes = by_scene(doc["rows"])
    fig, axes = grid(len(scenes))
    for ax, (scene, rows) in zip(axes, scenes.items()):
        for name, s in series(rows).items():
            s = [r for r in s if not own_reference(r)]
            ax.errorbar([r["wall_ms"] for r in s], [floor_err(r["rmse"]) for r in s], xerr=spread(s), fmt="o-", color=colour(name),
                        label=name, ms=4, elinewidth=0.8, capsize=2)
        floor = [r for r in rows if own_reference(r)]
        if floor:
            ax.errorbar([r["wall_ms"] for r in floor], [reference_floor(rows)] * len(floor), xerr=spread(floor), fmt="k*", ms=9,
                        elinewidth=0.8, capsize=2, label="as authored: the reference itself (error 0, drawn at the floor)")
        front = pareto(rows)
        ax.step([p[0] for p in front], [p[1] for p in front], "k--", where="post", lw=1, label="Pareto frontier")
        ax.set_yscale("log")
        ax.set_title(scene)
        ax.set_xlabel("wall-clock ms per frame (median)")
        ax.set_ylabel("RMSE (linear)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    title(fig, f"Error against time per frame ({doc.get('width')}x{doc.get('height')}, {doc.get('device', '')}); "
               "bars from the 10th percentile of the frames (the cost that ranks them) to the 90th")
    save(fig, out, "error_vs_time")


def chart_error_vs_triangles(doc, out):
    scenes = by_scene(doc["rows"])
    fig, axes = grid(len(scenes))
    for ax, (scene, rows) in zip(axes, scenes.items()):
        # A mesh from a file is drawn against its level of detail; the triangles are on the panel's top axis.
        mesh = is_mesh_scene(rows)
        for name, s in series(rows).items():
            s = [r for r in s if not own_reference(r)]
            k = slope(s)
            label = f"{name} (slope {k:.2f})" if k is not None else name
            xs = [r["detail"] if mesh else r["triangles"] for r in s]
            ax.plot(xs, [floor_err(r["rmse"]) for r in s], "o-", color=colour(name), label=label, ms=4)
        floor = [r for r in rows if own_reference(r)]
        if floor:
            ax.plot([1] * len(floor), [reference_floor(rows)] * len(floor), "k*", ms=9,
                    label="as authored: the reference itself (error 0, drawn at the floor)")
        ax.set_xscale("log", base=2 if mesh else 10)
        ax.set_yscale("log")
        if mesh:
            details = sorted({r["detail"] for r in rows})
            ax.set_xticks(details)
            ax.set_xticklabels([share(d) for d in details], fontsize=7)
            top = ax.secondary_xaxis("top")
            top.set_xticks(details)
            tris = {r["detail"]: r["triangles"] for r in rows}
            top.set_xticklabels([f"{tris[d]:,}" for d in details], fontsize=6)
            ax.set_title(f"{scene} (triangles on top)", fontsize=9)
            ax.set_xlabel("detail: share of the authored triangles")
        else:
            ax.set_title(scene)
            ax.set_xlabel("triangles")
        ax.set_ylabel("RMSE (linear)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
    title(fig, "Convergence: error against triangle count (slope of the log-log fit in the legend)")
    save(fig, out, "error_vs_triangles")


def chart_stability(doc, out):
    st = doc.get("stability") or []
    if not st:
        return False
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 3.8))
    for s in st:
        ref = s["shading"].startswith("reference")
        style = dict(color="k", ls="--", lw=1) if ref else dict(color=colour(s["shading"]), lw=1.3)
        label = f"{s['shading']} (CV {s['peak_cv']:.3f}, jitter {s['jitter_px']:.2f} px)"
        a.plot(s["angle_deg"], s["peak"], label=label, **style)
        if not ref:
            b.plot(s["angle_deg"], [math.nan if v is None else v for v in s["centroid_err_px"]], label=s["shading"], **style)
    first = st[0]
    a.set_title(f"highlight peak as the light moves ({first['scene']}, {level(first)})")
    a.set_xlabel("light angle (degrees)")
    a.set_ylabel("peak specular intensity")
    a.legend(fontsize=7)
    a.grid(True, alpha=0.3)
    b.set_title("highlight centroid's distance from the reference's")
    b.set_xlabel("light angle (degrees)")
    b.set_ylabel("pixels")
    b.legend(fontsize=7)
    b.grid(True, alpha=0.3)
    save(fig, out, "stability")
    return True


def embed(path, mime="image/png"):
    try:
        with open(path, "rb") as f:
            return f"data:{mime};base64," + base64.b64encode(f.read()).decode()
    except OSError:
        return ""


def fmt(v, digits=4):
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return html.escape(str(v))


COLUMNS = ["scene", "shading", "tessellation", "detail", "geometric_error_px", "triangles", "wall_ms", "wall_ms_p10", "wall_ms_p90",
           "timed_frames", "gpu_ms", "vertex_invocations",
           "fragment_invocations", "rmse", "psnr", "max_err", "p99_err", "over_2", "over_8", "peak_err",
           "centroid_px", "coverage_mismatch", "nonfinite_pixels"]


def strip(out, r):
    cells = "".join(
        f"<figure><img src='{embed(os.path.join(out, r[key]))}'><figcaption>{html.escape(cap)}</figcaption></figure>"
        for key, cap in (("reference_image", "reference"), ("image", f"{r['shading']} {level(r)}"), ("heat_image", "heat map")))
    return f"<div class='strip'><h4>{html.escape(r['scene'])}: {html.escape(r['shading'])} at {html.escape(level(r))}, RMSE {r['rmse']:.4g}, peak error {r['peak_err']:.3g}</h4>{cells}</div>"


def timing_text(doc):
    t = doc.get("timing")
    if not t:
        return f"median of {doc.get('frames')} frames after a warm-up"
    return (f"median frame time after a warm-up; each scene's configurations timed together, a frame of each a round, until "
            f"every one's 10th percentile (its cost, which ranks it) is known to &plusmn;{100 * t['spread']:g}%, with at least "
            f"{t['min_frames']} frames and at most {t['max_frames']} or {t['max_ms']:g} ms of frames per configuration "
            f"(timed_frames says how many)")


def report(doc, out, charts):
    rows = doc["rows"]
    parts = [f"<!doctype html><meta charset='utf-8'><title>shadelab compare</title><style>"
             "body{font-family:sans-serif;max-width:1400px;margin:auto;padding:1em}table{border-collapse:collapse;font-size:12px}"
             "td,th{border:1px solid #ccc;padding:2px 5px;text-align:right}th{background:#eee}img{image-rendering:pixelated;width:256px}"
             ".chart img{width:100%;image-rendering:auto}.strip{display:flex;flex-wrap:wrap;gap:8px;align-items:flex-start}"
             ".strip h4{width:100%;margin:8px 0 0}figure{margin:0}</style>",
             "<h1>shadelab compare</h1>",
             f"<p>{doc.get('width')}x{doc.get('height')} pixels, {timing_text(doc)}, "
             f"on {html.escape(str(doc.get('device', '')))}. Errors are linear float, on pixels both images cover; "
             "silhouette differences are counted apart (coverage_mismatch). Heat maps: black = 0, red, yellow, white = 0.1 "
             "and more; blue = covered in one image only; magenta = NaN or Inf (nonfinite_pixels, each counted as error 1, "
             "and never recommended).</p>"]
    refs = doc.get("references") or {}
    if refs:
        parts.append("<h2>Scenes and references</h2><ul>")
        for name, r in refs.items():
            parts.append(f"<li><b>{html.escape(name)}</b>: {html.escape(r.get('purpose', ''))}. Reference: {html.escape('; '.join(f'{m}: {k}' for m, k in r.get('reference', {}).items()))}.</li>")
        parts.append("</ul>")
    rec = doc.get("recommendation") or {}
    if rec:
        parts.append(f"<h2>Recommendation (RMSE &le; {rec['target_rmse']})</h2><ul>")
        for scene, r in rec["scenes"].items():
            text = f"{r['shading']} at {level(r)} (RMSE {r['rmse']:.4g}, {r['wall_ms']:.3f} ms, {r['triangles']} triangles)" if r else "no swept configuration meets the target"
            if r and r.get("reason"):
                text += f": {r['reason']}"
            parts.append(f"<li><b>{html.escape(scene)}</b>: {html.escape(text)}</li>")
        parts.append("</ul>")
        # For a mesh from a file, the question its axis answers: how few triangles each variant needs.
        mesh_scenes = {scene for scene, srows in by_scene(rows).items() if any(r.get("detail") for r in srows)}
        per_variant = [p for p in rec.get("per_variant", []) if p["scene"] in mesh_scenes]
        if per_variant:
            parts.append(f"<h3>The cheapest level of detail of each variant (RMSE &le; {rec['target_rmse']})</h3>"
                         "<table><tr><th>scene</th><th>variant</th><th>level</th><th>triangles</th><th>RMSE</th><th>ms per frame</th></tr>")
            for p in per_variant:
                c = p["choice"]
                cells = (f"<td>{html.escape(level(c))}</td><td>{c['triangles']}</td><td>{c['rmse']:.4g}</td><td>{c['wall_ms']:.3f}</td>"
                         if c else "<td colspan='4'>no swept level meets the target</td>")
                parts.append(f"<tr><td>{html.escape(p['scene'])}</td><td>{html.escape(p['shading'])}</td>{cells}</tr>")
            parts.append("</table>")
    if charts:
        parts.append("<h2>Charts</h2>")
        for name in ("error_vs_time", "error_vs_triangles", "stability"):
            if os.path.exists(os.path.join(out, name + ".png")):
                parts.append(f"<div class='chart'><img src='{embed(os.path.join(out, name + '.png'))}'></div>")
    elif plt is None:
        parts.append("<p><b>Charts missing:</b> Debian's python3-matplotlib is not installed.</p>")
    if doc.get("stability"):
        parts.append("<h2>Stability under a moving light</h2><table><tr><th>variant</th><th>peak CV</th><th>centroid jitter (px)</th><th>mean centroid error (px)</th></tr>")
        for s in doc["stability"]:
            parts.append(f"<tr><td>{html.escape(s['shading'])}</td><td>{s['peak_cv']:.4f}</td><td>{s['jitter_px']:.3f}</td><td>{s['mean_centroid_err_px']:.3f}</td></tr>")
        parts.append("</table>")
    # Per scene, its worst and its best configuration by RMSE: overall the best are all exact cubes.
    if rows:
        parts.append("<h2>Worst and best configuration of each scene</h2><p>reference | variant | heat map</p>")
        for scene, srows in by_scene(rows).items():
            ranked = sorted(srows, key=lambda r: r["rmse"])
            parts.append(strip(out, ranked[-1]).replace("<h4>", "<h4>worst, ", 1))
            parts.append(strip(out, ranked[0]).replace("<h4>", "<h4>best, ", 1))
    parts.append("<h2>All configurations</h2><table><tr>" + "".join(f"<th>{c}</th>" for c in COLUMNS) + "</tr>")
    for r in rows:
        parts.append("<tr>" + "".join(f"<td>{fmt(r.get(c, ''))}</td>" for c in COLUMNS) + "</tr>")
    parts.append("</table>")
    with open(os.path.join(out, "report.html"), "w") as f:
        f.write("\n".join(parts))


def main():
    if len(sys.argv) != 2:
        print("usage: charts.py DIR", file=sys.stderr)
        return 2
    out = sys.argv[1]
    with open(os.path.join(out, "results.json")) as f:
        doc = json.load(f)
    charts = plt is not None and bool(doc["rows"])
    if plt is None:
        print("charts.py: matplotlib is missing (apt-get install python3-matplotlib); report without charts", file=sys.stderr)
    elif doc["rows"]:
        chart_error_vs_time(doc, out)
        chart_error_vs_triangles(doc, out)
        chart_stability(doc, out)
    report(doc, out, charts)
    return 0 if plt is not None else 3


if __name__ == "__main__":
    sys.exit(main())
