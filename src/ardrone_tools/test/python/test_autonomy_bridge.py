"""The ardrone_autonomy bag bridge on bags written exactly as ardrone_autonomy records them (type,
definition and MD5 from its verbatim Navdata.msg), in both navdata modes: every converted value is
checked against the flight the bag was made from, in this suite's units and REP-103 signs."""
import math
import os
import sys

import genpy
import pytest
import rosbag

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import autonomy_bags as ab  # noqa: E402

from ardrone_tools.autonomy_bridge import OUT_SONAR, Bridge, check_params, sonar_first_echo  # noqa: E402
from ardrone_tools.autonomy_io import convert_bag, decode  # noqa: E402

SUITE = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", ".."))
FRAMES = os.path.join(SUITE, "config", "frames.yaml")
CALIBRATION = os.path.join(SUITE, "config", "camera_info", "ardrone2_bottom.yaml")
G = 9.80665


def read(path):
    out = {}
    with rosbag.Bag(path) as bag:
        types = {t: i.msg_type for t, i in bag.get_type_and_topic_info().topics.items()}
        for topic, msg, t in bag.read_messages():
            out.setdefault(topic, []).append((t, msg))
    return types, out


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


@pytest.fixture(scope="module", params=["demo", "full"])
def converted(request, tmp_path_factory):
    d = tmp_path_factory.mktemp(request.param)
    src = ab.write_autonomy_bag(str(d / "autonomy.bag"), request.param, duration_s=3.0)
    summary = convert_bag(src, str(d / "suite.bag"), {}, FRAMES)
    types, msgs = read(str(d / "suite.bag"))
    return request.param, summary, types, msgs


def test_the_test_bag_is_an_ardrone_autonomy_bag(tmp_path):
    path = ab.write_autonomy_bag(str(tmp_path / "a.bag"), "full", duration_s=0.5)
    with rosbag.Bag(path) as bag:
        conn = [c for c in bag._get_connections(topics=["/ardrone/navdata"])][0]
    assert conn.datatype == "ardrone_autonomy/Navdata"
    assert "float32 rotX" in conn.msg_def and "MSG: std_msgs/Header" in conn.msg_def
    # The MD5 genmsg computes from the verbatim definition: the one ardrone_autonomy's bags carry.
    assert conn.md5sum == ab.navdata_class()._md5sum and len(conn.md5sum) == 32


def test_output_types_and_frames(converted):
    mode, summary, types, msgs = converted
    assert types["/ardrone/navdata"] == "ardrone_msgs/Navdata"
    assert types["/ardrone/imu"] == "sensor_msgs/Imu"
    assert types["/ardrone/velocity"] == "geometry_msgs/TwistWithCovarianceStamped"
    assert types["/ardrone/sonar"] == "sensor_msgs/Range"
    assert "/tf" not in types, "ardrone_autonomy's own tf must not be carried over"
    assert {m.header.frame_id for _, m in msgs["/ardrone/imu"]} == {"base_link"}
    assert {m.header.frame_id for _, m in msgs["/ardrone/velocity"]} == {"base_link"}
    assert {m.header.frame_id for _, m in msgs["/ardrone/sonar"]} == {"sonar_link"}
    assert {m.header.frame_id for _, m in msgs["/ardrone/bottom/image_raw"]} == {"bottom_camera"}
    mounts = msgs["/tf_static"][0][1].transforms
    assert {t.child_frame_id for t in mounts} == {"bottom_camera", "front_camera", "sonar_link"}
    assert {t.header.frame_id for t in mounts} == {"base_link"}
    assert summary["dropped"] == []
    assert summary["navdata_packets"][mode] == len(msgs["/ardrone/navdata"])


def test_attitude_velocity_altitude_in_si_and_rep103(converted):
    mode, _, _, msgs = converted
    for _, n in msgs["/ardrone/navdata"]:
        t = n.header.stamp.to_sec() - ab.T0
        s = ab.truth(t)
        assert n.roll == pytest.approx(s["roll"], abs=1e-6)
        assert n.pitch == pytest.approx(s["pitch"], abs=1e-6)  # REP-103: positive nose down
        assert wrap(n.yaw - s["yaw"]) == pytest.approx(0.0, abs=1e-6)  # counter-clockwise positive
        assert n.altitude == pytest.approx(s["altitude"], abs=6e-4)  # mm on the wire, rounded
        assert (n.velocity.x, n.velocity.y, n.velocity.z) == pytest.approx(s["v"], abs=1e-6)
        assert n.battery_percent == pytest.approx(87.0)
        assert n.ctrl_state_major == 3 and n.flying
        assert n.tags_count == 1 and n.tags_xc[0] == pytest.approx(0.5) and n.tags_distance[0] == pytest.approx(1.5)
        assert n.tags_orientation[0] == pytest.approx(math.pi / 2)
        assert n.navdata_demo == (mode == "demo")
        if mode == "full":
            assert (n.linear_acceleration.x, n.linear_acceleration.y, n.linear_acceleration.z) == \
                pytest.approx(s["accel"], abs=1e-4)
            assert n.linear_acceleration.z > 9.5  # +g on z at rest: z up
            assert n.drone_time == pytest.approx(int(t + 37) + (t % 1.0), abs=2e-3)
            assert list(n.motor_pwm) == [150, 151, 152, 153]
            assert list(n.magnetometer_raw) == [120, -40, 300]
            assert n.pressure == pytest.approx(101325) and n.temperature == pytest.approx(25.3)
        else:
            assert n.drone_time == 0.0 and n.options_present == 1
    for _, v in msgs["/ardrone/velocity"]:
        s = ab.truth(v.header.stamp.to_sec() - ab.T0)
        lin = v.twist.twist.linear
        assert (lin.x, lin.y, lin.z) == pytest.approx(s["v"], abs=1e-6)
        assert v.twist.covariance[0] == pytest.approx(0.01) and v.twist.covariance[35] >= 1e5


def test_imu(converted):
    mode, _, _, msgs = converted
    for _, m in msgs["/ardrone/imu"]:
        s = ab.truth(m.header.stamp.to_sec() - ab.T0)
        assert wrap(yaw_of(m.orientation) - s["yaw"]) == pytest.approx(0.0, abs=1e-6)
        assert m.orientation_covariance[0] == pytest.approx(1e-4)  # filled: ardrone_autonomy's are zero
        if mode == "full":
            a, w = m.linear_acceleration, m.angular_velocity
            # ardrone_autonomy's 9.8 per g rescaled to standard gravity.
            assert (a.x, a.y, a.z) == pytest.approx(s["accel"], abs=1e-4)
            assert (w.x, w.y, w.z) == pytest.approx(s["gyro"], abs=1e-6)
            assert m.linear_acceleration_covariance[0] == pytest.approx(0.25)
        else:
            # Demo navdata has no phys_measures: rates and accelerations marked absent.
            assert m.angular_velocity_covariance[0] == -1.0
            assert m.linear_acceleration_covariance[0] == -1.0


def test_sonar_is_altd_at_most_25_hz(converted):
    mode, _, _, msgs = converted
    sonar = msgs["/ardrone/sonar"]
    stamps = [m.header.stamp.to_sec() for _, m in sonar]
    gaps = [b - a for a, b in zip(stamps, stamps[1:])]
    assert min(gaps) >= 0.04 - 1e-6
    rate = (len(stamps) - 1) / (stamps[-1] - stamps[0])
    assert rate == pytest.approx(15.0 if mode == "demo" else 25.0, rel=0.05)
    for _, m in sonar:
        s = ab.truth(m.header.stamp.to_sec() - ab.T0)
        # The first echo of a sonar 3 cm below base_link (altd = base height): from the part of its
        # cone (half angle: half the field of view) nearest the vertical.
        c = math.cos(s["roll"]) * math.cos(s["pitch"])
        off_cone = max(0.0, math.acos(c) - 0.5 * m.field_of_view)
        expected = (s["altitude"] - 0.03 * c) / math.cos(off_cone)
        assert m.range == pytest.approx(expected, abs=6e-4)
        assert m.field_of_view == pytest.approx(0.52)
        assert m.radiation_type == m.ULTRASOUND and m.min_range < m.range < m.max_range


def test_mag_direction_in_rep103_axes(converted):
    mode, _, _, msgs = converted
    if mode == "demo":
        assert "/ardrone/mag" not in msgs  # ardrone_autonomy publishes none for an all-zero reading
        return
    norm = math.sqrt(120 ** 2 + 40 ** 2 + 300 ** 2)
    f = msgs["/ardrone/mag"][0][1].magnetic_field
    assert (f.x, f.y, f.z) == pytest.approx((120 / norm, 40 / norm, -300 / norm), abs=1e-6)


def test_camera_info_zero_matrix_dropped_or_replaced(tmp_path):
    src = ab.write_autonomy_bag(str(tmp_path / "a.bag"), "demo", duration_s=1.0, calibrated=False)
    summary = convert_bag(src, str(tmp_path / "kept.bag"), {}, FRAMES)
    _, msgs = read(str(tmp_path / "kept.bag"))
    assert "/ardrone/bottom/camera_info" not in msgs
    assert any("no calibration in the bag" in d for d in summary["dropped"])
    # A calibration for another image size is refused, not applied.
    summary = convert_bag(src, str(tmp_path / "wrong.bag"), {"bottom_calibration": CALIBRATION}, FRAMES)
    assert any("is for 640x360, the images are 64x36" in d for d in summary["dropped"])


def test_out_of_order_nan_and_bad_parameters(tmp_path):
    src = ab.write_autonomy_bag(str(tmp_path / "a.bag"), "full", duration_s=0.5, shuffle_stamps=True)
    summary = convert_bag(src, str(tmp_path / "b.bag"), {}, FRAMES)
    assert any("/ardrone/navdata: stamp zero or earlier" in d for d in summary["dropped"])
    bridge = Bridge()
    cls = ab.navdata_class()
    n = ab.autonomy_messages(1.0, "full", cls, 0)[0][1]
    n.vx = float("nan")
    assert bridge.convert("/ardrone/navdata", n) == []
    assert any("NaN" in p for p in bridge.problems())
    with pytest.raises(ValueError, match="unknown bridge parameter"):
        check_params({"altd_units": 0.01})
    with pytest.raises(ValueError, match="altd_unit_m must be > 0"):
        check_params({"altd_unit_m": 0.0})


def test_altd_unit_is_a_parameter():
    n = ab.autonomy_messages(1.0, "full", ab.navdata_class(), 0)[0][1]
    n.altd = 80  # a bag whose altd is in cm, as the .msg comment claims
    out = dict(Bridge({"altd_unit_m": 0.01}).convert("/ardrone/navdata", n))
    assert out["/ardrone/navdata"].altitude == pytest.approx(0.8)
    tilt_cos = math.cos(out["/ardrone/navdata"].roll) * math.cos(out["/ardrone/navdata"].pitch)
    assert math.acos(tilt_cos) < 0.26  # within the cone: the echo comes from straight below
    assert out["/ardrone/sonar"].range == pytest.approx(0.8 - 0.03 * tilt_cos)
    n.altd = 0  # landed: ardrone_autonomy reports 0, no echo to publish
    assert OUT_SONAR not in dict(Bridge().convert("/ardrone/navdata", n))


def test_sonar_range_is_the_first_echo_of_its_cone():
    # Tilted 0.2 rad at 0.8 m: inside the 0.26 rad half angle the first echo comes from straight
    # below (0.8 m less the mount), where a pencil beam would read 0.8 / cos 0.2 (1.6 cm more).
    n = ab.autonomy_messages(1.0, "full", ab.navdata_class(), 0)[0][1]
    n.altd = 800
    for tilt, fov in ((0.2, 0.52), (0.5, 0.52), (0.2, 1e-9)):  # the last one: nearly a pencil beam
        n.rotX, n.rotY = math.degrees(tilt), 0.0
        sonar = dict(Bridge({"sonar_field_of_view_rad": fov}).convert("/ardrone/navdata", n))[OUT_SONAR]
        expected = (0.8 - 0.03 * math.cos(tilt)) / math.cos(max(0.0, tilt - 0.5 * fov))
        assert sonar.range == pytest.approx(expected, abs=1e-6)
        assert sonar.field_of_view == pytest.approx(fov)
    # 0.2 rad: the cone's echo against the pencil beam's.
    assert sonar_first_echo(0.8, math.cos(0.2), 0.0, 0.26) == pytest.approx(0.8)
    assert sonar_first_echo(0.8, math.cos(0.2), 0.0, 0.0) - 0.8 == pytest.approx(0.016, abs=5e-4)


def test_refuses_what_it_cannot_convert_and_writes_nothing(tmp_path):
    with rosbag.Bag(str(tmp_path / "other.bag"), "w") as bag:
        from std_msgs.msg import String
        bag.write("/chatter", String(data="hi"), genpy.Time(1))
    with pytest.raises(ValueError, match="not an ardrone_autonomy bag"):
        convert_bag(str(tmp_path / "other.bag"), str(tmp_path / "out.bag"))
    src = ab.write_autonomy_bag(str(tmp_path / "a.bag"), "full", duration_s=1.0)
    data = open(src, "rb").read()
    with open(str(tmp_path / "cut.bag"), "wb") as fh:
        fh.write(data[: len(data) // 2])
    with pytest.raises(ValueError, match="not indexed"):
        convert_bag(str(tmp_path / "cut.bag"), str(tmp_path / "out.bag"))
    assert not os.path.exists(str(tmp_path / "out.bag")) and not os.path.exists(str(tmp_path / "out.bag.partial"))


def test_live_decoding_from_the_connection_header():
    """What the live node does with each rospy.AnyMsg: build the class from the definition the
    publisher (rosbag play) sends, deserialize, convert: the same result as offline."""
    import io

    import rospy
    n = ab.autonomy_messages(2.0, "full", ab.navdata_class(), 7)[0][1]
    buf = io.BytesIO()
    n.serialize(buf)
    raw = rospy.AnyMsg()
    raw._buff = buf.getvalue()
    raw._connection_header = {"type": n._type, "message_definition": n._full_text, "md5sum": n._md5sum}
    classes = {}
    msg = decode(raw, classes)
    assert msg._type == "ardrone_autonomy/Navdata" and msg.rotZ == pytest.approx(n.rotZ)
    live = dict(Bridge().convert("/ardrone/navdata", msg))
    offline = dict(Bridge().convert("/ardrone/navdata", n))
    # Equal up to the float32 of the wire (the offline path reads float32 from the bag too).
    assert live["/ardrone/navdata"].yaw == pytest.approx(offline["/ardrone/navdata"].yaw, abs=1e-6)
    assert live["/ardrone/velocity"].twist.twist.linear.y == pytest.approx(
        offline["/ardrone/velocity"].twist.twist.linear.y, abs=1e-6)
    raw._connection_header = {"type": n._type}
    with pytest.raises(ValueError, match="no type or message definition"):
        decode(raw, classes)
    raw._connection_header = {"type": n._type, "message_definition": n._full_text}
    raw._buff = raw._buff[:20]
    with pytest.raises(ValueError, match="cannot be decoded"):
        decode(raw, classes)
    raw._connection_header = {"type": "x/Broken", "message_definition": "flaot32 a\n"}
    with pytest.raises(ValueError, match="cannot build x/Broken"):
        decode(raw, classes)


@pytest.mark.parametrize("mode", ["demo", "full"])
def test_imu_built_from_navdata_when_the_bag_has_none(tmp_path, mode):
    src = ab.write_autonomy_bag(str(tmp_path / "a.bag"), mode, duration_s=1.0, imu=False)
    summary = convert_bag(src, str(tmp_path / "b.bag"), {}, FRAMES)
    assert summary["imu_from_navdata"] and "/ardrone/imu" not in summary["messages_in"]
    _, msgs = read(str(tmp_path / "b.bag"))
    assert len(msgs["/ardrone/imu"]) == len(msgs["/ardrone/navdata"])
    for _, m in msgs["/ardrone/imu"]:
        s = ab.truth(m.header.stamp.to_sec() - ab.T0)
        assert m.header.frame_id == "base_link"
        assert wrap(yaw_of(m.orientation) - s["yaw"]) == pytest.approx(0.0, abs=1e-6)
        assert m.angular_velocity_covariance[0] == -1.0  # the legacy message has no gyro
        if mode == "full":
            a = m.linear_acceleration
            assert (a.x, a.y, a.z) == pytest.approx(s["accel"], abs=1e-4)
        else:
            assert m.linear_acceleration_covariance[0] == -1.0
