"""Leo's body and world as data: the MJCF source, the generated URDF, and the scene builder."""

from pathlib import Path

DESCRIPTION_DIR = Path(__file__).resolve().parent
LEO_XML = DESCRIPTION_DIR / "leo.xml"
LEO_URDF = DESCRIPTION_DIR / "leo.urdf"
SCENE_XML = DESCRIPTION_DIR / "scene.xml"

__all__ = ["DESCRIPTION_DIR", "LEO_URDF", "LEO_XML", "SCENE_XML"]
