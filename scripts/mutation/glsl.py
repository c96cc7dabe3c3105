"""Mutation run over the GLSL chunks: operators, constants, swapped arguments and dropped calls,
one at a time, each judged by the test suite (a mutant is killed when a test fails).

No mutation tool reads GLSL, so this is a small one of our own. The shaders are read from disk
at every compile, so a mutant needs no re-import: a server process imports pytest, NumPy and the
rest once and forks one child per mutant (the child makes its own GL context; the server makes
none, since llvmpipe's threads do not survive a fork).

    python scripts/mutation/glsl.py [--files globs] [--limit N] [--json out.json] [--resume]

With --resume and --json, a run continues from the verdicts the file already holds (the file is
rewritten after every mutant): a killed verdict is kept while its chunk's text and every test
file are unchanged (their hashes are stored with it); survivors and timeouts are judged again.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import re
import signal
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TESTS = [  # the fast, sharp ones first (a mutant usually dies in the first second), then what draws
    "tests/handderived",
    "tests/render",
    "tests/stability",
    "tests/shaders",
]  # tests/reference never compiles a shader; tests/property and tests/cli cost minutes per survivor
TIMEOUT_S = 300

BINARY = [
    (" + ", " - "),
    (" - ", " + "),
    (" * ", " / "),
    (" / ", " * "),
    (" <= ", " < "),
    (" < ", " <= "),
    (" >= ", " > "),
    (" > ", " >= "),
    (" == ", " != "),
    (" != ", " == "),
    (" && ", " || "),
    (" || ", " && "),
]
SWAP = ("step", "pow", "safe_pow", "mix", "reflect", "smoothstep", "safe_smoothstep", "clamp", "attenuate")
DROP = ("normalize", "safe_normalize", "abs", "sqrt", "max", "min", "clamp")
NUMBER = re.compile(r"(?<![\w.])(\d+\.\d*|\d*\.\d+|\d+)(e-?\d+)?(?![\w.])")


@dataclass
class Mutant:
    file: str
    line: int
    kind: str
    before: str
    after: str
    status: str = "pending"  # killed | survived | timeout
    seconds: float = 0.0
    source: str = ""  # hash of the chunk and of the tests the verdict was made against


def _hash(paths) -> str:
    h = hashlib.sha256()
    for path in paths:
        h.update(str(path).encode() + b"\0" + path.read_bytes())
    return h.hexdigest()[:16]


def tests_hash() -> str:
    return _hash(sorted((ROOT / "tests").rglob("*.py")))


def _args(text: str, open_at: int) -> tuple[list[tuple[int, int]], int] | None:
    """Spans of the top-level arguments of the call whose '(' is at ``open_at``, and its ')'."""
    depth, start, spans = 0, open_at + 1, []
    for i in range(open_at, len(text)):
        c = text[i]
        if c in "([":
            depth += 1
        elif c in ")]":
            depth -= 1
            if depth == 0:
                spans.append((start, i))
                return spans, i
        elif c == "," and depth == 1:
            spans.append((start, i))
            start = i + 1
    return None


def _calls(code: str, names) -> list[tuple[str, int, list[tuple[int, int]], int]]:
    out = []
    for m in re.finditer(r"\b(" + "|".join(names) + r")\s*\(", code):
        parsed = _args(code, m.end() - 1)
        if parsed:
            out.append((m.group(1), m.start(), *parsed))
    return out


def line_mutants(code: str) -> list[tuple[str, str]]:
    """(kind, mutated line) for one line of code (comments already cut off)."""
    out = []
    for a, b in BINARY:
        for m in re.finditer(re.escape(a), code):
            out.append((f"'{a.strip()}' -> '{b.strip()}'", code[: m.start()] + b + code[m.end() :]))
    for m in NUMBER.finditer(code):
        value = float(m.group(0))
        if "[" in code[max(0, m.start() - 1) : m.start()]:
            continue  # an array index or size
        new = (
            "1.0"
            if value == 0
            else repr(value * 2)
            if "." in m.group(0) or "e" in m.group(0)
            else str(int(value) + 1)
        )
        out.append((f"{m.group(0)} -> {new}", code[: m.start()] + new + code[m.end() :]))
    definition = re.match(r"\s*\w+\s+\w+\s*\(", code) is not None  # "float f(...)": not a call
    for name, _start, spans, _ in _calls(code, SWAP):
        if len(spans) >= 2 and not definition:
            (a0, a1), (b0, b1) = spans[0], spans[1]
            if name == "clamp" and len(spans) == 3:
                (a0, a1), (b0, b1) = spans[1], spans[2]
            swapped = code[:a0] + code[b0:b1].strip() + code[a1:b0] + " " + code[a0:a1].strip() + code[b1:]
            out.append((f"{name}: first two arguments swapped", swapped))
    for name, start, spans, close in _calls(code, DROP):
        first = code[spans[0][0] : spans[0][1]].strip()
        out.append(
            (f"{name}(...) -> its first argument", code[:start] + "(" + first + ")" + code[close + 1 :])
        )
    for m in re.finditer(r"(?<![\w)\]\s])\s*-(?=[A-Za-z_(])", code):
        out.append(("unary minus dropped", code[: m.end() - 1] + code[m.end() :]))
    return [(k, t) for k, t in out if t != code]


def mutants_of(path: Path) -> list[Mutant]:
    rel = str(path.relative_to(ROOT))
    found = []
    for n, line in enumerate(path.read_text().splitlines(), 1):
        code, _, comment = line.partition("//")
        stripped = code.strip()
        if (
            not stripped
            or stripped.startswith("#")
            or stripped.startswith("uniform ")
            or stripped.startswith("in ")
            or stripped.startswith("out ")
            or stripped.startswith("struct")
        ):
            continue  # declarations and preprocessor lines: a change there does not compile or is a rename
        for kind, new in line_mutants(code):
            found.append(
                Mutant(rel, n, kind, line.strip(), (new + ("//" + comment if comment else "")).strip())
            )
    return found


def run_one(m: Mutant, pytest_args: list[list[str]]) -> Mutant:
    path = ROOT / m.file
    original = path.read_text()
    lines = original.splitlines(keepends=True)
    old = lines[m.line - 1]
    indent = old[: len(old) - len(old.lstrip())]
    lines[m.line - 1] = indent + m.after + "\n"
    path.write_text("".join(lines))
    t0 = time.monotonic()
    try:
        # The hand-derived tests first, alone (they collect in a fraction of a second), then the rest.
        for stage in pytest_args:
            m.status = _pytest_in_child(stage)
            if m.status != "survived":
                break
    finally:
        path.write_text(original)
    m.seconds = round(time.monotonic() - t0, 2)
    return m


def _pytest_in_child(args: list[str]) -> str:
    pid = os.fork()
    if pid == 0:  # the child: one pytest run, its exit status the verdict
        signal.alarm(TIMEOUT_S)
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        import pytest

        os._exit(pytest.main(args))
    _, status = os.waitpid(pid, 0)
    if os.WIFSIGNALED(status):
        return "timeout" if os.WTERMSIG(status) == signal.SIGALRM else "killed"
    return "survived" if os.WEXITSTATUS(status) == 0 else "killed"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument(
        "--files", default="glsl/lib/*.glsl,glsl/lights/*.glsl", help="globs under the root, comma-separated"
    )
    p.add_argument("--limit", type=int, default=0, help="at most this many mutants (0: all)")
    p.add_argument("--json", type=Path, help="write every mutant and its verdict here")
    p.add_argument(
        "--tests",
        help="comma-separated test paths in place of the default stages (the first alone, then the rest)",
    )
    p.add_argument("--resume", action="store_true", help="keep the killed verdicts --json already holds")
    args = p.parse_args(argv)
    os.chdir(ROOT)
    sys.path.insert(0, str(ROOT))
    # Imported once here, inherited by every child (none of these makes a GL context).
    import numpy  # noqa: F401
    import PIL.Image  # noqa: F401
    import pytest  # noqa: F401
    import scipy.ndimage  # noqa: F401

    import lighthouse.scene  # noqa: F401

    files = sorted({f for pattern in args.files.split(",") for f in ROOT.glob(pattern)})
    mutants = [m for f in files for m in mutants_of(f)]
    if args.limit:
        mutants = mutants[: args.limit]
    tests = tests_hash()
    for m in mutants:
        m.source = _hash([ROOT / m.file]) + tests
    if args.resume and args.json and args.json.exists():
        earlier = {
            (d["file"], d["line"], d["before"], d["after"], d.get("source")): d
            for d in json.loads(args.json.read_text())
        }
        for m in mutants:
            d = earlier.get((m.file, m.line, m.before, m.after, m.source))
            if d and d["status"] == "killed":
                m.status, m.seconds = d["status"], d["seconds"]
    flags = ["-x", "-q", "-p", "no:cacheprovider"]
    tests = args.tests.split(",") if args.tests else TESTS
    pytest_args = [[tests[0], *flags]] + ([[*tests[1:], *flags]] if len(tests) > 1 else [])
    t0 = time.monotonic()
    for stage in pytest_args:  # unmutated, the tests must pass, or every mutant would look killed
        if _pytest_in_child(stage) != "survived":
            print(f"glsl: the tests fail without any mutation: {' '.join(stage)}", file=sys.stderr)
            return 2
    for i, m in enumerate(mutants, 1):
        if m.status == "killed":
            continue  # judged by an earlier run against the same chunk and tests (--resume)
        run_one(m, pytest_args)
        if args.json:
            args.json.write_text(json.dumps([asdict(m) for m in mutants], indent=1))
        print(
            f"[{i}/{len(mutants)}] {m.status:8} {m.file}:{m.line} {m.kind} ({m.seconds:.1f} s)",
            file=sys.stderr,
        )
    import yaml

    explained = yaml.safe_load((Path(__file__).with_name("explained.yaml")).read_text()) or []
    killed = sum(m.status != "survived" for m in mutants)
    survivors = [m for m in mutants if m.status == "survived"]
    unexplained = [
        m
        for m in survivors
        if not any(
            e.get("file") == m.file and e["before"] == m.before and e["after"] == m.after for e in explained
        )
    ]
    print(
        f"glsl: {killed}/{len(mutants)} mutants killed ({killed / max(len(mutants), 1):.1%}) "
        f"in {time.monotonic() - t0:.0f} s; {len(survivors) - len(unexplained)} survivors explained"
    )
    for m in unexplained:
        print(f"  survived {m.file}:{m.line} {m.kind}\n    - {m.before}\n    + {m.after}")
    print(f"glsl: {len(unexplained)} unexplained survivor(s)")
    if args.json:
        args.json.write_text(json.dumps([asdict(m) for m in mutants], indent=1))
    return 1 if unexplained else 0


if __name__ == "__main__":
    raise SystemExit(main())
