"""The survivors of a mutmut run (``mutmut run`` in this folder), less the ones explained in
scripts/mutation/explained.yaml: each printed with its diff, and the kill rate per module.

An explanation names the module and the mutated line as mutmut writes it (before and after,
stripped), so it still matches when mutmut renumbers its mutants after an edit."""

from __future__ import annotations

import re
import subprocess
import sys
from collections import Counter
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
MUTMUT = str(Path(sys.executable).with_name("mutmut"))


def results() -> dict[str, str]:
    out = subprocess.run(
        [MUTMUT, "results", "--all", "true"], capture_output=True, text=True, check=True
    ).stdout
    return dict(re.findall(r"^\s*(\S+): (.+)$", out, flags=re.M))


def change(name: str) -> tuple[str, str]:
    """(before, after): the one line mutmut changed, stripped."""
    diff = subprocess.run([MUTMUT, "show", name], capture_output=True, text=True, check=True).stdout
    # A changed line reads "-" or "+" then the code (a def of the function itself is not indented:
    # "-def f(x=0):"); the file names read "--- " and "+++ ".
    lines = diff.splitlines()
    minus = [ln[1:].strip() for ln in lines if ln.startswith("-") and not ln.startswith("--- ")]
    plus = [ln[1:].strip() for ln in lines if ln.startswith("+") and not ln.startswith("+++ ")]
    return " / ".join(minus), " / ".join(plus)


def module(name: str) -> str:
    """``lighthouse.scene.resolve`` of ``lighthouse.scene.resolve.x__frame__mutmut_2`` (functions are
    ``x_NAME``, methods ``xǁClassǁNAME``)."""
    parts = name.split(".")
    i = next(k for k, p in enumerate(parts) if p.startswith(("x_", "xǁ")))
    return ".".join(parts[:i])


def main() -> int:
    explained = yaml.safe_load((HERE / "explained.yaml").read_text()) or []
    status = results()
    per = Counter()
    alive = Counter()
    unexplained, timeouts = [], 0
    for name, verdict in sorted(status.items()):
        mod = module(name)
        per[mod] += 1
        if verdict in ("killed", "timeout"):  # a run that does not finish is a failing run
            timeouts += verdict == "timeout"
            continue
        alive[mod] += 1
        before, after = change(name)
        why = next(
            (
                e["why"]
                for e in explained
                if e.get("module") == mod and e["before"] == before and e["after"] == after
            ),
            None,
        )
        if why is None:
            unexplained.append((name, verdict, before, after))
    total, survivors = sum(per.values()), sum(alive.values())
    print(f"python: {total - survivors}/{total} mutants killed ({(total - survivors) / max(total, 1):.1%})")
    for mod in sorted(per):
        print(f"  {mod}: {per[mod] - alive[mod]}/{per[mod]} killed, {alive[mod]} explained or surviving")
    print(f"  {timeouts} of the killed timed out (a mutant that never finishes, such as an endless loop)")
    print(f"  {survivors - len(unexplained)} survivors explained in scripts/mutation/explained.yaml")
    for name, verdict, before, after in unexplained:
        print(f"  {verdict}: {name}\n    - {before}\n    + {after}")
    print(f"python: {len(unexplained)} unexplained survivor(s)")
    return 1 if unexplained else 0


if __name__ == "__main__":
    raise SystemExit(main())
