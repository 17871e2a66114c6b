"""drone.launch on two machines (ROS's <machine> tags): without the machine arguments every node is
local; driver_machine:=HOST puts the driver alone on HOST; mapping_machine:=HOST the EKF, the maps
and the localizer; rviz stays on the launching machine. roslaunch's own loader resolves the launch
(no master, no ssh): the addresses are documentation ones (RFC 5737) that nothing answers."""
import os
import subprocess

import roslaunch.config
from suite_helpers import LAUNCH, ROOT

DRONE = os.path.join(LAUNCH, "drone.launch")
LAPTOP, DESKTOP = "192.0.2.10", "192.0.2.20"
MAPPING_NODES = {"ardrone_ekf", "feature_extractor", "visual_map", "localizer", "autopilot"}


def placement(*args):
    """{node name: (machine address, env-loader)} of drone.launch with these arguments."""
    config = roslaunch.config.load_config_default([(DRONE, list(args))], None, verbose=False)
    return {n.name: (n.machine.address, n.machine.env_loader) for n in config.nodes}


def is_local(address):
    return address in ("localhost", "127.0.0.1")


def test_without_machine_arguments_everything_is_local():
    nodes = placement("mapping:=true", "rviz:=true", "autopilot:=true")
    assert set(nodes) == {"ardrone_driver", "rviz"} | MAPPING_NODES, nodes
    assert all(is_local(address) for address, _ in nodes.values()), nodes


def test_the_driver_on_the_laptop():
    nodes = placement("mapping:=true", "rviz:=true", "autopilot:=true", "driver_machine:=" + LAPTOP)
    address, loader = nodes.pop("ardrone_driver")
    assert address == LAPTOP
    assert os.path.realpath(loader) == os.path.join(ROOT, "scripts", "env-loader")
    assert os.access(loader, os.X_OK)
    assert all(is_local(address) for address, _ in nodes.values()), nodes


def test_the_driver_on_the_laptop_and_the_mapping_on_the_desktop():
    nodes = placement("mapping:=true", "rviz:=true", "autopilot:=true", "driver_machine:=" + LAPTOP,
                      "mapping_machine:=" + DESKTOP,
                      "env_loader:=/opt/suite/scripts/env-loader")
    assert nodes["ardrone_driver"] == (LAPTOP, "/opt/suite/scripts/env-loader")
    for name in MAPPING_NODES:
        assert nodes[name] == (DESKTOP, "/opt/suite/scripts/env-loader"), (name, nodes)
    assert is_local(nodes["rviz"][0])


def test_roslaunch_lists_the_nodes_with_the_machine_arguments():
    for extra in ([], ["driver_machine:=" + LAPTOP, "mapping_machine:=" + DESKTOP]):
        proc = subprocess.run(["roslaunch", "--nodes", DRONE, "mapping:=true"] + extra, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, timeout=60)
        assert proc.returncode == 0, proc.stdout
        listed = set(proc.stdout.split())
        assert {"/ardrone_driver", "/ardrone_ekf", "/visual_map", "/localizer"} <= listed, proc.stdout


def test_the_env_loader_sets_ros_ip_towards_the_master():
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:11311")
    env.pop("ROS_IP", None)
    env.pop("ROS_HOSTNAME", None)
    proc = subprocess.run([os.path.join(ROOT, "scripts", "env-loader"), "printenv", "ROS_IP"], env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=30)
    assert proc.returncode == 0 and proc.stdout.strip() == "127.0.0.1", proc.stdout
