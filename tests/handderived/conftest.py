"""Hand-derived checks: values worked out in the test itself, never through ``exact/scene.py``.

The exact reference reads the resolved scene (matrices, world lights, the baked cel ramp, the
chosen detail) from the same code as the renderer, so a bug there makes both sides agree and
every reference comparison pass. The rule for the future: **a value the reference reads from our
own code needs a test that does not.** Each test here writes its expectation with a few lines of
NumPy (the lecture's formula, a matrix written out, a band value counted by hand) or as a literal.
"""
