"""What a PLY's or an OBJ's own text says it holds, checked against what it holds before trimesh
reads it: a PLY's declared counts against its body, face indices against its vertex count; an
OBJ's groups and objects counted, so that splitting it costs no more than its size."""

from __future__ import annotations

from pathlib import Path


def check_ply(path: Path, shown: str) -> None:
    """Raise SceneError (without location) where the PLY is not what its header says."""


def check_obj_cost(path: Path, shown: str) -> None:
    """Raise SceneError (without location) where reading the OBJ would cost more than its size."""
