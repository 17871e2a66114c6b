#!/usr/bin/python3
"""rostest checker of the mapper's bad-input contract (see mapper_contract.test)."""
import math
import os
import shutil
import sys
import tempfile
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from ardrone_msgs.srv import LoadMap, SaveMap, SetMapping
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import CameraInfo, Image

W, H = 176, 144


def camera_info(stamp):
    f = (W / 2.0) / math.tan(math.radians(32.0))
    m = CameraInfo()
    m.header.stamp = stamp
    m.header.frame_id = "bottom_camera"
    m.width, m.height = W, H
    m.distortion_model = "plumb_bob"
    m.D = [0.0] * 5
    m.K = [f, 0, (W - 1) / 2.0, 0, f, (H - 1) / 2.0, 0, 0, 1]
    return m


def image(stamp, pixels):
    m = Image()
    m.header.stamp = stamp
    m.header.frame_id = "bottom_camera"
    m.width, m.height = W, H
    m.encoding = "rgb8"
    m.step = 3 * W
    m.data = pixels.tobytes()
    return m


def textured():
    rng = np.random.default_rng(1)
    small = rng.integers(0, 255, size=(H // 8, W // 8, 3), dtype=np.uint8)
    return np.kron(small, np.ones((8, 8, 1), dtype=np.uint8))


class MapperContract(unittest.TestCase):
    def setUp(self):
        self.status = {}
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diag)
        self.info_pub = rospy.Publisher("/ardrone/bottom/camera_info", CameraInfo, queue_size=10)
        self.image_pub = rospy.Publisher("/ardrone/bottom/image_raw", Image, queue_size=10)
        self.tf = tf2_ros.TransformBroadcaster()
        deadline = time.time() + 20.0
        while self.image_pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.1)

    def on_diag(self, msg):
        for s in msg.status:
            if s.name.endswith("visual_map"):
                self.status = {kv.key: kv.value for kv in s.values}

    def counter(self, key):
        return int(self.status.get(key, "0"))

    def wait_for(self, key, value, timeout=10.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if self.counter(key) >= value:
                return True
            time.sleep(0.1)
        return False

    def send_pose(self, stamp, x=0.0, nan=False):
        t = TransformStamped()
        t.header.stamp = stamp
        t.header.frame_id = "map"
        t.child_frame_id = "bottom_camera"
        t.transform.translation.x = float("nan") if nan else x
        t.transform.translation.z = 0.8
        t.transform.rotation.x = 1.0  # optical axis straight down
        self.tf.sendTransform(t)

    def test_bad_input_is_counted_and_changes_nothing(self):
        now = rospy.Time.now()
        self.image_pub.publish(image(now, textured()))
        self.assertTrue(self.wait_for("frames_skipped_no_camera_info", 1), self.status)

        for _ in range(3):
            self.info_pub.publish(camera_info(rospy.Time.now()))
            time.sleep(0.1)
        # A pose now; frames long before it and long after it have none.
        self.send_pose(rospy.Time.now())
        time.sleep(0.3)
        # Older than the first pose the mapper ever found: the pose source had not started at that
        # stamp (a run's first frames), so no_pose_yet, not late (no_pose_too_old).
        self.image_pub.publish(image(rospy.Time.now() - rospy.Duration(100.0), textured()))
        self.assertTrue(self.wait_for("frames_skipped_no_pose_yet", 1), self.status)
        self.assertEqual(self.counter("frames_skipped_no_pose_too_old"), 0, self.status)
        self.image_pub.publish(image(rospy.Time.now() + rospy.Duration(100.0), textured()))
        self.assertTrue(self.wait_for("frames_skipped_no_pose_too_new", 1), self.status)
        # A NaN pose: tf refuses it, the frame has no pose.
        stamp = rospy.Time.now()
        self.send_pose(stamp, nan=True)
        time.sleep(0.2)
        before = self.counter("frames_skipped")
        self.image_pub.publish(image(stamp, textured()))
        self.assertTrue(self.wait_for("frames_skipped", before + 1), self.status)
        self.assertEqual(self.counter("tiles"), 0, self.status)
        self.assertEqual(self.counter("frames_used"), 0, self.status)

        # A black frame with a good pose: blank.
        stamp = rospy.Time.now()
        self.send_pose(stamp)
        time.sleep(0.2)
        self.image_pub.publish(image(stamp, np.zeros((H, W, 3), dtype=np.uint8)))
        self.assertTrue(self.wait_for("frames_skipped_blank", 1), self.status)
        self.assertEqual(self.counter("tiles"), 0, self.status)

        # A good frame is mapped.
        stamp = rospy.Time.now()
        self.send_pose(stamp)
        time.sleep(0.2)
        self.image_pub.publish(image(stamp, textured()))
        self.assertTrue(self.wait_for("frames_used", 1), self.status)
        self.assertTrue(self.wait_for("tiles", 1), self.status)
        tiles = self.counter("tiles")

        # Mapping off: a good frame is ignored.
        self.assertTrue(rospy.ServiceProxy("/visual_map/set_mapping", SetMapping)(False).success)
        stamp = rospy.Time.now()
        self.send_pose(stamp, x=5.0)
        time.sleep(0.2)
        self.image_pub.publish(image(stamp, textured()))
        time.sleep(1.0)
        self.assertEqual(self.counter("frames_used"), 1, self.status)

        # Save, damage, load: refused naming the file, the map kept; the intact copy loads.
        tmp = tempfile.mkdtemp(prefix="mapper_contract_")
        try:
            good, bad = os.path.join(tmp, "good"), os.path.join(tmp, "bad")
            self.assertTrue(rospy.ServiceProxy("/visual_map/save", SaveMap)(good).success)
            shutil.copytree(good, bad)
            with open(os.path.join(bad, "texture.png"), "r+b") as fh:
                fh.truncate(100)
            load = rospy.ServiceProxy("/visual_map/load", LoadMap)
            reply = load(bad)
            self.assertFalse(reply.success)
            self.assertIn("texture.png", reply.message)
            time.sleep(0.6)
            self.assertEqual(self.counter("tiles"), tiles, self.status)
            reply = load(good)
            self.assertTrue(reply.success, reply.message)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    rospy.init_node("mapper_contract_check")
    rostest.rosrun("visual_map", "mapper_contract", MapperContract, sys.argv)
