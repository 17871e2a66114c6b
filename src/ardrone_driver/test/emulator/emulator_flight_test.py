#!/usr/bin/python3
"""The issue's Show, on loopback: ardrone_emulator_node (a fake AR.Drone 2.0 on the simulator) and the
real ardrone_driver_node. The driver connects and configures the drone; /ardrone/navdata comes at >=
190 Hz of the drone's clock, every packet published; bottom images arrive decoded (640x360,
textured) with the emulated calibration; take off (navdata flying, ground truth at the take-off
altitude); a short cmd_vel sequence (forward tilt -> ground truth +x, /ardrone/velocity agreeing in
sign and roughly in magnitude; left -> +y); an emulated Wi-Fi outage mid-flight (the emulator stops
hearing and answering: its ~set_link service) -> the driver's diagnostics report the link lost
(ERROR) within 1 s; the link back -> navdata flows again and the drone hovers (the PCMD on the wire
is the hover command, no stale motion, and the drone is still in the air); landing (ground truth
back on the floor).
"""
import math
import os
import subprocess
import sys
import threading
import unittest

import roslib.packages
import rospy
import rostest
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist, TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Empty
from std_srvs.srv import SetBool

# catkin caches the test environment at the first CMake configure, before any message package's
# Python code exists in the devel space; the devel spaces are on CMAKE_PREFIX_PATH either way.
for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
    site = os.path.join(prefix, "lib", "python3", "dist-packages")
    if prefix and os.path.isdir(site) and site not in sys.path:
        sys.path.append(site)
from ardrone_msgs.msg import Navdata  # noqa: E402 (needs the path above)

TAKEOFF_ALTITUDE_M = 0.8  # config/sim.yaml motion.takeoff_altitude_m
CTRL_HOVERING = 4


class Recorder(object):
    """Every message of a topic with its arrival wall time."""

    def __init__(self, topic, msg_type, queue_size=4000):
        self.lock = threading.Lock()
        self.msgs = []
        self.sub = rospy.Subscriber(topic, msg_type, self.callback, queue_size=queue_size)

    def callback(self, msg):
        with self.lock:
            self.msgs.append((rospy.get_time(), msg))
            if len(self.msgs) > 40000:
                del self.msgs[:20000]

    def last(self):
        with self.lock:
            return self.msgs[-1][1] if self.msgs else None

    def stamped_between(self, t0, t1):
        with self.lock:
            return [m for _, m in self.msgs if t0 <= m.header.stamp.to_sec() < t1]

    def count(self):
        with self.lock:
            return len(self.msgs)


class Diagnostics(object):
    """The latest status of every diagnostic task, and when each level was first seen."""

    def __init__(self):
        self.lock = threading.Lock()
        self.status = {}
        self.first_error = {}
        self.sub = rospy.Subscriber("/diagnostics", DiagnosticArray, self.callback, queue_size=100)

    def callback(self, msg):
        now = rospy.get_time()
        with self.lock:
            for s in msg.status:
                self.status[s.name] = s
                if s.level == DiagnosticStatus.ERROR and s.name not in self.first_error:
                    self.first_error[s.name] = now

    def get(self, name):
        with self.lock:
            return self.status.get(name)

    def value(self, name, key):
        s = self.get(name)
        if s is None:
            return None
        for kv in s.values:
            if kv.key == key:
                return kv.value
        return None

    def clear_errors(self):
        with self.lock:
            self.first_error = {}

    def error_since(self, name):
        with self.lock:
            return self.first_error.get(name)


class EmulatorFlight(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("emulator_flight_test")
        cls.navdata = Recorder("/ardrone/navdata", Navdata)
        cls.velocity = Recorder("/ardrone/velocity", TwistWithCovarianceStamped)
        cls.truth = Recorder("/ground_truth/odometry", Odometry)
        cls.images = Recorder("/ardrone/bottom/image_raw", Image, queue_size=5)
        cls.diag = Diagnostics()
        cls.cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=10)
        cls.takeoff = rospy.Publisher("/ardrone/takeoff", Empty, queue_size=1)
        cls.land = rospy.Publisher("/ardrone/land", Empty, queue_size=1)
        rospy.wait_for_service("/ardrone_emulator/set_link", timeout=30.0)
        cls.set_link = rospy.ServiceProxy("/ardrone_emulator/set_link", SetBool)
        with open(rospy.get_param("~bottom_calibration")) as fh:
            cls.calibration = yaml.safe_load(fh)

    # --- helpers -----------------------------------------------------------------------------
    def wait_for(self, predicate, timeout, what):
        deadline = rospy.get_time() + timeout
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            if predicate():
                return rospy.get_time()
            rospy.sleep(0.02)
        self.fail("timed out after %.1f s waiting for %s" % (timeout, what))

    def link_level(self):
        s = self.diag.get("ardrone_driver: link")
        return None if s is None else s.level

    def fly(self, linear_x, linear_y, seconds):
        """Publishes cmd_vel at 20 Hz for `seconds`."""
        t = Twist()
        t.linear.x = linear_x
        t.linear.y = linear_y
        end = rospy.get_time() + seconds
        while not rospy.is_shutdown() and rospy.get_time() < end:
            self.cmd.publish(t)
            rospy.sleep(0.05)

    def pose(self):
        p = self.truth.last().pose.pose.position
        return p.x, p.y, p.z

    def mean_x(self, recorder, t0, t1, getter):
        values = [getter(m) for m in recorder.stamped_between(t0, t1)]
        self.assertGreater(len(values), 10, "messages between %.2f and %.2f" % (t0, t1))
        return sum(values) / len(values)

    # --- start-up refusals -------------------------------------------------------------------
    def test_bad_parameters_are_fatal(self):
        node = roslib.packages.find_node("ardrone_emulator", "ardrone_emulator_node")[0]
        config_dir = rospy.get_param("/ardrone_emulator/config_dir")
        files = ["_config_dir:=" + config_dir, "_world_file:=worlds/gym.yaml", "_frames_file:=frames.yaml"]
        port = str(rospy.get_param("/ardrone_emulator/emulator/navdata_port"))
        cases = [
            (files + ["_emulator/com_lost_action:=explode"], "key 'com_lost_action' must be one of 'land', 'hover'"),
            (files + ["_drone_model:=3"], "drone_model"),
            (files[1:], "is relative and config_dir is not set"),
            # The running emulator holds the port: the second one must say so and stop.
            (files + ["_emulator/navdata_port:=" + port], "UDP 127.0.0.1:%s: cannot bind" % port),
        ]
        for i, (args, message) in enumerate(cases):
            r = subprocess.run([node, "__name:=bad_emulator_%d" % i] + args, capture_output=True, text=True,
                               timeout=60)
            self.assertNotEqual(r.returncode, 0, args)
            self.assertIn("FATAL", r.stderr + r.stdout, args)
            self.assertIn(message, r.stderr + r.stdout, args)

    # --- the flight --------------------------------------------------------------------------
    def test_flight(self):
        # Connected and configured: the driver's link diagnostics turn OK.
        self.wait_for(lambda: self.link_level() == DiagnosticStatus.OK, 30.0, "the driver's link OK")
        nav = self.navdata.last()
        self.assertFalse(nav.navdata_bootstrap)
        self.assertFalse(nav.navdata_demo, "the driver asks for full navdata")
        self.assertEqual(self.diag.value("ardrone_emulator: ardrone_emulator", "config rejected"), "0",
                         self.diag.value("ardrone_emulator: ardrone_emulator", "last config rejection"))

        # Navdata rate over 3 s: the drone's sequence numbers and its own clock (drone_time) say how many
        # packets it sent and at what rate; the driver must publish all but a few of them. (Counted against
        # the wall clock, the rate fell short when a loaded machine slowed the emulator's loop down.)
        t0 = rospy.get_time() + 0.2
        rospy.sleep(3.5)
        window = self.navdata.stamped_between(t0, t0 + 3.0)
        self.assertGreater(len(window), 1, "no /ardrone/navdata in 3 s")
        sent = window[-1].sequence - window[0].sequence + 1
        drone_s = window[-1].drone_time - window[0].drone_time
        self.assertGreater(drone_s, 0.5, "drone clock %.3f s over 3 s of navdata" % drone_s)
        rate = (sent - 1) / drone_s
        rospy.loginfo("navdata rate %.1f Hz of the drone's clock; %d of %d published (%.1f s of drone time)",
                      rate, len(window), sent, drone_s)
        self.assertGreaterEqual(rate, 190.0, "/ardrone/navdata at %.1f Hz of the drone's clock" % rate)
        self.assertGreaterEqual(len(window), 0.95 * sent, "published %d of the %d navdata sent" % (len(window), sent))

        # Take-off: navdata flying, ground truth at the take-off altitude, hovering.
        z_ground = self.pose()[2]
        self.takeoff.publish(Empty())
        self.wait_for(lambda: self.navdata.last().flying, 5.0, "navdata flying")
        self.wait_for(lambda: abs(self.pose()[2] - TAKEOFF_ALTITUDE_M) < 0.05 and
                      self.navdata.last().ctrl_state_major == CTRL_HOVERING, 10.0,
                      "ground truth at the take-off altitude, hovering")
        self.assertGreater(self.pose()[2], z_ground + 0.5)

        # Bottom images, decoded from the H.264 stream, with the emulated camera's calibration; at
        # the take-off altitude the camera sees the floor's texture.
        seen = self.images.count()
        self.wait_for(lambda: self.images.count() >= seen + 5, 10.0, "5 bottom images in flight")
        image = self.images.last()
        self.assertEqual((image.width, image.height, image.encoding), (640, 360, "rgb8"))
        self.assertEqual(image.header.frame_id, "bottom_camera")
        pixels = bytearray(image.data)
        step = 3 * 37  # a sparse sample is enough for the spread
        sample = [pixels[i] for i in range(0, len(pixels), step)]
        mean = sum(sample) / len(sample)
        spread = math.sqrt(sum((v - mean) ** 2 for v in sample) / len(sample))
        self.assertGreater(spread, 5.0, "the floor texture, not a uniform picture (std %.1f)" % spread)
        info = rospy.wait_for_message("/ardrone/bottom/camera_info", CameraInfo, timeout=5.0)
        self.assertEqual((info.width, info.height), (640, 360))
        for i in (0, 2, 4, 5):
            self.assertAlmostEqual(info.K[i], self.calibration["camera_matrix"]["data"][i], places=3)

        # Forward tilt: ground truth moves +x; the driver's velocity agrees with it.
        x0, y0, _ = self.pose()
        start = rospy.get_time()
        self.fly(0.15, 0.0, 3.0)
        end = rospy.get_time()
        x1, y1, _ = self.pose()
        self.assertGreater(x1 - x0, 0.5, "forward: ground truth x %.2f -> %.2f" % (x0, x1))
        self.assertLess(abs(y1 - y0), 0.3)
        reported = self.mean_x(self.velocity, end - 1.0, end, lambda m: m.twist.twist.linear.x)
        true_vx = self.mean_x(self.truth, end - 1.0, end, lambda m: m.twist.twist.linear.x)
        rospy.loginfo("forward: truth %.3f m/s, /ardrone/velocity %.3f m/s (%.1f s)", true_vx, reported, end - start)
        self.assertGreater(true_vx, 0.2)
        self.assertGreater(reported, 0.0, "same sign")
        self.assertLess(abs(reported - true_vx), 0.1 + 0.3 * abs(true_vx), "roughly the same magnitude")

        # Left tilt: +y.
        _, y2, _ = self.pose()
        self.fly(0.0, 0.15, 2.0)
        self.assertGreater(self.pose()[1] - y2, 0.2, "left: ground truth y increases")

        # Outage mid-flight, with a motion command in force: the driver must report it lost.
        self.fly(0.15, 0.0, 0.5)
        pcmd_sequence_before = int(self.diag.value("ardrone_emulator: ardrone_emulator", "last PCMD sequence"))
        self.diag.clear_errors()
        outage_start = rospy.get_time()
        self.assertTrue(self.set_link(False).success)
        self.wait_for(lambda: self.diag.error_since("ardrone_driver: link") is not None, 2.0,
                      "the driver's link diagnostics at ERROR")
        detected = self.diag.error_since("ardrone_driver: link") - outage_start
        rospy.loginfo("link loss reported %.3f s after the outage began", detected)
        self.assertLess(detected, 1.0, "link lost reported after %.2f s" % detected)
        self.assertIn("lost", self.diag.get("ardrone_driver: link").message)
        rospy.sleep(max(0.0, 1.3 - (rospy.get_time() - outage_start)))  # shorter than general:com_watchdog (2 s)

        # Back: navdata flows again, the drone hovers on a fresh hover PCMD, still airborne.
        restored = rospy.get_time()
        self.assertTrue(self.set_link(True).success)
        self.wait_for(lambda: len(self.navdata.stamped_between(restored, restored + 60.0)) > 100, 5.0,
                      "navdata flowing again")
        self.wait_for(lambda: self.link_level() == DiagnosticStatus.OK, 5.0, "the driver's link OK again")
        rospy.sleep(2.0)
        emulator = "ardrone_emulator: ardrone_emulator"
        self.assertEqual(self.diag.value(emulator, "last PCMD flag"), "0", "hover command on the wire")
        for key in ("last PCMD roll", "last PCMD pitch", "last PCMD gaz", "last PCMD yaw"):
            self.assertEqual(float(self.diag.value(emulator, key)), 0.0, key)
        self.assertGreater(int(self.diag.value(emulator, "last PCMD sequence")), pcmd_sequence_before,
                           "a PCMD sent after the link came back")
        self.assertEqual(self.diag.value(emulator, "com lost events"), "0", "the outage was shorter than COM_LOST")
        self.assertGreaterEqual(int(self.diag.value(emulator, "com watchdog events")), 1)
        self.assertTrue(self.navdata.last().flying)
        self.assertGreater(self.pose()[2], 0.5, "still in the air")

        # The hover brakes the drone to a stop; on a loaded machine the emulator's physics may run late,
        # so wait for the event (below 0.15 m/s) rather than assert at a fixed wall time.
        def speed():
            return math.hypot(self.truth.last().twist.twist.linear.x, self.truth.last().twist.twist.linear.y)
        self.wait_for(lambda: speed() < 0.15, 6.0, "hovering: horizontal speed below 0.15 m/s")

        # Landing: ground truth back on the floor.
        self.land.publish(Empty())
        self.wait_for(lambda: not self.navdata.last().flying, 8.0, "navdata not flying")
        self.wait_for(lambda: abs(self.pose()[2] - z_ground) < 0.02, 8.0, "ground truth back on the floor")


if __name__ == "__main__":
    rostest.rosrun("ardrone_driver", "emulator_flight", EmulatorFlight)
