"""A hypothesis pass over glTF JSON structure: valid files with a few of their places replaced by
random JSON built from glTF's own names and values (or removed), and documents of glTF's arrays
filled at random. Each renders or is one located line, never an internal error: in-process through
the scene loader, and a few batches through the CLI between two good scenes. The budget is fixed
and the examples derandomized, so CI runs the same ones every time."""

from __future__ import annotations

import copy

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.hostile.harness import GOOD, lighthouse, within_bound
from tests.hostile.test_gltf_shapes import REMOVED, SCENE, box, built, outcome, places, write

NAMES = [
    "asset", "version", "buffers", "bufferViews", "accessors", "meshes", "primitives", "attributes",
    "POSITION", "NORMAL", "TEXCOORD_0", "COLOR_0", "indices", "mode", "material", "materials",
    "pbrMetallicRoughness", "baseColorFactor", "baseColorTexture", "index", "texCoord", "emissiveFactor",
    "alphaMode", "textures", "source", "sampler", "samplers", "wrapS", "wrapT", "images", "uri",
    "mimeType", "bufferView", "byteOffset", "byteLength", "byteStride", "buffer", "componentType",
    "count", "type", "min", "max", "nodes", "children", "mesh", "matrix", "translation", "rotation",
    "scale", "scenes", "scene", "cameras", "camera", "perspective", "yfov", "znear", "extensions",
    "extras", "name", "sparse", "normalized", "target",
]  # fmt: skip
VALUES = [
    5120, 5121, 5123, 5125, 5126, 4, 5, 34962, 9729, 9987, 33071, 10497, "SCALAR", "VEC2", "VEC3",
    "MAT4", "OPAQUE", "BLEND", "perspective", "2.0", "1.0", "image/png", "m.bin", "data:,x",
    "data:application/octet-stream;base64,AAAAAAAAgD8AAAAA", 2**32, 2**64, -(2**63) - 1, 1e39,
]  # fmt: skip
SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    # Small: indices, counts and offsets near the arrays' sizes. Between these and 2**32 a count is
    # within the accessor limit and trimesh would really allocate it (up to 1 GiB of zeros).
    st.integers(-2, 40),
    st.sampled_from(VALUES),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=6),
)
TREES = st.recursive(
    SCALARS,
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.sampled_from(NAMES), inner, max_size=5),
    max_leaves=20,
)
BASES = {"glb": box()[0], "gltf": built()}
PLACES = {kind: [*places(doc), *((k,) for k in NAMES)] for kind, doc in BASES.items()}


def _changed(kind: str, changes) -> dict:
    """The base document with each (place, value) applied in turn; a place an earlier change took
    away is skipped."""
    doc = copy.deepcopy(BASES[kind])
    for path, value in changes:
        parent = doc
        try:
            for key in path[:-1]:
                parent = parent[key]
            if value is REMOVED:
                del parent[path[-1]]
            elif isinstance(parent, dict) or path[-1] < len(parent):
                parent[path[-1]] = value
        except (KeyError, IndexError, TypeError):
            continue
    return doc


@st.composite
def mutants(draw) -> tuple[str, dict]:
    kind = draw(st.sampled_from(sorted(BASES)))
    place = st.sampled_from(PLACES[kind])
    changes = draw(st.lists(st.tuples(place, TREES | st.just(REMOVED)), min_size=1, max_size=3))
    return kind, _changed(kind, changes)


ARRAYS = [
    "accessors",
    "bufferViews",
    "buffers",
    "images",
    "materials",
    "meshes",
    "nodes",
    "samplers",
    "scenes",
    "textures",
]
DOCUMENTS = st.fixed_dictionaries(
    {"asset": st.just({"version": "2.0"})},
    optional={
        k: st.lists(st.dictionaries(st.sampled_from(NAMES), TREES, max_size=5), max_size=3) for k in ARRAYS
    },
).map(lambda doc: ("gltf", doc))


def fuzz(examples: int) -> settings:
    """A fixed budget, derandomized (no example database): CI runs the same examples every time."""
    return settings(
        max_examples=examples,
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
    )


@fuzz(120)
@given(mutants() | DOCUMENTS)
def test_random_gltf_structure_renders_or_is_one_located_line(tmp_path, case):
    kind, doc = case
    error = outcome(tmp_path, write(tmp_path, kind, doc))  # checks the line; anything else raises
    # The checks word every refusal: trimesh's own failure (the loader's catch-all line) never comes.
    assert error is None or "is not a readable" not in error, error


@fuzz(2)
@given(st.lists(mutants() | DOCUMENTS, min_size=10, max_size=10, unique_by=lambda case: repr(case)))
def test_random_gltf_structure_through_the_cli(tmp_path, cases):
    """Ten at a time, between two good scenes, under the harness's address-space limit: each
    renders or has exactly one line naming its scene, and the good ones render. (Ten distinct ones:
    hypothesis's first example would be ten copies of the simplest.)"""
    folder = tmp_path / "batch"
    folder.mkdir(exist_ok=True)
    names = []
    for k, (kind, doc) in enumerate(cases):
        mesh = f"m{k}.{kind}"
        (folder / mesh).unlink(missing_ok=True)
        (folder / write(folder, kind, doc)).rename(folder / mesh)
        (folder / f"s{k}.yaml").write_text(SCENE.format(mesh))
        names.append(f"s{k}")
    for good in ("good_a", "good_b"):
        (folder / f"{good}.yaml").write_text(GOOD)
    out = folder / "out"
    for old in out.glob("*.png") if out.is_dir() else ():
        old.unlink()
    run = lighthouse(
        "render", "good_a.yaml", *(f"{n}.yaml" for n in names), "good_b.yaml", "-o", "out/", cwd=folder
    )
    assert run.code in (0, 2) and not any(
        "Traceback" in line or "internal error" in line for line in run.err
    ), run.err
    assert (out / "good_a.png").is_file() and (out / "good_b.png").is_file(), run.err
    for n in names:
        lines = [e for e in run.errors() if e.startswith(f"error: {n}.yaml:2:")]
        assert len(lines) + (out / f"{n}.png").is_file() == 1, (n, run.err)
    assert len(run.errors()) == sum(not (out / f"{n}.png").is_file() for n in names), run.err
    assert (run.code == 2) == bool(run.errors())
    assert within_bound(run, folder), run.seconds
