"""A MuJoCo model's geoms as low-poly meshes in their body's frame, with their colours, for the
browser.

mjviser draws a capsule with 4,096 triangles (trimesh's default), which puts Leo's scene at
about 230,000: a GPU does not mind, but a browser without one (a headless test, a machine like
this one) then draws about one frame a second. The same shapes at 80 to 320 triangles each
keep the scene near 25,000, which a software renderer draws at interactive rates. Colours are
the geom's material colour (or its own), flat; a textured material (Leo's fur) is drawn in its
texture's mean colour, so Leo is as brown in the page as in MuJoCo. A wall is one quad that
faces into the room (:func:`wall_mesh`), drawn one-sided: seen from outside it is not there.
"""

import mujoco
import numpy as np
import trimesh

SPHERE_SUBDIVISIONS = 2
CAPSULE_COUNT = (12, 8)
CYLINDER_SECTIONS = 16
PLANE_THICKNESS = 0.002
"""A plane becomes a slab this thick (m), its top at the plane."""

_GEOM = mujoco.mjtGeom


def geom_mesh(model: mujoco.MjModel, geom: int) -> trimesh.Trimesh:
    """One geom as a mesh in its body's frame."""
    kind, size = model.geom_type[geom], model.geom_size[geom]
    if kind == _GEOM.mjGEOM_SPHERE:
        mesh = trimesh.creation.icosphere(SPHERE_SUBDIVISIONS, radius=size[0])
    elif kind == _GEOM.mjGEOM_ELLIPSOID:
        mesh = trimesh.creation.icosphere(SPHERE_SUBDIVISIONS)
        mesh.apply_scale(size)
    elif kind == _GEOM.mjGEOM_CAPSULE:
        mesh = trimesh.creation.capsule(2 * size[1], size[0], count=CAPSULE_COUNT)
    elif kind == _GEOM.mjGEOM_CYLINDER:
        mesh = trimesh.creation.cylinder(size[0], 2 * size[1], sections=CYLINDER_SECTIONS)
    elif kind == _GEOM.mjGEOM_BOX:
        mesh = trimesh.creation.box(2 * size)
    elif kind == _GEOM.mjGEOM_PLANE:
        mesh = trimesh.creation.box((2 * size[0], 2 * size[1], PLANE_THICKNESS))
        mesh.apply_translation((0, 0, -PLANE_THICKNESS / 2))
    elif kind == _GEOM.mjGEOM_MESH:
        mesh = _model_mesh(model, int(model.geom_dataid[geom]))
    else:
        raise ValueError(f"geom {model.geom(geom).name!r}: type {kind} is not drawn")
    pose = trimesh.transformations.quaternion_matrix(model.geom_quat[geom])
    pose[:3, 3] = model.geom_pos[geom]
    return mesh.apply_transform(pose)


def geom_color(model: mujoco.MjModel, geom: int) -> np.ndarray:
    """The geom's RGBA as bytes: its material's colour (times its texture's mean colour) if it
    has one, else its own."""
    material = model.geom_matid[geom]
    if material < 0:
        rgba = model.geom_rgba[geom]
    else:
        rgba = model.mat_rgba[material].copy()
        texture = model.mat_texid[material][mujoco.mjtTextureRole.mjTEXROLE_RGB]
        if texture >= 0:
            rgba[:3] *= _mean_texel(model, int(texture))
    return np.round(255 * np.clip(rgba, 0, 1)).astype(np.uint8)


def wall_mesh(model: mujoco.MjModel, geom: int) -> trimesh.Trimesh:
    """A plane as one quad in its body's frame, wound to face along the plane's +z (into the
    room): drawn one-sided, it hides nothing from a camera outside."""
    x, y = model.geom_size[geom][:2]
    corners = np.array([[-x, -y, 0.0], [x, -y, 0.0], [x, y, 0.0], [-x, y, 0.0]])
    mesh = trimesh.Trimesh(corners, [[0, 1, 2], [0, 2, 3]], process=False)
    pose = trimesh.transformations.quaternion_matrix(model.geom_quat[geom])
    pose[:3, 3] = model.geom_pos[geom]
    return mesh.apply_transform(pose)


def _mean_texel(model: mujoco.MjModel, texture: int) -> np.ndarray:
    """The mean RGB (0..1) of a texture's pixels."""
    start = model.tex_adr[texture]
    channels = model.tex_nchannel[texture]
    count = model.tex_width[texture] * model.tex_height[texture] * channels
    pixels = model.tex_data[start:start + count].reshape(-1, channels)[:, :3]
    return pixels.mean(axis=0) / 255.0


def _model_mesh(model: mujoco.MjModel, mesh: int) -> trimesh.Trimesh:
    start, count = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
    first, faces = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
    return trimesh.Trimesh(model.mesh_vert[start:start + count].copy(),
                           model.mesh_face[first:first + faces].copy(), process=False)
