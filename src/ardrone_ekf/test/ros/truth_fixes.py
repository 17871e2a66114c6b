#!/usr/bin/python3
"""Stands in for the localizer in the EKF's simulator tests: every ~period_s it takes a sample of
/ground_truth/odometry and publishes it ~latency_s later (sim time) on /localizer/pose, stamped with
the sample's own stamp (the camera frame's), with a realistic covariance and, if ~noise_enabled,
Gaussian noise of that covariance (seeded by ~seed).
"""
import collections
import math
import random

import rospy
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Odometry


class TruthFixes:
    def __init__(self):
        self.period_s = rospy.get_param("~period_s", 1.0)
        self.latency_s = rospy.get_param("~latency_s", 0.1)
        self.sigma_xy_m = rospy.get_param("~sigma_xy_m", 0.01)
        self.sigma_yaw_rad = rospy.get_param("~sigma_yaw_rad", 0.01)
        self.noise_enabled = rospy.get_param("~noise_enabled", True)
        self.min_altitude_m = rospy.get_param("~min_altitude_m", 0.3)
        self.rng = random.Random(rospy.get_param("~seed", 1))
        self.pending = collections.deque()
        self.last_sample = None
        self.published = 0
        self.pub = rospy.Publisher("/localizer/pose", PoseWithCovarianceStamped, queue_size=10)
        self.sub = rospy.Subscriber("/ground_truth/odometry", Odometry, self.on_truth, queue_size=200)

    def on_truth(self, msg):
        stamp = msg.header.stamp
        # A bag loop or a restarted simulator: start over.
        if self.last_sample is not None and stamp < self.last_sample:
            self.pending.clear()
            self.last_sample = None
        # Release the fixes whose latency has passed, in sim time as the truth stream tells it.
        while self.pending and self.pending[0][0] <= stamp:
            self.pub.publish(self.pending.popleft()[1])
            self.published += 1
        # Like the localizer, only fix while flying (the bottom camera sees the floor).
        if msg.pose.pose.position.z < self.min_altitude_m:
            return
        if self.last_sample is None or (stamp - self.last_sample).to_sec() >= self.period_s - 1e-6:
            self.last_sample = stamp
            self.pending.append((stamp + rospy.Duration(self.latency_s), self.fix_of(msg)))

    def fix_of(self, msg):
        fix = PoseWithCovarianceStamped()
        fix.header.stamp = msg.header.stamp
        fix.header.frame_id = msg.header.frame_id or "map"
        q = msg.pose.pose.orientation
        yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
        dx = dy = dyaw = 0.0
        if self.noise_enabled:
            dx = self.rng.gauss(0.0, self.sigma_xy_m)
            dy = self.rng.gauss(0.0, self.sigma_xy_m)
            dyaw = self.rng.gauss(0.0, self.sigma_yaw_rad)
        fix.pose.pose.position.x = msg.pose.pose.position.x + dx
        fix.pose.pose.position.y = msg.pose.pose.position.y + dy
        fix.pose.pose.position.z = msg.pose.pose.position.z
        fix.pose.pose.orientation.z = math.sin((yaw + dyaw) / 2.0)
        fix.pose.pose.orientation.w = math.cos((yaw + dyaw) / 2.0)
        cov = [0.0] * 36
        cov[0] = cov[7] = self.sigma_xy_m ** 2
        cov[14] = cov[21] = cov[28] = 1e6  # z, roll, pitch: not measured
        cov[35] = self.sigma_yaw_rad ** 2
        fix.pose.covariance = cov
        return fix


def main():
    rospy.init_node("truth_fixes")
    TruthFixes()
    rospy.spin()


if __name__ == "__main__":
    main()
