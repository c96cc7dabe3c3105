"""A scene compiles no more than it needs: defines come from one function, and the cache compiles
each distinct program once."""

from __future__ import annotations

from lighthouse.scene import resolve, scene_from_text
from lighthouse.shaders import assemble, program_features

SCENE = """
lights: [{type: point}, {type: point, position: [-2, 0, 1]}]
objects:
  - {name: a, mesh: sphere}
  - {name: b, mesh: sphere, translate: [2, 0, 0]}
  - {name: c, mesh: plane, shading: {precision: vertex}}
shading: {model: phong}
"""


def test_defines_follow_the_scene_and_nothing_unused_is_compiled():
    scene = resolve(scene_from_text(SCENE))
    fa, fb, fc = (program_features(scene, n) for n in scene.nodes)
    assert fa == fb and fa.key == fb.key
    d = fa.defines()
    assert d["NUM_POINT_LIGHTS"] == "2" and d["NUM_SPOT_LIGHTS"] == "0" and "MODEL_PHONG" in d
    assert "USE_TWO_SIDED" not in d  # a closed sphere never shows its back faces
    assert "USE_TWO_SIDED" in fc.defines() and "PRECISION_VERTEX" in fc.defines()
    frag = assemble("forward.frag", d).source
    # The assembled text has every chunk, but the preprocessor drops what the defines leave out:
    # check the driver-visible program through its active uniforms instead.
    assert "#define MODEL_PHONG" in frag and "#define MODEL_LAMBERT" not in frag


def test_one_program_per_distinct_feature_set(session):
    frame = session.frame
    before = dict(frame.programs.stats)
    frame.render(resolve(scene_from_text(SCENE)))
    compiled = frame.programs.stats["programs_compiled"] - before["programs_compiled"]
    assert compiled <= 2  # a/b share one program, c has its own (fewer if an earlier test made them)
    scene = resolve(scene_from_text(SCENE))  # an equal scene, resolved anew: nothing to compile
    hits = frame.programs.stats["program_hits"]
    frame.render(scene)
    assert frame.programs.stats["programs_compiled"] - before["programs_compiled"] == compiled
    assert frame.programs.stats["program_hits"] - hits == 3
    f = program_features(scene, scene.nodes[0])
    frame.gpu.use()
    prog = frame.programs.get(("forward.vert", "forward.frag"), f.defines())
    names = set(prog)
    assert "u_lights" in names  # the light texture, read by the point lights' code
    from dataclasses import replace

    dark = frame.programs.get(("forward.vert", "forward.frag"), replace(f, light_counts=()).defines())
    assert "u_lights" not in set(dark)  # no lights: no light code, no sampler
