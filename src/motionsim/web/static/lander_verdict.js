// The lander's verdict as a game screen: what happened, the score and its parts, a personal best
// (this browser's, per scenario and difficulty, manual and autopilot apart), "fly this start again"
// and "new start".  Every figure is the server's verdict; nothing is scored here.
"use strict";
ms.landerVerdict = (function () {
  const TITLES = { perfect: "Perfect landing!", good: "Landed", "long walk": "Landed, a long walk from base", hard: "Hard landing",
    crash: "Crashed", aborted: "Flight aborted", "in flight": "Out of time" };
  const PARTS = { landing: "Landing", speed: "Soft touchdown", range: "Near the base", fuel: "Fuel saved" };   // score_parts
  let ui = null;
  function bestKey(v, start) {
    const st = start || {};
    return `motionsim.lander.best.${st.scenario || v.scenario || "fair"}.${st.difficulty || "normal"}.${v.autopilot ? "autopilot" : "manual"}`;
  }
  function personalBest(v, start) {   // -> {best, isNew}; aborted flights never count
    const key = bestKey(v, start);
    let old = null; try { old = JSON.parse(localStorage.getItem(key) || "null"); } catch (e) { old = null; }
    if (v.outcome === "aborted" || typeof v.score !== "number") return { best: old ? old.score : null, isNew: false };
    const isNew = !old || v.score > old.score;
    if (isNew && v.score > 0) { try { localStorage.setItem(key, JSON.stringify({ score: v.score, seed: v.seed })); } catch (e) { /* private mode */ } }
    return { best: isNew && v.score > 0 ? v.score : old ? old.score : null, isNew: isNew && v.score > 0 && !!old, first: !old };
  }
  function parts(v, labels) {   // the score's parts if the verdict has them, then the touchdown's figures
    const g = ms.el("div", { class: "parts", id: "score-parts" });
    const row = (k, val, key) => g.append(ms.el("span", { text: k, "data-key": key || "" }), ms.el("span", { class: "v", text: val }));
    if (v.score_parts && typeof v.score_parts === "object")
      for (const [k, val] of Object.entries(v.score_parts)) row(PARTS[k] || ms.label(k, labels).replace(/\s*\[.*\]$/, ""), `${ms.fmt(val, 0)} points`, "part_" + k);
    if (typeof v.touchdown_speed_mps === "number") row("Touchdown speed", `${ms.fmt(v.touchdown_speed_mps, 2)} m/s`, "touchdown_speed_mps");
    if (typeof v.range_m === "number") row("Distance from the base", `${ms.fmt(Math.abs(v.range_m), 1)} m`, "range_m");
    if (typeof v.fuel_left_pct === "number") row("Fuel left", `${ms.fmt(v.fuel_left_pct, 0)} %`, "fuel_left_pct");
    if (typeof v.flight_time_s === "number") row("Flight time", `${ms.fmt(v.flight_time_s, 1)} s`, "flight_time_s");
    if (v.terrain_crash) row("Ground slope", `${ms.fmt(v.ground_slope_deg, 0)}°`, "ground_slope_deg");
    if (v.crater_depth_m) row("Crater depth", `${ms.fmt(v.crater_depth_m, 2)} m`, "crater_depth_m");
    return g;
  }
  function show(m, start) {
    const v = m.verdict || {}, outcome = v.outcome || "over";
    const title = v.terrain_crash ? "Crashed on a slope" : TITLES[outcome] || String(outcome);
    const pb = personalBest(v, start);
    const st = start || {};
    const body = ms.el("div", { class: "verdict " + outcome.replace(/\s+/g, "-") },
      ms.el("div", { class: "score", id: "score", text: `score ${ms.fmt(v.score ?? 0, 0)}` }),
      parts(v, m.labels),
      ms.el("div", { class: "best" + (pb.isNew ? " new" : ""), id: "personal-best",
        text: pb.isNew ? `New personal best: ${ms.fmt(pb.best, 0)}!` : pb.best !== null ? `Personal best: ${ms.fmt(pb.best, 0)}` : "No personal best yet" }),
      ms.el("p", { class: "muted", text: `${st.scenario || v.scenario || ""} start${v.seed !== null && v.seed !== undefined ? " #" + v.seed : ""} · ${v.body || "moon"}${st.difficulty ? " · " + st.difficulty : ""}` }),
      ms.el("div", { class: "row", style: "justify-content:center" },
        ms.el("button", { class: "primary", type: "button", id: "retry", text: "Fly this start again (R)", onclick: () => ui.start({ same: true }) }),
        ms.el("button", { type: "button", id: "newstart", text: "New start (N)", onclick: () => ui.start({ fresh: true }) }),
        ms.el("button", { type: "button", id: "replay", text: "Replay", onclick: () => ui.replay() })));
    ui.showBox(title, v.message || "", body);
    const h = ui.box.querySelector("h2"); h.id = "verdict-title"; h.dataset.outcome = outcome;
    ui.graphs(m.history || {});
  }
  return { install(x) { ui = x; }, show, personalBest };
})();
