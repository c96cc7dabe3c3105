"""Gouraud (precision: vertex) under an area light that touches the surface: the irradiance changes
fastest where the emitter meets the floor, and interpolating vertex values cannot follow it.

Set-up: tests/render/test_area_lights.py's tilted case (a 1.2 x 0.8 rect light through a floor
turned 25 degrees), Lambert, 128x128, against the exact reference per pixel. Measured on llvmpipe
(RMSE, max in 8-bit steps):

    detail | vertex RMSE | vertex max | fragment RMSE
    16     | 10.9        | 205        | 0.00
    64     |  3.9        | 143        | 0.00

and facing the light from 0.6 away (nothing touches): 1.27 at detail 16, 0.08 at 64. The guard is
precision: fragment, exact at every detail.
"""

from __future__ import annotations

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP, covered, diff
from tests.render.test_area_lights import FLOOR, LOW_RECT


def _error(session, precision: str, detail: int) -> float:
    text = FLOOR.format(light=LOW_RECT, tilt=25, model="lambert", space="world", precision=precision, px=128)
    sc = resolve(scene_from_text(text.replace("detail: 16", f"detail: {detail}")))
    img, ref = session.render(sc), reference_image(sc)
    return diff(img, ref.rgba, covered(img, ref.mask)).rmse / STEP


def test_gouraud_fails_where_an_area_light_touches_the_surface(session):
    coarse, fine = _error(session, "vertex", 16), _error(session, "vertex", 64)
    assert coarse > 8.0 and fine > 3.0  # the failure, measured: 10.9 and 3.9 steps
    assert fine < 0.5 * coarse  # finer meshes help, slowly
    assert _error(session, "fragment", 16) < 0.1  # the guard
