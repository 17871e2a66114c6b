"""Helpers of the suite-level tests: paths, a free port, roslaunch in the background of a test."""
import json
import os
import socket
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LAUNCH = os.path.join(ROOT, "launch")
DATA = os.path.join(ROOT, "test", "data")
# The ardrone_autonomy bag writer lives with the bridge's own tests.
sys.path.insert(0, os.path.join(ROOT, "src", "ardrone_tools", "test", "python"))


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def roslaunch(launch_file, args, timeout_s):
    """Runs `roslaunch launch_file args...` on its own master port; returns (exit code, output, wall s)."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    start = time.time()
    proc = subprocess.run(["roslaunch", "-p", str(port), launch_file] + ["%s:=%s" % kv for kv in args.items()],
                          env=env, timeout=timeout_s, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return proc.returncode, proc.stdout, time.time() - start


def load_json(path):
    with open(path) as fh:
        return json.load(fh)


def compare_texture_maps(dir_a, dir_b):
    """How alike the texture maps of two map directories are (map_server format, transparent where
    unmapped): same resolution and origin, the mapped areas' intersection over union, the global
    shift between them (phase correlation, px) and the normalised cross-correlation of the grey
    levels blurred by 4 px (2 cm at the paper's 4.883 mm/px: two runs' poses differ by about that,
    and each blends its own frames)."""
    import cv2
    import numpy as np
    import yaml

    maps = []
    for d in (dir_a, dir_b):
        with open(os.path.join(d, "texture.yaml")) as fh:
            meta = yaml.safe_load(fh)
        image = cv2.imread(os.path.join(d, meta["image"]), cv2.IMREAD_UNCHANGED)
        maps.append((meta, image))
    (ma, a), (mb, b) = maps
    out = {"same_grid": ma["resolution"] == mb["resolution"] and ma["origin"] == mb["origin"] and
           a.shape == b.shape}
    if not out["same_grid"]:
        return out
    in_a, in_b = a[:, :, 3] > 0, b[:, :, 3] > 0
    both = in_a & in_b
    out["iou"] = float(both.sum()) / max(1, int((in_a | in_b).sum()))
    grey = [cv2.cvtColor(m[:, :, :3], cv2.COLOR_BGR2GRAY).astype(np.float32) for m in (a, b)]
    (dx, dy), _ = cv2.phaseCorrelate(grey[0] * both, grey[1] * both)
    out["shift_px"] = float(np.hypot(dx, dy))
    x, y = (cv2.GaussianBlur(g, (0, 0), 4.0)[both].astype(float) for g in grey)
    x, y = x - x.mean(), y - y.mean()
    out["ncc_blur4"] = float((x * y).sum() / np.sqrt((x * x).sum() * (y * y).sum()))
    return out
