"""bag.launch's player and supervisor: checks the bag (ardrone_tools.bag_inspect), records the
run's results, plays the bag with `rosbag play --clock` once the stack listens, then saves the map,
closes the results bag, writes RESULTS/metrics.json and exits; started with required="true", its
exit ends the launch (the run supervisor's pattern).

A bad bag (missing, unreadable, truncated, unknown topics, wrong types, messages out of order) is
refused before anything plays, with one clear message; nothing is written then except
RESULTS/bag_summary.json, and RESULTS/map and RESULTS/metrics.json of an earlier run stay as they
were. The map is saved only after a complete playback, into RESULTS/.map.partial, and renamed onto
RESULTS/map only once the save succeeded: a failed or interrupted run never leaves a partial map
over a good one.

Private parameters (all checked; unknown ones are warned about):
  ~bag (str)               bag file to play (required)
  ~format (str)            auto | suite | ardrone_autonomy (auto: from the bag's message types)
  ~rate (float)            playback rate (rosbag play -r)
  ~start (float)           seconds into the bag to start at (rosbag play -s)
  ~results (str)           output directory: run.bag, metrics.json, bag_summary.json, map/
  ~record_topics (list)    topics recorded into RESULTS/run.bag
  ~ready_topics (list)     play starts once each has a subscriber other than the recorder
  ~ready_timeout_s (float) wall seconds to wait for them before playing anyway
  ~linger_s (float)        wall seconds to let the stack finish after the last message
  ~mapping (bool)          save the map through ~save_service after playback
  ~save_service (str)      the map save service (a request with one string field: the directory)
  ~allow_out_of_order (bool) play a bag whose stamps go backwards (the EKF drops or resets)
  ~autonomy_prefix (str)   where ardrone_autonomy topics are remapped for the bridge
  ~compression (str)       none | lz4 | bz2 for RESULTS/run.bag
  ~pose_from_truth (bool)  when the bag has ground truth, start the EKF at the true pose of the
                           first truth message at or after ~start (through ~set_pose_service)
  ~set_pose_service (str)  the EKF's set_pose service (ardrone_msgs/SetPose)
  ~advertise_delay_s (float) wall seconds between rosbag play's advertising and its first message
  ~bridge_mode (str)       ardrone_autonomy bags: convert (into RESULTS/.input_suite.bag first, then
                           play that: nothing dropped however loaded the machine) or live (play it
                           remapped under ~autonomy_prefix for the autonomy_bridge node)
  ~bridge (dict)           the bridge's parameters (config/autonomy_bridge.yaml's `bridge`)
  ~frames_file (str)       sensor mounts written to the converted bag's /tf_static
  ~keep_converted (bool)   keep RESULTS/.input_suite.bag after the run
  ~rate_control_topic (str) rosbag play waits whenever this topic (the EKF's output) lags the bag by
                           more than ~rate_control_max_delay_s: a loaded machine slows the replay
                           down instead of dropping the stack's input ('' = no such control)
  ~delivery_checks (list)  [played topic, diagnostics status name] pairs: after playback, each status's
                           "received" count must reach the number of messages the bag played on
                           its topic; what is short (messages a subscriber never got, e.g. at the
                           start before its connection was up, where seq gaps cannot show) is
                           counted into the summary's pipeline messages_dropped ([] = no check)
  ~delivery_timeout_s (float) wall seconds to wait for those counts after playback
"""
import os
import shutil
import signal
import subprocess
import threading
import time

import genpy
import rosbag
import rosgraph
import rospy
import rosservice
from ardrone_msgs.srv import SetPose, SetPoseRequest
from rosgraph_msgs.msg import Clock
from roslib.packages import find_node

from ardrone_tools.autonomy_io import convert_bag
from ardrone_tools.bag_check import bag_state
from ardrone_tools.bag_inspect import TRUTH_TOPIC, inspect_bag
from ardrone_tools.run_metrics import bag_metrics, write_json
from ardrone_tools.run_supervisor import PipelineMonitor

PARAMS = {
    "bag": (str, ""),
    "format": (str, "auto"),
    "rate": (float, 1.0),
    "start": (float, 0.0),
    "results": (str, ""),
    "record_topics": (list, []),
    "ready_topics": (list, []),
    "ready_timeout_s": (float, 30.0),
    "linger_s": (float, 2.0),
    "mapping": (bool, False),
    "save_service": (str, "/visual_map/save"),
    "allow_out_of_order": (bool, False),
    "autonomy_prefix": (str, "/ardrone_autonomy/input"),
    "compression": (str, "lz4"),
    "pose_from_truth": (bool, True),
    "advertise_delay_s": (float, 1.5),
    "bridge_mode": (str, "convert"),
    "bridge": (dict, {}),
    "frames_file": (str, ""),
    "keep_converted": (bool, False),
    "rate_control_topic": (str, ""),
    "rate_control_max_delay_s": (float, 0.5),
    "set_pose_service": (str, "/ardrone_ekf/set_pose"),
    "delivery_checks": (list, []),
    "delivery_timeout_s": (float, 10.0),
}


def read_params():
    values = {}
    for name, (kind, default) in PARAMS.items():
        value = rospy.get_param("~" + name, default)
        if kind is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, kind) or (kind is not bool and isinstance(value, bool)):
            raise ValueError("parameter ~%s must be a %s, got %r" % (name, kind.__name__, value))
        values[name] = value
    if not values["results"]:
        raise ValueError("parameter ~results (the output directory) is required")
    if values["rate"] <= 0.0 or values["start"] < 0.0:
        raise ValueError("rate must be > 0 and start >= 0 (got rate %r, start %r)" % (values["rate"], values["start"]))
    if values["bridge_mode"] not in ("convert", "live"):
        raise ValueError("parameter ~bridge_mode must be convert or live, got %r" % values["bridge_mode"])
    if not all(isinstance(c, list) and len(c) == 2 and all(isinstance(x, str) for x in c)
               for c in values["delivery_checks"]):
        raise ValueError("parameter ~delivery_checks must be a list of [topic, status name] pairs, got %r"
                         % (values["delivery_checks"],))
    if values["compression"] not in ("none", "lz4", "bz2"):
        raise ValueError("parameter ~compression must be none, lz4 or bz2")
    ns = rospy.get_name() + "/"
    for key in rospy.get_param_names():
        if key.startswith(ns) and key[len(ns):].split("/")[0] not in PARAMS:
            rospy.logwarn("bag_player: unknown parameter %s is ignored", key)
    return values


def save_map(service, directory, timeout_s=5.0, call_timeout_s=120.0):
    """Calls the map save service with `directory`; returns (ok, message), ok None when the
    service does not exist (no mapping node runs). A call that has not returned after
    call_timeout_s (wall) counts as failed."""
    try:
        rospy.wait_for_service(service, timeout=timeout_s)
        cls = rosservice.get_service_class_by_name(service)
    except (rospy.ROSException, rosservice.ROSServiceException) as e:
        return None, "%s is not available (%s): no mapping node runs" % (service, e)
    req = cls._request_class()
    strings = [s for s, kind in zip(req.__slots__, req._slot_types) if kind == "string"]
    if len(strings) != 1:
        return False, "%s's request has %d string fields; expected one (the directory)" % (service, len(strings))
    setattr(req, strings[0], directory)
    result = {}

    def call():
        try:
            result["resp"] = rospy.ServiceProxy(service, cls)(req)
        except (rospy.ServiceException, rospy.ROSInterruptException) as e:
            result["error"] = e
    caller = threading.Thread(target=call, daemon=True)
    caller.start()
    caller.join(call_timeout_s)
    if caller.is_alive():
        return False, "%s did not answer within %.0f s" % (service, call_timeout_s)
    if "error" in result:
        return False, "%s failed: %s" % (service, result["error"])
    resp = result["resp"]
    ok = getattr(resp, "success", True)
    return bool(ok), getattr(resp, "message", "") or ("saved" if ok else "refused")


def publish_map(partial, final):
    """Swaps a complete map directory into place: the old one is kept until the new one is in."""
    old = final + ".old"
    if os.path.exists(old):
        shutil.rmtree(old)
    if os.path.exists(final):
        os.rename(final, old)
    os.rename(partial, final)
    if os.path.exists(old):
        shutil.rmtree(old)


def first_truth(path, start_offset_s):
    """The first ground-truth Odometry at or after `start_offset_s` into the bag, or None."""
    with rosbag.Bag(path, "r") as bag:
        begin = genpy.Time.from_sec(bag.get_start_time() + start_offset_s)
        for _, msg, _ in bag.read_messages(topics=[TRUTH_TOPIC], start_time=begin):
            return msg
    return None


def set_pose_from_truth(service, truth, timeout_s):
    """Starts the EKF at the truth's pose, at the truth's stamp; returns (ok, message)."""
    try:
        rospy.wait_for_service(service, timeout=timeout_s)
        req = SetPoseRequest()
        req.pose.header = truth.header
        req.pose.header.frame_id = "map"
        req.pose.pose.pose = truth.pose.pose
        resp = rospy.ServiceProxy(service, SetPose)(req)
    except (rospy.ROSException, rospy.ServiceException) as e:
        return False, "%s: %s" % (service, e)
    return resp.success, resp.message


def played_counts(path, topics, start_offset_s):
    """How many messages rosbag play -s start_offset_s publishes on each of `topics`."""
    counts = dict.fromkeys(topics, 0)
    with rosbag.Bag(path) as bag:
        start = genpy.Time.from_sec(bag.get_start_time() + start_offset_s)
        for topic, _, _ in bag.read_messages(topics=list(topics), start_time=start, raw=True):
            counts[topic] += 1
    return counts


def delivery_shortfall(played, received):
    """{topic: {played, received, missing}} and the total missing, from the bag's counts and the
    subscribers' (None: the status never reported; counted as all missing)."""
    out, total = {}, 0
    for topic, n in sorted(played.items()):
        got = received.get(topic)
        missing = n if got is None else max(0, n - got)
        out[topic] = {"played": n, "received": got, "missing": missing}
        total += missing
    return out, total


class ClockKeeper(object):
    """Keeps /clock running at wall rate after rosbag play has ended, so that nodes waiting on
    timeouts in simulated time (a tf lookup with a timeout, a timer) finish their work and serve
    the map save instead of waiting for a clock that stopped with the bag."""

    def __init__(self):
        self.stop = threading.Event()
        self.pub = rospy.Publisher("/clock", Clock, queue_size=10)
        self.thread = threading.Thread(target=self.run, daemon=True)

    def run(self):
        start_sim, start_wall = rospy.get_rostime(), time.time()
        while not self.stop.is_set():
            self.pub.publish(Clock(clock=start_sim + rospy.Duration.from_sec(time.time() - start_wall)))
            self.stop.wait(0.01)

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *_):
        self.stop.set()
        self.thread.join(1.0)


class BagPlayer(object):
    def __init__(self, params):
        self.p = params
        self.results = os.path.abspath(params["results"])
        self.summary = {"bag": params["bag"], "outcome": "refused"}
        self.recorder = None
        self.player = None
        self.play_path = params["bag"]
        self.converted = None
        self.master = rosgraph.Master(rospy.get_name())
        self.recorder_name = rospy.get_namespace().rstrip("/") + "/" + rospy.get_name().split("/")[-1] + "_recorder"
        # What the replayed stack lost (frames dropped, sensor messages missing), as in run_summary.json.
        self.pipeline = PipelineMonitor("/diagnostics")

    def write_summary(self):
        write_json(self.summary, os.path.join(self.results, "bag_summary.json"))

    def subscribers(self):
        try:
            _, subscribers, _ = self.master.getSystemState()
        except (rosgraph.MasterError, OSError):
            return {}
        return {topic: nodes for topic, nodes in subscribers}

    def wait_for(self, topics, what):
        deadline = time.time() + self.p["ready_timeout_s"]
        while not rospy.is_shutdown() and time.time() < deadline:
            subs = self.subscribers()
            if all(any(n != self.recorder_name for n in subs.get(t, [])) for t in topics):
                return True
            time.sleep(0.1)
        rospy.logwarn("bag_player: no %s on %s after %.0f s; going on", what, ", ".join(topics),
                      self.p["ready_timeout_s"])
        return False

    def start_recorder(self):
        found = find_node("rosbag", "record")
        if not found:
            raise RuntimeError("cannot find rosbag's record executable")
        cmd = [found[0], "-O", os.path.join(self.results, "run.bag"),
               "__name:=" + self.recorder_name.split("/")[-1]] + self.p["record_topics"]
        if self.p["compression"] != "none":
            cmd.insert(1, "--" + self.p["compression"])
        self.recorder = subprocess.Popen(cmd, start_new_session=True)
        deadline = time.time() + self.p["ready_timeout_s"]
        while time.time() < deadline and not rospy.is_shutdown():
            subs = self.subscribers()
            if all(self.recorder_name in subs.get(t, []) for t in self.p["record_topics"]):
                return
            if self.recorder.poll() is not None:
                raise RuntimeError("rosbag record exited early with code %d" % self.recorder.returncode)
            time.sleep(0.1)

    def stop(self, proc):
        if proc is None or proc.poll() is not None:
            return
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=60.0)
        except subprocess.TimeoutExpired:
            proc.terminate()
            proc.wait(timeout=10.0)

    def play(self, report):
        found = find_node("rosbag", "play")
        if not found:
            raise RuntimeError("cannot find rosbag's play executable")
        # -d: rosbag play advertises every topic, then waits this long (wall) before the first
        # message, so that the stack's subscribers are connected and nothing is lost at the start.
        cmd = [found[0], "--clock", "-q", "-d", repr(self.p["advertise_delay_s"]), "-r", repr(self.p["rate"]),
               "-s", repr(self.p["start"])]
        if self.p["rate_control_topic"]:
            cmd += ["--rate-control-topic", self.p["rate_control_topic"],
                    "--rate-control-max-delay", repr(self.p["rate_control_max_delay_s"])]
        cmd += [os.path.abspath(self.play_path), "--topics"] + report["play_topics"] + report["remaps"]
        rospy.loginfo("bag_player: playing %s (%s format, %.1f s from %.1f s, rate %g)", self.p["bag"],
                      report["format"], max(0.0, report["duration_s"] - self.p["start"]), self.p["start"],
                      self.p["rate"])
        started = time.time()
        self.player = subprocess.Popen(cmd, start_new_session=True)
        while self.player.poll() is None:
            if rospy.is_shutdown():
                self.stop(self.player)
                return "interrupted"
            time.sleep(0.1)
        self.summary["play_wall_s"] = round(time.time() - started, 3)
        if self.player.returncode != 0:
            rospy.logerr("bag_player: rosbag play exited with code %d: the bag could not be played to its end",
                         self.player.returncode)
            return "play_failed"
        return "played"

    def convert(self, report):
        """Converts the ardrone_autonomy bag into this suite's topics before playing; returns the
        converted bag's report, or None (refused, logged) when it cannot be converted."""
        self.converted = os.path.join(self.results, ".input_suite.bag")
        rospy.loginfo("bag_player: converting the ardrone_autonomy bag into this suite's topics (%s)",
                      self.converted)
        started = time.time()
        last = [0.0]

        def progress(done, total):
            if time.time() - last[0] > 5.0:
                last[0] = time.time()
                rospy.loginfo("bag_player: converted %d of %d messages", done, total)
        try:
            summary = convert_bag(self.p["bag"], self.converted, self.p["bridge"],
                                  self.p["frames_file"] or None, "none", progress)
        except ValueError as e:
            rospy.logerr("bag_player: refused: %s", e)
            self.summary["errors"] = self.summary.get("errors", []) + [str(e)]
            return None
        for problem in summary["dropped"]:
            rospy.logwarn("bag_player: bridge dropped %s", problem)
        self.summary["conversion"] = dict(summary, wall_s=round(time.time() - started, 3))
        rospy.loginfo("bag_player: converted in %.1f s (navdata packets: %s)", time.time() - started,
                      summary["navdata_packets"])
        converted = inspect_bag(self.converted, "suite", allow_out_of_order=True)
        if not converted["ok"]:
            for e in converted["errors"]:
                rospy.logerr("bag_player: refused after conversion: %s", e)
            self.summary["errors"] = self.summary.get("errors", []) + converted["errors"]
            return None
        self.play_path = self.converted
        return converted

    def check_delivery(self, report):
        """Did the stack get every message played on the checked topics? Counts the shortfall into
        the pipeline section (as messages_dropped) and the summary's "delivery"."""
        statuses = dict(self.p["delivery_checks"])
        if not statuses:
            return
        if report["remaps"]:
            rospy.loginfo("bag_player: delivery not checked (the live bridge publishes the stack's input)")
            return
        played = played_counts(self.play_path, [t for t in statuses if t in report["play_topics"]],
                               self.p["start"])
        deadline = time.time() + self.p["delivery_timeout_s"]
        while True:
            received = {t: self.pipeline.received.get(statuses[t]) for t in played}
            detail, missing = delivery_shortfall(played, received)
            if missing == 0 or time.time() > deadline or rospy.is_shutdown():
                break
            time.sleep(0.2)
        self.summary["delivery"] = detail
        self.pipeline.reports["bag_player: delivery"] = {"messages_dropped": missing}
        if missing:
            rospy.logwarn("bag_player: %d played messages never reached their subscriber: %s", missing,
                          ", ".join("%s %s of %d" % (t, d["received"], d["played"]) for t, d in detail.items()
                                    if d["missing"]))

    def finish(self, report):
        """After a complete playback: lets the stack finish, saves the map; returns the outcome."""
        time.sleep(self.p["linger_s"])
        self.check_delivery(report)
        outcome = "success"
        if self.p["mapping"] and report["has_images"]:
            partial = os.path.join(self.results, ".map.partial")
            if os.path.exists(partial):
                shutil.rmtree(partial)
            ok, message = save_map(self.p["save_service"], partial)
            if ok is None:
                rospy.logwarn("bag_player: no map saved: %s", message)
            elif ok and os.path.isdir(partial):
                publish_map(partial, os.path.join(self.results, "map"))
                rospy.loginfo("bag_player: map saved to %s", os.path.join(self.results, "map"))
            else:
                outcome = "map_not_saved"
                rospy.logerr("bag_player: the map was not saved: %s", message)
                shutil.rmtree(partial, ignore_errors=True)
        return outcome

    def run(self):
        os.makedirs(self.results, exist_ok=True)
        report = inspect_bag(self.p["bag"], self.p["format"], self.p["autonomy_prefix"],
                             self.p["allow_out_of_order"])
        self.summary.update({k: report[k] for k in ("format", "errors", "warnings", "has_images", "has_truth",
                                                    "duration_s", "counts", "out_of_order")})
        for w in report["warnings"]:
            rospy.logwarn("bag_player: %s", w)
        if not report["ok"]:
            for e in report["errors"]:
                rospy.logerr("bag_player: refused: %s", e)
            self.write_summary()
            return False
        if report["format"] == "ardrone_autonomy" and self.p["bridge_mode"] == "convert":
            converted = self.convert(report)
            if converted is None:
                self.write_summary()
                return False
            report = dict(report, play_topics=converted["play_topics"], remaps=[])
        if self.p["mapping"] and not report["has_images"]:
            rospy.logwarn("bag_player: mapping:=true but the bag has no bottom images: no map will be saved")
        outcome = "error"
        try:
            self.start_recorder()
            self.wait_for(self.p["ready_topics"], "subscriber")
            if self.p["pose_from_truth"] and report["has_truth"]:
                truth = first_truth(self.play_path, self.p["start"])
                if truth is not None:
                    ok, message = set_pose_from_truth(self.p["set_pose_service"], truth, self.p["ready_timeout_s"])
                    p = truth.pose.pose.position
                    (rospy.loginfo if ok else rospy.logwarn)(
                        "bag_player: EKF start pose from ground truth (%.3f, %.3f, %.3f): %s", p.x, p.y, p.z, message)
            outcome = self.play(report)
            if outcome == "played":
                with ClockKeeper():
                    outcome = self.finish(report)
        except (RuntimeError, OSError) as e:
            rospy.logerr("bag_player: %s", e)
        finally:
            self.stop(self.player)
            self.stop(self.recorder)
        if self.converted and not self.p["keep_converted"] and os.path.exists(self.converted):
            os.remove(self.converted)
        run_bag = os.path.join(self.results, "run.bag")
        bag_ok, bag_message, counts = bag_state(run_bag)
        self.summary.update({"outcome": outcome, "run_bag_ok": bag_ok, "run_bag": bag_message,
                             "recorded": counts, "pipeline": self.pipeline.section()})
        if outcome in ("success", "map_not_saved") and bag_ok:
            metrics = bag_metrics(run_bag)
            metrics.update({"source_bag": os.path.abspath(self.p["bag"]), "format": report["format"],
                            "rate": self.p["rate"], "start_s": self.p["start"]})
            write_json(metrics, os.path.join(self.results, "metrics.json"))
            if "ekf" in metrics:
                e = metrics["ekf"]
                rospy.loginfo("bag_player: EKF against ground truth over %.1f s: xy RMS %.3f m, max %.3f m; "
                              "z RMS %.3f m; yaw RMS %.4f rad", e["duration_s"], e["xy_m_rms"], e["xy_m_max"],
                              e["z_m_rms"], e["yaw_rad_rms"])
            else:
                rospy.loginfo("bag_player: no ground truth in the bag: metrics.json holds message counts only")
        self.write_summary()
        rospy.loginfo("bag_player: %s; results in %s", outcome, self.results)
        return outcome == "success" and bag_ok


def main():
    rospy.init_node("bag_player")
    try:
        params = read_params()
    except ValueError as e:
        rospy.logfatal("bag_player: %s", e)
        return 2
    return 0 if BagPlayer(params).run() else 1
