"""OpenRocket's component tree mapped onto motionsim's design (:mod:`.components`).

Each OpenRocket element has a reader here that takes its settings into a component's fields and
leaves the rest to :meth:`.ork_xml.Fields.done` (a warning for looks and notes, an InputError
naming the element's path for anything that would change the flight).
"""

from __future__ import annotations

import re
from xml.etree import ElementTree as ET

from ....core.errors import InputError
from .components import (
    BodyTube, FinSet, InnerTube, LaunchLug, MassComponent, NoseCone, Parachute, PodSet, RailButton, Ring, Rocket,
    ShockCord, Stage, Streamer, Transition, TubeFinSet,
)
from .layout import aft_radius, fore_radius
from .ork_xml import DEPLOY, REQUIRED, SEPARATION, Fields, Reader, events

def _child_paths(parent_path, elements):
    """Each element's path: its name, with [n] where siblings share the name."""
    names = [(e.findtext("name") or e.tag).strip() or e.tag for e in elements]
    counts = {}
    out = []
    for n in names:
        counts[n] = counts.get(n, 0) + 1
    seen = {}
    for e, n in zip(elements, names):
        seen[n] = seen.get(n, 0) + 1
        out.append(f"{parent_path}/{n}" + (f"[{seen[n]}]" if counts[n] > 1 else ""))
    return out


def _common(f: Fields, default_from: str | None) -> dict:
    """Name, material, finish, placement and OpenRocket's overrides."""
    kw = {"name": f.text("name", "")}
    if f.has("material"):
        kw["material"] = f.material()
    if f.has("finish"):
        kw["finish"] = f.text("finish").lower()
    ax = f.node("axialoffset")
    pos = f.node("position")
    src = ax if ax is not None else pos
    if src is not None:
        how = (src.get("method") or src.get("type") or "top").lower()
        if how not in ("top", "middle", "bottom", "after", "absolute"):
            raise InputError(f"{f.path}/{src.tag}", how, "top, middle, bottom, after or absolute")
        kw["position_from"] = how
        kw["position"] = f.r.number((src.text or "0").strip(), f"{f.path}/{src.tag}")
    elif default_from is not None:
        kw["position_from"] = default_from
    _overrides(f, kw, f.path)
    return kw


def _overrides(f, kw: dict, path: str):
    """OpenRocket's mass and CG overrides of a component or a stage into ``kw``; a drag override is
    refused (each part's drag comes from its shape)."""
    m = f.num("overridemass", None)
    if m is not None:
        kw["override_mass_kg"] = m
        kw["override_subcomponents"] = f.flag("overridesubcomponentsmass", f.flag("overridesubcomponents", False))
    cg = f.num("overridecg", None)
    if cg is not None:
        kw["override_cg_m"] = cg
        f.must_be_false("overridesubcomponentscg", "a CG override standing for the subcomponents too")
    if f.has("overridecd"):
        raise InputError(f"{path}/overridecd", f.text("overridecd"),
                         "no drag override: motionsim computes each part's drag from its shape")
    f.used.update({"overridesubcomponentsmass", "overridesubcomponents", "overridesubcomponentscg",
                   "overridesubcomponentscd"})


def _thickness(f: Fields, tag="thickness", default=REQUIRED):
    t = f.text(tag, None if default is not REQUIRED else REQUIRED)
    if t is None:
        return default, False
    if t.lower() == "filled":
        return 0.0, True
    return f.r.number(t, f"{f.path}/{tag}"), False


def _off_axis(f: Fields):
    r = f.num("radialposition", 0.0)
    if abs(r) > 1e-9:
        f.r.warn(f"{f.path}/radialposition: placed {r:g} m off the axis; motionsim puts it on the axis "
                 "(its mass and axial position kept)")


def _one_instance(f: Fields, what):
    n = f.integer("instancecount", 1)
    f.num("instanceseparation", 0.0)
    if n != 1:
        raise InputError(f"{f.path}/instancecount", n, f"1: motionsim reads one {what} per component")


def _motor_mount(f: Fields, comp_kw: dict, stage_no: int):
    mm = f.node("motormount")
    if mm is not None:
        comp_kw["motor_mount"] = True
        ov = mm.findtext("overhang")
        comp_kw["overhang_m"] = f.r.number(ov.strip(), f"{f.path}/motormount/overhang") if ov else 0.0
    return mm


def _nosecone(f, stage_no):
    kw = _common(f, None)
    kw["length_m"] = f.num("length")
    kw["thickness_m"], kw["filled"] = _thickness(f)
    kw["shape"] = f.text("shape").lower()
    kw["shape_param"] = f.num("shapeparameter", 1.0)
    f.must_be_false("shapeclipped", "a clipped nose shape")
    f.must_be_false("isflipped", "a flipped nose cone (a tail cone)")
    kw["aft_radius_m"] = f.num("aftradius", None, auto="aft_radius_m")
    kw["shoulder_radius_m"] = f.num("aftshoulderradius", 0.0)
    kw["shoulder_length_m"] = f.num("aftshoulderlength", 0.0)
    kw["shoulder_thickness_m"] = f.num("aftshoulderthickness", 0.0)
    kw["shoulder_capped"] = f.flag("aftshouldercapped")
    kw.pop("position", None)
    kw.pop("position_from", None)
    return NoseCone(**kw)


def _transition(f, stage_no):
    kw = _common(f, None)
    kw["length_m"] = f.num("length")
    kw["thickness_m"], kw["filled"] = _thickness(f)
    kw["shape"] = f.text("shape").lower()
    kw["shape_param"] = f.num("shapeparameter", 1.0)
    f.must_be_false("shapeclipped", "a clipped transition shape")
    kw["fore_radius_m"] = f.num("foreradius", None, auto="fore_radius_m")
    kw["aft_radius_m"] = f.num("aftradius", None, auto="aft_radius_m")
    for end in ("fore", "aft"):
        kw[f"{end}_shoulder_radius_m"] = f.num(f"{end}shoulderradius", 0.0)
        kw[f"{end}_shoulder_length_m"] = f.num(f"{end}shoulderlength", 0.0)
        kw[f"{end}_shoulder_thickness_m"] = f.num(f"{end}shoulderthickness", 0.0)
        kw[f"{end}_shoulder_capped"] = f.flag(f"{end}shouldercapped")
    kw.pop("position", None)
    kw.pop("position_from", None)
    return Transition(**kw)


def _bodytube(f, stage_no):
    kw = _common(f, None)
    kw["length_m"] = f.num("length")
    thick, filled = _thickness(f)
    if filled:
        raise InputError(f"{f.path}/thickness", "filled", "a wall thickness: motionsim has no solid body tube")
    kw["thickness_m"] = thick
    tag = "radius" if f.has("radius") or not f.has("outerradius") else "outerradius"
    kw["outer_radius_m"] = f.num(tag, auto="outer_radius_m")
    mm = _motor_mount(f, kw, stage_no)
    kw.pop("position", None)
    kw.pop("position_from", None)
    return BodyTube(**kw), mm


def _fin_common(f: Fields, kw: dict):
    n = f.integer("instancecount", None)
    fc = f.integer("fincount", None)
    kw["count"] = n if n is not None else (fc if fc is not None else 3)
    kw["thickness_m"] = f.num("thickness")
    kw["cross_section"] = f.text("crosssection", "square").lower()
    kw["cant_deg"] = f.num("cant", 0.0)
    ro = f.node("radiusoffset")
    if ro is not None and abs(f.r.number((ro.text or "0").strip(), f"{f.path}/radiusoffset")) > 1e-9:
        raise InputError(f"{f.path}/radiusoffset", ro.text, "0: fins standing off the body are not represented")
    kw["fillet_radius_m"] = f.num("filletradius", 0.0)
    fm = f.node("filletmaterial")
    if fm is not None and kw["fillet_radius_m"] > 0:
        mat = f.r.material(fm, f"{f.path}/filletmaterial")
        own = kw.get("material")
        if own is None or abs(mat.density - own.density) > 1e-9:
            f.r.warn(f"{f.path}/filletmaterial: fillets of {mat.name} ({mat.density:g} {mat.unit}) are taken as the "
                     "fin's own material")


def _tab(f: Fields, kw: dict, root: float):
    h = f.num("tabheight", 0.0)
    ln = f.num("tablength", 0.0)
    kw["tab_height_m"], kw["tab_length_m"] = h, ln
    tps = f.el.findall("tabposition")
    f.used.add("tabposition")
    if not tps:
        return
    pick = {tp.get("relativeto", "").lower(): tp for tp in tps}
    for key in ("top", "middle", "bottom", "front", "center", "end"):
        if key in pick:
            tp = pick[key]
            break
    else:
        raise InputError(f"{f.path}/tabposition", tps[0].get("relativeto"), "relative to top, middle or bottom")
    off = f.r.number((tp.text or "0").strip(), f"{f.path}/tabposition")
    if key in ("top", "front"):
        kw["tab_position_m"] = off
    elif key in ("middle", "center"):
        kw["tab_position_m"] = (root - ln) / 2 + off
    else:
        kw["tab_position_m"] = root - ln + off


def _trapezoid(f, stage_no):
    kw = _common(f, "bottom")
    _fin_common(f, kw)
    kw.update(shape="trapezoidal", root_chord_m=f.num("rootchord"), tip_chord_m=f.num("tipchord"),
              span_m=f.num("height"), sweep_m=f.num("sweeplength"))
    if f.has("sweepangle") and not f.has("sweeplength"):
        raise InputError(f"{f.path}/sweepangle", f.text("sweepangle"), "a <sweeplength> (m)")
    _tab(f, kw, kw["root_chord_m"])
    return FinSet(**kw)


def _elliptical(f, stage_no):
    kw = _common(f, "bottom")
    _fin_common(f, kw)
    kw.update(shape="elliptical", root_chord_m=f.num("rootchord"), span_m=f.num("height"))
    _tab(f, kw, kw["root_chord_m"])
    return FinSet(**kw)


def _freeform(f, stage_no):
    kw = _common(f, "bottom")
    _fin_common(f, kw)
    fp = f.node("finpoints", required=True)
    pts = []
    for i, p in enumerate(fp.findall("point")):
        w = f"{f.path}/finpoints/point[{i + 1}]"
        pts.append((f.r.number(p.get("x"), w + "/@x"), f.r.number(p.get("y"), w + "/@y")))
    kw.update(shape="freeform", points=pts)
    root = pts[-1][0] - pts[0][0] if len(pts) >= 2 else 0.0
    _tab(f, kw, root)
    return FinSet(**kw)


def _tubefins(f, stage_no):
    kw = _common(f, "bottom")
    n = f.integer("instancecount", None)
    fc = f.integer("fincount", None)
    kw["count"] = n if n is not None else (fc if fc is not None else 6)
    kw["length_m"] = f.num("length")
    kw["thickness_m"] = f.num("thickness")
    tag = "radius" if f.has("radius") or not f.has("outerradius") else "outerradius"
    kw["outer_radius_m"] = f.num(tag, None, auto="outer_radius_m")
    f.used.add("radiusoffset")   # tube fins always touch the body
    return TubeFinSet(**kw)


def _launchlug(f, stage_no):
    kw = _common(f, "middle")
    kw["outer_radius_m"] = f.num("radius")
    kw["length_m"] = f.num("length")
    kw["thickness_m"] = f.num("thickness")
    kw["count"] = f.integer("instancecount", 1)
    kw["separation_m"] = f.num("instanceseparation", 0.0)
    return LaunchLug(**kw)


def _railbutton(f, stage_no):
    kw = _common(f, "middle")
    kw["outer_diameter_m"] = f.num("outerdiameter")
    kw["inner_diameter_m"] = f.num("innerdiameter", 0.0)
    kw["height_m"] = f.num("height")
    kw["base_height_m"] = f.num("baseheight", 0.0)
    kw["flange_height_m"] = f.num("flangeheight", 0.0)
    kw["screw_height_m"] = f.num("screwheight", 0.0)
    kw["count"] = f.integer("instancecount", 1)
    kw["separation_m"] = f.num("instanceseparation", 0.0)
    return RailButton(**kw)


def _innertube(f, stage_no):
    kw = _common(f, "bottom")
    kw["length_m"] = f.num("length")
    kw["outer_radius_m"] = f.num("outerradius")
    kw["thickness_m"] = f.num("thickness")
    _off_axis(f)
    cl = f.text("clusterconfiguration", "single").lower()
    kw["cluster"] = cl
    kw["cluster_scale"] = f.num("clusterscale", 1.0)
    kw["cluster_rotation_deg"] = f.num("clusterrotation", 0.0)
    if cl != "single":
        f.r.warn(f"{f.path}/clusterconfiguration: a {cl} cluster of {cluster_count(cl)} tubes (a motor in each, "
                 "on its ring; the pattern's turn about the axis does not change an axisymmetric flight)")
    mm = _motor_mount(f, kw, stage_no)
    return InnerTube(**kw), mm


def cluster_count(cl: str) -> int:
    if (cl or "").strip().lower() == "double":
        return 2
    m = re.match(r"\s*(\d+)", cl or "")
    return int(m.group(1)) if m else 1


def _ring(kind):
    def read(f, stage_no):
        kw = _common(f, "top")
        _one_instance(f, kind.replace("centeringring", "centering ring").replace("tubecoupler", "tube coupler")
                      .replace("engineblock", "engine block"))
        _off_axis(f)
        kw["ring"] = kind
        kw["length_m"] = f.num("length")
        kw["outer_radius_m"] = f.num("outerradius", None, auto="outer_radius_m")
        if kind == "centeringring":
            kw["inner_radius_m"] = f.num("innerradius", None, auto="inner_radius_m")
        elif kind == "bulkhead":
            kw["inner_radius_m"] = 0.0
        else:
            kw["thickness_m"] = f.num("thickness")
        return Ring(**kw)
    return read


def _packed(f, kw):
    kw["packed_length_m"] = f.auto_value("packedlength", 0.0)
    kw["packed_radius_m"] = f.auto_value("packedradius", 0.0)
    _off_axis(f)


def _masscomponent(f, stage_no):
    kw = _common(f, "top")
    kw["mass_kg"] = f.num("mass")
    kw["length_m"] = f.auto_value("packedlength", 0.0)
    kw["radius_m"] = f.auto_value("packedradius", 0.0)
    _off_axis(f)
    return MassComponent(**kw)


def _recovery_common(f, kw):
    _packed(f, kw)
    kw["cd"] = f.num("cd", None, auto="cd")
    ev = f.text("deployevent", "ejection")
    kw["deploy_event"] = events(ev, DEPLOY, "deployment event", f"{f.path}/deployevent")
    if kw["deploy_event"] == "current_stage_separation":
        raise InputError(f"{f.path}/deployevent", ev, "ejection, apogee, altitude, launch, never or "
                         "lowerstageseparation (motionsim has no current-stage-separation deployment)")
    kw["deploy_altitude_m"] = f.num("deployaltitude", 200.0)
    kw["deploy_delay_s"] = f.num("deploydelay", 0.0)
    f.used.add("deploymentconfiguration")


def _parachute(f, stage_no):
    kw = _common(f, "top")
    _recovery_common(f, kw)
    kw["diameter_m"] = f.num("diameter")
    kw["line_count"] = f.integer("linecount", 6)
    kw["line_length_m"] = f.num("linelength", 0.0)
    if f.has("linematerial"):
        kw["line_material"] = f.material("linematerial")
    return Parachute(**kw)


def _streamer(f, stage_no):
    kw = _common(f, "top")
    _recovery_common(f, kw)
    kw["strip_length_m"] = f.num("striplength")
    kw["strip_width_m"] = f.num("stripwidth")
    return Streamer(**kw)


def _shockcord(f, stage_no):
    kw = _common(f, "top")
    _packed(f, kw)
    kw["cord_length_m"] = f.num("cordlength")
    return ShockCord(**kw)


def _podset(f, stage_no):
    kw = _common(f, "top")
    kw["count"] = f.integer("instancecount", 2)
    ro = f.node("radiusoffset")
    method = (ro.get("method") if ro is not None else "free") or "free"
    off = f.r.number((ro.text or "0").strip(), f"{f.path}/radiusoffset") if ro is not None else 0.0
    if method not in ("free", "relative", "surface", "coaxial"):
        raise InputError(f"{f.path}/radiusoffset", method, "free, relative or surface")
    if method == "coaxial":
        raise InputError(f"{f.path}/radiusoffset", method, "pods off the axis (free, relative or surface)")
    # relative and surface offsets are measured from the body's surface: resolved after layout
    kw["radial_offset_m"] = off if (method == "free" and off > 0) else 1.0
    pod = PodSet(**kw)
    return pod, (method, off)


_INNER = {
    "trapezoidfinset": _trapezoid, "ellipticalfinset": _elliptical, "freeformfinset": _freeform,
    "tubefinset": _tubefins, "launchlug": _launchlug, "railbutton": _railbutton, "innertube": _innertube,
    "centeringring": _ring("centeringring"), "bulkhead": _ring("bulkhead"), "engineblock": _ring("engineblock"),
    "tubecoupler": _ring("tubecoupler"), "masscomponent": _masscomponent, "parachute": _parachute,
    "streamer": _streamer, "shockcord": _shockcord, "podset": _podset,
}
_EXTERNAL = {"nosecone": _nosecone, "bodytube": _bodytube, "transition": _transition}
_UNSUPPORTED = {"parallelstage": "side boosters (a parallel stage)", "boosterset": "side boosters (a booster set)",
                "stage": "a stage inside a component"}


def _read_component(el, path, r: Reader, stage_no: int, external_ok: bool, inner_ok: bool):
    tag = el.tag
    f = Fields(el, path, r)
    known = ", ".join((list(_EXTERNAL) if external_ok else []) + (list(_INNER) if inner_ok else []))
    if tag in _UNSUPPORTED:
        raise InputError(path, tag, f"a part motionsim can represent (it has no {_UNSUPPORTED[tag]})")
    if tag in _EXTERNAL and external_ok:
        reader = _EXTERNAL[tag]
    elif tag in _INNER and inner_ok:
        reader = _INNER[tag]
    else:
        raise InputError(path, tag, f"a part motionsim can represent here ({known})")
    extra = None
    mm = None
    try:
        out = reader(f, stage_no)
    except InputError as e:
        if e.where or e.field.startswith(path):
            raise
        # a component's own check names the component's field: say where it sits in the file
        raise InputError(e.field, e.value, e.accepted, where=path) from None
    if isinstance(out, tuple):
        comp, extra = out
    else:
        comp = out
    if tag in ("bodytube", "innertube"):
        mm = extra
        if mm is not None:
            r.mounts.append((path, stage_no, comp, mm))
    if tag in ("parachute", "streamer"):
        r.recovery.append((path, comp, el))
    for t, fname, stored in f.autos:
        r.autos.append((f"{path}/{t}", comp, fname, stored))
    comp_id = el.findtext("id")
    if comp_id:
        r.ids[comp_id.strip()] = path
    subs = el.find("subcomponents")
    if subs is not None:
        kids = list(subs)
        for kel, kpath in zip(kids, _child_paths(path, kids)):
            if tag == "podset":
                kid = _read_component(kel, kpath, r, stage_no, external_ok=True, inner_ok=False)
            else:
                kid = _read_component(kel, kpath, r, stage_no, external_ok=False, inner_ok=True)
            comp.children.append(kid)
    if tag == "podset":
        r.pods.append((comp, extra[0], extra[1]))
        if not comp.children:
            raise InputError(path, "empty", "a pod set holding at least one body component")
    f.done()
    return comp


def _read_stage(el, path, number, r: Reader) -> Stage:
    f = Fields(el, path, r)
    kw = {"name": f.text("name", f"Stage {number + 1}")}
    _overrides(f, kw, path)
    f.used.add("separationconfiguration")
    if f.has("separationevent"):
        kw["separation_event"] = events(f.text("separationevent"), SEPARATION, "separation event",
                                         f"{path}/separationevent")
    kw["separation_delay_s"] = f.num("separationdelay", 0.0)
    kw["separation_altitude_m"] = f.num("separationaltitude", 200.0)
    f.used.update({"axialoffset", "position"})
    try:
        stage = Stage(**kw)
    except InputError as e:
        raise InputError(e.field, e.value, e.accepted, where=path) from None
    subs = el.find("subcomponents")
    kids = list(subs) if subs is not None else []
    for kel, kpath in zip(kids, _child_paths(path, kids)):
        stage.components.append(_read_component(kel, kpath, r, number, external_ok=True, inner_ok=False))
    if not stage.components:
        raise InputError(path, "empty", "a stage with at least one nose cone, body tube or transition")
    sid = el.findtext("id")
    if sid:
        r.ids[sid.strip()] = path
    r.stages.append((path, number, stage, el))
    f.done()
    return stage


def read_rocket(rel: ET.Element, r: Reader) -> tuple[Rocket, dict]:
    path = "rocket"
    f = Fields(rel, path, r)
    rocket = Rocket(name=f.text("name", "rocket"), source=r.label)
    for t in ("designer", "designtype", "revision"):
        v = f.text(t, None)
        if v:
            rocket.notes.append(f"{t}: {v}")
    ref = f.text("referencetype", "maximum").lower()
    if ref != "maximum":
        f.text("customreference", None)
        r.warn(f"{path}/referencetype: reference {ref!r}; motionsim takes the largest body diameter (coefficients "
               "scale, the flight does not change)")
    configs = {}
    for mc in rel.findall("motorconfiguration"):
        cid = mc.get("configid", "")
        configs[cid] = {"name": (mc.findtext("name") or "").strip(), "default": mc.get("default") == "true",
                        "stages": [int(s.get("number", "0")) for s in mc.findall("stage")
                                   if s.get("active", "true") == "true"]}
    f.used.update({"motorconfiguration", "flightconfiguration", "axialoffset", "position"})
    rid = rel.findtext("id")
    if rid:
        r.ids[rid.strip()] = path
    subs = rel.find("subcomponents")
    kids = list(subs) if subs is not None else []
    if not kids:
        raise InputError(f"{path}/subcomponents", None, "a rocket with at least one stage")
    for n, (kel, kpath) in enumerate(zip(kids, _child_paths(path, kids))):
        if kel.tag != "stage":
            raise InputError(kpath, kel.tag, "a stage (the rocket holds stages)")
        rocket.stages.append(_read_stage(kel, kpath, n, r))
    f.done()
    return rocket, configs


def resolve_pods(r: Reader):
    """Pod offsets given from the body's surface, now that the radii are known."""
    for pod, method, off in r.pods:
        if method == "free":
            if off <= 0:
                raise InputError(f"{pod.name}.radial_offset_m", off, "a pod axis > 0 m from the body's axis")
            continue
        body = _pod_parent_radius(pod, r)
        own = max(max(fore_radius(c) or 0.0, aft_radius(c) or 0.0) for c in pod.children)
        pod.radial_offset_m = body + own + (off if method == "relative" else 0.0)


def check_autos(r: Reader):
    """Where OpenRocket stored the value it gave an automatic radius, say so if layout differs (its own
    resolution depends on the order it asks the parts in, and falls back to 0.025 m when they loop)."""
    for where, comp, fname, stored in r.autos:
        got = getattr(comp, fname)
        if got is not None and abs(got - stored) > 1e-6:
            r.warn(f"{where}: automatic radius taken as {got:g} m from the neighbouring parts; the file stored "
                   f"{stored:g} m (OpenRocket's value when it saved)")


def _pod_parent_radius(pod, r):
    for c in r.rocket_ref.walk():
        if pod in c.children:
            return aft_radius(c) or 0.0
    return 0.0
