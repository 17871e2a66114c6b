"""The floor generator is deterministic, follows the world YAML, and refuses bad input.

Runs scripts/generate_floor.py at a coarse resolution (fast) on copies of the shipped worlds.
"""
import os
import shutil
import subprocess

import cv2
import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "generate_floor.py")
WORLDS = os.path.join(HERE, "..", "..", "..", "config", "worlds")


def generate(world, out, resolution=0.02):
    return subprocess.run(["/usr/bin/python3", SCRIPT, world, "--resolution", str(resolution), "--out", out],
                          capture_output=True, text=True)


def test_same_inputs_same_bytes(tmp_path):
    a, b = str(tmp_path / "a.png"), str(tmp_path / "b.png")
    assert generate(os.path.join(WORLDS, "gym.yaml"), a).returncode == 0
    assert generate(os.path.join(WORLDS, "gym.yaml"), b).returncode == 0
    with open(a, "rb") as fa, open(b, "rb") as fb:
        assert fa.read() == fb.read()
    img = cv2.imread(a)
    assert img.shape == (400, 900, 3)  # 18 m x 8 m at 0.02 m/px


def test_styles_differ(tmp_path):
    g, c = str(tmp_path / "g.png"), str(tmp_path / "c.png")
    assert generate(os.path.join(WORLDS, "gym.yaml"), g).returncode == 0
    assert generate(os.path.join(WORLDS, "concrete.yaml"), c).returncode == 0
    mg = cv2.imread(g).reshape(-1, 3).mean(axis=0)
    mc = cv2.imread(c).reshape(-1, 3).mean(axis=0)
    assert np.linalg.norm(mg - mc) > 10.0


def test_magazines_sit_on_the_landmarks(tmp_path):
    """Without landmarks the image is the same except around the landmark positions."""
    world = os.path.join(WORLDS, "gym.yaml")
    with open(world) as fh:
        text = fh.read()
    bare = tmp_path / "gym_bare.yaml"
    bare.write_text(text[:text.index("landmarks:")])
    full, plain = str(tmp_path / "full.png"), str(tmp_path / "plain.png")
    res = 0.01
    assert generate(world, full, res).returncode == 0
    assert generate(str(bare), plain, res).returncode == 0
    diff = np.any(cv2.imread(full) != cv2.imread(plain), axis=2)
    v, u = np.nonzero(diff)
    assert len(u) > 0
    x = -9.0 + (u + 0.5) * res
    y = -4.0 + (800 - v - 0.5) * res
    landmarks = [(0.0, 1.0), (-6.0, 1.0), (-6.0, -1.0), (0.0, -1.0), (6.0, 1.0), (6.0, -1.0)]
    dist = np.min([np.hypot(x - lx, y - ly) for lx, ly in landmarks], axis=0)
    assert dist.max() < 0.25  # a 0.2 x 0.28 m magazine, rotated, plus a pixel
    for lx, ly in landmarks:
        assert np.any(np.hypot(x - lx, y - ly) < 0.05)  # every landmark got one


@pytest.mark.parametrize("edit,message", [
    (("origin: [-9.0, -4.0]", "origin: [-8.0, -4.0]"), "lower-left corner"),
    (("resolution: 0.004", "resolution: oops"), "bad or missing floor key"),
])
def test_bad_worlds_are_refused(tmp_path, edit, message):
    with open(os.path.join(WORLDS, "gym.yaml")) as fh:
        text = fh.read().replace(*edit)
    bad = tmp_path / "gym_bad.yaml"
    bad.write_text(text)
    r = subprocess.run(["/usr/bin/python3", SCRIPT, str(bad), "--out", str(tmp_path / "x.png")],
                       capture_output=True, text=True)
    assert r.returncode != 0
    assert message in r.stderr
    assert not os.path.exists(tmp_path / "x.png")


def test_unknown_style_is_refused(tmp_path):
    other = tmp_path / "meadow.yaml"
    shutil.copy(os.path.join(WORLDS, "gym.yaml"), other)
    r = generate(str(other), str(tmp_path / "x.png"))
    assert r.returncode != 0
    assert "no style" in r.stderr
