# Mutants that survive `make mutate` for a reason: each is equivalent (no input can tell it from
# the original) or out of reach for a stated reason. `module` (Python, as mutmut names it) or
# `file` (GLSL), and the changed line before and after, stripped, as the run prints them.
[]
