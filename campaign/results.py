"""Results: the table of rows (CSV, or parquet with pyarrow), its summary (failures, mean,
standard deviation and 1/2/3-sigma bands of the orbit and flight quantities) and its text."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from campaign.rows import RESULT_COLUMNS

SIGMA_P = {1: 0.682689492, 2: 0.954499736, 3: 0.997300204}


def columns(camp, rows):
    cols = ["index", "point", *camp.input_columns(), *RESULT_COLUMNS]
    for r in rows:
        for k in r:
            if k not in cols:
                cols.append(k)
    return cols


def write_table(camp, rows, path):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    cols = columns(camp, rows)
    if path.suffix == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        pq.write_table(pa.table({c: [r.get(c) for r in rows] for c in cols}), path)
        return path
    import csv

    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([repr(r[c]) if isinstance(r.get(c), float) else r.get(c, "") for c in cols])
    return path


def read_table(path):
    import csv

    def val(s):
        try:
            return int(s)
        except ValueError:
            pass
        try:
            return float(s)
        except ValueError:
            return s

    with open(path, newline="") as f:
        return [{k: val(v) for k, v in r.items()} for r in csv.DictReader(f)]


def summary(rows):
    ok = [r for r in rows if r["status"] == "ok"]
    out = {
        "runs": len(rows),
        "ok": len(ok),
        "failed": len(rows) - len(ok),
        "failure_rate": (len(rows) - len(ok)) / len(rows) if rows else math.nan,
        "failures": {},
        "quantities": {},
    }
    for r in rows:
        if r["status"] != "ok":
            out["failures"][r["status"]] = out["failures"].get(r["status"], 0) + 1
    q = {
        "perigee_km": ("orbit.perigee_altitude", 1e-3),
        "apogee_km": ("orbit.apogee_altitude", 1e-3),
        "inclination_deg": ("orbit.inclination", 180 / math.pi),
        "max_dynamic_pressure_kPa": ("max_dynamic_pressure", 1e-3),
        "max_abs_alpha_deg": ("max_abs_alpha", 180 / math.pi),
        "propellant_remaining_kg": ("propellant_remaining", 1.0),
        "t_cutoff_s": ("t_cutoff", 1.0),
    }
    for label, (col, k) in q.items():
        x = np.array([r[col] * k for r in ok if isinstance(r.get(col), (int, float)) and math.isfinite(r[col])])
        if len(x) == 0:
            continue
        d = {
            "mean": float(x.mean()),
            "std": float(x.std(ddof=1)) if len(x) > 1 else 0.0,
            "min": float(x.min()),
            "max": float(x.max()),
        }
        for s, p in SIGMA_P.items():
            d[f"{s}sigma"] = [float(np.quantile(x, (1 - p) / 2)), float(np.quantile(x, (1 + p) / 2))]
        out["quantities"][label] = d
    return out


def format_summary(s):
    lines = [
        f"runs {s['runs']}, ok {s['ok']}, failed {s['failed']} (failure rate {100 * s['failure_rate']:.2f} %)"
        + (f": {s['failures']}" if s["failures"] else "")
    ]
    lines.append(
        f"{'quantity':<26}{'mean':>11}{'std':>10}{'1-sigma (68.3 %)':>24}{'2-sigma (95.4 %)':>24}{'3-sigma (99.7 %)':>24}"
    )

    def band(b):
        return f"[{b[0]:.3f}, {b[1]:.3f}]"

    for k, d in s["quantities"].items():
        lines.append(
            f"{k:<26}{d['mean']:>11.3f}{d['std']:>10.3f}{band(d['1sigma']):>24}"
            f"{band(d['2sigma']):>24}{band(d['3sigma']):>24}"
        )
    return "\n".join(lines)
