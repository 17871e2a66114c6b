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
