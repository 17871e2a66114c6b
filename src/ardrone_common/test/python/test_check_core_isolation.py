"""The core-isolation check must pass on a ROS-free core and fail on a ROS library or a ROS include."""
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.dirname(os.path.dirname(HERE))
CHECK = os.path.join(PKG, "scripts", "check_core_isolation")


def run(*args):
    proc = subprocess.run(["/usr/bin/python3", CHECK, *args], capture_output=True, text=True)
    return proc.returncode, proc.stdout + proc.stderr


def core_sources():
    src = os.path.join(PKG, "src")
    return [os.path.join(src, f) for f in sorted(os.listdir(src)) if f.endswith(".cpp")]


def test_ros_free_core_passes():
    code, out = run("--name", "ardrone_common_core", "--library", os.environ["CORE_LIB"],
                    "--include-dir", os.path.join(PKG, "include", "ardrone_common"),
                    "--exclude", os.path.join(PKG, "include", "ardrone_common", "ros"), *core_sources())
    assert code == 0, out
    assert "ROS-free" in out


def test_library_linking_roscpp_fails():
    code, out = run("--name", "ardrone_common_ros", "--library", os.environ["ROS_LIB"])
    assert code == 1, out
    assert "libroscpp.so" in out


def test_ros_link_libraries_fail_even_when_the_linker_drops_them():
    code, out = run("--name", "x_core", "--link-libraries",
                    "yaml-cpp,/usr/lib/x86_64-linux-gnu/libroscpp.so,ardrone_common_core")
    assert code == 1, out
    assert "linked with /usr/lib/x86_64-linux-gnu/libroscpp.so" in out
    assert "yaml-cpp" not in out and "ardrone_common_core" not in out
    code, out = run("--name", "x_core", "--link-libraries", "ardrone_common_ros")
    assert code == 1, out
    code, out = run("--name", "x_core", "--link-libraries", "yaml-cpp,ardrone_common_core,visual_map_core")
    assert code == 0, out


def test_ros_includes_fail_with_file_and_line(tmp_path):
    junit = tmp_path / "result.xml"
    leaky = os.path.join(PKG, "test", "data", "ros_in_core", "leaky_core.cpp")
    code, out = run("--name", "leaky", "--junit", str(junit), leaky)
    assert code == 1, out
    assert "leaky_core.cpp:4: #include <ros/console.h>" in out
    assert "leaky_core.cpp:6: #include \"ardrone_common/ros/param_reader.h\"" in out  # ros/ glue
    assert "leaky_core.cpp:8: #include <geometry_msgs/Pose.h>" in out  # a message
    assert "<math" not in out
    assert 'failures="1"' in junit.read_text()


def test_ros_glue_headers_are_scanned_unless_excluded():
    include = os.path.join(PKG, "include", "ardrone_common")
    code, out = run("--name", "headers", "--include-dir", include)
    assert code == 1, out
    assert os.path.join("ros", "param_reader.h") in out
    code, out = run("--name", "headers", "--include-dir", include, "--exclude", os.path.join(include, "ros"))
    assert code == 0, out
