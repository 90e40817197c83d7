"""Offscreen rendering needs EGL on this headless CPU machine; choose it before mujoco loads."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
