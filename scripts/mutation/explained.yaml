# Mutants that survive `make mutate` for a reason: each is equivalent (no input can tell it from
# the original) or out of reach for a stated reason. `module` (Python, as mutmut names it) or
# `file` (GLSL), and the changed line before and after, stripped, as the run prints them.
- file: glsl/lib/blinn_phong.glsl
  before: "if (NL <= TERMINATOR_EPS) return;"
  after: "if (NL < TERMINATOR_EPS) return;"
  why: >-
    Differs only where N.L is exactly 1e-5 in float32, where the term it adds is 1e-5 of the
    light (0.003 of an 8-bit step): no image can show it.
- file: glsl/lib/cel.glsl
  before: "if (dot(s.normal, light.direction) > TERMINATOR_EPS) {"
  after: "if (dot(s.normal, light.direction) >= TERMINATOR_EPS) {"
  why: The same boundary as Blinn-Phong's, from the other side.
- file: glsl/lib/common.glsl
  before: "const float TERMINATOR_EPS = 1e-5;"
  after: "const float TERMINATOR_EPS = 2e-05;"
  why: >-
    A margin, not a formula: any bound between the float noise it guards against (N.L of 3e-8 for
    a light in a surface's plane, tests/stability/test_light_on_surface.py) and a visible shift of
    the terminator (about 1e-3) gives the same images; reference.py uses the same constant.
