"""Every bound lighthouse puts on outside input, in one place, each checked before the work it guards.

A scene file, a --set or --vary value and the files a scene names are outside input: without these
bounds a hostile or broken one can hang a run (a FIFO, a YAML alias bomb), exhaust memory (a
decompression bomb, a ten-million-item list) or crash it (nesting deep enough to overflow the stack).
The README's Reliability section lists each number and the test in tests/hostile/ that proves it.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

import numpy as np

from lighthouse.errors import SceneError

MAX_SCENE_BYTES = 16 * 2**20  # a scene file; real ones are a few KiB
MAX_MESH_FILE_BYTES = 2**30  # a mesh file (1 GiB); what it names beside it is read by its loader
# A GLSL file (a custom model, an include): real ones are a few KiB; the compiler holds it whole.
MAX_GLSL_BYTES = 2**20
MAX_YAML_DEPTH = 64  # nested mappings and lists; the model itself nests under 10 deep
MAX_YAML_NODES = 100_000  # values (keys too) after expanding aliases: bounds alias bombs, huge lists
MAX_YAML_ALIASES = 10_000  # *alias references in one document
MARKED_LIST_ITEMS = 64  # a list's scalars with a location of their own; later ones share the list's
MAX_PATH_CHARS = 4096  # any string of a scene (PATH_MAX on Linux; names are far shorter)
FLOAT32_MAX = float(np.finfo(np.float32).max)  # about 3.4e38: the GPU computes in float32
FLOAT32_TINY = float(np.finfo(np.float32).tiny)  # about 1.2e-38, the smallest normal float32
# A world matrix axis shorter than this (about 1.1e-19) cannot be drawn: its normal matrix (the
# inverse) and its squared lengths leave float32. Scenes are tested down to scale 1e-17.
MIN_WORLD_AXIS = FLOAT32_TINY**0.5
MAX_IMAGE_PIXELS = 8192 * 8192  # an albedo map, a ramp strip, a texture, an image compared
MAX_RENDER_BYTES = 4 * 2**30  # framebuffers of one render, estimated before any is made
# The exact reference (NumPy, one ray a pixel, every pixel at once): peak traced memory measured at
# 320-363 bytes a pixel on the world, area-light and shadow scenes from 256 to 768 square (a mesh
# file adds a fixed few hundred MB); 4 GiB at 400 a pixel is about 3270 x 3270.
EXACT_REFERENCE_BYTES_PER_PIXEL = 400
MAX_REFERENCE_BYTES = 4 * 2**30
# A comparison keeps every cell until the sheet is drawn: for a PNG sheet its 8-bit tile (3 bytes a
# pixel) and its place on the sheet (3), a half-float difference map (2) and the first column's
# 8-bit reference (3) where asked; for an EXR sheet the float image (16, and the sheet's float copy
# 16), a difference map (2) and the reference (16).
MAX_SHEET_BYTES = 4 * 2**30
SHEET_BYTES_PER_PIXEL, DIFF_BYTES_PER_PIXEL, REFERENCE_BYTES_PER_PIXEL = 6, 2, 3
FLOAT_SHEET_BYTES_PER_PIXEL, FLOAT_REFERENCE_BYTES_PER_PIXEL = 32, 16
# What a long run keeps (issue #12): each cache evicts its least recently used entries past its
# budget, so memory follows the configuration, not the batch's length or variety.
TARGET_POOL_BYTES = 64 * 2**20  # framebuffers of sizes not in use (the one in use is always kept)
GPU_MESH_BYTES = 128 * 2**20  # vertex and index buffers (on llvmpipe, in the process's memory)
TEXTURE_BYTES = 256 * 2**20  # albedo maps and ramps on the GPU
# Shadow-map views of one scene (a point light's cube: 6): the length of the shaders' uniform arrays
# (mat4 + 3 vec4 a view: 28 of llvmpipe's 4096 fragment uniform components) and the atlas's cells.
SHADOW_VIEWS = 24
# The shadow atlas (frame/shadows.py): 4-byte depth texels, estimated before it is made.
MAX_SHADOW_ATLAS_BYTES = 512 * 2**20
PROGRAMS_KEPT = 256  # compiled programs (llvmpipe's JIT code: about 0.2 MiB each)
MESH_CACHE_BYTES = 128 * 2**20  # built primitives on the CPU (mesh files: one version each)
MAX_MESSAGE_VALUE = 80  # characters of a value quoted in an error message
# ...and of a path: a file's name is at its end, and absolute paths (a temporary folder's) pass 80.
MAX_MESSAGE_PATH = 240

# A render's memory per pixel (measured at 4096x4096 as peak RSS less the process's own, issue #12):
# each sample holds RGBA float32 colour and a 32-bit depth; a multisampled frame resolves into one
# more of each; the image read back, RGBA float32, and what writing it copies (32: the float path
# that EXR, watch, compare and the metrics take; a PNG render's bytes take less, measured 12). A
# geometry buffer adds its layout's bytes (16 for a post-process outline's), and each post-process
# image 16: Sobel keeps 3, Canny 9. Measured against these: PNG 31 (estimated 52), EXR 51 (52),
# 4 samples 109 (132), Sobel 93 (116), Canny 187 (212), screen space 43 (68).
BYTES_PER_SAMPLE = 16 + 4
BYTES_PER_PIXEL_FIXED = 32  # the image read back and written
POST_IMAGES = {"sobel": 3, "canny": 9}


def cut(text: str, limit: int = MAX_MESSAGE_VALUE) -> str:
    """A value as an error message quotes it: at most ``limit`` characters, the cut marked."""
    return text if len(text) <= limit else f"{text[: limit - 1]}… ({len(text)} characters)"


def shown_path(path) -> str:
    """A path as an error message quotes it: whole up to MAX_MESSAGE_PATH characters."""
    return cut(str(path), MAX_MESSAGE_PATH)


def check_regular_file(path: Path, what: str = "scene", limit: int = MAX_SCENE_BYTES) -> int:
    """Refuse, before opening it, anything that is not a regular file of at most ``limit`` bytes
    (a FIFO blocks the read forever, /dev/zero never ends); returns the size."""
    try:
        st = os.stat(path)
    except (OSError, ValueError) as exc:  # ValueError: a NUL in the path
        raise SceneError(
            f"{shown_path(path)}: cannot read {what}: {getattr(exc, 'strerror', None) or exc}"
        ) from None
    if not stat.S_ISREG(st.st_mode):
        kind = (
            "a directory"
            if stat.S_ISDIR(st.st_mode)
            else "a FIFO"
            if stat.S_ISFIFO(st.st_mode)
            else "a device"
            if stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode)
            else "a socket"
            if stat.S_ISSOCK(st.st_mode)
            else "not a regular file"
        )
        raise SceneError(f"{shown_path(path)}: cannot read {what}: it is {kind}, not a regular file")
    if st.st_size > limit:
        raise SceneError(
            f"{shown_path(path)}: cannot read {what}: {st.st_size} bytes, over the limit of "
            f"{limit} ({limit // 2**20} MiB)"
        )
    return st.st_size


def string_problem(text: str) -> str | None:
    """Why a scene's string (a name, a file path) cannot be used, or None."""
    if "\0" in text:
        return "must not contain a NUL character"
    if len(text) > MAX_PATH_CHARS:
        return f"{len(text)} characters, over the limit of {MAX_PATH_CHARS}"
    return None


def float_problem(value: float) -> str | None:
    """Why a scene's number cannot reach the GPU's float32, or None. (Tiny values are fine: they
    round to 0; where 0 is degenerate, as a scale or a field of view, the check is that key's.)"""
    if not np.isfinite(value) or abs(value) > FLOAT32_MAX:
        return f"{value:g} is beyond float32's finite range (±{FLOAT32_MAX:.3g})"
    return None


def pixels_problem(width: int, height: int) -> str | None:
    """Why an image of this size is not read (checked from its header, before decoding)."""
    if width * height > MAX_IMAGE_PIXELS:
        return (
            f"{width}x{height} is {width * height} pixels, over the limit of {MAX_IMAGE_PIXELS} "
            f"({int(MAX_IMAGE_PIXELS**0.5)}x{int(MAX_IMAGE_PIXELS**0.5)})"
        )
    return None


def render_bytes(width: int, height: int, samples: int, gbuffer: int = 0, post: str | None = None) -> int:
    """The estimated memory of one render: ``gbuffer`` bytes a pixel of geometry buffer, ``post``
    the post-process outline's method."""
    target = samples * BYTES_PER_SAMPLE + (BYTES_PER_SAMPLE if samples > 1 else 0)
    per = target + gbuffer + 16 * POST_IMAGES.get(post, 0) + BYTES_PER_PIXEL_FIXED
    return width * height * per


def render_problem(
    width: int, height: int, samples: int, gbuffer: int = 0, post: str | None = None
) -> str | None:
    need = render_bytes(width, height, samples, gbuffer, post)
    if need > MAX_RENDER_BYTES:
        per = need // (width * height)
        return (
            f"{width}x{height} at {samples} sample(s) needs about {need / 2**30:.1f} GiB of framebuffers "
            f"and images ({per} bytes a pixel), over the limit of {MAX_RENDER_BYTES / 2**30:.0f} GiB"
        )
    return None


def reference_problem(width: int, height: int) -> str | None:
    """Why the exact reference of an image this size is not computed (its memory, estimated)."""
    need = width * height * EXACT_REFERENCE_BYTES_PER_PIXEL
    if need > MAX_REFERENCE_BYTES:
        return (
            f"the exact reference of {width}x{height} needs about {need / 2**30:.1f} GiB "
            f"({EXACT_REFERENCE_BYTES_PER_PIXEL} bytes a pixel), over the limit of "
            f"{MAX_REFERENCE_BYTES / 2**30:.0f} GiB: give a smaller size"
        )
    return None


def sheet_bytes(sizes, reference: bool, diff: bool, floats: bool = False) -> int:
    """The estimated memory of a comparison's cells, each (width, height), kept for the sheet
    (``floats``: an EXR sheet, which keeps the float images)."""
    per = FLOAT_SHEET_BYTES_PER_PIXEL if floats else SHEET_BYTES_PER_PIXEL
    per += DIFF_BYTES_PER_PIXEL if diff else 0
    per += (FLOAT_REFERENCE_BYTES_PER_PIXEL if floats else REFERENCE_BYTES_PER_PIXEL) if reference else 0
    return sum(w * h for w, h in sizes) * per


def sheet_problem(sizes, reference: bool, diff: bool, floats: bool = False) -> str | None:
    need = sheet_bytes(sizes, reference, diff, floats)
    if need > MAX_SHEET_BYTES:
        return (
            f"{len(sizes)} cells need about {need / 2**30:.1f} GiB kept for the sheet, over the limit of "
            f"{MAX_SHEET_BYTES / 2**30:.0f} GiB: give fewer values or a smaller --size"
        )
    return None


# glTF documents (issue #22; checked in lighthouse/scene/gltf_shapes.py). Their JSON is parsed
# whole and their accessors say how much trimesh allocates, so both are bounded before either. Their
# vertices and triangles are held to MAX_MESH_VERTICES and MAX_MESH_FACES, as every mesh file's.
MAX_GLTF_JSON_DEPTH = 64  # nested arrays and objects, as the YAML's; glTF's own nest under 8
# Array items and object members, counted from the JSON's commas and brackets before it is parsed:
# Python holds 35-100 bytes a value (at the limit, 2 million one-key objects: 210 MB, 1.4 s).
# A node with its name, mesh and matrix is about 20, so this is 200 000 such nodes.
MAX_GLTF_JSON_VALUES = 4_000_000
# Bytes trimesh allocates for a file's accessors (count x element size; one without a buffer view
# is filled with zeros), and apart from them the bytes it copies out of the buffers for the buffer
# views: each at most what the largest mesh file holds, so a file that reads its data once passes
# and a few bytes claiming a billion vertices (12 GB) are refused before anything is allocated.
# (Within the vertex and triangle limits a GLB's geometry is about 100 MB: 2.1 million vertices
# and 4.2 million triangles loaded in 41 s here, peaking at 1.75 GB.)
MAX_GLTF_ACCESSOR_BYTES = MAX_MESH_FILE_BYTES
MAX_GLTF_VIEW_BYTES = MAX_MESH_FILE_BYTES
# Nodes from a scene's root down to one with a mesh, the root counted: trimesh multiplies each such
# path with numpy's multi_dot, whose ordering is cubic in its length (a chain of 100 meshes took it
# 3 s, of 200 61 s). The corpus's files nest 3 deep at most.
MAX_GLTF_NODE_DEPTH = 32
# Parts: each primitive of each node with a mesh, a node of its own to resolve and draw, as an
# OBJ's parts are (MAX_OBJ_PARTS). At both limits, 1024 meshes 32 deep: trimesh 4.2 s, and the
# whole render 8.8 s here.
MAX_GLTF_PARTS = 1024

# --- PLY, OBJ and OFF files, counted from their own text before trimesh reads them (issue #22;
# lighthouse/scene/mesh_headers.py) ---
# Vertices and triangles of one PLY, OBJ or OFF file (an OBJ's v, vt and vn lines each; a polygon
# counts its triangles). A file can hold far more than memory allows (a 1 GiB binary PLY: 30 million
# vertices); loaded, 1 million vertices and 2 million triangles peaked at 0.9 GB (binary PLY) to
# 1.4 GB (ascii PLY) and took 30-40 s here, so these keep a file's load within about 2-3 GB, as a
# render is kept within MAX_RENDER_BYTES. (The Stanford dragon, 437 645 vertices, fits 4 times.)
MAX_MESH_VERTICES = 2**21
MAX_MESH_FACES = 2**22
MAX_PLY_HEADER_BYTES = 2**16  # up to end_header; real ones are under 2 KiB
# A line of an OBJ, OFF or ascii PLY (a polygon of 100 000 corners is under 1 MiB): the text is
# read in pieces that end at a line's end, so this bounds a piece.
MAX_MESH_LINE_BYTES = 2**20
# An OBJ's parts: trimesh makes one per material its faces use, and for each scans every vertex of
# the file (one-face parts: 10 000 took it 1.7 s, 20 000 6.2 s; with MAX_MESH_VERTICES this is at
# most 2**31 steps) and, where the library does not name the parts (none, or one material), tries
# name_1, name_2, ... for each (20 000 parts: 95 s). Each part is then a node of its own to resolve
# and draw: 1024 render in 5.5 s.
MAX_OBJ_PARTS = 1024
# `usemtl` directives in an OBJ: trimesh cuts the text at each, whether or not the material changes
# (11 us apiece: a million in a 14 MB file took 11 s).
MAX_OBJ_MATERIAL_SWITCHES = 2**16
# Numbers (words) in an ascii PLY's body, an OBJ's v, vt, vn and f lines or an OFF: trimesh parses
# each into a float64 besides the text (512 MiB at the limit); a file at the vertex and face limits
# holds about 30 million (an OBJ with vt and vn; an ascii PLY with colours).
MAX_MESH_TEXT_VALUES = 2**26
# --- area lights (issue #22; lighthouse/scene/lights/area.py's limit_problem) ---
# A rect light's longer side or a disk's diameter, in world units after its parent's scale: the
# shaders square lengths across the light in float32 (the corner vectors' cross and dot products,
# the sampled specular's squared distances and w x h), which holds squares up to (1.8e19)^2; a
# square light of side 3e19 rendered NaN. 1e18 leaves a factor of 18 for the distance to what it
# lights (at the limit every model and specular method renders finite).
MAX_AREA_LIGHT_SIZE = 1e18
