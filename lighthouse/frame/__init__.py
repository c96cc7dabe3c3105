"""The frame and its passes: a scene's program set drawn on the GPU into one float target (frame.py,
the passes of passes.py's table) and read back as an image; a Renderer holds the GPU state of one
run (one context, one program cache, one mesh cache for every scene it renders)."""

from lighthouse.frame.renderer import Renderer

__all__ = ["Renderer"]
