"""The gallery page, made while the site builds (an MkDocs hook, registered in mkdocs.yml): every
example scene shipped in the wheel is rendered at its own size with the Python API, in one warm
Session, and the page shows each image beside its YAML and the command that makes the same image.
A scene that fails to render fails the build, so building the docs also tests that every example
still renders (moderngl's docs/previews.py and sphinx-gallery do the same)."""

from __future__ import annotations

import logging
import re
import tempfile
import time
from pathlib import Path

import yaml
from mkdocs.config.defaults import MkDocsConfig
from mkdocs.exceptions import PluginError
from mkdocs.structure.files import File, Files

PAGE = "gallery.md"
IMAGES = "gallery"  # the images' folder in the site, beside the page

log = logging.getLogger("mkdocs.hooks.gallery")

# The page hides the table of contents: the YAML beside each image needs the width.
INTRO = """---
hide: [toc]
---

# Gallery

Every example scene, rendered when this site was built: a scene that no longer renders fails the
build (`docs/hooks/gallery.py`). `lighthouse examples ex` writes these files, with the meshes,
textures, ramps and GLSL they read, into `ex/`; in that folder the command under each image makes
the same image.
"""


def example_scenes() -> list[Path]:
    """The shipped example scenes (the top-level YAML files of the examples), by file name."""
    import lighthouse
    from lighthouse.examples import examples_dir

    root = examples_dir()
    return [root / f for f in lighthouse.example_files() if f.suffix == ".yaml" and f.parent == Path(".")]


def render_all(scenes: list[Path]) -> dict[str, bytes]:
    """Each scene's PNG, by its file's stem; every failure is collected, then one error names them."""
    import lighthouse

    images, failures = {}, []
    with tempfile.TemporaryDirectory(prefix="lighthouse-gallery-") as tmp, lighthouse.Session() as session:
        for scene in scenes:
            try:
                path = session.render(scene).save(Path(tmp) / f"{scene.stem}.png")
            except Exception as exc:  # the build reports every scene that broke, not just the first
                failures.append(f"{scene.name}: {type(exc).__name__}: {exc}")
                continue
            images[scene.stem] = path.read_bytes()
    if failures:
        raise PluginError("gallery: example scenes failed to render:\n  " + "\n  ".join(failures))
    return images


def fence(text: str, info: str) -> str:
    """``text`` in a code block whose fence is longer than any run of backticks inside it."""
    ticks = "`" * max([3, *(len(run) + 1 for run in re.findall(r"`+", text))])
    return f"{ticks} {info}\n{text.rstrip()}\n{ticks}"


def entry(scene: Path) -> str:
    """One scene's section: its name as the heading, the command, its image beside its YAML, and
    the GLSL of its own model if it has one."""
    text = scene.read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    title = data.get("name") if isinstance(data, dict) else None
    command = f"lighthouse render {scene.name} -o {scene.stem}.png"
    return f"""## {title or scene.stem} {{#{scene.stem}}}

{fence(command, "shell")}

<div class="lh-gallery" markdown>
<div markdown>

![{title or scene.stem}]({IMAGES}/{scene.stem}.png)

</div>
<div markdown>

{fence(text, f'yaml title="{scene.name}"')}

</div>
</div>
{glsl(scene, data)}"""


def glsl(scene: Path, data) -> str:
    """The GLSL file of a custom model (the scene's ``shading.glsl``), shown under it; else nothing."""
    shading = data.get("shading") if isinstance(data, dict) else None
    name = shading.get("glsl") if isinstance(shading, dict) else None
    if not isinstance(name, str):
        return ""
    chunk = scene.parent / name
    return "\n" + fence(chunk.read_text(encoding="utf-8"), f'glsl title="{chunk.name}"') + "\n"


def gallery_page(scenes: list[Path]) -> str:
    return "\n".join([INTRO, *(entry(s) for s in scenes)])


def on_files(files: Files, config: MkDocsConfig) -> Files:
    """Add the gallery page and its rendered images to the site's files."""
    start = time.perf_counter()
    scenes = example_scenes()
    if not scenes:
        raise PluginError("gallery: no example scenes found (lighthouse.example_files() lists none)")
    for stem, png in render_all(scenes).items():
        files.append(File.generated(config, f"{IMAGES}/{stem}.png", content=png))
    files.append(File.generated(config, PAGE, content=gallery_page(scenes)))
    log.info("gallery: %d example scenes rendered in %.1f s", len(scenes), time.perf_counter() - start)
    return files
