"""The bag round trip: a short simulator flight recorded by sim.launch (its run.bag, the live EKF's
estimates in it), played back through bag.launch with the EKF; the replayed EKF's error against the
recorded ground truth must match the live one's within tolerance. When the live run left a map
(sim.launch with visual_map), the replay rebuilds it and the two texture maps must agree."""
import os

from suite_helpers import DATA, LAUNCH, compare_texture_maps, load_json, roslaunch

from ardrone_tools.bag_check import bag_state
from ardrone_tools.run_metrics import bag_metrics


def test_simulator_run_replayed_through_bag_launch(tmp_path):
    live_dir, replay_dir = str(tmp_path / "live"), str(tmp_path / "replay")
    code, out, wall = roslaunch(os.path.join(LAUNCH, "sim.launch"),
                                {"flight_file": os.path.join(DATA, "short_leg.yaml"), "speed": "4",
                                 "results": live_dir}, timeout_s=240)
    assert code == 0, out[-4000:]
    ok, message, counts = bag_state(os.path.join(live_dir, "run.bag"))
    assert ok, message
    assert counts.get("/ardrone/bottom/image_raw", 0) > 100, counts  # what mapping will need
    live = bag_metrics(os.path.join(live_dir, "run.bag"))["ekf"]
    mapping = os.path.isfile(os.path.join(live_dir, "map", "texture.yaml"))

    code, out, wall = roslaunch(os.path.join(LAUNCH, "bag.launch"),
                                {"bag": os.path.join(live_dir, "run.bag"), "results": replay_dir, "rate": "2",
                                 "mapping": "true" if mapping else "false"}, timeout_s=240)
    assert code == 0, out[-4000:]
    summary = load_json(os.path.join(replay_dir, "bag_summary.json"))
    assert summary["outcome"] == "success" and summary["format"] == "suite", summary
    replay = load_json(os.path.join(replay_dir, "metrics.json"))["ekf"]
    # Same inputs, same filter: the replay's error is the live run's. Not bit for bit: the live
    # EKF saw the messages as they came (its odometry recorded at a loaded machine's pace).
    print("live", live, "replay", replay)
    # The replay covers the flight (its first and last messages may be lost on a loaded machine).
    assert replay["duration_s"] > 0.75 * live["duration_s"]
    for key in ("xy_m_rms", "z_m_rms"):
        assert abs(replay[key] - live[key]) <= 0.25 * live[key] + 0.01, (key, live[key], replay[key])
    assert abs(replay["yaw_rad_rms"] - live["yaw_rad_rms"]) <= 0.25 * live["yaw_rad_rms"] + 0.005
    # Sanity: dead reckoning over a 4 m flight drifts centimetres, not metres.
    assert replay["xy_m_rms"] < 0.15
    if mapping:
        alike = compare_texture_maps(os.path.join(live_dir, "map"), os.path.join(replay_dir, "map"))
        print("maps", alike)
        # Measured on the integrated stack: IoU 0.95, shift 0.5 px, NCC 0.80.
        assert alike["same_grid"], alike
        assert alike["iou"] > 0.85 and alike["shift_px"] < 2.0 and alike["ncc_blur4"] > 0.65, alike
