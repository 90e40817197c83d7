"""Leo's joint table: the 65 actuated hinges by group, as in the DESIGN."""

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
