"""The exact reference (lighthouse/exact/) shares no code with the renderer: its modules import
NumPy, the standard library and each other; only exact/scene.py, which adapts a resolved scene,
reads the scene stage (its model, its resolution, the limits and the error types), never a module
of the renderer (render/, gpu/, shaders/, output/)."""

from __future__ import annotations

import ast
import sys
from pathlib import Path

import lighthouse.exact

EXACT = Path(lighthouse.exact.__file__).parent
SCENE_STAGE = ("lighthouse.scene.", "lighthouse.errors", "lighthouse.limits")


def imported(path: Path) -> set[str]:
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
    return out


def test_the_exact_reference_imports_nothing_of_the_renderer():
    # mutmut: a mutation run's copy of a module imports its trampoline (make mutate).
    allowed_roots = set(sys.stdlib_module_names) | {"numpy", "__future__", "mutmut"}
    for path in sorted(EXACT.glob("*.py")):
        for name in imported(path):
            if name.startswith("lighthouse.exact") or name.split(".")[0] in allowed_roots:
                continue
            assert path.name == "scene.py" and name.startswith(SCENE_STAGE), f"{path.name} imports {name}"
