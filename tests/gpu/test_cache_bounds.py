"""The run's caches are bounded by bytes (issue #12, lighthouse/limits.py): each evicts its least
recently used entries past its budget, never what the frame in hand uses, and a scene drawn again
after its state was evicted gives the same image."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lighthouse import limits
from lighthouse.gpu.targets import TargetPool
from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.meshes import MeshCache


def scene(size: int, detail: int, color: str = "[0.8, 0.3, 0.2]", extra: str = ""):
    return resolve(
        scene_from_text(
            f"objects: [{{mesh: sphere, detail: {detail}, material: {{color: {color}}}}}]\n"
            f"render: {{size: [{size}, {size}]}}\n{extra}"
        )
    )


def test_the_target_pool_keeps_its_budget_and_the_target_in_use(session):
    frame = session.frame
    frame.gpu.use()
    per = 64 * 64 * 20  # colour RGBA32F and depth
    pool = TargetPool(frame.ctx, budget=3 * per)
    try:
        a = pool.get((64, 64), 1)
        assert a.bytes == per
        pool.get((64, 65), 1)
        assert len(pool) == 2  # within the budget
        pool.get((64, 66), 1)
        pool.get((64, 67), 1)  # four would be 4.1 per: the least recently used goes
        assert len(pool) == 2 and pool.bytes <= 3 * per
        assert pool.get((64, 67), 1).size == (64, 67)
        huge = pool.get((512, 512), 1)  # over the budget alone: kept, every other one released
        assert len(pool) == 1 and huge.bytes == 512 * 512 * 20
        assert pool.get((512, 512), 1) is huge  # still pooled
    finally:
        pool.release()


def test_the_frame_evicts_programs_meshes_and_textures_past_their_budgets(session, monkeypatch):
    frame = session.frame
    first = scene(32, 40)
    before = session.render(first).copy()
    monkeypatch.setattr(limits, "GPU_MESH_BYTES", 1)  # every mesh but the scene in hand's
    monkeypatch.setattr(limits, "PROGRAMS_KEPT", 2)
    models = ["lambert", "phong", "blinn-phong", "half-lambert", "gooch"]
    for k, model in enumerate(models):
        session.render(scene(32, 8 + 4 * k, extra=f"shading: {{model: {model}}}\n"))
        assert len(frame.programs) <= 2
        assert len(frame.meshes._meshes) == 1  # the scene just drawn's alone
    assert np.array_equal(session.render(first), before)  # rebuilt from nothing: the same image
    monkeypatch.undo()


def test_the_primitive_cache_keeps_its_budget(monkeypatch):
    cache = MeshCache()
    one = cache.get("sphere", 64, Path("."))
    monkeypatch.setattr(limits, "MESH_CACHE_BYTES", int(one.nbytes * 2.5))
    for d in (65, 66, 67, 68):
        cache.get("sphere", d, Path("."))
    kept = sum(m.nbytes for m in cache._meshes.values())
    assert len(cache._meshes) <= 2 and kept <= limits.MESH_CACHE_BYTES
    assert cache.get("sphere", 68, Path(".")) is cache._meshes[("primitive", "sphere", 68, "auto")]


def test_a_batch_of_many_sizes_stays_within_the_pool_budget(session):
    frame = session.frame
    for k in range(12):
        session.render(scene(200 + 40 * k, 16))
        assert (
            len(frame.targets) == 1
            or frame.targets.bytes <= limits.TARGET_POOL_BYTES + (200 + 40 * k) ** 2 * 20
        )
    assert frame.targets.bytes <= limits.TARGET_POOL_BYTES + 640**2 * 20
