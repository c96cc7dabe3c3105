"""Reads TOLERANCE_LOG lines (tests/helpers.py) and prints, per test and comparison, the worst
measured RMSE and share over the pixel tolerance against what is allowed, loosest first."""

import json
import sys
from collections import defaultdict

worst: dict = defaultdict(lambda: {"rmse": 0.0, "frac": 0.0, "calls": 0})
with open(sys.argv[1]) as log:
    records = [json.loads(line) for line in log]
for r in records:
    test = r["test"].split("[")[0]  # one bound a test function and allowance: its worst parametrisation
    w = worst[(test, r["name"].split("-")[0], r["allowed_rmse"], r["allowed_frac"])]
    w["rmse"], w["frac"], w["calls"] = max(w["rmse"], r["rmse"]), max(w["frac"], r["frac"]), w["calls"] + 1
rows = []
for (test, name, allowed_rmse, allowed_frac), w in worst.items():
    ratio = allowed_rmse / max(w["rmse"], 1e-4)
    rows.append((ratio, test, name, w["rmse"], allowed_rmse, w["frac"], allowed_frac, w["calls"]))
rows.sort(reverse=True)
FLOOR = 0.01  # steps: float32 noise lies far below, any defect far above; a bound may sit there
ROUNDING = 3.2  # 3x, rounded up to two significant digits
loose = [r for r in rows if r[0] > ROUNDING and r[4] > FLOOR * 1.001]
print(f"{len(rows)} bounds; {len(loose)} more than 3x their measured RMSE and above the {FLOOR}-step floor")
for ratio, test, _name, rmse, allowed, frac, allowed_frac, calls in loose:
    shares = f"over {frac:.4f} of {allowed_frac:.4f}"
    print(f"{ratio:9.1f}x  {rmse:.4f} of {allowed:.3f} steps; {shares}  {test} ({calls})")
