"""Leo in its world: simulation, buttons, perception, dialog, social cues, teachers, scenarios.

Offscreen rendering on a machine without a display needs EGL; it is chosen here, before anything
imports mujoco, unless the caller chose otherwise. A value mujoco would refuse at import (and
so break every command, rendering or not) is set aside: physics still runs, and rendering
reports it in one line (``leo.sim.render.check_gl``).
"""

import os

GL_BACKENDS = ("egl", "osmesa", "glfw")
"""The values of MUJOCO_GL that can render on Linux (egl and osmesa without a display)."""

MUJOCO_GL = os.environ.setdefault("MUJOCO_GL", "egl")
"""The OpenGL back end the caller asked for."""
if MUJOCO_GL.strip().lower() not in GL_BACKENDS:
    os.environ["MUJOCO_GL"] = "disable"
