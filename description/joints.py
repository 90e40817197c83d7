"""Leo's joint table: the 65 actuated hinges by group, and the kinematic limits of each group.

This is the one source of Leo's joint limits. Position ranges are each joint's `range` in
`leo.xml` (per joint, as MuJoCo and Menagerie keep them); velocity, acceleration and jerk are
per group here. `control.limits.joint_limits` joins the two for the planners: the IK bounds its
steps by the velocities and ruckig uses all three; the URDF export writes the velocities.
Effort limits are the actuators' `forcerange` in `leo.xml`.
"""

from dataclasses import dataclass

SIDES = ("l", "r")

JOINT_GROUPS: dict[str, tuple[str, ...]] = {
    "torso": ("torso_yaw", "torso_pitch", "torso_roll"),
    "neck": ("neck_yaw", "neck_pitch", "neck_roll", "head_pitch"),
    "eyes": ("eye_pan_l", "eye_tilt_l", "eye_pan_r", "eye_tilt_r"),
    "eyelids": ("lid_upper_l", "lid_lower_l", "lid_upper_r", "lid_lower_r"),
    "brows": ("brow_inner_l", "brow_outer_l", "brow_inner_r", "brow_outer_r"),
    "ears": ("ear_yaw_l", "ear_pitch_l", "ear_yaw_r", "ear_pitch_r"),
    "mouth": (
        "jaw", "lip_upper_l", "lip_upper_c", "lip_upper_r", "lip_lower_l", "lip_lower_c",
        "lip_lower_r", "corner_raise_l", "corner_pull_l", "corner_raise_r", "corner_pull_r",
        "snout",
    ),
    "arms": tuple(
        f"{j}_{s}"
        for s in SIDES
        for j in (
            "shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow", "forearm_roll",
            "wrist_pitch", "wrist_yaw",
        )
    ),
    "hands": tuple(
        f"{j}_{s}"
        for s in SIDES
        for j in (
            "thumb_abduct", "thumb_flex", "index_flex", "index_curl", "middle_flex",
            "middle_curl", "ring_flex", "ring_curl",
        )
    ),
}
"""Joint names by group; arms and hands list Leo's left side first."""

JOINT_NAMES: tuple[str, ...] = tuple(j for group in JOINT_GROUPS.values() for j in group)
"""All 65 joint names in table order (not the MJCF's tree order)."""

GROUP_OF: dict[str, str] = {j: g for g, joints in JOINT_GROUPS.items() for j in joints}
"""The group of each joint."""


def arm_joints(side: str) -> tuple[str, ...]:
    """The arm joints of one side ("l" or "r"), shoulder to wrist."""
    return tuple(j for j in JOINT_GROUPS["arms"] if j.endswith(f"_{side}"))


def hand_joints(side: str) -> tuple[str, ...]:
    """The finger joints of one side ("l" or "r")."""
    return tuple(j for j in JOINT_GROUPS["hands"] if j.endswith(f"_{side}"))


@dataclass(frozen=True)
class GroupLimits:
    """Kinematic limits shared by the joints of one group (rad/s, rad/s^2, rad/s^3)."""

    velocity: float
    acceleration: float
    jerk: float


GROUP_LIMITS: dict[str, GroupLimits] = {
    "eyes": GroupLimits(velocity=8.0, acceleration=200.0, jerk=8000.0),
    "eyelids": GroupLimits(velocity=10.0, acceleration=300.0, jerk=12000.0),
    "brows": GroupLimits(velocity=5.0, acceleration=100.0, jerk=3000.0),
    "mouth": GroupLimits(velocity=5.0, acceleration=100.0, jerk=3000.0),
    "ears": GroupLimits(velocity=5.0, acceleration=80.0, jerk=2000.0),
    "neck": GroupLimits(velocity=2.5, acceleration=20.0, jerk=300.0),
    "arms": GroupLimits(velocity=1.5, acceleration=8.0, jerk=80.0),
    "hands": GroupLimits(velocity=3.0, acceleration=30.0, jerk=600.0),
    "torso": GroupLimits(velocity=0.6, acceleration=2.0, jerk=15.0),
}
"""Limits by joint group: the face moves fast (eyes fastest, for saccades: human saccades peak
at 400-700 deg/s), the neck moderately, arms and hands moderately, the heavy torso slowly."""


def group_limits(joint: str) -> GroupLimits:
    """The kinematic limits of one of Leo's joints."""
    return GROUP_LIMITS[GROUP_OF[joint]]


def velocity_limits() -> dict[str, float]:
    """Each joint's speed limit (rad/s), by name."""
    return {j: group_limits(j).velocity for j in JOINT_NAMES}
