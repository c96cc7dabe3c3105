"""Compiled programs, cached by (stage files, sorted defines): each distinct program once per run."""

from __future__ import annotations

import re
from collections import OrderedDict
from pathlib import Path

from lighthouse.errors import ShaderError
from lighthouse.shaders.assemble import Assembled, assemble, defines_key
from lighthouse.shaders.driver_log import format_compile_error

_STAGE = re.compile(r"^(vertex|fragment|geometry)_shader\s*=+\s*(?P<log>.*)$", re.S | re.M)


class ProgramCache:
    """Call with the context current (``GpuContext.use()``), as the Frame does."""

    def __init__(self, ctx, search: tuple[Path, ...] | None = None, stats: dict | None = None) -> None:
        self.ctx = ctx
        self.search = search
        self.stats = stats if stats is not None else {"programs_compiled": 0, "program_hits": 0}
        self._programs: OrderedDict[tuple, tuple[object, tuple[Assembled, ...]]] = OrderedDict()

    def get(self, stages: tuple[str, str], defines: dict, model_file: Path | None = None):
        """The program for ``stages`` specialised by ``defines``, cached by both (and the roots, and
        a custom model's file: its digest is in the defines, its path here)."""
        full_key = (stages, defines_key(defines), self.search, model_file)  # other roots: another program
        hit = self._programs.get(full_key)
        if hit is not None:
            self.stats["program_hits"] += 1
            self._programs.move_to_end(full_key)
            return hit[0]
        vs, fs = (assemble(name, defines, self.search, model_file) for name in stages)
        try:
            program = self.ctx.program(vertex_shader=vs.source, fragment_shader=fs.source)
        except Exception as exc:  # moderngl raises a bare Error with the driver's log
            raise ShaderError(self._explain(str(exc), vs, fs)) from None
        self.stats["programs_compiled"] += 1
        self._programs[full_key] = (program, (vs, fs))
        return program

    def __len__(self) -> int:
        return len(self._programs)

    def evict(self, kept: int) -> list:
        """Release the least recently used programs past ``kept``; returns them, so that the vertex
        arrays bound to them can be dropped (the frame forgets its plans first)."""
        dropped = []
        while len(self._programs) > kept:
            program = self._programs.popitem(last=False)[1][0]
            program.release()
            dropped.append(program)
        return dropped

    def sources(self) -> list[tuple[tuple, tuple[Assembled, ...]]]:
        return [(k, srcs) for k, (_, srcs) in self._programs.items()]

    def files(self) -> set[Path]:
        """Every GLSL file some cached program was assembled from (what a watcher watches)."""
        return {f for _, srcs in self._programs.values() for src in srcs for f in src.files}

    def invalidate(self, changed: set[Path]) -> list:
        """Drop (and release) every program assembled from a changed file; returns them, so that
        the vertex arrays bound to them can be dropped too. The next get() compiles anew."""
        changed = {Path(p).resolve() for p in changed}
        stale = [
            k for k, (_, srcs) in self._programs.items() if any(f in changed for s in srcs for f in s.files)
        ]
        dropped = [self._programs.pop(k)[0] for k in stale]
        for program in dropped:
            program.release()
        return dropped

    def _explain(self, message: str, vs: Assembled, fs: Assembled) -> str:
        roots = tuple(self.search or ())
        m = _STAGE.search(message)
        if "Linker" in message or m is None:
            log = message.split("=\n", 1)[-1] if "=" in message else message
            return f"GLSL link error ({vs.files[0].name} + {fs.files[0].name}): {log.strip()}"
        stage = m.group(1)
        return format_compile_error(stage, m.group("log"), vs if stage == "vertex" else fs, roots)

    def release(self) -> None:
        for program, _ in self._programs.values():
            program.release()
        self._programs.clear()
