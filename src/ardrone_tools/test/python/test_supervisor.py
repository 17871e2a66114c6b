"""The run supervisor ends a launch by itself once the flight is done, leaving a closed bag."""
import json
import os
import socket
import subprocess

from ardrone_tools.bag_check import bag_state

HERE = os.path.dirname(os.path.abspath(__file__))


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def test_launch_ends_by_itself_with_a_complete_bag(tmp_path):
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    # Ending by itself is the event under test: a launch that waits for a Ctrl-C never returns and
    # the generous timeout (not a speed limit: a loaded machine is slow) turns that into a failure.
    proc = subprocess.run(["roslaunch", "-p", str(port), os.path.join(HERE, "..", "ros", "supervisor.launch"),
                           "results:=%s" % tmp_path], env=env, timeout=240, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:]
    bag = str(tmp_path / "run.bag")
    ok, message, counts = bag_state(bag)
    assert ok, message
    assert not os.path.exists(bag + ".active")
    # 3 s of flight at 50 Hz, plus the wait for the recorder and the 1 s linger.
    assert counts.get("/ground_truth/odometry", 0) >= 150, counts
    assert counts.get("/autopilot/done", 0) == 1, counts
    with open(str(tmp_path / "run_summary.json")) as fh:
        summary = json.load(fh)
    assert summary["outcome"] == "success"
    assert summary["bag_ok"] is True
    assert summary["autopilot_status"] == "done: fake flight"
    pipeline = summary["pipeline"]
    assert pipeline["nodes"] == {"fake_extractor: pipeline": {"frames_dropped": 3, "frames_late": 1}}
    assert pipeline["frames_dropped"] == 3 and pipeline["frames_late"] == 1
    assert pipeline["clean"] is False


def test_bag_state_reports_missing_and_active_bags(tmp_path):
    ok, message, _ = bag_state(str(tmp_path / "none.bag"))
    assert not ok and "does not exist" in message
    (tmp_path / "half.bag.active").write_bytes(b"#ROSBAG V2.0\n")
    ok, message, _ = bag_state(str(tmp_path / "half.bag"))
    assert not ok and ".active is left" in message
    (tmp_path / "junk.bag").write_bytes(b"not a bag")
    ok, message, _ = bag_state(str(tmp_path / "junk.bag"))
    assert not ok and "cannot be read" in message
