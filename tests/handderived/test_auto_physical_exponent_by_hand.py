"""detail: auto's rule reads a physical material's lobe width as a Blinn-Phong exponent: a GGX lobe
of alpha = roughness^2 is as wide as (N.H)^n with n = 2 / alpha^2 - 2 (Walter et al. 2007). Worked
by hand: roughness 0.5, alpha 0.25, n = 2 / 0.0625 - 2 = 30; roughness 0.1, alpha 0.01, n = 19998.
Its ks and shininess play no part (a physical material has neither)."""

from __future__ import annotations

import pytest

from lighthouse.scene.auto_detail import effective_exponent
from lighthouse.scene.model import Material, Shading


@pytest.mark.parametrize(("roughness", "exponent"), [(0.5, 30.0), (0.1, 19998.0)])
def test_a_physical_lobes_exponent(roughness, exponent):
    material = Material(roughness=roughness, ks=0.0, shininess=1.0)
    assert effective_exponent(Shading(model="physical"), material) == pytest.approx(exponent, rel=1e-12)
