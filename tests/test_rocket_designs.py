"""Rocket designs read from OpenRocket's .ork files and from TOML, checked against the files themselves.

The five example designs in ../shared/data/ork are OpenRocket's own; their XML is read here
independently (the standard library's parser on the trusted test data) to count components and
take OpenRocket's resolved "auto" radii, and their stored simulations give the figures the
README lists."""

from __future__ import annotations

import gzip
import io
import math
import re
import zipfile
from dataclasses import fields
from functools import lru_cache
from pathlib import Path
from xml.etree import ElementTree as ET

import pytest

from motionsim.core.errors import InputError
from motionsim.models.rocket.design import (
    KINDS, FinSet, InnerTube, Ring, Stage, design_path, read_ork, read_toml, write_toml,
)
from motionsim.models.rocket.design import ork_xml
from motionsim.models.rocket.design.toml_io import RING_KINDS, _kind_fields

ROOT = Path(__file__).resolve().parents[1]
#: the shared examples, copied into the tests (tests/data/ork/README.md)
ORK = Path(__file__).resolve().parent / "data" / "ork"
NAMES = ["A simple model rocket", "Clustered motors", "Dual parachute deployment", "Three stage low power rocket",
         "Tube fin rocket"]
DOCS = ROOT / "docs" / "rocket-design.md"

#: the README's table: (design, simulation number) -> (motor, apogee m, rod m)
README = {
    ("A simple model rocket", 1): ("Estes A8-3", 50.59, 1.0), ("A simple model rocket", 2): ("Estes B4-4", 135.07, 1.0),
    ("A simple model rocket", 3): ("Estes C6-3", 278.66, 1.0), ("A simple model rocket", 4): ("Estes C6-5", 316.58, 1.0),
    ("A simple model rocket", 5): ("Estes C6-7", 319.75, 1.0), ("Clustered motors", 1): ("Estes A8-3", 57.86, 1.0),
    ("Clustered motors", 2): ("Estes B4-4", 142.21, 1.0), ("Clustered motors", 3): ("Estes C6-3", 279.14, 1.0),
    ("Clustered motors", 4): ("Estes C6-5", 306.96, 1.0), ("Clustered motors", 5): ("Estes C6-7", 307.27, 1.0),
    ("Dual parachute deployment", 1): ("AeroTech H669N-P", 592.72, 3.048),
    ("Dual parachute deployment", 2): ("AeroTech H242T-P", 697.16, 3.048),
    ("Dual parachute deployment", 3): ("AeroTech J570W-P", 2223.85, 3.048),
    ("Dual parachute deployment", 4): ("AeroTech H999N-P", 897.47, 3.048),
    ("Dual parachute deployment", 5): ("AeroTech I1299N-P", 1158.66, 3.048),
    ("Dual parachute deployment", 6): ("AeroTech G64W-P", 226.19, 3.048),
    ("Three stage low power rocket", 1): ("Estes A8-5", 268.35, 1.0),
    ("Three stage low power rocket", 2): ("Estes C6-5", 479.48, 1.0),
    ("Three stage low power rocket", 3): ("Estes C6-7", 644.89, 1.0), ("Tube fin rocket", 1): ("Estes D12-7", 282.23, 1.0),
}

#: OpenRocket's element -> motionsim's kind
OR_KIND = {"nosecone": "nosecone", "bodytube": "bodytube", "transition": "transition", "trapezoidfinset": "finset",
           "ellipticalfinset": "finset", "freeformfinset": "finset", "tubefinset": "tubefinset",
           "launchlug": "launchlug", "railbutton": "railbutton", "podset": "podset", "innertube": "innertube",
           "centeringring": "ring", "bulkhead": "ring", "engineblock": "ring", "tubecoupler": "ring",
           "masscomponent": "masscomponent", "parachute": "parachute", "streamer": "streamer",
           "shockcord": "shockcord"}


def ork_path(name):
    return ORK / f"{name}.ork"


@lru_cache(maxsize=None)
def ork(name):
    return read_ork(ork_path(name))


@lru_cache(maxsize=None)
def xml_bytes(name) -> bytes:
    with zipfile.ZipFile(ork_path(name)) as zf:
        return zf.read("rocket.ork")


def xml_components(name):
    """(tag, name) of every component in the file's own order (depth first), and the <rocket> element."""
    root = ET.fromstring(xml_bytes(name))
    out = []

    def walk(el):
        for sub in el.findall("subcomponents"):
            for c in sub:
                if c.tag != "stage":
                    out.append((c.tag, c.findtext("name")))
                walk(c)
    walk(root.find("rocket"))
    return out, root


def with_xml(name, edit) -> bytes:
    """The design's XML with a text edit (for malformed and unsupported inputs)."""
    text = xml_bytes(name).decode("utf-8")
    new = edit(text)
    assert new != text
    return new.encode("utf-8")


# ---- the five designs -----------------------------------------------------------------------

@pytest.mark.parametrize("name", NAMES)
def test_every_component_is_mapped_in_order(name):
    want, _ = xml_components(name)
    got = [(c.kind, c.name) for c in ork(name).rocket.walk()]
    assert got == [(OR_KIND[t], n) for t, n in want]


@pytest.mark.parametrize("name", NAMES)
def test_auto_radii_resolve_to_openrockets(name):
    """Where OpenRocket wrote ``auto 0.0125`` it stored the radius it resolved; layout gives the same, or
    a warning names the element (the Dual deployment's upper tube: OpenRocket's order-dependent
    resolution left it at its 0.025 m default while both neighbours resolve to 0.028321 m)."""
    _, root = xml_components(name)
    o = ork(name)
    comps = list(o.rocket.walk())
    paths = {id(c): p for p, c in _paths(o)}
    els = [el for el in root.find("rocket").iter() if el.tag in OR_KIND]
    assert len(els) == len(comps)
    field_of = {"radius": ("outer_radius_m",), "aftradius": ("aft_radius_m",), "foreradius": ("fore_radius_m",),
                "packedradius": ("packed_radius_m",)}
    checked = 0
    for el, comp in zip(els, comps):
        for tag, (fname,) in field_of.items():
            t = el.findtext(tag)
            m = re.fullmatch(r"\s*auto\s+([-+0-9.eE]+)\s*", t or "")
            if m:
                checked += 1
                if getattr(comp, fname) == pytest.approx(float(m.group(1)), abs=1e-9):
                    continue
                where = f"{paths[id(comp)]}/{tag}: automatic radius taken as"
                assert any(w.startswith(where) for w in o.warnings), where
                assert name == "Dual parachute deployment" and where.startswith("rocket/Sustainer/Body tube[1]/")
    assert checked >= 1


def _paths(o):
    """(path in the file, component) for every component, as the reader names them."""
    out = []

    def walk(c, path):
        out.append((path, c))
        names = [k.name for k in c.children]
        seen = {}
        for k in c.children:
            seen[k.name] = seen.get(k.name, 0) + 1
            walk(k, f"{path}/{k.name}" + (f"[{seen[k.name]}]" if names.count(k.name) > 1 else ""))
    snames = [s.name for s in o.rocket.stages]
    sseen = {}
    for s in o.rocket.stages:
        sseen[s.name] = sseen.get(s.name, 0) + 1
        sp = f"rocket/{s.name}" + (f"[{sseen[s.name]}]" if snames.count(s.name) > 1 else "")
        names = [c.name for c in s.components]
        seen = {}
        for c in s.components:
            seen[c.name] = seen.get(c.name, 0) + 1
            walk(c, f"{sp}/{c.name}" + (f"[{seen[c.name]}]" if names.count(c.name) > 1 else ""))
    return out


def test_simple_rocket_dimensions():
    r = ork("A simple model rocket").rocket
    assert [s.name for s in r.stages] == ["Sustainer"]
    nose, tube = r.stages[0].components
    assert (nose.kind, nose.shape, nose.length_m, nose.aft_radius_m) == ("nosecone", "ogive", 0.1, 0.0125)
    assert nose.material.density == 1050.0 and nose.shoulder_capped
    assert (tube.length_m, tube.outer_radius_m, tube.thickness_m) == (0.3, 0.0125, 0.001)
    fins = [c for c in tube.children if isinstance(c, FinSet)]
    assert len(fins) == 1
    f = fins[0]
    assert (f.count, f.root_chord_m, f.tip_chord_m, f.span_m, f.sweep_m, f.thickness_m) == (3, 0.0508, 0.0508, 0.03,
                                                                                           0.0254, 0.002)
    assert f.cross_section == "rounded"
    assert f.x == pytest.approx(0.4 - 0.0508)
    mount = next(c for c in tube.children if isinstance(c, InnerTube))
    assert mount.motor_mount and mount.overhang_m == 0.003 and mount.x == pytest.approx(0.4 - 0.075 + 0.005)
    rings = [c for c in tube.children if isinstance(c, Ring)]
    assert [(g.outer_radius_m, g.inner_radius_m) for g in rings] == [(0.0115, 0.0095)] * 2
    block = mount.children[0]
    assert (block.ring, block.outer_radius_m) == ("engineblock", pytest.approx(0.009))
    assert block.inner_radius_m == pytest.approx(0.006)
    chute = next(c for c in tube.children if c.kind == "parachute")
    assert (chute.diameter_m, chute.cd, chute.cd_value, chute.line_count) == (0.3, None, 0.8, 6)
    assert chute.material.kind == "surface" and chute.line_material.kind == "line"


def test_clustered_motors():
    o = ork("Clustered motors")
    cl = next(c for c in o.rocket.walk() if c.name == "Clustered Inner Tube")
    assert (cl.cluster, cl.cluster_scale, cl.motor_mount) == ("4-ring", 1.1, True)
    assert any("4-ring" in w and "Clustered Inner Tube" in w for w in o.warnings)
    assert all(m.count == 4 and m.cluster == "4-ring" for s in o.simulations for m in s.motors)
    fins = next(c for c in o.rocket.walk() if c.kind == "finset")
    assert (fins.shape, fins.root_chord_m, fins.span_m, fins.count) == ("elliptical", 0.06, 0.06, 3)
    lugs = [c for c in o.rocket.walk() if c.kind == "launchlug"]
    assert len(lugs) == 2


def test_dual_deployment_overrides_buttons_tabs_and_recovery():
    o = ork("Dual parachute deployment")
    st = o.rocket.stages[0]
    assert st.override_mass_kg == pytest.approx(1.3607771088) and st.override_subcomponents
    tubes = [c for c in st.components if c.kind == "bodytube"]
    assert len(tubes) == 4 and all(t.outer_radius_m == pytest.approx(0.028321) for t in tubes)
    main = next(c for c in o.rocket.walk() if c.name.startswith("Elliptical 12-Gore"))
    assert main.override_mass_kg == pytest.approx(0.075126236215) and not main.override_subcomponents
    assert (main.deploy_event, main.deploy_altitude_m, main.cd) == ("altitude", 152.4, 1.5)
    btn = next(c for c in o.rocket.walk() if c.kind == "railbutton")
    assert (btn.count, btn.separation_m, btn.outer_diameter_m, btn.base_height_m, btn.flange_height_m) == (
        2, 0.381, 0.0097, 0.002, 0.002)
    fins = next(c for c in o.rocket.walk() if c.kind == "finset")
    assert (fins.tab_height_m, fins.tab_length_m, fins.tab_position_m) == (pytest.approx(0.008001),
                                                                         pytest.approx(0.1524), 0.0)
    kinds = [c.ring for c in o.rocket.walk() if isinstance(c, Ring)]
    assert kinds.count("tubecoupler") == 3 and kinds.count("bulkhead") == 2 and kinds.count("centeringring") == 3
    nose_coupler = o.rocket.stages[0].components[0].children[0]
    assert nose_coupler.inner_radius_m == pytest.approx(0.027305 - 0.001905)
    for s in o.simulations:
        assert [(r.event, r.altitude_m) for r in s.recovery] == [("altitude", 152.4), ("apogee", 200.0)]
        assert s.motors[0].delay_s is None and s.conditions.rod_length_m == 3.048


def test_three_stages_and_freeform_fins():
    o = ork("Three stage low power rocket")
    r = o.rocket
    assert [s.name for s in r.stages] == ["Sustainer", "Booster stage", "Booster stage"]
    assert [s.separation_event for s in r.stages[1:]] == ["upper_ignition", "upper_ignition"]
    ff = next(c for c in r.walk() if c.kind == "finset" and c.shape == "freeform")
    assert ff.points == [(0.0, 0.0), (0.025, 0.03), (0.10500949758429275, 0.04), (0.08, 0.0)]
    body = r.stages[1].components[0]
    assert ff.length_along == 0.08 and ff.x == pytest.approx(body.x + body.length_m - 0.08)
    s = o.simulation(3)
    assert [(m.name, m.stage) for m in s.motors] == [("Estes C6-7", 0), ("Estes C6-0", 1), ("Estes C6-0", 2)]
    assert [x.stage for x in s.separations] == [1, 2] and s.active_stages == [0, 1, 2]
    assert [b.name for b in s.branches] == ["Sustainer", "Booster stage", "Booster stage"]


def test_tube_fins():
    r = ork("Tube fin rocket").rocket
    tf = next(c for c in r.walk() if c.kind == "tubefinset")
    assert (tf.count, tf.length_m) == (6, pytest.approx(0.0762)) and tf.outer_radius_m == pytest.approx(0.0123952)
    body = r.stages[0].components[1]
    assert body.motor_mount and body.overhang_m == 0.00635


# ---- stored simulations ---------------------------------------------------------------------

@pytest.mark.parametrize("design, number", sorted(README))
def test_simulations_as_the_readme_lists(design, number):
    motor, apogee, rod = README[(design, number)]
    s = ork(design).simulation(number)
    assert s.number == number and s.motors[0].name == motor
    assert s.summary["maxaltitude"] == pytest.approx(apogee, abs=0.006)
    assert s.conditions.rod_length_m == rod
    alt = s.data["Altitude"]
    assert float(alt.max()) == pytest.approx(s.summary["maxaltitude"], abs=0.002)
    assert (s.conditions.wind_speed_mps, s.conditions.wind_turbulence, s.conditions.time_step_s) == (2.0, 0.1, 0.05)


def test_simple_rocket_simulation_5():
    o = ork("A simple model rocket")
    assert [s.name for s in o.simulations] == ["Simulation 1", "Simulation 2", "Simulation 3 - too short delay",
                                               "Simulation 4", "Simulation 5"]
    s = o.simulation("simulation 5")
    c = s.conditions
    assert (c.rod_length_m, c.rod_angle_deg, c.rod_direction_deg, c.launch_into_wind) == (1.0, 0.0, 90.0, True)
    assert (c.wind_speed_mps, c.wind_direction_deg, c.wind_turbulence) == (2.0, pytest.approx(90.0), 0.1)
    assert (c.site_altitude_m, c.latitude_deg, c.longitude_deg, c.isa, c.temperature_k) == (0.0, 45.0, 0.0, True, None)
    (m,) = s.motors
    assert (m.manufacturer, m.designation, m.delay_s, m.digest) == ("Estes", "C6", 7.0,
                                                                   "c8743ef3fa99e14a89885cbe0ead47b2")
    assert (m.mount, m.ignition_event, m.diameter_m) == ("rocket/Sustainer/Body tube/Inner Tube", "automatic", 0.018)
    assert [(r.name, r.event, r.delay_s) for r in s.recovery] == [("Parachute", "ejection", 0.0)]
    assert s.summary["maxaltitude"] == 319.75 and s.summary["optimumdelay"] == 5.995
    d = s.data
    assert len(d["Time"]) == len(d["Mass"]) > 100 and (d["Time"][1:] >= d["Time"][:-1]).all()
    assert d["Mass"][0] - d["Motor mass"][0] == pytest.approx(0.048, abs=0.0015)
    kinds = [e.kind for e in s.branches[0].events]
    assert kinds[:2] == ["launch", "ignition"] and "apogee" in kinds
    assert s.branches[0].events[1].source == "rocket/Sustainer/Body tube/Inner Tube"
    with pytest.raises(InputError) as e:
        o.simulation(9)
    assert e.value.field == "simulation" and "5: Simulation 5" in str(e.value)


# ---- file forms and malformed files ---------------------------------------------------------

def test_zip_plain_and_gzipped_xml_read_the_same():
    name = "Tube fin rocket"
    a = ork(name).rocket
    b = read_ork(xml_bytes(name), name="plain.ork").rocket
    c = read_ork(gzip.compress(xml_bytes(name)), name="gz.ork").rocket
    d = read_ork(xml_bytes(name).decode("utf-8")).rocket
    assert [x.to_dict() for x in a.external()] == [x.to_dict() for x in b.external()] == \
           [x.to_dict() for x in c.external()] == [x.to_dict() for x in d.external()]


def one_error(data, name="bad.ork") -> InputError:
    with pytest.raises(InputError) as e:
        read_ork(data, name=name)
    return e.value


def test_truncated_zip():
    data = ork_path("A simple model rocket").read_bytes()
    e = one_error(data[: len(data) // 2])
    assert e.field == "design" and "truncated" in str(e) and "bad.ork" in str(e)


def test_entity_bomb_is_refused_unexpanded():
    bomb = ('<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol">'
            + "".join(f'<!ENTITY lol{i} "{("&lol%s;" % (i - 1 if i > 1 else "")) * 10}">' for i in range(1, 10))
            + ']>\n<openrocket><rocket><name>&lol9;</name></rocket></openrocket>')
    e = one_error(bomb.encode())
    assert e.field == "design" and "DTD" in str(e)
    e = one_error(b'<?xml version="1.0"?><openrocket><!ENTITY x "y"></openrocket>')
    assert e.field == "design"


def test_gzip_of_garbage_and_bad_xml():
    e = one_error(b"\x1f\x8b\x08\x00" + bytes(range(256)) * 4)
    assert e.field == "design" and "gzip" in str(e)
    e = one_error(b"<openrocket><rocket><name>x</rocket>")
    assert e.field == "design" and "well-formed XML" in str(e) and "line 1" in str(e)
    e = one_error(b"<html><body/></html>")
    assert "OpenRocket document" in str(e)


def test_size_limit_checked_before_reading(monkeypatch):
    monkeypatch.setattr(ork_xml, "MAX_BYTES", 50_000)
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("rocket.ork", b"<openrocket>" + b" " * 200_000 + b"</openrocket>")
    assert len(buf.getvalue()) < 50_000
    e = one_error(buf.getvalue())
    assert e.field == "design" and "MB of XML" in str(e)


def test_missing_required_element_names_its_path():
    data = with_xml("A simple model rocket", lambda t: t.replace("<length>0.3</length>", "", 1))
    e = one_error(data)
    assert e.field == "rocket/Sustainer/Body tube/length"


def test_unsupported_settings_name_their_path():
    data = with_xml("A simple model rocket", lambda t: t.replace(
        "<thickness>0.001</thickness>\n            <radius>auto 0.0125</radius>",
        "<thickness>0.001</thickness>\n            <radius>auto 0.0125</radius><overridecd>0.5</overridecd>", 1))
    assert one_error(data).field == "rocket/Sustainer/Body tube/overridecd"
    data = with_xml("A simple model rocket", lambda t: t.replace(
        "<subcomponents>\n              <parachute>",
        "<subcomponents>\n              <parallelstage><name>Boosters</name></parallelstage>\n              <parachute>",
        1))
    e = one_error(data)
    assert e.field == "rocket/Sustainer/Body tube/Boosters" and "side boosters" in str(e)
    data = with_xml("A simple model rocket", lambda t: t.replace("<cant>0.0</cant>", "<cant>0.0</cant><wobble/>", 1))
    assert one_error(data).field == "rocket/Sustainer/Body tube/Trapezoidal fin set/wobble"


def test_looks_and_off_axis_parts_are_warnings():
    o = ork("A simple model rocket")
    assert "rocket/Sustainer/Body tube/decal: decal 'decals/BodyStripe.png' is not used (looks only)" in o.warnings
    assert any(w.startswith("rocket/Sustainer/Body tube/Shock cord/comment") for w in o.warnings)
    data = with_xml("A simple model rocket", lambda t: t.replace(
        "<mass>0.002</mass>", "<mass>0.002</mass>", 1).replace(
        "<radialposition>0.0</radialposition>", "<radialposition>0.004</radialposition>", 3))
    w = read_ork(data).warnings
    assert any("Wadding/radialposition" in x and "off the axis" in x for x in w)


def test_component_checks_say_where_in_the_file():
    data = with_xml("A simple model rocket", lambda t: t.replace("<height>0.03</height>", "<height>0.0</height>", 1))
    e = one_error(data)
    assert e.field == "Trapezoidal fin set.span_m" and "rocket/Sustainer/Body tube/Trapezoidal fin set" in str(e)


# ---- TOML -----------------------------------------------------------------------------------

SMALL = """
name = "Small"
[[stage]]
name = "Sustainer"
[[stage.part]]
kind = "nosecone"
length_m = 0.1
aft_radius_m = 0.0125
[[stage.part]]
kind = "bodytube"
name = "Body"
length_m = 0.3
[[stage.part.part]]
kind = "finset"
name = "Fins"
root_chord_m = 0.05
span_m = 0.04
"""


def toml_error(text) -> InputError:
    with pytest.raises(InputError) as e:
        read_toml(text)
    return e.value


def test_small_toml_reads():
    r = read_toml(SMALL)
    body = r.stages[0].components[1]
    assert body.outer_radius_m == 0.0125 and body.children[0].x == pytest.approx(0.4 - 0.05)


def test_toml_negative_length():
    e = toml_error(SMALL.replace("length_m = 0.3", "length_m = -0.3"))
    assert e.field == "Body.length_m" and e.value == -0.3 and "stage[1].part[2]" in str(e)


def test_toml_zero_fin_span():
    e = toml_error(SMALL.replace("span_m = 0.04", "span_m = 0.0"))
    assert e.field == "Fins.span_m" and "stage[1].part[2].part[1]" in str(e)


def test_toml_crossing_freeform_points():
    text = SMALL.replace("root_chord_m = 0.05\nspan_m = 0.04",
                         'shape = "freeform"\npoints_m = [[0.0, 0.0], [0.06, 0.04], [0.0, 0.04], [0.05, 0.0]]')
    e = toml_error(text)
    assert e.field == "Fins.points" and "cross" in str(e)


def test_toml_unknown_key_kind_and_type():
    e = toml_error(SMALL.replace("span_m = 0.04", "span_mm = 40"))
    assert e.field == "stage[1].part[2].part[1].span_mm" and "span_m" in e.accepted
    e = toml_error(SMALL.replace('kind = "finset"', 'kind = "wing"'))
    assert e.field == "stage[1].part[2].part[1].kind"
    e = toml_error(SMALL.replace('kind = "finset"', 'kind = "finset"\ncount = 3.0'))
    assert e.field == "stage[1].part[2].part[1].count"
    e = toml_error(SMALL.replace('kind = "bodytube"', 'kind = "finset"'))
    assert e.field == "stage[1].part[2].kind"
    e = toml_error(SMALL + "\n[[stage.part.part.part]]\nkind = \"nosecone\"\n")
    assert e.field == "stage[1].part[2].part[1].part[1].kind"
    e = toml_error(SMALL.replace("name = \"Small\"", "name = \"Small\"\ncolour = \"red\""))
    assert e.field == "colour"
    e = toml_error("name = ")
    assert e.field == "design" and "valid TOML" in str(e)


@pytest.mark.parametrize("name", NAMES)
def test_ork_saved_as_toml_reads_back_the_same(name):
    a = ork(name).rocket
    b = read_toml(write_toml(a))
    assert [s.name for s in b.stages] == [s.name for s in a.stages]
    for sa, sb in zip(a.stages, b.stages):
        for f in fields(Stage):
            if f.name != "components":
                assert getattr(sa, f.name) == getattr(sb, f.name)
    ca, cb = list(a.walk()), list(b.walk())
    assert len(ca) == len(cb)
    for x, y in zip(ca, cb):
        assert type(x) is type(y)
        for f in fields(x):
            if f.name != "children":
                assert getattr(x, f.name) == getattr(y, f.name), (x.name, f.name)


def test_shipped_simple_design_is_the_ork():
    a = read_toml(design_path("simple.toml"))
    b = ork("A simple model rocket").rocket
    ca, cb = list(a.walk()), list(b.walk())
    assert len(ca) == len(cb) == 11
    for x, y in zip(ca, cb):
        assert type(x) is type(y)
        for f in fields(x):
            va, vb = getattr(x, f.name), getattr(y, f.name)
            if f.name == "children":
                continue
            if f.name in ("material", "line_material"):
                assert (va.density, va.kind) == (vb.density, vb.kind), (x.name, f.name)
            elif isinstance(va, float):
                assert va == pytest.approx(vb, rel=1e-12, abs=1e-15), (x.name, f.name)
            else:
                assert va == vb, (x.name, f.name)


def test_shipped_boattail_design():
    r = read_toml(design_path("payload-boattail.toml"))
    kinds = {c.kind for c in r.walk()}
    assert {"nosecone", "bodytube", "transition", "finset", "railbutton", "ring", "innertube", "parachute",
            "shockcord", "masscomponent"} <= kinds
    tail = r.stages[0].components[-1]
    assert tail.kind == "transition" and tail.fore_radius_m == 0.01685
    fins = next(c for c in r.walk() if c.kind == "finset")
    assert fins.shape == "freeform" and fins.length_along == 0.075
    assert read_toml(write_toml(r)).stages[0].components[-1].aft_radius_m == 0.0135


def test_docs_list_every_kind_and_key():
    text = DOCS.read_text()
    for kind, cls in KINDS.items():
        assert f"`{kind}`" in text, kind
        for key in _kind_fields(cls):
            assert f"`{key}`" in text, (kind, key)
    for kind in RING_KINDS:
        assert f"`{kind}`" in text
    for f in fields(Stage):
        if f.name != "components":
            assert f"`{f.name}`" in text


def test_no_nan_or_inf_in_summaries():
    for name in NAMES:
        for s in ork(name).simulations:
            assert all(math.isfinite(v) for v in s.summary.values())


POD = """<podset><name>Pods</name><instancecount>2</instancecount>
<radiusoffset method="{method}">{off}</radiusoffset><angleoffset method="relative">0.0</angleoffset>
<axialoffset method="bottom">0.0</axialoffset><position type="bottom">0.0</position>
<subcomponents>
<nosecone><name>Pod nose</name><finish>normal</finish><material type="bulk" density="1050.0">Polystyrene</material>
<length>0.05</length><thickness>0.002</thickness><shape>conical</shape><aftradius>0.008</aftradius>
<aftshoulderradius>0.0</aftshoulderradius><aftshoulderlength>0.0</aftshoulderlength>
<aftshoulderthickness>0.0</aftshoulderthickness><aftshouldercapped>false</aftshouldercapped><isflipped>false</isflipped>
</nosecone>
<bodytube><name>Pod tube</name><finish>normal</finish><material type="bulk" density="680.0">Cardboard</material>
<length>0.1</length><thickness>0.0005</thickness><radius>auto 0.008</radius></bodytube>
</subcomponents></podset>
"""


@pytest.mark.parametrize("method, off, want", [("free", "0.05", 0.05), ("relative", "0.01", 0.0125 + 0.008 + 0.01),
                                               ("surface", "0.0", 0.0125 + 0.008)])
def test_pod_sets(method, off, want):
    data = with_xml("A simple model rocket", lambda t: t.replace(
        "<subcomponents>\n              <parachute>",
        "<subcomponents>\n" + POD.format(method=method, off=off) + "              <parachute>", 1))
    o = read_ork(data)
    pod = next(c for c in o.rocket.walk() if c.kind == "podset")
    assert (pod.count, pod.radial_offset_m) == (2, pytest.approx(want))
    nose, tube = pod.children
    assert tube.outer_radius_m == 0.008 and pod.x == pytest.approx(0.25) and tube.x == pytest.approx(0.30)
    back = read_toml(write_toml(o.rocket))
    assert next(c for c in back.walk() if c.kind == "podset").children[1].outer_radius_m == 0.008
