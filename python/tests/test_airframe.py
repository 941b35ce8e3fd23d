# Airframes from Python (FORMATS.md sections 9 and 12): cbm.read_airframe(path).response(hub_loads, rpm=)
# equals `cbm vibration`'s vibration.json; a dict (Airframe.to_dict(), edited) reads back as the file
# does; a flight.json document as a dict drives it; bad input is cbm.InputError with the CLI's message.
import copy

import pytest

import cbm
from conftest import SOURCE, cli_error, load_json, run_cli

AIRFRAMES = SOURCE / "examples" / "airframes"
SAMCEF = AIRFRAMES / "sa349_samcef.yaml"
CSV = AIRFRAMES / "sa349_hub_loads_3p.csv"


def test_response_equals_cli(tmp_path):
    run_cli("vibration", SAMCEF, "--hub-loads", CSV, "--rpm", 387, "--flight", "V3106", "-o", tmp_path)
    doc = load_json(tmp_path / "vibration.json")
    a = cbm.read_airframe(str(SAMCEF))
    assert a.name == "sa349_samcef" and a.modes == 20 and a.points == ["pilot_seat"]
    d = a.response(str(CSV), rpm=387, flight="V3106")
    assert d["points"] == doc["points"]
    assert d["modal_contributions"] == doc["modal_contributions"]
    assert d["modes"] == doc["modes"]
    assert d["harmonics"] == [3] and d["rpm"] == 387


def test_dict_round_trip_and_edit():
    a = cbm.read_airframe(SAMCEF)  # a pathlib.Path works too
    d = a.to_dict()
    same = cbm.read_airframe(d).response(str(CSV), rpm=387, flight="V3106")
    assert same == a.response(str(CSV), rpm=387, flight="V3106")
    # An edited copy: 9 % damping everywhere lowers the response near resonance.
    e = copy.deepcopy(d)
    e["damping"] = 0.09
    z = lambda r: r["points"]["pilot_seat"]["3"]["accel_g"]["z"]["amplitude"]
    assert z(cbm.read_airframe(e).response(str(CSV), rpm=387, flight="V3106")) < z(same)


def test_flight_document_as_dict(tmp_path):
    run_cli("flight", SOURCE / "examples" / "rotors" / "model_rotor_wind_tunnel.yaml", "-o", tmp_path)
    flight = load_json(tmp_path / "flight.json")
    a = cbm.read_airframe(str(AIRFRAMES / "sa349_s02.yaml"))
    from_dict = a.response(flight)
    from_file = a.response(str(tmp_path / "flight.json"))
    assert from_dict["points"] == from_file["points"]
    assert from_dict["harmonics"] == [flight["blades"], 2 * flight["blades"]]


def test_errors_are_the_cli_messages():
    a = cbm.read_airframe(str(SAMCEF))
    with pytest.raises(cbm.InputError) as e:
        a.response(str(CSV), flight="V3106")
    assert str(e.value) == cli_error("vibration", SAMCEF, "--hub-loads", CSV, "--flight", "V3106")
    assert "rpm: needed for a CSV" in str(e.value)
    bad = a.to_dict()
    bad["modes"][3]["gen_mass_kg"] = -1.0
    with pytest.raises(cbm.InputError, match=r"airframe dict: modes\[3\] \(mode 4\)\.gen_mass_kg: -1 kg is not positive"):
        cbm.read_airframe(bad)
    heavy = a.to_dict()
    heavy["rotor_mass_kg"] = 1000.0
    with pytest.raises(cbm.InputError, match="rotor_mass_kg: 1000 kg leaves the generalised mass matrix"):
        cbm.read_airframe(heavy)


def test_coupled_flight_equals_cli(tmp_path):
    # Rotor.flight(coupled=True) is `cbm flight --coupled`: the same flight.json and vibration.json.
    rotor = SOURCE / "examples" / "rotors" / "sa349_like.yaml"
    run_cli("flight", rotor, "--coupled", "-o", tmp_path)
    d = cbm.read_rotor(str(rotor)).flight(coupled=True)
    doc, vib = load_json(tmp_path / "flight.json"), load_json(tmp_path / "vibration.json")
    assert d["models"]["airframe"] == doc["models"]["airframe"]
    assert d["hub_loads"] == doc["hub_loads"]
    assert d["vibration"]["points"] == vib["points"]
    assert "vibration" not in cbm.read_rotor(str(rotor)).flight()
    with pytest.raises(cbm.InputError, match="coupled=True needs the rotor file's `airframe: FILE.yaml`"):
        cbm.read_rotor(str(SOURCE / "examples" / "rotors" / "model_rotor_wind_tunnel.yaml")).flight(coupled=True)
