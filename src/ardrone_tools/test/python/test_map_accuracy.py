"""ardrone_tools.map_accuracy on maps made from the world's own floor image: a perfect map gives
the landmarks at the world's positions and zero distance error; a map stretched by 2 % along x
gives that error on the x-aligned pairs."""
import os
import tempfile

import cv2
import numpy as np
import pytest
import yaml

from ardrone_tools import map_accuracy

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "..", ".."))
WORLD = os.path.join(ROOT, "config", "worlds", "gym.yaml")
# The build generates the floor image (devel/share/ardrone_sim/worlds/); run_tests always has it.
FLOOR = map_accuracy.floor_image_path(WORLD, "gym_floor.png")


def write_map(directory, stretch_x=1.0, resolution=0.004883):
    """The world floor resampled onto a map canvas (x scaled by stretch_x about 0), RGBA."""
    world = map_accuracy.World(WORLD)
    floor = cv2.imread(FLOOR, cv2.IMREAD_COLOR)
    assert floor is not None, FLOOR
    origin = (-7.5, -2.0)
    w, h = int(15.0 / resolution), int(4.0 / resolution)
    u, v = np.meshgrid(np.arange(w, dtype=np.float32), np.arange(h, dtype=np.float32))
    x = (origin[0] + (u + 0.5) * resolution) / stretch_x
    y = origin[1] + (h - v - 0.5) * resolution
    fu = (x - world.origin[0]) / world.resolution - 0.5
    fv = floor.shape[0] - (y - world.origin[1]) / world.resolution - 0.5
    bgr = cv2.remap(floor, fu.astype(np.float32), fv.astype(np.float32), cv2.INTER_LINEAR)
    bgra = np.dstack([bgr, np.full((h, w), 255, np.uint8)])
    cv2.imwrite(os.path.join(directory, "texture.png"), bgra)
    with open(os.path.join(directory, "texture.yaml"), "w") as fh:
        yaml.safe_dump({"image": "texture.png", "resolution": resolution, "origin": [origin[0], origin[1], 0.0]}, fh)


def test_perfect_map_gives_the_world():
    with tempfile.TemporaryDirectory() as d:
        write_map(d)
        r = map_accuracy.evaluate(d, WORLD)
        for name, lm in r["landmarks"].items():
            assert lm is not None, name
            assert abs(lm["x"] - lm["true_x"]) < 0.01 and abs(lm["y"] - lm["true_y"]) < 0.01, name
        assert r["mean_error_pct"] < 0.2
        out = os.path.join(d, "lines.png")
        map_accuracy.draw(d, r, out)
        assert os.path.getsize(out) > 0
        assert "A-B" in map_accuracy.table(r, "t")


def test_stretched_map_shows_its_error():
    with tempfile.TemporaryDirectory() as d:
        write_map(d, stretch_x=1.02)
        r = map_accuracy.evaluate(d, WORLD)
        rows = {row["pair"]: row for row in r["pairs"]}
        assert rows["A-B"]["error_pct"] == pytest.approx(2.0, abs=0.3)
        assert rows["B-C"]["error_pct"] < 0.5
