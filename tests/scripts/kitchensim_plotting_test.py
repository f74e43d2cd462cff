#!/usr/bin/python3
"""Tests scripts/kitchensim_plotting.py, what plot-run and plot-sweep share: CSV columns, atomic
figure files, exit code 2 on input errors. Run with /usr/bin/python3 (Debian's, with
python3-matplotlib). The repository root is KITCHENSIM_SOURCE_DIR if set, else two folders above
this file.
"""
import io
import math
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stderr

ROOT = os.environ.get("KITCHENSIM_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))

import kitchensim_plotting as kp  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


class KitchensimPlottingTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="kitchensim_plotting_test.")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_columns_with_empty_cells_short_rows_and_a_trailing_comma(self):
        table = kp.read_table(self.write("t.csv", "time_s,skill,E,\n0,a,0.5,\n0.1,,\n0.2,b,x\n"))
        self.assertEqual(table.names, ["time_s", "skill", "E"])
        self.assertEqual(len(table), 3)
        self.assertEqual(table.text("skill"), ["a", "", "b"])
        e = table.numbers("E")
        self.assertEqual(e[0], 0.5)
        self.assertTrue(math.isnan(e[1]) and math.isnan(e[2]))  # missing, and not a number
        self.assertTrue(table.has("time_s", "E"))
        self.assertFalse(table.has("time_s", "a"))
        self.assertEqual(table.where("skill", "b").text("time_s"), ["0.2"])

    def test_unreadable_or_empty_csv_is_a_usage_error(self):
        with self.assertRaises(kp.UsageError):
            kp.read_table(os.path.join(self.dir, "absent.csv"))
        with self.assertRaises(kp.UsageError):
            kp.read_table(self.write("empty.csv", ""))

    def test_save_figure_replaces_atomically_and_leaves_no_temporary(self):
        path = os.path.join(self.dir, "f.png")
        self.write("f.png", "old")
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
        self.assertEqual(kp.save_figure(fig, path), path)
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertEqual(os.listdir(self.dir), ["f.png"])
        self.assertFalse(plt.fignum_exists(fig.number))  # closed

    def test_failed_save_keeps_the_old_file_and_removes_the_temporary(self):
        path = self.write("f.png", "old")
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
        fig.text(0.5, 0.5, "$\\notacommand$")  # a mathtext error: raised while rendering
        with self.assertRaises(Exception):
            kp.save_figure(fig, path)
        with open(path) as f:
            self.assertEqual(f.read(), "old")
        self.assertEqual(os.listdir(self.dir), ["f.png"])

    def test_run_maps_usage_errors_to_exit_2_with_the_program_name(self):
        def main():
            raise kp.UsageError("x.csv: no rows")

        stderr = io.StringIO()
        with redirect_stderr(stderr):
            self.assertEqual(kp.run("plot-x", main), 2)
        self.assertEqual(stderr.getvalue(), "plot-x: x.csv: no rows\n")
        self.assertEqual(kp.run("plot-x", lambda: 0), 0)

    def test_input_dir_rejects_a_missing_folder(self):
        self.assertEqual(kp.input_dir(self.dir, "a run"), self.dir)
        with self.assertRaises(kp.UsageError):
            kp.input_dir(os.path.join(self.dir, "no"), "a run")


if __name__ == "__main__":
    unittest.main()
