"""Meshes on the GPU: vertex and index buffers per (mesh, flat), vertex arrays per program."""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

from lighthouse.scene.geometry import MeshData, hull_normals, unweld
from lighthouse.shaders.features import COLOR_LOC, NORMAL_LOC, POSITION_LOC, TANGENT_LOC, UV2_LOC, UV_LOC


class GpuMesh:
    def __init__(self, ctx, mesh: MeshData) -> None:
        self.ctx = ctx
        self.mesh = mesh
        self.hull = None  # hull normals, made the first time an outline asks
        self.triangles = mesh.triangles
        self.positions = ctx.buffer(np.ascontiguousarray(mesh.positions, dtype="f4").tobytes())
        self.normals = ctx.buffer(np.ascontiguousarray(mesh.normals, dtype="f4").tobytes())
        self.indices = ctx.buffer(np.ascontiguousarray(mesh.faces, dtype="u4").tobytes())
        optional = lambda a: None if a is None else ctx.buffer(np.ascontiguousarray(a, "f4").tobytes())  # noqa: E731
        self.uvs, self.colors = optional(mesh.uvs), optional(mesh.colors)
        self.tangents, self.uvs2 = optional(mesh.tangents), optional(mesh.uvs2)
        self._vaos: dict[int, object] = {}

    def vao(self, program):
        """The vertex array binding this mesh's buffers to ``program``'s attribute locations."""
        vao = self._vaos.get(id(program))
        if vao is None:
            content = [(self.positions, "3f", "a_position")]
            if "a_normal" in program:
                content.append((self.normals, "3f", "a_normal"))
            if "a_uv" in program and self.uvs is not None:
                content.append((self.uvs, "2f", "a_uv"))
            if "a_color" in program and self.colors is not None:
                content.append((self.colors, "3f", "a_color"))
            if "a_uv2" in program and self.uvs2 is not None:
                content.append((self.uvs2, "2f", "a_uv2"))
            if "a_tangent" in program and self.tangents is not None:
                content.append((self.tangents, "4f", "a_tangent"))
            vao = self.ctx.vertex_array(program, content, index_buffer=self.indices, index_element_size=4)
            self._vaos[id(program)] = vao
        return vao

    def hull_vao(self, program):
        """A vertex array feeding hull normals (see geometry.hull_normals) as the normal attribute."""
        key = ("hull", id(program))
        vao = self._vaos.get(key)
        if vao is None:
            if self.hull is None:
                self.hull = self.ctx.buffer(hull_normals(self.mesh).tobytes())
            content = [(self.positions, "3f", "a_position"), (self.hull, "3f", "a_hull_normal")]
            vao = self.ctx.vertex_array(program, content, index_buffer=self.indices, index_element_size=4)
            self._vaos[key] = vao
        return vao

    def drop_program(self, program) -> None:
        for key in [k for k in self._vaos if k == id(program) or k == ("hull", id(program))]:
            self._vaos.pop(key).release()

    @property
    def bytes(self) -> int:
        return sum(b.size for b in self._buffers() if b is not None)

    def _buffers(self) -> tuple:
        arrays = (self.positions, self.normals, self.indices, self.uvs, self.colors, self.tangents, self.uvs2)
        return (*arrays, self.hull)

    def release(self) -> None:
        for vao in self._vaos.values():
            vao.release()
        for buf in self._buffers():
            if buf is not None:
                buf.release()


# The shaders' layout(location) match these buffers.
assert (POSITION_LOC, NORMAL_LOC, UV_LOC, COLOR_LOC, TANGENT_LOC, UV2_LOC) == (0, 1, 2, 3, 4, 5)


class MeshBuffers:
    """Each (mesh, flat) uploaded once per run; flat meshes are unwelded with face normals."""

    def __init__(self, ctx) -> None:
        self.ctx = ctx
        self._meshes: OrderedDict[tuple[int, bool], tuple[MeshData, GpuMesh]] = OrderedDict()
        self.bytes = 0  # of the buffers held, kept as they are made (a hull's, made later, at eviction)

    def get(self, mesh: MeshData, flat: bool) -> GpuMesh:
        key = (id(mesh), flat)
        entry = self._meshes.get(key)
        if entry is None:
            # Keeping the MeshData in the entry pins its id() for the life of the cache.
            entry = (mesh, GpuMesh(self.ctx, unweld(mesh) if flat else mesh))
            self._meshes[key] = entry
            self.bytes += entry[1].bytes
        self._meshes.move_to_end(key)
        return entry[1]

    def evict(self, budget: int, keep) -> int:
        """Release the least recently used buffers until ``budget`` bytes remain, never those of
        ``keep`` (meshes); vertex arrays on them must be dropped first (the frame forgets its plans)."""
        kept = {id(m) for m in keep}
        total, dropped = sum(gpu.bytes for _, gpu in self._meshes.values()), 0  # exact (hulls are lazy)
        for key in list(self._meshes):
            if total <= budget:
                break
            if key[0] in kept:
                continue
            _, gpu = self._meshes.pop(key)
            total -= gpu.bytes
            gpu.release()
            dropped += 1
        self.bytes = total
        return dropped

    def drop_program(self, program) -> None:
        for _, gpu in self._meshes.values():
            gpu.drop_program(program)

    def retain(self, meshes) -> None:
        """Release the buffers of every mesh not in ``meshes`` (an edited mesh file's old version)."""
        keep = {id(m) for m in meshes}
        for key in [k for k in self._meshes if k[0] not in keep]:
            gpu = self._meshes.pop(key)[1]
            self.bytes -= gpu.bytes
            gpu.release()

    def release(self) -> None:
        for _, gpu in self._meshes.values():
            gpu.release()
        self._meshes.clear()
        self.bytes = 0
