#!/usr/bin/python3
"""Checker of sim_closed_loop.test: the EKF's horizontal error against ground truth per round of the
autopilot's flight ("... target k/M ...": round r ends when k first passes r * M / rounds), with the
drone above 0.3 m, and the fraction of /localizer/result frames that gave a fix. Waits for
/autopilot/done, then asserts each round's RMS below ~max_rms_xy_m, the last round's at most
~max_growth times the first's, and the last round localized on at least ~min_localized_fraction."""
import bisect
import math
import re
import sys
import threading
import time
import unittest

import rospy
import rostest
from ardrone_msgs.msg import LocalizationResult
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool, String

TARGET = re.compile(r"target (\d+)/(\d+)")


class Flight:
    def __init__(self, rounds):
        self.lock = threading.Lock()
        self.rounds = rounds
        self.round = 0
        self.truth_t, self.truth = [], []
        self.errors = [[] for _ in range(rounds)]
        self.frames = [0] * rounds
        self.fixes = [0] * rounds
        self.done = None

    def on_truth(self, msg):
        t = msg.header.stamp.to_sec()
        with self.lock:
            if self.truth_t and t <= self.truth_t[-1]:
                return
            p = msg.pose.pose.position
            self.truth_t.append(t)
            self.truth.append((p.x, p.y, p.z))

    def on_estimate(self, msg):
        t = msg.header.stamp.to_sec()
        with self.lock:
            i = bisect.bisect_left(self.truth_t, t)
            if i == 0 or i >= len(self.truth_t) or self.truth_t[i] - self.truth_t[i - 1] > 0.1:
                return
            a = (t - self.truth_t[i - 1]) / (self.truth_t[i] - self.truth_t[i - 1])
            tr = [self.truth[i - 1][k] + a * (self.truth[i][k] - self.truth[i - 1][k]) for k in range(3)]
            if tr[2] < 0.3:
                return
            p = msg.pose.pose.position
            self.errors[self.round].append(math.hypot(p.x - tr[0], p.y - tr[1]))

    def on_status(self, msg):
        m = TARGET.search(msg.data)
        if not m:
            return
        k, n = int(m.group(1)), int(m.group(2))
        with self.lock:
            while self.round + 1 < self.rounds and k > (self.round + 1) * n / float(self.rounds):
                self.round += 1

    def on_result(self, msg):
        with self.lock:
            self.frames[self.round] += 1
            self.fixes[self.round] += 1 if msg.success else 0

    def on_done(self, msg):
        with self.lock:
            self.done = msg.data


class SimClosedLoop(unittest.TestCase):
    def test_error_stays_low_and_flat(self):
        rounds = rospy.get_param("~rounds", 2)
        flight = Flight(rounds)
        rospy.Subscriber("/ground_truth/odometry", Odometry, flight.on_truth, queue_size=500)
        rospy.Subscriber("/ardrone_ekf/odometry", Odometry, flight.on_estimate, queue_size=500)
        rospy.Subscriber("/autopilot/status", String, flight.on_status, queue_size=50)
        rospy.Subscriber("/localizer/result", LocalizationResult, flight.on_result, queue_size=50)
        rospy.Subscriber("/autopilot/done", Bool, flight.on_done, queue_size=1)
        deadline = rospy.get_param("~timeout_s", 400.0)
        wall = time.time()
        while flight.done is None and time.time() - wall < deadline and not rospy.is_shutdown():
            time.sleep(0.5)
        self.assertTrue(flight.done, "the flight did not finish as planned (done = %s)" % flight.done)
        with flight.lock:
            rms = [math.sqrt(sum(e * e for e in r) / len(r)) if r else float("nan") for r in flight.errors]
            localized = [f / float(n) if n else 0.0 for f, n in zip(flight.fixes, flight.frames)]
        for n, (r, loc) in enumerate(zip(rms, localized), start=1):
            sys.stderr.write("round %d: horizontal RMS error %.4f m, localized %.3f\n" % (n, r, loc))
        for n, r in enumerate(rms, start=1):
            self.assertLess(r, rospy.get_param("~max_rms_xy_m", 0.10), "round %d RMS %.4f m" % (n, r))
        # Growth: at most max_growth times round 1, or round 1 plus max_growth_m, whichever is larger. At a
        # round-1 error of a few cm the ratio is run-to-run noise (the mapping round depends on the
        # autopilot's timing); dead reckoning grows by 8-10 cm from round 1 to round 2.
        allowed = max(rospy.get_param("~max_growth", 1.5) * rms[0], rms[0] + rospy.get_param("~max_growth_m", 0.0))
        self.assertLess(rms[-1], allowed, "the error grows: %s" % rms)
        self.assertGreater(localized[-1], rospy.get_param("~min_localized_fraction", 0.5))


if __name__ == "__main__":
    rospy.init_node("localizer_sim_round_check")
    rostest.rosrun("localizer", "sim_closed_loop", SimClosedLoop)
