"""Vehicle files (data/vehicles/*.json) from Python through the C++ lumbricus::json reader and
writer: the paper's file is the preset exactly, files round-trip exactly, and every error is an
InvalidParameter naming the JSON path."""

import json
import os
from pathlib import Path

import pytest

import lumbricus as lb

VEHICLES = Path(os.environ.get("LUMBRICUS_VEHICLES",
                               Path(__file__).resolve().parents[2] / "data" / "vehicles"))

pytestmark = pytest.mark.skipif(not hasattr(lb.Vehicle, "from_json_file"),
                                reason="built without nlohmann-json (lumbricus::json)")


def same(a, b):
    # Nested dicts / lists of floats compared with ==: exact, and -0.0 == 0.0 only where the
    # C++ == would say so too.
    assert a == b


def test_fang2021_file_is_the_preset_exactly():
    v = lb.Vehicle.from_json_file(str(VEHICLES / "fang2021.json"))
    p = lb.presets.fang2021()
    same(v.to_dict(), p.to_dict())
    assert v.mass_matrix.tobytes() == p.mass_matrix.tobytes()
    run_file = lb.simulate(lb.Model("surge-yaw", v), [10, -5, 0, 0], 5.0, 0.01)
    run_preset = lb.simulate(lb.Model("surge-yaw", p), [10, -5, 0, 0], 5.0, 0.01)
    assert run_file.model_states.tobytes() == run_preset.model_states.tobytes()


def test_round_trip_text_and_file(tmp_path):
    v = lb.presets.fang2021().with_parameters({"X_uu": 4.5, "N_r|r|": 0.3, "Y_uv": 0.7},
                                              mass=6.25, lambda26=0.01)
    text = v.to_json("edited")
    doc = json.loads(text)
    assert doc["name"] == "edited" and doc["format"] == "lumbricus-vehicle"
    same(lb.Vehicle.from_json(text).to_dict(), v.to_dict())
    path = tmp_path / "edited.json"
    v.to_json_file(str(path), "edited")
    assert path.read_text() == text
    same(lb.Vehicle.from_json_file(str(path)).to_dict(), v.to_dict())


def test_a_file_with_another_thruster_count_is_refused():
    # The bound models are the four-propeller robot's; remus100.json has three thrusters.
    with pytest.raises(ValueError, match="thrusters: must hold 4 entries") as e:
        lb.Vehicle.from_json_file(str(VEHICLES / "remus100.json"))
    assert e.value.parameter.endswith("remus100.json: thrusters")


def edited(change):
    doc = json.loads((VEHICLES / "fang2021.json").read_text())
    change(doc)
    return json.dumps(doc)


@pytest.mark.parametrize("change,parameter,rule", [
    (lambda d: d["damping"].update({"Y_v|v|": -3.0}), "damping.Y_v|v|", "non-negative"),
    (lambda d: d["damping"].update({"X_uuu": 1.0}), "damping.X_uuu", ""),
    (lambda d: d["rigid_body"].pop("mass"), "rigid_body.mass", "is missing"),
    (lambda d: d["rigid_body"].update({"mass": "heavy"}), "rigid_body.mass", "must be a number"),
    (lambda d: d.update({"colour": "red"}), "colour", "is not a known key"),
    (lambda d: d["thrusters"][2].update({"direction": [0, 0, 0]}), "thrusters[2].direction",
     "non-zero"),
])
def test_errors_name_the_json_path(change, parameter, rule):
    with pytest.raises(ValueError, match=rule) as e:
        lb.Vehicle.from_json(edited(change))
    assert isinstance(e.value, lb.InvalidParameter)
    assert e.value.parameter == parameter, str(e.value)
    assert str(e.value).startswith(parameter + ":")


def test_file_errors(tmp_path):
    with pytest.raises(lb.InvalidParameter, match="is not valid JSON") as e:
        lb.Vehicle.from_json("{ not json")
    assert e.value.parameter == "(document)"
    with pytest.raises(lb.InvalidParameter, match="cannot open") as e:
        lb.Vehicle.from_json_file(str(tmp_path / "missing.json"))
    assert e.value.parameter == "vehicle file"
    bad = tmp_path / "bad.json"
    bad.write_text(edited(lambda d: d["damping"].update({"Y_v|v|": -3.0})))
    with pytest.raises(lb.InvalidParameter) as e:
        lb.Vehicle.from_json_file(str(bad))
    assert e.value.parameter == f"{bad}: damping.Y_v|v|"
    with pytest.raises(lb.InvalidParameter, match="cannot open"):
        lb.presets.fang2021().to_json_file(str(tmp_path / "no" / "such" / "dir.json"))
