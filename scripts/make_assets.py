"""Writes the example scenes' assets: a teapot-like mesh (lathed body, swept spout and handle),
a checker texture and a warm ramp strip. Run: python scripts/make_assets.py (outputs are committed)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

SCENES = Path(__file__).resolve().parent.parent / "scenes"


def lathe(profile: np.ndarray, segments: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """Revolve (radius, y) points about +Y into a quad strip mesh (CCW seen from outside)."""
    phi = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    r, y = profile[:, :1], profile[:, 1:]
    v = np.stack(np.broadcast_arrays(r * np.sin(phi), y, r * np.cos(phi)), -1).reshape(-1, 3)
    faces = []
    for i in range(len(profile) - 1):
        for j in range(segments):
            a, b = i * segments + j, i * segments + (j + 1) % segments
            c, d = a + segments, b + segments
            faces += [[a, b, c], [b, d, c]]
    return v, np.array(faces)


def sweep(path: np.ndarray, radius: np.ndarray, sides: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """A tube of varying radius along a polyline, with rotation-minimising frames."""
    t = np.gradient(path, axis=0)
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    n = np.cross(t[0], [0.0, 0.0, 1.0])
    n /= np.linalg.norm(n)
    rings = []
    for k in range(len(path)):
        n = n - t[k] * np.dot(n, t[k])
        n /= np.linalg.norm(n)
        b = np.cross(t[k], n)
        a = np.linspace(0, 2 * np.pi, sides, endpoint=False)[:, None]
        rings.append(path[k] + radius[k] * (np.cos(a) * n + np.sin(a) * b))
    v = np.concatenate(rings)
    faces = []
    for i in range(len(path) - 1):
        for j in range(sides):
            a, b = i * sides + j, i * sides + (j + 1) % sides
            c, d = a + sides, b + sides
            faces += [[a, b, c], [b, d, c]]  # CCW seen from outside the tube
    return v, np.array(faces)


def teapot() -> tuple[np.ndarray, np.ndarray]:
    s = np.linspace(0, 1, 24)
    body = np.stack([np.sin(np.pi * s) * 1.0 + 0.25 * np.sin(np.pi * s) ** 3, 1.4 * s - 0.7], 1)
    body[0, 0] = body[-1, 0] = 1e-4
    body[:, 0] = np.maximum(body[:, 0], np.where(s > 0.9, 0.38, 0.0))  # a rim for the lid
    lid = np.array([[0.4, 0.72], [0.36, 0.8], [0.22, 0.86], [0.1, 0.9], [0.12, 0.98], [0.09, 1.04],
                    [1e-4, 1.06]])
    parts = [lathe(body), lathe(lid, 48)]
    u = np.linspace(0, 1, 32)
    spout = np.stack([0.7 + 1.0 * u, -0.3 + 0.8 * u**1.6, 0 * u], 1)
    parts.append(sweep(spout, 0.2 - 0.11 * u))
    a = np.linspace(-np.pi / 2, np.pi / 2, 32)
    handle = np.stack([-0.62 - 0.7 * np.cos(a), 0.05 + 0.4 * np.sin(a), 0 * a], 1)
    parts.append(sweep(handle, np.full(32, 0.08)))
    vs, fs, base = [], [], 0
    for v, f in parts:
        vs.append(v)
        fs.append(f + base)
        base += len(v)
    return np.concatenate(vs), np.concatenate(fs)


def write_obj(path: Path, v: np.ndarray, f: np.ndarray) -> None:
    lines = ["# teapot-like mesh for lighthouse's example scenes (scripts/make_assets.py)"]
    lines += [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in v]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in f]
    path.write_text("\n".join(lines) + "\n")


def main() -> None:
    write_obj(SCENES / "meshes" / "teapot.obj", *teapot())
    i, j = np.mgrid[0:256, 0:256]
    odd = ((i // 32) + (j // 32)) % 2 == 1
    checker = np.where(odd[..., None], np.array([235, 225, 200], np.uint8), np.array([60, 90, 150], np.uint8))
    Image.fromarray(checker.astype(np.uint8)).save(SCENES / "textures" / "checker.png")
    warm = np.array([[[40, 20, 60], [150, 60, 70], [230, 140, 80], [255, 225, 170]]], np.uint8)
    Image.fromarray(warm).save(SCENES / "ramps" / "warm.png")


if __name__ == "__main__":
    main()
