#!/usr/bin/python3
"""Tests scripts/plot-sweep on a synthetic sweep folder with the columns kitchensim sweep writes
(episodes.csv, aggregate.csv). Run with /usr/bin/python3 (Debian's, with python3-matplotlib). The
repository root is KITCHENSIM_SOURCE_DIR if set, else two folders above this file.
"""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.environ.get("KITCHENSIM_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PLOT_SWEEP = os.path.join(ROOT, "scripts", "plot-sweep")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 10000  # an empty 768 x 480 canvas is a few kB; a labelled plot is well above
POLICIES = ("global", "head-only")

AGGREGATE_HEADER = ["parameter", "bin", "bin_lo", "bin_hi", "policy", "episodes", "successes",
                    "success_rate", "success_lo95", "success_hi95", "median_time_s",
                    "median_time_lo95", "median_time_hi95", "baseline", "diff_vs_baseline",
                    "baseline_only", "policy_only", "mcnemar_p"]
EPISODE_HEADER = ["index", "policy", "seed", "duration_s", "light", "outcome", "failure_reason",
                  "sim_time_s", "physics_steps", "control_ticks", "impacts", "disturbances",
                  "scenario_draws"]


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        for row in rows:
            writer.writerow([row.get(h, "") for h in header])


def write_sweep(folder):
    """Two policies over a numeric parameter (two bins) and a categorical one (two values)."""
    os.makedirs(folder, exist_ok=True)
    aggregate = []
    for k, policy in enumerate(POLICIES):
        aggregate.append({"parameter": "all", "bin": "all", "policy": policy,
                          "success_rate": 0.9 - 0.2 * k})
        for b, (lo, hi) in enumerate(((10.0, 20.0), (20.0, 30.0))):
            rate = 0.95 - 0.1 * b - 0.2 * k
            aggregate.append({"parameter": "duration_s", "bin": b, "bin_lo": lo, "bin_hi": hi,
                              "policy": policy, "success_rate": rate,
                              "success_lo95": rate - 0.15, "success_hi95": min(rate + 0.1, 1)})
        for value in ("dim", "bright"):
            rate = 0.7 if value == "dim" else 0.9
            aggregate.append({"parameter": "light", "bin": value, "bin_lo": value,
                              "bin_hi": value, "policy": policy, "success_rate": rate,
                              "success_lo95": rate - 0.2, "success_hi95": rate + 0.05})
    write_csv(os.path.join(folder, "aggregate.csv"), AGGREGATE_HEADER, aggregate)
    episodes = []
    for i in range(40):
        policy = POLICIES[i % 2]
        failed = i % 7 == 0
        episodes.append({"index": i, "policy": policy, "seed": 1000 + i,
                         "duration_s": 10 + i % 20, "light": ("dim", "bright")[i % 2],
                         "outcome": "timeout" if failed else "completed",
                         "failure_reason": "time limit" if failed else "",
                         "sim_time_s": "" if failed else 8.0 + 0.1 * i})
    write_csv(os.path.join(folder, "episodes.csv"), EPISODE_HEADER, episodes)


def run_script(*args):
    return subprocess.run([sys.executable, PLOT_SWEEP, *args], capture_output=True, text=True,
                          timeout=120)


class PlotSweepTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="plot_sweep_test.")
        self.dir = os.path.join(self.tmp.name, "sweep")
        write_sweep(self.dir)

    def tearDown(self):
        self.tmp.cleanup()

    def test_writes_one_success_plot_per_parameter_and_the_time_distribution(self):
        result = run_script(self.dir)
        self.assertEqual(result.returncode, 0, result.stderr)
        out = os.path.join(self.dir, "plots")
        expected = ["success_duration_s.png", "success_light.png", "time_distribution.png"]
        self.assertEqual(sorted(os.listdir(out)), expected)  # "all" is no parameter; no temps
        for name in expected:
            path = os.path.join(out, name)
            self.assertIn("wrote " + path, result.stdout)
            with open(path, "rb") as f:
                data = f.read()
            self.assertEqual(data[:8], PNG_SIGNATURE, name)
            self.assertGreater(len(data), MIN_PNG_BYTES, name)

    def test_out_option_chooses_the_folder(self):
        out = os.path.join(self.tmp.name, "pngs")
        result = run_script(self.dir, "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.isfile(os.path.join(out, "time_distribution.png")))

    def test_missing_folder_exits_2(self):
        result = run_script(os.path.join(self.tmp.name, "nowhere"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("plot-sweep:", result.stderr)

    def test_unfinished_sweep_exits_2(self):
        os.remove(os.path.join(self.dir, "aggregate.csv"))
        result = run_script(self.dir)
        self.assertEqual(result.returncode, 2)
        self.assertIn("aggregate.csv", result.stderr)

    def test_missing_column_exits_2_naming_it(self):
        write_csv(os.path.join(self.dir, "episodes.csv"), ["index", "policy"], [])
        result = run_script(self.dir)
        self.assertEqual(result.returncode, 2)
        self.assertIn("outcome", result.stderr)

    def test_bad_arguments_exit_2(self):
        self.assertEqual(run_script().returncode, 2)


if __name__ == "__main__":
    unittest.main()
