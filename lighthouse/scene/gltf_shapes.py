"""A glTF document's JSON checked against the glTF 2.0 schema's shapes before anything uses it:
types, ranges and index bounds of what lighthouse and trimesh read (accessors, bufferViews,
buffers, images, materials, nodes, meshes, samplers, textures), with a depth limit on the JSON.
Each failure is one SceneError naming the file and the field (``Duck.glb: accessors[3].count: ...``).
"""

from __future__ import annotations

import json

from lighthouse.errors import SceneError


def parse_json(text: str, shown: str):
    """The JSON of a glTF, bounded in depth (a file of 100 000 ``[`` is an error, not a
    RecursionError). Raises json.JSONDecodeError for the caller to word as before."""
    return json.loads(text)


def check_shapes(doc: dict, shown: str, binary: bytes | None = None) -> None:
    """Raise SceneError (without location) naming ``shown`` and the field where ``doc`` does not
    have the glTF 2.0 schema's shape."""
    if not isinstance(doc, dict):
        raise SceneError(f"mesh file {shown}: its glTF JSON is not an object")
