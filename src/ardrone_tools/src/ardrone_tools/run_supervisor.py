"""Ends an experiment launch cleanly: records a bag with `rosbag record`, lets the autopilot take
off once the recorder listens, waits for the autopilot's done signal, stops the recorder with
SIGINT so that the bag is closed (no .bag.active), writes a run summary, then exits. Started with
required="true", its exit ends the launch.

Private parameters (all checked; unknown ones are warned about):
  ~bag (str)              bag file to write ('' = do not record)
  ~topics (list of str)   topics to record
  ~extra_topics (list)    more topics to record (e.g. images, switched on by the launch)
  ~ready_topics (list)    the flight starts once the recorder is connected to a publisher of each
                          (its bus info, not only its registration at the master: on a loaded
                          machine the connections come up seconds later, and a flight started
                          earlier is recorded without its start); the summary's "recording" says
                          whether each was recorded from before the take-off
  ~ready_nodes (list)     and once each of these nodes (the EKF) is connected to every ready topic
                          it subscribes to: a filter that starts after the take-off starts "at rest"
                          on a moving drone, and is not the one its bag replays
  ~compression (str)      none | lz4 | bz2
  ~done_topic (str)       std_msgs/Bool, latched (true = flown as planned)
  ~start_topic (str)      std_msgs/Empty, latched, published when the recorder is ready
  ~watch_node (str)       stop (as a failure) when this node disappears ('' = no watch)
  ~linger_s (float)       wall seconds to keep recording after done
  ~timeout_s (float)      wall seconds for the whole run, 0 = no limit
  ~ready_timeout_s (float) wall seconds to wait for the recorder before starting anyway
  ~summary (str)          JSON file for the run summary ('' = none)
  ~diagnostics_topic (str) diagnostic_msgs/DiagnosticArray: every status carrying the pipeline's
                          keys frames_dropped / frames_late (the feature extractor, the mapper, the
                          localizer) or messages_dropped (the EKF: sensor messages missing from
                          their seq sequence) goes into the summary's "pipeline" section ('' = none)

The summary's "pipeline" section: per node the last frames_dropped, frames_late and
messages_dropped it reported, frames_dropped = the largest count of camera frames any node never
received, frames_late = the sum, messages_dropped = the sum, and clean = all three are 0. Figures
of a run that is not clean depend on how loaded the machine was; the experiment tools (localizer's
round_errors, localization_experiment) mark or refuse them.
"""
import json
import os
import signal
import subprocess
import time
from xmlrpc.client import ServerProxy

import rosbag
import rosgraph
import rospy
from diagnostic_msgs.msg import DiagnosticArray
from roslib.packages import find_node
from std_msgs.msg import Bool, Empty, String

from ardrone_tools.bag_check import bag_state

PARAMS = {
    "bag": (str, ""),
    "topics": (list, []),
    "extra_topics": (list, []),
    "ready_topics": (list, []),
    "ready_nodes": (list, []),
    "compression": (str, "lz4"),
    "done_topic": (str, "/autopilot/done"),
    "start_topic": (str, "/autopilot/start"),
    "status_topic": (str, "/autopilot/status"),
    "watch_node": (str, "/autopilot"),
    "linger_s": (float, 1.0),
    "timeout_s": (float, 0.0),
    "ready_timeout_s": (float, 30.0),
    "summary": (str, ""),
    "diagnostics_topic": (str, "/diagnostics"),
}

PIPELINE_KEYS = ("frames_dropped", "frames_late", "messages_dropped")


def pipeline_section(reports):
    """The summary's pipeline section from {status name: {key: int}} (see the module's doc)."""
    dropped = max([r.get("frames_dropped", 0) for r in reports.values()] or [0])
    late = sum(r.get("frames_late", 0) for r in reports.values())
    messages = sum(r.get("messages_dropped", 0) for r in reports.values())
    return {"nodes": reports, "frames_dropped": dropped, "frames_late": late, "messages_dropped": messages,
            "clean": dropped == 0 and late == 0 and messages == 0, "reporting_nodes": len(reports)}


class PipelineMonitor(object):
    """Collects the pipeline keys from a diagnostics topic: {status name: {key: int}}, the last
    values each status reported, and each status's last "received" count (the EKF's per input). Used
    by this supervisor and by bag_player."""

    def __init__(self, topic):
        self.reports = {}
        self.received = {}
        if topic:
            rospy.Subscriber(topic, DiagnosticArray, self.on_diagnostics, queue_size=20)

    def on_diagnostics(self, msg):
        for status in msg.status:
            values = {}
            for kv in status.values:
                if kv.key == "received":
                    try:
                        self.received[status.name] = int(float(kv.value))
                    except ValueError:
                        pass
                if kv.key in PIPELINE_KEYS:
                    try:
                        values[kv.key] = int(float(kv.value))
                    except ValueError:
                        rospy.logwarn_throttle(10.0, "pipeline: %s reports %s = %r, not a count",
                                               status.name, kv.key, kv.value)
            if values:
                self.reports[status.name] = values

    def section(self):
        return pipeline_section(dict(self.reports))


TAKEOFF_TOPIC = "/ardrone/takeoff"


def recording_start(bag_path, topics):
    """Whether the bag holds each of `topics` from the take-off on: {"takeoff_s", "first_s":
    {topic: stamp or None}, "late": [topics first recorded more than 1.5 of their periods after
    the take-off, or never], "complete"}. Without a recorded take-off (nothing flew, or it was
    missed) every topic is late."""
    first = {}
    with rosbag.Bag(bag_path) as bag:
        info = bag.get_type_and_topic_info().topics
        for topic in [TAKEOFF_TOPIC] + list(topics):
            first[topic] = None
            for _, _, t in bag.read_messages(topics=[topic], raw=True):
                first[topic] = t.to_sec()
                break
    takeoff = first.pop(TAKEOFF_TOPIC)

    def late(topic):
        if first[topic] is None or takeoff is None:
            return True
        frequency = info[topic].frequency if topic in info else None
        return first[topic] > takeoff + (1.5 / frequency if frequency else 0.0)
    missing = sorted(t for t in first if late(t))
    return {"takeoff_s": takeoff, "first_s": first, "late": missing, "complete": not missing}


def connected_inputs(node_uri, caller_id):
    """The topics on which the node at node_uri has a connected inbound (subscriber) link."""
    code, _, info = ServerProxy(node_uri).getBusInfo(caller_id)
    if code != 1:
        return set()
    # [connection id, peer, direction, transport, topic, connected, ...]
    return {c[4] for c in info if len(c) > 4 and c[2] == "i" and (len(c) < 6 or c[5])}


def read_params():
    """The supervisor's parameters, type-checked; raises ValueError naming the bad one."""
    values = {}
    for name, (kind, default) in PARAMS.items():
        value = rospy.get_param("~" + name, default)
        if kind is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, kind) or isinstance(value, bool) != (kind is bool):
            raise ValueError("parameter ~%s must be a %s, got %r" % (name, kind.__name__, value))
        values[name] = value
    for name in ("topics", "extra_topics", "ready_topics", "ready_nodes"):
        if not all(isinstance(t, str) and t for t in values[name]):
            raise ValueError("parameter ~%s must be a list of topic names" % name)
    if values["compression"] not in ("none", "lz4", "bz2"):
        raise ValueError("parameter ~compression must be none, lz4 or bz2, got %r" % values["compression"])
    for name in ("linger_s", "timeout_s", "ready_timeout_s"):
        if values[name] < 0.0:
            raise ValueError("parameter ~%s must be >= 0" % name)
    if values["bag"] and not values["topics"]:
        raise ValueError("parameter ~topics is empty but ~bag is set")
    ns = rospy.get_name() + "/"
    for key in rospy.get_param_names():
        if key.startswith(ns) and key[len(ns):] not in PARAMS:
            rospy.logwarn("run_supervisor: unknown parameter %s is ignored", key)
    return values


class RunSupervisor(object):
    def __init__(self, params):
        self.p = params
        self.done = None
        self.status = ""
        self.recorder = None
        # __name:= takes a base name; the recorder lives in this node's namespace.
        self.recorder_base = rospy.get_name().split("/")[-1] + "_recorder"
        self.recorder_name = rospy.get_namespace().rstrip("/") + "/" + self.recorder_base
        self.started_wall = time.time()
        self.start_pub = rospy.Publisher(self.p["start_topic"], Empty, queue_size=1, latch=True)
        rospy.Subscriber(self.p["done_topic"], Bool, self.on_done, queue_size=1)
        rospy.Subscriber(self.p["status_topic"], String, self.on_status, queue_size=10)
        self.pipeline = PipelineMonitor(self.p["diagnostics_topic"])
        self.master = rosgraph.Master(rospy.get_name())

    def on_done(self, msg):
        if self.done is None:
            rospy.loginfo("run_supervisor: autopilot done (%s)", "success" if msg.data else "failure")
        self.done = bool(msg.data)

    def on_status(self, msg):
        self.status = msg.data

    def start_recorder(self):
        bag = self.p["bag"]
        os.makedirs(os.path.dirname(os.path.abspath(bag)), exist_ok=True)
        # The recorder binary itself, not the `rosbag record` wrapper: the wrapper exits on SIGINT
        # before its child has closed the bag, so waiting for it would not mean the bag is done.
        found = find_node("rosbag", "record")
        if not found:
            raise RuntimeError("cannot find rosbag's record executable")
        cmd = [found[0], "-O", bag, "__name:=" + self.recorder_base]
        if self.p["compression"] != "none":
            cmd.insert(1, "--" + self.p["compression"])
        topics = self.p["topics"] + [t for t in self.p["extra_topics"] if t not in self.p["topics"]]
        cmd += topics
        rospy.loginfo("run_supervisor: recording %d topics to %s", len(topics), bag)
        # Its own session: a Ctrl-C on the terminal reaches roslaunch, which tells this node; the
        # recorder is stopped here, in order, and never killed half-way through a write.
        self.recorder = subprocess.Popen(cmd, start_new_session=True)

    def connected(self, node, topics):
        """Whether `node` has a connected inbound link on each of `topics` (its bus info)."""
        if not topics:
            return True
        try:
            links = connected_inputs(self.master.lookupNode(node), rospy.get_name())
        except (rosgraph.MasterError, OSError) as e:
            rospy.logwarn_throttle(5.0, "run_supervisor: cannot read %s's connections: %s", node, e)
            return False
        return all(t in links for t in topics)

    def ready(self):
        """The recorder (when recording) and every ~ready_nodes node are connected to the ready topics."""
        try:
            _, subscribers, _ = self.master.getSystemState()
        except (rosgraph.MasterError, OSError):
            return False
        subs = {topic: nodes for topic, nodes in subscribers}
        if self.recorder is not None:
            if not all(self.recorder_name in subs.get(t, []) for t in self.p["ready_topics"]):
                return False
            if not self.connected(self.recorder_name, self.p["ready_topics"]):
                return False
        for node in self.p["ready_nodes"]:
            wanted = [t for t in self.p["ready_topics"] if node in subs.get(t, [])]
            if not wanted or not self.connected(node, wanted):
                return False
        return True

    def node_alive(self, name):
        try:
            _, _, services = self.master.getSystemState()
        except (rosgraph.MasterError, OSError):
            return True
        return any(name in nodes for _, nodes in services)

    def wait_until_ready(self):
        deadline = time.time() + self.p["ready_timeout_s"]
        while not rospy.is_shutdown() and time.time() < deadline:
            if self.recorder is not None and self.recorder.poll() is not None:
                raise RuntimeError("rosbag record exited early with code %d" % self.recorder.returncode)
            if self.ready():
                return True
            time.sleep(0.1)
        return False

    def stop_recorder(self):
        if self.recorder is None or self.recorder.poll() is not None:
            return
        self.recorder.send_signal(signal.SIGINT)
        try:
            self.recorder.wait(timeout=60.0)
        except subprocess.TimeoutExpired:
            rospy.logerr("run_supervisor: rosbag record ignored SIGINT for 60 s; terminating it")
            self.recorder.terminate()
            self.recorder.wait(timeout=10.0)

    def run(self):
        outcome = "interrupted"
        bag_ok, bag_message, counts = True, "not recording", {}
        try:
            outcome = self.supervise()
        except (RuntimeError, OSError) as e:
            outcome = "error"
            rospy.logerr("run_supervisor: %s", e)
        finally:
            self.stop_recorder()
        if self.p["bag"]:
            bag_ok, bag_message, counts = bag_state(self.p["bag"])
            (rospy.loginfo if bag_ok else rospy.logerr)("run_supervisor: %s", bag_message)
        summary = {
            "outcome": outcome,
            "autopilot_status": self.status,
            "wall_time_s": round(time.time() - self.started_wall, 3),
            "sim_time_s": rospy.get_time(),
            "bag": self.p["bag"],
            "bag_ok": bag_ok,
            "bag_message": bag_message,
            "message_counts": counts,
            "pipeline": self.pipeline.section(),
        }
        if self.p["bag"] and self.p["ready_topics"] and bag_ok:
            summary["recording"] = recording_start(self.p["bag"], self.p["ready_topics"])
            if not summary["recording"]["complete"]:
                rospy.logwarn("run_supervisor: the bag misses the start of the flight on %s (first recorded after "
                              "the take-off at %s s): a replay of it is not the flight that was flown",
                              ", ".join(summary["recording"]["late"]), summary["recording"]["takeoff_s"])
        if not summary["pipeline"]["clean"]:
            rospy.logwarn("run_supervisor: the pipeline dropped %d and was late on %d frames and lost %d sensor "
                          "messages: this run's figures depend on the machine's load",
                          summary["pipeline"]["frames_dropped"], summary["pipeline"]["frames_late"],
                          summary["pipeline"]["messages_dropped"])
        if self.p["summary"]:
            os.makedirs(os.path.dirname(os.path.abspath(self.p["summary"])), exist_ok=True)
            tmp = self.p["summary"] + ".tmp"
            with open(tmp, "w") as fh:
                json.dump(summary, fh, indent=2, sort_keys=True)
            os.replace(tmp, self.p["summary"])
        rospy.loginfo("run_supervisor: %s after %.1f s wall; %s", outcome, summary["wall_time_s"], self.status)
        return outcome == "success" and bag_ok

    def supervise(self):
        """Starts the recorder and the flight, waits for the end; returns the outcome."""
        outcome = "interrupted"
        if self.p["bag"]:
            self.start_recorder()
        if not self.wait_until_ready():
            rospy.logwarn("run_supervisor: the recorder or %s not connected to %s after %.0f s; starting anyway",
                          ", ".join(self.p["ready_nodes"]) or "no node", ", ".join(self.p["ready_topics"]),
                          self.p["ready_timeout_s"])
        self.start_pub.publish(Empty())
        rospy.loginfo("run_supervisor: flight may start")
        seen_node = False
        while not rospy.is_shutdown():
            if self.done is not None:
                outcome = "success" if self.done else "failure"
                break
            if self.p["watch_node"]:
                alive = self.node_alive(self.p["watch_node"])
                seen_node = seen_node or alive
                if seen_node and not alive:
                    outcome = "autopilot_died"
                    rospy.logerr("run_supervisor: %s is gone without a done signal", self.p["watch_node"])
                    break
            if self.recorder is not None and self.recorder.poll() is not None:
                outcome = "recorder_died"
                rospy.logerr("run_supervisor: rosbag record exited with code %d", self.recorder.returncode)
                break
            if self.p["timeout_s"] > 0.0 and time.time() - self.started_wall > self.p["timeout_s"]:
                outcome = "timeout"
                rospy.logerr("run_supervisor: no done signal within %.0f s (wall)", self.p["timeout_s"])
                break
            time.sleep(0.1)
        if outcome in ("success", "failure"):
            time.sleep(self.p["linger_s"])
        return outcome


def main():
    rospy.init_node("run_supervisor")
    try:
        params = read_params()
    except ValueError as e:
        rospy.logfatal("run_supervisor: %s", e)
        return 2
    ok = RunSupervisor(params).run()
    return 0 if ok else 1
