// The rocket page's design box: an uploaded .ork or TOML (or a shipped example) drawn from its parts,
// its stored simulations filling the form, and after a run the drag coefficient by Mach number.
// The server reads the file and computes every shape, CG, CP and Cd drawn here (web/designs.py).
"use strict";
(function () {
  if ((location.pathname.split("/").filter(Boolean).pop() || "") !== "rocket") return;
  const $ = id => document.getElementById(id);
  const SVG = (() => { const d = document.createElement("div"); d.innerHTML = "<svg></svg>"; return d.firstChild.namespaceURI; })();   // the parser's SVG namespace
  let form = null, current = null;

  const fileInput = ms.el("input", { type: "file", id: "design-file", accept: ".ork,.toml" });
  const example = ms.el("select", { id: "design-example" }, ms.el("option", { value: "", text: "(none: the fields below)" }));
  const sims = ms.el("select", { id: "design-sim", disabled: true }, ms.el("option", { value: "", text: "(none)" }));
  const info = ms.el("div", { id: "design-info", class: "muted" });
  const stored = ms.el("div", { id: "design-stored" });
  const warnings = ms.el("details", { id: "design-warnings", class: "terms hidden" });
  const error = ms.el("div", { class: "error", id: "design-error" });
  const box = ms.el("div", { class: "design-box", id: "design-box" },
    ms.el("h2", { text: "Design" }),
    ms.el("div", { class: "row" }, ms.el("label", {}, "File (.ork, .toml) ", fileInput)),
    ms.el("div", { class: "row" }, ms.el("label", {}, "Example ", example)),
    ms.el("div", { class: "row" }, ms.el("label", {}, "Stored simulation ", sims)),
    info, stored, warnings, error);
  const view = document.createElementNS(SVG, "svg");
  view.id = "design-view"; view.setAttribute("class", "rocket-view");
  const marks = ms.el("p", { id: "design-marks", class: "muted" });
  const viewBox = ms.el("div", { id: "design-picture", class: "hidden" }, ms.el("h2", { text: "Rocket" }), view, marks);
  const cdBox = ms.el("div", { id: "design-cd", class: "hidden" }, ms.el("h2", { text: "Drag coefficient by Mach number" }),
    ms.el("div", { class: "plot", id: "cd-plot" }));

  function place() {
    if (!box.isConnected) $("form").before(box);
    if (!viewBox.isConnected) $("anim").before(viewBox);
    if (!cdBox.isConnected) $("plot").after(cdBox);
  }
  // the design and simulation fields are set by this box (a key, never a path), so they are not typed
  function adopt(f) {
    form = f;
    place();
    for (const n of ["design", "simulation"]) {
      const row = form.querySelector(`label[data-field="${n}"]`);
      if (row) row.classList.add("hidden");
    }
    if (form.elements.design) form.elements.design.value = current ? current.design : "";
  }
  document.addEventListener("ms:form", e => adopt(e.detail.form));
  document.addEventListener("ms:run", e => ran(e.detail));

  async function load(promise) {
    error.textContent = "";
    try { show(await promise); } catch (e) { error.textContent = e.message; }
  }
  fileInput.addEventListener("change", () => {
    const f = fileInput.files[0];
    if (!f) return;
    example.value = "";
    load(ms.api(`/api/rocket/design?filename=${encodeURIComponent(f.name)}`, undefined,
      { method: "POST", headers: { "content-type": "application/octet-stream" }, body: f }));
  });
  example.addEventListener("change", () => {
    fileInput.value = "";
    if (example.value) load(ms.api(`/api/rocket/designs/${encodeURIComponent(example.value)}`));
    else show(null);
  });
  sims.addEventListener("change", () => {
    const s = current && current.simulations.find(x => String(x.number) === sims.value);
    if (!s) { stored.innerHTML = ""; return; }
    const values = Object.assign({}, s.values);
    if (values.motor !== undefined) {
      values.motor = s.motor_choice || values.motor;
      const sel = form.elements.motor;   // a motor the page does not offer yet: shown, and the server says so
      if (sel && sel.tagName === "SELECT" && ![...sel.options].some(o => o.value === values.motor))
        sel.append(ms.el("option", { value: values.motor, text: values.motor }));
    }
    ms.setForm(form, values);
    storedFigures(s);
    if (s.motor_choice) load(ms.api(`/api/rocket/designs/${encodeURIComponent(current.design)}?motor=${encodeURIComponent(s.motor_choice)}`)
      .then(d => Object.assign(d, { keepSim: sims.value })));
  });

  function show(d) {
    const keep = d && d.keepSim;
    current = d;
    if (form && form.elements.design) form.elements.design.value = d ? d.design : "";
    if (!keep) {
      sims.innerHTML = ""; stored.innerHTML = "";
      sims.append(ms.el("option", { value: "", text: d && d.simulations.length ? "(choose one)" : "(none)" }));
      for (const s of d ? d.simulations : []) sims.append(ms.el("option", { value: String(s.number), text: `${s.number}: ${s.name}` }));
      sims.disabled = !d || !d.simulations.length;
    }
    warnings.innerHTML = "";
    warnings.classList.toggle("hidden", !d || !d.warnings.length);
    if (d && d.warnings.length) {
      warnings.append(ms.el("summary", { text: `Warnings (${d.warnings.length})` }),
        ms.el("ul", {}, ...d.warnings.map(w => ms.el("li", { text: w }))));
    }
    viewBox.classList.toggle("hidden", !d);
    if (!d) { info.textContent = ""; view.innerHTML = ""; cdBox.classList.add("hidden"); return; }
    info.textContent = `${d.name}: ${ms.fmt(d.view.length_m, 3)} m long, motor ${d.motor}`;
    draw(d.view, d.stability, d.labels, "at launch");
  }

  function storedFigures(s) {
    stored.innerHTML = "";
    const words = current.labels || {};
    const t = ms.el("table", { class: "data", id: "design-stored-table" },
      ms.el("tr", {}, ms.el("th", { text: "OpenRocket's stored flight" }), ms.el("th", { text: s.name })));
    for (const [k, v] of Object.entries(s.stored)) t.append(ms.el("tr", { "data-key": k }, ms.el("td", { text: ms.label(k, words) }), ms.el("td", { text: ms.fmt(v) })));
    stored.append(t);
  }

  // the side view to scale (x aft from the nose tip, y up): the server's polygons, CG and CP marked
  function draw(v, fig, words, when) {
    view.innerHTML = "";
    let x0 = 0, x1 = v.length_m, y0 = -v.radius_m, y1 = v.radius_m;
    for (const s of v.shapes) for (const [x, y] of s.points) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
    const pad = 0.04 * (x1 - x0), r = Math.max(v.radius_m * 0.5, 0.01 * (x1 - x0));
    y0 = Math.min(y0, -2 * r); y1 = Math.max(y1, 2 * r);
    view.setAttribute("viewBox", `${x0 - pad} ${-y1 - pad} ${x1 - x0 + 2 * pad} ${y1 - y0 + 2 * pad}`);
    const add = (tag, attrs) => { const e = document.createElementNS(SVG, tag); for (const [k, a] of Object.entries(attrs)) e.setAttribute(k, a); view.append(e); return e; };
    const order = [...v.shapes].sort((a, b) => (a.inner === b.inner ? 0 : a.inner ? 1 : -1));
    for (const s of order) {
      const motor = s.kind === "motor";
      add("polygon", { points: s.points.map(([x, y]) => `${x},${-y}`).join(" "), class: `part ${s.inner ? "inner" : "outer"} ${s.kind}`,
        fill: s.inner ? (motor ? "rgba(240,180,41,.18)" : "none") : "#21262d", stroke: motor ? "#f0b429" : s.inner ? "#8b949e" : "#e6edf3",
        "stroke-width": 1.2, "vector-effect": "non-scaling-stroke", "stroke-dasharray": s.inner && !motor ? "3 2" : "none", "data-name": s.name });
    }
    const cg = fig.cg_m, cp = fig.cp_m;
    if (Number.isFinite(cg)) {   // OpenRocket's CG mark: a blue circle with a cross, two quarters filled
      const g = { stroke: "#58a6ff", "stroke-width": 1.6, "vector-effect": "non-scaling-stroke" };
      add("circle", Object.assign({ cx: cg, cy: 0, r, fill: "#0d1117", class: "cg" }, g));
      add("path", { d: `M${cg},0 L${cg + r},0 A${r},${r} 0 0 0 ${cg},${-r} Z M${cg},0 L${cg - r},0 A${r},${r} 0 0 0 ${cg},${r} Z`, fill: "#58a6ff" });
      add("path", Object.assign({ d: `M${cg - r},0 L${cg + r},0 M${cg},${-r} L${cg},${r}`, fill: "none" }, g));
    }
    if (Number.isFinite(cp)) {   // and its CP mark: a red dot in a red ring
      add("circle", { cx: cp, cy: 0, r, fill: "none", stroke: "#f85149", "stroke-width": 1.6, "vector-effect": "non-scaling-stroke", class: "cp" });
      add("circle", { cx: cp, cy: 0, r: 0.45 * r, fill: "#f85149" });
    }
    view.dataset.shapes = String(v.shapes.length);
    const w = words || {}, m = fig.margin_rod_cal ?? fig.margin_launch_cal;
    const mk = fig.margin_rod_cal !== undefined && fig.margin_rod_cal !== null ? "margin_rod_cal" : "margin_launch_cal";
    marks.innerHTML = "";
    marks.append(ms.el("span", { class: "cg-mark", text: "● " }), `${ms.label("cg_m", w)} ${ms.fmt(cg, 3)}   `,
      ms.el("span", { class: "cp-mark", text: "● " }), `${ms.label("cp_m", w)} ${ms.fmt(cp, 3)} from the nose tip (${when});   `,
      ms.el("b", { id: "design-margin", text: `${ms.label(mk, w)} ${ms.fmt(m, 2)}` }));
  }

  function ran(data) {
    const d = data.design;
    cdBox.classList.toggle("hidden", !d);
    if (!d) return;
    viewBox.classList.remove("hidden");
    draw(d.view, data.summary, Object.assign({}, (data.labels || {}).summary), "at launch; the margin at rod exit");
    const a = d.aero, w = d.labels || {};
    const traces = ["cd_off", "cd_friction", "cd_pressure", "cd_base"].map((k, i) => ({ x: a.mach, y: a[k], name: ms.label(k, w),
      line: { width: i ? 1.4 : 2.4, dash: i ? "dot" : "solid" } }));
    const layout = ms.plotLayout({ height: 340, margin: { l: 60, r: 20, t: 50, b: 45 }, legend: { orientation: "h", x: 0, y: 1.16 }, xaxis: { title: { text: ms.label("mach", w) }, gridcolor: "#30363d" },
      yaxis: { title: { text: "Cd" }, gridcolor: "#30363d", rangemode: "tozero" } });
    Plotly.react("cd-plot", traces, layout, { displaylogo: false, responsive: true });
  }

  ms.api("/api/rocket/designs").then(r => {
    for (const d of r.designs) example.append(ms.el("option", { value: d.name, text: `${d.title} (${d.name}.${d.format})` }));
  }).catch(e => { error.textContent = e.message; });
})();
