#!/usr/bin/env python3
"""Convert a DAVE-ML (AIAA S-119) aerodynamic model into the vehicle's table model.

Reads the subset the NESC check-cases use (issue 17 item 6): constant outputs
(``variableDef initialValue``), breakpoint sets (``breakpointDef``/``bpVals``), gridded
tables (``function`` with ``independentVarRef``s, ``dependentVarRef``, ``griddedTableDef`` of
1 or 2 dimensions), and the total angle of attack ``alphaT = sqrt(alpha^2 + beta^2)``
recognised in the MathML of a ``calculation`` (``power(plus(power(alpha, 2), power(beta, 2)),
0.5)``, the only calculation the aerodynamic files have). Anything else the outputs depend
on (another calculation, an ungridded table, more than two inputs) is an error naming it.

Writes the JSON of ``VehicleParams.aero_model`` (``src/vehicle/table_aero.rs``): with
``--base VEHICLE.json`` the whole vehicle file (the base with its ``aero_model`` and ``name``
replaced), else the ``aero_model`` object alone.

The outputs are found by their AIAA standard names: totalCoefficientOfDrag, -OfLift,
aeroBodyForceCoefficient_Y (a body-axis side force: ``cy_axes = "body"``), or
aeroBodyForceCoefficient_X/Z (then body axes throughout), aeroBodyMomentCoefficient_Roll,
_Pitch, _Yaw; the reference area from ``referenceWingArea``/``referenceArea``, the lengths
from the ``cbar``/``bspan`` variables. Units: ft and ft2 are converted to m and m2; angles
must be in degrees and are kept so (the model's inputs alpha_deg, beta_deg, alpha_total_deg).

The moment reference centre is not in the aerodynamic file (the NESC two-stage model puts it
in its inertia file): give it with ``--moment-reference STAGE:X_FROM_NOSE_M`` (repeatable;
default ``1:0``).

Usage: dml_to_vehicle.py MODEL.dml [--base VEHICLE.json] [--moment-reference 1:16.92 ...]
       [--reference-length-m L] [--reference-span-m B] [-o OUT.json]
Exit status 0 on success, 2 on a model outside the subset (the message names the element).
"""

import argparse
import json
import math
import sys
import xml.etree.ElementTree as ET

NS = {"d": "http://daveml.org/2010/DAVEML", "m": "http://www.w3.org/1998/Math/MathML"}
FT_M = 0.3048

FORCE_NAMES = {
    "totalCoefficientOfDrag": ("wind", "cd"),
    "totalCoefficientOfLift": ("wind", "cl"),
    "aeroBodyForceCoefficient_Y": ("any", "cy"),
    "aeroBodyForceCoefficient_X": ("body", "cx"),
    "aeroBodyForceCoefficient_Z": ("body", "cz"),
}
MOMENT_NAMES = {
    "aeroBodyMomentCoefficient_Roll": "cl",
    "aeroBodyMomentCoefficient_Pitch": "cm",
    "aeroBodyMomentCoefficient_Yaw": "cn",
}
AREA_NAMES = ("referenceWingArea", "referenceArea")
CHORD_NAMES = ("longitudinalReferenceLength", "referenceChord", "wingChord")
SPAN_NAMES = ("lateralReferencelength", "lateralReferenceLength", "referenceSpan", "wingSpan")


class DmlError(Exception):
    """A model outside the subset; the message names the element."""


def _numbers(text, where):
    try:
        return [float(x) for x in text.replace(",", " ").split()]
    except ValueError as e:
        raise DmlError(f"{where}: not a list of numbers ({e})") from None


def _math_is_alpha_total(math_el, alpha, beta):
    """True when the MathML is sqrt(alpha^2 + beta^2) written as power(plus(...), 0.5)."""

    def parse(el):
        tag = el.tag.split("}")[-1]
        if tag == "ci":
            return ("var", el.text.strip())
        if tag == "cn":
            return ("num", float(el.text))
        if tag == "apply":
            kids = list(el)
            op = kids[0].tag.split("}")[-1]
            return (op, [parse(k) for k in kids[1:]])
        if tag == "math":
            return parse(list(el)[0])
        return ("?", tag)

    def square_of(node, name):
        return node[0] == "power" and node[1][0] == ("var", name) and node[1][1] == ("num", 2.0)

    tree = parse(math_el)
    if tree[0] != "power" or len(tree[1]) != 2 or tree[1][1] != ("num", 0.5):
        return False
    inner = tree[1][0]
    if inner[0] != "plus" or len(inner[1]) != 2:
        return False
    a, b = inner[1]
    return (square_of(a, alpha) and square_of(b, beta)) or (square_of(a, beta) and square_of(b, alpha))


def _length_m(value, units, where):
    if units in ("m", "m2"):
        return value
    if units == "ft":
        return value * FT_M
    if units == "ft2":
        return value * FT_M * FT_M
    raise DmlError(f"{where}: unit '{units}' (m, m2, ft, ft2 are read)")


def convert(path, moment_reference=None, reference_length_m=None, reference_span_m=None):
    """The ``aero_model`` object (a dict) of the DAVE-ML file at ``path``."""
    root = ET.parse(path).getroot()
    variables = {}
    for v in root.findall("d:variableDef", NS):
        variables[v.get("varID")] = v

    def by_name(names):
        for v in variables.values():
            if v.get("name") in names and v.get("initialValue") is not None:
                return v
        return None

    # Which variable IDs are the inputs alpha, beta, alphaT, Mach.
    inputs = {}
    for vid, v in variables.items():
        name = v.get("name")
        if name in ("angleOfAttack",):
            inputs[vid] = "alpha_deg"
        elif name in ("angleOfSideslip",):
            inputs[vid] = "beta_deg"
        elif name in ("mach", "machNumber"):
            inputs[vid] = "mach"
        if vid in inputs and inputs[vid] != "mach" and v.get("units") != "deg":
            raise DmlError(f"variableDef {vid}: units '{v.get('units')}' (angles are read in deg)")
    alpha = next((k for k, x in inputs.items() if x == "alpha_deg"), None)
    beta = next((k for k, x in inputs.items() if x == "beta_deg"), None)
    for vid, v in variables.items():
        calc = v.find("d:calculation", NS)
        if calc is None:
            continue
        math_el = calc.find("m:math", NS)
        if alpha and beta and math_el is not None and _math_is_alpha_total(math_el, alpha, beta):
            inputs[vid] = "alpha_total_deg"

    breakpoints = {
        b.get("bpID"): _numbers(b.find("d:bpVals", NS).text, f"breakpointDef {b.get('bpID')}")
        for b in root.findall(".//d:breakpointDef", NS)
    }

    # Tables by output variable.
    tables = {}
    for f in root.findall("d:function", NS):
        fname = f.get("name")
        dep = f.find("d:dependentVarRef", NS).get("varID")
        indep = f.findall("d:independentVarRef", NS)
        for ref in indep:
            if ref.get("varID") not in inputs:
                raise DmlError(f"function {fname}: input '{ref.get('varID')}' is not alpha, beta, alphaT or Mach")
            if ref.get("extrapolate", "neither") != "neither":
                raise DmlError(
                    f"function {fname}: extrapolate='{ref.get('extrapolate')}' (only 'neither', clamping, is read)"
                )
            interp = ref.get("interpolate", "linear")
            if interp != "linear":
                raise DmlError(f"function {fname}: interpolate='{interp}' (only linear is read)")
        gt = f.find(".//d:griddedTableDef", NS)
        if gt is None:
            raise DmlError(f"function {fname}: not a gridded table")
        bps = [breakpoints[r.get("bpID")] for r in gt.findall("d:breakpointRefs/d:bpRef", NS)]
        if len(bps) != len(indep):
            raise DmlError(f"function {fname}: {len(bps)} breakpoint sets for {len(indep)} inputs")
        data = _numbers(gt.find("d:dataTable", NS).text, f"function {fname} dataTable")
        names = [inputs[r.get("varID")] for r in indep]
        if len(bps) == 1:
            if len(data) != len(bps[0]):
                raise DmlError(f"function {fname}: {len(data)} values for {len(bps[0])} breakpoints")
            tables[dep] = {"table1": {"input": names[0], "breakpoints": bps[0], "values": data}}
        elif len(bps) == 2:
            n0, n1 = len(bps[0]), len(bps[1])
            if len(data) != n0 * n1:
                raise DmlError(f"function {fname}: {len(data)} values for {n0} x {n1} breakpoints")
            rows = [data[i * n1 : (i + 1) * n1] for i in range(n0)]
            tables[dep] = {"table2": {"inputs": names, "breakpoints": bps, "values": rows}}
        else:
            raise DmlError(f"function {fname}: {len(bps)} inputs (1 or 2 are read)")

    def coefficient(vid):
        if vid in tables:
            return tables[vid]
        v = variables[vid]
        if v.find("d:calculation", NS) is not None:
            raise DmlError(f"variableDef {vid}: a calculation (only alphaT's is read)")
        value = v.get("initialValue")
        if value is None:
            raise DmlError(f"variableDef {vid}: neither a table nor an initialValue")
        return {"constant": float(value)}

    forces, moments, body_xz, side = {}, {}, False, None
    for vid, v in variables.items():
        name = v.get("name")
        std = name if name in FORCE_NAMES or name in MOMENT_NAMES else None
        # The NESC files give the AIAA name either as name or as varID.
        if std is None and (vid in FORCE_NAMES or vid in MOMENT_NAMES):
            std = vid
        if std in FORCE_NAMES:
            axes, key = FORCE_NAMES[std]
            forces[key] = coefficient(vid)
            body_xz |= axes == "body"
            if key == "cy":
                side = std
        elif std in MOMENT_NAMES:
            moments[MOMENT_NAMES[std]] = coefficient(vid)
    if body_xz and ("cd" in forces or "cl" in forces):
        raise DmlError("outputs: both wind-axis (lift, drag) and body-axis (X, Z) force coefficients")
    if body_xz:
        force_block = {"body": forces}
    else:
        force_block = {"wind": dict(forces, **({"cy_axes": "body"} if side == "aeroBodyForceCoefficient_Y" else {}))}

    area = by_name(AREA_NAMES)
    if area is None:
        raise DmlError(f"variableDef: no reference area ({' or '.join(AREA_NAMES)})")
    s_ref = _length_m(float(area.get("initialValue")), area.get("units"), f"variableDef {area.get('varID')}")
    chord, span = by_name(CHORD_NAMES), by_name(SPAN_NAMES)
    if reference_length_m is None:
        # A body without a chord (the cannonball) gets the diameter of its reference area.
        reference_length_m = (
            _length_m(float(chord.get("initialValue")), chord.get("units"), f"variableDef {chord.get('varID')}")
            if chord is not None
            else math.sqrt(4.0 * s_ref / math.pi)
        )
    if reference_span_m is None:
        reference_span_m = (
            _length_m(float(span.get("initialValue")), span.get("units"), f"variableDef {span.get('varID')}")
            if span is not None
            else reference_length_m
        )
    refs = moment_reference or [(1, 0.0)]
    model = {
        "kind": "tables",
        "reference_area_m2": s_ref,
        "reference_length_m": reference_length_m,
        "reference_span_m": reference_span_m,
        "moment_reference": [{"from_stage": s, "x_from_nose_m": x} for s, x in refs],
        "forces": force_block,
        "moments": moments,
    }
    header = root.find("d:fileHeader", NS)
    return model, (header.get("name") if header is not None else path)


def _moment_reference(text):
    try:
        stage, x = text.split(":")
        return int(stage), float(x)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--moment-reference: '{text}' is not STAGE:X_FROM_NOSE_M") from None


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("model")
    p.add_argument("--base", help="vehicle JSON to put the model into")
    p.add_argument("--moment-reference", action="append", type=_moment_reference)
    p.add_argument("--reference-length-m", type=float)
    p.add_argument("--reference-span-m", type=float)
    p.add_argument("-o", "--output")
    a = p.parse_args(argv)
    try:
        model, name = convert(a.model, a.moment_reference, a.reference_length_m, a.reference_span_m)
    except (DmlError, ET.ParseError, OSError) as e:
        print(f"dml_to_vehicle: {a.model}: {e}", file=sys.stderr)
        return 2
    out = model
    if a.base:
        try:
            with open(a.base) as f:
                out = json.load(f)
        except (OSError, ValueError) as e:
            print(f"dml_to_vehicle: --base {a.base}: {e}", file=sys.stderr)
            return 2
        out["name"] = name
        out["aero_model"] = model
    text = json.dumps(out, indent=2) + "\n"
    if a.output:
        with open(a.output, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
