"""Checks that a rosbag recorded by `rosbag record` was closed properly."""
import os

import rosbag


def bag_state(path):
    """Returns (ok, message, counts): ok when `path` exists, is indexed and no `path`.active is
    left behind; counts maps each topic to its number of messages."""
    if os.path.exists(path + ".active"):
        return False, "%s.active is left: the recorder did not close the bag" % path, {}
    if not os.path.exists(path):
        return False, "%s does not exist" % path, {}
    try:
        with rosbag.Bag(path, "r") as bag:
            info = bag.get_type_and_topic_info()
            counts = {topic: t.message_count for topic, t in info.topics.items()}
    except (rosbag.ROSBagException, OSError, ValueError) as e:
        return False, "%s cannot be read: %s" % (path, e), {}
    return True, "%s: %d topics, %d messages" % (path, len(counts), sum(counts.values())), counts
