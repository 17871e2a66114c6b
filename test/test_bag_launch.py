"""launch/bag.launch end to end: ardrone_autonomy bags (written exactly as that driver records them,
both navdata modes; converted first, and through the live bridge node) through the EKF, and bad
input refused with a clear message, ending by itself, never touching an earlier run's map or
metrics."""
import os
import shutil

import genpy
import pytest
import rosbag
from std_msgs.msg import String

from suite_helpers import LAUNCH, load_json, roslaunch

import autonomy_bags as ab  # noqa: I100 (found through suite_helpers' path)

from ardrone_tools.bag_check import bag_state

BAG_LAUNCH = os.path.join(LAUNCH, "bag.launch")


def play(bag, results, **extra):
    args = {"bag": bag, "results": results, "rate": "2.0", "mapping": "false"}
    args.update(extra)
    return roslaunch(BAG_LAUNCH, args, timeout_s=120)


def test_ardrone_autonomy_full_navdata_bag_through_the_ekf(tmp_path):
    bag = ab.write_autonomy_bag(str(tmp_path / "autonomy.bag"), "full", duration_s=8.0, truth_topic=True)
    # Ends by itself when the bag is done: roslaunch returns 0 (play() raises after its 120 s timeout
    # otherwise). How long that takes is the machine's load, not a result: printed, not asserted.
    code, out, wall = play(bag, str(tmp_path / "res"))
    assert code == 0, out[-4000:]
    print("bag.launch on an 8 s bag at rate 2: %.1f s" % wall)
    ok, message, counts = bag_state(str(tmp_path / "res" / "run.bag"))
    assert ok, message
    summary = load_json(str(tmp_path / "res" / "bag_summary.json"))
    assert summary["conversion"]["navdata_packets"] == {"demo": 0, "full": 1600}, summary["conversion"]
    assert not os.path.exists(str(tmp_path / "res" / ".input_suite.bag"))
    # 200 Hz velocity -> the EKF's odometry; ardrone_autonomy's own dead reckoning kept apart.
    assert counts.get("/ardrone_ekf/odometry", 0) > 1000, counts
    assert counts.get("/ardrone_autonomy/odometry", 0) > 1000, counts
    metrics = load_json(str(tmp_path / "res" / "metrics.json"))
    assert metrics["format"] == "ardrone_autonomy" and metrics["truth"]
    ekf = metrics["ekf"]
    # Noise-free onboard velocity and attitude: a wrong sign or unit anywhere in the bridge (vy,
    # yaw, altd) puts the path metres off; right, the EKF follows the 3.5 m flight within cm.
    assert ekf["duration_s"] > 7.5
    assert ekf["xy_m_rms"] < 0.02, ekf
    assert ekf["z_m_rms"] < 0.01, ekf
    assert ekf["yaw_rad_rms"] < 0.01, ekf


def test_ardrone_autonomy_demo_navdata_bag_is_bridged(tmp_path):
    bag = ab.write_autonomy_bag(str(tmp_path / "autonomy.bag"), "demo", duration_s=5.0, truth_topic=True)
    code, out, _ = play(bag, str(tmp_path / "res"), bridge="live")
    assert code == 0, out[-4000:]
    summary = load_json(str(tmp_path / "res" / "bag_summary.json"))
    assert summary["outcome"] == "success" and summary["format"] == "ardrone_autonomy"
    metrics = load_json(str(tmp_path / "res" / "metrics.json"))
    # 15 Hz of navdata (75 messages) reach the EKF through the live node, which publishes per
    # velocity message; on a loaded machine the first second may be lost while it connects.
    assert metrics["ekf"]["samples"] > 40, metrics
    # Only the wiring is checked here: without gyros (demo mode) the EKF lags the onboard yaw
    # (ardrone_tools README), so no accuracy bound on the path; the altitude comes from altd.
    assert metrics["ekf"]["z_m_rms"] < 0.05, metrics


@pytest.fixture()
def earlier_run(tmp_path):
    """A results directory holding a good earlier run's map and metrics."""
    res = tmp_path / "res"
    (res / "map").mkdir(parents=True)
    (res / "map" / "texture.yaml").write_text("image: texture.png\n")
    (res / "metrics.json").write_text('{"earlier": true}')
    return res


def assert_untouched(res):
    assert (res / "map" / "texture.yaml").read_text() == "image: texture.png\n"
    assert (res / "metrics.json").read_text() == '{"earlier": true}'
    assert not (res / ".map.partial").exists()


def refused(res, out, code, needle):
    # The player's exit ends the launch by itself (roslaunch's own exit code stays 0).
    assert "REQUIRED process [bag_player" in out, out[-3000:]
    summary = load_json(str(res / "bag_summary.json"))
    assert summary["outcome"] == "refused"
    assert any(needle in e for e in summary["errors"]), summary["errors"]
    assert needle in out, out[-3000:]
    assert "Traceback" not in out, out[-3000:]


def test_missing_bag(tmp_path, earlier_run):
    code, out, _ = play(str(tmp_path / "none.bag"), str(earlier_run))
    refused(earlier_run, out, code, "does not exist")
    assert_untouched(earlier_run)


def test_truncated_bag(tmp_path, earlier_run):
    good = ab.write_autonomy_bag(str(tmp_path / "good.bag"), "full", duration_s=2.0)
    data = open(good, "rb").read()
    (tmp_path / "cut.bag").write_bytes(data[: len(data) * 2 // 3])
    code, out, _ = play(str(tmp_path / "cut.bag"), str(earlier_run), mapping="true")
    refused(earlier_run, out, code, "truncated")
    assert_untouched(earlier_run)


def test_messages_out_of_order(tmp_path, earlier_run):
    bag = ab.write_autonomy_bag(str(tmp_path / "shuffled.bag"), "full", duration_s=2.0, shuffle_stamps=True)
    code, out, _ = play(bag, str(earlier_run), mapping="true")
    refused(earlier_run, out, code, "out of order")
    assert_untouched(earlier_run)


def test_unexpected_topics(tmp_path, earlier_run):
    with rosbag.Bag(str(tmp_path / "other.bag"), "w") as bag:
        for i in range(10):
            bag.write("/chatter", String(data="hello %d" % i), genpy.Time(100 + i))
    code, out, _ = play(str(tmp_path / "other.bag"), str(earlier_run), mapping="true")
    refused(earlier_run, out, code, "holds neither this suite's sensor topics")
    assert_untouched(earlier_run)


def test_bag_without_camera_images_runs_the_ekf_and_saves_no_map(tmp_path, earlier_run):
    bag = ab.write_autonomy_bag(str(tmp_path / "noimages.bag"), "full", duration_s=3.0, images=False,
                                truth_topic=True)
    code, out, _ = play(bag, str(earlier_run), mapping="true")
    assert code == 0, out[-3000:]
    assert "has no bottom camera images" in out
    assert "mapping:=true but the bag has no bottom images: no map will be saved" in out
    assert (earlier_run / "map" / "texture.yaml").read_text() == "image: texture.png\n"
    metrics = load_json(str(earlier_run / "metrics.json"))
    assert metrics["ekf"]["xy_m_rms"] < 0.02
    shutil.rmtree(str(earlier_run))
