#!/usr/bin/python3
"""tools/bench_chart.py's fits against series whose slopes, lines and exponents are known exactly,
and the whole script on a small bench.json. Usage: test_bench_chart.py OUT_DIR"""
import json
import math
import os
import subprocess
import sys
import unittest

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools")
sys.path.insert(0, TOOLS)
import bench_chart  # noqa: E402

XS = [1e3, 3e3, 1e4, 3e4, 1e5, 3e5, 1e6]  # the triangle sweep's counts


class Fits(unittest.TestCase):
    def test_slope_of_a_power_law_is_its_exponent(self):
        self.assertAlmostEqual(bench_chart.slope(XS, [3 * x ** 0.7 for x in XS]), 0.7, places=9)

    def test_a_fixed_part_keeps_the_log_log_slope_under_one(self):
        # 1 ms + 1 ms per 10^4: linear, yet its log-log slope over 10^3..10^6 is far from 1.
        k = bench_chart.slope(XS, [1 + x / 1e4 for x in XS])
        self.assertLess(k, 0.8)

    def test_linear_fit_recovers_a_line(self):
        a, b, r2 = bench_chart.linear_fit(XS, [0.5 + 2e-3 * x for x in XS])
        self.assertAlmostEqual(a, 0.5, places=6)
        self.assertAlmostEqual(b, 2e-3, places=12)
        self.assertAlmostEqual(r2, 1.0, places=12)

    def test_power_fit_finds_a_line_above_a_fixed_part(self):
        a, b, k, rms = bench_chart.power_fit(XS, [1 + x / 1e4 for x in XS])
        self.assertAlmostEqual(k, 1.0, places=4)
        self.assertAlmostEqual(a, 1.0, places=3)
        self.assertAlmostEqual(b, 1e-4, delta=1e-7)
        self.assertLess(rms, 1e-6)

    def test_power_fit_finds_a_sub_linear_exponent(self):
        a, b, k, _ = bench_chart.power_fit(XS, [1.2 + 0.01 * x ** 0.8 for x in XS])
        self.assertAlmostEqual(k, 0.8, places=4)
        self.assertAlmostEqual(a, 1.2, places=3)

    def test_power_fit_recovers_a_pure_power_law(self):
        a, b, k, _ = bench_chart.power_fit(XS, [2e-6 * x ** 1.3 for x in XS])
        self.assertAlmostEqual(a, 0.0, places=9)
        self.assertAlmostEqual(k, 1.3, places=4)
        self.assertAlmostEqual(b, 2e-6, delta=1e-9)

    def test_power_fit_never_gives_a_negative_fixed_part(self):
        # A line below the origin: the unconstrained best fit is a = -0.5 at k = 1, which is no cost at
        # all; the fit falls back to the best pure power law, steeper than 1 to follow the curve.
        a, b, k, _ = bench_chart.power_fit(XS, [-0.5 + 1e-3 * x for x in XS])
        self.assertEqual(a, 0.0)
        self.assertGreater(b, 0.0)
        self.assertGreater(k, 1.0)

    def test_power_fit_needs_four_points(self):
        self.assertIsNone(bench_chart.power_fit(XS[:3], [1, 2, 3]))

    def test_steepest_step_finds_the_step(self):
        ys = [1 + x / 1e4 for x in XS]
        ys[5:] = [4 * y for y in ys[5:]]  # a step between 10^5 and 3*10^5
        step, lo, hi = bench_chart.steepest_step(XS, ys)
        self.assertEqual((lo, hi), (1e5, 3e5))
        self.assertAlmostEqual(step, math.log(4 * (1 + 30) / (1 + 10)) / math.log(3), places=9)


class Script(unittest.TestCase):
    def test_writes_the_charts_and_the_fits(self):
        out = sys.argv[1] if len(sys.argv) > 1 else "."
        os.makedirs(out, exist_ok=True)
        rows = [{"group": "triangles", "shading": "phong", "width": 512, "height": 512, "triangles": int(x),
                 "pixels": 512 * 512, "wall_ms": {"median": 1 + x / 1e4}, "gpu_ms": {"median": 1 + x / 1e4}}
                for x in XS]
        with open(os.path.join(out, "bench.json"), "w") as f:
            json.dump({"results": rows, "frames": 200, "machine": {"device": "test"}}, f)
        for name in ("bench.png", "bench.svg", "slopes.json"):
            if os.path.exists(os.path.join(out, name)):
                os.remove(os.path.join(out, name))
        run = subprocess.run([sys.executable, os.path.join(TOOLS, "bench_chart.py"),
                              os.path.join(out, "bench.json"), out], capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        for name in ("bench.png", "bench.svg"):
            self.assertGreater(os.path.getsize(os.path.join(out, name)), 1000)
        with open(os.path.join(out, "slopes.json")) as f:
            fits = json.load(f)["triangles"]["phong"]
        self.assertAlmostEqual(fits["power_fit"]["exponent"], 1.0, places=4)
        self.assertAlmostEqual(fits["linear_fit"]["r2"], 1.0, places=9)
        self.assertIn("x^1.000", run.stdout)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
