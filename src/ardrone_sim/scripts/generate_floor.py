#!/usr/bin/python3
"""Generates the floor texture of a simulator world, deterministically.

    generate_floor.py WORLD.yaml [--resolution M_PER_PX] [--out FILE]

Reads the world YAML (docs/ARCHITECTURE.md: floor.image, floor.resolution, floor.origin,
obstacles, landmarks) and writes the image it names, next to it, atomically (temp file + rename,
so builds running side by side never see half a file). The style follows the file name:
`gym*` is the paper's Figure 10 sports hall (wood planks, court lines, a magazine at every
landmark), `concrete*` a concrete hall floor with tape marks. The floor extent is fixed per
style (both cover x in [-9, 9] m, y in [-4, 4] m, the 8-shape with margin) and must match the
YAML's origin. The same inputs always give the same bytes (numpy's legacy RandomState with a
fixed seed, OpenCV drawing). --resolution and --out override the YAML (tests use coarse ones).
"""
import argparse
import math
import os
import sys
import tempfile

import cv2
import numpy as np
import yaml

# Floor extent of every style: (x_min, y_min, x_max, y_max) in metres.
EXTENTS = {
    "gym": (-9.0, -4.0, 9.0, 4.0),
    "concrete": (-9.0, -4.0, 9.0, 4.0),
}


class Floor:
    """A floor image in map_server's convention: pixel (u, v) covers world
    x in [x0 + u res, x0 + (u + 1) res], row 0 is the top (largest y)."""

    def __init__(self, extent, res):
        self.x0, self.y0, x1, y1 = extent
        self.res = res
        self.w = int(round((x1 - self.x0) / res))
        self.h = int(round((y1 - self.y0) / res))
        self.img = np.zeros((self.h, self.w, 3), np.float32)  # RGB, 0..255

    def px(self, x, y):
        """World point -> OpenCV pixel coordinates (pixel centres at integers)."""
        return (x - self.x0) / self.res - 0.5, self.h - (y - self.y0) / self.res - 0.5

    def world_coords(self):
        u = np.arange(self.w, dtype=np.float32)
        v = np.arange(self.h, dtype=np.float32)
        x = self.x0 + (u + 0.5) * self.res
        y = self.y0 + (self.h - v - 0.5) * self.res
        return x, y

    def noise(self, rng, cell_x_m, cell_y_m, interp=cv2.INTER_CUBIC):
        """Smooth noise, zero mean, unit-ish amplitude, with correlation lengths in metres."""
        gw = max(2, int(math.ceil(self.w * self.res / cell_x_m)) + 1)
        gh = max(2, int(math.ceil(self.h * self.res / cell_y_m)) + 1)
        grid = rng.standard_normal((gh, gw)).astype(np.float32)
        return cv2.resize(grid, (self.w, self.h), interpolation=interp)


def shift_pts(points, floor, shift=4):
    scale = 1 << shift
    return np.array([[int(round(p[0] * scale)), int(round(p[1] * scale))] for p in points], np.int32)


def draw_line(canvas, floor, a, b, width_m, colour):
    """A painted line from world a to b (anti-aliased, sub-pixel)."""
    pa, pb = floor.px(*a), floor.px(*b)
    thickness = max(1, int(round(width_m / floor.res)))
    cv2.line(canvas, tuple(int(round(c * 16)) for c in pa), tuple(int(round(c * 16)) for c in pb), colour,
             thickness, cv2.LINE_AA, 4)


def draw_circle(canvas, floor, centre, radius_m, width_m, colour):
    c = floor.px(*centre)
    thickness = max(1, int(round(width_m / floor.res)))
    cv2.circle(canvas, (int(round(c[0] * 16)), int(round(c[1] * 16))), int(round(radius_m / floor.res * 16)),
               colour, thickness, cv2.LINE_AA, 4)


def stroke(floor, segments, width_m, colour, alpha):
    """Paints world line segments [(a, b), ...] in a local patch around them (cheap for small marks)."""
    pts = np.array([floor.px(*p) for seg in segments for p in seg])
    pad = width_m / floor.res + 3
    u0, v0 = max(0, int(pts[:, 0].min() - pad)), max(0, int(pts[:, 1].min() - pad))
    u1, v1 = min(floor.w, int(pts[:, 0].max() + pad) + 1), min(floor.h, int(pts[:, 1].max() + pad) + 1)
    if u0 >= u1 or v0 >= v1:
        return
    mask = np.zeros((v1 - v0, u1 - u0), np.float32)
    thickness = max(1, int(round(width_m / floor.res)))
    for a, b in segments:
        pa, pb = floor.px(*a), floor.px(*b)
        cv2.line(mask, (int(round((pa[0] - u0) * 16)), int(round((pa[1] - v0) * 16))),
                 (int(round((pb[0] - u0) * 16)), int(round((pb[1] - v0) * 16))), 1.0, thickness, cv2.LINE_AA, 4)
    a = (mask * alpha)[..., None]
    region = floor.img[v0:v1, u0:u1]
    region[:] = region * (1.0 - a) + np.asarray(colour, np.float32)[None, None, :] * a


def paint(floor, mask, colour, alpha):
    """Blends a colour into the floor where mask (0..1 float) is set."""
    a = (mask * alpha)[..., None]
    floor.img[:] = floor.img * (1.0 - a) + np.asarray(colour, np.float32)[None, None, :] * a


def magazine(rng, letter, w_px, h_px):
    """A magazine cover: masthead with a title, a photo, lines of text, each one different."""
    hue = rng.uniform(0, 180)
    bg = cv2.cvtColor(np.uint8([[[hue, rng.uniform(60, 200), rng.uniform(170, 250)]]]), cv2.COLOR_HSV2RGB)[0, 0]
    m = np.full((h_px, w_px, 3), bg, np.uint8)
    band = cv2.cvtColor(np.uint8([[[(hue + 90) % 180, 220, rng.uniform(90, 200)]]]), cv2.COLOR_HSV2RGB)[0, 0]
    band_h = max(3, h_px // 6)
    m[:band_h] = band
    scale = band_h / 30.0
    cv2.putText(m, letter + "-MAG", (2, band_h - max(1, band_h // 6)), cv2.FONT_HERSHEY_SIMPLEX, scale,
                (255, 255, 255), max(1, int(round(scale * 2))), cv2.LINE_AA)
    # The photo: a gradient with random shapes.
    top, bottom = band_h + 2, int(h_px * 0.68)
    left, right = 2, w_px - 3
    if bottom > top + 2 and right > left + 2:
        ph, pw = bottom - top, right - left
        gy = np.linspace(0, 1, ph, dtype=np.float32)[:, None, None]
        c0 = rng.uniform(0, 255, 3).astype(np.float32)
        c1 = rng.uniform(0, 255, 3).astype(np.float32)
        m[top:bottom, left:right] = np.clip(c0 * (1 - gy) + c1 * gy, 0, 255).astype(np.uint8)
        for _ in range(rng.randint(3, 7)):
            colour = tuple(int(v) for v in rng.uniform(0, 255, 3))
            cx, cy = rng.randint(left, right), rng.randint(top, bottom)
            if rng.uniform() < 0.5:
                cv2.circle(m, (cx, cy), rng.randint(2, max(3, pw // 4)), colour, -1, cv2.LINE_AA)
            else:
                cv2.rectangle(m, (cx, cy), (min(right, cx + rng.randint(3, pw // 2 + 3)),
                                            min(bottom, cy + rng.randint(3, ph // 2 + 3))), colour, -1)
    # Text lines.
    y = int(h_px * 0.72)
    while y < h_px - 2:
        x = 2
        while x < w_px - 4:
            length = rng.randint(2, max(3, w_px // 4))
            cv2.line(m, (x, y), (min(w_px - 3, x + length), y), (30, 30, 30), 1)
            x += length + rng.randint(2, 4)
        y += 3
    cv2.rectangle(m, (0, 0), (w_px - 1, h_px - 1), (235, 235, 235), 1)
    return m


def paste_rotated(floor, patch, centre, angle_deg):
    """Pastes an RGB patch centred on a world point, rotated, with anti-aliased edges."""
    h, w = patch.shape[:2]
    diag = int(math.ceil(math.hypot(w, h))) + 4
    cx, cy = floor.px(*centre)
    u0, v0 = int(math.floor(cx)) - diag // 2, int(math.floor(cy)) - diag // 2
    M = cv2.getRotationMatrix2D((w / 2.0 - 0.5, h / 2.0 - 0.5), angle_deg, 1.0)
    M[0, 2] += (cx - u0) - (w / 2.0 - 0.5)
    M[1, 2] += (cy - v0) - (h / 2.0 - 0.5)
    warped = cv2.warpAffine(patch, M, (diag, diag), flags=cv2.INTER_LINEAR, borderValue=(0, 0, 0))
    alpha = cv2.warpAffine(np.full((h, w), 1.0, np.float32), M, (diag, diag), flags=cv2.INTER_LINEAR)
    ua, va = max(0, u0), max(0, v0)
    ub, vb = min(floor.w, u0 + diag), min(floor.h, v0 + diag)
    if ua >= ub or va >= vb:
        return
    a = alpha[va - v0:vb - v0, ua - u0:ub - u0, None]
    region = floor.img[va:vb, ua:ub]
    region[:] = region * (1 - a) + warped[va - v0:vb - v0, ua - u0:ub - u0].astype(np.float32) * a


def gym(floor, world, rng):
    """Wood planks along x with grain, joints and knots; court lines; magazines at landmarks."""
    x, y = floor.world_coords()
    plank_w = 0.07
    rows = int(math.ceil((y.max() - floor.y0) / plank_w)) + 1
    row_of_v = np.floor((y - floor.y0) / plank_w).astype(np.int32)
    v_local = ((y - floor.y0) / plank_w - row_of_v).astype(np.float32)

    # Boards: per row, random lengths with staggered joints; per board a tone and grain.
    n_boards = 64
    board_id = np.zeros((rows, floor.w), np.int32)
    joint_x = np.zeros((rows, floor.w), bool)
    for r in range(rows):
        edges = [floor.x0 - rng.uniform(0.0, 2.0)]
        while edges[-1] < x.max():
            edges.append(edges[-1] + rng.uniform(0.8, 2.4))
        idx = np.searchsorted(np.asarray(edges), x) - 1
        board_id[r] = (idx + r * 7 + rng.randint(0, n_boards)) % n_boards
        joint_x[r, 1:] = idx[1:] != idx[:-1]
    tone = rng.uniform(0.82, 1.08, n_boards).astype(np.float32)
    redness = rng.uniform(-12, 12, n_boards).astype(np.float32)
    grain_f = rng.uniform(3.0, 6.0, n_boards).astype(np.float32)
    phase = rng.uniform(0, 1, n_boards).astype(np.float32)

    bid = board_id[row_of_v]                                   # (h, w)
    warp = floor.noise(rng, 0.35, 0.03)                        # slow waviness of the grain
    fibre = floor.noise(rng, 0.05, 0.004, cv2.INTER_LINEAR)    # fine streaks along x
    grain = 0.5 + 0.5 * np.sin(2 * np.pi * (grain_f[bid] * v_local[:, None] + 1.3 * warp + phase[bid]))
    shade = tone[bid] * (1.0 - 0.16 * grain ** 3 - 0.05 * fibre) * (1.0 + 0.05 * floor.noise(rng, 3.0, 3.0))
    base = np.array([200.0, 152.0, 96.0], np.float32)
    floor.img[..., 0] = (base[0] + redness[bid]) * shade
    floor.img[..., 1] = (base[1] + 0.3 * redness[bid]) * shade
    floor.img[..., 2] = base[2] * shade * 0.97

    # Joints: along the rows and at board ends.
    row_edge = np.zeros(floor.h, bool)
    row_edge[1:] = row_of_v[1:] != row_of_v[:-1]
    floor.img[row_edge] *= 0.6
    end_joints = joint_x[row_of_v]
    floor.img[end_joints] *= 0.65

    # Knots and scuff marks.
    area = (floor.w * floor.res) * (floor.h * floor.res)
    knots = np.zeros((floor.h, floor.w), np.float32)
    for _ in range(int(area * 0.8)):
        c = floor.px(rng.uniform(floor.x0, x.max()), rng.uniform(floor.y0, y.max()))
        length = max(1, int(rng.uniform(0.008, 0.02) / floor.res * 1.8))
        axes = (length, max(1, int(rng.uniform(0.004, 0.01) / floor.res)))
        cv2.ellipse(knots, (int(c[0]), int(c[1])), axes, rng.uniform(-10, 10), 0, 360, 1.0, -1, cv2.LINE_AA)
    paint(floor, cv2.GaussianBlur(knots, (0, 0), 1.0), (95, 60, 35), 0.75)
    scuffs = np.zeros((floor.h, floor.w), np.float32)
    for _ in range(int(area * 2.5)):
        c = floor.px(rng.uniform(floor.x0, x.max()), rng.uniform(floor.y0, y.max()))
        r = rng.uniform(0.03, 0.12) / floor.res
        a0 = rng.uniform(0, 360)
        cv2.ellipse(scuffs, (int(c[0]), int(c[1])), (int(r), int(r * rng.uniform(0.3, 1.0))), a0, 0,
                    rng.uniform(30, 120), 1.0, 1, cv2.LINE_AA)
    paint(floor, scuffs, (60, 50, 45), 0.35)

    # Court lines (overlapping courts in different colours, slightly worn paint).
    wear = np.clip(0.85 + 0.25 * floor.noise(rng, 0.2, 0.2), 0.55, 1.0)
    white = np.zeros((floor.h, floor.w), np.float32)
    draw_line(white, floor, (0.0, -4.1), (0.0, 4.1), 0.05, 1.0)          # centre line
    draw_circle(white, floor, (0.0, 0.0), 1.8, 0.05, 1.0)               # centre circle
    draw_circle(white, floor, (0.0, 0.0), 0.6, 0.05, 1.0)
    for sx in (-1, 1):
        draw_line(white, floor, (sx * 8.6, -4.1), (sx * 8.6, 4.1), 0.05, 1.0)
    paint(floor, white * wear, (242, 242, 236), 1.0)
    yellow = np.zeros((floor.h, floor.w), np.float32)                   # badminton court
    for sy in (-1, 1):
        draw_line(yellow, floor, (-6.7, sy * 3.05), (6.7, sy * 3.05), 0.04, 1.0)
        draw_line(yellow, floor, (-6.7, sy * 2.59), (6.7, sy * 2.59), 0.04, 1.0)
    for sx in (-1, 1):
        draw_line(yellow, floor, (sx * 6.7, -3.05), (sx * 6.7, 3.05), 0.04, 1.0)
        draw_line(yellow, floor, (sx * 5.94, -3.05), (sx * 5.94, 3.05), 0.04, 1.0)
        draw_line(yellow, floor, (sx * 1.98, -3.05), (sx * 1.98, 3.05), 0.04, 1.0)
        draw_line(yellow, floor, (sx * 1.98, 0.0), (sx * 6.7, 0.0), 0.04, 1.0)
    paint(floor, yellow * wear, (236, 200, 40), 1.0)
    blue = np.zeros((floor.h, floor.w), np.float32)                     # volleyball attack lines
    for sx in (-1, 1):
        draw_line(blue, floor, (sx * 3.0, -4.1), (sx * 3.0, 4.1), 0.05, 1.0)
        draw_line(blue, floor, (sx * 8.0, -3.6), (sx * 8.0, 3.6), 0.05, 1.0)
    draw_line(blue, floor, (-8.0, -3.6), (8.0, -3.6), 0.05, 1.0)
    draw_line(blue, floor, (-8.0, 3.6), (8.0, 3.6), 0.05, 1.0)
    paint(floor, blue * wear, (40, 90, 190), 1.0)
    red = np.zeros((floor.h, floor.w), np.float32)                      # floorball face-off spots
    for cx in (-4.5, 4.5):
        draw_circle(red, floor, (cx, 0.0), 0.5, 0.04, 1.0)
        draw_line(red, floor, (cx - 0.15, 0.0), (cx + 0.15, 0.0), 0.04, 1.0)
    paint(floor, red * wear, (200, 40, 40), 1.0)

    # Magazines at the landmarks (one per position: E is where the path crosses A again).
    placed = []
    for name in sorted(world.get("landmarks", {})):
        pos = tuple(float(v) for v in world["landmarks"][name])
        if any(math.hypot(pos[0] - p[0], pos[1] - p[1]) < 0.05 for p in placed):
            continue
        placed.append(pos)
        w_px = max(4, int(round(0.20 / floor.res)))
        h_px = max(4, int(round(0.28 / floor.res)))
        paste_rotated(floor, magazine(rng, name, w_px, h_px), pos, rng.uniform(-20, 20))


def concrete(floor, world, rng):
    """Concrete: fractal grey, aggregate speckles, stains, saw cuts, cracks, tape marks."""
    x, y = floor.world_coords()
    g = (0.10 * floor.noise(rng, 1.0, 1.0) + 0.06 * floor.noise(rng, 0.2, 0.2) + 0.05 * floor.noise(rng, 0.04, 0.04)
         + 0.05 * floor.noise(rng, 0.012, 0.012, cv2.INTER_LINEAR))
    base = np.array([150.0, 150.0, 146.0], np.float32)
    floor.img[:] = base[None, None, :] * (1.0 + g)[..., None]
    speck = rng.uniform(0, 1, (floor.h, floor.w)).astype(np.float32)
    floor.img[speck < 0.02] *= 0.7
    floor.img[speck > 0.985] *= 1.18
    stains = np.clip(floor.noise(rng, 1.5, 1.5) - 1.2, 0, None)
    floor.img *= (1.0 - 0.35 * np.clip(stains, 0, 1))[..., None]
    area = (floor.w * floor.res) * (floor.h * floor.res)
    # Saw-cut joints every 3 m, cracks as random walks.
    cuts = np.zeros((floor.h, floor.w), np.float32)
    for xc in np.arange(-7.5, 9.0, 3.0):
        draw_line(cuts, floor, (xc, -4.1), (xc, 4.1), 0.006, 1.0)
    for yc in (-2.5, 0.5, 3.5):
        draw_line(cuts, floor, (-9.1, yc), (9.1, yc), 0.006, 1.0)
    paint(floor, cuts, (70, 70, 70), 0.8)
    for _ in range(int(area * 0.15)):
        p = (rng.uniform(floor.x0, x.max()), rng.uniform(floor.y0, y.max()))
        heading = rng.uniform(0, 2 * np.pi)
        segments = []
        for _ in range(rng.randint(8, 30)):
            heading += rng.normal(0, 0.5)
            q = (p[0] + 0.03 * math.cos(heading), p[1] + 0.03 * math.sin(heading))
            segments.append((p, q))
            p = q
        stroke(floor, segments, 0.003, (70, 70, 70), 0.65)
    # Tape: crosses at the landmarks (a colour each), random strips and rectangles.
    colours = [(230, 200, 30), (200, 40, 40), (40, 90, 200), (240, 240, 240), (40, 160, 70), (240, 120, 20)]
    placed = []
    for i, name in enumerate(sorted(world.get("landmarks", {}))):
        pos = tuple(float(v) for v in world["landmarks"][name])
        if any(math.hypot(pos[0] - p[0], pos[1] - p[1]) < 0.05 for p in placed):
            continue
        placed.append(pos)
        a = rng.uniform(0, np.pi / 2)
        arms = []
        for ang in (a, a + np.pi / 2):
            d = (0.18 * math.cos(ang), 0.18 * math.sin(ang))
            arms.append(((pos[0] - d[0], pos[1] - d[1]), (pos[0] + d[0], pos[1] + d[1])))
        stroke(floor, arms, 0.05, colours[i % len(colours)], 0.95)
    for _ in range(int(area * 0.25)):
        p = (rng.uniform(floor.x0, x.max()), rng.uniform(floor.y0, y.max()))
        ang = rng.uniform(0, np.pi)
        length = rng.uniform(0.2, 1.5)
        q = (p[0] + length * math.cos(ang), p[1] + length * math.sin(ang))
        stroke(floor, [(p, q)], 0.05, colours[rng.randint(0, len(colours))], 0.9)
    for _ in range(6):
        cx, cy = rng.uniform(-8, 8), rng.uniform(-3.5, 3.5)
        wr, hr = rng.uniform(0.4, 1.5), rng.uniform(0.3, 1.0)
        corners = [(cx - wr, cy - hr), (cx + wr, cy - hr), (cx + wr, cy + hr), (cx - wr, cy + hr)]
        stroke(floor, [(corners[k], corners[(k + 1) % 4]) for k in range(4)], 0.05,
               colours[rng.randint(0, len(colours))], 0.9)


STYLES = {"gym": (gym, 20111121), "concrete": (concrete, 4711)}


def style_of(path):
    stem = os.path.basename(path).lower()
    for name in STYLES:
        if stem.startswith(name):
            return name
    raise SystemExit("generate_floor: no style for '%s' (the file name must start with one of %s)"
                     % (path, ", ".join(sorted(STYLES))))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("world", help="world YAML")
    ap.add_argument("--resolution", type=float, help="override floor.resolution (m/px)")
    ap.add_argument("--out", help="override the output image path")
    args = ap.parse_args()
    with open(args.world) as fh:
        world = yaml.safe_load(fh)
    try:
        floor_cfg = world["floor"]
        res = float(args.resolution or floor_cfg["resolution"])
        origin = [float(v) for v in floor_cfg["origin"]]
        image = floor_cfg["image"]
    except (KeyError, TypeError, ValueError) as e:
        raise SystemExit("generate_floor: %s: bad or missing floor key: %s" % (args.world, e))
    style = style_of(args.world)
    extent = EXTENTS[style]
    if abs(origin[0] - extent[0]) > 1e-9 or abs(origin[1] - extent[1]) > 1e-9:
        raise SystemExit("generate_floor: %s: floor.origin %s must be the style's lower-left corner %s"
                         % (args.world, origin, list(extent[:2])))
    if not 0.0005 <= res <= 0.1:
        raise SystemExit("generate_floor: %s: resolution %g m/px outside [0.0005, 0.1]" % (args.world, res))
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.world)), image)

    draw, seed = STYLES[style]
    rng = np.random.RandomState(seed)
    floor = Floor(extent, res)
    draw(floor, world, rng)
    rgb = np.clip(np.rint(floor.img), 0, 255).astype(np.uint8)
    ok, png = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 3])
    if not ok:
        raise SystemExit("generate_floor: PNG encoding failed")
    out_dir = os.path.dirname(os.path.abspath(out))
    fd, tmp = tempfile.mkstemp(prefix=".floor-", suffix=".png", dir=out_dir)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(png.tobytes())
        os.chmod(tmp, 0o644)
        os.replace(tmp, out)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    print("generate_floor: %s (%s, %dx%d px at %g m/px)" % (out, style, floor.w, floor.h, res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
