"""A mesh file's decoded texture is shared: the mesh cache hands the same array to every resolve of
the file (watch's re-renders, a batch's scenes), so it is read-only, and writing into it raises
instead of changing every later render."""

from __future__ import annotations

from pathlib import Path

import pytest

from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.resolve import Resources

CORPUS = Path(__file__).resolve().parents[1] / "corpus" / "files"


@pytest.mark.parametrize("mesh", ["fuze.obj", "BoxTextured.glb"])  # trimesh's reading, and gltf_read's
def test_a_files_texture_is_one_read_only_array(mesh):
    res = Resources()
    scene_text = f"objects: [{{mesh: '{CORPUS / mesh}'}}]"
    first, again = (resolve(scene_from_text(scene_text, "s.yaml"), res).nodes[0].albedo for _ in range(2))
    assert first is again and first.dtype == "uint8" and first.shape[2] == 4
    with pytest.raises(ValueError, match="read-only"):
        first[0, 0, 0] = 1
