"""scripts/frame-strip on a synthetic run folder: frames written as a run's --frames writes them."""
import os
import subprocess
import sys
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.environ.get("KITCHENSIM_SOURCE_DIR",
                      os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
FRAME_STRIP = os.path.join(ROOT, "scripts", "frame-strip")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def write_frames(run_dir, camera, count, rate_hz, shape):
    folder = os.path.join(run_dir, "frames", camera)
    os.makedirs(folder)
    rows = ["frame,time_s,delivery_time_s,file,depth_file,ids_file"]
    for k in range(count):
        image = np.zeros(shape, dtype=np.uint8)
        image[..., 1] = 20 * k  # a frame told from the next by its green
        plt.imsave(os.path.join(folder, f"{k:06d}.png"), image)
        rows.append(f"{k},{k / rate_hz},{k / rate_hz},{k:06d}.png,,")
    with open(os.path.join(folder, "frames.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")


def run_script(*args):
    return subprocess.run([sys.executable, FRAME_STRIP, *args], capture_output=True, text=True,
                          timeout=120)


class FrameStripTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="frame_strip_test.")
        self.run = os.path.join(self.tmp.name, "run")
        write_frames(self.run, "head_left", 11, 10.0, (120, 160, 3))
        write_frames(self.run, "palm", 16, 15.0, (120, 160, 3))

    def tearDown(self):
        self.tmp.cleanup()

    def test_one_row_per_camera(self):
        out = os.path.join(self.tmp.name, "strip.png")
        result = run_script(self.run, "--count", "4", "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("wrote " + out, result.stdout)
        with open(out, "rb") as f:
            self.assertEqual(f.read(8), PNG_SIGNATURE)
        strip = plt.imread(out)
        self.assertGreater(strip.shape[1], strip.shape[0])  # 4 frames wide, 2 rows high

    def test_spread_takes_the_first_and_the_last(self):
        sys.path.insert(0, os.path.join(ROOT, "scripts"))
        import importlib.machinery
        import importlib.util
        loader = importlib.machinery.SourceFileLoader("frame_strip", FRAME_STRIP)
        spec = importlib.util.spec_from_loader("frame_strip", loader)
        module = importlib.util.module_from_spec(spec)
        loader.exec_module(module)
        frames = list(range(11))
        self.assertEqual(module.spread(frames, 3), [0, 5, 10])
        self.assertEqual(module.spread(frames, 20), frames)

    def test_a_run_without_frames_exits_2(self):
        empty = os.path.join(self.tmp.name, "empty")
        os.makedirs(empty)
        result = run_script(empty)
        self.assertEqual(result.returncode, 2)
        self.assertIn("frame-strip:", result.stderr)


if __name__ == "__main__":
    unittest.main()
