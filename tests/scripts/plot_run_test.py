#!/usr/bin/python3
"""Tests scripts/plot-run on synthetic run folders written to the run folder contract (trace.csv
and events.csv of the kitchen case study), and on a world-only trace without the case-study
columns. Run with /usr/bin/python3 (Debian's, with python3-matplotlib). The repository root is
KITCHENSIM_SOURCE_DIR if set, else two folders above this file.
"""
import csv
import importlib.machinery
import importlib.util
import math
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.environ.get("KITCHENSIM_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPTS = os.path.join(ROOT, "scripts")
PLOT_RUN = os.path.join(SCRIPTS, "plot-run")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
# An empty 1000 x 500 canvas compresses to a few kB; four labelled plots are far above this.
MIN_PNG_BYTES = 20000
FIGURES = ("utilities.png", "efficiencies.png", "tcp.png", "timeline.png", "joints.png")
# the robot's joints as kitchensim names them: the unit in the name; `_q` is a resource's quality
JOINTS = {"robot_arm_joint1_position_rad": 0.3, "robot_head_pan_joint_position_rad": -0.4,
          "robot_head_tilt_joint_position_rad": 0.6, "robot_left_finger_joint_position_m": 0.04}

CAMERAS = ("head_stereo_camera", "palm_camera")
RESOURCES = CAMERAS + ("microphone_array", "force_torque", "tactile")
SKILLS = ("localise_stereo", "approach_head_stereo", "approach_palm_camera", "move_vertical",
          "move_lateral", "grasp", "transport", "listen", "align_head")
DT = 0.1  # 400 rows over 40 s
# The synthetic episode: (start_s, active skill of main) until the next start.
MAIN_PLAN = ((0.0, "localise_stereo"), (5.0, "approach_head_stereo"),
             (14.0, "approach_palm_camera"), (18.0, "move_vertical"),
             (19.5, "approach_palm_camera"), (24.0, "approach_head_stereo"),
             (26.0, "move_lateral"), (27.0, "approach_head_stereo"), (30.0, "grasp"),
             (33.0, "transport"))
PALM_OCCLUDED = (18.0, 19.5)
HEAD_OCCLUDED = (26.0, 27.0)
PALM_OFF_S = 28.0
TARGET = (0.6, 0.2, 0.95)
ARM_E = 0.9  # the arm's resource efficiency, a factor in both approach skills' E
START = (0.3, -0.4, 1.2)


def load_plot_run():
    """scripts/plot-run as a module (it has no .py suffix), with scripts/ importable."""
    if SCRIPTS not in sys.path:
        sys.path.insert(0, SCRIPTS)
    loader = importlib.machinery.SourceFileLoader("plot_run", PLOT_RUN)
    spec = importlib.util.spec_from_loader("plot_run", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def at(plan, t):
    current = ""
    for start, skill in plan:
        if t >= start - 1e-9:
            current = skill
    return current


def inside(interval, t):
    return interval[0] - 1e-9 <= t < interval[1] - 1e-9


def cell(v):
    if isinstance(v, str):
        return v
    return "" if v is None or math.isnan(v) else repr(round(v, 6))


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        for row in rows:
            writer.writerow([cell(row.get(h)) for h in header])


def case_study_header():
    header = ["time_s", "active_skill", "listener_skill"]
    for s in SKILLS:
        header += [s + "_E", s + "_a", s + "_Ea"]
    for r in RESOURCES:
        header += [r + "_av", r + "_q", r + "_E"]
    header += [c + f for c in CAMERAS for f in ("_illumination", "_noise", "_range")]
    header += [c + "_occluded" for c in CAMERAS]
    header += ["robot_tcp_" + a + "_m" for a in "xyz"]
    header += ["robot_tcp_q" + a for a in "wxyz"] + ["robot_gripper_width_m"]
    header += list(JOINTS)
    header += [c + "_est_" + a + "_m" for c in CAMERAS for a in "xyz"]
    header += ["target_true_" + a + "_m" for a in "xyz"]
    return header


def case_study_rows():
    rows = []
    for i in range(400):
        t = i * DT
        main = at(MAIN_PLAN, t)
        progress = min(max((t - 5.0) / 25.0, 0.0), 1.0)  # the approach from 5 s to 30 s
        tcp = [s + (g - s) * progress for s, g in zip(START, TARGET)]
        if main == "move_vertical":
            tcp[2] += 0.05
        if main == "move_lateral":
            tcp[1] += 0.04
        palm_off = t >= PALM_OFF_S
        palm_occ = inside(PALM_OCCLUDED, t)
        head_occ = inside(HEAD_OCCLUDED, t)
        wobble = 0.03 * math.sin(7.0 * t)
        head_e = 0.0 if head_occ or t >= 30.0 else 0.75 + wobble
        palm_e = 0.0 if palm_occ or palm_off else min(1.0, 0.3 + 0.9 * progress + wobble)
        row = {"time_s": t, "active_skill": main,
               "listener_skill": "align_head" if 35.0 <= t < 37.0 else "listen"}
        for s in SKILLS:
            row[s + "_a"] = 1.0
        for skill, e, a in (("approach_head_stereo", head_e, 0.8),
                            ("approach_palm_camera", palm_e, 1.0)):  # the paper's affinities
            e *= ARM_E  # a skill is as efficient as its weakest resources together
            row.update({skill + "_E": e, skill + "_a": a, skill + "_Ea": e * a})
        row.update({"head_stereo_camera_E": head_e, "palm_camera_E": palm_e,
                    "head_stereo_camera_av": 0.0 if head_occ else 1.0,
                    "palm_camera_av": 0.0 if palm_occ or palm_off else 1.0,
                    "head_stereo_camera_occluded": 1.0 if head_occ else 0.0,
                    "palm_camera_occluded": 1.0 if palm_occ else 0.0,
                    "palm_camera_illumination": 0.8, "palm_camera_noise": 0.1,
                    "palm_camera_range": 0.5 - 0.4 * progress,
                    "robot_gripper_width_m": 0.02 if t >= 31.0 else 0.08})
        row.update({"robot_tcp_" + a + "_m": v for a, v in zip("xyz", tcp)})
        row.update({"robot_tcp_qw": 1.0, "robot_tcp_qx": 0.0, "robot_tcp_qy": 0.0,
                    "robot_tcp_qz": 0.0})
        row.update({"target_true_" + a + "_m": v for a, v in zip("xyz", TARGET)})
        row.update({name: value * progress for name, value in JOINTS.items()})
        for camera, seen in (("head_stereo_camera", head_e > 0), ("palm_camera", palm_e > 0)):
            for k, (a, v) in enumerate(zip("xyz", TARGET)):
                noise = 0.01 * math.sin(3.0 * t + k)  # empty cells when nothing was measured
                row[camera + "_est_" + a + "_m"] = v + noise if seen else None
        rows.append(row)
    return rows


# events.csv: the fixed columns, the details' columns (an impact's speed and materials), the note
EVENT_HEADER = ["time_s", "category", "kind", "subject", "other", "value", "x_m", "y_m", "z_m",
                "materials", "speed_mps", "note"]


def case_study_events():
    def event(t, category, kind, subject="", other="", value=0.0, p=(0.0, 0.0, 0.0)):
        return {"time_s": t, "category": category, "kind": kind, "subject": subject,
                "other": other, "value": value, "x_m": p[0], "y_m": p[1], "z_m": p[2]}

    return [event(5.0, "transition", "localised", "localise_stereo", "approach_head_stereo"),
            event(14.0, "transition", "head_to_hand", "approach_head_stereo",
                  "approach_palm_camera"),
            event(18.0, "disturbance", "occlusion_start", "palm_camera"),
            event(18.0, "transition", "palm_occluded", "approach_palm_camera", "move_vertical"),
            event(19.5, "disturbance", "occlusion_end", "palm_camera"),
            event(19.5, "transition", "palm_free", "move_vertical", "approach_palm_camera"),
            event(24.0, "transition", "hand_to_head", "approach_palm_camera",
                  "approach_head_stereo"),
            event(26.0, "disturbance", "occlusion_start", "head_stereo_camera"),
            event(26.0, "transition", "head_occluded", "approach_head_stereo", "move_lateral"),
            event(27.0, "disturbance", "occlusion_end", "head_stereo_camera"),
            event(27.0, "transition", "head_free", "move_lateral", "approach_head_stereo"),
            event(PALM_OFF_S, "disturbance", "sensor_off", "palm_camera"),
            event(30.0, "transition", "reached", "approach_head_stereo", "grasp"),
            event(33.0, "transition", "grasped", "grasp", "transport"),
            event(34.8, "impact", "contact", "floor", "white_mug", 0.8, (0.4, -0.5, 0.0)),
            event(34.9, "sound", "impact", "microphone_array", "", 0.9, (0.4, -0.5, 0.0)),
            event(35.0, "transition", "TA_object_fell", "listen", "align_head"),
            event(37.0, "transition", "T3_nothing_found", "align_head", "listen")]


def write_case_study_run(folder, with_occlusion_columns=True, with_skill_columns=True):
    os.makedirs(folder, exist_ok=True)
    header = case_study_header()
    if not with_occlusion_columns:
        header = [h for h in header if not h.endswith("_occluded")]
    if not with_skill_columns:
        header = [h for h in header if h not in ("active_skill", "listener_skill")]
    write_csv(os.path.join(folder, "trace.csv"), header, case_study_rows())
    write_csv(os.path.join(folder, "events.csv"), EVENT_HEADER, case_study_events())


def write_world_only_run(folder):
    """Like today's world-only episode: props and the robot's TCP, no skills or estimates."""
    os.makedirs(folder, exist_ok=True)
    header = ["time_s", "light_level", "red_mug_x_m", "red_mug_y_m", "red_mug_z_m"]
    header += ["robot_tcp_" + a + "_m" for a in "xyz"] + ["robot_gripper_width_m"]
    rows = [{"time_s": i * 0.01, "light_level": 1.0, "red_mug_x_m": 0.75, "red_mug_y_m": 0.25,
             "red_mug_z_m": 0.9, "robot_tcp_x_m": 0.2 + 0.001 * i, "robot_tcp_y_m": 0.0,
             "robot_tcp_z_m": 2.09, "robot_gripper_width_m": 0.08} for i in range(300)]
    write_csv(os.path.join(folder, "trace.csv"), header, rows)
    write_csv(os.path.join(folder, "events.csv"), EVENT_HEADER,
              [{"time_s": 0.0, "category": "disturbance", "kind": "light", "subject": "scene",
                "value": 1.0}])


def run_script(*args):
    return subprocess.run([sys.executable, PLOT_RUN, *args], capture_output=True, text=True,
                          timeout=120)


def assert_png(test, path):
    test.assertTrue(os.path.isfile(path), path)
    with open(path, "rb") as f:
        data = f.read()
    test.assertEqual(data[:8], PNG_SIGNATURE, path)
    test.assertGreater(len(data), MIN_PNG_BYTES, path)


class PlotRunTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="plot_run_test.")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def test_case_study_run_writes_the_five_figures(self):
        run_dir = os.path.join(self.dir, "run")
        write_case_study_run(run_dir)
        result = run_script(run_dir)
        self.assertEqual(result.returncode, 0, result.stderr)
        out = os.path.join(run_dir, "plots")
        for name in FIGURES:
            assert_png(self, os.path.join(out, name))
            self.assertIn("wrote " + os.path.join(out, name), result.stdout)
        self.assertNotIn("skipped", result.stdout)
        self.assertEqual(sorted(os.listdir(out)), sorted(FIGURES))  # no temporary left over

    def test_out_option_chooses_the_folder(self):
        run_dir, out = os.path.join(self.dir, "run"), os.path.join(self.dir, "a", "b")
        write_case_study_run(run_dir, with_occlusion_columns=False)
        result = run_script(run_dir, "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in FIGURES:
            assert_png(self, os.path.join(out, name))
        self.assertFalse(os.path.exists(os.path.join(run_dir, "plots")))

    def test_world_only_trace_skips_the_case_study_figures(self):
        run_dir = os.path.join(self.dir, "world")
        write_world_only_run(run_dir)
        result = run_script(run_dir)
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ("utilities.png", "efficiencies.png", "timeline.png"):
            self.assertIn("skipped " + name, result.stdout)
            self.assertFalse(os.path.exists(os.path.join(run_dir, "plots", name)))
        assert_png(self, os.path.join(run_dir, "plots", "tcp.png"))  # the TCP is in the trace

    def test_trace_with_time_only_and_no_events_skips_everything(self):
        run_dir = os.path.join(self.dir, "bare")
        os.makedirs(run_dir)
        write_csv(os.path.join(run_dir, "trace.csv"), ["time_s"],
                  [{"time_s": i * 0.01} for i in range(10)])
        result = run_script(run_dir)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.count("skipped "), len(FIGURES), result.stdout)
        self.assertIn("no events.csv", result.stdout)

    def test_missing_folder_exits_2(self):
        result = run_script(os.path.join(self.dir, "nowhere"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("plot-run:", result.stderr)
        self.assertIn("nowhere", result.stderr)

    def test_missing_trace_exits_2(self):
        result = run_script(self.dir)
        self.assertEqual(result.returncode, 2)
        self.assertIn("trace.csv", result.stderr)

    def test_bad_arguments_exit_2(self):
        self.assertEqual(run_script().returncode, 2)
        self.assertEqual(run_script(self.dir, "--colour", "red").returncode, 2)


class PlotRunLogicTest(unittest.TestCase):
    """What the figures mark, read back from the synthetic episode's plan."""

    @classmethod
    def setUpClass(cls):
        cls.plot_run = load_plot_run()
        cls.tmp = tempfile.TemporaryDirectory(prefix="plot_run_logic.")
        write_case_study_run(os.path.join(cls.tmp.name, "columns"))
        write_case_study_run(os.path.join(cls.tmp.name, "events"), with_occlusion_columns=False)
        cls.from_columns = cls.plot_run.Run(os.path.join(cls.tmp.name, "columns"))
        cls.from_events = cls.plot_run.Run(os.path.join(cls.tmp.name, "events"))
        write_case_study_run(os.path.join(cls.tmp.name, "no_skills"), with_skill_columns=False)
        cls.without_skills = cls.plot_run.Run(os.path.join(cls.tmp.name, "no_skills"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assertTimes(self, actual, expected):
        self.assertEqual(len(actual), len(expected), actual)
        for a, e in zip(actual, expected):
            self.assertAlmostEqual(a, e, places=6)  # times are written with 6 decimals

    def test_runs_split_on_label_changes_and_skip_empty_cells(self):
        runs = self.plot_run.runs([0.0, 1.0, 2.0, 3.0, 4.0], ["a", "a", "", "b", "b"], 5.0)
        self.assertEqual(runs, [(0.0, 2.0, "a"), (3.0, 5.0, "b")])

    def test_switches_are_the_camera_changes_labelled_with_their_transition(self):
        # move_lateral between two head-stereo approaches (26-27 s) is no switch.
        switches = self.plot_run.approach_switches(self.from_columns)
        self.assertTimes([t for t, _ in switches], [14.0, 24.0])
        self.assertEqual([label for _, label in switches], ["head_to_hand", "hand_to_head"])

    def test_without_the_active_skill_switches_are_the_transitions_between_approaches(self):
        # Only those from one approach place to the other: not into, out of or via a move.
        switches = self.plot_run.approach_switches(self.without_skills)
        self.assertTimes([t for t, _ in switches], [14.0, 24.0])
        self.assertEqual([label for _, label in switches], ["head_to_hand", "hand_to_head"])

    def test_corrective_moves_are_the_transitions_into_them(self):
        moves = self.plot_run.corrective_moves(self.from_columns)
        self.assertTimes([t for t, _ in moves], [PALM_OCCLUDED[0], HEAD_OCCLUDED[0]])
        self.assertEqual([m for _, m in moves], ["move_vertical", "move_lateral"])

    def test_occlusions_from_columns_and_from_events_agree(self):
        for run in (self.from_columns, self.from_events):
            occlusions = self.plot_run.occlusions(run)
            self.assertEqual(sorted(occlusions), ["head_stereo_camera", "palm_camera"])
            self.assertTimes(occlusions["palm_camera"][0], PALM_OCCLUDED)
            self.assertTimes(occlusions["head_stereo_camera"][0], HEAD_OCCLUDED)

    def test_a_sensor_left_off_stays_off_until_the_end(self):
        off = self.plot_run.sensor_off(self.from_columns)
        self.assertEqual(len(off), 1)
        self.assertAlmostEqual(off[0][0], PALM_OFF_S)
        self.assertAlmostEqual(off[0][1], 40.0)  # 400 rows of 0.1 s: the last one ends at 40 s
        self.assertEqual(off[0][2], "palm_camera")

    def test_joint_columns_are_the_positions_not_the_qualities(self):
        columns = self.plot_run.joint_columns(self.from_columns)
        self.assertEqual(columns["_position_rad"],
                         ["robot_arm_joint1_position_rad", "robot_head_pan_joint_position_rad",
                          "robot_head_tilt_joint_position_rad"])
        self.assertEqual(columns["_position_m"], ["robot_left_finger_joint_position_m"])
        everything = [c for names in columns.values() for c in names]
        self.assertFalse([c for c in everything if c.endswith("_q")])

    def test_empty_cells_read_as_nan(self):
        estimate = self.from_columns.values("palm_camera_est_x_m")
        occluded = self.from_columns.values("palm_camera_occluded") >= 0.5
        self.assertTrue(all(math.isnan(v) for v in estimate[occluded]))
        self.assertFalse(any(math.isnan(v) for v in estimate[:100]))  # before any occlusion


if __name__ == "__main__":
    unittest.main()
