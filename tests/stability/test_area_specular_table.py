"""The area-specular table (README, "Area lights") asserted as the bounds it gives: every method's
error against the brute-force quadrature in every case held to a band around what it measures, so
a change that makes any method better or worse than documented fails here by name.

The README's table is bench/area_lights.py at 64x64 against 192 x 192 cells; here the same cases
at 48x48 against 128 x 128 cells (bench/scenes/area_lights.py), measured on llvmpipe
(RMSE, 8-bit steps), given below. llvmpipe's renders repeat bit for bit, so the band is narrow: 2%
of the figure plus 0.02 step. It has to be: the representative point's lobe cap at 2 pi / (e + 2)
in place of 2 pi / (e + 1) moves the near case only from 20.2 to 18.8 (7%), and 10% let it by. The figures are the methods' definitions
meeting the exact answer: the representative point's solid-angle cap, the sampled grid's points
and weights, the linearly transformed cosines' table and its amplitudes' renormalisation, and the
quadrature itself all move them.
"""

from __future__ import annotations

import pytest

from bench.scenes import area_lights as al

MEASURED = {  # case: {method: RMSE in 8-bit steps}
    "near": {"representative": 20.23, "sampled-4": 4.853, "sampled-16": 0.599, "sampled-64": 0.133, "ltc": 1.809},
    "large-close": {"representative": 21.60, "sampled-4": 297.9, "sampled-16": 139.1, "sampled-64": 48.23, "ltc": 2.328},
    "high-shininess": {"representative": 8.993, "sampled-4": 54.29, "sampled-16": 23.86, "sampled-64": 4.128, "ltc": 1.530},
    "grazing": {"representative": 13.06, "sampled-4": 0.424, "sampled-16": 0.086, "sampled-64": 0.021, "ltc": 1.115},
}


@pytest.mark.parametrize("case", list(MEASURED))
def test_each_methods_error_is_the_documented_one(session, case):
    expected, mask = al.exact(case, 48, 128)
    got = {m: al.error_steps(session, case, m, expected, mask, px=48) for m in al.METHODS}
    for method, want in MEASURED[case].items():
        assert got[method] == pytest.approx(want, rel=0.02, abs=0.02), (case, method, got)
