"""``make bench``: what reading a glTF by its specification (lighthouse/scene/gltf_read.py) costs,
against the general loader it replaced (trimesh.load_scene), on the corpus's glTF files.

Per file, in one process: lighthouse's whole load (the checks, then the reader: parts, materials
by index, textures decoded to RGBA) against trimesh.load_scene of the same file with its base
colour textures decoded to RGBA as a renderer needs them (trimesh leaves them undecoded), without
the checks lighthouse ran before it, which were on top. Also the first load in a fresh process, import
included: a glTF scene no longer imports trimesh at all. Medians; every figure measured in this
run. Writes bench/results/gltf_load.json.
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "corpus" / "files"
FILES = ["CesiumMilkTruck.glb", "BoxTextured.glb", "TestScene.gltf", "cubevc.glb"]
RUNS = 15


def _median_ms(fn) -> float:
    times = []
    for _ in range(RUNS):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times) * 1000


def _trimesh_load(trimesh, path: Path) -> None:
    import numpy as np

    scene = trimesh.load_scene(str(path), process=False)
    for geom in scene.geometry.values():
        texture = getattr(getattr(geom.visual, "material", None), "baseColorTexture", None)
        if texture is not None:
            np.asarray(texture.convert("RGBA"))


def warm() -> dict:
    import trimesh

    from lighthouse.scene.access import ReadAccess
    from lighthouse.scene.mesh_files import load_mesh_file

    access = ReadAccess(CORPUS, (CORPUS,))
    out = {}
    for name in FILES:
        path = CORPUS / name
        ours = _median_ms(lambda p=path, n=name: load_mesh_file(p, n, access))
        theirs = _median_ms(lambda p=path: _trimesh_load(trimesh, p))
        out[name] = {
            "lighthouse_ms": round(ours, 2),
            "trimesh_ms": round(theirs, 2),
            "ratio": round(ours / theirs, 2),
        }
    return out


COLD = """
import sys, time
t = time.perf_counter()
from pathlib import Path
from lighthouse.scene.access import ReadAccess
from lighthouse.scene.mesh_files import load_mesh_file
root = Path(sys.argv[1])
for name in sys.argv[2:]:
    load_mesh_file(root / name, name, ReadAccess(root, (root,)))
print(time.perf_counter() - t, "trimesh" in sys.modules)
"""


def cold() -> dict:
    runs = []
    for _ in range(5):
        out = subprocess.run(
            [sys.executable, "-c", COLD, str(CORPUS), *FILES], capture_output=True, text=True, check=True
        ).stdout.split()
        runs.append(float(out[0]))
    return {
        "first_load_all_ms": round(statistics.median(runs) * 1000, 1),
        "imports_trimesh": out[1] == "True",
    }


def main() -> None:
    result = {"warm": warm(), "cold": cold()}
    for name, r in result["warm"].items():
        print(
            f"{name:24s} lighthouse {r['lighthouse_ms']:8.2f} ms   trimesh {r['trimesh_ms']:8.2f} ms", end=""
        )
        print(f"   x{r['ratio']}")
    c = result["cold"]
    print(f"fresh process, the {len(FILES)} files with imports: {c['first_load_all_ms']} ms", end="")
    print(f" (trimesh imported: {c['imports_trimesh']})")
    out = ROOT / "bench" / "results" / "gltf_load.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
