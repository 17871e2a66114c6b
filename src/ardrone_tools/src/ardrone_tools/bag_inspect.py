"""Looks at a bag before bag.launch plays it: is it readable, which driver recorded it (this suite's
or ardrone_autonomy, told apart by the message types), does it hold what the stack needs, are its
messages in order. Returns a report; the player refuses the bag when `errors` is not empty, so a
bad bag is turned away with a clear message before anything runs or is written."""
import os
import struct

import rosbag

from ardrone_tools.autonomy_bridge import AUTONOMY_NAVDATA, DROPPED_TOPICS, INPUT_TYPES

# This suite's recorded topics that bag.launch plays (sensors, mounts, truth, commands), by type.
SUITE_TYPES = {
    "/ardrone/navdata": "ardrone_msgs/Navdata",
    "/ardrone/imu": "sensor_msgs/Imu",
    "/ardrone/velocity": "geometry_msgs/TwistWithCovarianceStamped",
    "/ardrone/sonar": "sensor_msgs/Range",
    "/ardrone/mag": "sensor_msgs/MagneticField",
    "/ardrone/bottom/image_raw": "sensor_msgs/Image",
    "/ardrone/bottom/camera_info": "sensor_msgs/CameraInfo",
    "/tf_static": "tf2_msgs/TFMessage",
    "/ground_truth/odometry": "nav_msgs/Odometry",
    "/cmd_vel": "geometry_msgs/Twist",
    "/ardrone/takeoff": "std_msgs/Empty",
    "/ardrone/land": "std_msgs/Empty",
    "/ardrone/reset": "std_msgs/Empty",
    # A converted ardrone_autonomy bag's onboard dead reckoning (for comparison; nothing uses it).
    "/ardrone_autonomy/odometry": "nav_msgs/Odometry",
}
SUITE_REQUIRED = ("/ardrone/imu", "/ardrone/velocity")
AUTONOMY_REQUIRED = ("/ardrone/navdata",)
# Estimates a run recorded; the stack recomputes them, so they are never played back.
ESTIMATES = ("/ardrone_ekf/odometry", "/ardrone_ekf/surface_height", "/localizer/pose", "/localizer/result",
             "/localizer/matches", "/visual_map/frame_features", "/visual_map/feature_cells")
TRUTH_TOPIC = "/ground_truth/odometry"
# Header stamps are checked on these (small) topics; images share camera_info's stamps.
ORDER_CHECKED = ("/ardrone/navdata", "/ardrone/imu", "/ardrone/velocity", "/ardrone/sonar",
                 "/ardrone/bottom/camera_info", TRUTH_TOPIC)
FORMATS = ("auto", "suite", "ardrone_autonomy")


def _header_stamp(raw):
    """Stamp (s) of a serialized message that starts with a std_msgs/Header (seq, secs, nsecs)."""
    _, secs, nsecs = struct.unpack_from("<III", raw)
    return secs + nsecs * 1e-9


def inspect_bag(path, fmt="auto", autonomy_prefix="/ardrone_autonomy/input", allow_out_of_order=False):
    """Report on the bag at `path` (dict): ok, errors, warnings, format, play_topics (the topics
    rosbag play publishes), remaps (for ardrone_autonomy bags: each topic onto autonomy_prefix + it,
    where the bridge listens), out_of_order (per topic: count, largest step back; an error unless
    allow_out_of_order), has_images, has_truth, start, duration_s, counts."""
    r = {"bag": path, "ok": False, "errors": [], "warnings": [], "format": None, "play_topics": [], "remaps": [],
         "has_images": False, "has_truth": False, "start": 0.0, "duration_s": 0.0, "counts": {},
         "out_of_order": {}}
    if fmt not in FORMATS:
        r["errors"].append("format must be one of %s, got %r" % (", ".join(FORMATS), fmt))
        return r
    if not path:
        r["errors"].append("no bag given (bag:=FILE)")
        return r
    if not os.path.exists(path):
        hint = " (%s.active exists: the recording was not closed; `rosbag reindex` it)" % path \
            if os.path.exists(path + ".active") else ""
        r["errors"].append("%s does not exist%s" % (path, hint))
        return r
    try:
        bag = rosbag.Bag(path, "r")
    except rosbag.ROSBagUnindexedException:
        r["errors"].append("%s has no index: it is truncated or its recorder did not close it. "
                           "`rosbag reindex` a copy of it, then play the copy" % path)
        return r
    except (rosbag.ROSBagException, OSError, ValueError, struct.error) as e:
        r["errors"].append("%s cannot be read as a bag: %s" % (path, e))
        return r
    with bag:
        info = bag.get_type_and_topic_info()
        types = {t: i.msg_type for t, i in info.topics.items()}
        r["counts"] = {t: i.message_count for t, i in info.topics.items()}
        if not types or sum(r["counts"].values()) == 0:
            r["errors"].append("%s holds no messages" % path)
            return r
        r["start"] = bag.get_start_time()
        r["duration_s"] = bag.get_end_time() - r["start"]
        detected = "ardrone_autonomy" if AUTONOMY_NAVDATA in types.values() else (
            "suite" if any(types.get(t) == SUITE_TYPES[t] for t in SUITE_REQUIRED) else None)
        r["format"] = detected if fmt == "auto" else fmt
        listing = ", ".join("%s [%s]" % kv for kv in sorted(types.items()))
        if r["format"] is None:
            r["errors"].append("%s holds neither this suite's sensor topics (%s) nor ardrone_autonomy's (%s on "
                               "/ardrone/navdata); it holds: %s" %
                               (path, ", ".join(SUITE_REQUIRED), AUTONOMY_NAVDATA, listing))
            return r
        if fmt != "auto" and detected is not None and detected != fmt:
            r["errors"].append("format:=%s, but %s looks like a%s %s bag (its types: %s)" %
                               (fmt, path, "n" if detected[0] == "a" else "", detected, listing))
            return r
        expected = SUITE_TYPES if r["format"] == "suite" else INPUT_TYPES
        required = SUITE_REQUIRED if r["format"] == "suite" else AUTONOMY_REQUIRED
        for topic in required:
            if topic not in types:
                r["errors"].append("%s has no %s (%s), which the EKF needs; it holds: %s" %
                                   (path, topic, expected[topic], listing))
        for topic, kind in sorted(types.items()):
            want = expected.get(topic, SUITE_TYPES.get(topic) if topic == TRUTH_TOPIC else None)
            if want is not None and kind != want:
                r["errors"].append("%s in %s is %s, expected %s" % (topic, path, kind, want))
        if r["errors"]:
            return r
        play = [t for t in types if t in expected or t == TRUTH_TOPIC]
        r["play_topics"] = sorted(play)
        if r["format"] == "ardrone_autonomy":
            r["remaps"] = ["%s:=%s%s" % (t, autonomy_prefix, t) for t in r["play_topics"] if t in INPUT_TYPES]
        not_played = sorted(t for t in types if t not in play)
        recomputed = [t for t in not_played if t in ESTIMATES]
        left = [t for t in not_played if t not in ESTIMATES and t not in DROPPED_TOPICS]
        if recomputed:
            r["warnings"].append("not played, the stack recomputes them: %s" % ", ".join(recomputed))
        if left:
            r["warnings"].append("not played, not used by the stack: %s" % ", ".join(left))
        if r["format"] == "ardrone_autonomy" and "/ardrone/imu" not in types:
            r["warnings"].append("%s has no /ardrone/imu: the Imu is built from /ardrone/navdata (attitude and "
                                 "accelerations; no gyro rates, so the EKF lags the onboard yaw in turns)" % path)
        r["has_images"] = r["counts"].get("/ardrone/bottom/image_raw", 0) > 0
        r["has_truth"] = r["counts"].get(TRUTH_TOPIC, 0) > 0
        if not r["has_images"]:
            r["warnings"].append("%s has no bottom camera images (/ardrone/bottom/image_raw): no map can be built "
                                 "and nothing localized; the EKF runs on navdata alone" % path)
        if r["has_images"] and "/ardrone/bottom/camera_info" not in types:
            r["warnings"].append("%s has images but no /ardrone/bottom/camera_info: mapping needs the calibration"
                                 % path)
        checked = [t for t in ORDER_CHECKED if t in types]
        last, back = {}, {}
        try:
            for topic, raw, _ in bag.read_messages(topics=checked, raw=True):
                stamp = _header_stamp(raw[1])
                if topic in last and stamp < last[topic]:
                    n, worst = back.get(topic, (0, 0.0))
                    back[topic] = (n + 1, max(worst, last[topic] - stamp))
                else:
                    last[topic] = stamp
        except (rosbag.ROSBagException, OSError, ValueError, struct.error) as e:
            r["errors"].append("%s is damaged: reading it failed (%s)" % (path, e))
            return r
        r["out_of_order"] = {t: {"count": n, "largest_step_back_s": round(w, 6)} for t, (n, w) in back.items()}
        for topic, (n, worst) in sorted(back.items()):
            message = ("%s: %d messages on %s are stamped earlier than one before them (largest step back %.3f s): "
                       "out of order; the EKF would refuse or reset on them. Re-stamp or reorder the bag, or pass "
                       "allow_out_of_order:=true to play it anyway" % (path, n, topic, worst))
            (r["warnings"] if allow_out_of_order else r["errors"]).append(message)
    r["ok"] = not r["errors"]
    return r
