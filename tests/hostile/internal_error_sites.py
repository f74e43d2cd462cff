#!/usr/bin/env python3
"""Every code path that can print "internal error" (issue 18), found by grep and checked.

"internal error" (exit code 1) must mean a bug in kitchensim, never a user's mistake. This test
finds every place in the sources that prints it and checks that it is the last-resort handler
in cli/app.cpp, after the handler of InputError; and that the files that read user input throw
nothing but InputError (an invariant failing inside them is std::logic_error: a bug, fine), so
that no bad input reaches that handler. The hostile catalogue (hostile_cases.py) then runs
every kind of bad input and requires that none prints it.
"""

import os
import re
import sys

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
MODULES = ["cli", "common", "sim", "perception", "control", "fuzz"]

# The files that read what the user writes: loaders, parsers, option checks.
INPUT_FILES = [
    "common/yaml_node.cpp", "common/input_limits.cpp", "common/xml_outline.cpp",
    "common/urdf_attributes.cpp", "common/robot_description.cpp", "sim/scene/scene_loader.cpp",
    "sim/scene/pose_yaml.cpp", "sim/scene/mesh_loader.cpp", "sim/disturbances/random_value.cpp",
    "sim/disturbances/disturbance_schedule.cpp", "sim/render/camera_config.cpp",
    "cli/scenario.cpp", "cli/scenario_audio.cpp", "cli/task_config.cpp", "cli/option_checks.cpp",
    "cli/sweep/sweep_spec.cpp", "cli/sweep/episode_table.cpp", "cli/sweep/sweep_lock.cpp",
    "control/fuzzy/rule_base.cpp", "control/fuzzy/rule_file_checks.cpp",
    "control/petri/net_loader.cpp", "control/skills/skill_library.cpp",
    "perception/vision/calibration_file.cpp", "perception/audio/microphone_array.cpp",
    "perception/audio/wav_file.cpp", "control/task/task_definition.cpp",
    "control/task/parameters.cpp", "control/task/task_resources.cpp", "control/task/vocabulary.cpp",
    "control/task/vocabulary/arm_controllers.cpp", "control/task/vocabulary/conditions.cpp",
    "control/task/vocabulary/effects.cpp", "control/task/vocabulary/hand_controllers.cpp",
    "control/task/vocabulary/look_controllers.cpp", "control/task/task_model.cpp",
    "cli/memory_file.cpp", "cli/task_episode.cpp", "cli/perception_stage.cpp",
    "cli/asset_argument.cpp", "cli/output_format.cpp", "cli/episode_view.cpp",
    "cli/trace_states.cpp",
]
# Throws in those files that are not about the input, each with its reason.
ALLOWED_THROWS = {
    ("perception/audio/wav_file.cpp", "cannot write "): "WriteWav: an output (issue 17's writer)",
    ("perception/audio/wav_file.cpp", "write failed: "): "WriteWav: an output (issue 17's writer)",
    ("cli/sweep/sweep_lock.cpp", "std::strerror(errno)"): "the lock file cannot be made (I/O)",
    ("control/skills/skill_library.cpp", "no skill named"): "a lookup by the program's own names",
}
NON_INPUT_THROW = re.compile(r"throw std::(runtime_error|invalid_argument|out_of_range|"
                             r"domain_error|exception)\b|\[\[noreturn\]\] void SystemFailure")


def main():
    problems = []
    sites = []
    for module in MODULES:
        for root, _, names in os.walk(os.path.join(SOURCE, module)):
            for name in names:
                if not name.endswith((".cpp", ".h")):
                    continue
                path = os.path.join(root, name)
                with open(path) as f:
                    for number, line in enumerate(f, 1):
                        # the message itself; the commands' help texts name exit code 1 too
                        if "internal error:" in line and not line.lstrip().startswith("//"):
                            sites.append((os.path.relpath(path, SOURCE), number, line.strip()))
    if [s[0] for s in sites] != ["cli/app.cpp"]:
        problems.append("expected one place that prints \"internal error\", cli/app.cpp, found: %s"
                        % sites)
    else:
        with open(os.path.join(SOURCE, "cli", "app.cpp")) as f:
            text = f.read()
        handlers = re.findall(r"catch \(const ([\w:]+)&", text)
        at = text.index("internal error:")
        last = text.rfind("catch (", 0, at)
        if not text.startswith("catch (const std::exception&", last):
            problems.append("cli/app.cpp prints \"internal error\" outside its std::exception "
                            "handler")
        if "InputError" not in handlers or handlers.index("InputError") > handlers.index(
                "std::exception"):
            problems.append("cli/app.cpp must handle InputError (exit 2) before std::exception")
    for relative in INPUT_FILES:
        with open(os.path.join(SOURCE, relative)) as f:
            lines = f.read().split("\n")
        for number, line in enumerate(lines, 1):
            if not NON_INPUT_THROW.search(line):
                continue
            window = " ".join(lines[number - 1:number + 2])
            if any(relative == file and part in window for (file, part) in ALLOWED_THROWS):
                continue
            problems.append("%s:%d: a loader throws something other than InputError: %s" %
                            (relative, number, line.strip()))
    for p in problems:
        print(p)
    print("internal error sites: %d (%s); input files checked: %d; problems: %d" %
          (len(sites), ", ".join("%s:%d" % (s[0], s[1]) for s in sites), len(INPUT_FILES),
           len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
