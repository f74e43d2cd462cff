#!/usr/bin/env python3
"""The catalogue of hostile inputs (issue 18): every case is a set of files and a kitchensim
command that must stop with the exit code and the message form the case names.

    hostile_cases.py --kitchensim BUILD/cli/kitchensim --work DIR [--shard K/N]
        runs the cases (all, or those with index mod N == K) and prints one line per problem and
        the summary: crashes, hangs, accepted bad input, leftovers, errors without a location
        where a location exists, wrong exit codes. Exit status 1 when any count is not 0.
    hostile_cases.py --write DIR
        writes every case's files into DIR/<kind>/ (the fuzzers' seed corpus, scripts/fuzz).
    hostile_cases.py --list
        one line per case: id, exit code, message form.

Message forms, checked on the first line of stderr:
    located  FILE:LINE: [KEY: ]MESSAGE   with LINE > 0 (the error is about a place in a file)
    file     FILE: [WHAT: ]MESSAGE       where a line means nothing (WAV, binary, sizes)
    cli      <command line>: OPTION: MESSAGE
    usage    CLI11's usage error (exit 2): an unknown option, a missing argument
    ok       exit 0: a valid input next to the hostile ones, so that the runner itself is tested
    failed   exit 3: a scene that loads but that the physics monitor stops; `contains` is looked
             for in the output, where the episode's outcome and reason are
Every case besides: no "internal error", no sanitizer report or signal, no hang (timeout), no
temporary file left in the case's folder, printable ASCII only, no number of 60 digits.

The cases of outputs (write failures exit 2 naming the output, temporary files cleaned after
errors, the --out extension rule) check issue 17's single file writer; the whole episodes that
the physics monitor stops check its exit code 3 for a failed task.
"""

import argparse
import json
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import time
import wave
import zlib

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ASSETS = os.path.join(SOURCE, "assets")
SHARED = os.path.abspath(os.path.join(SOURCE, "..", "shared"))


class Case:
    def __init__(self, id, kind, args, files=None, code=2, form="located", file=None, line=None,
                 key=None, contains=None, hold_lock=None, timeout=None):
        self.id = id
        self.kind = kind  # scene, scenario, sweep, urdf, fll, fis, fcl, skills, net, wav, ...
        self.args = args  # the command after "kitchensim"; {dir} is the case's folder
        self.files = files or {}  # name in the case folder -> str or bytes (or None: a folder)
        self.code = code
        self.form = form
        self.file = file  # the file the message must name (relative to the case folder)
        self.line = line  # the line it must name, when known
        self.key = key  # the key it must name, when known
        self.contains = contains  # a part of the message
        self.hold_lock = hold_lock  # a folder whose sweep.lock another process holds
        self.timeout = timeout


CASES = []


def case(*args, **kwargs):
    CASES.append(Case(*args, **kwargs))


# --- shared text --------------------------------------------------------------------------------

KITCHEN = os.path.join(ASSETS, "scenes", "kitchen.yaml")
SCENARIO_HEAD = "scene: %s\n" % KITCHEN  # line 1 of every scenario case
FLOOR = "nodes:\n  - name: floor\n    shape: {box: [4, 4, 0.1]}\n"  # lines 1-3 of scene cases
MUG = ("  - name: mug\n    pose: {xyz: [0, 0, 1]}\n    shape: {cylinder: {radius: 0.04, length: "
       "0.1}}\n    body: {type: dynamic, mass: 0.3}\n")  # lines 4-7
ARRAY = os.path.join(ASSETS, "robots", "head_mics.yaml")
CASE_STUDY_FILE = os.path.join(ASSETS, "tasks", "case_study.yaml")
with open(CASE_STUDY_FILE) as f:
    CASE_STUDY = f.read()
CAMERA_FLL = os.path.join(ASSETS, "fuzzy", "camera_quality.fll")


def run_scenario(name="s.yaml"):
    return ["run", "{dir}/" + name, "--duration", "0.01", "--out", "{dir}/out"]


def scene_command(name="scene.yaml"):
    return ["scene", "{dir}/" + name]


def binary_garbage(n=3000, seed=7):
    out = bytearray()
    x = seed
    for _ in range(n):
        x = (1103515245 * x + 12345) & 0x7FFFFFFF
        out.append((x >> 16) & 0xFF)
    return bytes(out)


# --- command-line options -----------------------------------------------------------------------

DEFAULT = os.path.join(ASSETS, "scenarios", "default.yaml")
for i, value in enumerate(["nan", "inf", "-inf", "1e300", "-1", "0", "5s", "0x10"]):
    case("cli_run_duration_%d" % i, "cli", ["run", DEFAULT, "--duration", value, "--out", "{dir}/o"],
         form="cli", key="--duration", contains="expected a number in [0.001, 1000000] s")
for i, value in enumerate(["-1", "18446744073709551616", "1.5", "seven", "-0"]):
    case("cli_run_seed_%d" % i, "cli", ["run", DEFAULT, "--seed", value, "--out", "{dir}/o"],
         form="cli", key="--seed", contains="[0, 18446744073709551615]")
case("cli_listen_duration", "cli", ["listen", DEFAULT, "--duration", "nan", "--out", "{dir}/m.wav"],
     form="cli", key="--duration")
case("cli_listen_seed", "cli", ["listen", DEFAULT, "--seed", "-5", "--out", "{dir}/m.wav"],
     form="cli", key="--seed")
case("cli_render_time_nan", "cli", ["render", DEFAULT, "--camera", "head_left", "--time", "nan",
                                    "--out", "{dir}/f.png"], form="cli", key="--time")
case("cli_render_time_negative", "cli", ["render", DEFAULT, "--camera", "head_left", "--time",
                                         "-1", "--out", "{dir}/f.png"], form="cli", key="--time")
case("cli_export_time_huge", "cli", ["export", DEFAULT, "--time", "1e300", "--out", "{dir}/k.glb"],
     form="cli", key="--time")
case("cli_sweep_jobs_zero", "cli", ["sweep", "{dir}/none.yaml", "--jobs", "0"], form="cli",
     key="--jobs")
case("cli_sweep_jobs_huge", "cli", ["sweep", "{dir}/none.yaml", "--jobs", "100000"], form="cli",
     key="--jobs")
case("cli_sweep_wall_limit_nan", "cli", ["sweep", "{dir}/none.yaml", "--wall-limit", "nan"],
     form="cli", key="--wall-limit")
case("cli_sweep_shard", "cli", ["sweep", os.path.join(ASSETS, "sweeps", "default_acceptance.yaml"),
                                "--shard", "3/2", "--out", "{dir}/o"], form="cli", key="--shard")
case("cli_replay_episode_negative", "cli", ["replay", "{dir}", "--episode", "-1"], form="cli",
     key="--episode")
case("cli_fuzzy_table_billion", "cli", ["fuzzy", CAMERA_FLL, "--set", "noise=0.01", "--set",
                                        "range=0.5", "--table", "illumination=0:1:1000000000"],
     form="cli", key="--table", contains="[2, 10000000]")
case("cli_fuzzy_table_one_step", "cli", ["fuzzy", CAMERA_FLL, "--set", "noise=0.01", "--set",
                                         "range=0.5", "--table", "illumination=0:1:1"],
     form="cli", key="--table")
case("cli_fuzzy_table_malformed", "cli", ["fuzzy", CAMERA_FLL, "--table", "illumination=0:1"],
     form="cli", key="--table")
case("cli_fuzzy_set_nan", "cli", ["fuzzy", CAMERA_FLL, "--set", "illumination=nan"], form="cli",
     key="--set")
case("cli_fuzzy_set_overflow", "cli", ["fuzzy", CAMERA_FLL, "--set", "illumination=1e400"],
     form="cli", key="--set")
case("cli_fuzzy_set_unknown", "cli", ["fuzzy", CAMERA_FLL, "--set", "colour=1"], form="cli",
     key="--set")
case("cli_fuzzy_set_binary", "cli", ["fuzzy", CAMERA_FLL, "--set", "illumination=\x1b[2J"],
     form="cli", key="--set", contains="\\x1b")
HEATER = """Engine: heater
InputVariable: temperature
  range: 0.000 40.000
  lock-range: false
  term: cold Ramp 20.000 0.000
  term: hot Ramp 20.000 40.000
OutputVariable: power
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  term: low Triangle 0.000 0.000 1.000
  term: high Triangle 0.000 1.000 1.000
RuleBlock: rules
  implication: Minimum
  activation: General
  rule: if temperature is cold then power is high
  rule: if temperature is hot then power is low
"""
case("cli_fuzzy_set_outside_range", "cli", ["fuzzy", "{dir}/heater.fll", "--set",
                                            "temperature=1e300"],
     files={"heater.fll": HEATER}, form="cli", key="--set", contains="in its range [0, 40]")
case("cli_fuzzy_table_outside_range", "cli", ["fuzzy", "{dir}/heater.fll", "--table",
                                              "temperature=-5:10:3"],
     files={"heater.fll": HEATER}, form="cli", key="--table")
case("cli_fuzzy_heater_ok", "cli", ["fuzzy", "{dir}/heater.fll", "--set", "temperature=10"],
     files={"heater.fll": HEATER}, code=0, form="ok")
case("cli_locate_size_nan", "cli", ["locate", "--image", "{dir}/i.png", "--calib", "{dir}/c.yml",
                                    "--size-m", "nan"], form="cli", key="--size-m")
case("cli_locate_time_negative", "cli", ["locate", "--image", "{dir}/i.png", "--calib",
                                         "{dir}/c.yml", "--time", "-1"], form="cli", key="--time")
case("cli_render_pose_far", "cli", ["render", os.path.join(ASSETS, "scenes", "kitchen.yaml"),
                                    "--camera", "free", "--pose", "1e9,0,1,0,0,0", "--out",
                                    "{dir}/f.png"], form="cli", key="--pose")
case("cli_render_pose_text", "cli", ["render", os.path.join(ASSETS, "scenes", "kitchen.yaml"),
                                     "--camera", "free", "--pose", "a,b", "--out", "{dir}/f.png"],
     form="cli", key="--pose")
case("cli_unknown_option", "cli", ["run", DEFAULT, "--speed", "11"], form="usage")
case("cli_missing_argument", "cli", ["robot"], form="usage")
case("cli_unknown_command", "cli", ["fly"], form="usage")

# --- scenarios ----------------------------------------------------------------------------------


def scenario(id, body, line=None, key=None, contains=None, files=None, form="located", code=2):
    all_files = {"s.yaml": SCENARIO_HEAD + body}
    all_files.update(files or {})
    case("scenario_" + id, "scenario", run_scenario(), files=all_files, code=code, form=form,
         file="s.yaml" if form == "located" else None, line=line, key=key, contains=contains)


scenario("seed_negative", "seed: -1\n", 2, "seed", "negative")
scenario("seed_overflow", "seed: 18446744073709551616\n", 2, "seed")
scenario("seed_fraction", "seed: 1.5\n", 2, "seed")
scenario("seed_twice", "seed: 1\nseed: 2\n", 3, "seed", "duplicate key")
scenario("duration_nan", "duration_s: .nan\n", 2, "duration_s", "expected a number")
scenario("duration_huge", "duration_s: 1e300\n", 2, "duration_s", "[0.001, 1000000] s")
scenario("duration_negative", "duration_s: -1\n", 2, "duration_s")
scenario("physics_rate_huge", "physics: {rate_hz: 1e12}\n", 2, "physics.rate_hz", "Hz")
scenario("physics_rate_zero", "physics: {rate_hz: 0}\n", 2, "physics.rate_hz")
scenario("solver_iterations_huge", "physics: {solver_iterations: 100000}\n", 2,
         "physics.solver_iterations")
scenario("collision_margin_huge", "physics: {collision_margin_m: 10}\n", 2,
         "physics.collision_margin_m", "m")
scenario("control_rate_zero", "control: {rate_hz: 0}\n", 2, "control.rate_hz")
DROP = "disturbances:\n  - drop:\n      node: white_mug\n"  # lines 2-4
scenario("drop_velocity_huge", DROP + "      time: 1\n      pose: {xyz: [1, 0.5, 1.3]}\n"
         "      velocity: [0, 0, -1e4]\n", 7, None, "m/s")
scenario("drop_spin_huge", DROP + "      time: 1\n      pose: {xyz: [1, 0.5, 1.3]}\n"
         "      angular_velocity: [1e6, 0, 0]\n", 7, None, "rad/s")
scenario("drop_time_outside", DROP + "      time: {uniform: [-5, -3]}\n"
         "      pose: {xyz: [1, 0.5, 1.3]}\n", 5, "disturbances[0].drop.time.uniform",
         "inside the valid range [0, 1000000] s")
scenario("drop_time_normal_wide", DROP + "      time: {normal: [1, 10]}\n"
         "      pose: {xyz: [1, 0.5, 1.3]}\n", 5, "disturbances[0].drop.time.normal")
scenario("drop_position_far", DROP + "      time: 1\n      pose: {xyz: [1e9, 0.5, 1.3]}\n", 6)
scenario("drop_angle_huge", DROP + "      time: 1\n      pose: {xyz: [1, 0.5, 1.3], "
         "rpy: [1e9, 0, 0]}\n", 6)
scenario("drop_unknown_node", "disturbances:\n  - drop:\n      node: unicorn\n      time: 1\n"
         "      pose: {xyz: [1, 0.5, 1.3]}\n", 4, "disturbances[0].drop.node", "unicorn")
scenario("drop_static_node", "disturbances:\n  - drop:\n      node: counter\n      time: 1\n"
         "      pose: {xyz: [1, 0.5, 1.3]}\n", 4, None, "dynamic")
scenario("sensor_drop_probability", "disturbances:\n  - sensor_drop: {sensor: palm, "
         "probability: 1.5}\n", 3, None, "[0, 1]")
scenario("sensor_drop_probability_drawn", "disturbances:\n  - sensor_drop: {sensor: palm, "
         "probability: {uniform: [0.5, 1.5]}}\n", 3)
scenario("light_level_negative", "disturbances:\n  - light: {keyframes: [{time: 0, level: -1}]}\n",
         3)
scenario("light_level_drawn_negative", "disturbances:\n  - light: {keyframes: [{time: 0, level: "
         "{uniform: [-1, 0.5]}}]}\n", 3)
scenario("sensor_off_unknown", "disturbances:\n  - sensor_off: {sensor: nose, from: 1, to: 2}\n",
         3, None, "nose")
scenario("sensor_off_reversed", "disturbances:\n  - sensor_off: {sensor: palm, from: 3, to: 2}\n",
         3)
scenario("move_waypoints_backwards", "disturbances:\n  - move:\n      node: occluder_board\n"
         "      waypoints:\n        - {time: 2, pose: {xyz: [0.4, 0.5, 1.1]}}\n"
         "        - {time: 1, pose: {xyz: [0.4, 0.3, 1.1]}}\n", 7)
scenario("camera_width_huge", "cameras:\n  head_left: {width_px: 100000}\n", 3, None, "pixels")
scenario("camera_fov_zero", "cameras:\n  head_left: {fov_deg: 0}\n", 3, None, "deg")
scenario("camera_fx_nan", "cameras:\n  head_left: {fx: .nan}\n", 3)
scenario("camera_rate_huge", "cameras:\n  head_left: {rate_hz: 1e9}\n", 3, None, "Hz")
scenario("camera_distortion_huge", "cameras:\n  palm: {distortion: [1e9, 0, 0, 0, 0]}\n", 3)
scenario("camera_unknown_mount", "cameras:\n  extra: {mount: nowhere}\n", 3)
scenario("audio_rate_tiny", "audio: {sample_rate_hz: 1}\n", 2, None, "Hz")
scenario("audio_order_huge", "audio: {reflection_order: 1000}\n", 2)
scenario("audio_alarm_frequency", "audio:\n  sounds:\n    - alarm: {time: 1, frequency_hz: 1e9, "
         "node: microwave}\n", 4, None, "Hz")
scenario("unknown_key", "durashun_s: 3\n", 2, "durashun_s", "unknown key")
scenario("scene_missing", "", None, None, None)  # rewritten below
CASES[-1].files["s.yaml"] = "scene: nowhere.yaml\n"
CASES[-1].line = 1
scenario("scene_is_a_folder", "", None)
CASES[-1].files["s.yaml"] = "scene: .\n"
CASES[-1].line = 1
scenario("deep_flow", "x: " + "[" * 100000 + "\n", 2, "nesting")
scenario("deep_blocks", "".join(" " * i + "k%d:\n" % i for i in range(150)), 102, "nesting")
scenario("alias_cycle", "a: &x [1, *x]\n", 2)
scenario("complex_key", "? [a, b]\n: 1\n", 2)
case("scenario_binary", "scenario", run_scenario(), files={"s.yaml": binary_garbage()},
     form="located", file="s.yaml")
case("scenario_too_large", "scenario", run_scenario(),
     files={"s.yaml": SCENARIO_HEAD + "#" * (17 << 20) + "\n"}, form="file", file="s.yaml",
     contains="at most 16 MiB")
case("scenario_empty", "scenario", run_scenario(), files={"s.yaml": ""}, form="located",
     file="s.yaml")
case("scenario_a_list", "scenario", run_scenario(), files={"s.yaml": "- 1\n- 2\n"},
     form="located", file="s.yaml")
scenario("task_unknown_object", "task: {file: %s, object: unicorn, place: [0.7, -0.2]}\n"
         % CASE_STUDY_FILE, 2, "task.object")
scenario("task_file_missing", "task: {file: nowhere.yaml, object: green_can, place: [0.7, -0.2]}\n",
         2, "task.file", "not found")
scenario("task_without_file", "task: {object: green_can, place: [0.7, -0.2]}\n", 2, "task")
scenario("task_file_twice", "task:\n  file: %s\n  file: %s\n  object: green_can\n"
         "  place: [0.7, -0.2]\n" % (CASE_STUDY_FILE, CASE_STUDY_FILE), 4, None, "duplicate key")
scenario("task_unknown_policy", "task: {file: %s, object: green_can, place: [0.7, -0.2], "
         "policy: \"greedy\\e[2J\"}\n" % CASE_STUDY_FILE, 2, "task.policy", "greedy")
scenario("ok_minimal", "duration_s: 0.5\n", code=0, form="ok")
# scenes that load but that the physics monitor stops after its first step: a failed episode
# with the fault as its reason, exit 3
ROOM = ("nodes:\n  - name: floor\n    pose: {xyz: [0, 0, -0.05]}\n    shape: {box: [4, 4, 0.1]}\n"
        "    body: {type: static}\n  - name: mug\n    pose: {xyz: %s}\n    shape: {cylinder: "
        "{radius: 0.04, length: 0.095}}\n    body: {type: dynamic, mass: 0.3}\n")
for id, xyz, reason in [("outside_room", "[9, 0, 0.5]", "physics: mug left the room"),
                        ("below_floor", "[0, 0, -3]", "physics: mug is below the floor")]:
    case("physics_" + id, "scenario", run_scenario(), form="failed", code=3, contains=reason,
         files={"s.yaml": "scene: room.yaml\nduration_s: 1\n",
                              "room.yaml": ROOM % xyz})

# --- scenes -------------------------------------------------------------------------------------


def scene(id, body, line=None, key=None, contains=None, files=None, file="scene.yaml",
          form="located", head=FLOOR, code=2):
    all_files = {"scene.yaml": head + body}
    all_files.update(files or {})
    case("scene_" + id, "scene", scene_command(), files=all_files, form=form, code=code,
         file=file if form in ("located", "file") else None, line=line, key=key, contains=contains)


scene("gravity_1e12", "", 1, "gravity", "at most 100 m/s^2", head="gravity: [0, 0, -1e12]\n" + FLOOR)
scene("gravity_nan", "", 1, "gravity[1]", head="gravity: [0, .nan, -9.81]\n" + FLOOR)
scene("gravity_two_numbers", "", 1, "gravity", head="gravity: [0, -9.81]\n" + FLOOR)
LAMP = "  - name: lamp\n    pose: {xyz: [0, 0, 2]}\n    light: {type: point, "  # lines 4-6
scene("light_negative_colour", LAMP + "rgb: [1, -0.5, 1]}\n", 6, None, "[0, 1]")
scene("light_colour_huge", LAMP + "rgb: [1e9, 1, 1]}\n", 6)
scene("light_intensity_negative", LAMP + "intensity: -1}\n", 6)
scene("light_type", LAMP + "rgb: [1, 1, 1], intensity: 1}\n  - name: sun\n    light: {type: "
      "laser}\n", 8)
BODY = "  - name: mug\n    shape: {cylinder: {radius: 0.04, length: 0.1}}\n    body: "  # 4-6
scene("mass_zero", BODY + "{type: dynamic, mass: 0}\n", 6, None, "kg")
scene("mass_huge", BODY + "{type: dynamic, mass: 1e9}\n", 6, None, "kg")
scene("mass_nan", BODY + "{type: dynamic, mass: .nan}\n", 6)
scene("mass_of_static", BODY + "{type: static, mass: 1}\n", 6)
scene("inertia_negative", BODY + "{type: dynamic, mass: 1, inertia: [-1, 1, 1]}\n", 6)
scene("inertia_triangle", BODY + "{type: dynamic, mass: 1, inertia: [0.001, 0.001, 0.01]}\n", 6,
      None, "triangle")
scene("inertia_tiny_for_mass", BODY + "{type: dynamic, mass: 1000, inertia: [1e-12, 1e-12, "
      "1e-12]}\n", 4, "mug.body.inertia", "for a body of 1000 kg")
scene("inertia_huge_for_mass", BODY + "{type: dynamic, mass: 0.3, inertia: [10, 10, 10]}\n", 4,
      "mug.body.inertia")
scene("friction_huge", BODY + "{type: dynamic, mass: 1, friction: 100}\n", 6)
scene("restitution_two", BODY + "{type: dynamic, mass: 1, restitution: 2}\n", 6)
scene("damping_negative", BODY + "{type: dynamic, mass: 1, linear_damping: -1}\n", 6)
scene("body_type", BODY + "{type: ghost}\n", 6, None, "ghost")
SHAPE = "  - name: thing\n    shape: "  # lines 4-5
scene("box_zero", SHAPE + "{box: [1, 0, 1]}\n", 5)
scene("box_huge", SHAPE + "{box: [1e9, 1, 1]}\n", 5, None, "(0, 1000] m")
scene("box_two_sizes", SHAPE + "{box: [1, 1]}\n", 5)
scene("sphere_negative", SHAPE + "{sphere: -1}\n", 5)
scene("sphere_text", SHAPE + "{sphere: big}\n", 5, None, "'big'")
scene("cylinder_no_length", SHAPE + "{cylinder: {radius: 1}}\n", 5, None, "length")
scene("two_shapes", SHAPE + "{box: [1, 1, 1], sphere: 1}\n", 5)
POSE = "  - name: thing\n    pose: "  # lines 4-5
scene("position_far", POSE + "{xyz: [1e7, 0, 0]}\n", 5, None, "m")
scene("position_nan", POSE + "{xyz: [0, .nan, 0]}\n", 5)
scene("quaternion_zero", POSE + "{quat: [0, 0, 0, 0]}\n", 5)
scene("quaternion_huge", POSE + "{quat: [1e300, 0, 0, 0]}\n", 5)
scene("angles_huge", POSE + "{rpy_deg: [1e9, 0, 0]}\n", 5, None, "deg")
scene("two_rotations", POSE + "{rpy: [0, 0, 0], quat: [1, 0, 0, 0]}\n", 5)
scene("duplicate_name", "  - name: floor\n", 4, None, "duplicate node name")
scene("duplicate_key", "  - name: a\n    name: b\n", 5, None, "duplicate key")
scene("unknown_key", "  - name: a\n    colour: red\n", 5, None, "unknown key")
scene("tags_as_map", "  - name: a\n    tags: {a: 1}\n", 5)
scene("dynamic_without_shape", "  - name: a\n    body: {type: dynamic, mass: 1}\n", 4)
scene("acoustic_unknown", "  - name: a\n    acoustic: jelly\n", 5, None, "jelly")
MESH = "  - name: m\n    shape: {mesh: {file: "  # lines 4-5
scene("mesh_missing", MESH + "nowhere.obj}}\n", 5, None, "not found")
scene("mesh_other_format", MESH + "model.3ds}}\n", 5, None, "unsupported mesh type",
      files={"model.3ds": "3DS"})
scene("mesh_nan_vertex", MESH + "nan.obj}}\n", 5, None, "vertex 1",
      files={"nan.obj": "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"})
scene("mesh_far_vertex", MESH + "far.obj}}\n", 5, None, "vertex",
      files={"far.obj": "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n"})
scene("mesh_deep_gltf", MESH + "deep.gltf}}\n", 5, None, "nesting",
      files={"deep.gltf": '{"asset": {"version": "2.0"}, "x": ' + "[" * 100000 + "}"})
scene("mesh_deep_dae", MESH + "deep.dae}}\n", 5, None, "nested more than 100",
      files={"deep.dae": "<COLLADA>" + "<node>" * 50000})
scene("mesh_binary_stl", MESH + "junk.stl}}\n", 5, files={"junk.stl": binary_garbage(4000, 3)})
scene("mesh_nul_byte", MESH + "nul.obj}}\n", 5, None, "NUL byte",
      files={"nul.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 \x00\n"})
scene("mesh_empty", MESH + "empty.obj}}\n", 5, None, "cannot read mesh", files={"empty.obj": ""})
scene("mesh_binary_glb", MESH + "junk.glb}}\n", 5, files={"junk.glb": b"glTF" + binary_garbage(400)})
scene("mesh_scale_zero", "  - name: m\n    shape: {mesh: {file: tet.obj, scale: 0}}\n", 5,
      files={"tet.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"})
scene("mesh_scale_huge", "  - name: m\n    shape: {mesh: {file: tet.obj, scale: 1e9}}\n", 5,
      files={"tet.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"})
scene("include_cycle", "  - include: part.yaml\n", None, None, "cyclic include",
      files={"part.yaml": "nodes:\n  - include: scene.yaml\n"}, file=None)
scene("include_missing", "  - include: nowhere.yaml\n", 4, None, "not found")
scene("include_deep", "  - include: part.yaml\n", 1, "nesting", file="part.yaml",
      files={"part.yaml": "nodes: " + "[" * 5000 + "\n"})
scene("include_duplicate_key", "  - include: part.yaml\n", 3, None, "duplicate key",
      file="part.yaml", files={"part.yaml": "nodes:\n  - name: a\n    name: b\n"})
scene("include_binary", "  - include: part.yaml\n", None, file="part.yaml",
      files={"part.yaml": binary_garbage(2000, 11)})
scene("robot_missing", "robots:\n  - {name: r, urdf: nowhere.urdf}\n", 5, None, "not found")
scene("robot_broken", "robots:\n  - {name: r, urdf: r.urdf}\n", 3, None, file="r.urdf",
      files={"r.urdf": "<robot name=\"r\">\n  <link name=\"a\">\n    <inertial><mass value=\"x\"/>"
             "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>\n"
             "  </link>\n</robot>\n"})
scene("ok_floor_and_mug", MUG, code=0, form="ok")
# a robot's sensors file (sim/scene/robot_sensors.h), beside a URDF with one link "a"
SENSORS_URDF = {"r.urdf": '<robot name="r">\n  <link name="a"><inertial><mass value="1"/><inertia '
                          'ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>'
                          '</link>\n</robot>\n'}
SENSORS = "robots:\n  - {name: r, urdf: r.urdf, sensors: s.yaml}\n"  # lines 4-5


def sensors(id, text, line=None, contains=None):
    scene("sensors_" + id, SENSORS, line, None, contains, file="s.yaml",
          files=dict(SENSORS_URDF, **{"s.yaml": text}), form="located" if line else "file")


scene("sensors_missing", SENSORS, 5, None, "not found", files=SENSORS_URDF)
sensors("unknown_link", "tactile_pads: [nose]\n", 1, "expected a link")
sensors("duplicate_key", "tactile_pads: [a]\ntactile_pads: [a]\n", 2, "duplicate key")
sensors("unknown_key", "tactile_pads: [a]\nnose: [a]\n", 2, "unknown key")
sensors("stereo_same_camera", "cameras:\n  a: {}\nstereo_pairs: [[a, a]]\n", 3, "two different")
sensors("stereo_unknown_camera", "cameras:\n  a: {}\nstereo_pairs: [[a, b]]\n", 3, "'b'")
sensors("tactile_no_taxels", "tactile_array: {taxels: [0, 8]}\n", 1, "1 to 1000 taxels")
sensors("tactile_one_dimension", "tactile_array: {taxels: [5]}\n", 1, "[columns, rows]")
sensors("tactile_pitch_km", "tactile_array: {pitch_m: 1000}\n", 1, "pitch_m")
sensors("tactile_unknown_key", "tactile_array: {pitch: 0.003}\n", 1, "unknown key")
sensors("finger_not_a_joint", "gripper: {name: g, finger_joints: [a]}\n", 1, "joint")
sensors("deep", "cameras: " + "[" * 5000 + "\n", 1, "nesting")
case("scene_too_large", "scene", scene_command(), files={"scene.yaml": FLOOR + "#" * (17 << 20)},
     form="file", file="scene.yaml", contains="at most 16 MiB")

# --- robots (URDF) ------------------------------------------------------------------------------

LINK = ('  <link name="%s"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" '
        'iyy="0.01" iyz="0" izz="0.01"/></inertial></link>\n')


def urdf(id, text, line=None, key=None, contains=None, form="located"):
    case("urdf_" + id, "urdf", ["robot", "{dir}/r.urdf"], files={"r.urdf": text}, form=form,
         file="r.urdf" if form in ("located", "file") else None, line=line, key=key,
         contains=contains)


def inertial(attrs, mass="1"):
    return ('<robot name="r">\n  <link name="a"><inertial><mass value="%s"/>\n    <inertia %s/>\n'
            '  </inertial></link>\n</robot>\n' % (mass, attrs))


urdf("deep_nesting", '<robot name="r">\n' + LINK % "a" + "<x>" * 50000 + "</x>" * 50000 +
     "\n</robot>\n", 3, "nesting")
# an '&' that starts no entity: urdfdom's TinyXML reads the name otherwise (found by fuzz_urdf,
# a crash); a character reference is decoded as TinyXML decodes it
urdf("link_name_bare_ampersand", '<robot name="r">\n' + LINK % "R&D" + "</robot>\n", 2, "link.name",
     "&amp;")
urdf("inertia_negative", inertial('ixx="-0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"'), 3,
     "link[a].inertial.inertia", "positive definite")
urdf("inertia_indefinite", inertial('ixx="0.01" ixy="0.5" ixz="0" iyy="0.01" iyz="0" izz="0.01"'),
     3, "link[a].inertial.inertia")
urdf("inertia_triangle", inertial('ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"'), 3,
     "link[a].inertial.inertia", "triangle")
urdf("inertia_nan", inertial('ixx="nan" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"'), 3,
     "link[a].inertial.inertia.ixx")
urdf("mass_negative", inertial('ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"', "-1"), 2,
     "link[a].inertial.mass.value")
urdf("mass_text", inertial('ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"', "heavy"), 2,
     "link[a].inertial.mass.value", "'heavy'")
urdf("mass_huge", inertial('ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"', "1e300"), 2)
VIS = '<robot name="r">\n  <link name="a">\n    <visual>%s<geometry>%s</geometry></visual>\n  </link>\n</robot>\n'
urdf("origin_two_numbers", VIS % ('<origin xyz="0 0"/>', '<box size="1 1 1"/>'), 3,
     "link[a].visual.origin.xyz", "found 2 values")
urdf("origin_nan", VIS % ('<origin xyz="0 nan 0"/>', '<box size="1 1 1"/>'), 3,
     "link[a].visual.origin.xyz")
urdf("origin_far", VIS % ('<origin xyz="1e9 0 0"/>', '<box size="1 1 1"/>'), 3)
urdf("rpy_text", VIS % ('<origin rpy="a b c"/>', '<box size="1 1 1"/>'), 3)
urdf("box_negative", VIS % ("", '<box size="1 -1 1"/>'), 3, "link[a].visual.geometry.box.size")
urdf("box_empty", VIS % ("", '<box size=""/>'), 3)
urdf("sphere_zero", VIS % ("", '<sphere radius="0"/>'), 3)
urdf("cylinder_huge", VIS % ("", '<cylinder radius="1e9" length="1"/>'), 3)
urdf("mesh_scale_zero", VIS % ("", '<mesh filename="m.stl" scale="0 1 1"/>'), 3)
urdf("mesh_missing", VIS % ("", '<mesh filename="m.stl"/>'), 3, None, "not found")
urdf("colour_above_one", '<robot name="r">\n  <material name="red"><color rgba="2 0 0 1"/>'
     '</material>\n' + LINK % "a" + "</robot>\n", 2, "material[red].color.rgba")
JOINT = ('<robot name="r">\n' + LINK % "a" + LINK % "b" +
         '  <joint name="j" type="%s"><parent link="a"/><child link="b"/>\n    %s\n  </joint>\n'
         '</robot>\n')
urdf("limit_reversed", JOINT % ("revolute", '<limit lower="1" upper="-1" effort="1" '
                                'velocity="1"/>'), 5, "joint[j].limit", "lower <= upper")
urdf("limit_nan", JOINT % ("revolute", '<limit lower="nan" upper="1" effort="1" velocity="1"/>'),
     5, "joint[j].limit.lower")
urdf("effort_negative", JOINT % ("revolute", '<limit lower="0" upper="1" effort="-1" '
                                 'velocity="1"/>'), 5, "joint[j].limit.effort")
urdf("velocity_text", JOINT % ("revolute", '<limit lower="0" upper="1" effort="1" '
                               'velocity="fast"/>'), 5, "joint[j].limit.velocity")
urdf("axis_zero", JOINT % ("continuous", '<axis xyz="0 0 0"/>'), 4, "joint[j].axis")
urdf("damping_negative", JOINT % ("continuous", '<dynamics damping="-1"/>'), 5)
urdf("joint_type", JOINT % ("floating", ""), 4, "joint[j].type", "floating")
urdf("mimic_unknown", JOINT % ("continuous", '<mimic joint="ghost"/>'), 4, "joint[j].mimic")
urdf("revolute_without_limit", JOINT % ("revolute", ""), 4, "joint[j].limit")
urdf("unknown_parent", '<robot name="r">\n' + LINK % "a" + LINK % "b" +
     '  <joint name="j" type="fixed"><parent link="c"/><child link="b"/></joint>\n</robot>\n', 4,
     "joint[j].parent")
urdf("link_twice", '<robot name="r">\n' + LINK % "a" + LINK % "a" + "</robot>\n", 3, "link[a]")
urdf("two_roots", '<robot name="r">\n' + LINK % "a" + LINK % "b" + "</robot>\n", 3, "link[b]")
urdf("no_links", '<robot name="r">\n</robot>\n', 1, "robot")
urdf("truncated", '<robot name="r">\n' + LINK % "a" + '  <joint name="j" type=', 3)
urdf("unclosed", '<robot name="r">\n  <link name="a">\n', 2)
urdf("mismatched", '<robot name="r">\n  <link name="a">\n  </joint>\n</robot>\n', 3)
urdf("not_a_robot", '<?xml version="1.0"?>\n<sdf version="1.6"/>\n', 2, None, "<robot>")
urdf("binary", None)
CASES[-1].files["r.urdf"] = binary_garbage(3000, 5)
urdf("empty", "", None, None, None)
case("urdf_ok_kitchen_robot", "urdf", ["robot", os.path.join(ASSETS, "robots", "kitchen_robot.urdf")],
     code=0, form="ok")
case("urdf_too_large", "urdf", ["robot", "{dir}/r.urdf"],
     files={"r.urdf": '<robot name="r">\n<!--' + "x" * (17 << 20) + "-->\n</robot>\n"},
     form="file", file="r.urdf", contains="at most 16 MiB")
case("urdf_folder", "urdf", ["robot", "{dir}/d.urdf"], files={"d.urdf": None}, form="file",
     file="d.urdf", contains="folder")

# --- rule bases (FLL, FIS, FCL) -----------------------------------------------------------------


def rules(id, name, text, line=None, key=None, contains=None, form="located", code=2):
    case("rules_" + id, os.path.splitext(name)[1][1:], ["fuzzy", "{dir}/" + name, "--set",
                                                         "temperature=10"],
         files={name: text}, form=form, code=code,
         file=name if form in ("located", "file") else None, line=line, key=key, contains=contains)


def heater(old, new):
    assert old in HEATER
    return HEATER.replace(old, new, 1)


rules("fll_range_reversed", "h.fll", heater("range: 0.000 40.000", "range: 40 0"), 3,
      "inputs.temperature.range", "found [40, 0]")
rules("fll_range_nan", "h.fll", heater("range: 0.000 40.000", "range: 0 nan"), 3)
rules("fll_output_range_inf", "h.fll", heater("range: 0.000 1.000", "range: 0 inf"), 8,
      "outputs.power.range")
rules("fll_term_nan", "h.fll", heater("Ramp 20.000 40.000", "Ramp nan 40"), 6,
      "inputs.temperature.term.hot")
rules("fll_empty_rule_block", "h.fll", HEATER[:HEATER.index("  rule: if")], 14,
      "rule_blocks.rules", "has no rules")
rules("fll_no_rule_block", "h.fll", HEATER[:HEATER.index("RuleBlock")], None, "rule_blocks",
      form="file")
rules("fll_no_inputs", "h.fll", "Engine: e\n", None, "inputs", form="file")
rules("fll_misspelled_key", "h.fll", heater("aggregation:", "agregation:"), 9)
rules("fll_unknown_section", "h.fll", heater("RuleBlock:", "RuleBlok:"), 14)
rules("fll_unknown_term_type", "h.fll", heater("Ramp 20.000 40.000", "Rump 20 40"), 6)
rules("fll_rule_unknown_term", "h.fll", heater("power is low", "power is lo"), 18, "rule")
rules("fll_rule_unknown_variable", "h.fll", heater("if temperature is hot", "if pressure is hot"),
      18, "rule")
rules("fll_deep_parentheses", "h.fll", heater("if temperature is cold", "if " + "(" * 500 +
                                              "temperature is cold" + ")" * 500), 17, "nesting")
rules("fll_long_line", "h.fll", heater("if temperature is cold", "if temperature is cold" +
                                       " and temperature is cold" * 500), 17)
rules("fll_binary", "h.fll", binary_garbage(2000, 13))
rules("fll_ok", "h.fll", HEATER, code=0, form="ok")
FIS = """[System]
Name='heater'
Type='mamdani'
NumInputs=1
NumOutputs=1
NumRules=1
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='temperature'
Range=[0 40]
NumMFs=1
MF1='cold':'trimf',[0 0 20]

[Output1]
Name='power'
Range=[0 1]
NumMFs=1
MF1='high':'trimf',[0 1 1]

[Rules]
1, 1 (1) : 1
"""
rules("fis_range_reversed", "h.fis", FIS.replace("Range=[0 40]", "Range=[40 0]"), 15,
      "inputs.temperature.range")
rules("fis_range_nan", "h.fis", FIS.replace("Range=[0 40]", "Range=[0 nan]"), 15)
rules("fis_bad_membership", "h.fis", FIS.replace("'trimf'", "'zigzagmf'", 1), None)
rules("fis_binary", "h.fis", binary_garbage(1500, 17))
rules("fis_ok", "h.fis", FIS, code=0, form="ok")
FCL = """FUNCTION_BLOCK heater
VAR_INPUT
  temperature : REAL;
END_VAR
VAR_OUTPUT
  power : REAL;
END_VAR
FUZZIFY temperature
  RANGE := (0.000 .. 40.000);
  TERM cold := Ramp 20.000 0.000;
  TERM hot := Ramp 20.000 40.000;
END_FUZZIFY
DEFUZZIFY power
  RANGE := (0.000 .. 1.000);
  TERM low := Constant 0.200;
  TERM high := Constant 0.900;
  METHOD : WeightedAverage;
  DEFAULT := nan;
END_DEFUZZIFY
RULEBLOCK rules
  AND : Minimum;
  OR : Maximum;
  ACT : Minimum;
  RULE 1 : if temperature is cold then power is high
  RULE 2 : if temperature is hot then power is low
END_RULEBLOCK
END_FUNCTION_BLOCK
"""
rules("fcl_range_reversed", "h.fcl", FCL.replace("RANGE := (0.000 .. 40.000);",
                                                 "RANGE := (40.000 .. 0.000);"), 9,
      "inputs.temperature.range")
rules("fcl_unknown_term", "h.fcl", FCL.replace("is cold then", "is warm then"), 24, "rule")
rules("fcl_binary", "h.fcl", binary_garbage(1500, 19))
rules("fcl_ok", "h.fcl", FCL, code=0, form="ok")
case("rules_unknown_extension", "fll", ["fuzzy", "{dir}/h.txt"], files={"h.txt": HEATER},
     form="file", file="h.txt", contains="unknown rule file type")
case("rules_missing", "fll", ["fuzzy", "{dir}/nowhere.fll"], form="file", file="nowhere.fll")

# --- skills (through a scenario's task) ---------------------------------------------------------


def skills(id, skill_file, edit, line=None, contains=None):
    """A copy of the shipped skills with `skill_file` edited by `edit`, used by a task."""
    files = {}
    for name in sorted(os.listdir(os.path.join(ASSETS, "skills"))):
        if os.path.isdir(os.path.join(ASSETS, "skills", name)):
            continue  # the assembly task's own skills: the case study does not use them
        with open(os.path.join(ASSETS, "skills", name)) as f:
            text = f.read()
        # the shipped skills name the rule bases relative to themselves
        text = text.replace("../fuzzy/", os.path.join(ASSETS, "fuzzy") + "/")
        files["skills/" + name] = edit(text) if name == skill_file else text
    # the shipped task with its skills from this folder
    files["t.yaml"] = CASE_STUDY.replace("skills: [../skills]", "skills: [skills]")
    files["s.yaml"] = SCENARIO_HEAD + "task: {file: t.yaml, object: green_can, place: [0.72, -0.22]}\n"
    case("skills_" + id, "skills", run_scenario(), files=files, file="skills/" + skill_file,
         line=line, contains=contains)


skills("duplicate_key", "listen.yaml", lambda t: t + "skill: again\n", None, "duplicate key")
skills("missing_rule_base", "localise_stereo.yaml",
       lambda t: re.sub(r"rule_base: [^}]+", "rule_base: nowhere.fll", t, count=1), 10,
       "not found")
skills("deep_nesting", "listen.yaml", lambda t: t + "x: " + "{a: " * 200 + "\n", None, "nesting")
skills("binary", "listen.yaml", lambda t: binary_garbage(1000, 23).decode("latin-1"), None)

# --- task files (a net with skills:, resources:, robot:, policies: ...) -------------------------


def task(id, edit, line=None, key=None, contains=None, form="located", code=2, text=None):
    """The shipped case-study task with one edit, checked whole by `kitchensim net`."""
    body = text if text is not None else edit(
        CASE_STUDY.replace("skills: [../skills]", "skills: [%s]" % os.path.join(ASSETS, "skills")))
    case("task_" + id, "task", ["net", "{dir}/t.yaml"], files={"t.yaml": body}, form=form,
         code=code, file="t.yaml" if form == "located" else None, line=line, key=key,
         contains=contains)


def task_line(text):
    """The line of the case-study task file that starts with `text`."""
    for number, line in enumerate(CASE_STUDY.splitlines(), 1):
        if line.lstrip().startswith(text):
            return number
    raise KeyError(text)


def edit(old, new):
    def apply(text):
        assert old in text, old
        return text.replace(old, new, 1)
    return apply


RESOURCES, ROBOT = task_line("head_stereo_camera:"), task_line("robot:")
HEARING, POLICIES = task_line("hearing:"), task_line("head-only:")
task("skills_missing", edit("skills: [%s]" % os.path.join(ASSETS, "skills"), "skills: [nowhere]"),
     task_line("skills:"), None, "nowhere")
task("skills_a_number", edit("skills: [%s]" % os.path.join(ASSETS, "skills"), "skills: 5"),
     task_line("skills:"))
task("resource_unknown_kind", edit("kind: stereo_camera", "kind: sonar"), RESOURCES, None,
     "sonar")
task("resource_noise_negative", edit("noise_n: 0.2", "noise_n: -0.2"), task_line("wrist_force"))
task("resource_range_nan", edit("range_n: 200", "range_n: .nan"), task_line("wrist_force"))
task("resource_fresh_frames_huge", edit("fresh_frames: 2,", "fresh_frames: 1e12,"), RESOURCES)
task("resource_unknown_sensor", edit("sensors: [palm]", "sensors: [nose]"),
     task_line("palm_camera:"), None, "nose")
# a sensor is the scenario's: checked when a scenario binds the task
CASES[-1].args = run_scenario()
CASES[-1].files["s.yaml"] = (SCENARIO_HEAD + "task: {file: t.yaml, object: green_can, "
                             "place: [0.72, -0.22]}\n")
task("resource_unknown_key", edit("kind: arm}", "kind: arm, colour: red}"), task_line("arm:"), None,
     "colour")
task("robot_reach_negative", edit("reach_m: 0.95", "reach_m: -0.95"), ROBOT)
task("robot_speed_huge", edit("max_tcp_speed_mps: 0.3", "max_tcp_speed_mps: 1e9"), ROBOT + 1)
task("robot_ik_seeds_huge", edit("start_ik_seeds: 40", "start_ik_seeds: 4000000000"), ROBOT + 1)
task("robot_gripper_nan", edit("gripper_open_width_m: 0.08", "gripper_open_width_m: .nan"),
     ROBOT + 1)
task("hearing_match_nan", edit("match_deg: 20", "match_deg: .nan"), HEARING)
task("hearing_memory_negative", edit("memory_s: 2.0", "memory_s: -2.0"), HEARING + 1)
task("association_radius_negative", edit("target_radius_m: 0.15", "target_radius_m: -0.15"),
     task_line("association:"))
task("policy_unknown_decision", edit("{decision: local, ignore: [palm_camera]}",
                                     "{decision: psychic, ignore: [palm_camera]}"), POLICIES, None,
     "psychic")
task("policy_unknown_resource", edit("ignore: [palm_camera]", "ignore: [nose]"), POLICIES, None,
     "nose")
task("policy_twice", edit("  hand-only:", "  head-only: {decision: local}\n  hand-only:"),
     POLICIES + 1, None, "duplicate key")
task("policy_name_control_bytes", edit("  hand-only:", "  \"\\e[2Jhead\": {decision: local}\n"
                                       "  hand-only:"), POLICIES + 1)
task("condition_unknown", edit("{condition: fallen_object, which: carried}",
                               "{condition: telepathy}"), task_line("carried_object_fell:"), None,
     "telepathy")
task("condition_unknown_parameter", edit("{condition: fallen_object, which: carried}",
                                         "{condition: fallen_object, which: carried, colour: red}"),
     task_line("carried_object_fell:"), None, "colour")
task("condition_bad_choice", edit("{condition: fallen_object, which: carried}",
                                  "{condition: fallen_object, which: sideways}"),
     task_line("carried_object_fell:"), None, "sideways")
task("process_priority_nan", edit("goal: listening, priority: 1}", "goal: listening, priority: .nan}"),
     task_line("- {name: listener"))
task("process_priority_huge", edit("goal: listening, priority: 1}",
                                   "goal: listening, priority: 1e300}"), task_line("- {name: listener"))
task("process_priority_wraps", edit("goal: listening, priority: 1}",
                                    "goal: listening, priority: 4294967297}"),
     task_line("- {name: listener"), None, "1000")
task("transition_priority_huge", edit("min_dwell_s: 0.5, guard", "priority: 99999, min_dwell_s: 0.5, guard"),
     task_line("min_dwell_s: 0.5, guard"), None, "1000")
task("inhibitor_unknown_place", edit("switch: true,\n     min_dwell_s: 0.5, guard",
                                     "switch: true, inhibitors: [nowhere],\n     min_dwell_s: 0.5, guard"),
     task_line("- {name: stereo_to_touch"), None, "nowhere")
task("completes_not_a_flag", edit("min_dwell_s: 0.5, guard", "completes: maybe, min_dwell_s: 0.5, guard"),
     task_line("min_dwell_s: 0.5, guard"), None, "maybe")
task("min_dwell_negative", edit("min_dwell_s: 0.5, guard", "min_dwell_s: -0.5, guard"),
     task_line("min_dwell_s: 0.5, guard"))
task("min_dwell_nan", edit("min_dwell_s: 0.5, guard", "min_dwell_s: .nan, guard"),
     task_line("min_dwell_s: 0.5, guard"))
task("effect_unknown", edit("effects: [target_touched_object]", "effects: [explode]"),
     task_line("effects: [target_touched_object]"), None, "explode")
task("guard_unknown_resource", edit("{condition: camera_occluded, resource: palm_camera}",
                                    "{condition: camera_occluded, resource: nose}"),
     task_line("guard: {condition: camera_occluded, resource: palm_camera}"), None, "nose")
task("skill_unknown", edit("skill: grasp_tactile}", "skill: juggle}"),
     task_line("- {name: grasp, skill"), None, "juggle")
task("deep_nesting", None, 2, "nesting", text="net: t\nskills: " + "[" * 300 + "\n")
task("binary", None, text="skills: [x]\n" + binary_garbage(1200, 31).decode("latin-1"))
task("too_large", None, form="file", contains="at most 16 MiB",
     text="skills: [x]\n" + "#" * (17 << 20) + "\n")
CASES[-1].file = "t.yaml"
task("ok_case_study", lambda t: t, code=0, form="ok")

# the second task, assets/tasks/assembly.yaml, with the keys it brought: a camera's silhouette,
# a transition's needs_utility, and in its scenarios a place on a support, [x, y, z]
ASSEMBLY_FILE = os.path.join(ASSETS, "tasks", "assembly.yaml")
with open(ASSEMBLY_FILE) as f:
    ASSEMBLY = f.read().replace("../skills/", os.path.join(ASSETS, "skills") + "/")
ASSEMBLY_SCENARIO_FILE = os.path.join(ASSETS, "scenarios", "assembly_01_cell.yaml")
with open(ASSEMBLY_SCENARIO_FILE) as f:
    ASSEMBLY_SCENARIO = f.read().replace("../scenes/", os.path.join(ASSETS, "scenes") + "/")


def assembly_line(text):
    for number, line in enumerate(ASSEMBLY.splitlines(), 1):
        if line.lstrip().startswith(text):
            return number
    raise KeyError(text)


def assembly(id, old, new, line=None, contains=None, code=2, form="located"):
    assert old in ASSEMBLY, old
    task("assembly_" + id, None, line, None, contains, code=code, form=form,
         text=ASSEMBLY.replace(old, new, 1))


CELL = assembly_line("cell_camera_left:")
assembly("silhouette_unknown", "silhouette: upright_cylinder}", "silhouette: cube}", CELL + 1,
         "cube")
assembly("silhouette_control_bytes", "silhouette: upright_cylinder}",
         "silhouette: \"cyl\\e[2Jinder\"}", CELL + 1, "\\x1b")
assembly("silhouette_a_list", "silhouette: upright_cylinder}", "silhouette: [disc]}", CELL + 1)
assembly("silhouette_on_stereo", "fresh_frames: 2,\n                       occlusion_frames: 2}",
         "fresh_frames: 2,\n                       occlusion_frames: 2, silhouette: disc}",
         assembly_line("head_stereo_camera:") + 1, "stereo")
assembly("needs_utility_not_a_flag", "needs_utility: true}", "needs_utility: maybe}",
         assembly_line("- {name: at_fixture,"), "maybe")
assembly("needs_utility_twice", "needs_utility: true}", "needs_utility: true, needs_utility: no}",
         assembly_line("- {name: at_fixture,"), "duplicate key")
task("ok_assembly", None, code=0, form="ok", text=ASSEMBLY)


def assembly_place(id, place, contains=None, code=2, form="located"):
    """assembly_01_cell with its task's place edited, run for a moment."""
    old = "place: [0.72, -0.25, 0.96]"
    assert old in ASSEMBLY_SCENARIO
    text = ASSEMBLY_SCENARIO.replace("file: ../tasks/assembly.yaml", "file: " + ASSEMBLY_FILE)
    text = text.replace(old, "place: " + place)
    line = [n for n, l in enumerate(text.splitlines(), 1) if l.lstrip().startswith("place:")][0]
    case("assembly_place_" + id, "scenario", run_scenario(), files={"s.yaml": text}, code=code,
         form=form, file="s.yaml" if form == "located" else None,
         line=line if form == "located" else None, contains=contains)


assembly_place("z_above_range", "[0.72, -0.25, 5]", "[0, 3] m")
assembly_place("z_negative", "[0.72, -0.25, -0.1]", "[0, 3] m")
assembly_place("z_nan", "[0.72, -0.25, .nan]", "expected a number")
assembly_place("four_numbers", "[0.72, -0.25, 0.96, 1]", "[x, y, z]")
assembly_place("one_number", "[0.72]", "[x, y]")
assembly_place("x_huge", "[1e300, -0.25, 0.96]", "m")
assembly_place("a_word", "fixture", "[x, y]")
# valid: the episode runs (0.01 s, the task unfinished: a failed task, exit 3)
assembly_place("ok", "[0.72, -0.25, 0.96]", "outcome: failed", code=3, form="failed")

# --- task nets ----------------------------------------------------------------------------------


def net(id, text, line=None, key=None, contains=None, form="located", code=2):
    case("net_" + id, "net", ["net", "{dir}/n.yaml"], files={"n.yaml": text}, form=form,
         code=code, file="n.yaml" if form == "located" else None, line=line, key=key,
         contains=contains)


NET = "net: t\ngoal: done\nplaces: [{name: start, tokens: 1}, done]\n"  # lines 1-3
net("no_marking", "net: t\ngoal: done\nplaces: [start, done]\ntransitions:\n"
    "  - {name: go, from: [start], to: [done]}\n", 3, "places", "no place holds a token")
net("goal_unreachable", NET + "transitions:\n  - {name: back, from: [done], to: [start]}\n", None,
    None, "cannot be reached")
net("unknown_place", NET + "transitions:\n  - {name: t, from: [start], to: [dne]}\n", 5)
net("tokens_negative", "net: t\ngoal: done\nplaces: [{name: start, tokens: -1}, done]\n"
    "transitions:\n  - {name: go, from: [start], to: [done]}\n", 3)
net("weight_zero", NET + "transitions:\n  - {name: t, from: [{place: start, weight: 0}], "
    "to: [done]}\n", 5)
net("duplicate_key", NET + "transitions:\n  - {name: t, name: u, from: [start], to: [done]}\n", 5,
    None, "duplicate key")
net("no_input", NET + "transitions:\n  - {name: t, from: [], to: [done]}\n", 5)
net("deep_nesting", NET + "transitions: " + "[" * 300 + "\n", 4, "nesting")
net("binary", binary_garbage(1200, 29).decode("latin-1"))
net("ok_case_study", CASE_STUDY.replace("skills: [../skills]",
                                        "skills: [%s]" % os.path.join(ASSETS, "skills")), code=0,
    form="ok")

# --- recordings (WAV) ---------------------------------------------------------------------------


def wav_bytes(channels, rate, frames=1600, width=2):
    path = "/tmp/kitchensim-hostile-%d.wav" % os.getpid()
    with wave.open(path, "wb") as w:
        w.setnchannels(channels)
        w.setsampwidth(width)
        w.setframerate(rate)
        w.writeframes(b"\0" * (frames * channels * width))
    with open(path, "rb") as f:
        data = f.read()
    os.remove(path)
    return data


def wav(id, data, key=None, contains=None, array=ARRAY, form="file", files=None):
    all_files = {"r.wav": data}
    all_files.update(files or {})
    case("wav_" + id, "wav", ["localize", "{dir}/r.wav", "--array", array], files=all_files,
         form=form, file="r.wav", key=key, contains=contains)


wav("rate_not_the_arrays", wav_bytes(8, 44100), "sample_rate", "expected 16000 Hz")
wav("two_channels", wav_bytes(2, 16000), "channels", "expected 8 channels")
wav("text", b"this is not a recording\n" * 10, "header", "expected a WAV file")
wav("elf", b"\x7fELF" + binary_garbage(500), "header", "\\x7fELF")
wav("riff_garbage", b"RIFF\x24\x00\x00\x00WAVE" + binary_garbage(200, 31))
wav("truncated", wav_bytes(8, 16000)[:1000], None, "truncated")
wav("header_only", wav_bytes(8, 16000)[:44])
wav("empty", b"", None, "empty")
wav("channels_huge", wav_bytes(8, 16000)[:22] + struct.pack("<H", 60000) +
    wav_bytes(8, 16000)[24:])
wav("rate_zero", wav_bytes(8, 16000)[:24] + struct.pack("<I", 0) + wav_bytes(8, 16000)[28:])
wav("folder", None, None, "folder")
CASES[-1].files["r.wav"] = None
case("wav_array_duplicate_microphones", "wav", ["localize", "{dir}/r.wav", "--array",
                                                "{dir}/a.yaml"],
     files={"r.wav": wav_bytes(2, 16000), "a.yaml": "microphones:\n  - [0, 0, 0]\n  - [0, 0, 0]\n"},
     file="a.yaml", line=2, contains="same position")
case("wav_array_rate_huge", "wav", ["localize", "{dir}/r.wav", "--array", "{dir}/a.yaml"],
     files={"r.wav": wav_bytes(2, 16000),
            "a.yaml": "sample_rate_hz: 1e12\nmicrophones:\n  - [0, 0, 0]\n  - [0.1, 0, 0]\n"},
     file="a.yaml", line=1, key="sample_rate_hz", contains="Hz")
case("wav_ok", "wav", ["localize", "{dir}/r.wav", "--array", ARRAY],
     files={"r.wav": wav_bytes(8, 16000)}, code=0, form="ok")

# --- calibrations (OpenCV FileStorage) ----------------------------------------------------------


def png_bytes(width=4, height=3):
    raw = b"".join(b"\0" + b"\x80\x80\x80" * width for _ in range(height))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0,
                                                              0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


MONO = """%YAML:1.0
---
image_width: 320
image_height: 240
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 170., 0., 159.5, 0., 170., 119.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.28, 0.09, 0., 0., -0.012 ]
"""
STEREO = """%YAML:1.0
---
image_width: 320
image_height: 240
camera_matrix_left: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 170., 0., 159.5, 0., 170., 119.5, 0., 0., 1. ]
distortion_coefficients_left: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
camera_matrix_right: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 170., 0., 159.5, 0., 170., 119.5, 0., 0., 1. ]
distortion_coefficients_right: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -0.12, 0., 0. ]
"""


def calibration(id, text, line=None, key=None, contains=None, stereo=False, form="located"):
    args = (["locate", "--left", "{dir}/l.png", "--right", "{dir}/r.png"] if stereo else
            ["locate", "--image", "{dir}/i.png", "--size-m", "0.08"])
    case("calibration_" + id, "calibration", args + ["--calib", "{dir}/c.yml", "--object",
                                                     "red_cup"],
         files={"c.yml": text, "i.png": png_bytes(), "l.png": png_bytes(), "r.png": png_bytes()},
         form=form, file="c.yml" if form in ("located", "file") else None, line=line, key=key,
         contains=contains)


calibration("width_huge", MONO.replace("image_width: 320", "image_width: 2147483647"), 3,
            "image_width", "[1, 65536] px")
calibration("width_negative", MONO.replace("image_width: 320", "image_width: -320"), 3,
            "image_width")
calibration("focal_huge", MONO.replace("[ 170., 0., 159.5", "[ 1e300, 0., 159.5"), 5,
            "camera_matrix")
calibration("focal_negative", MONO.replace("0., 170., 119.5", "0., -170., 119.5"), 5,
            "camera_matrix")
calibration("focal_nan", MONO.replace("[ 170., 0., 159.5", "[ .nan, 0., 159.5"), 5,
            "camera_matrix")
calibration("distortion_huge", MONO.replace("[ -0.28, 0.09", "[ -1e9, 0.09"), 10,
            "distortion_coefficients")
calibration("matrix_wrong_size", MONO.replace("   cols: 3\n   dt: d\n   data: [ 170., 0., 159.5, "
                                              "0., 170., 119.5, 0., 0., 1. ]",
                                              "   cols: 2\n   dt: d\n   data: [ 170., 0., 159.5, "
                                              "0., 170., 119.5 ]"), 5, "camera_matrix")
calibration("missing_key", MONO.replace("distortion_coefficients", "distortion"), None,
            "distortion_coefficients", form="file")
calibration("fisheye", MONO + "distortion_model: equidistant\n", 15, "distortion_model")
calibration("parse_error", "image_width: 320\nimage_height: 240\ncamera_matrix\n", 3, None,
            "Missing ':'")
calibration("deep_nesting", "image_width: 320\nx: " + "[" * 100000 + "\n", 2, "nesting")
calibration("binary", binary_garbage(2000, 37).decode("latin-1"), None)
calibration("xml_deep", "<?xml version=\"1.0\"?>\n<opencv_storage>" + "<a>" * 5000, 2, "nesting")
calibration("stereo_not_rotation", STEREO.replace("data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]",
                                                  "data: [ 2., 0., 0., 0., 1., 0., 0., 0., 1. ]"),
            None, "R", stereo=True)
calibration("stereo_baseline_zero", STEREO.replace("data: [ -0.12, 0., 0. ]",
                                                   "data: [ 0., 0., 0. ]"), None, "T", stereo=True)
calibration("stereo_baseline_huge", STEREO.replace("data: [ -0.12, 0., 0. ]",
                                                   "data: [ -1e9, 0., 0. ]"), None, "T", stereo=True)

# --- sweeps -------------------------------------------------------------------------------------

TINY = os.path.join(ASSETS, "scenarios", "01_pick_and_place.yaml")


def sweep(id, text, line=None, key=None, contains=None, files=None, form="located", code=2,
          out="{dir}/out", hold_lock=None, file="w.yaml"):
    all_files = {"w.yaml": text}
    all_files.update(files or {})
    case("sweep_" + id, "sweep", ["sweep", "{dir}/w.yaml", "--out", out, "--jobs", "1"],
         files=all_files, form=form, code=code, file=file if form in ("located", "file") else None,
         line=line, key=key, contains=contains, hold_lock=hold_lock)


SWEEP = "scenario: %s\n" % TINY  # line 1
sweep("episodes_huge", SWEEP + "episodes: 9000000000000000000\n", 2, "episodes", "[1, 10000000]")
sweep("episodes_zero", SWEEP + "episodes: 0\n", 2, "episodes")
sweep("episodes_negative", SWEEP + "episodes: -3\n", 2, "episodes")
sweep("episodes_text", SWEEP + "episodes: many\n", 2, "episodes")
sweep("seed_negative", SWEEP + "episodes: 1\nseed: -1\n", 3, "seed", "negative")
sweep("seed_overflow", SWEEP + "episodes: 1\nseed: 99999999999999999999\n", 3, "seed")
sweep("duplicate_key", SWEEP + "episodes: 1\nepisodes: 2\n", 3, "episodes", "duplicate key")
sweep("unknown_policy", SWEEP + "episodes: 1\npolicies: [greedy]\n", 3, None, "greedy")
sweep("path_missing", SWEEP + "episodes: 1\nparameters:\n  physics.nothing: {uniform: [0, 1]}\n",
      4, None, "does not exist")
sweep("range_reversed", SWEEP + "episodes: 1\nparameters:\n  duration_s: {uniform: [5, 1]}\n", 4)
sweep("normal_far", SWEEP + "episodes: 1\nparameters:\n  duration_s: {normal: {mean: 10, "
      "stddev: 0.1, min: 100, max: 200}}\n", 4)
sweep("values_rejected_by_scenario", SWEEP + "episodes: 1\nparameters:\n  duration_s: {uniform: "
      "[-5, -1]}\n", 4, "parameters.duration_s", "rejected by the scenario")
sweep("scenario_missing", "scenario: nowhere.yaml\nepisodes: 1\n", 1, "scenario")
sweep("deep_nesting", SWEEP + "episodes: 1\nparameters: " + "{a: " * 300 + "\n", 3, "nesting")
sweep("binary", binary_garbage(1500, 41).decode("latin-1"))
sweep("lock_held", SWEEP + "episodes: 1\n", None, None, "another sweep is writing into this "
      "folder (process", form="file", file="out/sweep.lock", hold_lock="out")
JOURNAL_HEADER = ("index,policy,seed,outcome,failure_reason,sim_time_s,physics_steps,"
                  "control_ticks,impacts,disturbances,task_time_s,transitions,switches,"
                  "corrections,collisions,place_error_m,scenario_draws,configuration_hash\n")
JOURNAL_ROW = "0,none,1,completed,,1,240,100,0,0,,0,0,0,0,,,\n"
sweep("journal_of_another_sweep", SWEEP + "episodes: 2\n", 1, None, "another sweep",
      files={"out/journal.csv": "a,b,c\n1,2,3\n"}, file="out/journal.csv")
sweep("journal_short_row", SWEEP + "episodes: 2\n", 3, None, "found 3",
      files={"out/journal.csv": JOURNAL_HEADER + JOURNAL_ROW + "1,none,7\n"},
      file="out/journal.csv")
sweep("journal_unknown_policy", SWEEP + "episodes: 2\n", 2, None, "'greedy'",
      files={"out/journal.csv": JOURNAL_HEADER + JOURNAL_ROW.replace("none", "greedy")},
      file="out/journal.csv")
sweep("journal_index_beyond", SWEEP + "episodes: 2\n", 3, None, "[0, 1]",
      files={"out/journal.csv": JOURNAL_HEADER + JOURNAL_ROW + "7" + JOURNAL_ROW[1:]},
      file="out/journal.csv")
sweep("journal_binary_row", SWEEP + "episodes: 2\n", 2, None, "\\x",
      files={"out/journal.csv": JOURNAL_HEADER + "\x01\xfe,none" + JOURNAL_ROW[6:]},
      file="out/journal.csv")

# --- outputs: what issue 17's single writer makes exit 2 with no file left ----------------------

for i, (args, files) in enumerate([
        (["run", TINY, "--duration", "0.01", "--out", "/proc/kitchensim"], {}),
        (["run", TINY, "--duration", "0.01", "--out", "{dir}/file"], {"file": "not a folder"}),
        (["listen", TINY, "--duration", "0.1", "--out", "{dir}/file/deeper/m.wav"],
         {"file": "not a folder"}),
        (["listen", TINY, "--duration", "0.1", "--out", "{dir}/folder"], {"folder/x": "x"}),
        (["export", KITCHEN, "--out", "{dir}/kitchen.obj"], {}),
        (["export", KITCHEN, "--out", "{dir}/folder"], {"folder/x": "x"}),
        (["fuzzy", CAMERA_FLL, "--set", "noise=0.01", "--set", "range=0.5", "--table",
          "illumination=0:1:5", "--out", "/proc/kitchensim.csv"], {}),
        (["net", os.path.join(ASSETS, "tasks", "case_study.yaml"), "--out", "{dir}/folder"],
         {"folder/x": "x"}),
        (["render", KITCHEN, "--camera", "free", "--pose", "0,0,1,0,0,0", "--out",
          "/proc/kitchensim.png"], {}),
        (["sweep", os.path.join(ASSETS, "sweeps", "default_acceptance.yaml"), "--out",
          "/proc/kitchensim"], {}),
]):
    case("output_%d" % i, "output", args, files=files, form="usage")
# an output that cannot be written names itself; one of the wrong kind is an --out error
for i, c in enumerate(c for c in CASES if c.kind == "output"):
    if i in (0, 1, 2, 6, 8, 9):
        c.form = "file"
        out = c.args[c.args.index("--out") + 1].replace("{dir}/", "")
        c.file = os.path.dirname(out) if i == 2 else out  # output_2: the folder a file is in
    else:
        c.form, c.key = "cli", "--out"
# the writer makes the folders an output needs
case("output_missing_folders", "output", ["listen", TINY, "--duration", "0.1", "--out",
                                          "{dir}/nowhere/deeper/m.wav"], code=0, form="ok")


# --- the runner ---------------------------------------------------------------------------------

SANITIZER = re.compile(r"ERROR: (Address|Leak|Thread|Memory)Sanitizer|runtime error:|"
                       r"SUMMARY: UndefinedBehaviorSanitizer")


def write_files(case, folder):
    for name, content in case.files.items():
        path = os.path.join(folder, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if content is None:
            os.makedirs(path, exist_ok=True)
            continue
        data = content if isinstance(content, bytes) else content.encode("latin-1")
        with open(path, "wb") as f:
            f.write(data)


def hold_lock(folder):
    """A process that holds the folder's sweep lock, as a running sweep does (flock + note)."""
    os.makedirs(folder, exist_ok=True)
    code = ("import fcntl, os, sys, time\n"
            "f = open(sys.argv[1], 'a+')\n"
            "fcntl.flock(f, fcntl.LOCK_EX)\n"
            "f.truncate(0); f.write('process %d on host test\\n' % os.getpid()); f.flush()\n"
            "print('locked', flush=True)\n"
            "time.sleep(600)\n")
    holder = subprocess.Popen([sys.executable, "-c", code, os.path.join(folder, "sweep.lock")],
                              stdout=subprocess.PIPE, text=True)
    holder.stdout.readline()
    return holder


def files_in(folder):
    out = set()
    for root, dirs, names in os.walk(folder):
        for name in names + dirs:
            out.add(os.path.relpath(os.path.join(root, name), folder))
    return out


def check(case, folder, code, err, elapsed, timed_out, out=""):
    """The problems of one run, as (category, text) pairs."""
    problems = []
    if timed_out:
        return [("hangs", "no answer after %.0f s" % elapsed)]
    if code < 0 or SANITIZER.search(err) or "internal error" in err:
        return [("crashes", "exit %d: %s" % (code, err.strip()[:300]))]
    if code == 0 and case.code != 0:
        return [("accepted bad input", "exit 0, expected %d" % case.code)]
    if code != case.code:
        problems.append(("wrong exit codes", "exit %d, expected %d: %s" %
                         (code, case.code, err.strip()[:200])))
    if any(ord(c) > 126 or (ord(c) < 32 and c not in "\n\t") for c in err):
        problems.append(("unreadable messages", "raw bytes in: %r" % err[:200]))
    if re.search(r"\d{60}", err):
        problems.append(("unreadable messages", "a 60-digit number in: %s" % err[:200]))
    first = err.split("\n", 1)[0]
    where = os.path.join(folder, case.file) if case.file else None
    if case.form == "located":
        m = re.match(r"^(.+?):(\d+): ", first)
        if not m or int(m.group(2)) < 1 or (where and m.group(1) != where):
            problems.append(("errors without a location", "expected %s:LINE: ..., found: %s" %
                             (where or "FILE", first)))
        elif case.line is not None and int(m.group(2)) != case.line:
            problems.append(("errors without a location", "expected line %d, found: %s" %
                             (case.line, first)))
        rest = first[m.end():] if m else ""
    elif case.form == "file":
        prefix = (where or "") + ": "
        if not first.startswith(prefix) or re.match(r"^:\d+: ", first[len(where or ""):]):
            problems.append(("errors without a location", "expected %s ..., found: %s" %
                             (prefix, first)))
        rest = first[len(prefix):]
    elif case.form == "cli":
        prefix = "<command line>: %s: " % case.key
        if not first.startswith(prefix):
            problems.append(("errors without a location", "expected %s..., found: %s" %
                             (prefix, first)))
        rest = first[len(prefix):]
    else:
        rest = first
    if case.key and case.form != "cli" and not rest.startswith(case.key + ": "):
        problems.append(("errors without a location", "expected the key %s: in: %s" %
                         (case.key, first)))
    if case.contains and case.contains not in (err + out if case.form == "failed" else err):
        problems.append(("wrong messages", "expected %r in: %s" % (case.contains, first)))
    return problems


def run_case(case, kitchensim, work, timeout):
    folder = os.path.join(work, case.id)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    write_files(case, folder)
    holder = hold_lock(os.path.join(folder, case.hold_lock)) if case.hold_lock else None
    before = files_in(folder)
    args = [kitchensim] + [a.replace("{dir}", folder) for a in case.args]
    env = dict(os.environ, KITCHENSIM_ASSETS=ASSETS)
    env.setdefault("ASAN_OPTIONS", "detect_leaks=1")
    start = time.monotonic()
    timed_out = False
    try:
        p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                           timeout=case.timeout or timeout)
        code, err, out = p.returncode, p.stderr.decode("latin-1"), p.stdout.decode("latin-1")
    except subprocess.TimeoutExpired as e:
        code, err, out, timed_out = -1, (e.stderr or b"").decode("latin-1"), "", True
    elapsed = time.monotonic() - start
    if holder:
        holder.kill()
        holder.wait()
    problems = check(case, folder, code, err, elapsed, timed_out, out)
    leftovers = [f for f in files_in(folder) - before if re.search(r"\.tmp(\.|$)|~$", f)]
    if leftovers:
        problems.append(("leftovers", "temporary files left: %s" % ", ".join(sorted(leftovers))))
    if not problems:
        shutil.rmtree(folder, ignore_errors=True)
    return problems, elapsed, err.split("\n", 1)[0]


CATEGORIES = ["crashes", "hangs", "accepted bad input", "leftovers", "errors without a location",
              "wrong exit codes", "wrong messages", "unreadable messages"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--kitchensim")
    parser.add_argument("--work")
    parser.add_argument("--shard", default="0/1")
    parser.add_argument("--timeout", type=float, default=120.0)
    parser.add_argument("--write")
    parser.add_argument("--list", action="store_true")
    parser.add_argument("--only", help="run the cases whose id contains this text")
    parser.add_argument("--report", help="write every case's result here (JSON)")
    options = parser.parse_args()
    ids = [c.id for c in CASES]
    assert len(ids) == len(set(ids)), "duplicate case ids"

    if options.list:
        for c in CASES:
            print("%-40s %-12s exit %d  %s" % (c.id, c.kind, c.code, c.form))
        print("%d cases" % len(CASES))
        return 0
    if options.write:
        for c in CASES:
            for name, content in c.files.items():
                if content is None or name.endswith(".png"):
                    continue
                folder = os.path.join(options.write, c.kind)
                os.makedirs(folder, exist_ok=True)
                ext = os.path.splitext(name)[1] or ".txt"
                data = content if isinstance(content, bytes) else content.encode("latin-1")
                with open(os.path.join(folder, "%s__%s%s" % (c.id, os.path.basename(name)
                                                              .replace(".", "_"), ext)), "wb") as f:
                    f.write(data)
        return 0

    k, n = (int(x) for x in options.shard.split("/"))
    counts = {c: 0 for c in CATEGORIES}
    ran = 0
    report = []
    start = time.monotonic()
    for index, c in enumerate(CASES):
        if index % n != k or (options.only and options.only not in c.id):
            continue
        problems, elapsed, first = run_case(c, options.kitchensim, options.work, options.timeout)
        ran += 1
        report.append({"id": c.id, "seconds": round(elapsed, 2), "message": first,
                       "problems": problems})
        for category, text in problems:
            counts[category] += 1
            print("%s: %s: %s" % (c.id, category, text))
    if options.report:
        with open(options.report, "w") as f:
            json.dump(report, f, indent=1)
    print("hostile inputs, shard %s: %d cases in %.0f s: %s" %
          (options.shard, ran, time.monotonic() - start,
           ", ".join("%s %d" % (c, counts[c]) for c in CATEGORIES)))
    return 1 if any(counts.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
