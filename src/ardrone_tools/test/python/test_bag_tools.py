"""bag.launch's checks before playing (bag_inspect) and its metrics (run_metrics), without a
roscore: each kind of bad bag gets its own clear message; the metrics give known errors back."""
import math
import os
import sys

import genpy
import numpy as np
import pytest
import rosbag
from geometry_msgs.msg import TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu
from std_msgs.msg import String

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import autonomy_bags as ab  # noqa: E402

from ardrone_tools.bag_inspect import inspect_bag  # noqa: E402
from ardrone_tools.run_metrics import bag_metrics, compare  # noqa: E402


def suite_bag(path, n=50, backwards_at=None, imu_type_wrong=False, estimates=False):
    with rosbag.Bag(path, "w") as bag:
        for i in range(n):
            t = genpy.Time.from_sec(10.0 + i * 0.05)
            stamp = genpy.Time.from_sec(10.0 + (i - 5 if i == backwards_at else i) * 0.05)
            imu = String(data="x") if imu_type_wrong else Imu()
            if not imu_type_wrong:
                imu.header.stamp = stamp
            bag.write("/ardrone/imu", imu, t)
            vel = TwistWithCovarianceStamped()
            vel.header.stamp = stamp
            bag.write("/ardrone/velocity", vel, t)
            if estimates:
                odo = Odometry()
                odo.header.stamp = stamp
                bag.write("/ardrone_ekf/odometry", odo, t)
    return path


def test_a_good_suite_bag(tmp_path):
    r = inspect_bag(suite_bag(str(tmp_path / "a.bag"), estimates=True))
    assert r["ok"], r["errors"]
    assert r["format"] == "suite" and r["remaps"] == []
    assert r["play_topics"] == ["/ardrone/imu", "/ardrone/velocity"]
    assert not r["has_images"] and not r["has_truth"]
    assert any("no bottom camera images" in w for w in r["warnings"])
    assert any("recomputes them: /ardrone_ekf/odometry" in w for w in r["warnings"])
    assert r["duration_s"] == pytest.approx(2.45)


def test_an_ardrone_autonomy_bag_is_detected_and_remapped(tmp_path):
    r = inspect_bag(ab.write_autonomy_bag(str(tmp_path / "a.bag"), "demo", duration_s=1.0, truth_topic=True))
    assert r["ok"], r["errors"]
    assert r["format"] == "ardrone_autonomy" and r["has_images"] and r["has_truth"]
    assert "/tf" not in r["play_topics"]
    assert "/ardrone/navdata:=/ardrone_autonomy/input/ardrone/navdata" in r["remaps"]
    assert len(r["remaps"]) == len(r["play_topics"])
    r = inspect_bag(str(tmp_path / "a.bag"), fmt="suite")
    assert not r["ok"] and "looks like an ardrone_autonomy bag" in r["errors"][0]


@pytest.mark.parametrize("case,needle", [
    ("missing", "does not exist"),
    ("empty_name", "no bag given"),
    ("junk", "cannot be read as a bag"),
    ("truncated", "truncated"),
    ("unknown", "holds neither this suite's sensor topics"),
    ("wrong_type", "/ardrone/imu in"),
    ("out_of_order", "out of order"),
    ("bad_format", "format must be one of"),
])
def test_bad_bags_are_refused_with_a_clear_message(tmp_path, case, needle):
    path, fmt = str(tmp_path / (case + ".bag")), "auto"
    if case == "empty_name":
        path = ""
    elif case == "junk":
        open(path, "wb").write(b"not a bag at all, just text")
    elif case == "truncated":
        data = open(suite_bag(str(tmp_path / "full.bag"), n=400), "rb").read()
        open(path, "wb").write(data[: len(data) // 2])
    elif case == "unknown":
        with rosbag.Bag(path, "w") as bag:
            bag.write("/chatter", String(data="hi"), genpy.Time(1))
    elif case == "wrong_type":
        with rosbag.Bag(path, "w") as bag:
            bag.write("/ardrone/velocity", TwistWithCovarianceStamped(), genpy.Time(1))
            bag.write("/ardrone/imu", String(data="x"), genpy.Time(1))
    elif case == "out_of_order":
        suite_bag(path, backwards_at=20)
    elif case == "bad_format":
        suite_bag(path)
        fmt = "rosbag2"
    r = inspect_bag(path, fmt)
    assert not r["ok"]
    assert any(needle in e for e in r["errors"]), r["errors"]
    if case == "out_of_order":
        assert r["out_of_order"]["/ardrone/imu"] == {"count": 1, "largest_step_back_s": pytest.approx(0.2)}
        assert inspect_bag(path, allow_out_of_order=True)["ok"]


def track(t, x, y, yaw):
    return np.asarray(t, float), np.stack([x, y, np.zeros_like(x)], axis=1), np.asarray(yaw, float)


def test_compare_gives_known_errors_back():
    t = np.linspace(0.0, 10.0, 101)
    truth = track(t, t * 0.5, np.zeros_like(t), np.full_like(t, math.pi - 0.01))
    # Estimate: 3 cm to the left, 0.02 rad off across the +-pi wrap, at other stamps, some outside.
    te = np.linspace(-1.0, 11.0, 241)
    est = track(te, te * 0.5, np.full_like(te, 0.03), np.full_like(te, -math.pi + 0.01))
    m = compare(truth, est)
    assert m["samples"] == int(np.sum((te >= 0) & (te <= 10)))
    assert m["xy_m_rms"] == pytest.approx(0.03, abs=1e-9) and m["xy_m_max"] == pytest.approx(0.03, abs=1e-9)
    assert m["yaw_rad_rms"] == pytest.approx(0.02, abs=1e-9)
    assert m["z_m_rms"] == pytest.approx(0.0, abs=1e-12)
    assert compare(truth, track([20.0, 21.0], np.zeros(2), np.zeros(2), np.zeros(2))) is None


def test_bag_metrics_of_a_run_bag(tmp_path):
    path = str(tmp_path / "run.bag")
    with rosbag.Bag(path, "w") as bag:
        for i in range(100):
            for topic, dx in (("/ground_truth/odometry", 0.0), ("/ardrone_ekf/odometry", 0.1)):
                m = Odometry()
                m.header.stamp = genpy.Time.from_sec(5.0 + i * 0.1)
                m.pose.pose.position.x = i * 0.01 + dx
                m.pose.pose.orientation.w = 1.0
                bag.write(topic, m, m.header.stamp)
    m = bag_metrics(path)
    assert m["truth"] and "localizer" not in m
    assert m["ekf"]["xy_m_rms"] == pytest.approx(0.1, abs=1e-9)
    assert m["ekf"]["duration_s"] == pytest.approx(9.9)
