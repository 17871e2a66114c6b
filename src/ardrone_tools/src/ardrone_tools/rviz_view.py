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
            green 0,255,0; lines only, as the elevation voxels near the floor are blue boxes)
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


def _longest_run(flags):
    """(first, last + 1) of the longest run of True in a 1-D boolean array, or None."""
    best, start = None, None
    for i, f in enumerate(list(flags) + [False]):
        if f and start is None:
            start = i
        elif not f and start is not None:
            if best is None or i - start > best[1] - best[0]:
                best = (start, i)
            start = None
    return best


def view_box(rgb, background=BACKGROUND, tol=4, min_fraction=0.05, min_size=50):
    """(x0, y0, x1, y1) of the 3-D view, or None when rviz has not drawn it yet: its columns are the
    longest run of columns where the background colour is at least min_fraction of the pixels (the
    panels beside it never show it); its rows the longest run of rows, within those columns, that are
    not mostly the light grey of Qt's menu, tool and status bars."""
    import numpy as np

    c = rgb.astype(np.int16)
    bg = np.abs(c - np.array(background, dtype=np.int16)).max(axis=2) <= tol
    # A line drawn along a column of the view (an axis, a path) must not split it: gaps of a few
    # columns are closed.
    flags = bg.mean(axis=0) >= min_fraction
    padded = np.concatenate([np.zeros(8, bool), flags, np.zeros(8, bool)])
    near = np.array([padded[i:i + 8].any() and padded[i + 9:i + 17].any() for i in range(len(flags))])
    cols = _longest_run(flags | near)
    if cols is None or cols[1] - cols[0] < min_size:
        return None
    part = c[:, cols[0]:cols[1]]
    ui = (part.min(axis=2) >= 200) & ((part.max(axis=2) - part.min(axis=2)) <= 20)
    rows = _longest_run(ui.mean(axis=1) < 0.5)
    if rows is None or rows[1] - rows[0] < min_size:
        return None
    return int(cols[0]), int(rows[0]), int(cols[1]), int(rows[1])


def thin(mask):
    """The pixels of mask in lines at most 2 px wide (mask minus its morphological opening by 3x3)."""
    import cv2
    import numpy as np

    m = mask.astype(np.uint8)
    return mask & (cv2.morphologyEx(m, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8)) == 0)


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
        # Lines only: the elevation voxels low over the floor are blue boxes (filled areas).
        "matches": thin(((b >= 200) & (r <= 60) & (g <= 60)) | ((g >= 240) & (r <= 60) & (b <= 60))),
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
