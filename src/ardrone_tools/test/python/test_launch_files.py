"""roslaunch's own file check (what roslaunch_add_file_check runs) on the suite-level launch
files: XML, args, includes, packages and node executables must all resolve."""
import os
import subprocess

import pytest
import yaml
from roslaunch.rlutil import check_roslaunch

SUITE = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", ".."))
HERE = os.path.dirname(os.path.abspath(__file__))

# (file, ignore unset args): includes have required args that their parents give.
FILES = [
    (os.path.join(SUITE, "launch", "sim.launch"), False),
    (os.path.join(SUITE, "launch", "record.launch"), False),
    (os.path.join(SUITE, "launch", "drone.launch"), False),
    (os.path.join(SUITE, "launch", "include", "driver.launch"), True),
    (os.path.join(SUITE, "launch", "include", "emulator.launch"), True),
    (os.path.join(SUITE, "launch", "include", "ekf.launch"), True),
    (os.path.join(SUITE, "launch", "include", "sim_simulator.launch"), True),
    (os.path.join(SUITE, "launch", "include", "autopilot.launch"), True),
    (os.path.join(SUITE, "launch", "include", "record_run.launch"), True),
    (os.path.join(HERE, "..", "ros", "supervisor.launch"), True),
]


@pytest.mark.parametrize("path,ignore_unset", FILES, ids=[os.path.basename(f) for f, _ in FILES])
def test_launch_file_passes_roslaunch_check(path, ignore_unset):
    assert os.path.isfile(path), path
    error = check_roslaunch(path, ignore_unset_args=ignore_unset)
    assert not error, error


def test_check_catches_a_broken_launch_file(tmp_path):
    bad = tmp_path / "bad.launch"
    bad.write_text('<launch><node pkg="ardrone_tools" type="no_such_tool" name="x"/></launch>')
    assert check_roslaunch(str(bad))


def dump_params(launch, *args):
    out = subprocess.run(["roslaunch", "--dump-params", launch] + list(args), stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True, timeout=60)
    assert out.returncode == 0, out.stdout[-2000:]
    return yaml.safe_load(out.stdout)


def test_sim_launch_with_a_saved_map_loads_it_and_never_maps():
    params = dump_params(os.path.join(SUITE, "launch", "sim.launch"), "map:=/tmp/some_map", "ekf_offset_x:=3.0",
                         "ekf_offset_yaw:=0.5")
    assert params["/visual_map/mapper/map_dir"] == "/tmp/some_map"
    assert params["/visual_map/mapper/mapping"] is False
    assert not any(k.startswith("/mapping_rounds/") for k in params), "mapping_rounds must not run"
    assert "/localizer/mode" in params
    assert params["/ardrone_ekf/initial_pose"] == [3.0, 1.0, 0.0575, 0.5]
    # Without map:= the defaults are unchanged: mapping on, switched off after a round.
    params = dump_params(os.path.join(SUITE, "launch", "sim.launch"))
    assert params["/visual_map/mapper/mapping"] is True and params["/visual_map/mapper/map_dir"] == ""
    assert params["/mapping_rounds/rounds"] == 1
    assert params["/ardrone_ekf/initial_pose"] == [0.0, 1.0, 0.0575, 0.0]


def test_drone_launch_with_a_saved_map_runs_the_maps_unmapping_and_the_localizer():
    params = dump_params(os.path.join(SUITE, "launch", "drone.launch"), "map:=/tmp/some_map")
    assert params["/visual_map/mapper/map_dir"] == "/tmp/some_map"
    assert params["/visual_map/mapper/mapping"] is False
    assert "/localizer/mode" in params and any(k.startswith("/feature_extractor/") for k in params)
    params = dump_params(os.path.join(SUITE, "launch", "drone.launch"), "mapping:=true")
    assert params["/visual_map/mapper/mapping"] is True
    params = dump_params(os.path.join(SUITE, "launch", "drone.launch"))
    assert not any(k.startswith("/visual_map/") or k.startswith("/localizer/") for k in params)
