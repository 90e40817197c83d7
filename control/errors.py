"""Exceptions raised by the control stack; every one derives from `ControlError`."""


class ControlError(Exception):
    """Base class of all control errors."""


class LimitsError(ControlError):
    """Per-joint limits cannot be built for a model or a joint set."""


class TrajectoryError(ControlError):
    """A trajectory cannot be planned, composed or sampled as asked."""


class DynamicsError(ControlError):
    """The Pinocchio model does not match the MuJoCo model it is meant to mirror."""


class TrackingError(ControlError):
    """The tracking controller cannot drive the model it was given."""


class InvalidTargetError(ControlError, ValueError):
    """A task-space target is malformed: not finite, of the wrong shape, or degenerate."""


class UnreachableTargetError(ControlError):
    """The IK stopped short of a target; the message gives the residual in mm or degrees."""

    def __init__(self, what: str, residuals: dict[str, str]) -> None:
        self.what = what
        self.residuals = dict(residuals)
        listing = ", ".join(f"{name} off by {value}" for name, value in residuals.items())
        super().__init__(f"{what}: target out of reach ({listing})")


class UnknownButtonError(ControlError, KeyError):
    """A gesture names a button the scene does not have."""

    def __init__(self, index: object, available: int) -> None:
        self.index = index
        self.available = available
        super().__init__(
            f"no button {index!r} in this scene (it has {available}: 0..{available - 1})"
        )

    def __str__(self) -> str:
        return str(self.args[0])


class CollisionError(ControlError):
    """A planned motion would bring two geoms into contact along its path; nothing has moved."""

    def __init__(self, what: str, pair: tuple[str, str], time: float, distance: float) -> None:
        self.what = what
        self.pair = pair
        self.time = time
        self.distance = distance
        super().__init__(
            f"{what}: {pair[0]} would touch {pair[1]} {time:.3f} s into the motion "
            f"(distance {distance * 1000:.1f} mm); refused before it ran"
        )
