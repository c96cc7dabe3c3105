"""The benchmark and stability scenes and their measures (shadow maps, area lights, screen space):
used by bench/ and tests/ alone, so they stay out of the wheel."""
