"""Writes bags exactly as ardrone_autonomy (v1.4.1) records them, from a known flight, for the bag
bridge's tests. The ardrone_autonomy/Navdata class is generated from the verbatim definition in
test/data/ardrone_autonomy/Navdata.msg (plus std_msgs/Header, as rosbag stores it), so the bags
carry that type, definition and MD5 without ardrone_autonomy installed.

The flight is given in REP-103 (the answer the bridge must give back); the drone's wire values are
derived from it with the drone's own conventions (x forward, y right, z down; theta nose-up
positive; psi clockwise; milli-degrees, mm, mm/s, milli-g, deg/s), and ardrone_autonomy's
PublishNavdata / Imu / mag formulas are applied to those (ardrone_tools/README.md, "ardrone_autonomy
bags": rotX = phi/1000, rotY = -theta/1000, rotZ = -psi/1000, vy = -vy, vz = -vz, ax = X/1000,
ay = -Y/1000, az = -Z/1000 in g, Imu acceleration = a * 9.8, gyro = (x, -y, -z) deg/s in rad/s,
altd = altitude in mm, mag = raw normalised, frames ardrone_base_link / _bottomcam)."""
import math
import os

import genpy
import genpy.dynamic
import rosbag
from geometry_msgs.msg import TransformStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Imu
from std_msgs.msg import Header
from tf2_msgs.msg import TFMessage

HERE = os.path.dirname(os.path.abspath(__file__))
NAVDATA_MSG = os.path.join(HERE, "..", "data", "ardrone_autonomy", "Navdata.msg")
G_AUTONOMY = 9.8
T0 = 1500000000.0  # a 2017 wall-clock stamp, as a real recording has


def navdata_class():
    with open(NAVDATA_MSG) as fh:
        text = fh.read()
    full = text + "\n" + "=" * 80 + "\nMSG: std_msgs/Header\n" + Header._full_text
    return genpy.dynamic.generate_dynamic("ardrone_autonomy/Navdata", full)["ardrone_autonomy/Navdata"]


def truth(t):
    """The flight at t seconds, REP-103: dict of roll, pitch, yaw (rad), heading-frame velocity
    forward/left/up (m/s), altitude (m), body specific force (m/s^2) and body rates (rad/s)."""
    yaw = 0.4 + 0.25 * t
    roll, pitch = 0.05 * math.sin(t), 0.04 * math.cos(t)
    # From hover, as a recording starts: the forward speed ramps up over 2 s.
    ramp = 0.5 * (1.0 - math.cos(math.pi * t / 2.0)) if t < 2.0 else 1.0
    v_fwd, v_left, v_up = 0.4 * ramp, 0.2 * math.sin(0.5 * t), 0.05 * math.sin(t)
    g = 9.80665
    # Gravity's reaction in the body frame of a drone tilted by roll, pitch (yaw irrelevant).
    f = (-g * math.sin(pitch), g * math.sin(roll) * math.cos(pitch), g * math.cos(roll) * math.cos(pitch))
    w = (0.05 * math.cos(t), -0.04 * math.sin(t), 0.25)
    return {"roll": roll, "pitch": pitch, "yaw": yaw, "v": (v_fwd, v_left, v_up),
            "altitude": 0.8 + 0.05 * (1.0 - math.cos(t)), "accel": f, "gyro": w}


def positions(times, step=0.001):
    """Horizontal position (m, take-off frame) at each of the increasing `times`: the heading-frame
    velocity of truth() rotated by its yaw and integrated (midpoint rule, `step` s)."""
    out, x, y, t = [], 0.0, 0.0, 0.0
    for target in times:
        while t + step <= target + 1e-12:
            s = truth(t + step / 2)
            c, d = math.cos(s["yaw"]), math.sin(s["yaw"])
            x += (c * s["v"][0] - d * s["v"][1]) * step
            y += (d * s["v"][0] + c * s["v"][1]) * step
            t += step
        out.append((x, y))
    return out


def _wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def wire(t):
    """The drone's own navdata values at t (demo block, phys_measures), from truth(t)."""
    s = truth(t)
    deg = 180.0 / math.pi
    return {
        "phi_mdeg": s["roll"] * deg * 1000.0,
        "theta_mdeg": -s["pitch"] * deg * 1000.0,
        "psi_mdeg": _wrap_deg(-s["yaw"] * deg) * 1000.0,
        "vx": s["v"][0] * 1000.0, "vy": -s["v"][1] * 1000.0, "vz": -s["v"][2] * 1000.0,
        "altitude_mm": int(round(s["altitude"] * 1000.0)),
        "accs_mg": (s["accel"][0] / 9.80665 * 1000.0, -s["accel"][1] / 9.80665 * 1000.0,
                    -s["accel"][2] / 9.80665 * 1000.0),
        "gyros_deg_s": (s["gyro"][0] * deg, -s["gyro"][1] * deg, -s["gyro"][2] * deg),
        "time_raw": ((int(t + 37) & 0x7FF) << 21) | int((t % 1.0) * 1e6),
        "mag": (120, -40, 300),
    }


def _quaternion_rpy(roll, pitch, yaw):
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def autonomy_messages(t, mode, navdata_cls, seq):
    """ardrone_autonomy's /ardrone/navdata, /ardrone/imu and /ardrone/mag for one packet at t;
    mode "demo" leaves the blocks demo mode does not send at zero (phys_measures, time, pwm,
    magneto, pressure)."""
    w = wire(t)
    stamp = genpy.Time.from_sec(T0 + t)
    full = mode == "full"
    n = navdata_cls()
    n.header.seq, n.header.stamp, n.header.frame_id = seq, stamp, "ardrone_base_link"
    n.batteryPercent = 87.0
    n.state = 3
    n.rotX = w["phi_mdeg"] / 1000.0
    n.rotY = -w["theta_mdeg"] / 1000.0
    n.rotZ = -w["psi_mdeg"] / 1000.0
    n.altd = w["altitude_mm"]
    n.vx, n.vy, n.vz = w["vx"], -w["vy"], -w["vz"]
    if full:
        n.tm = (w["time_raw"] & 0x1FFFFF) + (w["time_raw"] >> 21) * 1000000
        n.ax, n.ay, n.az = w["accs_mg"][0] / 1000.0, -w["accs_mg"][1] / 1000.0, -w["accs_mg"][2] / 1000.0
        n.motor1, n.motor2, n.motor3, n.motor4 = 150, 151, 152, 153
        n.magX, n.magY, n.magZ = w["mag"]
        n.pressure, n.temp = 101325, 253
    n.tags_count = 1
    n.tags_type, n.tags_xc, n.tags_yc = [131073], [500], [250]
    n.tags_width, n.tags_height, n.tags_orientation, n.tags_distance = [100], [80], [90.0], [150.0]

    imu = Imu()
    imu.header.seq, imu.header.stamp, imu.header.frame_id = seq, stamp, "ardrone_base_link"
    deg = math.pi / 180.0
    q = _quaternion_rpy(n.rotX * deg, n.rotY * deg, n.rotZ * deg)
    imu.orientation.x, imu.orientation.y, imu.orientation.z, imu.orientation.w = q
    imu.linear_acceleration.x, imu.linear_acceleration.y, imu.linear_acceleration.z = (
        n.ax * G_AUTONOMY, n.ay * G_AUTONOMY, n.az * G_AUTONOMY)
    if full:
        gx, gy, gz = w["gyros_deg_s"]
        imu.angular_velocity.x, imu.angular_velocity.y, imu.angular_velocity.z = gx * deg, -gy * deg, -gz * deg
    out = [("/ardrone/navdata", n), ("/ardrone/imu", imu)]
    norm = math.sqrt(sum(v * v for v in (n.magX, n.magY, n.magZ)))
    if norm > 1e-9:
        mag = Vector3Stamped()
        mag.header.stamp, mag.header.frame_id = stamp, "ardrone_base_link"
        mag.vector.x, mag.vector.y, mag.vector.z = n.magX / norm, n.magY / norm, n.magZ / norm
        out.append(("/ardrone/mag", mag))
    return out


def bottom_frame(t, calibrated, width=64, height=36):
    stamp = genpy.Time.from_sec(T0 + t)
    img = Image()
    img.header.stamp, img.header.frame_id = stamp, "ardrone_base_bottomcam"
    img.height, img.width, img.encoding, img.step = height, width, "rgb8", width * 3
    row = bytes((i * 7 + int(t * 10)) % 256 for i in range(width * 3))
    img.data = row * height
    info = CameraInfo()
    info.header = img.header
    info.width, info.height = width, height
    if calibrated:
        info.distortion_model = "plumb_bob"
        info.D = [0.018, 0.052, 0.0, 0.0, 0.0]
        info.K = [70.05, 0.0, 31.95, 0.0, 70.17, 21.87, 0.0, 0.0, 1.0]
        info.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
        info.P = [70.05, 0.0, 31.95, 0.0, 0.0, 70.17, 21.87, 0.0, 0.0, 0.0, 1.0, 0.0]
    return [("/ardrone/bottom/image_raw", img), ("/ardrone/bottom/camera_info", info)]


def write_autonomy_bag(path, mode, duration_s=4.0, rate_hz=None, images=True, calibrated=True, truth_topic=False,
                       shuffle_stamps=False, image_size=(64, 36), imu=True):
    """Writes an ardrone_autonomy bag of the flight: navdata + imu (+ mag) at rate_hz (default:
    15 Hz demo, 200 Hz full), odometry, /tf (its odom -> ardrone_base_link), bottom images at
    20 Hz. truth_topic adds /ground_truth/odometry (the flight, take-off frame, base_link) as a
    motion-capture system would give; shuffle_stamps swaps two navdata stamps (out of order);
    imu=False leaves /ardrone/imu out (many recordings hold only navdata and images)."""
    rate_hz = rate_hz or (15.0 if mode == "demo" else 200.0)
    cls = navdata_class()
    msgs = []
    n_nav = int(duration_s * rate_hz)
    for i in range(n_nav):
        t = i / rate_hz
        for topic, m in autonomy_messages(t, mode, cls, i):
            if imu or topic != "/ardrone/imu":
                msgs.append((t, topic, m))
        odo = Odometry()
        odo.header.stamp, odo.header.frame_id, odo.child_frame_id = genpy.Time.from_sec(T0 + t), "odom", \
            "ardrone_base_link"
        msgs.append((t, "/ardrone/odometry", odo))
        tf = TFMessage()
        ts = TransformStamped()
        ts.header.stamp, ts.header.frame_id, ts.child_frame_id = odo.header.stamp, "odom", "ardrone_base_link"
        ts.transform.rotation.w = 1.0
        tf.transforms.append(ts)
        msgs.append((t, "/tf", tf))
    if images:
        for i in range(int(duration_s * 20.0)):
            for topic, m in bottom_frame(i / 20.0, calibrated, *image_size):
                msgs.append((i / 20.0 + 1e-4, topic, m))
    if truth_topic:
        times = [i / 100.0 for i in range(int(duration_s * 100.0))]
        for t, (x, y) in zip(times, positions(times)):
            s = truth(t)
            gt = Odometry()
            gt.header.stamp, gt.header.frame_id, gt.child_frame_id = genpy.Time.from_sec(T0 + t), "map", "base_link"
            # altd is base_link's height above the floor (the suite's simulator's convention).
            gt.pose.pose.position.x, gt.pose.pose.position.y, gt.pose.pose.position.z = x, y, s["altitude"]
            q = _quaternion_rpy(s["roll"], s["pitch"], s["yaw"])
            (gt.pose.pose.orientation.x, gt.pose.pose.orientation.y, gt.pose.pose.orientation.z,
             gt.pose.pose.orientation.w) = q
            msgs.append((t, "/ground_truth/odometry", gt))
    msgs.sort(key=lambda m: m[0])
    if shuffle_stamps:
        navs = [m for m in msgs if m[1] == "/ardrone/navdata"]
        a, b = navs[10][2], navs[20][2]
        a.header.stamp, b.header.stamp = b.header.stamp, a.header.stamp
    with rosbag.Bag(path, "w") as bag:
        for t, topic, m in msgs:
            bag.write(topic, m, genpy.Time.from_sec(T0 + t))
    return path


def autonomy_from_suite(in_path, out_path):
    """Rewrites a bag of this suite (a simulator run.bag) as ardrone_autonomy would have recorded
    the same flight: its legacy Navdata (degrees, mm, mm/s, g, REP-103 signs as ardrone_autonomy
    publishes them), its Imu (9.8 per g, zero covariances), the normalised magnetometer in the
    drone's axes, its frame names, no /ardrone/velocity, /ardrone/sonar or /tf_static; the truth
    and the commands kept. The inverse of the bridge, written from ardrone_autonomy's formulas."""
    cls = navdata_class()
    deg = 180.0 / math.pi
    with rosbag.Bag(in_path) as inp, rosbag.Bag(out_path, "w") as out:
        for topic, m, t in inp.read_messages():
            if topic == "/ardrone/navdata":
                n = cls()
                n.header.seq, n.header.stamp, n.header.frame_id = m.header.seq, m.header.stamp, "ardrone_base_link"
                n.batteryPercent, n.state = m.battery_percent, m.ctrl_state_major
                n.rotX, n.rotY, n.rotZ = m.roll * deg, m.pitch * deg, m.yaw * deg
                n.altd = int(round(m.altitude * 1000.0))
                n.vx, n.vy, n.vz = m.velocity.x * 1000.0, m.velocity.y * 1000.0, m.velocity.z * 1000.0
                a = m.linear_acceleration
                n.ax, n.ay, n.az = a.x / 9.80665, a.y / 9.80665, a.z / 9.80665
                n.tm = m.drone_time * 1e6
                n.motor1, n.motor2, n.motor3, n.motor4 = m.motor_pwm
                n.magX, n.magY, n.magZ = m.magnetometer_raw
                n.pressure, n.temp = int(m.pressure), int(round(m.temperature * 10.0))
                out.write(topic, n, t)
            elif topic == "/ardrone/imu":
                m.header.frame_id = "ardrone_base_link"
                s = G_AUTONOMY / 9.80665
                a = m.linear_acceleration
                a.x, a.y, a.z = a.x * s, a.y * s, a.z * s
                m.orientation_covariance = [0.0] * 9
                m.angular_velocity_covariance = [0.0] * 9
                m.linear_acceleration_covariance = [0.0] * 9
                out.write(topic, m, t)
            elif topic == "/ardrone/mag":
                f = m.magnetic_field
                norm = math.sqrt(f.x * f.x + f.y * f.y + f.z * f.z)
                if norm > 0.0:
                    v = Vector3Stamped()
                    v.header.stamp, v.header.frame_id = m.header.stamp, "ardrone_base_link"
                    v.vector.x, v.vector.y, v.vector.z = f.x / norm, -f.y / norm, -f.z / norm
                    out.write(topic, v, t)
            elif topic in ("/ardrone/bottom/image_raw", "/ardrone/bottom/camera_info"):
                m.header.frame_id = "ardrone_base_bottomcam"
                out.write(topic, m, t)
            elif topic in ("/ground_truth/odometry", "/cmd_vel", "/ardrone/takeoff", "/ardrone/land"):
                out.write(topic, m, t)
    return out_path
