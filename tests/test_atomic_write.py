#!/usr/bin/python3
"""tools/atomic_write.py, which the chart scripts write through: a file is replaced whole or not at all,
keeps its mode, is written through a symlink to its target, and a failed write leaves the old bytes
and no temporary file; and charts.py, past a file-size limit, exits 4 with the report as it was.
Usage: test_atomic_write.py OUT_DIR"""
import json
import os
import resource
import signal
import stat
import subprocess
import sys
import tempfile
import unittest

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools")
sys.path.insert(0, TOOLS)
import atomic_write  # noqa: E402

OUT = sys.argv.pop(1) if len(sys.argv) > 1 else tempfile.gettempdir()


def read(path):
    with open(path, "rb") as f:
        return f.read()


class AtomicWrite(unittest.TestCase):
    def setUp(self):
        os.makedirs(OUT, exist_ok=True)
        self.dir = tempfile.mkdtemp(dir=OUT, prefix="atomic-write-")

    def tearDown(self):
        subprocess.run(["rm", "-rf", self.dir], check=True)

    def test_replaces_and_keeps_the_mode(self):
        path = os.path.join(self.dir, "report.html")
        with open(path, "w") as f:
            f.write("old, and longer than the new")
        os.chmod(path, 0o640)
        atomic_write.write_text(path, "new")
        self.assertEqual(read(path), b"new")
        self.assertEqual(stat.S_IMODE(os.stat(path).st_mode), 0o640)
        self.assertEqual(os.listdir(self.dir), ["report.html"])

    def test_a_symlinks_target_is_replaced_and_the_link_kept(self):
        os.mkdir(os.path.join(self.dir, "real"))
        target = os.path.join(self.dir, "real", "bench.svg")
        with open(target, "w") as f:
            f.write("old")
        link = os.path.join(self.dir, "link.svg")
        os.symlink("real/bench.svg", link)
        atomic_write.write_text(link, "new")
        self.assertTrue(os.path.islink(link))
        self.assertEqual(read(target), b"new")
        self.assertEqual(os.listdir(os.path.join(self.dir, "real")), ["bench.svg"])

    def test_a_failed_write_keeps_the_old_bytes(self):
        path = os.path.join(self.dir, "slopes.json")
        with open(path, "w") as f:
            f.write("old")

        def half(f):
            f.write(b"half of it")
            raise OSError(28, "No space left on device")
        with self.assertRaises(atomic_write.WriteError) as caught:
            atomic_write.write_atomic(path, half)
        self.assertIn("slopes.json: cannot write: No space left on device", str(caught.exception))
        self.assertEqual(read(path), b"old")
        self.assertEqual(os.listdir(self.dir), ["slopes.json"])

    def test_charts_past_a_size_limit_keep_the_report(self):
        out = os.path.join(self.dir, "compare")
        os.mkdir(out)
        rows = [{"scene": "s", "shading": "phong", "tessellation": t, "triangles": 100 * t, "wall_ms": 1.0 / t, "gpu_ms": 1.0,
                 "vertex_invocations": 1, "fragment_invocations": 1, "rmse": 0.1 / t, "psnr": 20.0, "max_err": 0.2, "p99_err": 0.1,
                 "over_2": 0.1, "over_8": 0.0, "peak_err": 0.0, "centroid_px": 0.0, "coverage_mismatch": 0,
                 "nonfinite_pixels": 0, "image": "i.png", "heat_image": "h.png", "reference_image": "r.png"} for t in (8, 16)]
        with open(os.path.join(out, "results.json"), "w") as f:
            json.dump({"rows": rows}, f)
        report = os.path.join(out, "report.html")
        with open(report, "w") as f:
            f.write("the old report")

        def limit():
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (2000, 2000))
        run = subprocess.run(["/usr/bin/python3", os.path.join(TOOLS, "charts.py"), out], preexec_fn=limit,
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 4, run.stderr)
        self.assertRegex(run.stderr, r"charts.py: .*compare/[a-z_]+\.(png|svg|html): cannot write: File too large")
        self.assertEqual(read(report), b"the old report")
        self.assertEqual(sorted(n for n in os.listdir(out) if n.startswith(".")), [])


if __name__ == "__main__":
    unittest.main()
