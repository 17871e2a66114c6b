"""The bag round trip: a short simulator flight recorded by sim.launch (its run.bag, the live EKF's
estimates in it), played back through bag.launch (at the recorded rate, so that the
maps built during the replay leave the EKF its CPU) with the EKF; the replayed EKF's error against the
recorded ground truth must match the live one's within tolerance. Both dead-reckon
(localization:=false): with the localizer in the loop the fixes depend on which frames a loaded
machine gets through in time, live and in the replay alike, so the two runs would differ. The live
run flies at speed 1: faster than real time on a loaded machine the EKF and rosbag record lose
navdata (seq gaps), and a filter that missed messages is not the one the bag replays; both runs
must report no sensor message lost, the live bag must hold the EKF's inputs from the take-off on
(run_summary.json's recording; a loaded machine once left a live bag 1 s shorter than the
flight, most likely a recorder connected after the take-off, and its replay differed from the live
EKF by 2 cm), and the replayed EKF must have
received every message played (bag_summary.json's delivery). When the live run left a map
(sim.launch with visual_map), the replay rebuilds it and the two texture maps must agree. The same
flight rewritten as ardrone_autonomy would have recorded it goes through bag.launch too."""
import os

import pytest
from suite_helpers import DATA, LAUNCH, compare_texture_maps, load_json, roslaunch

import autonomy_bags as ab  # noqa: I100 (found through suite_helpers' path)

from ardrone_tools.bag_check import bag_state
from ardrone_tools.run_metrics import bag_metrics


@pytest.fixture(scope="module")
def live_run(tmp_path_factory):
    live_dir = str(tmp_path_factory.mktemp("live"))
    code, out, wall = roslaunch(os.path.join(LAUNCH, "sim.launch"),
                                {"flight_file": os.path.join(DATA, "short_leg.yaml"), "speed": "1",
                                 "localization": "false", "results": live_dir}, timeout_s=240)
    assert code == 0, out[-4000:]
    ok, message, counts = bag_state(os.path.join(live_dir, "run.bag"))
    assert ok, message
    assert counts.get("/ardrone/bottom/image_raw", 0) > 100, counts  # what mapping will need
    summary = load_json(os.path.join(live_dir, "run_summary.json"))
    # A bag whose recording began after the take-off is not the flight the live EKF saw.
    assert summary["recording"]["complete"], summary["recording"]
    pipeline = summary["pipeline"]
    assert pipeline["nodes"].get("ardrone_ekf: filter", {}).get("messages_dropped") == 0, \
        ("the live EKF lost sensor messages: its errors are not the bag's", pipeline)
    return live_dir, bag_metrics(os.path.join(live_dir, "run.bag"))["ekf"]


# Playback rates tried in turn: a replay whose EKF lost sensor messages (rosbag play outran it on a
# loaded machine) is not the filter the bag recorded, so it is thrown away, said, and played again
# slower; only a replay that lost nothing is compared.
REPLAY_RATES = ("1", "0.5", "0.25")


def replay(bag, results, mapping):
    """Plays the bag through bag.launch; returns (summary, metrics, results directory used)."""
    pipeline = None
    for rate in REPLAY_RATES:
        out_dir = os.path.join(results, "rate_" + rate)
        code, out, wall = roslaunch(os.path.join(LAUNCH, "bag.launch"),
                                    {"bag": bag, "results": out_dir, "rate": rate, "localization": "false",
                                     "mapping": "true" if mapping else "false"},
                                    timeout_s=int(240 / float(rate)))
        assert code == 0, out[-4000:]
        summary = load_json(os.path.join(out_dir, "bag_summary.json"))
        assert summary["outcome"] == "success", summary
        pipeline = summary["pipeline"]
        if pipeline["messages_dropped"] == 0:
            return summary, load_json(os.path.join(out_dir, "metrics.json")), out_dir
        print("replay at rate %s lost sensor messages, not compared: %s" % (rate, pipeline))
    raise AssertionError(("the replayed EKF lost sensor messages at every rate", pipeline))


def assert_same_errors(live, replayed, z_keys=("z_m_rms",)):
    # Same inputs, same filter: the replay's error is the live run's. Not bit for bit: the live
    # EKF saw the messages as they came (its odometry recorded at a loaded machine's pace). The
    # replay covers the flight (its first and last messages may be lost on a loaded machine).
    print("live", live, "replay", replayed)
    assert replayed["duration_s"] > 0.75 * live["duration_s"]
    for key in ("xy_m_rms",) + tuple(z_keys):
        assert abs(replayed[key] - live[key]) <= 0.25 * live[key] + 0.01, (key, live[key], replayed[key])
    assert abs(replayed["yaw_rad_rms"] - live["yaw_rad_rms"]) <= 0.25 * live["yaw_rad_rms"] + 0.005
    # Sanity: dead reckoning over a 4 m flight drifts centimetres, not metres.
    assert replayed["xy_m_rms"] < 0.15


def assert_same_map(live_dir, replay_dir):
    alike = compare_texture_maps(os.path.join(live_dir, "map"), os.path.join(replay_dir, "map"))
    print("maps", alike)
    # Measured on the integrated stack: IoU 0.95-0.97, shift 0.5-1.0 px, NCC 0.80-0.85.
    assert alike["same_grid"], alike
    assert alike["iou"] > 0.85 and alike["shift_px"] < 2.0 and alike["ncc_blur4"] > 0.65, alike


def test_simulator_run_replayed_through_bag_launch(live_run, tmp_path):
    live_dir, live = live_run
    mapping = os.path.isfile(os.path.join(live_dir, "map", "texture.yaml"))
    summary, metrics, replay_dir = replay(os.path.join(live_dir, "run.bag"), str(tmp_path), mapping)
    assert summary["format"] == "suite"
    assert_same_errors(live, metrics["ekf"])
    if mapping:
        assert_same_map(live_dir, replay_dir)


def test_the_same_flight_as_an_ardrone_autonomy_bag(live_run, tmp_path):
    """The simulator's flight as ardrone_autonomy would have recorded it (its units, signs, frames
    and the fused altitude for the sonar): converted back by the bridge, the EKF's error is the
    suite bag's."""
    live_dir, live = live_run
    bag = ab.autonomy_from_suite(os.path.join(live_dir, "run.bag"), str(tmp_path / "autonomy.bag"))
    mapping = os.path.isfile(os.path.join(live_dir, "map", "texture.yaml"))
    summary, metrics, replay_dir = replay(bag, str(tmp_path / "res"), mapping)
    assert summary["format"] == "ardrone_autonomy" and summary["conversion"]["dropped"] == []
    # The altitude is not compared with the suite bag's: ardrone_autonomy's altd is 0 on the
    # ground and jumps to the flying height at take-off, where the raw echo of the suite's sonar is
    # continuous; the EKF may take that first reading for a step of the surface under the drone
    # (its box logic) and keep a few centimetres of offset. Bounded instead:
    assert_same_errors(live, metrics["ekf"], z_keys=())
    assert metrics["ekf"]["z_m_rms"] < 0.12, metrics["ekf"]
    if mapping:
        assert_same_map(live_dir, replay_dir)
