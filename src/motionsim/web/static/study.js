// Studies: a grid of server runs (suspension compare, rocket best angle, boat RAO), with progress.
"use strict";
(async function () {
  const name = location.pathname.split("/").filter(Boolean).pop();
  const $ = id => document.getElementById(id), form = $("form");
  const info = await ms.api("/api/programs");
  const prog = info.programs.find(p => p.name === name);
  const TITLES = { suspension: ["Suspension: compare variants", "Vehicle classes, heavy duty or not, over the same road: ranked by weighted RMS acceleration."],
    rocket: ["Rocket: best launcher elevation", "For each wind speed, the launcher elevation that gives the highest apogee (the article's figure 3 study)."],
    boat: ["Boat: response amplitude operator", "Wave period swept: heave and roll per unit wave height, hull against hull."] };
  const [title, blurb] = TITLES[name] || [`${name}: study`, ""];
  $("title").textContent = title; $("blurb").textContent = blurb; document.title = "motionsim: " + title;
  if (!prog) { $("error").textContent = `There is no program called ${name}.`; $("go").disabled = true; return; }
  ms.buildForm(form, prog.params);
  const P = prog.study_preset || {};
  ms.setForm(form, P.params || {});   // the base parameters the study sets (the boat's small wave for a response curve)
  ms.terms(prog, $("error"), form, $("table"));
  const names = prog.params.map(p => p.name), find = c => c.find(n => names.includes(n)) || "";
  // the words for every name shown: the parameters' labels, the study's figures, then each job's (the server's)
  const words = Object.assign({}, ...prog.params.map(p => ({ [p.name]: p.label })), prog.labels || {});
  const L = k => ms.label(k, words);
  for (const p of prog.params) { $("p1").append(ms.el("option", { value: p.name, text: L(p.name) })); $("p2").append(ms.el("option", { value: p.name, text: L(p.name) })); }
  const choicesOf = n => { const p = prog.params.find(q => q.name === n); return p && p.choices ? p.choices.join(",") : ""; };
  // the server's starting study for this program (the study itself is generic: any parameter, any figure)
  const D = { p1: P.p1 || names[0], v1: Array.isArray(P.v1) ? P.v1.join(",") : (P.v1 || ""), p2: P.p2 || "",
    v2: Array.isArray(P.v2) ? P.v2.join(",") : (P.v2 || ""), metric: P.metric || "", goal: P.goal || "max", mode: P.mode || "grid" };
  if (D.mode === "variants") {  // vehicle classes x heavy duty x load: the only choices of a comparison
    for (const sel of ["p1", "p2"]) { $(sel).innerHTML = ""; if (sel === "p2") $(sel).append(ms.el("option", { value: "", text: "(nothing)" }));
      for (const n of P.pseudo) $(sel).append(ms.el("option", { value: n, text: L(n) })); }
  }
  $("p1").value = D.p1; $("v1").value = D.v1; $("p2").value = D.p2; $("v2").value = D.v2; $("goal").value = D.goal;
  const addMetric = m => { if (m && ![...$("metric").options].some(o => o.value === m)) $("metric").append(ms.el("option", { value: m, text: L(m) })); };
  addMetric(D.metric);
  for (const m of P.metrics || []) addMetric(m);
  $("p1").addEventListener("change", () => { $("v1").value = choicesOf($("p1").value); });
  $("p2").addEventListener("change", () => { $("v2").value = choicesOf($("p2").value); });
  function parseValues(text, pname) {
    const p = prog.params.find(q => q.name === pname);
    text = text.trim();
    const m = text.match(/^(-?[\d.e+-]+):(-?[\d.e+-]+):([\d.e+-]+)$/);
    if (m) { const [a, b, s] = [Number(m[1]), Number(m[2]), Number(m[3])]; const out = []; if (s > 0) for (let x = a; x <= b + 1e-9 * Math.abs(s); x += s) out.push(Number(x.toPrecision(12))); return out; }
    return text.split(",").map(s => s.trim()).filter(Boolean).map(s => {
      if ((p && p.type === "bool") || pname === "heavy_duty") return s === "true" || s === "1" || s === "yes";
      if (p && p.choices) { const c = p.choices.find(c => String(c) === s); return c === undefined ? s : c; }
      return isNaN(Number(s)) ? s : Number(s);
    });
  }
  let job = null, timer = null, lastRows = [];
  async function go() {
    $("error").textContent = ""; $("best").innerHTML = ""; $("table").innerHTML = ""; $("bar").style.width = "0"; $("ran").textContent = "";
    $("status").textContent = "sending the study to the server…";
    const grid = {}; grid[$("p1").value] = parseValues($("v1").value, $("p1").value);
    if ($("p2").value) grid[$("p2").value] = parseValues($("v2").value, $("p2").value);
    const body = { params: ms.readForm(form, prog.params), grid };
    if (D.mode !== "grid" && $("p1").value === D.p1) body.mode = D.mode;   // the model's own fit or variants
    try {
      const r = await ms.api(`/api/${name}/study`, body);
      job = r.job; $("ran").textContent = r.ran || ""; $("go").disabled = true; $("cancel").disabled = false; $("status").textContent = `0 / ${r.total} runs`;
      poll();
    } catch (e) { $("error").textContent = e.message; $("status").textContent = ""; }
  }
  async function poll() {
    if (!job) return;
    let j;
    try { j = await ms.api(`/api/jobs/${job}`); } catch (e) {
      $("error").textContent = e.message;
      if (!e.status) timer = setTimeout(poll, 1000);   // the network hiccuped: ask again
      return;
    }
    Object.assign(words, j.labels || {});
    $("bar").style.width = `${(100 * j.done / Math.max(1, j.total)).toFixed(0)}%`;
    $("status").textContent = `${j.done} / ${j.total} runs · ${j.state}`;
    const first = j.rows.find(r => r.summary);
    if (first) for (const [k, v] of Object.entries(first.summary)) if (typeof v === "number") addMetric(k);
    if (first && typeof first.summary[$("metric").value] !== "number") {   // a figure these runs do not give: their first
      const k = Object.keys(first.summary).find(k => typeof first.summary[k] === "number"); if (k) $("metric").value = k;
    }
    lastRows = j.rows; show(j.rows);
    if (j.state === "queued" || j.state === "running") timer = setTimeout(poll, 300);
    else { $("go").disabled = false; $("cancel").disabled = true; if (j.error) $("error").textContent = j.error; job = null; }
  }
  function show(rows) {
    const p1 = $("p1").value, p2 = $("p2").value, metric = $("metric").value, goal = $("goal").value;
    // a mode whose every point is already the best of a search (the rocket's best angle per wind) lists them all
    const each = P.best === "each" && D.mode !== "grid" && p1 === D.p1;
    const groups = new Map();
    for (const r of rows) { const g = p2 ? String(r.point[p2]) : "all"; if (!groups.has(g)) groups.set(g, []); groups.get(g).push(r); }
    const traces = [], best = [];
    for (const [g, rs] of groups) {
      const ok = rs.filter(r => r.summary && typeof r.summary[metric] === "number");
      traces.push({ x: ok.map(r => r.point[p1]), y: ok.map(r => r.summary[metric]), name: p2 ? `${L(p2)} = ${g}` : L(metric),
        mode: typeof (ok[0] || { point: {} }).point[p1] === "string" ? "markers" : "lines+markers", marker: { size: 9 },
        type: "scatter" });
      if (each) { for (const r of ok) best.push([g, r.point[p1], r.summary[metric]]); continue; }
      if (ok.length) { const b = ok.reduce((a, r) => (goal === "max" ? r.summary[metric] > a.summary[metric] : r.summary[metric] < a.summary[metric]) ? r : a); best.push([g, b.point[p1], b.summary[metric]]); }
    }
    // the legend above the plot, the axis titles in margins of their own: nothing overlaps
    Plotly.react("plot", traces, ms.plotLayout({ height: 420, margin: { l: 70, r: 20, t: 50, b: 60 },
      legend: { orientation: "h", x: 0, xanchor: "left", y: 1.02, yanchor: "bottom" },
      xaxis: { title: { text: L(p1), standoff: 12 }, automargin: true, gridcolor: "#30363d" },
      yaxis: { title: { text: L(metric), standoff: 8 }, automargin: true, gridcolor: "#30363d" } }), { displaylogo: false, responsive: true });
    const group = p2 ? [ms.el("th", { text: L(p2) })] : [];   // no second parameter: no column of groups
    const bt = ms.el("table", { class: "data", id: "best-table" }, ms.el("tr", {}, ...group, ms.el("th", { text: each ? L(p1) : `Best ${L(p1)}` }), ms.el("th", { text: L(metric) })));
    for (const [g, x, y] of best) bt.append(ms.el("tr", {}, ...(p2 ? [ms.el("td", { text: g })] : []), ms.el("td", { text: ms.fmt(x) }), ms.el("td", { text: ms.fmt(y) })));
    $("best").innerHTML = ""; $("best").append(bt);
    const first = rows.find(r => r.summary);
    const keys = first ? [metric, ...Object.keys(first.summary).filter(k => k !== metric && k !== p1 && k !== p2 && typeof first.summary[k] === "number")].slice(0, 8) : [];
    if (rows.length && rows[0].point.label !== undefined) keys.unshift("label");
    const t = ms.el("table", { class: "data" }, ms.el("tr", {}, ...[p1, p2].filter(Boolean).map(k => ms.el("th", { text: L(k), "data-field": k })), ...keys.map(k => ms.el("th", { text: L(k), "data-key": k }))));
    const ranked = rows.slice().sort((a, b) => { const x = a.summary ? a.summary[metric] : null, y = b.summary ? b.summary[metric] : null;
      if (typeof x !== "number") return 1; if (typeof y !== "number") return -1; return goal === "max" ? y - x : x - y; });
    for (const r of ranked) t.append(ms.el("tr", {}, ...[p1, p2].filter(Boolean).map(k => ms.el("td", { text: ms.fmt(r.point[k]) })), ...(r.summary ? keys.map(k => ms.el("td", { text: ms.fmt(k === "label" ? r.point.label : r.summary[k]) })) : [ms.el("td", { text: r.error || "" })])));
    $("table").innerHTML = ""; $("table").append(t);
  }
  $("metric").addEventListener("change", () => show(lastRows));
  $("goal").addEventListener("change", () => show(lastRows));
  $("go").addEventListener("click", go);
  document.body.dataset.ready = "1";
  $("cancel").addEventListener("click", async () => { if (job) { await fetch(`/api/jobs/${job}`, { method: "DELETE" }); } });
})();
