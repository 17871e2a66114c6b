"""roslaunch's own file check (what roslaunch_add_file_check runs) on the suite-level launch
files: XML, args, includes, packages and node executables must all resolve."""
import os

import pytest
from roslaunch.rlutil import check_roslaunch

SUITE = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", ".."))
HERE = os.path.dirname(os.path.abspath(__file__))

# (file, ignore unset args): includes have required args that their parents give.
FILES = [
    (os.path.join(SUITE, "launch", "sim.launch"), False),
    (os.path.join(SUITE, "launch", "record.launch"), False),
    (os.path.join(SUITE, "launch", "drone.launch"), False),
    (os.path.join(SUITE, "launch", "include", "driver.launch"), True),
    (os.path.join(SUITE, "src", "ardrone_emulator", "launch", "emulator.launch"), True),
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
