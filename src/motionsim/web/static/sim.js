// Suspension, rocket and boat (and the reference problem): form -> server run -> animation, figures, plots, CSV.
"use strict";
(async function () {
  const name = location.pathname.split("/").filter(Boolean).pop() || "reference";
  const $ = id => document.getElementById(id);
  const form = $("form"), errBox = $("error");
  const info = await ms.api("/api/programs");
  const prog = info.programs.find(p => p.name === name);
  document.title = `motionsim: ${prog ? prog.title : name}`;
  $("title").textContent = prog ? prog.title : name;
  $("blurb").textContent = prog ? prog.blurb : "";
  // the suspension's models: single mass (the listing), quarter car, half car: links between their pages
  const family = prog ? (prog.variant_of || prog.name) : name;
  const kin = info.programs.filter(p => p.name === family || p.variant_of === family);
  if (kin.length > 1) {
    const nav = ms.el("p", { class: "variants", id: "variants" }, "models: ");
    kin.forEach((p, i) => {
      if (i) nav.append(" · ");
      nav.append(p.name === name ? ms.el("b", { text: p.title }) : ms.el("a", { href: p.page, text: p.title }));
    });
    $("blurb").after(nav);
  }
  ms.fillMethods($("method"));
  if (!prog) { errBox.textContent = `There is no program called ${name}.`; $("run").disabled = true; return; }
  if (prog.study) { $("study-link").href = `/study/${name}`; $("study-link").textContent = "studies →"; }
  for (const pg of prog.pages || []) {  // a program's own further pages (the rocket's landing dispersion)
    const a = document.createElement("a");
    a.href = pg.href; a.className = "muted"; a.textContent = `${pg.label} →`;
    $("study-link").after(a);
  }
  // a page's own additions (the rocket's design box, static/design.js) hear of each form built and each run
  const tell = (what, detail) => document.dispatchEvent(new CustomEvent(`ms:${what}`, { detail }));
  ms.buildForm(form, prog.params);
  tell("form", { name, prog, form });
  ms.terms(prog, errBox, form, $("figures"));
  for (const k of Object.keys(prog.presets || {})) $("preset").append(ms.el("option", { value: k, text: k }));
  $("preset").addEventListener("change", () => { ms.buildForm(form, prog.params); tell("form", { name, prog, form }); ms.setForm(form, prog.presets[$("preset").value] || {}); });
  let last = null, stop = null;
  function request() {
    const body = { params: ms.readForm(form, prog.params) };
    if ($("method").value) body.method = $("method").value;
    if ($("dt").value !== "") body.dt = Number($("dt").value);
    return body;
  }
  function animate() {
    if (stop) stop();
    if (!last) return;
    stop = ms.play($("anim"), name, last, { speed: Number($("speed").value), onEnd: () => { $("status").textContent = "done"; } });
    $("status").textContent = "playing";
  }
  async function run() {
    errBox.textContent = ""; $("run").disabled = true; ms.build.running($("status"), name);
    const body = request();
    try {
      const data = await ms.api(`/api/${name}/run`, body);
      data.params = body.params;
      last = data;
      window.simRuns = (window.simRuns || 0) + 1; document.body.dataset.runs = window.simRuns;
      ms.markErrors(form, null);
      const words = data.labels || {};
      // a staged flight (the rocket's): its stage_<k>_ figures as one table, a row a stage
      const stages = (data.meta || {}).stages || [];
      ms.figures($("figures"), data.summary, stages.length ? Object.keys(data.summary).filter(k => k.startsWith("stage_")) : null, words.summary);
      if (stages.length) $("figures").append(stageTable(stages));
      $("csv").disabled = false; $("replay").disabled = false;
      const cols = $("cols"); cols.innerHTML = "";
      const keys = Object.keys(data.trajectory.columns).filter(k => !shownInDegrees(data.trajectory, k + "_deg"));
      keys.forEach((k, i) => cols.append(ms.el("option", { value: k, text: axisTitle(k), selected: i < 4 })));
      plot();
      const ev = data.events || [];
      $("events").innerHTML = "";
      if (ev.length) {
        const cols2 = Object.keys(ev[0]);
        const t = ms.el("table", { class: "data" }, ms.el("tr", {}, ...cols2.map(c => ms.el("th", { text: ms.label(c, words.events) }))));
        for (const e of ev) t.append(ms.el("tr", {}, ...cols2.map(c => ms.el("td", { text: ms.fmt(e[c]) }))));
        $("events").append(t);
      } else $("events").textContent = "none";
      tell("run", data);
      animate();
    } catch (e) {
      errBox.textContent = e.message; ms.markErrors(form, e); $("status").textContent = "";
    } finally { $("run").disabled = false; }
  }
  function plot() {
    if (!last) return;
    const sel = [...$("cols").selectedOptions].map(o => o.value);
    const tr = last.trajectory, n = Math.max(sel.length, 1);
    const traces = sel.map((k, i) => ({ x: tr.t, y: inDegrees(tr, k) ? tr.columns[k].map(v => v === null ? null : v * 180 / Math.PI) : tr.columns[k],
      name: axisTitle(k), xaxis: "x", yaxis: i ? `y${i + 1}` : "y", line: { width: 1.6 } }));
    const layout = ms.plotLayout({ height: 150 + 150 * n, grid: { rows: n, columns: 1, pattern: "independent", roworder: "top to bottom" } });
    sel.forEach((k, i) => { layout[i ? `yaxis${i + 1}` : "yaxis"] = { title: { text: axisTitle(k) }, gridcolor: "#30363d", exponentformat: "power" };
      layout[i ? `xaxis${i + 1}` : "xaxis"] = { title: { text: i === n - 1 ? ms.label("t", (last.labels || {}).columns) : "" }, gridcolor: "#30363d",
        matches: i ? "x" : undefined }; });
    traces.forEach((tr2, i) => { tr2.xaxis = i ? `x${i + 1}` : "x"; });
    Plotly.react("plot", traces, layout, { displaylogo: false, responsive: true });
  }
  // angles are plotted in degrees, as every figure gives them (the server's columns stay SI)
  function inDegrees(tr, k) { return tr.units[k] === "rad" || tr.units[k] === "rad/s"; }
  function shownInDegrees(tr, k) { return k in tr.columns; }
  function axisTitle(k) {
    const tr = last.trajectory, words = (last.labels || {}).columns || {};
    if (!inDegrees(tr, k)) return ms.label(k, words);
    return (words[k] || k).replace(/\(rad(\/s)?\)$/, (m, per) => per ? "(deg/s)" : "(deg)");
  }
  function stageTable(stages) {
    const cols = [["stage", "Stage"], ["name", "Name"], ["motor", "Motor"], ["ignition_time_s", "Lit (s)"],
      ["separation_time_s", "Separates (s)"], ["apogee_m", "Apogee (m)"], ["apogee_time_s", "Apogee time (s)"],
      ["landing_range_m", "Lands at (m)"], ["flight_time_s", "Flight time (s)"], ["landing_speed_mps", "Landing speed (m/s)"]];
    const t = ms.el("table", { class: "data", id: "stages", style: "grid-column: 1 / -1" }, ms.el("tr", {}, ...cols.map(c => ms.el("th", { text: c[1] }))));
    for (const st of stages) t.append(ms.el("tr", {}, ...cols.map(c => ms.el("td", { text: typeof st[c[0]] === "string" ? st[c[0]] : ms.fmt(st[c[0]]) }))));
    return t;
  }
  $("cols").addEventListener("change", plot);
  $("run").addEventListener("click", run);
  $("replay").addEventListener("click", animate);
  $("csv").addEventListener("click", async () => {
    try {
      const r = await fetch(`/api/${name}/csv`, { method: "POST", headers: { "content-type": "application/json" }, body: JSON.stringify(request()) });
      if (!r.ok) throw new Error(ms.errorText(await r.json()));
      ms.download(`${name}.csv`, await r.text());
    } catch (e) { errBox.textContent = e.message; }
  });
  form.addEventListener("submit", e => { e.preventDefault(); run(); });
  run();
})();
