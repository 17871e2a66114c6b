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


def write_flight_bag(path, sonar_from_s):
    """Imu at 200 Hz and sonar at 25 Hz (from sonar_from_s), a take-off at 1.0 s."""
    import genpy
    import rosbag
    from sensor_msgs.msg import Imu, Range
    from std_msgs.msg import Empty
    with rosbag.Bag(path, "w") as bag:
        for i in range(400):
            t = genpy.Time.from_sec(0.5 + 0.005 * i)
            bag.write("/ardrone/imu", Imu(), t)
        for i in range(40):
            t = genpy.Time.from_sec(sonar_from_s + 0.04 * i)
            bag.write("/ardrone/sonar", Range(), t)
        bag.write("/ardrone/takeoff", Empty(), genpy.Time.from_sec(1.0))


def test_recording_start_flags_topics_recorded_only_after_the_take_off(tmp_path):
    from ardrone_tools.run_supervisor import recording_start
    topics = ["/ardrone/imu", "/ardrone/sonar"]
    # Sonar first recorded 0.05 s after the take-off: within 1.5 of its 0.04 s periods.
    write_flight_bag(str(tmp_path / "a.bag"), sonar_from_s=1.05)
    r = recording_start(str(tmp_path / "a.bag"), topics)
    assert r["complete"] and r["late"] == [] and abs(r["takeoff_s"] - 1.0) < 1e-6, r
    # 0.3 s after it: the bag misses the start of the flight on that topic.
    write_flight_bag(str(tmp_path / "b.bag"), sonar_from_s=1.3)
    r = recording_start(str(tmp_path / "b.bag"), topics + ["/never/recorded"])
    assert not r["complete"] and r["late"] == ["/ardrone/sonar", "/never/recorded"], r
    assert r["first_s"]["/never/recorded"] is None


def test_delivery_shortfall_counts_what_never_reached_the_subscriber():
    from ardrone_tools.bag_player import delivery_shortfall
    detail, missing = delivery_shortfall({"/a": 100, "/b": 10, "/c": 5}, {"/a": 100, "/b": 7, "/c": None})
    assert missing == 3 + 5
    assert detail["/a"]["missing"] == 0 and detail["/b"]["missing"] == 3 and detail["/c"]["missing"] == 5
    # A subscriber that got more than was played (it also listened before the bag) is not short.
    assert delivery_shortfall({"/a": 10}, {"/a": 12})[1] == 0
