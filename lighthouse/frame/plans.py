"""Per-scene plans of a pass (programs, vertex arrays, packed uniforms), made once and kept, so
that drawing a scene again (the bench, hot reload) only writes bytes and draws."""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable

from lighthouse.scene.resolve import ResolvedScene


class Plans:
    """``release``, where given, is called with each plan dropped (a plan that owns GPU objects)."""

    def __init__(self, keep: int = 16, release: Callable[[list], None] | None = None) -> None:
        self.keep = keep
        self.release = release
        self._plans: OrderedDict[int, tuple[ResolvedScene, list]] = OrderedDict()

    def get(self, scene: ResolvedScene, build: Callable[[ResolvedScene], list]) -> list:
        hit = self._plans.get(id(scene))
        if hit is not None and hit[0] is scene:
            return hit[1]
        plan = build(scene)
        self._plans[id(scene)] = (scene, plan)  # the scene is kept, so its id is not reused meanwhile
        while len(self._plans) > self.keep:
            self._drop(self._plans.popitem(last=False)[1][1])
        return plan

    def forget(self, keep: ResolvedScene | None = None) -> None:
        """Drop the plans (they hold programs and uniforms), all or all but ``keep``'s."""
        for key in [k for k, (scene, _) in self._plans.items() if scene is not keep]:
            self._drop(self._plans.pop(key)[1])

    def _drop(self, plan: list) -> None:
        if self.release is not None:
            self.release(plan)
