"""Leo in its world: simulation, buttons, perception, dialog, social cues, teachers, scenarios.

Offscreen rendering on a machine without a display needs EGL; it is chosen here, before anything
imports mujoco, unless the caller chose otherwise.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
