"""The two faces of the ardrone_autonomy bridge (ardrone_tools.autonomy_bridge.Bridge):

- `convert_bag(in, out)`: bag -> bag, offline, no ROS master; written to OUT.partial and renamed,
  so a failed conversion never leaves a half bag under the output name.
- `live_main()`: the `autonomy_bridge` node, for `rosbag play` of an ardrone_autonomy bag. The
  player remaps each ardrone_autonomy topic T to INPUT_PREFIX + T (their /ardrone/navdata and
  ours share a name but not a type); the node subscribes to those with rospy.AnyMsg, builds each
  message class from the definition in the connection header (as rosbag does from the bag's),
  converts, and publishes the suite's topics plus the sensor mounts on /tf_static.
"""
import os
import threading

import genpy
import genpy.dynamic
import rosbag
import roslib.message
import rospy

from tf2_msgs.msg import TFMessage

from ardrone_tools.autonomy_bridge import (AUTONOMY_NAVDATA, DROPPED_TOPICS, INPUT_TYPES, OUT_TF_STATIC,
                                           OUTPUT_CLASSES, Bridge, static_mounts)

INPUT_PREFIX = "/ardrone_autonomy/input"


def autonomy_topics(bag):
    """{topic: type} of the topics of an open bag that the bridge reads."""
    info = bag.get_type_and_topic_info()
    return {t: i.msg_type for t, i in info.topics.items() if t in INPUT_TYPES}


def is_autonomy_bag(types_by_topic):
    """True when any connection carries ardrone_autonomy's Navdata type."""
    return AUTONOMY_NAVDATA in types_by_topic.values()


def convert_bag(in_path, out_path, params=None, frames_file=None, compression="lz4", progress=None):
    """Converts an ardrone_autonomy bag into one with this suite's topics. Returns a summary dict
    (counts in and out, what was dropped and why, the navdata mode seen). Raises ValueError with a
    clear message for a bag it cannot convert; `out_path` is then left untouched."""
    if os.path.abspath(in_path) == os.path.abspath(out_path):
        raise ValueError("the output bag must differ from the input bag")
    try:
        inp = rosbag.Bag(in_path, "r")
    except rosbag.ROSBagUnindexedException:
        raise ValueError("%s is not indexed (truncated, or the recorder did not close it): "
                         "`rosbag reindex` a copy of it first" % in_path)
    except (rosbag.ROSBagException, OSError, ValueError) as e:
        raise ValueError("%s cannot be read as a bag: %s" % (in_path, e))
    partial = out_path + ".partial"
    counts_in = {}
    try:
        info = inp.get_type_and_topic_info()
        types = {t: i.msg_type for t, i in info.topics.items()}
        if not is_autonomy_bag(types):
            raise ValueError("%s has no %s message: not an ardrone_autonomy bag (topics: %s)" %
                             (in_path, AUTONOMY_NAVDATA, ", ".join("%s [%s]" % kv for kv in sorted(types.items()))))
        ignored = sorted(t for t in types if t not in INPUT_TYPES and t not in DROPPED_TOPICS)
        # Many bags hold only /ardrone/navdata and the images: the Imu is then built from navdata.
        bridge = Bridge(params, imu_from_navdata="/ardrone/imu" not in types)
        if os.path.dirname(os.path.abspath(out_path)):
            os.makedirs(os.path.dirname(os.path.abspath(out_path)), exist_ok=True)
        total = sum(info.topics[t].message_count for t in types if t in INPUT_TYPES)
        done = 0
        with rosbag.Bag(partial, "w", compression=compression) as out:
            start = genpy.Time.from_sec(inp.get_start_time())
            if frames_file:
                mounts = static_mounts(frames_file, bridge.p["base_frame"], start)
                # Latched, as tf2's static broadcaster publishes it: rosbag play latches it too.
                out.write(OUT_TF_STATIC, mounts, start, connection_header={
                    "topic": OUT_TF_STATIC, "type": mounts._type, "md5sum": mounts._md5sum,
                    "message_definition": mounts._full_text, "callerid": "/autonomy_bridge", "latching": "1"})
            for topic, msg, t in inp.read_messages(topics=[t for t in types if t in INPUT_TYPES]):
                counts_in[topic] = counts_in.get(topic, 0) + 1
                for out_topic, out_msg in bridge.convert(topic, msg):
                    out.write(out_topic, out_msg, t)
                done += 1
                if progress is not None and done % 2000 == 0:
                    progress(done, total)
    except BaseException:
        if os.path.exists(partial):
            os.remove(partial)
        raise
    finally:
        inp.close()
    os.replace(partial, out_path)
    return {
        "input": in_path,
        "output": out_path,
        "messages_in": counts_in,
        "messages_out": dict(bridge.stats["converted"]),
        "dropped": bridge.problems(),
        "ignored_topics": ignored,
        "navdata_packets": dict(bridge.navdata_modes),
        "imu_from_navdata": bridge.imu_from_navdata,
    }


_GENERATE_LOCK = threading.Lock()


def decode(raw, classes):
    """The message in a rospy.AnyMsg, deserialized with the installed class of its type when its
    MD5 matches the connection header's, else with a class built from the definition in the header
    (ardrone_autonomy's types); classes are cached in `classes`. Raises ValueError when it cannot
    be decoded. Thread-safe: rospy calls each subscription's callback from its own thread, and
    genpy.dynamic's class generation must not run twice at once."""
    header = getattr(raw, "_connection_header", None) or {}
    msg_type, definition = header.get("type"), header.get("message_definition")
    if not msg_type or definition is None:
        raise ValueError("no type or message definition in the connection header")
    with _GENERATE_LOCK:
        if msg_type not in classes:
            installed = roslib.message.get_message_class(msg_type)
            if installed is not None and installed._md5sum == header.get("md5sum"):
                classes[msg_type] = installed
            else:
                try:
                    classes[msg_type] = genpy.dynamic.generate_dynamic(msg_type, definition)[msg_type]
                except Exception as e:  # genmsg raises several unrelated types on a bad definition
                    classes[msg_type] = "cannot build %s from its definition: %s" % (msg_type, e)
    if isinstance(classes[msg_type], str):
        raise ValueError(classes[msg_type])
    try:
        return classes[msg_type]().deserialize(raw._buff)
    except genpy.DeserializationError as e:
        raise ValueError("a %s message cannot be decoded: %s" % (msg_type, e))


def _read_param(name, default):
    return rospy.get_param("~" + name, default)


class LiveBridge(object):
    """The `autonomy_bridge` node's wiring (see the module docstring)."""

    def __init__(self):
        params = {k: v for k, v in (rospy.get_param("~bridge", {}) or {}).items()}
        self.bridge = Bridge(params, imu_from_navdata=_read_param("imu_from_navdata", False))
        self.prefix = _read_param("input_prefix", INPUT_PREFIX).rstrip("/")
        frames_file = _read_param("frames_file", "")
        self.classes = {}
        # Every output advertised at once: a publisher made on the first message would lose it.
        self.pubs = {topic: rospy.Publisher(topic, cls, queue_size=200) for topic, cls in OUTPUT_CLASSES.items()}
        # The mounts go out with the first ardrone_autonomy message: idle next to a suite bag, the
        # bridge leaves that bag's own /tf_static alone.
        self.mounts = static_mounts(frames_file, self.bridge.p["base_frame"], rospy.Time()) if frames_file else None
        self.static_pub = rospy.Publisher(OUT_TF_STATIC, TFMessage, queue_size=1, latch=True) if frames_file else None
        self.subs = [rospy.Subscriber(self.prefix + topic, rospy.AnyMsg, self.on_message, callback_args=topic,
                                      queue_size=200, tcp_nodelay=True)
                     for topic in INPUT_TYPES]
        self.reported = 0
        rospy.Timer(rospy.Duration(5.0), self.report)

    def on_message(self, raw, topic):
        try:
            msg = decode(raw, self.classes)
        except ValueError as e:
            rospy.logwarn_throttle(10.0, "autonomy_bridge: %s: %s" % (topic, e))
            return
        if self.mounts is not None:
            for t in self.mounts.transforms:
                t.header.stamp = msg.header.stamp if hasattr(msg, "header") else rospy.Time.now()
            self.static_pub.publish(self.mounts)
            self.mounts = None
        for out_topic, out_msg in self.bridge.convert(topic, msg):
            self.pubs[out_topic].publish(out_msg)

    def report(self, _event):
        problems = self.bridge.problems()
        if len(problems) != self.reported:
            self.reported = len(problems)
            rospy.logwarn("autonomy_bridge: dropped so far: %s", "; ".join(problems))


def live_main():
    rospy.init_node("autonomy_bridge")
    try:
        LiveBridge()
    except ValueError as e:
        rospy.logfatal("autonomy_bridge: %s", e)
        return 2
    rospy.spin()
    return 0
