"""scripts/dml_to_vehicle.py converts the NESC DAVE-ML aerodynamic models into the vehicle's
table model (issue 17 item 6, the tables and constants): the converted values are the XML's
(read here independently, by regular expressions on the raw text), the units converted, the
total angle of attack recognised in the MathML, and a model outside the subset is refused
with exit 2 and the element's name. Skipped when the NESC models are absent."""

import json
import pathlib
import re
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = ROOT / ".." / "shared" / "reference" / "nesc" / "models"
SCRIPT = ROOT / "scripts" / "dml_to_vehicle.py"
FT_M = 0.3048

pytestmark = pytest.mark.skipif(not MODELS.is_dir(), reason=f"the NESC models folder {MODELS} is absent")


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True, timeout=60)


def convert(name, *args):
    p = run(MODELS / name, *args)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


def data_table(text, function_name):
    """The numbers of the dataTable of `function_name`, comments removed."""
    block = re.search(rf'<function name="{function_name}">(.*?)</function>', text, re.S).group(1)
    table = re.search(r"<dataTable>(.*?)</dataTable>", block, re.S).group(1)
    table = re.sub(r"<!--.*?-->", "", table, flags=re.S)
    return [float(x) for x in table.replace(",", " ").split()]


def test_cannonball_constant_drag_along_the_velocity():
    m = convert("cannonball_aero.dml")
    text = (MODELS / "cannonball_aero.dml").read_text()
    s_ft2 = float(re.search(r'varID="SWING" units="ft2" initialValue="([^"]+)"', text).group(1))
    assert m["reference_area_m2"] == pytest.approx(s_ft2 * FT_M**2, rel=1e-15)
    assert m["reference_area_m2"] == pytest.approx(0.1963495 * FT_M**2, rel=1e-15)
    # The diameter of the reference area: the 6-inch ball.
    assert m["reference_length_m"] == pytest.approx(0.5 * FT_M, rel=1e-6)
    wind = m["forces"]["wind"]
    assert wind["cd"] == {"constant": 0.1}
    assert wind["cl"] == {"constant": 0.0} and wind["cy"] == {"constant": 0.0}
    assert m["moments"] == {"cl": {"constant": 0.0}, "cm": {"constant": 0.0}, "cn": {"constant": 0.0}}
    assert m["moment_reference"] == [{"from_stage": 1, "x_from_nose_m": 0.0}]


def test_twostage_tables_are_the_xml_values():
    m = convert("twostage_aero.dml", "--moment-reference", "1:16.91879", "--moment-reference", "2:4.79798")
    text = (MODELS / "twostage_aero.dml").read_text()
    assert (m["reference_area_m2"], m["reference_length_m"], m["reference_span_m"]) == (7.0, 3.0, 3.0)
    wind = m["forces"]["wind"]
    cl, cd, cy = wind["cl"]["table1"], wind["cd"]["table1"], wind["cy"]["table1"]
    assert wind["cy_axes"] == "body"  # aeroBodyForceCoefficient_Y
    alpha = [-10.0, -8.0, -6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0, 8.0, 10.0]
    assert cl["input"] == "alpha_deg" and cl["breakpoints"] == alpha
    assert cl["values"] == data_table(text, "LiftCoefficient_fcn")
    assert cl["values"][0] == -1.6 and cl["values"][7] == 0.49
    # CD is indexed by alphaT, recognised in the MathML of totalAlpha.
    assert cd["input"] == "alpha_total_deg" and cd["values"] == data_table(text, "DragCoefficient_fcn")
    assert cd["values"][5] == 0.21
    assert cy["input"] == "beta_deg" and cy["values"] == data_table(text, "SideforceCoefficient_fcn")
    cm, cn = m["moments"]["cm"]["table1"], m["moments"]["cn"]["table1"]
    assert cm["breakpoints"] == [-20.0, 0.0, 20.0] and cm["values"] == [0.6, 0.0, -0.6]
    assert cn["input"] == "beta_deg" and cn["values"] == data_table(text, "YawingMomentCoefficient_fcn")
    assert m["moments"]["cl"] == {"constant": 0.0}
    assert m["moment_reference"] == [
        {"from_stage": 1, "x_from_nose_m": 16.91879},
        {"from_stage": 2, "x_from_nose_m": 4.79798},
    ]


def test_base_vehicle_gets_the_model(tmp_path):
    out = tmp_path / "vehicle.json"
    p = run(MODELS / "cannonball_aero.dml", "--base", ROOT / "resources" / "reference_vehicle.json", "-o", out)
    assert p.returncode == 0, p.stderr
    v = json.loads(out.read_text())
    base = json.loads((ROOT / "resources" / "reference_vehicle.json").read_text())
    assert v["aero_model"]["forces"]["wind"]["cd"] == {"constant": 0.1}
    assert v["name"] == "Example cannonball aerodynamic model"
    assert {k: x for k, x in v.items() if k not in ("aero_model", "name")} == {
        k: x for k, x in base.items() if k != "name"
    }


def test_a_model_outside_the_subset_is_refused(tmp_path):
    text = (MODELS / "twostage_aero.dml").read_text()
    bad = tmp_path / "bad.dml"
    bad.write_text(text.replace('extrapolate="neither"', 'extrapolate="both"', 1))
    p = run(bad)
    assert p.returncode == 2 and "LiftCoefficient_fcn" in p.stderr and "extrapolate" in p.stderr, p.stderr
    bad.write_text(text.replace("-1.6, -1.0, -0.73", "-1.6, -1.0", 1))
    p = run(bad)
    assert p.returncode == 2 and "LiftCoefficient_fcn" in p.stderr and "10 values for 11" in p.stderr, p.stderr
    p = run(tmp_path / "missing.dml")
    assert p.returncode == 2 and "missing.dml" in p.stderr
