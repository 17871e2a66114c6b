#!/usr/bin/python3
"""rostest checker of the EKF on the simulator: compares /ardrone_ekf/odometry with
/ground_truth/odometry over a flight of ~rounds 8-shape rounds flown by ardrone_autopilot, and asserts
  mode "drift" (no localization): the error at the end of the flight is larger than at the end of
             round 1, and the RMS error of the last round larger than that of the first (the
             dead-reckoning drift grows, as the paper's Figure 13 dashed lines);
  mode "fixed" (fixes on /localizer/pose): between the first and the last fix, the RMS horizontal
             error is below ~max_rms_error_m and no fix is rejected; and the error is compared with
             the floor the inputs allow: an oracle that, whenever a fix arrives (~fix_latency_s after
             its stamp), resets to the exact true position at the fix's stamp and then integrates
             /ardrone/velocity rotated by the true yaw. The EKF's 95th percentile must not exceed
             ~max_oracle_ratio times the oracle's (it has less: a fix with 1 cm sigma, its own yaw).
Rounds are counted from the autopilot's status ("<state> target k/N ..."): round r ends when the
target index first passes r * N / rounds. The figures are printed and, with ~results, written as JSON
(~trace: every matched sample as text).
"""
import bisect
import json
import math
import re
import sys
import threading
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool, String

TARGET = re.compile(r"target (\d+)/(\d+)")


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def add_spread(figures, prefix, errors):
    """RMS, 95th percentile and maximum of errors (m) as figures <prefix>_{rms,p95,max}_error_xy_m."""
    errors = sorted(errors)
    figures[prefix + "_rms_error_xy_m"] = math.sqrt(sum(h * h for h in errors) / len(errors))
    figures[prefix + "_p95_error_xy_m"] = errors[int(0.95 * (len(errors) - 1))]
    figures[prefix + "_max_error_xy_m"] = errors[-1]


class Flight:
    """Truth and estimate streams, matched by stamp (truth interpolated linearly)."""

    def __init__(self, rounds, min_altitude_m):
        self.lock = threading.Lock()
        self.rounds = rounds
        self.min_altitude_m = min_altitude_m
        self.truth_t = []
        self.truth = []
        self.errors = []  # (t, ex, ey, ez, eyaw, flying)
        self.round_end_t = {}
        self.done = False
        self.status = ""
        self.diagnostics = {}
        self.fix_t = []
        self.velocity = []  # (t, vx, vy) in the heading frame, as /ardrone/velocity reports it

    def on_truth(self, msg):
        t = msg.header.stamp.to_sec()
        p = msg.pose.pose.position
        with self.lock:
            if self.truth_t and t <= self.truth_t[-1]:
                return
            self.truth_t.append(t)
            self.truth.append((p.x, p.y, p.z, yaw_of(msg.pose.pose.orientation)))

    def truth_at(self, t):
        i = bisect.bisect_left(self.truth_t, t)
        if i == 0 or i >= len(self.truth_t):
            return None
        t0, t1 = self.truth_t[i - 1], self.truth_t[i]
        if t1 - t0 > 0.1:
            return None
        a = (t - t0) / (t1 - t0) if t1 > t0 else 0.0
        s0, s1 = self.truth[i - 1], self.truth[i]
        dyaw = math.atan2(math.sin(s1[3] - s0[3]), math.cos(s1[3] - s0[3]))
        return tuple(s0[k] + a * (s1[k] - s0[k]) for k in range(3)) + (s0[3] + a * dyaw,)

    def on_estimate(self, msg):
        t = msg.header.stamp.to_sec()
        p = msg.pose.pose.position
        with self.lock:
            truth = self.truth_at(t)
            if truth is None:
                return
            eyaw = yaw_of(msg.pose.pose.orientation) - truth[3]
            eyaw = math.atan2(math.sin(eyaw), math.cos(eyaw))
            flying = truth[2] > self.min_altitude_m
            self.errors.append((t, p.x - truth[0], p.y - truth[1], p.z - truth[2], eyaw, flying, truth[0], truth[1]))

    def on_status(self, msg):
        with self.lock:
            self.status = msg.data
            m = TARGET.search(msg.data)
            if not m or not self.errors:
                return
            k, n = int(m.group(1)), int(m.group(2))
            per_round = n / float(self.rounds)
            for r in range(1, self.rounds):
                if r not in self.round_end_t and k > r * per_round:
                    self.round_end_t[r] = self.errors[-1][0]

    def on_fix(self, msg):
        with self.lock:
            self.fix_t.append(msg.header.stamp.to_sec())

    def on_velocity(self, msg):
        with self.lock:
            t = msg.header.stamp.to_sec()
            if self.velocity and t <= self.velocity[-1][0]:
                return
            v = msg.twist.twist.linear
            self.velocity.append((t, v.x, v.y))

    def oracle_errors(self, samples, fix_latency_s):
        """Horizontal error of the reset-at-fix dead-reckoning oracle at each sample time."""
        # Cumulative world-frame displacement integrated from the reported velocity, rotated by the
        # true yaw (rectangle rule at the 200 Hz velocity rate).
        times, px, py = [], [], []
        x = y = 0.0
        for i, (t, vx, vy) in enumerate(self.velocity):
            if i > 0:
                dt = t - self.velocity[i - 1][0]
                truth = self.truth_at(t)
                if truth is not None and dt < 0.1:
                    c, s = math.cos(truth[3]), math.sin(truth[3])
                    x += (c * vx - s * vy) * dt
                    y += (s * vx + c * vy) * dt
            times.append(t)
            px.append(x)
            py.append(y)

        def displacement(t):
            i = max(0, min(len(times) - 1, bisect.bisect_right(times, t) - 1))
            return px[i], py[i]

        arrivals = [f + fix_latency_s for f in self.fix_t]
        errors = []
        for e in samples:
            k = bisect.bisect_right(arrivals, e[0]) - 1
            if k < 0:
                continue
            origin = self.truth_at(self.fix_t[k])
            if origin is None:
                continue
            d0 = displacement(self.fix_t[k])
            d1 = displacement(e[0])
            errors.append(math.hypot(origin[0] + d1[0] - d0[0] - e[6], origin[1] + d1[1] - d0[1] - e[7]))
        return errors

    def on_diagnostics(self, msg):
        with self.lock:
            for status in msg.status:
                if status.name.startswith("ardrone_ekf: "):
                    name = status.name[len("ardrone_ekf: "):]
                    self.diagnostics[name] = {kv.key: kv.value for kv in status.values}

    def counter(self, status, key):
        try:
            return float(self.diagnostics.get(status, {}).get(key, "nan"))
        except ValueError:
            return float("nan")

    def on_done(self, msg):
        if msg.data:
            with self.lock:
                self.done = True

    def error_at(self, t):
        best = min(self.errors, key=lambda e: abs(e[0] - t))
        return best


class SimDriftCheck(unittest.TestCase):
    def test_flight(self):
        mode = rospy.get_param("~mode", "drift")
        rounds = rospy.get_param("~rounds", 2)
        max_rms_error_m = rospy.get_param("~max_rms_error_m", 0.02)
        max_oracle_ratio = rospy.get_param("~max_oracle_ratio", 1.25)
        # Dead reckoning over two rounds drifts 0.2 m (measured); the EKF's own 3 sigma after two rounds is
        # about 0.75 m. Beyond max_drift_error_m the filter diverges rather than drifts.
        max_drift_error_m = rospy.get_param("~max_drift_error_m", 1.0)
        fix_latency_s = rospy.get_param("~fix_latency_s", 0.1)
        timeout_s = rospy.get_param("~timeout_s", 400.0)
        results = rospy.get_param("~results", "")
        flight = Flight(rounds, rospy.get_param("~min_altitude_m", 0.3))
        rospy.Subscriber("/ground_truth/odometry", Odometry, flight.on_truth, queue_size=500)
        rospy.Subscriber("/ardrone_ekf/odometry", Odometry, flight.on_estimate, queue_size=500)
        rospy.Subscriber("/autopilot/status", String, flight.on_status, queue_size=50)
        rospy.Subscriber("/autopilot/done", Bool, flight.on_done, queue_size=1)
        rospy.Subscriber("/diagnostics", DiagnosticArray, flight.on_diagnostics, queue_size=50)
        rospy.Subscriber("/localizer/pose", PoseWithCovarianceStamped, flight.on_fix, queue_size=50)
        rospy.Subscriber("/ardrone/velocity", TwistWithCovarianceStamped, flight.on_velocity, queue_size=500)
        trace = rospy.get_param("~trace", "")

        start = rospy.Time.now()
        while not rospy.is_shutdown() and not flight.done:
            rospy.sleep(0.5)
            if start.is_zero():
                start = rospy.Time.now()
            elif (rospy.Time.now() - start).to_sec() > timeout_s:
                break
        with flight.lock:
            self.assertTrue(flight.done, "the autopilot did not finish within %.0f s (status: %s)"
                            % (timeout_s, flight.status))
            airborne = [e for e in flight.errors if e[5]]
            self.assertGreater(len(airborne), 1000, "too few matched estimate/truth samples while flying")
            self.assertIn(1, flight.round_end_t, "the end of round 1 was not seen in the autopilot status")
            end1 = flight.error_at(flight.round_end_t[1])
            end = airborne[-1]
            horiz = [math.hypot(e[1], e[2]) for e in airborne]
            figures = {
                "mode": mode,
                "rounds": rounds,
                "round1_end_t_s": end1[0],
                "round1_end_error_xy_m": math.hypot(end1[1], end1[2]),
                "round1_end_error_z_m": abs(end1[3]),
                "end_t_s": end[0],
                "end_error_xy_m": math.hypot(end[1], end[2]),
                "end_error_z_m": abs(end[3]),
                "end_error_yaw_rad": abs(end[4]),
                "max_error_xy_m": max(horiz),
                "rms_error_xy_m": math.sqrt(sum(h * h for h in horiz) / len(horiz)),
                "max_error_z_m": max(abs(e[3]) for e in airborne),
                "samples": len(airborne),
                "fixes_applied": flight.counter("localizer pose", "applied"),
                "fixes_rejected": flight.counter("localizer pose", "rejected"),
                "velocity_rejected": flight.counter("velocity", "rejected"),
                "sonar_surface_steps": flight.counter("sonar", "surface steps"),
                "velocity_last_problem": flight.diagnostics.get("velocity", {}).get("last problem", ""),
                "imu_last_problem": flight.diagnostics.get("imu", {}).get("last problem", ""),
                "sonar_last_problem": flight.diagnostics.get("sonar", {}).get("last problem", ""),
            }
            for r in range(1, rounds + 1):
                t0 = flight.round_end_t.get(r - 1, airborne[0][0])
                t1 = flight.round_end_t.get(r, end[0] + 1.0)
                part = [math.hypot(e[1], e[2]) for e in airborne if t0 <= e[0] < t1]
                if part:
                    figures["round%d_rms_error_xy_m" % r] = math.sqrt(sum(h * h for h in part) / len(part))
                    figures["round%d_max_error_xy_m" % r] = max(part)
            if trace:
                with open(trace, "w") as f:
                    for e in flight.errors:
                        f.write("%.3f %.4f %.4f %.4f %.4f %d %.4f %.4f\n" % e)
            if flight.fix_t:
                in_window = [e for e in airborne if flight.fix_t[0] <= e[0] <= flight.fix_t[-1]]
                figures["fixes_received"] = len(flight.fix_t)
                add_spread(figures, "with_fixes", [math.hypot(e[1], e[2]) for e in in_window])
                oracle = flight.oracle_errors(in_window, fix_latency_s)
                if oracle:
                    add_spread(figures, "oracle", oracle)
                    figures["oracle_samples"] = len(oracle)
        print("EKF on the simulator (%s): %s" % (mode, json.dumps(figures, sort_keys=True)))
        if results:
            with open(results, "w") as f:
                json.dump(figures, f, indent=2, sort_keys=True)
        if mode == "drift":
            self.assertGreater(figures["end_error_xy_m"] + figures["end_error_z_m"],
                               figures["round1_end_error_xy_m"] + figures["round1_end_error_z_m"],
                               "dead-reckoning error did not grow from round 1 to the end: %s" % figures)
            self.assertGreater(figures["round%d_rms_error_xy_m" % rounds], figures["round1_rms_error_xy_m"],
                               "the last round's RMS error is not above the first's: %s" % figures)
            self.assertLess(figures["max_error_xy_m"], max_drift_error_m,
                            "dead-reckoning error beyond %.2f m: the EKF diverges: %s" % (max_drift_error_m, figures))
        else:
            self.assertGreater(figures.get("fixes_received", 0), 60, "too few fixes: %s" % figures)
            self.assertEqual(figures["fixes_rejected"], 0.0, "fixes were rejected: %s" % figures)
            self.assertLess(figures["with_fixes_rms_error_xy_m"], max_rms_error_m,
                            "with fixes the RMS horizontal error is %.3f m: %s"
                            % (figures["with_fixes_rms_error_xy_m"], figures))
            self.assertGreater(figures.get("oracle_samples", 0), 1000, "too few oracle samples: %s" % figures)
            self.assertLess(figures["with_fixes_p95_error_xy_m"], max_oracle_ratio * figures["oracle_p95_error_xy_m"],
                            "the EKF's 95th percentile is more than %.2f x the reset-at-fix oracle's: %s"
                            % (max_oracle_ratio, figures))


if __name__ == "__main__":
    rospy.init_node("sim_drift_check")
    rostest.rosrun("ardrone_ekf", "sim_drift_check", SimDriftCheck, sys.argv)
