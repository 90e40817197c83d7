"""Leo's faces: every expression and facial cue posed, measured at its landmarks, and drawn.

`leo faces --out FILE.png` writes a contact sheet of every face from the `face` camera. The
landmarks are the face sites of `description/leo.xml` (ear tips, brows, lid edges, mouth corners,
lip centres, nose); `landmark_motion` says how far each moves from neutral, in millimetres in the
head's frame and in pixels in a camera's image.
"""

import argparse

import mujoco
import numpy as np
from PIL import Image, ImageDraw, ImageFont

from control import gestures as g
from description.scene import build_scene
from leo.arguments import size_in
from leo.paths import plan_outputs
from leo.sim.render import FrameRenderer

LANDMARKS = (
    "ear_tip_l", "ear_tip_r", "brow_inner_tip_l", "brow_inner_tip_r", "brow_outer_tip_l",
    "brow_outer_tip_r", "lid_upper_edge_l", "lid_upper_edge_r", "lid_lower_edge_l",
    "lid_lower_edge_r", "mouth_corner_l", "mouth_corner_r", "lip_upper_mid", "lip_lower_mid",
    "nose_tip",
)
"""The face's landmark sites."""
HEAD = "head_pitch_link"
"""The body whose frame (x forward, y Leo's left, z up) landmark motions are given in."""
MOUTH = (
    ("corner_l", "lip_upper_l"), ("lip_upper_l", "lip_upper_c"), ("lip_upper_c", "lip_upper_r"),
    ("lip_upper_r", "corner_r"), ("corner_l", "lip_lower_l"), ("lip_lower_l", "lip_lower_c"),
    ("lip_lower_c", "lip_lower_r"), ("lip_lower_r", "corner_r"),
)
"""Neighbouring lip capsules, once round the mouth: corner, upper lips, corner, lower lips."""
CUES = {"perk ears": g.perk_ears, "droop ears": g.droop_ears, "blink": g.blink}
"""Facial cues of Table I beside the expressions; a cue is shown at its first keyframe (a blink
with the lids closed)."""
SHEET_COLORS = ("red", "green", "blue")
"""The scene the sheet is drawn in."""
COLUMNS = 3
LABEL_FONT = ImageFont.load_default(size=20)
"""Pillow's own scalable font: no system font needed."""


def face_gestures(model: mujoco.MjModel, qpos: np.ndarray) -> dict[str, g.Gesture]:
    """Every expression and facial cue as a gesture from `qpos`, by name."""
    faces = {name: g.expression(model, qpos, name) for name in g.EXPRESSIONS}
    return faces | {name: cue(model, qpos) for name, cue in CUES.items()}


def posed(model: mujoco.MjModel, qpos: np.ndarray, gesture: g.Gesture) -> np.ndarray:
    """The joint vector `qpos` with the gesture's first keyframe applied."""
    q = np.array(qpos, dtype=float)
    q[[model.joint(j).qposadr[0] for j in gesture.joints]] = gesture.keyframes[0].q
    return q


def landmarks(model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
    """World positions of the face's landmarks in `data` (kinematics must be current)."""
    return {name: data.site(name).xpos.copy() for name in LANDMARKS}


def in_head_frame(data: mujoco.MjData, vector: np.ndarray) -> np.ndarray:
    """A world vector expressed in the head's frame."""
    return data.body(HEAD).xmat.reshape(3, 3).T @ vector


def project(
    model: mujoco.MjModel, data: mujoco.MjData, camera: str, point: np.ndarray,
    size: tuple[int, int] = (640, 480),
) -> np.ndarray:
    """Pixel (column, row) of a world point in a camera's image of the given size."""
    cam = model.camera(camera).id
    width, height = size
    rot = data.cam_xmat[cam].reshape(3, 3)
    local = rot.T @ (point - data.cam_xpos[cam])
    focal = 0.5 * height / np.tan(np.radians(model.cam_fovy[cam]) / 2.0)
    return np.array([width / 2 + focal * local[0] / -local[2],
                     height / 2 - focal * local[1] / -local[2]])


def lip_gaps(
    model: mujoco.MjModel, data: mujoco.MjData, camera: str = "face"
) -> dict[tuple[str, str], float]:
    """How far apart neighbouring lip capsules (`MOUTH`) look from a camera (mm; negative where
    they overlap): the gap between their outlines in the image, scaled to the depth of the pair
    (kinematics and cameras must be current)."""
    cam = model.camera(camera).id
    rot, origin = data.cam_xmat[cam].reshape(3, 3), data.cam_xpos[cam]

    def outline(name: str) -> tuple[np.ndarray, np.ndarray, float, float]:
        geom = data.geom(name)
        radius, half = model.geom(name).size[:2]
        axis = geom.xmat.reshape(3, 3)[:, 2] * half
        ends = [rot.T @ (geom.xpos + s * axis - origin) for s in (-1.0, 1.0)]
        return ends[0], ends[1], float(radius), float(-(ends[0][2] + ends[1][2]) / 2)

    gaps = {}
    for a, b in MOUTH:
        (a0, a1, ra, da), (b0, b1, rb, db) = outline(a), outline(b)
        depth = (da + db) / 2
        flat = [p[:2] * depth / -p[2] for p in (a0, a1, b0, b1)]
        scale_a, scale_b = depth / da, depth / db
        distance = _segment_distance(*flat)
        gaps[(a, b)] = (distance - ra * scale_a - rb * scale_b) * 1000.0
    return gaps


def _segment_distance(a0: np.ndarray, a1: np.ndarray, b0: np.ndarray, b1: np.ndarray) -> float:
    """The least distance between two segments in the plane (0 where they cross)."""
    def side(p, q, r):
        return np.sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]))

    if side(a0, a1, b0) * side(a0, a1, b1) < 0 and side(b0, b1, a0) * side(b0, b1, a1) < 0:
        return 0.0
    return min(_point_segment(a0, b0, b1), _point_segment(a1, b0, b1),
               _point_segment(b0, a0, a1), _point_segment(b1, a0, a1))


def _point_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    along = np.clip(np.dot(p - a, b - a) / max(np.dot(b - a, b - a), 1e-12), 0.0, 1.0)
    return float(np.linalg.norm(p - (a + along * (b - a))))


def landmark_motion(
    model: mujoco.MjModel, before: np.ndarray, after: np.ndarray,
    cameras: tuple[str, ...] = ("face", "close"), size: tuple[int, int] = (640, 480),
) -> dict[str, dict[str, np.ndarray | float]]:
    """How each landmark moves from joint vector `before` to `after`.

    Per landmark: `mm`, its displacement in the head's frame at `before` (mm, x forward, y left,
    z up), and per camera the distance its image moves (pixels).
    """
    data = mujoco.MjData(model)
    points, pixels = [], []
    for q in (before, after):
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        mujoco.mj_camlight(model, data)
        marks = landmarks(model, data)
        points.append((marks, data.body(HEAD).xmat.reshape(3, 3).copy()))
        pixels.append({c: {n: project(model, data, c, p, size) for n, p in marks.items()}
                       for c in cameras})
    (start, rot), (end, _) = points
    return {
        n: {"mm": rot.T @ (end[n] - start[n]) * 1000.0}
        | {c: float(np.linalg.norm(pixels[1][c][n] - pixels[0][c][n])) for c in cameras}
        for n in LANDMARKS
    }


def contact_sheet(size: tuple[int, int] = (320, 240)) -> Image.Image:
    """Every face of Leo from the `face` camera, labelled, in a grid."""
    model = build_scene(SHEET_COLORS)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    home = data.qpos.copy()
    renderer = FrameRenderer(model, "face", size)
    tiles = []
    for name, gesture in face_gestures(model, home).items():
        data.qpos[:] = posed(model, home, gesture)
        mujoco.mj_forward(model, data)
        tile = Image.fromarray(renderer.render(data))
        ImageDraw.Draw(tile).text((8, 4), name, fill=(255, 255, 255), font=LABEL_FONT)
        tiles.append(tile)
    renderer.close()
    width, height = size
    rows = -(-len(tiles) // COLUMNS)
    sheet = Image.new("RGB", (COLUMNS * width, rows * height))
    for i, tile in enumerate(tiles):
        sheet.paste(tile, ((i % COLUMNS) * width, (i // COLUMNS) * height))
    return sheet


SIZE = size_in((16, 1920), (16, 1080))
"""The size of one face on the sheet."""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """The `leo faces` subcommand."""
    faces = subparsers.add_parser("faces", help="a contact sheet of every expression (PNG)")
    faces.add_argument("--out", required=True, help="PNG file to write")
    faces.add_argument("--size", type=SIZE, default="320x240",
                       help=f"WIDTHxHEIGHT of each face, {SIZE} (default: 320x240)")
    faces.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Write the contact sheet; the output is checked before anything renders."""
    out = plan_outputs({"--out": args.out}, suffixes={"--out": ".png"})["--out"]
    sheet = contact_sheet(args.size)
    with out.staged() as temporary:
        sheet.save(temporary, format="PNG")
    print(f"wrote {args.out}")
    return 0
