"""Driver compile logs mapped back to the original files through the ``#line`` source ids.

Formats seen: Mesa ``0:12(5): error: ...``, NVIDIA ``0(12) : error C0000: ...``, and
Apple/AMD/ANGLE ``ERROR: 0:12: ...``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from lighthouse.shaders.assemble import Assembled, decode_line

_FORMATS = (
    re.compile(r"^(?P<id>\d+):(?P<line>\d+)\((?P<col>\d+)\):\s*(?P<msg>.*)$"),  # Mesa
    re.compile(r"^(?P<id>\d+)\((?P<line>\d+)\)\s*:\s*(?P<msg>.*)$"),  # NVIDIA
    re.compile(r"^(?:ERROR|WARNING):\s*(?P<id>\d+):(?P<line>\d+):\s*(?P<msg>.*)$"),  # Apple, AMD
)


@dataclass(frozen=True)
class LogEntry:
    file_id: int
    line: int
    message: str


def parse_log(log: str) -> list[LogEntry]:
    entries = []
    for raw in log.splitlines():
        raw = raw.strip()
        for fmt in _FORMATS:
            m = fmt.match(raw)
            if m:
                file_id, line = decode_line(int(m.group("line")))
                entries.append(LogEntry(file_id, line, m.group("msg").strip()))
                break
    return entries


def format_compile_error(stage: str, log: str, src: Assembled, roots=()) -> str:
    """``glsl/lib/phong.glsl:23: error: ...`` then source lines around it and the active defines."""
    entries = [e for e in parse_log(log) if "error" in e.message.lower()] or parse_log(log)
    if not entries:
        return f"{stage} shader failed to compile: {log.strip() or 'no log from the driver'}"
    first = entries[0]
    name = src.display_name(first.file_id, roots)
    lines = [f"{name}:{first.line}: {first.message} ({stage} shader)"]
    if 0 <= first.file_id < len(src.files):
        try:
            text = src.files[first.file_id].read_text(encoding="utf-8").splitlines()
        except OSError:
            text = []
        for n in range(max(1, first.line - 2), min(len(text), first.line + 2) + 1):
            lines.append(f"  {'>' if n == first.line else ' '} {n:4d} | {text[n - 1]}")
    for e in entries[1:4]:
        lines.append(f"  {src.display_name(e.file_id, roots)}:{e.line}: {e.message}")
    if src.defines:
        lines.append("  defines: " + " ".join(f"{k}={v}" if v else k for k, v in src.defines))
    return "\n".join(lines)
