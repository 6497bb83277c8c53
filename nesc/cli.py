"""``scripts/nesc_check.py CASE_DIR [--references GLOB] [--fmu dist/LauncherPlant.fmu]
[--interface co-simulation|model-exchange] [--plot FILE] [--json]``: flies the case through the
plant FMU (its RK4 as Co-Simulation, or fmpy's CVODE at rtol 1e-8 over it as Model Exchange), compares it with every reference
CSV and prints per quantity the deviation at the worst ratio to the allowed one (and that
allowed one), and the largest deviation and its time.

Exit status: 0 when every compared quantity is inside everywhere, 1 when one is not (or the
flight failed), 2 for a case that cannot be flown (unknown key, missing reference, a vehicle
or value the plant refuses: the message names the key or file).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import case as case_mod
from .compare import KEYS, QUANTITIES, compare, read_reference
from .flight import INTERFACES, fly

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None):
    p = argparse.ArgumentParser(prog="nesc_check.py", description=__doc__.split("\n\n")[0])
    p.add_argument("case_dir")
    p.add_argument(
        "--references", help="glob of the reference CSVs, relative to the working directory (default: case.references)"
    )
    p.add_argument("--fmu", default=str(ROOT / "dist" / "LauncherPlant.fmu"))
    p.add_argument(
        "--interface",
        choices=INTERFACES,
        default="co-simulation",
        help="co-simulation: the FMU's RK4 at the output interval; model-exchange: fmpy's CVODE (rtol 1e-8) over it",
    )
    p.add_argument("--plot", help="PNG: ours over the references and the deviation from their centre")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    a = p.parse_args(argv)
    try:
        c = case_mod.load(a.case_dir, KEYS)
        # --references is relative to the working directory, case.references to the case folder.
        pattern = str(Path(a.references).absolute()) if a.references else None
        refs = [read_reference(f) for f in c.reference_files(pattern)]
        flight = fly(c, Path(a.fmu), sorted({q.output for q in QUANTITIES}), a.interface)
        results = compare(flight.times, flight.outputs, refs, c.tolerances)
    except case_mod.CaseError as e:
        print(f"nesc_check: {a.case_dir}: {e}", file=sys.stderr)
        return 2
    if a.plot:
        from .plot import plot

        plot(a.plot, c.name, flight.times, flight.outputs, refs, c.tolerances)
    compared = [r for r in results if r.compared]
    ok = flight.failure is None and all(r.inside for r in results) and bool(compared)
    if a.json:
        doc = {
            "case": c.name,
            "references": [r.name for r in refs],
            "interface": a.interface,
            "flown_to_s": flight.times[-1],
            "failure": flight.failure,
            "inside": ok,
            "quantities": [r.as_dict() for r in results],
        }
        print(json.dumps(doc, indent=2))
    else:
        print(f"{c.name}: {len(refs)} references ({', '.join(r.name for r in refs)}), flown to {flight.times[-1]:g} s")
        for r in results:
            if not r.compared:
                print(f"  {r.key:<17} {r.rule}")
                continue
            mark = "inside" if r.inside else "OUTSIDE"
            print(
                f"  {r.key:<17} {mark:<7} worst |ours - centre| {r.worst_deviation:.3e} {r.unit} against "
                f"{r.worst_allowed:.3e} allowed ({r.worst_ratio:.3f}) at {r.worst_at_s:.1f} s; "
                f"largest {r.max_deviation:.3e} at {r.max_deviation_at_s:.1f} s; {r.compared} times, {r.rule}"
            )
        if flight.failure:
            print(f"  the flight failed {flight.failure}")
        # "band": the rule of the shared README over two references or more; one reference is
        # compared by the case's relative + absolute tolerances.
        verdict = "inside the NESC band" if len(refs) > 1 else "within the tolerances of the one NESC reference"
        print(verdict if ok else f"NOT {verdict}")
    return 0 if ok else 1
