#!/usr/bin/python3
"""Contract of ardrone_sim_node: the driver's topics with their types, frame ids and rates, /clock,
the static sensor mounts, take-off to a flying navdata state, cmd_vel forward moving the ground
truth forward (+x of base_link) with the velocity topic agreeing within the noise, the hover
rule for NaN and for a cmd_vel timeout, the camera services, landing and the emergency toggle, and
what /diagnostics then reports.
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
import tf2_ros
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist, TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, Imu, MagneticField, Range
from std_msgs.msg import Empty
from std_srvs.srv import Empty as EmptySrv

# catkin caches the test environment at the first CMake configure, before any message package's
# Python code exists in the devel space, so a first `run_tests` after a fresh configure runs with
# an empty PYTHONPATH. The devel spaces are on CMAKE_PREFIX_PATH either way.
for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
    site = os.path.join(prefix, "lib", "python3", "dist-packages")
    if prefix and os.path.isdir(site) and site not in sys.path:
        sys.path.append(site)
from ardrone_msgs.msg import Navdata  # noqa: E402 (needs the path above)
from ardrone_msgs.srv import CamSelect  # noqa: E402

TOPICS = {
    "/ardrone/navdata": (Navdata, "ardrone_msgs/Navdata", "base_link"),
    "/ardrone/imu": (Imu, "sensor_msgs/Imu", "base_link"),
    "/ardrone/velocity": (TwistWithCovarianceStamped, "geometry_msgs/TwistWithCovarianceStamped", "base_link"),
    "/ardrone/sonar": (Range, "sensor_msgs/Range", "sonar_link"),
    "/ardrone/mag": (MagneticField, "sensor_msgs/MagneticField", "base_link"),
    "/ardrone/bottom/image_raw": (Image, "sensor_msgs/Image", "bottom_camera"),
    "/ardrone/bottom/camera_info": (CameraInfo, "sensor_msgs/CameraInfo", "bottom_camera"),
    "/ground_truth/odometry": (Odometry, "nav_msgs/Odometry", "map"),
}
CTRL_LANDED, CTRL_FLYING, CTRL_HOVERING = 2, 3, 4


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class Recorder(object):
    """Keeps the latest message and every message of a topic with its receive sim time."""

    def __init__(self, topic, msg_type):
        self.lock = threading.Lock()
        self.msgs = []
        self.sub = rospy.Subscriber(topic, msg_type, self.callback, queue_size=1000)

    def callback(self, msg):
        with self.lock:
            self.msgs.append(msg)

    def last(self):
        with self.lock:
            return self.msgs[-1] if self.msgs else None

    def since(self, stamp):
        with self.lock:
            return [m for m in self.msgs if m.header.stamp >= stamp]


class CountingPublisher(object):
    """A publisher that counts what it sent, so the node's received counter can be checked exactly."""

    def __init__(self, topic, msg_type, queue_size):
        self.pub = rospy.Publisher(topic, msg_type, queue_size=queue_size)
        self.sent = 0

    def publish(self, msg):
        self.pub.publish(msg)
        self.sent += 1


class SimContract(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_contract_test")
        cls.rec = {topic: Recorder(topic, spec[0]) for topic, spec in TOPICS.items()}
        cls.rec["/ardrone/front/image_raw"] = Recorder("/ardrone/front/image_raw", Image)
        cls.cmd = CountingPublisher("/cmd_vel", Twist, queue_size=10)
        cls.takeoff = rospy.Publisher("/ardrone/takeoff", Empty, queue_size=1, latch=False)
        cls.land = rospy.Publisher("/ardrone/land", Empty, queue_size=1)
        cls.reset = rospy.Publisher("/ardrone/reset", Empty, queue_size=1)
        rospy.wait_for_message("/clock", Clock, timeout=30.0)
        rospy.wait_for_message("/ardrone/navdata", Navdata, timeout=30.0)

    def navdata(self):
        return self.rec["/ardrone/navdata"].last()

    def wait_for(self, predicate, sim_timeout, what):
        deadline = rospy.Time.now() + rospy.Duration(sim_timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            if predicate():
                return
            rospy.sleep(0.02)
        self.fail("timed out after %.1f s of sim time waiting for %s" % (sim_timeout, what))

    def send(self, publisher, msg, count=5):
        for _ in range(count):
            publisher.publish(msg)
            rospy.sleep(0.02)

    def test_1_clock_topics_frames(self):
        c0 = rospy.wait_for_message("/clock", Clock, timeout=5.0).clock
        rospy.sleep(0.5)
        c1 = rospy.wait_for_message("/clock", Clock, timeout=5.0).clock
        self.assertGreater(c1, c0, "/clock advances")
        published = dict(rospy.get_published_topics())
        for topic, (_, type_name, frame) in TOPICS.items():
            self.assertEqual(published.get(topic), type_name, topic)
            msg = rospy.wait_for_message(topic, TOPICS[topic][0], timeout=10.0)
            self.assertEqual(msg.header.frame_id, frame, topic)
        odom = rospy.wait_for_message("/ground_truth/odometry", Odometry, timeout=5.0)
        self.assertEqual(odom.child_frame_id, "base_link")
        image = rospy.wait_for_message("/ardrone/bottom/image_raw", Image, timeout=5.0)
        self.assertEqual((image.width, image.height, image.encoding), (320, 240, "rgb8"))
        self.assertEqual(len(image.data), 320 * 240 * 3)
        info = rospy.wait_for_message("/ardrone/bottom/camera_info", CameraInfo, timeout=5.0)
        self.assertAlmostEqual(info.K[0], 160.0 / math.tan(math.radians(32.0)), places=6)
        sonar = rospy.wait_for_message("/ardrone/sonar", Range, timeout=5.0)
        self.assertEqual(sonar.radiation_type, Range.ULTRASOUND)
        self.assertAlmostEqual(sonar.field_of_view, 0.52, places=5)

    def test_2_rates_and_static_tf(self):
        start = rospy.Time.now()
        rospy.sleep(2.0)
        end = rospy.Time.now()
        span = (end - start).to_sec()
        expected = {"/ardrone/navdata": 200.0, "/ardrone/imu": 200.0, "/ardrone/velocity": 200.0,
                    "/ardrone/sonar": 25.0, "/ground_truth/odometry": 200.0, "/ardrone/bottom/image_raw": 15.0}
        for topic, rate in expected.items():
            msgs = [m for m in self.rec[topic].since(start) if m.header.stamp < end]
            measured = len(msgs) / span
            # Approximate only: frames are delayed by the video latency and some are dropped.
            self.assertGreater(measured, 0.6 * rate, "%s at %.1f Hz" % (topic, measured))
            self.assertLess(measured, 1.3 * rate, "%s at %.1f Hz" % (topic, measured))
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        with open(rospy.get_param("~frames_file")) as fh:
            frames = yaml.safe_load(fh)["frames"]
        for child in ("bottom_camera", "front_camera", "sonar_link"):
            t = buf.lookup_transform("base_link", child, rospy.Time(0), rospy.Duration(5.0)).transform
            xyz, q = frames[child]["xyz"], frames[child]["xyzw"]
            self.assertAlmostEqual(t.translation.x, xyz[0], places=9)
            self.assertAlmostEqual(t.translation.z, xyz[2], places=9)
            dot = abs(t.rotation.x * q[0] + t.rotation.y * q[1] + t.rotation.z * q[2] + t.rotation.w * q[3])
            self.assertAlmostEqual(dot, 1.0, places=9, msg=child)

    def test_3_flight(self):
        self.assertEqual(self.navdata().ctrl_state_major, CTRL_LANDED)
        self.assertFalse(self.navdata().flying)
        self.send(self.takeoff, Empty(), 1)
        self.wait_for(lambda: self.navdata().ctrl_state_major == CTRL_HOVERING, 10.0, "hovering after take-off")
        self.assertTrue(self.navdata().flying)
        odom = self.rec["/ground_truth/odometry"].last()
        self.assertGreater(odom.pose.pose.position.z, 0.7)
        yaw0 = yaw_of(odom.pose.pose.orientation)
        self.assertAlmostEqual(yaw0, 0.5, delta=0.01)  # initial_pose/yaw of the .test
        p0 = odom.pose.pose.position

        # Forward: linear.x is a tilt fraction; 0.1 of 30 deg gives 0.89 m/s (eq. 18).
        forward = Twist()
        forward.linear.x = 0.1
        start = rospy.Time.now()
        while rospy.Time.now() - start < rospy.Duration(3.0):
            self.cmd.publish(forward)
            rospy.sleep(0.05)
        self.assertEqual(self.navdata().ctrl_state_major, CTRL_FLYING)
        p1 = self.rec["/ground_truth/odometry"].last().pose.pose.position
        dx, dy = p1.x - p0.x, p1.y - p0.y
        along = dx * math.cos(yaw0) + dy * math.sin(yaw0)
        across = -dx * math.sin(yaw0) + dy * math.cos(yaw0)
        self.assertGreater(along, 1.0, "moved forward along the heading (+x of base_link)")
        self.assertLess(abs(across), 0.15)
        # The velocity topic against the truth's body velocity over the last second.
        window = start + rospy.Duration(2.0)
        truth = {m.header.stamp: m.twist.twist.linear.x for m in self.rec["/ground_truth/odometry"].since(window)}
        pairs = [(m.twist.twist.linear.x, truth[m.header.stamp])
                 for m in self.rec["/ardrone/velocity"].since(window) if m.header.stamp in truth]
        self.assertGreater(len(pairs), 100)
        err = sum(v - t for v, t in pairs) / len(pairs)
        mean_truth = sum(t for _, t in pairs) / len(pairs)
        self.assertGreater(mean_truth, 0.7)
        self.assertLess(abs(err), 0.05, "velocity topic agrees with ground truth within the noise")

        # A NaN command is refused: hover.
        nan = Twist()
        nan.linear.x = float("nan")
        self.send(self.cmd, nan, 3)
        self.wait_for(lambda: self.navdata().ctrl_state_major == CTRL_HOVERING, 1.0, "hover after a NaN cmd_vel")

        # A single non-hover command, then silence: the cmd_vel timeout (0.5 s) hovers.
        turn = Twist()
        turn.angular.z = 0.2
        self.send(self.cmd, turn, 1)
        self.wait_for(lambda: self.navdata().ctrl_state_major == CTRL_FLYING, 1.0, "flying on a yaw command")
        self.wait_for(lambda: self.navdata().ctrl_state_major == CTRL_HOVERING, 2.0, "hover after the cmd_vel timeout")

        # Camera services (AR.Drone 2: channels 0 front, 1 bottom).
        rospy.wait_for_service("/ardrone/togglecam", 5.0)
        rospy.ServiceProxy("/ardrone/togglecam", EmptySrv)()
        self.wait_for(lambda: self.rec["/ardrone/front/image_raw"].last() is not None, 2.0, "front images")
        front = self.rec["/ardrone/front/image_raw"].last()
        self.assertEqual((front.header.frame_id, front.width, front.height), ("front_camera", 640, 360))
        self.assertTrue(rospy.ServiceProxy("/ardrone/setcamchannel", CamSelect)(1).result)
        switched = rospy.Time.now() + rospy.Duration(0.3)
        self.wait_for(lambda: len(self.rec["/ardrone/bottom/image_raw"].since(switched)) > 2, 2.0, "bottom again")
        rospy.ServiceProxy("/ardrone/flattrim", EmptySrv)()  # answers (ignored in flight)

        # Land, then the emergency toggle on the ground.
        self.send(self.land, Empty(), 1)
        self.wait_for(lambda: self.navdata().ctrl_state_major == CTRL_LANDED, 6.0, "landed")
        self.assertFalse(self.navdata().flying)
        self.send(self.reset, Empty(), 1)
        self.wait_for(lambda: self.navdata().emergency, 1.0, "emergency after reset")
        self.send(self.reset, Empty(), 1)
        self.wait_for(lambda: not self.navdata().emergency, 1.0, "emergency cleared by a second reset")

    def test_4_diagnostics(self):
        # After test_3: three NaN commands refused, at least one cmd_vel timeout, landed, emergency cleared.
        deadline = rospy.Time.now() + rospy.Duration(5.0)
        status = None
        while status is None and rospy.Time.now() < deadline:
            msg = rospy.wait_for_message("/diagnostics", DiagnosticArray, timeout=10.0)
            status = next((s for s in msg.status if s.name.endswith("ardrone_sim: simulation")), None)
        self.assertIsNotNone(status, "no 'ardrone_sim: simulation' status on /diagnostics")
        values = {kv.key: kv.value for kv in status.values}
        self.assertEqual(status.level, DiagnosticStatus.OK, status.message)
        self.assertEqual(status.hardware_id, "ardrone_sim")
        self.assertEqual(values["flight state"], "landed")
        self.assertGreaterEqual(int(values["cmd_vel refused (NaN/inf)"]), 3)
        self.assertGreaterEqual(int(values["cmd_vel timeouts (hover)"]), 1)
        # Every cmd_vel of test_3 is counted (how many depends on how fast this process ran), less
        # at most one publisher queue's worth lost on a stalled machine; nothing else publishes it.
        received = int(values["cmd_vel received"])
        self.assertGreater(self.cmd.sent, 20)
        self.assertLessEqual(received, self.cmd.sent)
        self.assertGreaterEqual(received, self.cmd.sent - 10)
        self.assertGreater(int(values["camera frames published"]), 10)
        self.assertEqual(float(values["requested speed (x real time, 0 = as fast as possible)"]), 2.0)
        factor = float(values["real-time factor"])
        self.assertTrue(math.isfinite(factor) and factor > 0.0, values["real-time factor"])
        self.assertLess(float(values["battery (%)"]), 100.0)  # drained by the flight

    def test_5_bad_parameters_are_fatal(self):
        node = roslib.packages.find_node("ardrone_sim", "ardrone_sim_node")[0]
        frames = "_frames_file:=" + rospy.get_param("~frames_file")
        cases = [
            (["_world_file:=/nonexistent/world.yaml", frames], "world file '/nonexistent/world.yaml': no such file"),
            (["_world_file:=/nonexistent/world.yaml", frames, "_speed:=fast"], "key 'speed' must be a number"),
            ([frames], "key 'world_file' is missing"),
        ]
        for i, (args, message) in enumerate(cases):
            r = subprocess.run([node, "__name:=bad_sim_%d" % i] + args, capture_output=True, text=True, timeout=30)
            self.assertNotEqual(r.returncode, 0, args)
            self.assertIn("FATAL", r.stderr + r.stdout, args)
            self.assertIn(message, r.stderr + r.stdout, args)


if __name__ == "__main__":
    rostest.rosrun("ardrone_sim", "sim_contract", SimContract)
