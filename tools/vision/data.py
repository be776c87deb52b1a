"""The rendered dataset (tools/dataset's make_dataset output) as training tensors.

Images are resized from the camera's 320 x 240 to the network's 320 x 224 with OpenCV's
INTER_AREA, as the agent does (agent/vision/network_input.cpp). Targets live at 1/4 of the
network input (80 x 56 cells); a cell's centre is at (j + 0.5, i + 0.5) in cell units:
- heatmaps: a Gaussian (peak 1, sigma in cells) per object at its key point: the ball's centre,
  a goalpost's foot, a robot's ground point (between its feet); other robots only, never the
  camera's own body. Sigma is 1 cell, except for a near robot: there the point between two big
  feet is ambiguous by more than a cell, and a 1-cell target taught the network a flat, weak
  peak (most robots within 2 m peaked at 0.2-0.5); its sigma grows with the robot's visible
  height, ROBOT_SIGMA_PER_HEIGHT of it, up to ROBOT_SIGMA_MAX_CELLS.
- segmentation: per cell the fractions of background (objects count as background), field and
  line pixels; a cell is `line` when at least LINE_FRACTION of it is line, else the larger of
  background and field.
"""
import json
import os

import cv2
import numpy as np

NET_W, NET_H = 320, 224
OUT_W, OUT_H = NET_W // 4, NET_H // 4
LINE_FRACTION = 0.2
SIGMA_CELLS = 1.0
ROBOT_SIGMA_PER_HEIGHT = 0.05
ROBOT_SIGMA_MAX_CELLS = 2.5
# an object gets a heatmap peak when this many of its pixels are visible (camera resolution)
MIN_VISIBLE_PX = {"ball": 6, "goalpost": 20, "robot": 40}
# a goalpost foot or robot ground point counts only when the object shows within this many
# pixels of it (the key point is not hidden behind something else)
KEYPOINT_SUPPORT_PX = 4
CLASS_INDEX = {"ball": 0, "goalpost": 1, "robot": 2}


def segment_target(class_map):
    """Class map (camera resolution, render::LabelClass) -> 1/4-resolution target class per cell."""
    fractions = []
    for c in (0, 1, 2):
        one_hot = (class_map == c).astype(np.float32)
        if c == 0:
            one_hot += (class_map >= 3).astype(np.float32)
        fractions.append(cv2.resize(one_hot, (OUT_W, OUT_H), interpolation=cv2.INTER_AREA))
    background, field, line = fractions
    target = np.where(field > background, 1, 0).astype(np.int64)
    target[line >= LINE_FRACTION] = 2
    return target


def keypoint_supported(instance_map, instance, uv, radius_px):
    h, w = instance_map.shape
    u, v = int(uv[0]), int(uv[1])
    u0, u1 = max(0, u - radius_px), min(w, u + radius_px + 1)
    v0, v1 = max(0, v - radius_px), min(h, v + radius_px + 1)
    if u0 >= u1 or v0 >= v1:
        return False
    return bool((instance_map[v0:v1, u0:u1] == instance).any())


def robot_sigma_cells(instance_map, instance):
    """The target's sigma for a robot: grows with its visible height in cells (see above)."""
    rows = np.nonzero((instance_map == instance).any(axis=1))[0]
    height_cells = (rows.max() - rows.min() + 1) * OUT_H / instance_map.shape[0] if rows.size else 0.0
    return float(np.clip(ROBOT_SIGMA_PER_HEIGHT * height_cells, SIGMA_CELLS, ROBOT_SIGMA_MAX_CELLS))


def keypoints(annotation, instance_map):
    """[(class index, u_px, v_px, sigma_cells)] at camera resolution for the objects that get a
    peak."""
    points = []
    for o in annotation["objects"]:
        cls = o["class"]
        if cls not in CLASS_INDEX or o["visible_px"] < MIN_VISIBLE_PX[cls]:
            continue
        if cls == "ball":
            if not o["centre_in_image"]:
                continue
            uv = o["centre_px"]
        else:
            if o.get("camera_robot", False) or not o["ground_in_image"]:
                continue
            uv = o["ground_px"]
            if not keypoint_supported(instance_map, o["instance"], uv, KEYPOINT_SUPPORT_PX):
                continue
        sigma = SIGMA_CELLS
        if cls == "robot":
            sigma = robot_sigma_cells(instance_map, o["instance"])
        points.append((CLASS_INDEX[cls], float(uv[0]), float(uv[1]), sigma))
    return points


def to_cells(u_px, v_px, width_px, height_px):
    return u_px * OUT_W / width_px, v_px * OUT_H / height_px


def render_heatmaps(points_cells, flip=False):
    """3 x OUT_H x OUT_W Gaussians (max where they overlap) at (class, x_cell, y_cell, sigma_cells)
    points."""
    heat = np.zeros((3, OUT_H, OUT_W), np.float32)
    xs = np.arange(OUT_W, dtype=np.float32) + 0.5
    ys = np.arange(OUT_H, dtype=np.float32) + 0.5
    for cls, x, y, sigma in points_cells:
        if flip:
            x = OUT_W - x
        g = np.exp(-((xs[None, :] - x) ** 2 + (ys[:, None] - y) ** 2) / (2 * sigma ** 2))
        np.maximum(heat[cls], g, out=heat[cls])
    return heat


class Dataset:
    """Every image of one or more make_dataset directories, in memory at network resolution."""

    def __init__(self, directories, limit=None):
        if isinstance(directories, str):
            directories = [directories]
        annotations = []
        for directory in directories:
            with open(os.path.join(directory, "annotations.jsonl")) as f:
                annotations += [(directory, json.loads(line)) for line in f]
        if limit:
            annotations = annotations[:limit]
        n = len(annotations)
        self.images = np.zeros((n, NET_H, NET_W, 3), np.uint8)
        self.segments = np.zeros((n, OUT_H, OUT_W), np.int64)
        self.points = []
        self.designs = []
        # ball pixels at network resolution: (row0, col0, mask, rgb) for design substitution
        self.balls = []
        for i, (directory, a) in enumerate(annotations):
            bgr = cv2.imread(os.path.join(directory, a["image"]), cv2.IMREAD_COLOR)
            h, w = bgr.shape[:2]
            self.images[i] = cv2.cvtColor(cv2.resize(bgr, (NET_W, NET_H), interpolation=cv2.INTER_AREA),
                                          cv2.COLOR_BGR2RGB)
            class_map = cv2.imread(os.path.join(directory, a["class_map"]), cv2.IMREAD_UNCHANGED)
            instance_map = cv2.imread(os.path.join(directory, a["instance_map"]), cv2.IMREAD_UNCHANGED)
            self.segments[i] = segment_target(class_map)
            self.points.append([(c,) + to_cells(u, v, w, h) + (sigma,) for c, u, v, sigma in keypoints(a, instance_map)])
            self.designs.append(a["ball_design"])
            ball = cv2.resize((instance_map == 1).astype(np.uint8), (NET_W, NET_H), interpolation=cv2.INTER_NEAREST)
            rows, cols = np.nonzero(ball)
            if rows.size >= 12:
                r0, r1, c0, c1 = rows.min(), rows.max() + 1, cols.min(), cols.max() + 1
                self.balls.append((r0, c0, ball[r0:r1, c0:c1].astype(bool)))
            else:
                self.balls.append(None)
        self.with_ball = [i for i, b in enumerate(self.balls) if b is not None and b[2].size >= 36]

    def __len__(self):
        return len(self.images)


def synthetic_ball_pattern(rng, h, w):
    """A random ball-like pattern: two or three colours in stripes, blobs or panels."""
    colours = rng.uniform(0, 255, size=(3, 3))
    if rng.random() < 0.5:
        colours[0] = rng.uniform(200, 255, size=3)  # most designs are mostly white
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    yy = yy / max(h, 1) * 2 - 1
    xx = xx / max(w, 1) * 2 - 1
    kind = rng.integers(3)
    if kind == 0:
        angle = rng.uniform(0, np.pi)
        freq = rng.uniform(1.5, 5)
        s = np.sin((np.cos(angle) * xx + np.sin(angle) * yy) * freq * np.pi + rng.uniform(0, 6.3))
    elif kind == 1:
        s = np.zeros((h, w), np.float32)
        for _ in range(rng.integers(2, 7)):
            cx, cy, r = rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.15, 0.5)
            s += np.exp(-((xx - cx) ** 2 + (yy - cy) ** 2) / (2 * r * r))
        s = s - s.mean()
    else:
        f = rng.uniform(1, 3)
        s = np.sin(xx * f * np.pi + rng.uniform(0, 6.3)) * np.sin(yy * f * np.pi + rng.uniform(0, 6.3))
    index = np.where(s > 0.3, 1, np.where(s < -0.3, 2, 0))
    return colours[index]


def substitute_ball(image, ball, rng, source=None):
    """Repaints the ball in `image` (H x W x 3 uint8, in place) with another design, keeping its
    shading: with `source` (an rgb crop and mask of another image's ball) that design, else a
    synthetic one."""
    r0, c0, mask = ball
    h, w = mask.shape
    crop = image[r0:r0 + h, c0:c0 + w].astype(np.float32)
    luminance = crop.mean(axis=2)
    reference = max(np.percentile(luminance[mask], 90), 1.0)
    if source is None:
        pattern = synthetic_ball_pattern(rng, h, w)
        shading = np.clip(luminance / reference, 0.0, 1.2)[..., None]
        paint = mask
    else:
        src_rgb, src_mask = source
        pattern = cv2.resize(src_rgb, (w, h), interpolation=cv2.INTER_LINEAR).astype(np.float32)
        shading = 1.0
        paint = mask & (cv2.resize(src_mask.astype(np.uint8), (w, h), interpolation=cv2.INTER_NEAREST) > 0)
    crop[paint] = np.clip(pattern * shading, 0, 255)[paint]
    image[r0:r0 + h, c0:c0 + w] = crop.astype(np.uint8)
