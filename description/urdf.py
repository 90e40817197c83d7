"""Export Leo's URDF from the compiled MJCF, and check it with two independent parsers.

The URDF is generated from the compiled `mujoco.MjModel`, not from the XML text, so every default
class, `fromto`, `fullinertia` and `euler` has already been resolved by MuJoCo. Frames:

- Body 0 becomes the root link `world`; every other body becomes a link of the same name, attached
  to its parent's link by a revolute joint (its hinge, same name) or a fixed joint (no joint).
- A URDF joint rotates its child link about the child frame's origin, while a MuJoCo hinge rotates
  about `jnt_pos` in the body frame. So a link's frame is its body's frame moved to `jnt_pos`
  (same orientation), and everything attached to the body is shifted by `-jnt_pos`.
- Each named site becomes a massless link of the same name on a fixed joint, so Pinocchio gives it
  as a frame.

Not exported, because URDF has no place for them: joint armature (add `dof_armature` to
Pinocchio's `model.armature` yourself), gravity, contacts and actuator dynamics. Geometry is
approximated where URDF lacks a primitive: a capsule becomes a cylinder plus two end spheres
(exact as a union), an ellipsoid a sphere of the mean of its semi-axes.
"""

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from description import LEO_URDF, LEO_XML
from description.joints import velocity_limits

DEFAULT_VELOCITY_LIMIT = 10.0
"""Joint speed limit in rad/s when neither the caller nor the model's `velocity_limit` numeric
gives one (URDF requires a velocity limit; MuJoCo has none)."""

VELOCITY_NUMERIC = "velocity_limit"
"""Name of the optional MJCF `<numeric>` giving the speed limit: size 1 (all joints) or njnt."""

_ZERO = 1e-14  # |x| below this is written as 0, so round-off noise does not churn the file.
_GIMBAL = 1e-8  # cos(pitch) below this is treated as pitch = +-pi/2 in the rpy conversion.
_DEFAULT_RGBA = (0.5, 0.5, 0.5, 1.0)  # MuJoCo's geom rgba; a geom with it shows its material's.
_GEOM = mujoco.mjtGeom
_HEADER = " Generated from the compiled MJCF by `python -m description.urdf`; do not edit. "


def _num(x: float) -> str:
    """Format a float deterministically, 12 significant digits (far below the 1e-6 contract)."""
    x = float(x)
    return "0" if abs(x) < _ZERO else f"{x:.12g}"


def _vec(values: np.ndarray) -> str:
    return " ".join(_num(v) for v in values)


def _quat_to_mat(quat: np.ndarray) -> np.ndarray:
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, np.asarray(quat, dtype=float))
    return mat.reshape(3, 3)


def mat_to_rpy(mat: np.ndarray) -> np.ndarray:
    """URDF roll-pitch-yaw (fixed axes, R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation matrix.

    At gimbal lock only yaw - roll (or yaw + roll) is defined: roll is set to 0 there, so frames
    rotated by exactly +-90 degrees about y (common in MJCF) round-trip to machine precision.
    """
    cos_pitch = math.hypot(mat[0, 0], mat[1, 0])
    pitch = math.atan2(-mat[2, 0], cos_pitch)
    if cos_pitch < _GIMBAL:
        return np.array([0.0, pitch, math.atan2(-mat[0, 1], mat[1, 1])])
    return np.array([math.atan2(mat[2, 1], mat[2, 2]), pitch, math.atan2(mat[1, 0], mat[0, 0])])


def _origin(parent: ET.Element, pos: np.ndarray, quat: np.ndarray) -> None:
    """Append `<origin>` for a frame at `pos` with MuJoCo orientation `quat` (w, x, y, z)."""
    rpy = mat_to_rpy(_quat_to_mat(quat))
    ET.SubElement(parent, "origin", xyz=_vec(pos), rpy=_vec(rpy))


def _name(model: mujoco.MjModel, obj: mujoco.mjtObj, index: int) -> str:
    return mujoco.mj_id2name(model, obj, index) or ""


def _joint_offsets(model: mujoco.MjModel) -> np.ndarray:
    """Per body, the position of its link frame in its body frame: `jnt_pos`, or 0 if jointless."""
    offsets = np.zeros((model.nbody, 3))
    for body in range(model.nbody):
        if model.body_jntnum[body] > 1:
            name = _name(model, mujoco.mjtObj.mjOBJ_BODY, body)
            raise ValueError(f"body {name!r} has {model.body_jntnum[body]} joints; URDF allows one")
        if model.body_jntnum[body] == 1:
            offsets[body] = model.jnt_pos[model.body_jntadr[body]]
    return offsets


def _velocity_limits(
    model: mujoco.MjModel, velocity_limit: float | Mapping[str, float] | None
) -> np.ndarray:
    """Per joint speed limit: the argument, else the `velocity_limit` numeric, else the default."""
    if isinstance(velocity_limit, Mapping):
        names = [_name(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(model.njnt)]
        missing = [n for n in names if n not in velocity_limit]
        if missing:
            raise ValueError(f"no velocity limit for joints {missing}")
        return np.array([float(velocity_limit[n]) for n in names])
    if velocity_limit is not None:
        return np.full(model.njnt, float(velocity_limit))
    numeric = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_NUMERIC, VELOCITY_NUMERIC)
    if numeric < 0:
        return np.full(model.njnt, DEFAULT_VELOCITY_LIMIT)
    adr, size = model.numeric_adr[numeric], model.numeric_size[numeric]
    if size not in (1, model.njnt):
        raise ValueError(f"numeric {VELOCITY_NUMERIC!r} has size {size}; expected 1 or njnt")
    return np.broadcast_to(model.numeric_data[adr : adr + size], model.njnt).copy()


def _effort(model: mujoco.MjModel, joint: int) -> float:
    """Torque limit of a joint: |gear| times the bound of its one force-limited joint actuator."""
    actuators = [
        a
        for a in range(model.nu)
        if model.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT
        and model.actuator_trnid[a, 0] == joint
    ]
    name = _name(model, mujoco.mjtObj.mjOBJ_JOINT, joint)
    if len(actuators) != 1:
        raise ValueError(f"joint {name!r} has {len(actuators)} actuators; expected exactly one")
    (act,) = actuators
    if not model.actuator_forcelimited[act]:
        raise ValueError(f"the actuator of joint {name!r} has no forcerange")
    return abs(model.actuator_gear[act, 0]) * np.abs(model.actuator_forcerange[act]).max()


def _material_rgba(model: mujoco.MjModel, mat: int) -> np.ndarray:
    """A material's colour, tinted by the mean texel of its colour texture if it has one.

    The mean is rounded to 0.01 so that platform differences in MuJoCo's procedural textures do
    not change the file.
    """
    rgba = model.mat_rgba[mat].astype(float)
    tex = model.mat_texid[mat, mujoco.mjtTextureRole.mjTEXROLE_RGB]
    if tex >= 0:
        channels = model.tex_nchannel[tex]
        size = model.tex_width[tex] * model.tex_height[tex] * channels
        texels = model.tex_data[model.tex_adr[tex] : model.tex_adr[tex] + size]
        rgba[:3] *= np.round(texels.reshape(-1, channels)[:, :3].mean(axis=0) / 255, 2)
    return rgba


def _rgba(model: mujoco.MjModel, geom: int) -> tuple[str, tuple[float, ...]]:
    """Material name and colour MuJoCo renders a geom with."""
    rgba = tuple(float(c) for c in model.geom_rgba[geom])
    mat = model.geom_matid[geom]
    if mat >= 0 and np.allclose(rgba, _DEFAULT_RGBA):
        rgba = tuple(float(c) for c in _material_rgba(model, mat))
        name = _name(model, mujoco.mjtObj.mjOBJ_MATERIAL, mat)
        if name:
            return name, rgba
    return "rgba_" + "_".join(f"{c:.6g}" for c in rgba), rgba


def _shapes(model: mujoco.MjModel, geom: int) -> list[tuple[ET.Element, np.ndarray]]:
    """URDF `<geometry>` children of a geom, each with its position in the geom's body frame."""
    kind, size, pos = model.geom_type[geom], model.geom_size[geom], model.geom_pos[geom]
    if kind == _GEOM.mjGEOM_SPHERE:
        return [(ET.Element("sphere", radius=_num(size[0])), pos)]
    if kind == _GEOM.mjGEOM_ELLIPSOID:
        return [(ET.Element("sphere", radius=_num(size.mean())), pos)]
    if kind == _GEOM.mjGEOM_BOX:
        return [(ET.Element("box", size=_vec(2 * size)), pos)]
    if kind == _GEOM.mjGEOM_CYLINDER:
        return [(ET.Element("cylinder", radius=_num(size[0]), length=_num(2 * size[1])), pos)]
    if kind == _GEOM.mjGEOM_CAPSULE:
        tip = _quat_to_mat(model.geom_quat[geom])[:, 2] * size[1]
        cylinder = ET.Element("cylinder", radius=_num(size[0]), length=_num(2 * size[1]))
        sphere = ET.Element("sphere", radius=_num(size[0]))
        return [(cylinder, pos), (sphere, pos - tip), (sphere, pos + tip)]
    name = _name(model, mujoco.mjtObj.mjOBJ_GEOM, geom)
    raise ValueError(f"geom {name!r} has type {_GEOM(kind).name}, which URDF cannot express")


def _add_geoms(
    link: ET.Element,
    model: mujoco.MjModel,
    body: int,
    offset: np.ndarray,
    materials: dict[str, tuple[float, ...]],
) -> None:
    """Append visual (groups 0-2, shown by default) and collision (colliding) elements."""
    first = model.body_geomadr[body]
    for geom in range(first, first + model.body_geomnum[body]):
        tags = []
        if model.geom_group[geom] < 3:
            tags.append("visual")
        if model.geom_contype[geom] or model.geom_conaffinity[geom]:
            tags.append("collision")
        name = _name(model, mujoco.mjtObj.mjOBJ_GEOM, geom)
        attrib = {"name": name} if name else {}
        for tag in tags:
            for shape, pos in _shapes(model, geom):
                element = ET.SubElement(link, tag, attrib)
                _origin(element, pos - offset, model.geom_quat[geom])
                ET.SubElement(element, "geometry").append(shape)
                if tag == "visual":
                    material, rgba = _rgba(model, geom)
                    materials.setdefault(material, rgba)
                    ET.SubElement(element, "material", name=material)


def _add_link(robot: ET.Element, name: str) -> ET.Element:
    return ET.SubElement(robot, "link", name=name)


def _add_joint(
    robot: ET.Element,
    name: str,
    kind: str,
    parent: str,
    child: str,
    pos: np.ndarray,
    quat: np.ndarray,
) -> ET.Element:
    joint = ET.SubElement(robot, "joint", name=name, type=kind)
    _origin(joint, pos, quat)
    ET.SubElement(joint, "parent", link=parent)
    ET.SubElement(joint, "child", link=child)
    return joint


def _add_inertial(link: ET.Element, model: mujoco.MjModel, body: int, offset: np.ndarray) -> None:
    """Mass, centre of mass and principal inertia (diagonal in the `iquat` frame)."""
    if model.body_mass[body] <= 0:
        return
    inertial = ET.SubElement(link, "inertial")
    _origin(inertial, model.body_ipos[body] - offset, model.body_iquat[body])
    ET.SubElement(inertial, "mass", value=_num(model.body_mass[body]))
    ixx, iyy, izz = (_num(i) for i in model.body_inertia[body])
    ET.SubElement(inertial, "inertia", ixx=ixx, ixy="0", ixz="0", iyy=iyy, iyz="0", izz=izz)


def _add_body_joint(
    robot: ET.Element,
    model: mujoco.MjModel,
    body: int,
    offsets: np.ndarray,
    velocity: np.ndarray,
) -> None:
    """Append the joint attaching a body's link to its parent's link."""
    parent = model.body_parentid[body]
    name = _name(model, mujoco.mjtObj.mjOBJ_BODY, body)
    parent_name = _name(model, mujoco.mjtObj.mjOBJ_BODY, parent)
    rot = _quat_to_mat(model.body_quat[body])
    pos = model.body_pos[body] + rot @ offsets[body] - offsets[parent]
    if model.body_jntnum[body] == 0:
        fixed = f"{parent_name}_to_{name}"
        _add_joint(robot, fixed, "fixed", parent_name, name, pos, model.body_quat[body])
        return
    jnt = model.body_jntadr[body]
    jnt_name = _name(model, mujoco.mjtObj.mjOBJ_JOINT, jnt)
    if model.jnt_type[jnt] != mujoco.mjtJoint.mjJNT_HINGE:
        kind = mujoco.mjtJoint(model.jnt_type[jnt]).name
        raise ValueError(f"joint {jnt_name!r} is {kind}; only hinges are exported")
    if not model.jnt_limited[jnt]:
        raise ValueError(f"joint {jnt_name!r} has no range; a URDF revolute joint needs one")
    joint = _add_joint(robot, jnt_name, "revolute", parent_name, name, pos, model.body_quat[body])
    ET.SubElement(joint, "axis", xyz=_vec(model.jnt_axis[jnt]))
    lower, upper = model.jnt_range[jnt]
    ET.SubElement(
        joint,
        "limit",
        lower=_num(lower),
        upper=_num(upper),
        effort=_num(_effort(model, jnt)),
        velocity=_num(velocity[jnt]),
    )
    dof = model.jnt_dofadr[jnt]
    ET.SubElement(
        joint,
        "dynamics",
        damping=_num(model.dof_damping[dof]),
        friction=_num(model.dof_frictionloss[dof]),
    )


def _add_sites(robot: ET.Element, model: mujoco.MjModel, body: int, offset: np.ndarray) -> None:
    """Append a massless link on a fixed joint for each named site of a body."""
    body_name = _name(model, mujoco.mjtObj.mjOBJ_BODY, body)
    for site in range(model.nsite):
        name = _name(model, mujoco.mjtObj.mjOBJ_SITE, site)
        if model.site_bodyid[site] != body or not name:
            continue
        _add_link(robot, name)
        pos, quat = model.site_pos[site] - offset, model.site_quat[site]
        _add_joint(robot, f"{body_name}_to_{name}", "fixed", body_name, name, pos, quat)


def _check_names(robot: ET.Element) -> None:
    """URDF link names and joint names must each be unique and non-empty."""
    for tag in ("link", "joint"):
        names = [e.get("name") for e in robot.findall(tag)]
        if "" in names:
            raise ValueError(f"a {tag} has no name (name every body in the MJCF)")
        duplicates = sorted({n for n in names if names.count(n) > 1})
        if duplicates:
            raise ValueError(f"duplicate {tag} names: {duplicates}")


def urdf_from_model(
    model: mujoco.MjModel, velocity_limit: float | Mapping[str, float] | None = None
) -> str:
    """URDF text of a compiled fixed-base, hinge-only, primitive-geom MuJoCo model (deterministic).

    Args:
        model: compiled model; body 0 becomes the root link `world`.
        velocity_limit: joint speed limit in rad/s, one for every joint or one per joint name;
            None reads the model's `velocity_limit` numeric if it has one, else uses
            DEFAULT_VELOCITY_LIMIT.
    """
    robot_name = model.names.split(b"\0", 1)[0].decode() or "robot"
    robot = ET.Element("robot", name=robot_name)
    robot.append(ET.Comment(_HEADER))
    offsets = _joint_offsets(model)
    velocity = _velocity_limits(model, velocity_limit)
    materials: dict[str, tuple[float, ...]] = {}
    for body in range(model.nbody):
        link = _add_link(robot, _name(model, mujoco.mjtObj.mjOBJ_BODY, body))
        _add_inertial(link, model, body, offsets[body])
        _add_geoms(link, model, body, offsets[body], materials)
        if body > 0:
            _add_body_joint(robot, model, body, offsets, velocity)
        _add_sites(robot, model, body, offsets[body])
    for index, (name, rgba) in enumerate(sorted(materials.items())):
        material = ET.Element("material", name=name)
        ET.SubElement(material, "color", rgba=" ".join(f"{c:.6g}" for c in rgba))
        robot.insert(1 + index, material)
    _check_names(robot)
    ET.indent(robot, space="  ")
    return '<?xml version="1.0"?>\n' + ET.tostring(robot, encoding="unicode") + "\n"


def write_urdf(path: Path | str = LEO_URDF, xml: Path | str = LEO_XML) -> Path:
    """Compile the MJCF at `xml` and write its URDF to `path`, with Leo's joint speed limits."""
    model = mujoco.MjModel.from_xml_path(str(xml))
    path = Path(path)
    path.write_text(urdf_from_model(model, velocity_limits()))
    return path


def check_urdf(path: Path | str = LEO_URDF) -> list[str]:
    """Load a URDF with Pinocchio and with yourdfpy; return the problems found (empty: ok).

    The two parsers are independent implementations (urdfdom and lxml-based), so a file both
    accept, with the same revolute joints, is one that ordinary URDF consumers will accept.
    """
    import yourdfpy  # A test extra; imported here so generating the URDF does not need it.

    problems = []
    pin_joints = None
    try:
        pin_model = pin.buildModelFromUrdf(str(path))
    except Exception as error:  # Any failure to load is a finding to report, not a crash.
        problems.append(f"pinocchio cannot load it: {error}")
    else:
        pin_joints = list(pin_model.names)[1:]
        if not pin_model.nq == pin_model.nv == pin_model.njoints - 1:
            problems.append("pinocchio: some joints are not 1-DoF")
        for kind in (pin.GeometryType.VISUAL, pin.GeometryType.COLLISION):
            try:
                pin.buildGeomFromUrdf(pin_model, str(path), kind)
            except Exception as error:  # Likewise.
                problems.append(f"pinocchio cannot load its {kind.name.lower()} geometry: {error}")
    try:
        urdf = yourdfpy.URDF.load(str(path), build_scene_graph=False, load_meshes=False)
    except Exception as error:  # Likewise.
        problems.append(f"yourdfpy cannot load it: {error}")
        return problems
    if not urdf.validate():
        problems.extend(f"yourdfpy: {error}" for error in urdf.errors)
    yourdfpy_joints = [joint.name for joint in urdf.actuated_joints]
    if pin_joints is not None and sorted(pin_joints) != sorted(yourdfpy_joints):
        problems.append("pinocchio and yourdfpy disagree on the joint names")
    return problems


def main() -> None:
    """Regenerate the checked-in `description/leo.urdf` from `description/leo.xml`."""
    path = write_urdf()
    problems = check_urdf(path)
    print(f"wrote {path}")
    print("URDF check: " + ("ok" if not problems else "; ".join(problems)))
    if problems:
        raise SystemExit(1)


if __name__ == "__main__":
    main()
