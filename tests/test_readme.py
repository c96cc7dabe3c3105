"""The manual stays true (the README and the site's pages, tests/manual.py): its key table is the
model's, the README names the two set-up commands, every image it shows exists, and the figures it
states as facts are measured or read from the code here."""

from __future__ import annotations

import itertools
import re
from pathlib import Path

import pytest

from lighthouse.scene.keys import key_table
from tests.manual import PAGES, manual, page, section

README = page("README.md")
FLAT = " ".join(manual().split())  # the prose with its line breaks and indents as single spaces


def test_key_table_is_generated_from_the_model():
    table = re.search(r"<!-- keys:start -->\n(.*?)\n<!-- keys:end -->", page("scenes.md"), re.S).group(1)
    assert table == key_table(), "run: make readme-keys"


def test_setup_commands_and_images_exist():
    assert "make demo" in README and "make test" in README
    root = Path(__file__).parents[1]
    for image in re.findall(r"\((docs/images/[^)]+\.(?:png|gif))\)", README):
        assert (root / image).is_file(), image
    for p in PAGES:
        for image in re.findall(r"\]\((images/[^)]+\.(?:png|gif))\)", p.read_text()):
            assert (root / "docs" / image).is_file(), (p.name, image)


def test_the_readme_is_a_front_door():
    """At most ~300 lines (it was 1,497): what it is, install, a first scene, commands, links."""
    assert len(README.splitlines()) <= 300


def _section(title: str) -> str:
    return section(title)


def _steps(cell: str) -> tuple[float, float]:
    rmse, worst = (float(x) for x in cell.split("/"))
    return rmse, worst


@pytest.fixture(scope="module")
def bench_sphere_reference():
    """The exact image of the bench's sphere at 512x512 under its point light (Blinn-Phong): the
    same for every precision and tessellation, and for the bench's "reference sphere" of auto."""
    from lighthouse.benchmark.suite import Config
    from lighthouse.exact.scene import reference_image
    from lighthouse.scene import resolve, scene_from_text

    text = Config("blinn-phong", "fragment", "point", "icosphere", 0, 512).scene_text()
    return reference_image(resolve(scene_from_text(text)))


def test_the_accuracy_table_is_what_the_reference_sphere_measures(session, bench_sphere_reference):
    """The table of "Accuracy against the exact reference", every cell re-measured (scenes/reference_sphere.yaml
    at each detail and precision, RMSE / max in steps over the pixels both cover, less the ring),
    within 3% (and the table's rounding); the triangle counts in its header; and the two sentences
    under it: per fragment converges as h^2 (measured 3.9 to 4.0x less error per doubling of the
    detail; asserted > 3x), per vertex keeps a max error many times its RMSE (measured about 21x
    at details 64 and 128, still over a step; asserted > 10x)."""
    from lighthouse.metrics import error_stats
    from lighthouse.scene import load_scene, resolve

    lines = [ln for ln in _section("Accuracy against the exact reference").splitlines() if ln.startswith("|")]
    header = [c.strip() for c in lines[0].strip("|").split("|")][1:]
    columns = [re.fullmatch(r"(?:detail )?(\d+) \(([\d ]+)(?: tri)?\)", h).groups() for h in header]
    table = {}
    for line in lines[2:]:
        precision, *cells = (c.strip() for c in line.strip("|").split("|"))
        table[precision] = [_steps(c) for c in cells]
    assert set(table) == {"face", "vertex", "fragment"} and len(columns) == 5

    scene_file = Path(__file__).parents[1] / "scenes" / "reference_sphere.yaml"
    ref = bench_sphere_reference  # the same camera, light, material and exact sphere (colour only)
    measured = {}
    for precision, row in table.items():
        for (detail, triangles), (rmse, worst) in zip(columns, row, strict=True):
            scene = resolve(
                load_scene(scene_file, [f"objects[0].detail={detail}", f"shading.precision={precision}"])
            )
            assert len(scene.nodes[0].mesh.faces) == int(triangles.replace(" ", "")), (detail, triangles)
            img = session.render(scene)
            stats = error_stats(img, ref.rgba, session.frame.coverage > 0, ref.mask)
            measured[(precision, int(detail))] = stats
            cell = (precision, detail, stats.rmse_steps, stats.max_steps, rmse, worst)
            assert abs(stats.rmse_steps - rmse) <= max(0.03 * rmse, 0.01), cell
            assert abs(stats.max_steps - worst) <= max(0.03 * worst, 0.1), cell
    details = [int(d) for d, _ in columns]
    for coarse, fine in itertools.pairwise(details):
        assert measured[("fragment", coarse)].rmse_steps > 3 * measured[("fragment", fine)].rmse_steps
    for detail in details[-2:]:
        vertex = measured[("vertex", detail)]
        assert vertex.max_steps > 10 * vertex.rmse_steps and vertex.max_steps > 1, vertex


def test_the_bench_accuracy_figures_are_what_the_suite_measures(session, bench_sphere_reference):
    """The accuracy figures of "Speed against accuracy": at 512x512 with a point light, Blinn-Phong on the bench's
    icosphere is within one step (RMSE) from 1280 triangles per fragment (0.28 steps), 20 480 per
    vertex (0.32) and 81 920 per face (0.53), and not one subdivision before (measured 1.09, 1.23,
    1.06 steps). The errors within 5% and 0.01 step; the timings are the bench's report."""
    from lighthouse.benchmark.suite import Config
    from lighthouse.metrics import error_stats
    from lighthouse.scene import resolve, scene_from_text

    ref = bench_sphere_reference
    text = " ".join(_section("Speed against accuracy").split())
    claims = {  # precision: (the README's sentence, subdivision, triangles)
        "fragment": (
            r"per fragment is within one 8-bit step \(RMSE\) from 1280 triangles "
            r"\(subdivision 3: ([\d.]+) steps",
            3,
            1280,
        ),
        "vertex": (r"per vertex needs 20 480 \(([\d.]+) steps", 5, 20480),
        "face": (r"per face needs 81 920 \(([\d.]+) steps", 6, 81920),
    }
    for precision, (pattern, subdivision, triangles) in claims.items():
        claimed = float(re.search(pattern, text).group(1))
        for d in (subdivision - 1, subdivision):
            scene = resolve(
                scene_from_text(Config("blinn-phong", precision, "point", "icosphere", d, 512).scene_text())
            )
            img = session.render(scene)
            rmse = error_stats(
                img, ref.rgba, session.frame.coverage > 0, ref.mask, expected_objects=ref.object_index
            ).rmse_steps
            if d == subdivision:
                assert len(scene.nodes[0].mesh.faces) == triangles
                assert rmse < 1.0, (precision, rmse)
                assert abs(rmse - claimed) <= max(0.05 * claimed, 0.01), (precision, rmse, claimed)
            else:
                assert rmse > 1.0, (precision, d, rmse)  # the README's "from": not before


def test_figures_that_describe_the_code_are_its_constants():
    """How `detail: auto` decides ("under 60% of auto_tolerance", "within half a pixel"), the cel
    table's 1024 entries, a comparison cell's "median of 3 warm frames", and the bench suite's
    1152 configurations (18 quick) over subdivisions 0 to 7."""
    from lighthouse.benchmark.suite import DETAILS, builtin_suite
    from lighthouse.jobs.sweep import TIMED_FRAMES
    from lighthouse.scene import auto_detail
    from lighthouse.scene.ramps import RAMP_SIZE

    assert "under 60% of `auto_tolerance`" in FLAT
    assert auto_detail.MARGIN == 0.6
    assert "within half a pixel of the exact one" in FLAT
    assert auto_detail.SILHOUETTE_PX == 0.5
    assert "one baked table of 1024 entries" in FLAT and RAMP_SIZE == 1024
    assert "median of 3 warm frames" in FLAT and TIMED_FRAMES == 3
    assert "1152 configurations (`--quick`: 18)" in FLAT
    assert len(builtin_suite()) == 1152 and len(builtin_suite(quick=True)) == 18
    assert "subdivisions 0 to 7: 20 to 327 680 triangles" in FLAT
    assert tuple(range(8)) == DETAILS and 20 * 4 ** DETAILS[-1] == 327_680


def test_the_detail_auto_table_is_what_auto_picks(session, bench_sphere_reference):
    """The table of `detail: auto` under "Speed against accuracy": the triangles auto picks in
    both bench scenes (lighthouse/benchmark/extras.py), and on the reference sphere its error,
    within 5% and 0.01 step, and within the one-step tolerance (measured 0.07; the five spheres'
    0.32 is the bench's report: their exact image takes 2 s to ray-cast)."""
    from lighthouse.benchmark.extras import AUTO_SCENES
    from lighthouse.metrics import error_stats
    from lighthouse.scene import resolve, scene_from_text

    rows = {}
    for line in _section("Speed against accuracy").splitlines():
        m = re.match(r"\s*\| ([^|]+?) \| [\d.]+ ms, (\d+) triangles \|.*\| ([\d.]+) / [\d.]+ steps \|$", line)
        if m:
            rows[m.group(1)] = (int(m.group(2)), float(m.group(3)))
    assert set(rows) == set(AUTO_SCENES), rows
    for name, text in AUTO_SCENES.items():
        triangles, rmse = rows[name]
        scene = resolve(scene_from_text(text.replace("DETAIL", "auto")))
        assert sum(n.mesh.triangles for n in scene.nodes) == triangles, name
        if name == "reference sphere":
            img = session.render(scene)
            ref = bench_sphere_reference
            got = error_stats(
                img, ref.rgba, session.frame.coverage > 0, ref.mask, expected_objects=ref.object_index
            ).rmse_steps
            assert got < 1.0 and abs(got - rmse) <= max(0.05 * rmse, 0.01), (got, rmse)


@pytest.mark.parametrize("name", ["README.md", "index.md"])
def test_the_first_scene_shown_is_the_example_file_and_its_image(name):
    """The first scene's YAML is scenes/phong_sphere.yaml as shipped (less its comments), and its
    image is that file rendered (docs/images/phong_sphere.png: make images renders scenes/*.yaml)."""
    text = page(name)
    shown = re.search(r"```yaml\n(.*?)```", text, re.S).group(1)
    root = Path(__file__).parents[1]
    lines = (root / "scenes" / "phong_sphere.yaml").read_text().splitlines()
    assert shown.splitlines() == [ln for ln in lines if not ln.startswith("#")]
    assert "lighthouse render ex/phong_sphere.yaml -o phong_sphere.png" in text
    assert "images/phong_sphere.png)" in text
