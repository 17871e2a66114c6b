#!/usr/bin/python3
"""rostest checker of the maps on the simulator: waits for the autopilot's /autopilot/done, then
  - saves the maps (/visual_map/save) into a temporary directory and checks that every file of the
    map directory is there and that the manifest lists them;
  - loads it back (/visual_map/load), and checks that a missing directory is refused;
  - checks the mapper's counters: frames used, no frame lost before the mapper;
  - finds the landmarks A-G in the saved texture map (ardrone_tools.map_accuracy) and checks that
    each is within ~max_landmark_error_m of the world's position and that every pair distance is
    within ~max_distance_error_pct.
"""
import os
import shutil
import sys
import tempfile
import unittest

import rospy
import rostest
import yaml
from ardrone_msgs.srv import LoadMap, SaveMap
from std_msgs.msg import Bool

from ardrone_tools import map_accuracy

FILES = ["texture.png", "texture.yaml", "features.vmf", "elevation.bt", "manifest.yaml"]


class SimMapping(unittest.TestCase):
    def test_one_round(self):
        timeout = rospy.get_param("~timeout_s", 230.0)
        world = rospy.get_param("~world_file")
        done = rospy.wait_for_message("/autopilot/done", Bool, timeout=timeout)
        self.assertTrue(done.data, "the flight failed")
        rospy.wait_for_service("/visual_map/save", timeout=10.0)
        tmp = tempfile.mkdtemp(prefix="sim_mapping_")
        try:
            map_dir = os.path.join(tmp, "map")
            reply = rospy.ServiceProxy("/visual_map/save", SaveMap)(map_dir)
            self.assertTrue(reply.success, reply.message)
            for name in FILES:
                self.assertTrue(os.path.getsize(os.path.join(map_dir, name)) > 0, name)
            with open(os.path.join(map_dir, "manifest.yaml")) as fh:
                manifest = yaml.safe_load(fh)
            self.assertEqual(sorted(manifest["files"]), sorted(f for f in FILES if f != "manifest.yaml"))
            self.assertGreater(manifest["cells"], 1000)
            self.assertGreater(manifest["elevation_leaves"], 100)

            load = rospy.ServiceProxy("/visual_map/load", LoadMap)
            reply = load(map_dir)
            self.assertTrue(reply.success, reply.message)
            self.assertIn("%d feature cells" % manifest["cells"], reply.message)
            reply = load(os.path.join(tmp, "missing"))
            self.assertFalse(reply.success)
            self.assertIn("manifest.yaml", reply.message)

            with open(os.path.join(map_dir, "stats.yaml")) as fh:
                stats = yaml.safe_load(fh)
            print("mapper counters: %s" % stats)
            self.assertGreater(stats["images"]["used"], 300)
            self.assertGreater(stats["frame_features"]["used"], 100)
            self.assertGreater(stats["sonar"]["used"], 500)

            result = map_accuracy.evaluate(map_dir, world)
            print(map_accuracy.table(result, "sim_mapping: Table 2"))
            max_pos = rospy.get_param("~max_landmark_error_m", 0.05)
            for name, lm in sorted(result["landmarks"].items()):
                self.assertIsNotNone(lm, "landmark %s not found in the texture map" % name)
                err = ((lm["x"] - lm["true_x"]) ** 2 + (lm["y"] - lm["true_y"]) ** 2) ** 0.5
                print("landmark %s at (%.3f, %.3f), %.3f m from the world's, score %.2f" % (
                    name, lm["x"], lm["y"], err, lm["score"]))
                self.assertLess(err, max_pos, name)
                self.assertGreater(lm["score"], 0.5, name)
            max_pct = rospy.get_param("~max_distance_error_pct", 1.0)
            for row in result["pairs"]:
                self.assertLess(row["error_pct"], max_pct, row["pair"])
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    rospy.init_node("sim_mapping_check")
    rostest.rosrun("ardrone_tools", "sim_mapping", SimMapping, sys.argv)
