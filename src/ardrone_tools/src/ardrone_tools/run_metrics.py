"""Error of a run's estimates against its ground truth, from the run's bag: the EKF's odometry
(/ardrone_ekf/odometry) and the localizer's fixes (/localizer/pose) against /ground_truth/odometry,
the truth interpolated linearly (position) and along the shorter arc (yaw) at each estimate's
header stamp. Estimates outside the truth's time span are not counted. Used by bag.launch's player
for RESULTS/metrics.json and by the suite's tests to compare a live run with its replay."""
import json
import math
import os

import numpy as np
import rosbag

TRUTH = "/ground_truth/odometry"
ESTIMATES = {"ekf": "/ardrone_ekf/odometry", "localizer": "/localizer/pose"}


def _yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def _track(bag, topic):
    t, xyz, yaw = [], [], []
    for _, msg, _ in bag.read_messages(topics=[topic]):
        p = msg.pose.pose
        t.append(msg.header.stamp.to_sec())
        xyz.append((p.position.x, p.position.y, p.position.z))
        yaw.append(_yaw(p.orientation))
    order = np.argsort(np.asarray(t), kind="stable")
    return np.asarray(t)[order], np.asarray(xyz).reshape(-1, 3)[order], np.asarray(yaw)[order]


def _stats(err):
    a = np.abs(err)
    return {"rms": float(np.sqrt(np.mean(a * a))), "mean": float(np.mean(a)), "p95": float(np.percentile(a, 95)),
            "max": float(np.max(a)), "final": float(a[-1])}


def compare(truth, estimate):
    """Errors of `estimate` against `truth`, both (t, xyz, yaw) arrays; None without overlap."""
    tt, txyz, tyaw = truth
    et, exyz, eyaw = estimate
    inside = (et >= tt[0]) & (et <= tt[-1])
    if len(tt) < 2 or not np.any(inside):
        return None
    et, exyz, eyaw = et[inside], exyz[inside], eyaw[inside]
    ref = np.stack([np.interp(et, tt, txyz[:, i]) for i in range(3)], axis=1)
    unwrapped = np.unwrap(tyaw)
    ref_yaw = np.interp(et, tt, unwrapped)
    dyaw = np.angle(np.exp(1j * (eyaw - ref_yaw)))
    d = exyz - ref
    xy = np.hypot(d[:, 0], d[:, 1])
    out = {"samples": int(len(et)), "duration_s": float(et[-1] - et[0])}
    for name, err in (("xy_m", xy), ("z_m", d[:, 2]), ("yaw_rad", dyaw)):
        for stat, value in _stats(err).items():
            out["%s_%s" % (name, stat)] = round(value, 6)
    return out


def bag_metrics(path):
    """Metrics dict of the run bag at `path`: `truth` (bool), and per estimate present ("ekf",
    "localizer") its error statistics (xy_m_rms, xy_m_p95, ..., z_m_*, yaw_rad_*, samples,
    duration_s), plus message counts."""
    with rosbag.Bag(path, "r") as bag:
        counts = {t: i.message_count for t, i in bag.get_type_and_topic_info().topics.items()}
        result = {"bag": path, "truth": counts.get(TRUTH, 0) > 1,
                  "counts": {t: counts.get(t, 0) for t in [TRUTH] + list(ESTIMATES.values())}}
        if not result["truth"]:
            return result
        truth = _track(bag, TRUTH)
        for name, topic in ESTIMATES.items():
            if counts.get(topic, 0) > 0:
                m = compare(truth, _track(bag, topic))
                if m is not None:
                    result[name] = m
    return result


def write_json(data, path):
    """Atomic write (temp file + rename)."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(data, fh, indent=2, sort_keys=True)
    os.replace(tmp, path)
