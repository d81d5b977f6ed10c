// The lander's game view: stepped zoom levels with an altitude scale, the ground the server sent,
// the LEM with its flame, and the effects (dust under the engine, a landing's dust, a crash's debris
// and shake).  Nothing here computes the flight: positions are the server's states, interpolated
// between frames; the particles are decoration.
"use strict";
ms.landerView = function (canvas) {
  // view heights (m) of the zoom levels: a level is used while the LEM is below 3/4 of it
  const LEVELS = [50, 200, 800, 3200, 12800, 51200];
  const v = { terrain: null, land: 4, g: 1.62, level: null, viewH: null, groundRef: 0, parts: [], shake: 0, effect: null,
    craft: { x: 0, y: 0 }, lastAlt: null };
  const stars = Array.from({ length: 160 }, (_, i) => [Math.abs((Math.sin(i * 12.9898) * 43758.5453) % 1), Math.abs((Math.sin(i * 78.233) * 12345.678) % 1)]);
  v.reset = function (info) {
    v.terrain = info && info.terrain ? info.terrain : null; v.land = (info && info.land_alt_m) || 4; v.g = (info && info.gravity_mps2) || 1.62;
    v.level = null; v.viewH = null; v.parts = []; v.shake = 0; v.effect = null; v.groundRef = 0;
  };
  function pickLevel(hag) {
    let i = LEVELS.findIndex(L => hag < 0.75 * L); if (i < 0) i = LEVELS.length - 1;
    if (v.level !== null && i > v.level && hag < 0.85 * LEVELS[v.level]) i = v.level;   // rising: a little hysteresis
    return i;
  }
  function groundAt(x) {   // the server's profile, linear between its samples (flat beyond it)
    const t = v.terrain; if (!t) return 0;
    return ms.lerpAt(t.x, t.h, x);
  }
  v.groundAt = groundAt;
  // ---------------------------------------------------------------- effects (decoration only)
  function spawn(n, x, y, kind, spread) {
    for (let i = 0; i < n; i++) {
      const dir = Math.random() < 0.5 ? -1 : 1;
      if (kind === "debris") v.parts.push({ kind, x, y, vx: (Math.random() - 0.5) * 2 * spread, vy: 4 + Math.random() * 16, life: 2.5 + Math.random(), age: 0,
        size: 0.3 + Math.random() * 0.9, spin: Math.random() * 6, a: Math.random() * 6 });
      else v.parts.push({ kind, x, y, vx: dir * (spread * (0.4 + Math.random())), vy: Math.random() * 2, life: 0.8 + Math.random() * 0.8, age: 0, size: 0.6 + Math.random() });
    }
  }
  v.crash = function (s) {
    v.effect = "crash"; v.shake = 1;
    spawn(60, -(s.range_m || 0), (s.altitude_m || 0) - v.land + 1, "debris", 14);
    spawn(40, -(s.range_m || 0), groundAt(s.range_m || 0), "dust", 10);
    v.flash = 1;
  };
  v.landed = function (s, hard) {
    v.effect = hard ? "hard" : "landing"; v.shake = hard ? 0.4 : 0;
    spawn(50, -(s.range_m || 0), groundAt(s.range_m || 0), "dust", 7);
  };
  function stepParts(dt, s) {
    if (s && !v.effect) {   // the engine's dust: more with more throttle, nearer the ground
      const hag = (s.altitude_m || 0) - v.land - (s.ground_m || 0), thr = s.throttle_v || 0;
      if (hag < 30 && thr > 0.05) spawn(Math.round(8 * thr * (1 - hag / 30) * dt * 60 / 4) + (Math.random() < thr ? 1 : 0),
        -(s.range_m || 0), groundAt(s.range_m || 0), "dust", 4 + 10 * thr);
    }
    for (const p of v.parts) {
      p.age += dt; p.x += p.vx * dt; p.y += p.vy * dt;
      if (p.kind === "debris") { p.vy -= 3 * v.g * dt; p.a += p.spin * dt; const gy = groundAt(-p.x); if (p.y < gy) { p.y = gy; p.vy *= -0.3; p.vx *= 0.6; } }
      else { p.vx *= 1 - 1.5 * dt; p.vy *= 1 - dt; }
    }
    v.parts = v.parts.filter(p => p.age < p.life);
    if (v.parts.length > 900) v.parts.splice(0, v.parts.length - 900);
    v.shake = Math.max(0, v.shake - dt * 0.9); v.flash = Math.max(0, (v.flash || 0) - dt * 1.5);
  }
  // ---------------------------------------------------------------- the picture
  const nice = x => { const e = Math.pow(10, Math.floor(Math.log10(x))), f = x / e; return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * e; };
  v.draw = function (s, dt) {
    const { w, h, d } = ms.fitCanvas(canvas), ctx = canvas.getContext("2d");
    stepParts(dt, s);
    const alt = s ? s.altitude_m || 0 : 1000, rng = s ? s.range_m || 0 : 0, ground = s ? (s.ground_m || 0) : 0;
    const hag = Math.max(0, alt - v.land - ground);
    v.level = pickLevel(hag);
    const target = LEVELS[v.level];
    v.viewH = v.viewH === null ? target : Math.exp(Math.log(v.viewH) + (Math.log(target) - Math.log(v.viewH)) * Math.min(1, dt * 6));
    // the view's floor follows the ground under the LEM in the close views, the base's level in the far ones
    const refTarget = target <= 800 ? ground : 0;
    v.groundRef += (refTarget - v.groundRef) * Math.min(1, dt * 3);
    const k = (h * 0.8) / v.viewH, base = h * 0.9 + v.groundRef * k;
    const lemX = -rng; let camX = lemX / 2;
    if (Math.abs(lemX) * k > w * 0.8) camX = lemX - Math.sign(lemX) * 0.25 * w / k;   // the LEM in view, the base's side ahead
    const sx = v.shake > 0 ? (Math.random() - 0.5) * 24 * d * v.shake : 0, sy = v.shake > 0 ? (Math.random() - 0.5) * 24 * d * v.shake : 0;
    const X = xs => w / 2 + (xs - camX) * k + sx, Y = y => base - y * k + sy;   // xs: screen-right metres (= -range)
    ctx.fillStyle = "#000"; ctx.fillRect(0, 0, w, h);
    ctx.fillStyle = "#bbb"; for (const [a, b] of stars) ctx.fillRect(a * w, b * h * 0.85, 1.2 * d, 1.2 * d);
    // the ground: the server's profile (range positive to the left: screen x = -range)
    const t = v.terrain, xl = camX - w / 2 / k - 10, xr = camX + w / 2 / k + 10;
    ctx.fillStyle = "#5e5e5e"; ctx.beginPath(); ctx.moveTo(0, h);
    if (t) {
      const pts = [];
      for (let i = 0; i < t.x.length; i++) { const xs = -t.x[i]; if (xs >= xl && xs <= xr) pts.push([xs, t.h[i]]); }
      pts.sort((a, b) => a[0] - b[0]);
      ctx.lineTo(0, Y(groundAt(-xl)));
      let lastPx = -1e9;
      for (const [xs, hh] of pts) { const px = X(xs); if (px - lastPx >= 1.5) { ctx.lineTo(px, Y(hh)); lastPx = px; } }
      ctx.lineTo(w, Y(groundAt(-xr)));
    } else { ctx.lineTo(0, Y(0)); ctx.lineTo(w, Y(0)); }
    ctx.lineTo(w, h); ctx.closePath(); ctx.fill();
    const field = t ? t.field_m : 150;
    ctx.fillStyle = "rgba(240,180,41,.18)"; ctx.fillRect(X(-field), Y(0), X(field) - X(-field), Math.max(2, 3 * d));   // the flat field
    ctx.fillStyle = "#f0b429"; ctx.fillRect(X(-20), Y(0) - 2 * d, X(20) - X(-20), 4 * d);   // the pad: +-20 m
    // particles
    for (const p of v.parts) {
      const fade = 1 - p.age / p.life;
      if (p.kind === "debris") { ctx.save(); ctx.translate(X(p.x), Y(p.y)); ctx.rotate(p.a); ctx.fillStyle = `rgba(220,200,120,${fade})`;
        const sz = Math.max(2 * d, p.size * k); ctx.fillRect(-sz / 2, -sz / 4, sz, sz / 2); ctx.restore(); }
      else { ctx.fillStyle = `rgba(170,160,145,${0.5 * fade})`; ctx.beginPath(); ctx.arc(X(p.x), Y(p.y), Math.max(1.5 * d, p.size * k * (1 + p.age)), 0, 7); ctx.fill(); }
    }
    // the LEM: its feet at the touchdown height's distance below its reference point
    const size = Math.max(7 * d, 3.5 * k), cx = X(lemX), cy = Y(alt - v.land);
    if (s && v.effect !== "crash") ms.drawLEM(ctx, cx, cy, size, s.throttle_v || 0, s.throttle_h || 0);
    if (v.flash > 0) { ctx.fillStyle = `rgba(255,190,80,${0.8 * v.flash})`; ctx.beginPath(); ctx.arc(cx, cy, (1 - v.flash) * 60 * d + size, 0, 7); ctx.fill(); }
    v.craft = { x: cx / d, y: cy / d };
    // the altitude scale (m above the base's level) and the zoom level
    const stepM = nice(v.viewH / 5);
    ctx.strokeStyle = "rgba(230,237,243,.55)"; ctx.fillStyle = "rgba(230,237,243,.8)"; ctx.lineWidth = d; ctx.font = `${11 * d}px ui-monospace, monospace`;
    ctx.beginPath(); ctx.moveTo(w - 8 * d, 0); ctx.lineTo(w - 8 * d, h); ctx.stroke();
    const y0 = Math.floor((v.groundRef - 0.1 * v.viewH) / stepM) * stepM;
    for (let m = y0; Y(m) > 0; m += stepM) {
      const py = Y(m) - sy; if (py > h) continue;
      ctx.beginPath(); ctx.moveTo(w - 16 * d, py); ctx.lineTo(w - 8 * d, py); ctx.stroke();
      const txt = `${m.toLocaleString("en")} m`; ctx.fillText(txt, w - 20 * d - ctx.measureText(txt).width, py + 4 * d);
    }
    ctx.fillStyle = "rgba(240,180,41,.9)"; ctx.fillText(`view ${v.viewH >= 1000 ? (v.viewH / 1000).toFixed(1) + " km" : Math.round(v.viewH) + " m"}${target <= 200 ? " · close view" : ""}`, 10 * d, h - 10 * d);
    return v.craft;
  };
  v.state = () => ({ craftX: v.craft.x, craftY: v.craft.y, level: v.level === null ? null : LEVELS[v.level], viewH: v.viewH,
    effect: v.effect, debris: v.parts.filter(p => p.kind === "debris").length, dust: v.parts.filter(p => p.kind === "dust").length, shake: v.shake });
  return v;
};
