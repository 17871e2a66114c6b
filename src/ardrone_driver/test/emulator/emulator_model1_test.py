#!/usr/bin/python3
"""The driver against the emulator in model 1 (an AR.Drone 1.0), on loopback: the driver connects
and configures a 1.0 (UVLC codec, bottom channel) without a refusal; full navdata arrives at the
1.0's 200 Hz with no magnetometer (no /ardrone/mag); take-off; the bottom images are decoded from
the UDP UVLC stream at 176x144 with the emulated 1.0 calibration, at the camera's rate, showing the
floor's texture, and they change when the drone flies forward over it; landing. The decoded pixels
are compared with the emulator's own composed pictures (PSNR) in the in-process gtest
EmulatorModel1.NavdataAndUvlcVideoOverUdp; here the whole ROS path is flown.
"""
import math
import os
import sys
import threading
import unittest

import rospy
import rostest
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, MagneticField
from std_msgs.msg import Empty

# catkin caches the test environment at the first CMake configure, before any message package's
# Python code exists in the devel space; the devel spaces are on CMAKE_PREFIX_PATH either way.
for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
    site = os.path.join(prefix, "lib", "python3", "dist-packages")
    if prefix and os.path.isdir(site) and site not in sys.path:
        sys.path.append(site)
from ardrone_msgs.msg import Navdata  # noqa: E402 (needs the path above)

TAKEOFF_ALTITUDE_M = 0.8  # config/sim.yaml motion.takeoff_altitude_m
EMULATOR = "ardrone_emulator: ardrone_emulator"


class Recorder(object):
    """Every message of a topic with its arrival wall time (the newest 20000)."""

    def __init__(self, topic, msg_type):
        self.lock = threading.Lock()
        self.msgs = []
        self.sub = rospy.Subscriber(topic, msg_type, self.callback, queue_size=1000)

    def callback(self, msg):
        with self.lock:
            self.msgs.append((rospy.get_time(), msg))
            if len(self.msgs) > 20000:
                del self.msgs[:10000]

    def last(self):
        with self.lock:
            return self.msgs[-1][1] if self.msgs else None

    def count(self):
        with self.lock:
            return len(self.msgs)

    def arrived_between(self, t0, t1):
        with self.lock:
            return [m for t, m in self.msgs if t0 <= t < t1]


def gray_sample(image, step=3 * 7):
    return [image.data[i] for i in range(0, len(image.data), step)]


def spread(values):
    mean = sum(values) / len(values)
    return math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))


class EmulatorModel1(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("emulator_model1_test")
        cls.navdata = Recorder("/ardrone/navdata", Navdata)
        cls.truth = Recorder("/ground_truth/odometry", Odometry)
        cls.images = Recorder("/ardrone/bottom/image_raw", Image)
        cls.mag = Recorder("/ardrone/mag", MagneticField)
        cls.diag_lock = threading.Lock()
        cls.diag = {}
        cls.diag_sub = rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diag, queue_size=100)
        cls.cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=10)
        cls.takeoff = rospy.Publisher("/ardrone/takeoff", Empty, queue_size=1)
        cls.land = rospy.Publisher("/ardrone/land", Empty, queue_size=1)
        with open(rospy.get_param("~bottom_calibration")) as fh:
            cls.calibration = yaml.safe_load(fh)

    @classmethod
    def on_diag(cls, msg):
        with cls.diag_lock:
            for s in msg.status:
                cls.diag[s.name] = s

    def diag_value(self, name, key):
        with self.diag_lock:
            s = self.diag.get(name)
        for kv in s.values if s is not None else []:
            if kv.key == key:
                return kv.value
        return None

    def link_level(self):
        with self.diag_lock:
            s = self.diag.get("ardrone_driver: link")
        return None if s is None else s.level

    def wait_for(self, predicate, timeout, what):
        deadline = rospy.get_time() + timeout
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            if predicate():
                return
            rospy.sleep(0.02)
        self.fail("timed out after %.1f s waiting for %s" % (timeout, what))

    def z(self):
        return self.truth.last().pose.pose.position.z

    def test_flight_on_the_papers_drone(self):
        self.wait_for(lambda: self.link_level() == DiagnosticStatus.OK, 30.0, "the driver's link OK")
        self.wait_for(lambda: self.diag_value(EMULATOR, "config rejected") is not None, 5.0, "emulator diagnostics")
        self.assertEqual(self.diag_value(EMULATOR, "config rejected"), "0",
                         self.diag_value(EMULATOR, "last config rejection"))
        self.assertFalse(self.navdata.last().navdata_demo, "the driver asks for full navdata")

        # Full navdata at the 1.0's 200 Hz over 2 s of arrivals, in the drone's own clock (drone_time) and
        # sequence numbers, every packet published (not against the wall clock, which a loaded machine
        # slows the emulator down from); a 1.0 has no magnetometer.
        t0 = rospy.get_time()
        rospy.sleep(2.2)
        window = self.navdata.arrived_between(t0 + 0.1, t0 + 2.1)
        self.assertGreater(len(window), 1, "no /ardrone/navdata in 2 s")
        sent = window[-1].sequence - window[0].sequence + 1
        drone_s = window[-1].drone_time - window[0].drone_time
        self.assertGreater(drone_s, 0.5, "drone clock %.3f s over 2 s of navdata" % drone_s)
        navdata_rate = (sent - 1) / drone_s
        rospy.loginfo("model 1: navdata %.1f Hz of the drone's clock; %d of %d published", navdata_rate,
                      len(window), sent)
        self.assertGreaterEqual(navdata_rate, 180.0, "/ardrone/navdata at %.1f Hz of the drone's clock" % navdata_rate)
        self.assertGreaterEqual(len(window), 0.95 * sent, "published %d of the %d navdata sent" % (len(window), sent))
        self.assertEqual(self.mag.count(), 0, "an AR.Drone 1.0 publishes no magnetic field")

        # Take-off.
        z_ground = self.z()
        self.takeoff.publish(Empty())
        self.wait_for(lambda: self.navdata.last().flying, 5.0, "navdata flying")
        self.wait_for(lambda: abs(self.z() - TAKEOFF_ALTITUDE_M) < 0.05, 10.0, "ground truth at the take-off altitude")

        # Bottom images decoded from UVLC: 176x144 with the emulated calibration, about 15 per second.
        # 20 images, waited for (a loaded machine slows the emulator's camera down, not the decoding); at
        # 15 fps that takes about 1.3 s.
        t1 = rospy.get_time()
        self.wait_for(lambda: len(self.images.arrived_between(t1, rospy.get_time() + 1.0)) >= 20, 15.0,
                      "20 bottom images in flight")
        images = self.images.arrived_between(t1, rospy.get_time() + 1.0)
        rospy.loginfo("model 1: %d bottom images in %.1f s", len(images), rospy.get_time() - t1)
        for image in images:
            self.assertEqual((image.width, image.height, image.encoding), (176, 144, "rgb8"))
            self.assertEqual(image.header.frame_id, "bottom_camera")
        hover = images[-1]
        texture = spread(gray_sample(hover))
        self.assertGreater(texture, 5.0, "the floor texture, not a uniform picture (std %.1f)" % texture)
        info = rospy.wait_for_message("/ardrone/bottom/camera_info", CameraInfo, timeout=5.0)
        self.assertEqual((info.width, info.height), (176, 144))
        for i in (0, 2, 4, 5):
            self.assertAlmostEqual(info.K[i], self.calibration["camera_matrix"]["data"][i], places=3)

        # Forward over the floor: the decoded view changes (a frozen or stale stream would not).
        x0 = self.truth.last().pose.pose.position.x
        t = Twist()
        t.linear.x = 0.15
        end = rospy.get_time() + 2.5
        while not rospy.is_shutdown() and rospy.get_time() < end:
            self.cmd.publish(t)
            rospy.sleep(0.05)
        self.cmd.publish(Twist())
        self.assertGreater(self.truth.last().pose.pose.position.x - x0, 0.3, "flew forward")
        moved = self.images.last()
        a, b = gray_sample(hover), gray_sample(moved)
        mean_abs = sum(abs(p - q) for p, q in zip(a, b)) / len(a)
        rospy.loginfo("model 1: mean absolute change of the bottom image after 2.5 s forward: %.1f", mean_abs)
        self.assertGreater(mean_abs, 5.0, "the bottom view moved with the drone")
        self.assertGreater(int(self.diag_value(EMULATOR, "video frames sent")), len(images))

        # Landing.
        self.land.publish(Empty())
        self.wait_for(lambda: not self.navdata.last().flying, 8.0, "navdata not flying")
        self.wait_for(lambda: abs(self.z() - z_ground) < 0.02, 8.0, "ground truth back on the floor")


if __name__ == "__main__":
    rostest.rosrun("ardrone_driver", "emulator_model1", EmulatorModel1)
