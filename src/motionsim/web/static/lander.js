// The lander page: the server flies the LEM (100 Hz physics paced to the wall clock) and sends its state
// 50 times a second; this page draws it and sends the latest throttle and side thrust.
"use strict";
(function () {
  const $ = id => document.getElementById(id);
  const view = $("view"), zoom = $("zoom"), hud = $("hud"), overlay = $("overlay"), box = $("overlay-box");
  const input = { v: 0, h: 0, sentV: -1, sentH: -9, sentAt: 0 };
  const keys = new Set();
  let ws = null, token = null, latest = null, prev = null, flying = false, paused = false, lastVerdict = null, replayStop = null;
  let available = true, retry = 0, maxAlt = 100;
  window.landerDebug = { frames: 0, verdicts: 0, inputsSent: 0, get latest() { return latest; }, get verdict() { return lastVerdict; } };

  // ------------------------------------------------------------------ pickers
  (async function () {
    try {
      const o = await ms.api("/api/lander/options");
      available = o.available;
      if (!o.available) { showBox("Not available", "The lander model is not installed yet."); $("start").disabled = true; }
      const fill = (sel, items, dflt) => { sel.innerHTML = ""; for (const x of items || []) sel.append(ms.el("option", { value: x, text: x })); if (dflt) sel.value = dflt; if (!(items || []).length) sel.append(ms.el("option", { value: "", text: "default" })); };
      fill($("scenario"), o.scenarios, o.default_scenario); fill($("body"), o.bodies, o.default_body || "moon"); fill($("difficulty"), o.difficulties, o.default_difficulty);
    } catch (e) { $("error").textContent = e.message; }
    refreshLogbook();
  })();

  // ------------------------------------------------------------------ socket
  function connect() {
    if (!available) return;
    ws = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws/lander`);
    ws.onopen = () => { retry = 0; $("conn").textContent = "connected";
      if (token && flying) { ws.send(JSON.stringify({ type: "reattach", token })); } };
    ws.onmessage = ev => {
      const m = JSON.parse(ev.data);
      if (m.type === "state") { prev = latest; latest = m; window.landerDebug.frames++; }
      else if (m.type === "started") { token = m.token; latest = m.state; flying = true; lastVerdict = null; maxAlt = Math.max(100, (m.state && m.state.altitude_m) || 100);
        if (m.reattached) { paused = true; showBox("Paused", "Connection restored. Press P, a gamepad button or click to resume."); } else hideBox(); }
      else if (m.type === "paused") { paused = true; if (flying) showBox("Paused", "Press P, a gamepad button or click here to resume."); }
      else if (m.type === "resumed") { paused = false; if (flying) hideBox(); }
      else if (m.type === "verdict") { flying = false; token = null; lastVerdict = m; window.landerDebug.verdicts++; showVerdict(m); refreshLogbook(); }
      else if (m.type === "error") { $("error").textContent = m.msg; if (m.field === "lander") { available = false; } }
    };
    ws.onclose = () => { $("conn").textContent = flying ? "connection lost: the flight is paused, reconnecting…" : "disconnected, reconnecting…";
      if (flying) { paused = true; showBox("Paused", "Connection lost: reconnecting…"); }
      if (available) setTimeout(connect, Math.min(5000, 500 * ++retry)); };
  }
  connect();
  const send = obj => { if (ws && ws.readyState === 1) { ws.send(JSON.stringify(obj)); return true; } return false; };

  function start() {
    if (replayStop) { replayStop(); replayStop = null; }
    $("error").textContent = "";
    const msg = { type: "start", autopilot: $("autopilot").checked };
    for (const k of ["scenario", "body", "difficulty"]) if ($(k).value) msg[k] = $(k).value;
    if ($("seed").value !== "") msg.seed = Number($("seed").value);
    input.v = 0; input.h = 0; input.sentV = -1; paused = false;
    $("graphs-wrap").classList.add("hidden");
    if (!send(msg)) $("error").textContent = "not connected yet";
  }
  function togglePause() {
    if (!flying) return;
    send({ type: paused ? "resume" : "pause" });
  }
  $("start").addEventListener("click", start);
  $("autopilot").addEventListener("change", () => send({ type: "autopilot", on: $("autopilot").checked }));
  overlay.addEventListener("click", () => { if (flying && paused) togglePause(); });
  document.addEventListener("visibilitychange", () => { if (flying) send({ type: document.hidden ? "pause" : "resume" }); });

  // ------------------------------------------------------------------ keyboard (by event.code: works on any layout)
  const CODES = { up: ["ArrowUp", "KeyW"], down: ["ArrowDown", "KeyS"], left: ["ArrowLeft", "KeyA"], right: ["ArrowRight", "KeyD"] };
  const held = what => CODES[what].some(c => keys.has(c));
  document.addEventListener("keydown", e => {
    if (e.target && ["INPUT", "SELECT", "TEXTAREA"].includes(e.target.tagName) && e.code !== "Enter") return;
    if (Object.values(CODES).flat().includes(e.code) || e.code === "Space") e.preventDefault();
    keys.add(e.code);
    if (e.repeat) return;
    if (e.code === "Enter" && !flying) start();
    else if (e.code === "KeyP") togglePause();
    else if (e.code === "KeyX") input.v = 0;
    else if (e.code === "KeyR" && !flying && lastVerdict) replay();
  });
  document.addEventListener("keyup", e => keys.delete(e.code));
  window.addEventListener("blur", () => keys.clear());

  // ------------------------------------------------------------------ gamepad
  $("deadzone").addEventListener("input", () => { pad.deadzone = Number($("deadzone").value); $("dz-v").textContent = pad.deadzone.toFixed(2); });
  $("pad-throttle").addEventListener("change", () => { pad.source = $("pad-throttle").value; pad.lastTrigger = null; });
  $("calib-reset").addEventListener("click", () => { if (pad.id) { localStorage.removeItem("motionsim.pad." + pad.id); pad.calib = null; } $("calib").textContent = "calibration cleared"; });
  $("calibrate").addEventListener("click", () => {
    const p = pad.current();
    if (!p) { $("calib").textContent = "Connect a pad first (press one of its buttons)."; return; }
    const steps = ["Leave every control at rest, then press Calibrate again.", "Push the throttle control fully (trigger down or stick up), then press Calibrate.",
      "Push the side-thrust control fully LEFT, then press Calibrate."];
    const w = pad.wizard || (pad.wizard = { step: 0 });
    if (w.step === 0) { w.step = 1; $("calib").textContent = steps[0]; return; }
    if (w.step === 1) { w.rest = pad.snapshot(p); w.step = 2; $("calib").textContent = steps[1]; return; }
    if (w.step === 2) { const b = pad.biggest(w.rest, pad.snapshot(p)); w.throttle = { type: b.type, index: b.index, rest: b.rest, full: b.val }; w.step = 3; $("calib").textContent = steps[2]; return; }
    const b = pad.biggest(w.rest, pad.snapshot(p));
    pad.calib = { throttle: w.throttle, horizontal: { type: b.type, index: b.index, rest: b.rest, left: b.val } };
    pad.saveCalib(pad.id, pad.calib); pad.wizard = null;
    $("calib").textContent = `calibrated: throttle ${pad.calib.throttle.type} ${pad.calib.throttle.index}, side ${pad.calib.horizontal.type} ${pad.calib.horizontal.index}`;
  });
  let padButtonWas = false;
  function pollPad(dt) {
    const g = pad.poll();
    if (pad.index !== null) {
      $("pad-prompt").classList.add("hidden");
      const p = pad.current();
      $("pad-status").textContent = p ? `${p.id} (${p.mapping || "non-standard"}${pad.calib ? ", calibrated" : p.mapping === "standard" ? "" : ": calibrate it"})` : "";
    } else { $("pad-prompt").classList.remove("hidden"); $("pad-status").textContent = ""; }
    if (g.connectedNow) { padButtonWas = true; return null; }   // the connecting press starts nothing
    if (g.anyButton && !padButtonWas) { if (!flying && !paused) start(); else if (paused) togglePause(); }
    padButtonWas = g.anyButton;
    if (g.throttle !== null) input.v = g.throttle;
    if (g.ramp) input.v += g.ramp * 0.8 * dt;
    return g.horizontal;
  }

  // ------------------------------------------------------------------ the loop: inputs, then drawing
  let lastNow = performance.now();
  function tick(now) {
    const dt = Math.min(0.1, (now - lastNow) / 1000); lastNow = now;
    if (held("up")) input.v += 0.8 * dt;        // hold-to-ramp: 80 % per second
    if (held("down")) input.v -= 0.8 * dt;
    const padH = pollPad(dt);
    if (padH !== null && padH !== undefined) input.h = padH;
    else if (held("left")) input.h = Math.min(1, input.h + 4 * dt);
    else if (held("right")) input.h = Math.max(-1, input.h - 4 * dt);
    else input.h = Math.abs(input.h) < 4 * dt ? 0 : input.h - Math.sign(input.h) * 4 * dt;  // springs back
    input.v = Math.max(0, Math.min(1, input.v));
    if (flying && !paused && (Math.abs(input.v - input.sentV) > 0.002 || Math.abs(input.h - input.sentH) > 0.002 || now - input.sentAt > 250)) {
      if (send({ type: "input", vertical: input.v, horizontal: input.h })) { input.sentV = input.v; input.sentH = input.h; input.sentAt = now; window.landerDebug.inputsSent++; }
    }
    if (!replayStop) render(latest, flying ? input : null);
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);

  // ------------------------------------------------------------------ drawing
  const stars = Array.from({ length: 140 }, (_, i) => [(Math.sin(i * 12.9898) * 43758.5453) % 1, (Math.sin(i * 78.233) * 12345.678) % 1].map(Math.abs));
  function terrain(x) {  // decoration only: the model's surface is flat; the pad sits at range 0
    const a = Math.abs(x); if (a < 40) return 0;
    const f = Math.min(1, (a - 40) / 60);
    return f * (6 * Math.sin(x / 37) + 4 * Math.sin(x / 11.3 + 1) + 10 * Math.sin(x / 190 + 2) + 12);
  }
  function scene(ctx, w, h, s, k, camX, camY, detail) {
    const X = xr => w / 2 + (-xr - camX) * k, Y = y => h * 0.88 - (y - camY) * k;  // range is positive to the left
    ctx.fillStyle = "#000"; ctx.fillRect(0, 0, w, h);
    ctx.fillStyle = "#ccc"; for (const [sx, sy] of stars) ctx.fillRect(sx * w, sy * h * 0.8, 1.2, 1.2);
    ctx.fillStyle = "#6d6d6d"; ctx.beginPath(); ctx.moveTo(0, h);
    const step = Math.max(1, 3 / k);
    for (let px = 0; px <= w + 4; px += 4) { const xr = -((px - w / 2) / k + camX); ctx.lineTo(px, Y(terrain(xr))); }
    ctx.lineTo(w, h); ctx.closePath(); ctx.fill();
    ctx.fillStyle = "#f0b429"; ctx.fillRect(X(20), Y(0) - 2, X(-20) - X(20), 4);   // the base: +-20 m pad
    ctx.fillStyle = "rgba(240,180,41,.25)"; ctx.fillRect(X(128), Y(0) - 1, X(-128) - X(128), 2); // the pass line: |range| < 128 m
    if (!s) return;
    const alt = s.altitude_m || 0, rng = s.range_m || 0, size = Math.max(detail ? 4 : 7, 3.5 * k);
    const thr = s.throttle_v === undefined ? 0 : s.throttle_v, side = s.throttle_h || 0;
    ms.drawLEM(ctx, X(rng), Y(Math.max(0, alt - 4)), size, thr, side);  // touchdown is at 4 m: the legs' length
    if (detail) {  // speed vector in the zoom
      const vx = -(s.hspeed_mps || 0), vy = s.vspeed_mps || 0;
      // the velocity vector, drawn one second long
      ctx.strokeStyle = "#58a6ff"; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(X(rng), Y(alt - 4) - size);
      ctx.lineTo(X(rng) + vx * k, Y(alt - 4) - size - vy * k); ctx.stroke();
    }
  }
  function render(s, inp) {
    const { w, h } = ms.fitCanvas(view), ctx = view.getContext("2d");
    const alt = s ? s.altitude_m || 0 : 100, rng = s ? s.range_m || 0 : 0;
    const target = Math.max(alt * 1.25, 120);
    maxAlt = target > maxAlt ? target : maxAlt + (target - maxAlt) * 0.06;   // zoom in smoothly as the LEM comes down
    const k = (h * 0.82) / maxAlt;
    const lemX = -rng; let camX = lemX / 2;
    if (Math.abs(lemX) * k > w * 0.8) camX = lemX - Math.sign(lemX) * 0.4 * w / k;
    scene(ctx, w, h, s ? Object.assign({}, s, inp ? { throttle_v: s.throttle_v ?? inp.v, throttle_h: s.throttle_h ?? inp.h } : {}) : null, k, camX, 0, false);
    // zoom near the surface: the last 30 m at a fixed, large scale, shown while it magnifies the main view
    const z = ms.fitCanvas(zoom), kz = z.h / 30;
    if (s && alt < 600 && kz > 1.25 * k) {
      zoom.style.visibility = "visible";
      const zc = zoom.getContext("2d"), dpr = window.devicePixelRatio || 1;
      scene(zc, z.w, z.h, s, kz, -rng, 0, true);
      zc.fillStyle = "#e6edf3"; zc.font = `${12 * dpr}px monospace`;
      zc.fillText(`zoom ×${(kz / k).toFixed(1)}`, 6, 16 * dpr);
      if (alt - 4 > 30 * 0.85) zc.fillText(`▲ LEM ${ms.fmt(alt, 0)} m up`, z.w / 2 - 50 * dpr, 16 * dpr);
    } else zoom.style.visibility = "hidden";
    hudDraw(s, inp);
  }
  const arrowV = v => v > 0.05 ? "▲" : v < -0.05 ? "▼" : "•";
  const arrowH = v => v > 0.05 ? "◀" : v < -0.05 ? "▶" : "•";   // positive is to the left
  function bar(frac, centred) {
    const f = Math.max(-1, Math.min(1, frac || 0));
    const left = centred ? (f < 0 ? 50 + 50 * f : 50) : 0, width = centred ? 50 * Math.abs(f) : 100 * f;
    return `<div class="bar"><i style="left:${left}%;width:${width}%"></i></div>`;
  }
  function hudDraw(s, inp) {
    if (!s) { hud.innerHTML = "<div class='muted'>no flight</div>"; return; }
    const thrV = s.throttle_v ?? (inp ? inp.v : 0), thrH = s.throttle_h ?? (inp ? inp.h : 0);
    const fuelPct = s.fuel_pct !== undefined && s.fuel_pct !== null ? s.fuel_pct : null;
    const low = s.low_fuel || (fuelPct !== null && fuelPct < 10) || (s.hover_s !== undefined && s.hover_s !== null && s.hover_s < 10);
    const row = (k, v, id) => `<div class="r"><span>${k}</span><span class="v" id="hud-${id}">${v}</span></div>`;
    hud.innerHTML = [
      row("time", `${ms.fmt(s.t_s ?? s.sim_t, 1)} s`, "time"),
      row("altitude", `${ms.fmt(s.altitude_m, 1)} m`, "altitude"),
      row("vertical speed", `${arrowV(s.vspeed_mps)} ${ms.fmt(Math.abs(s.vspeed_mps ?? 0), 2)} m/s`, "vspeed"),
      row("range to base", `${ms.fmt(s.range_m, 1)} m ${s.range_m > 0 ? "(base ▶)" : s.range_m < 0 ? "(◀ base)" : ""}`, "range"),
      row("horizontal speed", `${arrowH(s.hspeed_mps)} ${ms.fmt(Math.abs(s.hspeed_mps ?? 0), 2)} m/s`, "hspeed"),
      row("fuel", `${ms.fmt(s.fuel_kg, 1)} kg${fuelPct !== null ? " · " + fuelPct.toFixed(0) + " %" : ""}`, "fuel"),
      s.hover_s !== undefined ? row("hover left", `${ms.fmt(s.hover_s, 1)} s`, "hover") : "",
      row("throttle", `${(100 * thrV).toFixed(0)} %`, "throttle"), bar(thrV, false),
      row("side thrust", `${(100 * thrH).toFixed(0)} %`, "side"), bar(thrH, true),
      low ? `<div class="warn" id="hud-lowfuel">LOW FUEL</div>` : "",
      s.autopilot ? `<div class="muted">autopilot</div>` : "",
      paused ? `<div class="warn">PAUSED</div>` : "",
    ].join("");
  }

  // ------------------------------------------------------------------ verdict, graphs, replay, logbook
  function showBox(title, text, extra) {
    box.innerHTML = ""; box.append(ms.el("h2", { text: title }), ms.el("p", { text }));
    if (extra) box.append(extra);
    overlay.classList.remove("hidden");
  }
  function hideBox() { overlay.classList.add("hidden"); }
  function showVerdict(m) {
    const v = m.verdict || {};
    const title = String(v.outcome || v.verdict || v.grade || "Flight over").replace(/_/g, " ");
    const rows = ms.el("table", { class: "data", id: "verdict-table" });
    const KEYS = ["touchdown_speed_mps", "touchdown_vspeed_mps", "touchdown_hspeed_mps", "range_m", "fuel_left_kg", "fuel_left_pct",
      "flight_time_s", "crater_depth_m", "landable", "scenario", "seed", "body"];
    const shown = KEYS.filter(k => k in v);
    for (const k of (shown.length ? shown : Object.keys(v).filter(k => typeof v[k] !== "object" && !["outcome", "message", "score"].includes(k))))
      if (!(k === "crater_depth_m" && !v[k])) rows.append(ms.el("tr", { "data-key": k }, ms.el("td", { text: ms.label(k, m.labels) }), ms.el("td", { text: ms.fmt(v[k]) })));
    const btns = ms.el("div", { class: "row", style: "justify-content:center" },
      ms.el("button", { class: "primary", type: "button", text: "Fly again (Enter)", onclick: start }),
      ms.el("button", { type: "button", text: "Replay (R)", onclick: replay }));
    const extra = ms.el("div", {}, ms.el("div", { id: "score", style: "font-size:1.4em;margin:.2em 0", text: v.score !== undefined ? `score ${ms.fmt(v.score, 0)}` : "" }), rows, btns);
    showBox(title, v.message || v.text || v.comment || "", extra);
    box.querySelector("h2").id = "verdict-title";
    graphs(m.history || {});
  }
  function graphs(hs) {
    if (!hs.t || !hs.t.length || typeof Plotly === "undefined") return;
    $("graphs-wrap").classList.remove("hidden");
    const tr = (k, ax, name) => ({ x: hs.t, y: hs[k], name, xaxis: "x", yaxis: ax, line: { width: 1.5 } });
    const traces = [tr("altitude_m", "y", "altitude m"), tr("range_m", "y", "range m"), tr("vspeed_mps", "y2", "vertical speed m/s"), tr("hspeed_mps", "y2", "horizontal speed m/s"),
      tr("fuel_kg", "y3", "fuel kg"), Object.assign(tr("throttle_v", "y4", "throttle"), { line: { shape: "hv" } })];
    const lay = ms.plotLayout({ height: 620, grid: { rows: 4, columns: 1, pattern: "coupled" }, xaxis: { title: { text: "t [s]" } },
      yaxis: { title: { text: "m" } }, yaxis2: { title: { text: "m/s" } }, yaxis3: { title: { text: "kg" } }, yaxis4: { title: { text: "0..1" } } });
    Plotly.react("graphs", traces, lay, { displaylogo: false, responsive: true });
  }
  function replay() {
    if (!lastVerdict || !lastVerdict.history || !lastVerdict.history.t) return;
    const hs = lastVerdict.history, t = hs.t; hideBox();
    if (replayStop) replayStop();
    let stopped = false, t0 = null;
    replayStop = () => { stopped = true; };
    const stepR = now => {
      if (stopped) return;
      if (t0 === null) t0 = now;
      const time = t[0] + (now - t0) / 1000;
      const s = {}; for (const k of Object.keys(hs)) s[k] = ms.lerpAt(t, hs[k], time);
      s.t_s = time; render(s, null);
      if (time < t[t.length - 1]) requestAnimationFrame(stepR); else { replayStop = null; showVerdict(lastVerdict); }
    };
    requestAnimationFrame(stepR);
  }
  async function refreshLogbook() {
    try {
      const lb = await ms.api("/api/lander/logbook?limit=10");
      const el = $("logbook"); el.innerHTML = "";
      if (!lb.available) { el.textContent = "The logbook is not available yet."; return; }
      const table = (title, rows) => {
        if (!rows.length) return ms.el("p", { text: `${title}: none yet` });
        const pref = ["flown_at", "scenario", "seed", "mode", "outcome", "score", "touchdown_speed_mps", "range_m", "fuel_left_kg"];
        const cols = pref.filter(k => k in rows[0]).length >= 4 ? pref.filter(k => k in rows[0])
          : Object.keys(rows[0]).filter(k => typeof rows[0][k] !== "object").slice(0, 8);
        const t = ms.el("table", { class: "data" }, ms.el("tr", {}, ...cols.map(c => ms.el("th", { text: ms.label(c, lb.labels) }))));
        for (const r of rows) t.append(ms.el("tr", {}, ...cols.map(c => ms.el("td", { text: ms.fmt(r[c]) }))));
        return ms.el("div", {}, ms.el("h3", { text: title }), t);
      };
      el.append(table("Best scores", lb.best), table("Recent flights", lb.flights));
    } catch (e) { $("logbook").textContent = e.message; }
  }
})();
