"""run_analysis: per-round figures on a synthetic run, and the pipeline check that keeps runs with
dropped frames from being quoted (round_errors on a bag with a summary that is not clean)."""
import json
import math
import os
import subprocess

import pytest

from ardrone_tools import run_analysis
from ardrone_tools.run_supervisor import pipeline_section

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")


def synthetic_run():
    run = run_analysis.Run()
    for i in range(200):  # 20 s at 10 Hz, 1 m up; round 2 starts at t = 10 s
        t = 0.1 * i
        run.truth_t.append(t)
        run.truth.append((0.1 * t, 0.0, 1.0))
        off = 0.01 if t < 10.0 else 0.05
        run.estimates.append((t + 0.05, 0.1 * (t + 0.05) + off, 0.0, 1.0))
    run.status = [(0.0, 1, 4), (5.0, 2, 4), (10.0, 3, 4), (15.0, 4, 4)]
    run.results = [(0.5 * k, k % 2 == 0, False, False) for k in range(40)]
    return run


def test_round_figures_split_by_the_autopilot_status():
    figures = run_analysis.round_figures(synthetic_run(), 2)
    assert [f["round"] for f in figures] == [1, 2]
    assert figures[0]["rms_xy_m"] == pytest.approx(0.01, abs=1e-6)
    assert figures[1]["rms_xy_m"] == pytest.approx(0.05, abs=1e-6)
    assert figures[0]["localized_fraction"] == pytest.approx(0.5)
    assert figures[0]["frames"] + figures[1]["frames"] == 40
    assert math.isnan(run_analysis.round_figures(run_analysis.Run(), 1)[0]["rms_xy_m"])


def test_fix_errors_against_the_truth_per_round():
    run = synthetic_run()
    # Fixes 2 cm off in x in round 1, 3 cm off in y in round 2, and one below the altitude limit.
    run.fixes = [(1.0, 0.1 + 0.02, 0.0), (2.0, 0.2 + 0.02, 0.0), (12.0, 1.2, 0.03), (13.0, 1.3, 0.03)]
    figures = run_analysis.round_figures(run, 2)
    assert figures[0]["fix_median_xy_m"] == pytest.approx(0.02, abs=1e-6)
    assert figures[0]["fix_mean_x_m"] == pytest.approx(0.02, abs=1e-6)
    assert figures[1]["fix_rms_xy_m"] == pytest.approx(0.03, abs=1e-6)
    assert figures[1]["fix_mean_y_m"] == pytest.approx(0.03, abs=1e-6)
    assert math.isnan(run_analysis.round_figures(synthetic_run(), 2)[0]["fix_rms_xy_m"])


def test_pipeline_verdict_refuses_dropped_late_and_unknown():
    clean = pipeline_section({"a": {"frames_dropped": 0, "frames_late": 0}, "b": {"frames_dropped": 0}})
    assert clean["clean"] and run_analysis.pipeline_verdict(clean)[0]
    dropped = pipeline_section({"a": {"frames_dropped": 2, "frames_late": 0}, "b": {"frames_dropped": 5}})
    assert dropped["frames_dropped"] == 5 and not dropped["clean"]
    ok, why = run_analysis.pipeline_verdict(dropped)
    assert not ok and "dropped 5" in why
    late = pipeline_section({"a": {"frames_dropped": 0, "frames_late": 1}, "b": {"frames_late": 2}})
    assert late["frames_late"] == 3 and not run_analysis.pipeline_verdict(late)[0]
    # The EKF's lost sensor messages (seq gaps) make a run unclean too.
    lost = pipeline_section({"extractor": {"frames_dropped": 0, "frames_late": 0}, "ekf": {"messages_dropped": 4}})
    assert lost["messages_dropped"] == 4 and not lost["clean"]
    ok, why = run_analysis.pipeline_verdict(lost)
    assert not ok and "lost 4 sensor messages" in why
    assert not run_analysis.pipeline_verdict(None)[0]
    assert not run_analysis.pipeline_verdict(pipeline_section({}))[0]


def write_bag(path):
    import rosbag
    import rospy
    from nav_msgs.msg import Odometry
    from std_msgs.msg import String

    with rosbag.Bag(path, "w") as bag:
        for i in range(100):
            t = rospy.Time.from_sec(1.0 + 0.1 * i)
            for topic, dx in (("/ground_truth/odometry", 0.0), ("/ardrone_ekf/odometry", 0.02)):
                msg = Odometry()
                msg.header.stamp = t
                msg.pose.pose.position.x = 0.1 * i + dx
                msg.pose.pose.position.z = 1.0
                msg.pose.pose.orientation.w = 1.0
                bag.write(topic, msg, t)
        bag.write("/autopilot/status", String(data="flying target 1/2"), rospy.Time.from_sec(1.0))


@pytest.mark.parametrize("clean", [True, False])
def test_round_errors_marks_and_refuses_a_run_that_dropped_frames(tmp_path, clean):
    write_bag(str(tmp_path / "run.bag"))
    nodes = {"extractor": {"frames_dropped": 0 if clean else 7, "frames_late": 0}}
    with open(str(tmp_path / "run_summary.json"), "w") as fh:
        json.dump({"outcome": "success", "pipeline": pipeline_section(nodes)}, fh)
    out = tmp_path / "metrics.json"
    proc = subprocess.run(["/usr/bin/python3", os.path.join(SCRIPTS, "round_errors"), str(tmp_path / "run.bag"),
                           "--rounds", "1", "--out", str(out), "--label", "x"], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, timeout=60)
    metrics = json.loads(out.read_text())["x"]
    assert metrics["rounds"][0]["rms_xy_m"] == pytest.approx(0.02, abs=1e-6)
    assert metrics["quotable"] is clean
    if clean:
        assert proc.returncode == 0, proc.stderr
    else:
        assert proc.returncode == 3
        assert "NOT QUOTABLE" in proc.stderr and "dropped 7" in proc.stderr
