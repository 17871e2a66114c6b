#!/usr/bin/python3
"""rostest checker of ardrone_ekf_node's timer publishing mode (publish_rate_hz > 0): drives /clock and
synthetic 200 Hz /ardrone/imu and /ardrone/velocity (forward ~speed, map yaw 0) plus 25 Hz sonar for
~duration_s of sim time, then asserts that /ardrone_ekf/odometry and tf odom -> base_link come at
~rate_hz of sim time (not at the velocity rate), with increasing stamps, and that the published pose
follows the integrated path.
"""
import math
import statistics
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, Range
from tf2_msgs.msg import TFMessage

DT = 0.005
T0 = 10.0


class TimerPublishingCheck(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.odometry = []  # (stamp, x, y)
        self.tf_stamps = []
        self.clock_pub = rospy.Publisher("/clock", Clock, queue_size=10)
        self.imu_pub = rospy.Publisher("/ardrone/imu", Imu, queue_size=100)
        self.vel_pub = rospy.Publisher("/ardrone/velocity", TwistWithCovarianceStamped, queue_size=100)
        self.sonar_pub = rospy.Publisher("/ardrone/sonar", Range, queue_size=20)
        rospy.Subscriber("/ardrone_ekf/odometry", Odometry, self.on_odometry, queue_size=1000)
        rospy.Subscriber("/tf", TFMessage, self.on_tf, queue_size=1000)

    def on_odometry(self, msg):
        with self.lock:
            p = msg.pose.pose.position
            self.odometry.append((msg.header.stamp.to_sec(), p.x, p.y))

    def on_tf(self, msg):
        with self.lock:
            for t in msg.transforms:
                if t.child_frame_id == "base_link":
                    self.tf_stamps.append(t.header.stamp.to_sec())

    def publish(self, t, speed, k):
        stamp = rospy.Time.from_sec(t)
        self.clock_pub.publish(Clock(clock=stamp))
        imu = Imu()
        imu.header.stamp = stamp
        imu.header.frame_id = "base_link"
        imu.orientation.w = 1.0
        imu.orientation_covariance = [1e-6, 0, 0, 0, 1e-6, 0, 0, 0, 1e-6]
        imu.angular_velocity_covariance = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
        imu.linear_acceleration.z = 9.80665
        self.imu_pub.publish(imu)
        vel = TwistWithCovarianceStamped()
        vel.header.stamp = stamp
        vel.header.frame_id = "base_link"
        vel.twist.twist.linear.x = speed
        cov = [0.0] * 36
        cov[0] = cov[7] = cov[14] = 4e-4
        vel.twist.covariance = cov
        self.vel_pub.publish(vel)
        if k % 8 == 0:
            r = Range()
            r.header.stamp = stamp
            r.header.frame_id = "sonar_link"
            r.min_range = 0.05
            r.max_range = 6.0
            r.range = 0.77
            self.sonar_pub.publish(r)

    def wait_for_node(self):
        """Waits (wall time: sim time stands still until /clock moves) for the node's subscriptions."""
        deadline = time.time() + 30.0
        while time.time() < deadline:
            self.clock_pub.publish(Clock(clock=rospy.Time.from_sec(T0)))
            if self.vel_pub.get_num_connections() > 0 and self.imu_pub.get_num_connections() > 0:
                return True
            time.sleep(0.05)
        return False

    def published(self):
        with self.lock:
            return bool(self.odometry)

    def wait_for_stamp(self, stamp, timeout_s):
        """Waits (wall time) until an odometry message stamped after `stamp` arrived."""
        deadline = time.time() + timeout_s
        while True:
            with self.lock:
                if self.odometry and self.odometry[-1][0] > stamp:
                    return True
            if time.time() >= deadline:
                return False
            time.sleep(0.001)

    def test_timer_rate(self):
        rate_hz = rospy.get_param("~rate_hz", 50.0)
        speed = rospy.get_param("~speed", 0.4)
        duration_s = rospy.get_param("~duration_s", 6.0)
        initial_x = rospy.get_param("~initial_x", 1.0)
        self.assertTrue(self.wait_for_node(), "ardrone_ekf_node did not subscribe to its inputs")
        steps = int(round(duration_s / DT))
        late = 0
        for k in range(1, steps + 1):
            t = T0 + k * DT
            self.publish(t, speed, k)
            time.sleep(0.002)
            # Lockstep with the node: once it publishes, sim time moves on only when the node's timer has
            # had its turn in the last period, so a loaded machine slows the run down instead of making the
            # node skip timer periods (which a fixed-pace /clock did: fewer messages in the window). A node
            # that does not publish at rate_hz stops the waiting after 5 misses and fails the count below.
            # The lockstep starts with the node's first message (before it, the node is still starting) and
            # allows one step more than a period: /clock in ns may fall a hair short of the timer's due time.
            if late < 5 and self.published() and not self.wait_for_stamp(t - 1.0 / rate_hz - 1.5 * DT, 2.0):
                late += 1
        time.sleep(1.0)
        t_end = T0 + steps * DT
        with self.lock:
            odometry = list(self.odometry)
            tf_stamps = list(self.tf_stamps)
        window = (T0 + 1.0, t_end - 0.5)
        inside = [o for o in odometry if window[0] <= o[0] < window[1]]
        expected = rate_hz * (window[1] - window[0])
        figures = "%d odometry messages in [%.1f, %.1f) s, expected %.0f; %d in all; %d periods missed the lockstep" % (
            len(inside), window[0], window[1], expected, len(odometry), late)
        print("timer publishing: " + figures)
        self.assertGreater(len(inside), 0.9 * expected, figures)
        self.assertLess(len(inside), 1.1 * expected, figures)
        stamps = [o[0] for o in odometry]
        self.assertTrue(all(b > a for a, b in zip(stamps, stamps[1:])), "odometry stamps do not increase")
        spacing = statistics.median(b - a for a, b in zip(stamps, stamps[1:]))
        self.assertAlmostEqual(spacing, 1.0 / rate_hz, delta=0.1 / rate_hz, msg="median spacing %.4f s" % spacing)
        tf_inside = [s for s in tf_stamps if window[0] <= s < window[1]]
        self.assertGreater(len(tf_inside), 0.9 * expected, "%d tf odom -> base_link in the window" % len(tf_inside))
        self.assertLess(len(tf_inside), 1.1 * expected, "%d tf odom -> base_link in the window" % len(tf_inside))
        # The pose follows the path x = initial_x + speed * (t - T0).
        worst = max(abs(o[1] - (initial_x + speed * (o[0] - T0))) for o in inside)
        self.assertLess(worst, 0.01, "odometry leaves the integrated path by %.4f m" % worst)
        self.assertTrue(all(math.isfinite(o[2]) for o in inside))


if __name__ == "__main__":
    rospy.init_node("timer_publishing_check")
    rostest.rosrun("ardrone_ekf", "timer_publishing_check", TimerPublishingCheck, sys.argv)
