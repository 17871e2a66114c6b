"""ardrone_autonomy bags -> this suite's topics, frames and units, without ardrone_autonomy.

Bags recorded with the community driver ardrone_autonomy (v1.4.1) carry `ardrone_autonomy/Navdata`
on /ardrone/navdata, sensor_msgs/Imu on /ardrone/imu, a normalised geometry_msgs/Vector3Stamped on
/ardrone/mag, its own dead reckoning on /ardrone/odometry and the camera topics, in frames named
`ardrone_base_link`, `ardrone_base_bottomcam`, `ardrone_base_frontcam`. Their message definitions
travel in the bag (rosbag's connection headers), so the ardrone_autonomy type is deserialized from
that text: the package need not be installed. `Bridge` maps one input message to the suite's
messages; the offline converter (`convert_bag`) and the live node (`autonomy_bridge`) share it.

Units and signs of ardrone_autonomy's fields (its `PublishNavdata`, docs/reading.rst; see
ardrone_tools/README.md for the table and sources): rotX/rotY/rotZ degrees, already REP-103
(rotY = -theta: positive nose down; rotZ = -psi: counter-clockwise); vx/vy/vz mm/s, already y left
and z up, in the drone's horizontal heading frame; ax/ay/az in g, REP-103; altd the onboard fused
altitude in mm (its .msg comment says cm, its documentation and its own odometry say mm: the unit
is a parameter); tm microseconds since boot as float32; tags_xc... in 0..1000 of the image;
tags_orientation degrees; tags_distance cm. Its Imu is REP-103 with accelerations scaled by 9.8.

In ardrone_autonomy's demo navdata mode (navdata_demo = 1, about 15 Hz) the drone sends the demo
block (attitude, velocity, altitude, battery, state) and the blocks its option mask selects; the
legacy message then carries zeros for what is absent. An accelerometer that reads exactly (0, 0, 0)
never happens on a real drone (it reads 1 g at rest), so an all-zero ax/ay/az (and Imu) means the
phys_measures block was absent: the Imu's rates and accelerations are marked absent
(covariance[0] = -1), as this suite's driver does in demo mode.
"""
import io
import math

import roslib.message
import yaml
from geometry_msgs.msg import TransformStamped, Twist, TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Imu, MagneticField, Range
from std_msgs.msg import Empty
from tf2_msgs.msg import TFMessage

from ardrone_msgs.msg import Navdata

AUTONOMY_NAVDATA = "ardrone_autonomy/Navdata"

# ardrone_autonomy topic -> the type it must have there.
INPUT_TYPES = {
    "/ardrone/navdata": AUTONOMY_NAVDATA,
    "/ardrone/imu": "sensor_msgs/Imu",
    "/ardrone/mag": "geometry_msgs/Vector3Stamped",
    "/ardrone/odometry": "nav_msgs/Odometry",
    "/ardrone/bottom/image_raw": "sensor_msgs/Image",
    "/ardrone/bottom/camera_info": "sensor_msgs/CameraInfo",
    "/ardrone/front/image_raw": "sensor_msgs/Image",
    "/ardrone/front/camera_info": "sensor_msgs/CameraInfo",
    "/cmd_vel": "geometry_msgs/Twist",
    "/ardrone/takeoff": "std_msgs/Empty",
    "/ardrone/land": "std_msgs/Empty",
    "/ardrone/reset": "std_msgs/Empty",
    "/ground_truth/odometry": "nav_msgs/Odometry",
}
# Topics of an ardrone_autonomy bag that are deliberately not carried over: the active-camera
# duplicate of the front/bottom streams, and its tf tree (odom -> ardrone_base_link from its own
# dead reckoning, and its camera mounts), which would collide with the EKF's map -> odom ->
# base_link; the suite's mounts come from config/frames.yaml instead.
DROPPED_TOPICS = ("/ardrone/image_raw", "/ardrone/camera_info", "/tf", "/tf_static")
# Commands mean the same in both drivers (ardrone_autonomy semantics), and a ground truth in this
# suite's form (e.g. from a motion-capture system, added to the bag) is already ours: copied unchanged.
PASS_THROUGH = ("/cmd_vel", "/ardrone/takeoff", "/ardrone/land", "/ardrone/reset", "/ground_truth/odometry")

# Output topics (this suite's contract, docs/ARCHITECTURE.md).
OUT_NAVDATA = "/ardrone/navdata"
OUT_IMU = "/ardrone/imu"
OUT_VELOCITY = "/ardrone/velocity"
OUT_SONAR = "/ardrone/sonar"
OUT_MAG = "/ardrone/mag"
OUT_ONBOARD_ODOMETRY = "/ardrone_autonomy/odometry"
OUT_TF_STATIC = "/tf_static"
OUTPUT_CLASSES = {
    OUT_NAVDATA: Navdata, OUT_IMU: Imu, OUT_VELOCITY: TwistWithCovarianceStamped, OUT_SONAR: Range,
    OUT_MAG: MagneticField, OUT_ONBOARD_ODOMETRY: Odometry,
    "/ardrone/bottom/image_raw": Image, "/ardrone/bottom/camera_info": CameraInfo,
    "/ardrone/front/image_raw": Image, "/ardrone/front/camera_info": CameraInfo,
    "/cmd_vel": Twist, "/ardrone/takeoff": Empty, "/ardrone/land": Empty, "/ardrone/reset": Empty,
    "/ground_truth/odometry": Odometry,
}

# ardrone_autonomy multiplies its g readings by 9.8 for the Imu; the suite uses standard gravity.
AUTONOMY_GRAVITY = 9.8
UNKNOWN_VARIANCE = 1e6

# Major control states (docs/PROTOCOL.md §4.4) in which the motors turn.
_AIRBORNE_STATES = (3, 4, 6, 7, 8, 9)

DEFAULTS = {
    "base_frame": "base_link",
    "bottom_camera_frame": "bottom_camera",
    "front_camera_frame": "front_camera",
    "sonar_frame": "sonar_link",
    "onboard_odom_frame": "ardrone_autonomy/odom",
    "altd_unit_m": 0.001,
    "gravity_mps2": 9.80665,
    "sonar_rate_hz": 25.0,
    "sonar_field_of_view_rad": 0.52,
    "sonar_min_range_m": 0.2,
    "sonar_max_range_m": 6.0,
    "sonar_mount_z_m": -0.03,
    "imu_orientation_stddev_rad": [0.01, 0.01, 0.1],
    "imu_angular_velocity_stddev_rad_s": [0.01, 0.01, 0.01],
    "imu_linear_acceleration_stddev_m_s2": [0.5, 0.5, 0.5],
    "velocity_stddev_m_s": [0.1, 0.1, 0.1],
    "bottom_calibration": "",
    "front_calibration": "",
}


def sonar_first_echo(altitude, tilt_cos, mount_z, half_angle):
    """Range of the first echo over a flat floor: base_link `altitude` above it, the beam tilted by
    acos(tilt_cos) from the vertical, the sonar `mount_z` (<= 0) below base_link along the body's z,
    a cone of `half_angle` (rad): the sonar's height over the cosine of the tilt less the half angle
    (1 while the cone contains the vertical)."""
    tilt = math.acos(max(-1.0, min(1.0, tilt_cos)))
    return (altitude + mount_z * tilt_cos) / math.cos(max(0.0, tilt - half_angle))


def check_params(params):
    """The bridge's parameters (DEFAULTS overridden by `params`), type-checked; raises ValueError
    naming the bad key. Unknown keys are refused too: a typo must not pass silently."""
    out = dict(DEFAULTS)
    for key, value in params.items():
        if key not in DEFAULTS:
            raise ValueError("unknown bridge parameter %r (known: %s)" % (key, ", ".join(sorted(DEFAULTS))))
        default = DEFAULTS[key]
        if isinstance(default, float):
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError("bridge parameter %s must be a finite number, got %r" % (key, value))
            value = float(value)
        elif isinstance(default, list):
            if (not isinstance(value, list) or len(value) != 3 or
                    not all(isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0 for v in value)):
                raise ValueError("bridge parameter %s must be 3 positive numbers, got %r" % (key, value))
            value = [float(v) for v in value]
        elif not isinstance(value, str):
            raise ValueError("bridge parameter %s must be a string, got %r" % (key, value))
        out[key] = value
    if out["sonar_mount_z_m"] > 0.0:
        raise ValueError("bridge parameter sonar_mount_z_m must be <= 0 (the sonar looks down from below base_link)")
    for key in ("altd_unit_m", "gravity_mps2", "sonar_field_of_view_rad", "sonar_max_range_m"):
        if out[key] <= 0.0:
            raise ValueError("bridge parameter %s must be > 0, got %r" % (key, out[key]))
    if out["sonar_rate_hz"] < 0.0 or out["sonar_min_range_m"] < 0.0:
        raise ValueError("bridge parameters sonar_rate_hz and sonar_min_range_m must be >= 0")
    if out["sonar_min_range_m"] >= out["sonar_max_range_m"]:
        raise ValueError("bridge parameter sonar_min_range_m must be below sonar_max_range_m")
    return out


def load_calibration(path):
    """A camera_info_manager YAML file as sensor_msgs/CameraInfo (header empty); raises ValueError
    with the file's name when it cannot be used."""
    try:
        with open(path) as fh:
            y = yaml.safe_load(fh)
        info = CameraInfo()
        info.width = int(y["image_width"])
        info.height = int(y["image_height"])
        info.distortion_model = str(y.get("distortion_model", "plumb_bob"))
        info.D = [float(v) for v in y["distortion_coefficients"]["data"]]
        info.K = [float(v) for v in y["camera_matrix"]["data"]]
        info.R = [float(v) for v in y.get("rectification_matrix", {"data": [1, 0, 0, 0, 1, 0, 0, 0, 1]})["data"]]
        info.P = [float(v) for v in y["projection_matrix"]["data"]]
    except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError) as e:
        raise ValueError("camera calibration %s cannot be read: %s" % (path, e))
    if len(info.K) != 9 or len(info.R) != 9 or len(info.P) != 12 or info.K[0] <= 0 or info.K[4] <= 0:
        raise ValueError("camera calibration %s has no valid camera matrix" % path)
    return info


def static_mounts(frames_file, base_frame, stamp):
    """config/frames.yaml's sensor mounts as one tf2_msgs/TFMessage for /tf_static."""
    try:
        with open(frames_file) as fh:
            frames = yaml.safe_load(fh)["frames"]
    except (OSError, yaml.YAMLError, KeyError, TypeError) as e:
        raise ValueError("frames file %s cannot be read: %s" % (frames_file, e))
    msg = TFMessage()
    for child in sorted(frames):
        mount = frames[child]
        t = TransformStamped()
        t.header.stamp = stamp
        t.header.frame_id = base_frame
        t.child_frame_id = child
        (t.transform.translation.x, t.transform.translation.y, t.transform.translation.z) = mount["xyz"]
        (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
         t.transform.rotation.w) = mount["xyzw"]
        msg.transforms.append(t)
    return msg


def _diagonal(stddev):
    cov = [0.0] * 9
    for i, s in enumerate(stddev):
        cov[4 * i] = s * s
    return cov


def _quaternion_rpy(roll, pitch, yaw):
    """(x, y, z, w) of Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def _finite(*values):
    return all(math.isfinite(v) for v in values)


def _native(msg):
    """`msg` (maybe of a class built from a bag's definition) as the installed class of its type."""
    cls = roslib.message.get_message_class(msg._type)
    if cls is None or cls is type(msg) or cls._md5sum != msg._md5sum:
        return msg
    buf = io.BytesIO()
    msg.serialize(buf)
    return cls().deserialize(buf.getvalue())


def _valid_calibration(info):
    return len(info.K) == 9 and info.K[0] > 0.0 and info.K[4] > 0.0 and info.width > 0 and info.height > 0


class Bridge(object):
    """Converts ardrone_autonomy messages, one at a time and in time order, into the suite's.
    `convert(topic, msg)` returns a list of (topic, message) pairs; `stats` counts what was
    converted, dropped and why (`problems()` summarises it)."""

    def __init__(self, params=None, imu_from_navdata=False):
        """imu_from_navdata: the bag has no /ardrone/imu; build /ardrone/imu from each navdata
        message (its attitude and accelerations; no gyro rates in the legacy message)."""
        self.p = check_params(params or {})
        self.imu_from_navdata = imu_from_navdata
        self.calibration = {}
        for camera in ("bottom", "front"):
            path = self.p[camera + "_calibration"]
            self.calibration[camera] = load_calibration(path) if path else None
        self.last_stamp = {}
        self.last_sonar_stamp = None
        self.stats = {"converted": {}, "dropped": {}}
        self.navdata_modes = {"demo": 0, "full": 0}

    def _drop(self, topic, reason):
        key = "%s: %s" % (topic, reason)
        self.stats["dropped"][key] = self.stats["dropped"].get(key, 0) + 1
        return []

    def _count(self, out):
        for topic, _ in out:
            self.stats["converted"][topic] = self.stats["converted"].get(topic, 0) + 1
        return out

    def problems(self):
        """One line per reason something was dropped, with its count."""
        return ["%d x %s" % (n, key) for key, n in sorted(self.stats["dropped"].items())]

    def _in_order(self, topic, stamp):
        """False (and counted) for a zero stamp or one earlier than the topic's previous."""
        if stamp.is_zero():
            return False
        last = self.last_stamp.get(topic)
        if last is not None and stamp < last:
            return False
        self.last_stamp[topic] = stamp
        return True

    def convert(self, topic, msg):
        if topic in DROPPED_TOPICS:
            return []
        if topic in PASS_THROUGH:
            return self._count([(topic, _native(msg))])
        if msg._type != INPUT_TYPES.get(topic, msg._type):
            return self._drop(topic, "type %s, expected %s" % (msg._type, INPUT_TYPES[topic]))
        handler = {
            "/ardrone/navdata": self._navdata,
            "/ardrone/imu": self._imu,
            "/ardrone/mag": self._mag,
            "/ardrone/odometry": self._odometry,
            "/ardrone/bottom/image_raw": lambda m: self._image(m, "bottom", topic),
            "/ardrone/front/image_raw": lambda m: self._image(m, "front", topic),
            "/ardrone/bottom/camera_info": lambda m: self._camera_info(m, "bottom", topic),
            "/ardrone/front/camera_info": lambda m: self._camera_info(m, "front", topic),
        }.get(topic)
        if handler is None:
            return self._drop(topic, "not an ardrone_autonomy topic this bridge knows")
        if not self._in_order(topic, msg.header.stamp):
            return self._drop(topic, "stamp zero or earlier than the previous message's (out of order)")
        return self._count(handler(msg))

    def _navdata(self, n):
        fields = (n.rotX, n.rotY, n.rotZ, n.vx, n.vy, n.vz, n.ax, n.ay, n.az, n.batteryPercent, float(n.altd))
        if not _finite(*fields):
            return self._drop("/ardrone/navdata", "NaN or infinite field")
        deg = math.pi / 180.0
        g = self.p["gravity_mps2"]
        stamp = n.header.stamp
        phys = (n.ax, n.ay, n.az) != (0.0, 0.0, 0.0)
        self.navdata_modes["full" if phys else "demo"] += 1

        out = Navdata()
        out.header.stamp = stamp
        out.header.frame_id = self.p["base_frame"]
        # What the legacy message shows of the blocks that arrived: demo always (bit 0), time
        # (bit 1) when tm is set, phys_measures (bit 3) when the accelerometer reads anything.
        out.options_present = 1 | (2 if n.tm > 0 else 0) | (8 if phys else 0)
        if n.tm > 0:
            usec_total = int(round(n.tm))
            secs, usecs = divmod(usec_total, 1000000)
            out.drone_time = usec_total * 1e-6
            out.drone_time_raw = ((secs & 0x7FF) << 21) | usecs
        out.ctrl_state_major = n.state & 0xFFFF
        out.flying = out.ctrl_state_major in _AIRBORNE_STATES
        out.navdata_demo = not phys
        out.battery_percent = n.batteryPercent
        out.roll = n.rotX * deg
        out.pitch = n.rotY * deg
        out.yaw = n.rotZ * deg
        out.altitude = n.altd * self.p["altd_unit_m"]
        out.velocity.x, out.velocity.y, out.velocity.z = n.vx * 1e-3, n.vy * 1e-3, n.vz * 1e-3
        out.linear_acceleration.x, out.linear_acceleration.y, out.linear_acceleration.z = (
            n.ax * g, n.ay * g, n.az * g)
        out.magnetometer_raw = [max(-32768, min(32767, v)) for v in (n.magX, n.magY, n.magZ)]
        out.pressure = float(n.pressure)
        out.temperature = n.temp * 0.1
        out.wind_speed = n.wind_speed
        out.wind_angle = n.wind_angle
        out.wind_compensation_roll = n.wind_comp_angle
        out.motor_pwm = [n.motor1, n.motor2, n.motor3, n.motor4]
        count = min(n.tags_count, len(n.tags_type), len(n.tags_xc), len(n.tags_yc), len(n.tags_width),
                    len(n.tags_height), len(n.tags_orientation), len(n.tags_distance))
        out.tags_count = count
        out.tags_type = list(n.tags_type[:count])
        out.tags_xc = [v * 1e-3 for v in n.tags_xc[:count]]
        out.tags_yc = [v * 1e-3 for v in n.tags_yc[:count]]
        out.tags_width = [v * 1e-3 for v in n.tags_width[:count]]
        out.tags_height = [v * 1e-3 for v in n.tags_height[:count]]
        out.tags_orientation = [v * deg for v in n.tags_orientation[:count]]
        out.tags_distance = [v * 1e-2 for v in n.tags_distance[:count]]
        result = [(OUT_NAVDATA, out)]

        vel = TwistWithCovarianceStamped()
        vel.header.stamp = stamp
        vel.header.frame_id = self.p["base_frame"]
        vel.twist.twist.linear.x, vel.twist.twist.linear.y, vel.twist.twist.linear.z = (
            out.velocity.x, out.velocity.y, out.velocity.z)
        cov = [0.0] * 36
        for i, s in enumerate(self.p["velocity_stddev_m_s"]):
            cov[7 * i] = s * s
            cov[7 * (i + 3)] = UNKNOWN_VARIANCE
        vel.twist.covariance = cov
        result.append((OUT_VELOCITY, vel))

        # The legacy message has no raw echo, only the fused altitude (blind to boxes); at most
        # sonar_rate_hz of it, so that one 25 Hz echo repeated in 200 Hz packets counts once.
        # altd is taken as base_link's height above the floor (0 when landed: then no range), as
        # the suite's simulator reports it; the range is the first echo a sonar at sonar_mount_z_m
        # below base_link, beam along the body's -z, would return: the part of its cone (half angle
        # sonar_field_of_view_rad / 2) nearest the vertical, the height over cos(max(0, tilt - half
        # angle)), as the simulator's sonar and the EKF's cone model have it (not a pencil beam).
        min_period = 1.0 / self.p["sonar_rate_hz"] if self.p["sonar_rate_hz"] > 0.0 else 0.0
        tilt_cos = math.cos(out.roll) * math.cos(out.pitch)
        if out.altitude > 0.0 and tilt_cos > 0.1 and (
                self.last_sonar_stamp is None or (stamp - self.last_sonar_stamp).to_sec() >= min_period - 1e-6):
            self.last_sonar_stamp = stamp
            sonar = Range()
            sonar.header.stamp = stamp
            sonar.header.frame_id = self.p["sonar_frame"]
            sonar.radiation_type = Range.ULTRASOUND
            sonar.field_of_view = self.p["sonar_field_of_view_rad"]
            sonar.min_range = self.p["sonar_min_range_m"]
            sonar.max_range = self.p["sonar_max_range_m"]
            sonar.range = sonar_first_echo(out.altitude, tilt_cos, self.p["sonar_mount_z_m"],
                                           0.5 * self.p["sonar_field_of_view_rad"])
            result.append((OUT_SONAR, sonar))
        if self.imu_from_navdata:
            result.append((OUT_IMU, self._imu_of_navdata(out, phys)))
        return result

    def _imu_of_navdata(self, nav, phys):
        imu = Imu()
        imu.header = nav.header
        imu.orientation.x, imu.orientation.y, imu.orientation.z, imu.orientation.w = _quaternion_rpy(
            nav.roll, nav.pitch, nav.yaw)
        imu.orientation_covariance = _diagonal(self.p["imu_orientation_stddev_rad"])
        imu.angular_velocity_covariance = [-1.0] + [0.0] * 8
        if phys:
            imu.linear_acceleration = nav.linear_acceleration
            imu.linear_acceleration_covariance = _diagonal(self.p["imu_linear_acceleration_stddev_m_s2"])
        else:
            imu.linear_acceleration_covariance = [-1.0] + [0.0] * 8
        return imu

    def _imu(self, m):
        a, w = m.linear_acceleration, m.angular_velocity
        q = m.orientation
        if not _finite(a.x, a.y, a.z, w.x, w.y, w.z, q.x, q.y, q.z, q.w):
            return self._drop("/ardrone/imu", "NaN or infinite field")
        norm = math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w)
        if abs(norm - 1.0) > 1e-3:
            return self._drop("/ardrone/imu", "orientation is not a unit quaternion")
        out = Imu()
        out.header.stamp = m.header.stamp
        out.header.frame_id = self.p["base_frame"]
        out.orientation.x, out.orientation.y, out.orientation.z, out.orientation.w = q.x, q.y, q.z, q.w
        out.orientation_covariance = (list(m.orientation_covariance) if any(m.orientation_covariance)
                                      else _diagonal(self.p["imu_orientation_stddev_rad"]))
        if (a.x, a.y, a.z, w.x, w.y, w.z) == (0.0,) * 6:
            # phys_measures absent (demo navdata): rates and accelerations not measured.
            out.angular_velocity_covariance = [-1.0] + [0.0] * 8
            out.linear_acceleration_covariance = [-1.0] + [0.0] * 8
        else:
            scale = self.p["gravity_mps2"] / AUTONOMY_GRAVITY
            out.angular_velocity = w
            out.linear_acceleration.x, out.linear_acceleration.y, out.linear_acceleration.z = (
                a.x * scale, a.y * scale, a.z * scale)
            out.angular_velocity_covariance = (list(m.angular_velocity_covariance)
                                               if any(m.angular_velocity_covariance)
                                               else _diagonal(self.p["imu_angular_velocity_stddev_rad_s"]))
            out.linear_acceleration_covariance = (list(m.linear_acceleration_covariance)
                                                  if any(m.linear_acceleration_covariance)
                                                  else _diagonal(self.p["imu_linear_acceleration_stddev_m_s2"]))
        return [(OUT_IMU, out)]

    def _mag(self, m):
        v = m.vector
        if not _finite(v.x, v.y, v.z) or (v.x, v.y, v.z) == (0.0, 0.0, 0.0):
            return self._drop("/ardrone/mag", "NaN, infinite or zero vector")
        # ardrone_autonomy publishes the raw magnetometer normalised to length 1 in the drone's
        # axes (x forward, y right, z down): the direction is kept, turned into REP-103 axes as the
        # suite's driver does; the strength is lost, so this is a unit vector, not tesla.
        out = MagneticField()
        out.header.stamp = m.header.stamp
        out.header.frame_id = self.p["base_frame"]
        out.magnetic_field.x, out.magnetic_field.y, out.magnetic_field.z = v.x, -v.y, -v.z
        return [(OUT_MAG, out)]

    def _odometry(self, m):
        out = Odometry()
        out.header.stamp = m.header.stamp
        out.header.frame_id = self.p["onboard_odom_frame"]
        out.child_frame_id = self.p["base_frame"]
        native = _native(m)
        out.pose, out.twist = native.pose, native.twist
        return [(OUT_ONBOARD_ODOMETRY, out)]

    def _image(self, m, camera, topic):
        if m.width == 0 or m.height == 0 or len(m.data) < m.step * m.height:
            return self._drop(topic, "empty or short image")
        out = Image()
        out.header.stamp = m.header.stamp
        out.header.frame_id = self.p[camera + "_camera_frame"]
        out.height, out.width, out.encoding = m.height, m.width, m.encoding
        out.is_bigendian, out.step, out.data = m.is_bigendian, m.step, m.data
        return [("/ardrone/%s/image_raw" % camera, out)]

    def _camera_info(self, m, camera, topic):
        out = CameraInfo()
        given = self.calibration[camera]
        if given is not None or not _valid_calibration(m):
            if given is None:
                return self._drop(topic, "no calibration in the bag (camera matrix zero) and none given "
                                  "(bridge parameter %s_calibration)" % camera)
            out.width, out.height = given.width, given.height
            out.distortion_model, out.D, out.K, out.R, out.P = (given.distortion_model, given.D, given.K,
                                                                given.R, given.P)
            if (m.width, m.height) != (0, 0) and (m.width, m.height) != (given.width, given.height):
                return self._drop(topic, "given calibration is for %dx%d, the images are %dx%d" %
                                  (given.width, given.height, m.width, m.height))
        else:
            out.width, out.height = m.width, m.height
            out.distortion_model, out.D, out.K, out.R, out.P = m.distortion_model, m.D, m.K, m.R, m.P
            out.binning_x, out.binning_y, out.roi = m.binning_x, m.binning_y, m.roi
        out.header.stamp = m.header.stamp
        out.header.frame_id = self.p[camera + "_camera_frame"]
        return [("/ardrone/%s/camera_info" % camera, out)]
