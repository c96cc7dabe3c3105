"""Matrices and colour formulas written out by hand, once, for the hand-derived tests (none of
them through lighthouse's own maths)."""

from __future__ import annotations

import math

import numpy as np


def rx(a):
    c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def ry(a):
    c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def rz(a):
    c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def t(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def s(x, y, z):
    return np.diag([x, y, z, 1.0])


def local(translate, rotate, scale):
    """T Rz Ry Rx S: X first, then Y, then Z, about the object's origin (docs/conventions.md)."""
    return t(*translate) @ rz(rotate[2]) @ ry(rotate[1]) @ rx(rotate[0]) @ s(*scale)


def srgb_decode(c: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1, written out here rather than imported."""
    c = c / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
