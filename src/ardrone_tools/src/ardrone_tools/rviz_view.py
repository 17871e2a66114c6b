"""What rviz shows, measured on a screenshot of its window (config/rviz/ardrone.rviz).

The 3-D view is found as the part of the screen where rviz's background colour dominates; in it,
each display of the configuration is recognised by its colour:

  floor     the texture map (/visual_map/texture_cloud, the floor's own colours: not the background,
            not grey, not one of the display colours below); the view follows base_link, so the
            map under the drone is at the centre of the view
  path      the autopilot's planned path (/autopilot/path, yellow 255,255,0)
  ekf       the EKF's trail (/ardrone_ekf/odometry arrows, red-orange 255,25,0, shaded)
  truth     the ground-truth trail (/ground_truth/odometry arrows, green 0,200,0, shaded)
  matches   the localizer's matches (/localizer/matches: search window blue 0,0,255, inlier lines
            green 0,255,0, outliers red)
  cells     the feature cells (/visual_map/features, magenta 255,0,255)

Screenshots are taken with ImageMagick's `import -window root` on $DISPLAY (Xvfb under xvfb-run,
or a desktop). rviz draws slowly on a loaded machine (software OpenGL): wait_until_visible polls.
"""
import os
import subprocess
import time

BACKGROUND = (48, 48, 48)  # Global Options / Background Color of config/rviz/ardrone.rviz (RGB)

# Pixels a class needs in the 3-D view to count as visible (a 1400x900 screen; the view ~1000x790).
MIN_PIXELS = {"floor": 3000, "path": 30, "ekf": 30, "truth": 30, "matches": 30, "cells": 10}


def grab(path, display=None):
    """Screenshot of the whole X screen into path (PNG); raises OSError when import fails."""
    env = dict(os.environ)
    if display:
        env["DISPLAY"] = display
    proc = subprocess.run(["import", "-window", "root", path], env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, timeout=60)
    if proc.returncode != 0 or not os.path.exists(path):
        raise OSError("import -window root failed (%d): %s" % (proc.returncode, proc.stdout.strip()))
    return path


def view_box(rgb, background=BACKGROUND, tol=4, min_fraction=0.25):
    """(x0, y0, x1, y1) of the 3-D view: the rows and columns where the background colour is at least
    min_fraction of the pixels; None when there is none (rviz has not drawn yet)."""
    import numpy as np

    bg = (np.abs(rgb.astype(np.int16) - np.array(background, dtype=np.int16)).max(axis=2) <= tol)
    cols = np.nonzero(bg.mean(axis=0) >= min_fraction)[0]
    rows = np.nonzero(bg.mean(axis=1) >= min_fraction)[0]
    if len(cols) < 50 or len(rows) < 50:
        return None
    return int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1


def classify(rgb):
    """Boolean masks per class (see the module's docstring) of an RGB image of the 3-D view."""
    import numpy as np

    c = rgb.astype(np.int16)
    r, g, b = c[:, :, 0], c[:, :, 1], c[:, :, 2]
    hi, lo = c.max(axis=2), c.min(axis=2)
    grey = (hi - lo) <= 12  # background, grid lines, TF axes' shading, text
    masks = {
        "path": (r >= 200) & (g >= 200) & (b <= 80),
        "ekf": (r >= 120) & (g <= 0.35 * r) & (b <= 0.35 * r),
        "truth": (g >= 90) & (g <= 235) & (r <= 0.3 * g) & (b <= 0.3 * g),
        "matches": ((b >= 200) & (r <= 60) & (g <= 60)) | ((g >= 240) & (r <= 60) & (b <= 60)),
        "cells": (r >= 200) & (b >= 200) & (g <= 80),
    }
    display = np.zeros(r.shape, dtype=bool)
    for m in masks.values():
        display |= m
    masks["floor"] = ~grey & ~display
    return masks


def analyse(png):
    """Measures one screenshot: {"view": box or None, "<class>": pixels, "floor_centre": fraction of
    the view's central square (a fifth of its height) covered by the floor texture}."""
    import cv2

    bgr = cv2.imread(png, cv2.IMREAD_COLOR)
    if bgr is None:
        raise OSError("%s: not an image" % png)
    return analyse_rgb(bgr[:, :, ::-1])


def analyse_rgb(rgb):
    """analyse() of an RGB array (height x width x 3, uint8)."""
    box = view_box(rgb)
    out = {"view": box}
    if box is None:
        out.update({k: 0 for k in MIN_PIXELS})
        out["floor_centre"] = 0.0
        return out
    x0, y0, x1, y1 = box
    view = rgb[y0:y1, x0:x1]
    masks = classify(view)
    out.update({k: int(m.sum()) for k, m in masks.items()})
    h, w = view.shape[:2]
    half = max(10, h // 10)
    cy, cx = h // 2, w // 2
    centre = masks["floor"][cy - half:cy + half, cx - half:cx + half]
    out["floor_centre"] = float(centre.mean())
    return out


def missing(measured, required, min_pixels=None, min_floor_centre=0.3):
    """The required classes not visible in an analyse() result (an empty list: all visible)."""
    limits = dict(MIN_PIXELS, **(min_pixels or {}))
    gone = [k for k in required if measured.get(k, 0) < limits[k]]
    if "floor" in required and measured.get("floor_centre", 0.0) < min_floor_centre and "floor" not in gone:
        gone.append("floor")
    return gone


def wait_until_visible(out_png, required, timeout_s=120.0, period_s=5.0, display=None, alive=None, log=print):
    """Takes a screenshot every period_s until every required class is visible or timeout_s passes
    (or alive() returns False). The last screenshot is left at out_png. Returns (ok, measured)."""
    deadline = time.time() + timeout_s
    tmp = out_png + ".tmp.png"
    measured = {}
    while True:
        grab(tmp, display)
        measured = analyse(tmp)
        os.replace(tmp, out_png)
        gone = missing(measured, required)
        log("rviz_view: %s" % ", ".join("%s %s" % (k, measured.get(k)) for k in list(MIN_PIXELS) + ["floor_centre"]) +
            ("; not visible yet: %s" % ", ".join(gone) if gone else "; all visible"))
        if not gone:
            return True, measured
        if time.time() + period_s > deadline or (alive is not None and not alive()):
            return False, measured
        time.sleep(period_s)
