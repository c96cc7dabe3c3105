"""The headless context: both backends are real here; a failure of both names each attempt and the
packages to install (the attempts made to fail by replacing the two makers, not OpenGL itself)."""

from __future__ import annotations

import pytest

from lighthouse.errors import ContextError
from lighthouse.gpu import context


@pytest.mark.parametrize("backend", ["egl", "osmesa"])
def test_each_backend_gives_a_core_33_context(backend):
    with context.create_context(backend) as gpu:
        info = gpu.info()
        assert info["backend"] == backend and gpu.ctx.version_code >= 330
        assert info["max_texture_size"] >= 4096


def test_a_failure_of_both_names_each_attempt_and_the_packages(monkeypatch):
    def fail(name):
        def maker():
            raise OSError(f"no {name} here")

        return maker

    monkeypatch.setattr(context, "_egl", fail("libEGL"))
    monkeypatch.setattr(context, "_osmesa", fail("libOSMesa"))
    with pytest.raises(ContextError) as info:
        context.create_context("auto")
    message = str(info.value)
    assert "egl: no libEGL here" in message and "osmesa: no libOSMesa here" in message
    assert "libegl1 libegl-mesa0 libgl1-mesa-dri (egl) or libosmesa6 (osmesa)" in message


def test_an_unknown_backend_lists_the_valid_ones():
    with pytest.raises(ContextError, match="unknown backend 'vulkan': not one of auto, egl, osmesa"):
        context.create_context("vulkan")


def test_sessions_of_both_backends_take_turns_in_one_process(session):
    """Found by the GPU-encoding tests: after an OSMesa session had drawn, every object creation of
    the EGL session failed ("cannot create texture"), EGL skipping a make-current it thought done."""
    import numpy as np

    from lighthouse.frame import Renderer
    from lighthouse.scene import resolve, scene_from_text

    def scene(size):
        return resolve(scene_from_text(f"objects: [{{mesh: sphere}}]\nrender: {{size: [{size}, {size}]}}\n"))

    before = session.render(scene(40))
    with Renderer(backend="osmesa") as other:
        theirs = other.render(scene(40))
        mine = session.render(scene(48))  # a new size: new objects made in the EGL context
    after = session.render(scene(40))
    assert np.array_equal(before, after) and mine.shape == (48, 48, 4)
    assert np.abs(theirs - before).max() < 1e-5
