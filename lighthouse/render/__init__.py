"""Passes and the frame that runs them; a Session holds the GPU state of one run."""

from lighthouse.render.session import Session

__all__ = ["Session"]
