"""One tab's live 3D scene: the world's bodies in the browser, the buttons' lamps, picking.

The server sends each geom's mesh once (:mod:`leo.web.meshes`), in the MJCF's colours (Leo's
fur, the room's walls and ceiling, one-sided so the camera can orbit outside the room), under a
frame per body, and then only the poses of the bodies that moved; the browser draws them with
three.js, so a person orbits the view without the server rendering a pixel. A geom whose
material the world switches (a lit button's cap and LED ring) is recoloured when it changes;
the button the teacher points at wears a ring (:meth:`SceneView.mark`). The lights are plain (no
image-based environment, which a browser without a GPU takes seconds a frame to draw), and
nothing casts shadows. Pose updates come from the physics thread through
:meth:`SceneView.on_step`, at most ``fps`` per second of wall time. A click is a ray;
:meth:`SceneView.pick` casts it into the scene as last shown.
"""

import copy
import threading
import time

import mujoco
import numpy as np
import trimesh
import viser

from description.scene import button_of_part
from leo.sim.world import World
from leo.web.meshes import geom_color, geom_mesh, wall_mesh

FPS = 30.0
"""Pose updates sent to the browser per second of wall time (at most)."""
VISIBLE_GROUPS = np.array([1, 1, 1, 0, 0, 0], dtype=np.uint8)
"""The geom groups the view shows (visual geoms; collision geoms are group 3), also for picks."""
HIDDEN_GROUP = 5
FLOOR = "floor"
MOVED = 1e-5
"""A body whose position or orientation changed less than this since it was last sent stays."""

KEY_LIGHT = (0.6, -0.6, 2.2)
"""Where the scene's key light is (as in the MJCF), shining towards the origin."""

# Where the view starts: beside the table on Leo's right, Leo on the left of the page and the
# teacher right of the middle, both clear of the panel on the page's right.
CAMERA_POSITION = (0.75, -1.3, 1.45)
CAMERA_LOOK_AT = (0.72, 0.15, 0.9)
MARK_COLOR = (255, 200, 0)
"""The ring around the button the teacher points at."""
MARK_RADII = (0.024, 0.032)
"""Inner and outer radius of the ring (m), just outside a button's cap."""


class SceneView:
    """The scene one client sees, fed from one session's physics.

    Args:
        client: The browser tab (its own scene; other tabs see their own).
        fps: Pose updates per second of wall time (at most).
    """

    def __init__(self, client: viser.ClientHandle, fps: float = FPS) -> None:
        self.client = client
        self.fps = fps
        self.frames = 0
        self.world: World | None = None
        self._bodies: dict[int, viser.FrameHandle] = {}
        self._geoms: dict[int, viser.MeshHandle] = {}
        self._lock = threading.Lock()
        self._last = 0.0
        self._mark: viser.MeshHandle | None = None
        self.marked: int | None = None
        """The slot the ring is around (None: no ring)."""
        client.scene.set_up_direction("+z")
        client.scene.configure_environment_map(hdri=None)
        client.scene.configure_default_lights(enabled=False)
        client.scene.add_light_hemisphere("/lights/sky", sky_color=(255, 255, 255),
                                          ground_color=(110, 100, 90), intensity=2.2)
        client.scene.add_light_directional("/lights/key", intensity=1.6,
                                           position=KEY_LIGHT)
        client.camera.position = CAMERA_POSITION
        client.camera.look_at = CAMERA_LOOK_AT

    def show(self, world: World) -> None:
        """Build the scene of a (new) world and draw its state now."""
        with self._lock:
            self._clear()
            self.world = world
            self._pick_model = pick_model(world)
            self._pick_data = mujoco.MjData(self._pick_model)
            model, data = world.model, world.data
            if self._mark is not None:
                self._mark.remove()
            self.marked, self._mark = None, None
            geoms = [g for g in range(model.ngeom) if model.geom_group[g] < 3
                     and geom_color(model, g)[3] > 0]
            with self.client.atomic():
                for geom in geoms:
                    self._add_geom(model, data, geom)
            self._moving = np.array([b for b in self._bodies if _moves(model, b)], dtype=int)
            self._sent_pos = data.xpos[self._moving].copy()
            self._sent_quat = data.xquat[self._moving].copy()
            self._materials = model.geom_matid.copy()
            self._push(data)

    def _add_geom(self, model: mujoco.MjModel, data: mujoco.MjData, geom: int) -> None:
        """A geom's mesh under its body's frame (made with the body's first geom)."""
        body = int(model.geom_bodyid[geom])
        name = f"/world/{model.body(body).name or body}"
        if body not in self._bodies:
            self._bodies[body] = self.client.scene.add_frame(
                name, show_axes=False, position=data.xpos[body], wxyz=data.xquat[body])
        wall = _is_wall(model, geom)
        mesh = wall_mesh(model, geom) if wall else geom_mesh(model, geom)
        rgba = geom_color(model, geom)
        self._geoms[geom] = self.client.scene.add_mesh_simple(
            f"{name}/{model.geom(geom).name or geom}", mesh.vertices, mesh.faces,
            color=tuple(int(c) for c in rgba[:3]),
            opacity=None if rgba[3] == 255 else rgba[3] / 255, side="front",
            cast_shadow=False, receive_shadow=False)

    def mark(self, slot: int | None) -> None:
        """Put the ring around a button's cap (None: take it away)."""
        with self._lock:
            if self._mark is not None:
                self._mark.remove()
                self._mark, self.marked = None, None
            if slot is None or self.world is None:
                return
            data = self.world.data
            top = data.site(f"button{slot}_cap_top").xpos
            ring = trimesh.creation.annulus(*MARK_RADII, height=0.004, sections=32)
            self._mark = self.client.scene.add_mesh_simple(
                "/pointed", ring.vertices, ring.faces, color=MARK_COLOR, side="double",
                position=tuple(np.add(top, (0.0, 0.0, 0.003))), cast_shadow=False,
                receive_shadow=False)
            self.marked = slot
        self.client.flush()

    def on_step(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """After a physics step: send what moved if a frame is due."""
        world = self.world
        if world is None or model is not world.model:
            return
        now = time.perf_counter()
        if now - self._last < 1.0 / self.fps:
            return
        self._last = now
        with self._lock:
            self._push(data)

    def pick(self, origin: np.ndarray, direction: np.ndarray) -> int | None:
        """The slot of the button the ray first hits in the scene as last shown, if any."""
        with self._lock:
            if self.world is None:
                return None
            return pick_button(self._pick_model, self._pick_data, origin, direction)

    def _push(self, data: mujoco.MjData) -> None:
        """Send the poses and the materials that changed (a lit button's lamps); remember the
        state for picks."""
        model = self.world.model
        self._pick_data.qpos[:] = data.qpos
        self._pick_data.mocap_pos[:] = data.mocap_pos
        self._pick_data.mocap_quat[:] = data.mocap_quat
        pos, quat = data.xpos[self._moving], data.xquat[self._moving]
        moved = (np.abs(pos - self._sent_pos).max(axis=1) > MOVED) | (
            np.abs(quat - self._sent_quat).max(axis=1) > MOVED)
        with self.client.atomic():
            for k in np.flatnonzero(moved):
                handle = self._bodies[int(self._moving[k])]
                handle.position, handle.wxyz = pos[k], quat[k]
            for geom in np.flatnonzero(model.geom_matid != self._materials):
                if geom in self._geoms:
                    self._geoms[geom].color = tuple(int(c) for c in geom_color(model, geom)[:3])
                self._materials[geom] = model.geom_matid[geom]
        self.client.flush()
        self._sent_pos[moved], self._sent_quat[moved] = pos[moved], quat[moved]
        self.frames += 1

    def _clear(self) -> None:
        for handle in self._bodies.values():
            handle.remove()  # and the geoms' meshes under it
        self._bodies, self._geoms = {}, {}


def _is_wall(model: mujoco.MjModel, geom: int) -> bool:
    """A plane other than the floor: a wall or the ceiling."""
    return bool(model.geom_type[geom] == mujoco.mjtGeom.mjGEOM_PLANE
                and model.geom(geom).name != FLOOR)


def _moves(model: mujoco.MjModel, body: int) -> bool:
    """Whether a body can move: on a joint, or a mocap body (the teacher's head and arm)."""
    return bool(model.body_weldid[body] != 0 or model.body_mocapid[body] >= 0)


def pick_button(model: mujoco.MjModel, data: mujoco.MjData, origin, direction) -> int | None:
    """The slot of the button (cap, housing) a ray first hits among the shown geoms, if any;
    ``data`` holds the joint state, the bodies are placed from it here."""
    mujoco.mj_kinematics(model, data)
    geom = np.zeros(1, dtype=np.int32)
    unit = np.asarray(direction, float) / np.linalg.norm(direction)
    distance = mujoco.mj_ray(model, data, np.asarray(origin, float), unit, VISIBLE_GROUPS, 1, -1,
                             geom)
    return _button_of(model, int(geom[0])) if distance >= 0 else None


def pick_model(world: World) -> mujoco.MjModel:
    """A copy of the world's model for picks: the walls and the ceiling (one-sided in the view,
    so a camera outside the room sees through them) in a hidden group, so a click never stops
    on them."""
    model = copy.copy(world.model)
    for geom in range(model.ngeom):
        if _is_wall(model, geom):
            model.geom_group[geom] = HIDDEN_GROUP
    return model


def _button_of(model: mujoco.MjModel, geom: int) -> int | None:
    """The slot whose button (housing, cap or LED) a geom belongs to, if any."""
    return button_of_part(model.geom(geom).name)
