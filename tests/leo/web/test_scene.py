"""The scene the page shows: low-poly meshes of the world's geoms, and clicks picked by ray."""

import mujoco
import numpy as np
import pytest

from leo.sim.world import World
from leo.vocabulary.buttons import ButtonSpec
from leo.web.meshes import geom_color, geom_mesh, wall_mesh
from leo.web.scene import HIDDEN_GROUP, pick_button, pick_model


@pytest.fixture(scope="module")
def world() -> World:
    return World((ButtonSpec("red", "OFF"), ButtonSpec("green", "ON"), ButtonSpec("blue", "OFF")))


def test_the_scene_is_low_poly_and_keeps_each_geoms_shape_and_colour(world):
    model = world.model
    shown = pick_model(world)
    geoms = [g for g in range(model.ngeom) if shown.geom_group[g] < 3]
    triangles = sum(len(geom_mesh(model, g).faces) for g in geoms)
    assert len(geoms) >= 80 and triangles < 30_000  # mjviser's conversion: about 230,000
    cap = model.geom("button0_cap").id
    mesh = geom_mesh(model, cap)
    radius, half = model.geom_size[cap][:2]
    corner = np.array([radius, radius, half])
    centre = model.geom_pos[cap]
    assert np.allclose(mesh.bounds, [centre - corner, np.add(centre, corner)], atol=1e-9)
    red, green, blue, alpha = (int(c) for c in geom_color(model, cap))
    assert red > 3 * max(green, blue) and alpha == 255



WALLS = {"back_wall", "side_wall_l", "side_wall_r", "front_wall", "ceiling"}


def test_walls_and_ceiling_face_into_the_room_and_never_take_a_click(world):
    """Each is one quad whose front (the side three.js draws) faces the room's middle, so a
    camera outside sees through it; picks skip them."""
    model = world.model
    middle = np.array([0.5, 0.0, 1.0])
    for name in WALLS:
        geom = model.geom(name).id
        mesh = wall_mesh(model, geom)
        assert len(mesh.faces) == 2
        centre = mesh.vertices.mean(axis=0)
        assert all(np.dot(normal, middle - centre) > 0 for normal in mesh.face_normals), name
        assert geom_color(model, geom)[3] == 255
    shown = pick_model(world)
    hidden = {shown.geom(g).name for g in range(shown.ngeom) if shown.geom_group[g] == HIDDEN_GROUP}
    assert hidden == WALLS


def test_leos_fur_is_brown_as_in_mujoco(world):
    """A textured material is drawn in its texture's mean colour: brown fur, cream muzzle."""
    model = world.model
    red, green, blue, _ = (int(c) for c in geom_color(model, model.geom("ear_l").id))
    assert 100 < red < 200 and red > green > blue  # not white (255, 255, 255)
    cream = geom_color(model, model.geom("snout").id)
    assert cream[0] > 200 and cream[2] < cream[0] - 40


def test_a_ray_picks_the_button_it_hits_first(world):
    model = pick_model(world)
    data = mujoco.MjData(model)
    data.qpos[:] = world.data.qpos
    for slot in range(world.n_buttons):
        cap = world.data.geom_xpos[world.model.geom(f"button{slot}_cap").id]
        assert pick_button(model, data, np.add(cap, (0.0, 0.0, 0.3)), (0.0, 0.0, -1.0)) == slot
        from_teacher = np.add(cap, (0.4, 0.0, 0.3))
        assert pick_button(model, data, from_teacher, (-0.4, 0.0, -0.3)) == slot
    assert pick_button(model, data, [0.95, -0.7, 1.25], [0.0, 0.0, 1.0]) is None  # the ceiling
    assert pick_button(model, data, [0.95, -0.7, 1.25], [0.0, 0.0, -1.0]) is None  # the floor
