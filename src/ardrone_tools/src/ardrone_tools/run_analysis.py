"""A simulator run's position error against ground truth, from its RESULTS/run.bag, per round of the
autopilot's flight, and whether the run's pipeline kept up (RESULTS/run_summary.json).

Rounds: the autopilot's status ("... target k/M ..."): round r ends when k first passes r * M / rounds.
Only samples with the drone above min_altitude count. The localized fraction is the share of
/localizer/result frames (one per frame with features) that gave a fix.

offline_process computes the same figures in C++ while it runs (include/ardrone_tools/round_metrics.h:
no second pass over a bag); this module serves the live runs, the plots and the experiments. The two
are kept equal bit for bit by test_offline_processor (MetricsAreRoundErrorsBitForBit, which runs
round_errors on offline_process's estimates bag): a change to the figures here goes there too.
"""
import bisect
import json
import math
import os
import re
import tempfile

TARGET = re.compile(r"target (\d+)/(\d+)")


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def median(values):
    if not values:
        return float("nan")
    s = sorted(values)
    n = len(s)
    return s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2])


class Run(object):
    """The series of one run: truth, EKF estimates, autopilot status, localizer results."""

    def __init__(self):
        self.truth_t, self.truth = [], []
        self.estimates = []  # (t, x, y, z)
        self.status = []  # (t, k, m)
        self.results = []  # (t, success, relocalized, lost)
        self.fixes = []  # (t, x, y): the localizer's fixes (/localizer/pose)

    def truth_at(self, t, max_gap_s=0.1):
        """Ground truth (x, y, z) interpolated at t, or None."""
        i = bisect.bisect_left(self.truth_t, t)
        if i == 0 or i >= len(self.truth_t) or self.truth_t[i] - self.truth_t[i - 1] > max_gap_s:
            return None
        a = (t - self.truth_t[i - 1]) / (self.truth_t[i] - self.truth_t[i - 1])
        return [self.truth[i - 1][k] + a * (self.truth[i][k] - self.truth[i - 1][k]) for k in range(3)]

    def round_bounds(self, rounds):
        ends = []
        for r in range(1, rounds):
            for t, k, m in self.status:
                if k > r * m / float(rounds):
                    ends.append(t)
                    break
        return [-math.inf] + ends + [math.inf]

    def fix_errors(self, min_altitude=0.3):
        """[(t, ex, ey)] of the localizer's fixes against the truth at their stamps, above min_altitude."""
        out = []
        for t, x, y in self.fixes:
            tr = self.truth_at(t)
            if tr is None or tr[2] < min_altitude:
                continue
            out.append((t, x - tr[0], y - tr[1]))
        return out

    def errors(self, min_altitude=0.3):
        """[(t, ex, ey, ez)] of the EKF against the truth, above min_altitude."""
        out = []
        for t, x, y, z in self.estimates:
            tr = self.truth_at(t)
            if tr is None or tr[2] < min_altitude:
                continue
            out.append((t, x - tr[0], y - tr[1], z - tr[2]))
        return out


def read_run(bag_path):
    """Reads the topics the analysis needs from a run.bag; raises ValueError if truth or EKF are missing."""
    import rosbag  # here, so that the module's pure parts import without ROS

    run = Run()
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, t in bag.read_messages(topics=["/ground_truth/odometry", "/ardrone_ekf/odometry",
                                                       "/autopilot/status", "/localizer/result",
                                                       "/localizer/pose"]):
            if topic == "/ground_truth/odometry":
                st = msg.header.stamp.to_sec()
                if run.truth_t and st <= run.truth_t[-1]:
                    continue
                p = msg.pose.pose.position
                run.truth_t.append(st)
                run.truth.append((p.x, p.y, p.z))
            elif topic == "/ardrone_ekf/odometry":
                p = msg.pose.pose.position
                run.estimates.append((msg.header.stamp.to_sec(), p.x, p.y, p.z))
            elif topic == "/autopilot/status":
                m = TARGET.search(msg.data)
                if m:
                    run.status.append((t.to_sec(), int(m.group(1)), int(m.group(2))))
            elif topic == "/localizer/pose":
                p = msg.pose.pose.position
                run.fixes.append((msg.header.stamp.to_sec(), p.x, p.y))
            else:
                run.results.append((msg.header.stamp.to_sec(), bool(msg.success), bool(msg.relocalized),
                                    bool(msg.lost)))
    if not run.truth_t or not run.estimates:
        raise ValueError("%s holds no ground truth or no EKF odometry" % bag_path)
    return run


def round_figures(run, rounds, min_altitude=0.3):
    """Per round: RMS / max horizontal error, RMS of x, y, z, frames and the localized fraction, and the
    localizer's fixes against the truth (fix_rms_xy_m, fix_median_xy_m, fix_mean_x_m / _y_m: their bias;
    NaN without fixes)."""
    bounds = run.round_bounds(rounds)

    def round_of(t):
        return min(rounds - 1, max(0, bisect.bisect_right(bounds, t) - 1))

    per = [{"ex": [], "ey": [], "ez": [], "exy": [], "fixes": 0, "frames": 0, "fx": [], "fy": [], "fxy": []}
           for _ in range(rounds)]
    for t, ex, ey in run.fix_errors(min_altitude):
        r = per[round_of(t)]
        r["fx"].append(ex)
        r["fy"].append(ey)
        r["fxy"].append(math.hypot(ex, ey))
    for t, ex, ey, ez in run.errors(min_altitude):
        r = per[round_of(t)]
        r["ex"].append(ex)
        r["ey"].append(ey)
        r["ez"].append(ez)
        r["exy"].append(math.hypot(ex, ey))
    for t, success, _, _ in run.results:
        r = per[round_of(t)]
        r["frames"] += 1
        r["fixes"] += 1 if success else 0
    figures = []
    for n, r in enumerate(per, start=1):
        figures.append({
            "round": n,
            "samples": len(r["exy"]),
            "rms_xy_m": rms(r["exy"]),
            "max_xy_m": max(r["exy"]) if r["exy"] else float("nan"),
            "rms_x_m": rms(r["ex"]),
            "rms_y_m": rms(r["ey"]),
            "rms_z_m": rms(r["ez"]),
            "frames": r["frames"],
            "localized_fraction": r["fixes"] / float(r["frames"]) if r["frames"] else 0.0,
            "fix_rms_xy_m": rms(r["fxy"]),
            "fix_median_xy_m": median(r["fxy"]),
            "fix_mean_x_m": mean(r["fx"]),
            "fix_mean_y_m": mean(r["fy"]),
        })
    return figures


def pipeline_of(results_dir):
    """The pipeline section of results_dir/run_summary.json (see run_supervisor), or None if absent."""
    path = os.path.join(results_dir, "run_summary.json")
    if not os.path.exists(path):
        return None
    with open(path) as fh:
        return json.load(fh).get("pipeline")


def pipeline_verdict(pipeline):
    """(clean, message): whether a run's figures may be quoted."""
    if pipeline is None:
        return False, "no run_summary.json with a pipeline section: frames dropped unknown"
    if pipeline.get("reporting_nodes", 0) == 0:
        return False, "no pipeline node reported frames_dropped / frames_late: unknown"
    if not pipeline.get("clean", False):
        worst = ", ".join("%s: %s" % (name, values) for name, values in sorted(pipeline.get("nodes", {}).items())
                          if any(values.values()))
        return False, "the pipeline dropped %d and was late on %d frames and lost %d sensor messages (%s)" % (
            pipeline.get("frames_dropped", 0), pipeline.get("frames_late", 0), pipeline.get("messages_dropped", 0),
            worst)
    return True, "no frame dropped or late (%d nodes reporting)" % pipeline["reporting_nodes"]


def merge_json(path, label, entry):
    """Merges entry under label into the JSON file at path (other labels kept; temp file + rename)."""
    data = {}
    if os.path.exists(path):
        with open(path) as fh:
            data = json.load(fh)
    data[label] = entry
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=".metrics")
    with os.fdopen(fd, "w") as fh:
        json.dump(data, fh, indent=2, allow_nan=True)
    os.replace(tmp, path)
