"""rviz as users see it: a short simulator flight (config/flights/rviz_hover.yaml: 2 m out from A and
back, mapping on the way, then hovering over A where the localizer matches frames against the map)
with rviz on config/rviz/ardrone.rviz under xvfb-run; ardrone_tools' rviz_screenshot takes
screenshots until the 3-D view shows the textured floor under the drone, the planned path, the EKF
and ground-truth trails and the localizer's matches (each display recognised by its colour:
ardrone_tools/rviz_view.py), then stops the flight. rviz draws slowly with software OpenGL on a
loaded machine: it gets up to 120 s."""
import json
import os
import re
import shutil
import subprocess

import numpy as np
from suite_helpers import LAUNCH, ROOT, free_port

from ardrone_tools import rviz_view

REQUIRED = ["floor", "path", "ekf", "truth", "matches"]


def test_rviz_shows_the_floor_the_paths_and_the_matches(tmp_path):
    for tool in ("xvfb-run", "import", "rviz"):
        assert shutil.which(tool), "%s missing: scripts/install-deps installs it" % tool
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    shot = str(tmp_path / "rviz.png")
    launch = ["roslaunch", "-p", str(port), os.path.join(LAUNCH, "sim.launch"),
              "flight_file:=" + os.path.join(ROOT, "config", "flights", "rviz_hover.yaml"), "model:=1", "speed:=1",
              "images:=false", "rviz:=true", "results:=" + str(tmp_path / "run")]
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1400x900x24", "rosrun", "ardrone_tools", "rviz_screenshot",
           "--out", shot, "--timeout", "120", "--log", str(tmp_path / "launch.log"), "--require"] + REQUIRED + \
        ["--"] + launch
    for attempt in range(2):
        proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=240)
        print(proc.stdout[-3000:])
        with open(os.path.splitext(shot)[0] + ".json") as fh:
            measured = json.load(fh)
        # rviz (software OpenGL under Xvfb) has been seen to crash at start on a loaded machine, before
        # drawing anything: once more then. A view drawn without the displays fails at once.
        with open(str(tmp_path / "launch.log")) as fh:
            crashed = re.search(r"\[rviz-\d+\] process has died", fh.read()) is not None and measured["view"] is None
        if not crashed:
            break
    assert proc.returncode == 0, (measured, proc.stdout[-3000:])
    assert measured["missing"] == [] and measured["view"] is not None, measured
    # Measured on the integrated stack: floor 27000-56000 px, floor_centre 0.5, path/trails 500-1500 px,
    # matches 50-800 px in a 1000x790 view.
    assert rviz_view.analyse(shot)["floor_centre"] >= 0.3


def test_a_view_without_the_displays_is_not_visible():
    """The check can fail: rviz's empty 3-D view (background, grid lines, a grey TF) shows nothing."""
    img = np.full((900, 1400, 3), rviz_view.BACKGROUND, dtype=np.uint8)
    img[:, :350] = (239, 235, 231)  # the panels on the left
    img[::97, 350:] = (160, 160, 164)  # grid lines
    img[440:460, 850:870] = (128, 128, 128)
    m = rviz_view.analyse_rgb(img)
    assert m["view"] is not None and m["view"][0] >= 350, m
    assert rviz_view.missing(m, REQUIRED) == REQUIRED, m
    # ... and a view with only the floor texture under the drone misses the rest.
    img[300:600, 600:1100] = (150, 110, 70)
    m = rviz_view.analyse_rgb(img)
    assert rviz_view.missing(m, REQUIRED) == ["path", "ekf", "truth", "matches"], m
