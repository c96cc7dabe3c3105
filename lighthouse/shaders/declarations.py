"""Uniform declarations read from GLSL source text: what a user's file declares, with its type and
whether it has an initializer (``uniform float u_x = 0.5;`` is a default). The driver's active set
cannot say this: it drops a uniform that does not reach the output, and knows nothing of files."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from lighthouse.shaders.assemble import Assembled, builtin_glsl_dir, inside

_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_DECLARATION = re.compile(
    r"(?:^|[;{}\s])(?:layout\s*\([^)]*\)\s*)?uniform\s+(?:(?:lowp|mediump|highp)\s+)?(\w+)\s+([^;{]+);"
)
_NAME = re.compile(r"^\s*(\w+)\s*(\[[^\]]*\])?\s*(=.*)?$", re.S)


@dataclass(frozen=True)
class Declaration:
    name: str
    type: str  # as written: float, vec3, sampler2D, mat4, ...
    file: Path
    default: bool  # has an initializer
    array: bool = False


def declarations(text: str, file: Path) -> list[Declaration]:
    """Every ``uniform`` declaration in ``text`` outside comments (one line may declare several)."""
    out = []
    for m in _DECLARATION.finditer(_COMMENT.sub(" ", text)):
        type_, names = m.group(1), m.group(2)
        for part in _split_top(names):
            n = _NAME.match(part)
            if n is not None:
                out.append(
                    Declaration(n.group(1), type_, file, n.group(3) is not None, n.group(2) is not None)
                )
    return out


def _split_top(text: str) -> list[str]:
    """``a, b = vec2(1, 2)`` -> ['a', 'b = vec2(1, 2)']: commas outside parentheses."""
    parts, depth, start = [], 0, 0
    for k, c in enumerate(text):
        depth += (c == "(") - (c == ")")
        if c == "," and depth == 0:
            parts.append(text[start:k])
            start = k + 1
    return [*parts, text[start:]]


@cache
def tool_uniforms() -> frozenset[str]:
    """Every uniform a built-in GLSL file declares: lighthouse's own names, never a user's to give."""
    root = builtin_glsl_dir()
    names = set()
    for path in root.rglob("*"):
        if path.suffix in (".glsl", ".vert", ".frag"):
            names |= {d.name for d in declarations(path.read_text(encoding="utf-8"), path)}
    return frozenset(names)


def user_declarations(sources: list[Assembled]) -> dict[str, Declaration]:
    """The uniforms the user's files of ``sources`` declare (a custom model's file, --glsl and
    shaders: files), less lighthouse's own names (an override of a built-in chunk redeclares them)."""
    builtin = builtin_glsl_dir().resolve()
    own = tool_uniforms()
    found: dict[str, Declaration] = {}
    for src in sources:
        for path in src.files:
            if inside(path.resolve(), (builtin,)):
                continue
            for d in _declared_in(path):
                if d.name not in own:
                    found.setdefault(d.name, d)
    return found


def _declared_in(path: Path) -> list[Declaration]:
    try:
        return declarations(path.read_text(encoding="utf-8"), path)
    except (OSError, UnicodeDecodeError):
        return []  # the assembler read it a moment ago; a file gone since declares nothing
