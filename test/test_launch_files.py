"""roslaunch's own check (XML, arguments, includes, packages, node executables) on every launch file
of the suite: launch/*.launch with their defaults, launch/include/*.launch with the arguments
their parents give left unset. New launch files are picked up by themselves."""
import glob
import os

import pytest
from roslaunch.rlutil import check_roslaunch

from suite_helpers import LAUNCH

TOP = sorted(glob.glob(os.path.join(LAUNCH, "*.launch")))
INCLUDES = sorted(glob.glob(os.path.join(LAUNCH, "include", "*.launch")))


def test_the_launch_files_are_there():
    names = {os.path.basename(f) for f in TOP}
    assert {"sim.launch", "drone.launch", "bag.launch", "record.launch"} <= names, names


@pytest.mark.parametrize("path", TOP, ids=[os.path.basename(f) for f in TOP])
def test_top_level_launch_file(path):
    error = check_roslaunch(path, ignore_unset_args=False)
    assert not error, error


@pytest.mark.parametrize("path", INCLUDES, ids=["include/" + os.path.basename(f) for f in INCLUDES])
def test_included_launch_file(path):
    error = check_roslaunch(path, ignore_unset_args=True)
    assert not error, error


def test_the_check_fails_on_a_broken_file(tmp_path):
    bad = tmp_path / "bad.launch"
    bad.write_text('<launch><include file="$(dirname)/no_such.launch"/></launch>')
    assert check_roslaunch(str(bad))
