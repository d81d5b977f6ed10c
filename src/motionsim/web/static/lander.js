// The lander page: the server flies the LEM (100 Hz physics paced to the wall clock) and sends its state
// 50 times a second; this page draws it (lander_view.js), plays its sound (lander_sound.js) and sends the
// latest throttle and side thrust.  The keys are the server's key map (models/lander/keys.py), the terminal's.
"use strict";
(function () {
  const $ = id => document.getElementById(id);
  const view = $("view"), hud = $("hud"), overlay = $("overlay"), box = $("overlay-box");
  const scene = ms.landerView(view), sound = ms.landerSound;
  const input = { v: 0, h: 0, sentV: -1, sentH: -9, sentAt: 0 };
  const keys = new Set(), touchHeld = new Set(), assist = { cmd: -2, sent: -2, at: 0 };
  let ws = null, token = null, latest = null, prev = null, latestAt = 0, prevAt = 0, paused = false, lastVerdict = null, replayStop = null;
  let available = true, retry = 0, info = null, lastStart = null, phase = "idle", countdownTimer = null, drawnAlt = null;
  let ACTION_CODES = {}, CODE_ACTION = {};
  const flying = () => phase === "ready" || phase === "flying";
  const dbg = window.landerDebug = { frames: 0, verdicts: 0, inputsSent: 0, drawn: 0, repeats: 0, get latest() { return latest; }, get verdict() { return lastVerdict; } };
  window.__lander = { get phase() { return phase; }, get alt() { return drawnAlt; }, get view() { return scene.state(); },
    get sound() { return sound.state(); }, get start() { return lastStart; }, get info() { return info; },
    get repeatShare() { return dbg.drawn ? dbg.repeats / dbg.drawn : 0; } };

  // ------------------------------------------------------------------ pickers and the key map
  (async function () {
    try {
      const o = await ms.api("/api/lander/options");
      available = o.available;
      if (!o.available) { showBox("Not available", "The lander model is not installed yet."); $("start").disabled = true; }
      const fill = (sel, items, dflt) => { sel.innerHTML = ""; for (const x of items || []) sel.append(ms.el("option", { value: x, text: x })); if (dflt) sel.value = dflt; if (!(items || []).length) sel.append(ms.el("option", { value: "", text: "default" })); };
      fill($("scenario"), o.scenarios, o.default_scenario); fill($("body"), o.bodies, o.default_body || "moon"); fill($("difficulty"), o.difficulties, o.default_difficulty);
      setKeys(o.keys || []);
    } catch (e) { $("error").textContent = e.message; }
    refreshLogbook();
  })();
  function setKeys(rows) {
    ACTION_CODES = {}; CODE_ACTION = {};
    const t = $("keymap"); t.innerHTML = "";
    for (const r of rows) {
      ACTION_CODES[r.action] = r.codes; for (const c of r.codes) CODE_ACTION[c] = r.action;
      t.append(ms.el("tr", { "data-action": r.action }, ms.el("td", {}, ...r.shown.map(k => ms.el("span", { class: "kbd", text: k }))), ms.el("td", { text: r.label })));
    }
  }
  const held = a => (ACTION_CODES[a] || []).some(c => keys.has(c)) || touchHeld.has(a);

  // ------------------------------------------------------------------ socket
  function connect() {
    if (!available) return;
    ws = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws/lander`);
    ws.onopen = () => { retry = 0; $("conn").textContent = "connected";
      if (token && flying()) { ws.send(JSON.stringify({ type: "reattach", token })); } };
    ws.onmessage = ev => {
      const m = JSON.parse(ev.data);
      if (m.type === "state") { prev = latest; prevAt = latestAt; latest = m; latestAt = performance.now(); dbg.frames++; }
      else if (m.type === "started") onStarted(m);
      else if (m.type === "paused") { paused = true; if (phase === "flying") showBox("Paused", "Press P, Start on the gamepad or click here to resume."); }
      else if (m.type === "resumed") { paused = false; if (phase === "flying") hideBox(); }
      else if (m.type === "verdict") onVerdict(m);
      else if (m.type === "error") { $("error").textContent = m.msg; if (m.field === "lander") { available = false; } }
    };
    ws.onclose = () => { $("conn").textContent = flying() ? "connection lost: the flight is paused, reconnecting…" : "disconnected, reconnecting…";
      if (flying()) { paused = true; showBox("Paused", "Connection lost: reconnecting…"); }
      if (available) setTimeout(connect, Math.min(5000, 500 * ++retry)); };
  }
  connect();
  const send = obj => { if (ws && ws.readyState === 1) { ws.send(JSON.stringify(obj)); return true; } return false; };

  // ------------------------------------------------------------------ a flight: start, ready, countdown, fly
  function start(opts) {
    opts = opts || {};
    sound.init();
    if (document.activeElement && document.activeElement.blur) document.activeElement.blur();   // keys fly, not a button
    if (replayStop) { replayStop(); replayStop = null; }
    $("error").textContent = "";
    const msg = { type: "start", autopilot: $("autopilot").checked, hold: true };
    if (opts.same && lastStart) { for (const k of ["scenario", "body", "difficulty", "seed"]) if (lastStart[k] !== null && lastStart[k] !== undefined) msg[k] = lastStart[k]; }
    else {
      for (const k of ["scenario", "body", "difficulty"]) if ($(k).value) msg[k] = $(k).value;
      if ($("seed").value !== "" && !opts.fresh) msg.seed = Number($("seed").value);
    }
    input.v = 0; input.h = 0; input.sentV = -1; paused = false;
    $("graphs-wrap").classList.add("hidden");
    if (!send(msg)) $("error").textContent = "not connected yet";
  }
  function onStarted(m) {
    token = m.token; latest = m.state; prev = null; lastVerdict = null; info = m.info || {}; lastStart = m.start || null;
    if (!m.reattached) scene.reset(info);
    if (m.reattached) { phase = "flying"; paused = true; showBox("Paused", "Connection restored. Press P, Start on the gamepad or click to resume."); return; }
    phase = "ready"; showReady();
  }
  function showReady() {
    clearInterval(countdownTimer);
    const i = info || {}, tw = i.max_thrust_n && i.mass_kg ? i.max_thrust_n / (i.mass_kg * i.gravity_mps2) : null;
    const grid = ms.el("div", { class: "startinfo" });
    const row = (k, v) => grid.append(ms.el("span", { text: k }), ms.el("span", { text: v }));
    row("Altitude", `${ms.fmt(i.altitude_m, 0)} m`); row("Falling at", `${ms.fmt(-(i.vspeed_mps || 0), 1)} m/s`);
    row("Base", `${ms.fmt(Math.abs(i.range_m || 0), 0)} m ${(i.range_m || 0) > 0 ? "to the right" : "to the left"}`);
    row("Fuel", `${ms.fmt(i.fuel_kg, 0)} kg`); if (tw) row("Thrust / weight", ms.fmt(tw, 1));
    const cd = ms.el("div", { class: "countdown", id: "countdown", text: "3" });
    showBox("Ready", `${i.scenario || ""} start${i.seed !== null && i.seed !== undefined ? " #" + i.seed : ""} on the ${i.body || "moon"}`, ms.el("div", {}, grid, cd));
    box.querySelector("h2").id = "ready-title";
    let n = 3;
    countdownTimer = setInterval(() => {
      n -= 1;
      if (n > 0) { cd.textContent = String(n); return; }
      clearInterval(countdownTimer); cd.textContent = "GO";
      phase = "flying"; paused = false; send({ type: "resume" });
      setTimeout(() => { if (phase === "flying" && !paused) hideBox(); }, 250);
    }, 700);
  }
  function togglePause() { if (phase === "flying") send({ type: paused ? "resume" : "pause" }); }
  $("start").addEventListener("click", () => start({}));
  $("autopilot").addEventListener("change", () => send({ type: "autopilot", on: $("autopilot").checked }));
  overlay.addEventListener("click", () => { if (phase === "flying" && paused) togglePause(); });
  document.addEventListener("visibilitychange", () => {
    if (phase === "ready") { if (document.hidden) clearInterval(countdownTimer); else showReady(); }   // the countdown waits too
    else if (phase === "flying") send({ type: document.hidden ? "pause" : "resume" });
  });
  $("mute").addEventListener("click", () => { sound.setMuted(!sound.muted); muteButton(); });
  function muteButton() { const b = $("mute"); b.setAttribute("aria-pressed", String(sound.muted)); b.textContent = sound.muted ? "sound: off" : "sound: on"; }
  muteButton();

  // ------------------------------------------------------------------ actions: keys, touch, gamepad
  function action(a) {
    sound.init();
    if (a === "full_throttle") input.v = 1;
    else if (a === "cut_throttle") input.v = 0;
    else if (a === "cut_side") input.h = 0;
    else if (a === "autopilot") { $("autopilot").checked = !$("autopilot").checked; send({ type: "autopilot", on: $("autopilot").checked }); }
    else if (a === "pause") togglePause();
    else if ((a === "abort" || a === "quit") && flying()) { clearInterval(countdownTimer); send({ type: "abort" }); }
    else if (a === "fly_again" && phase === "over") start({ same: true });
    else if (a === "new_start" && !flying()) start({ fresh: true });
    else if (a === "assist" && phase === "flying" && latest) {   // the descent-rate hold, from the speed now
      const on = latest.mode !== "assist";
      assist.cmd = Math.min(-0.5, Math.round(2 * (latest.vspeed_mps || 0)) / 2); assist.sent = assist.cmd;
      send({ type: "assist", on, vs_cmd: assist.cmd });
    }
  }
  document.addEventListener("keydown", e => {
    if (e.target && ["INPUT", "SELECT", "TEXTAREA"].includes(e.target.tagName) && e.code !== "Enter") return;
    const a = CODE_ACTION[e.code];
    if (a || e.code === "Enter") e.preventDefault();
    keys.add(e.code);
    if (e.repeat) return;
    if (e.code === "Enter" && !flying()) start({});
    else if (a) action(a);
  });
  document.addEventListener("keyup", e => keys.delete(e.code));
  window.addEventListener("blur", () => { keys.clear(); touchHeld.clear(); });
  for (const b of document.querySelectorAll("#touch [data-hold]")) {
    const a = b.dataset.hold, off = () => { touchHeld.delete(a); b.classList.remove("on"); };
    b.addEventListener("pointerdown", e => { e.preventDefault(); sound.init(); touchHeld.add(a); b.classList.add("on"); });
    for (const ev of ["pointerup", "pointerleave", "pointercancel"]) b.addEventListener(ev, off);
  }
  for (const b of document.querySelectorAll("#touch [data-tap]")) b.addEventListener("click", () => action(b.dataset.tap));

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
  let padButtonWas = false, padPauseWas = false;
  function pollPad(dt) {
    const g = pad.poll();
    if (pad.index !== null) {
      $("pad-prompt").classList.add("hidden");
      const p = pad.current();
      $("pad-status").textContent = p ? `${p.id} (${p.mapping || "non-standard"}${pad.calib ? ", calibrated" : p.mapping === "standard" ? "" : ": calibrate it"})` : "";
    } else { $("pad-prompt").classList.remove("hidden"); $("pad-status").textContent = ""; }
    if (g.connectedNow) { padButtonWas = true; padPauseWas = g.pauseButton; return null; }   // the connecting press starts nothing
    if (g.pauseButton && !padPauseWas) togglePause();                 // Start: pause / resume
    padPauseWas = g.pauseButton;
    if (g.anyButton && !padButtonWas) { if (!flying()) start(phase === "over" ? { same: true } : {}); else if (paused) togglePause(); }
    padButtonWas = g.anyButton;
    if (g.throttle !== null) input.v = g.throttle;
    if (g.ramp) input.v += g.ramp * 0.8 * dt;
    return g.horizontal;
  }

  // ------------------------------------------------------------------ the loop: inputs, sound, then drawing
  let lastNow = performance.now();
  function drawnState(now) {   // between the last two server states (one frame behind, never ahead of the server)
    if (!latest || !prev || phase !== "flying" || paused) return latest;
    const f = Math.max(0, Math.min(1, (now - latestAt) / Math.max(5, latestAt - prevAt)));
    const s = Object.assign({}, latest);
    for (const k of ["altitude_m", "range_m", "throttle_v", "throttle_h", "ground_m"]) if (typeof prev[k] === "number" && typeof latest[k] === "number") s[k] = prev[k] + (latest[k] - prev[k]) * f;
    return s;
  }
  function tick(now) {
    const dt = Math.min(0.1, (now - lastNow) / 1000); lastNow = now;
    const holding = phase === "flying" && latest && latest.mode === "assist";
    if (holding) {   // the descent-rate hold: up/down change the commanded vertical speed, 2 m/s per second
      if (held("throttle_up")) assist.cmd = Math.min(10, assist.cmd + 2 * dt);
      if (held("throttle_down")) assist.cmd = Math.max(-200, assist.cmd - 2 * dt);
      if (Math.abs(assist.cmd - assist.sent) > 0.05 && now - assist.at > 100 && send({ type: "assist", on: true, vs_cmd: assist.cmd })) { assist.sent = assist.cmd; assist.at = now; }
    } else {
      if (held("throttle_up")) input.v += 0.8 * dt;        // hold-to-ramp: 80 % per second
      if (held("throttle_down")) input.v -= 0.8 * dt;
    }
    const padH = pollPad(dt);
    if (padH !== null && padH !== undefined) input.h = padH;
    else if (held("side_left")) input.h = Math.min(1, input.h + 4 * dt);
    else if (held("side_right")) input.h = Math.max(-1, input.h - 4 * dt);
    else input.h = Math.abs(input.h) < 4 * dt ? 0 : input.h - Math.sign(input.h) * 4 * dt;  // springs back
    input.v = Math.max(0, Math.min(1, input.v));
    if (phase === "flying" && !paused && (Math.abs(input.v - input.sentV) > 0.002 || Math.abs(input.h - input.sentH) > 0.002 || now - input.sentAt > 250)) {
      if (send({ type: "input", vertical: input.v, horizontal: input.h })) { input.sentV = input.v; input.sentH = input.h; input.sentAt = now; dbg.inputsSent++; }
    }
    const live = phase === "flying" && !paused && latest;
    sound.engine(live ? latest.throttle_v || 0 : 0);
    sound.lowFuel(!!(live && latest.low_fuel), now);
    if (!replayStop) {
      const s = drawnState(now);
      if (live) { dbg.drawn++; if (s.altitude_m === drawnAlt) dbg.repeats++; }
      drawnAlt = s ? s.altitude_m : null;
      scene.draw(s, dt);
      const c = scene.state(); view.dataset.craftX = c.craftX.toFixed(1); view.dataset.craftY = c.craftY.toFixed(1); view.dataset.effect = c.effect || "";
      hudDraw(latest);
    }
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);

  const arrowV = v => v > 0.05 ? "▲" : v < -0.05 ? "▼" : "•";
  const arrowH = v => v > 0.05 ? "◀" : v < -0.05 ? "▶" : "•";   // positive is to the left
  function bar(frac, centred) {
    const f = Math.max(-1, Math.min(1, frac || 0));
    const left = centred ? (f < 0 ? 50 + 50 * f : 50) : 0, width = centred ? 50 * Math.abs(f) : 100 * f;
    return `<div class="bar"><i style="left:${left}%;width:${width}%"></i></div>`;
  }
  function hudDraw(s) {
    if (!s) { hud.innerHTML = "<div class='muted'>no flight</div>"; return; }
    const thrV = s.throttle_v ?? input.v, thrH = s.throttle_h ?? input.h;
    const fuelPct = s.fuel_pct !== undefined && s.fuel_pct !== null ? s.fuel_pct : null;
    const height = (s.altitude_m || 0) - ((info && info.land_alt_m) || 4) - (s.ground_m || 0);
    const row = (k, v, id) => `<div class="r"><span>${k}</span><span class="v" id="hud-${id}">${v}</span></div>`;
    hud.innerHTML = [
      row("time", `${ms.fmt(s.t_s ?? s.sim_t, 1)} s`, "time"),
      row("altitude", `${ms.fmt(s.altitude_m, 1)} m`, "altitude"),
      row("height over ground", `${ms.fmt(Math.max(0, height), 1)} m`, "height"),
      row("vertical speed", `${arrowV(s.vspeed_mps)} ${ms.fmt(Math.abs(s.vspeed_mps ?? 0), 2)} m/s`, "vspeed"),
      row("range to base", `${ms.fmt(s.range_m, 1)} m ${s.range_m > 0 ? "(base ▶)" : s.range_m < 0 ? "(◀ base)" : ""}`, "range"),
      row("horizontal speed", `${arrowH(s.hspeed_mps)} ${ms.fmt(Math.abs(s.hspeed_mps ?? 0), 2)} m/s`, "hspeed"),
      row("fuel", `${ms.fmt(s.fuel_kg, 1)} kg${fuelPct !== null ? " · " + fuelPct.toFixed(0) + " %" : ""}`, "fuel"),
      s.hover_s !== undefined ? row("hover left", `${ms.fmt(s.hover_s, 1)} s`, "hover") : "",
      row("throttle", `${(100 * thrV).toFixed(0)} %`, "throttle"), bar(thrV, false),
      row("side thrust", `${(100 * thrH).toFixed(0)} %`, "side"), bar(thrH, true),
      s.low_fuel ? `<div class="warn" id="hud-lowfuel">LOW FUEL</div>` : "",
      s.autopilot ? `<div class="muted">autopilot</div>` : "",
      s.mode === "assist" ? `<div class="muted" id="hud-assist">descent-rate hold ${ms.fmt(s.vs_cmd_mps, 1)} m/s</div>` : "",
      paused && phase === "flying" ? `<div class="warn">PAUSED</div>` : "",
    ].join("");
  }

  // ------------------------------------------------------------------ the verdict, graphs, replay, logbook
  function showBox(title, text, extra) {
    box.innerHTML = ""; box.append(ms.el("h2", { text: title }), ms.el("p", { text }));
    if (extra) box.append(extra);
    overlay.classList.remove("hidden");
  }
  function hideBox() { overlay.classList.add("hidden"); }
  function onVerdict(m) {
    clearInterval(countdownTimer);
    phase = "over"; token = null; lastVerdict = m; dbg.verdicts++; paused = false;
    const o = (m.verdict || {}).outcome, s = latest || {};
    if (o === "crash") { scene.crash(s); sound.crash(); }
    else if (o === "hard") { scene.landed(s, true); sound.touchdown(); }
    else if (o === "perfect" || o === "good" || o === "long walk") { scene.landed(s, false); sound.touchdown(); }
    setTimeout(() => { if (lastVerdict === m && phase === "over") { showVerdict(m); refreshLogbook(); } }, o === "crash" ? 1400 : o === "aborted" ? 0 : 800);
  }
  ms.landerVerdict.install({ showBox, box, start, replay: () => replay(), graphs });
  const showVerdict = m => ms.landerVerdict.show(m, lastStart);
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
    scene.reset(info);
    let stopped = false, t0 = null, last = null;
    replayStop = () => { stopped = true; };
    const stepR = now => {
      if (stopped) return;
      if (t0 === null) t0 = now;
      const time = t[0] + (now - t0) / 1000, dt = last === null ? 0 : (now - last) / 1000; last = now;
      const s = {}; for (const k of Object.keys(hs)) s[k] = ms.lerpAt(t, hs[k], time);
      s.t_s = time; s.ground_m = scene.groundAt(s.range_m || 0); scene.draw(s, dt); hudDraw(s);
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
