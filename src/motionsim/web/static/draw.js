// Pictures of the server's trajectories.  Nothing here computes motion: every position drawn
// is a sample the server sent (interpolated between samples for smooth frames).
"use strict";
ms.scenes = {};
ms.lerpAt = function (t, arr, time) {  // value of arr at time `time` by linear interpolation of samples
  if (!arr) return null;
  let lo = 0, hi = t.length - 1;
  if (time <= t[0]) return arr[0];
  if (time >= t[hi]) return arr[hi];
  while (hi - lo > 1) { const m = (lo + hi) >> 1; if (t[m] <= time) lo = m; else hi = m; }
  const a = arr[lo], b = arr[hi];
  if (a === null || b === null) return a;
  const f = (time - t[lo]) / (t[hi] - t[lo] || 1);
  return a + (b - a) * f;
};
ms.indexAt = function (t, time) { let i = 0; while (i < t.length - 1 && t[i + 1] <= time) i++; return i; };
function finiteRange(arr) { let lo = Infinity, hi = -Infinity; for (const v of arr || []) if (v !== null && isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; } return [lo, hi]; }
function toRad(v, unit) { return unit && unit.startsWith("deg") ? v * Math.PI / 180 : v; }
function sky(ctx, w, h, top, bottom) { const g = ctx.createLinearGradient(0, 0, 0, h); g.addColorStop(0, top); g.addColorStop(1, bottom); ctx.fillStyle = g; ctx.fillRect(0, 0, w, h); }
function label(ctx, text, x, y, size, color) { ctx.fillStyle = color || "#e6edf3"; ctx.font = `${size || 12}px system-ui, sans-serif`; ctx.fillText(text, x, y); }
function paramOf(payload, names, dflt) {
  const p = (payload.params || {}), s = payload.summary || {};
  for (const n of names) { if (p[n] !== undefined && p[n] !== null) return p[n]; if (s[n] !== undefined && s[n] !== null) return s[n]; }
  return dflt;
}

// ---------------------------------------------------------------- rocket: the arc with the wind
ms.scenes.rocket = {
  prepare(payload) {
    const tr = payload.trajectory, c = tr.columns, u = tr.units;
    const xk = ms.pick(c, ["x", "x_m", "downrange", "range"], Object.keys(c)[0]);
    const yk = ms.pick(c, ["y", "z", "altitude", "height", "h"], Object.keys(c)[1]);
    const th = ms.pick(c, ["theta", "pitch", "theta_rad", "attitude"]);
    return { t: tr.t, x: c[xk], y: c[yk], th: th ? c[th] : null, thUnit: th ? u[th] : "rad",
      wind: paramOf(payload, ["wind_mps", "wind", "wind_speed_mps"], 0), xr: finiteRange(c[xk]), yr: finiteRange(c[yk]), summary: payload.summary || {} };
  },
  draw(ctx, w, h, s, time) {
    sky(ctx, w, h, "#0b1d3a", "#2d5a8a");
    const pad = 30, xr = [Math.min(s.xr[0], 0) - 5, Math.max(s.xr[1], 0) + 5], ymax = Math.max(s.yr[1], 10) * 1.08;
    const k = Math.min((w - 2 * pad) / (xr[1] - xr[0]), (h - 2 * pad) / ymax);
    const X = x => pad + (x - xr[0]) * k + ((w - 2 * pad) - (xr[1] - xr[0]) * k) / 2, Y = y => h - pad - y * k;
    ctx.fillStyle = "#274d1e"; ctx.fillRect(0, Y(0), w, h - Y(0));
    ctx.strokeStyle = "#aaa"; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(X(0), Y(0)); ctx.lineTo(X(0), Y(0) - 14); ctx.stroke();
    const i = ms.indexAt(s.t, time);
    ctx.strokeStyle = "rgba(240,180,41,.9)"; ctx.lineWidth = 2; ctx.beginPath();
    for (let j = 0; j <= i; j++) { if (s.y[j] === null) continue; j ? ctx.lineTo(X(s.x[j]), Y(s.y[j])) : ctx.moveTo(X(s.x[j]), Y(s.y[j])); }
    ctx.stroke();
    const x = ms.lerpAt(s.t, s.x, time), y = ms.lerpAt(s.t, s.y, time);
    let ang = s.th ? toRad(ms.lerpAt(s.t, s.th, time), s.thUnit) : Math.PI / 2;
    ctx.save(); ctx.translate(X(x), Y(y)); ctx.rotate(-ang);
    ctx.fillStyle = "#fff"; ctx.beginPath(); ctx.moveTo(10, 0); ctx.lineTo(-8, -3); ctx.lineTo(-8, 3); ctx.closePath(); ctx.fill();
    ctx.restore();
    // wind arrow (wind blows toward -x)
    const wv = Number(s.wind) || 0;
    const wy = h - 10, L = Math.min(80, 8 * Math.abs(wv)) * Math.sign(wv);
    label(ctx, `wind ${ms.fmt(wv, 1)} m/s`, w - 110, wy, 12);
    if (wv) { ctx.strokeStyle = ctx.fillStyle = "#9cf"; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(w - 130, wy - 4); ctx.lineTo(w - 130 - L, wy - 4); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(w - 130 - L, wy - 4); ctx.lineTo(w - 122 - L, wy - 9); ctx.lineTo(w - 122 - L, wy + 1); ctx.fill(); }
    label(ctx, `t ${ms.fmt(time, 2)} s   height ${ms.fmt(y, 1)} m   downrange ${ms.fmt(x, 1)} m`, 10, 20, 12);
  },
};

// ---------------------------------------------------------------- boat: the hull rolling in the waves
ms.scenes.boat = {
  prepare(payload) {
    const tr = payload.trajectory, c = tr.columns, u = tr.units;
    const zk = ms.pick(c, ["z", "heave", "y", "heave_m"], Object.keys(c)[0]);
    const rk = ms.pick(c, ["phi", "roll", "theta", "angle", "roll_rad", "roll_deg"], Object.keys(c)[1]);
    const wk = ms.pick(c, ["wave", "eta", "wave_m", "water"]);
    return { t: tr.t, z: c[zk], r: rk ? c[rk] : null, rUnit: rk ? u[rk] : "rad", wave: wk ? c[wk] : null,
      H: paramOf(payload, ["wave_height_m", "height_m", "height"], 0.3), L: paramOf(payload, ["wave_length_m", "length_m", "length"], 6),
      P: paramOf(payload, ["wave_period_s", "period_s", "period"], 2), beam: paramOf(payload, ["beam_m", "half_beam_m"], 1.2) };
  },
  draw(ctx, w, h, s, time) {
    sky(ctx, w, h, "#1b2d44", "#4f7aa6");
    const span = Math.max(7 * s.beam, Math.min(Number(s.L) || 6, 14)), k = Math.min(w / span, h / (1.6 * s.beam + 2 * (Number(s.H) || 0.3))), cy = h * 0.55;
    const X = x => w / 2 + x * k, Y = y => cy - y * k;
    const z = ms.lerpAt(s.t, s.z, time) || 0, ang = s.r ? toRad(ms.lerpAt(s.t, s.r, time) || 0, s.rUnit) : 0;
    // water surface: the sea state the server ran (a sine of its height, length and period)
    const A = (Number(s.H) || 0) / 2, L = Number(s.L) || 6, P = Number(s.P) || 2;
    // the sea the server ran: a sine of its height, length and period, set to the model's water level at the CG
    const sine = x => A * Math.sin(2 * Math.PI * (time / P + x / L));
    const lift = s.wave ? (ms.lerpAt(s.t, s.wave, time) || 0) - sine(0) : 0;
    const water = () => { ctx.beginPath(); ctx.moveTo(0, h);
      for (let px = 0; px <= w; px += 4) { const x = (px - w / 2) / k; ctx.lineTo(px, Y(sine(x) + lift)); }
      ctx.lineTo(w, h); ctx.closePath(); };
    ctx.fillStyle = "#0d3b66"; water(); ctx.fill();
    // hull (a half-section mirrored), heaved and rolled
    ctx.save(); ctx.translate(X(0), Y(z)); ctx.rotate(-ang);
    const b = s.beam * k;
    ctx.fillStyle = "#d9d2c5"; ctx.strokeStyle = "#222"; ctx.beginPath();
    ctx.moveTo(-b, -0.35 * b); ctx.lineTo(b, -0.35 * b); ctx.lineTo(0.8 * b, 0.12 * b); ctx.quadraticCurveTo(0, 0.32 * b, -0.8 * b, 0.12 * b); ctx.closePath(); ctx.fill(); ctx.stroke();
    ctx.fillStyle = "#8b4513"; ctx.fillRect(-0.04 * b, -1.3 * b, 0.08 * b, 0.95 * b);
    ctx.restore();
    ctx.globalAlpha = 0.55; ctx.fillStyle = "#0d3b66"; water(); ctx.fill(); ctx.globalAlpha = 1;
    label(ctx, `t ${ms.fmt(time, 2)} s   heave ${ms.fmt(z, 3)} m   roll ${ms.fmt(ang * 180 / Math.PI, 2)}°`, 10, 20, 12);
  },
};

// ---------------------------------------------------------------- suspension: the car body over the road
ms.scenes.suspension = {
  prepare(payload) {
    const tr = payload.trajectory, c = tr.columns;
    const zk = ms.pick(c, ["z", "body", "z_body", "zb", "y", "x_body", "body_m"], Object.keys(c)[0]);
    // the wheel's height by its exact name: a prefix would take the single car's wheel_speed (m/s) for one
    const wk = ["zw", "z_wheel", "wheel", "wheel_m"].find(n => n in c) || null;
    const rk = ms.pick(c, ["road", "road_m", "zr", "road_height", "road_height_m"]);
    const sk = ms.pick(c, ["x", "s", "distance", "position", "x_road", "s_m"]);
    const speed = Number(paramOf(payload, ["speed_mps", "u_mps", "forward_speed_mps"], 10)) || 10;
    const s = sk ? c[sk] : tr.t.map(t => t * speed);
    // heights drawn from where they started: the body's static sag is not motion
    const off = a => a ? a.map(v => v - a[0]) : null;
    const z = off(c[zk]), road = rk ? c[rk] : null, wheel = wk ? off(c[wk]).map((v, i) => v + (road ? road[0] : 0)) : null;
    return { t: tr.t, z: road ? z.map(v => v + road[0]) : z, wheel, wheelColumn: wk || rk, road, s, zr: finiteRange(z.concat(road || [])) };
  },
  draw(ctx, w, h, sc, time) {
    sky(ctx, w, h, "#1e2530", "#39424f");
    const view = 12, k = w / view, mag = Math.min(8, 0.25 * h / Math.max(1e-3, sc.zr[1] - sc.zr[0]) / k * 4) || 1;
    const s0 = ms.lerpAt(sc.t, sc.s, time), base = h * 0.72;
    const X = s => w * 0.5 + (s - s0) * k, Y = y => base - y * k * mag;
    // the road: heights the server sampled under the wheel, laid out along the distance
    ctx.strokeStyle = "#aaa"; ctx.lineWidth = 3; ctx.fillStyle = "#2b2b2b"; ctx.beginPath(); ctx.moveTo(0, h);
    if (sc.road) for (let j = 0; j < sc.s.length; j++) { const px = X(sc.s[j]); if (px < -20 || px > w + 20) continue; ctx.lineTo(px, Y(sc.road[j] || 0)); }
    else { ctx.lineTo(0, Y(0)); ctx.lineTo(w, Y(0)); }
    ctx.lineTo(w, h); ctx.closePath(); ctx.fill(); ctx.stroke();
    const z = ms.lerpAt(sc.t, sc.z, time) || 0, r = sc.road ? ms.lerpAt(sc.t, sc.road, time) || 0 : 0;
    const wz = sc.wheel ? ms.lerpAt(sc.t, sc.wheel, time) : r;
    const wheelY = Y(wz) - 0.33 * k, bodyY = Y(z) - 1.1 * k;
    ctx.fillStyle = "#111"; ctx.strokeStyle = "#777"; ctx.lineWidth = 3;
    ctx.beginPath(); ctx.arc(X(s0), wheelY, 0.33 * k, 0, 7); ctx.fill(); ctx.stroke();
    // spring (zig-zag) and damper between wheel and body
    ctx.strokeStyle = "#f0b429"; ctx.lineWidth = 2; ctx.beginPath(); const n = 8, top = bodyY + 0.1 * k, bot = wheelY;
    for (let j = 0; j <= n; j++) { const yy = top + (bot - top) * j / n; ctx.lineTo(X(s0) + (j % 2 ? 8 : -8) * (j && j < n ? 1 : 0), yy); } ctx.stroke();
    ctx.fillStyle = "#c0392b"; ctx.fillRect(X(s0) - 2.2 * k, bodyY - 0.55 * k, 4.4 * k, 0.65 * k);
    ctx.fillStyle = "#7fb3d5"; ctx.fillRect(X(s0) - 1.2 * k, bodyY - 1.0 * k, 2.2 * k, 0.45 * k);
    ctx.canvas.dataset.wheels = "1"; ctx.canvas.dataset.wheelColumn = sc.wheelColumn || "";
    label(ctx, `t ${ms.fmt(time, 2)} s   body ${ms.fmt(z * 1000, 1)} mm   road ${ms.fmt(r * 1000, 1)} mm`, 10, 20, 12);
    label(ctx, `heights ×${ms.fmt(mag, 1)}`, 10, 36, 11, "#9aa4ae");
  },
};

// the quarter car: the same picture (body, its wheel, road)
ms.scenes.quarter_car = ms.scenes.suspension;

// ---------------------------------------------------------------- half car: both wheels and the body's pitch
// The front wheel is at the server's x, the rear one a wheelbase (a + b, meta.axles) behind; the body
// is the line through its two strut tops, z + a theta ahead and z - b theta behind, as the model has it.
ms.scenes.half_car = {
  prepare(payload) {
    const tr = payload.trajectory, c = tr.columns, ax = (payload.meta || {}).axles || {};
    const a = Number(ax.cg_to_front_m) || 1.1, b = Number(ax.cg_to_rear_m) || 1.5;
    const rf = c.road_front, rr = c.road_rear || c.road_front, n = tr.t.length;
    const speed = Number(paramOf(payload, ["speed_mps"], 10)) || 10;
    const x = c.x || tr.t.map(t => t * speed);
    // heights from where they started (the static sag is not motion), each over its own road's start
    const from = (arr, r0) => arr.map(v => v - arr[0] + r0);
    const top = sign => c.z.map((z, i) => z + sign * (sign > 0 ? a : b) * c.theta[i]);
    const bodyF = from(top(1), rf[0]), bodyR = from(top(-1), rr[0]);
    const wheelF = c.zwf ? from(c.zwf, rf[0]) : rf, wheelR = c.zwr ? from(c.zwr, rr[0]) : rr;
    // the road: the rear wheel's samples behind the front wheel's start, then the front wheel's
    const rs = [], rz = [];
    for (let j = 0; j < n; j++) if (x[j] - a - b < x[0]) { rs.push(x[j] - a - b); rz.push(rr[j]); }
    for (let j = 0; j < n; j++) { rs.push(x[j]); rz.push(rf[j]); }
    return { t: tr.t, x, a, b, bodyF, bodyR, wheelF, wheelR, rf, rr, theta: c.theta, rs, rz,
      zr: finiteRange(bodyF.concat(bodyR, rf, rr)) };
  },
  draw(ctx, w, h, sc, time) {
    sky(ctx, w, h, "#1e2530", "#39424f");
    const L = sc.a + sc.b, view = Math.max(12, 2.2 * L), k = w / view;
    const mag = Math.min(8, 0.25 * h / Math.max(1e-3, sc.zr[1] - sc.zr[0]) / k * 4) || 1;
    const s0 = ms.lerpAt(sc.t, sc.x, time), base = h * 0.72;
    const X = s => w * 0.5 + (s - (s0 - sc.a)) * k, Y = y => base - y * k * mag;   // the CG in the middle
    ctx.strokeStyle = "#aaa"; ctx.lineWidth = 3; ctx.fillStyle = "#2b2b2b"; ctx.beginPath(); ctx.moveTo(0, h);
    for (let j = 0; j < sc.rs.length; j++) { const px = X(sc.rs[j]); if (px < -20 || px > w + 20) continue; ctx.lineTo(px, Y(sc.rz[j] || 0)); }
    ctx.lineTo(w, h); ctx.closePath(); ctx.fill(); ctx.stroke();
    const R = 0.33 * k, at = arr => ms.lerpAt(sc.t, arr, time) || 0;
    const wheels = [[X(s0), Y(at(sc.wheelF)) - R, Y(at(sc.bodyF)) - 1.1 * k], [X(s0 - L), Y(at(sc.wheelR)) - R, Y(at(sc.bodyR)) - 1.1 * k]];
    for (const [px, wy, by] of wheels) {
      ctx.fillStyle = "#111"; ctx.strokeStyle = "#777"; ctx.lineWidth = 3;
      ctx.beginPath(); ctx.arc(px, wy, R, 0, 7); ctx.fill(); ctx.stroke();
      ctx.strokeStyle = "#f0b429"; ctx.lineWidth = 2; ctx.beginPath(); const m = 8, t0 = by + 0.1 * k;
      for (let j = 0; j <= m; j++) ctx.lineTo(px + (j % 2 ? 8 : -8) * (j && j < m ? 1 : 0), t0 + (wy - t0) * j / m);
      ctx.stroke();
    }
    // the body: a beam through the two strut tops (its pitch drawn with the heights' magnification)
    const [fx, , fy] = wheels[0], [rx, , ry] = wheels[1], ang = Math.atan2(fy - ry, fx - rx), len = Math.hypot(fx - rx, fy - ry);
    ctx.save(); ctx.translate((fx + rx) / 2, (fy + ry) / 2); ctx.rotate(ang);
    const over = 0.9 * k;
    ctx.fillStyle = "#c0392b"; ctx.fillRect(-len / 2 - over, -0.55 * k, len + 2 * over, 0.65 * k);
    ctx.fillStyle = "#7fb3d5"; ctx.fillRect(-len / 2 + 0.1 * len, -1.0 * k, 0.65 * len, 0.45 * k);
    ctx.restore();
    const th = at(sc.theta), r = at(sc.rf);
    ctx.canvas.dataset.wheels = "2"; ctx.canvas.dataset.pitchDeg = (th * 180 / Math.PI).toFixed(3);
    const deg = v => ms.fmt(v * 180 / Math.PI, 2);
    label(ctx, `t ${ms.fmt(time, 2)} s   pitch ${deg(th)}° (${deg(sc.theta[0])}° at rest; nose up +)   road ${ms.fmt(r * 1000, 1)} mm   (heights ×${ms.fmt(mag, 1)})`, 10, 20, 12);
  },
};

// ---------------------------------------------------------------- EVEL: the jump over the model's own course
ms.scenes.jump = {
  prepare(payload) {
    const tr = payload.trajectory, c = tr.columns, s = payload.summary || {};
    const xk = ms.pick(c, ["x", "x_m", "distance"], Object.keys(c)[0]);
    const yk = ms.pick(c, ["z", "y", "height", "altitude"], Object.keys(c)[1]);
    const course = (payload.meta || {}).course || null;
    return { t: tr.t, x: c[xk], y: c[yk], xr: finiteRange(c[xk]), yr: finiteRange(c[yk]), course, summary: s };
  },
  draw(ctx, w, h, s, time) {
    sky(ctx, w, h, "#f6b26b", "#fce5cd");
    const co = s.course;
    const end = co ? co.ramp_end : s.xr[1];
    const x0 = Math.min(s.xr[0], -12) - 3, x1 = Math.max(s.xr[1], end) + 12;
    const lo = co && co.height < 0 ? Math.max(co.height, -40) : 0;
    const ymax = Math.max(s.yr[1], co ? co.lip : 5, 5) * 1.15;
    const k = Math.min(w / (x1 - x0), (h * 0.85) / (ymax - lo)), base = h * 0.92 + lo * k;
    const X = x => (x - x0) * k, Y = y => base - y * k;
    s.view = { X, Y, k };  // for effects drawn over the scene (the EVEL page's crash)
    // the ground profile the server's model used (take-off ramp, obstacles or canyon, landing ramp)
    if (co && co.profile) {
      ctx.fillStyle = "#8d6e63"; ctx.beginPath(); ctx.moveTo(X(x0), h);
      for (const [px, pz] of co.profile) { if (px > x1 + 50) break; ctx.lineTo(X(Math.max(px, x0)), Y(Math.max(pz, lo - 5))); }
      ctx.lineTo(X(x1), Y(0)); ctx.lineTo(X(x1), h); ctx.closePath(); ctx.fill();
      if (co.obstacle !== "canyon") {
        ctx.fillStyle = co.obstacle === "cars" ? "#1565c0" : "#f9a825"; ctx.strokeStyle = "#333";
        for (let j = 0; j < co.count; j++) { const xa = X(co.first + j * co.unit + 0.15), xb = X(co.first + (j + 1) * co.unit - 0.15);
          ctx.fillRect(xa, Y(co.height), xb - xa, co.height * k); ctx.strokeRect(xa, Y(co.height), xb - xa, co.height * k); }
      } else { label(ctx, "Snake River Canyon", X((co.first + co.last) / 2) - 60, Y(0) + 20, 13, "#fff"); }
    } else { ctx.fillStyle = "#8d6e63"; ctx.fillRect(0, Y(0), w, h - Y(0)); }
    const i = ms.indexAt(s.t, time);
    ctx.strokeStyle = "rgba(0,0,0,.45)"; ctx.setLineDash([5, 5]); ctx.beginPath();
    for (let j = 0; j <= i; j++) j ? ctx.lineTo(X(s.x[j]), Y(s.y[j])) : ctx.moveTo(X(s.x[j]), Y(s.y[j])); ctx.stroke(); ctx.setLineDash([]);
    const x = ms.lerpAt(s.t, s.x, time), y = ms.lerpAt(s.t, s.y, time), r = Math.max(4, Math.min(10, 0.9 * k));
    ctx.fillStyle = "#212121"; ctx.beginPath(); ctx.arc(X(x) - r, Y(y) - r, r * 0.8, 0, 7); ctx.arc(X(x) + r, Y(y) - r, r * 0.8, 0, 7); ctx.fill();
    ctx.fillStyle = "#b71c1c"; ctx.fillRect(X(x) - r, Y(y) - 2.6 * r, 2 * r, r); ctx.beginPath(); ctx.arc(X(x), Y(y) - 3.2 * r, r * 0.55, 0, 7); ctx.fill();
    label(ctx, `t ${ms.fmt(time, 2)} s   x ${ms.fmt(x, 1)} m   height ${ms.fmt(y, 1)} m`, 10, 20, 13, "#222");
  },
};

// ---------------------------------------------------------------- the LEM (home-page preview and replays)
ms.scenes.lander = {
  prepare(payload) {
    const hsy = payload.history || {};
    return { t: hsy.t || [], alt: hsy.altitude_m || [], rng: hsy.range_m || [], thr: hsy.throttle_v || [], yr: finiteRange(hsy.altitude_m),
      outcome: (payload.verdict || {}).outcome };
  },
  draw(ctx, w, h, s, time) {
    sky(ctx, w, h, "#000", "#0a0a1a");
    const top = Math.max(s.yr[1], 50) * 1.1, k = (h - 30) / top, base = h - 15;
    ctx.fillStyle = "#777"; ctx.fillRect(0, base, w, h - base);
    ctx.fillStyle = "#f0b429"; ctx.fillRect(w / 2 - 15, base - 2, 30, 3);
    const alt = ms.lerpAt(s.t, s.alt, time) || 0, r = ms.lerpAt(s.t, s.rng, time) || 0, th = ms.lerpAt(s.t, s.thr, time) || 0;
    ms.drawLEM(ctx, w / 2 - r * k, base - alt * k, 10, th, 0);
    label(ctx, `altitude ${ms.fmt(alt, 0)} m`, 8, 16, 12);
    if (s.outcome && time >= s.t[s.t.length - 1]) label(ctx, s.outcome, w / 2 - 20, 34, 14, "#f0b429");
  },
};
ms.drawLEM = function (ctx, x, y, size, throttle, side) {
  const s = size;
  if (throttle > 0.01) {  // flame
    const len = s * (0.6 + 2.2 * throttle) * (0.85 + 0.3 * Math.random());
    const g = ctx.createLinearGradient(x, y, x, y + len); g.addColorStop(0, "rgba(255,240,180,.95)"); g.addColorStop(1, "rgba(255,80,0,0)");
    ctx.fillStyle = g; ctx.beginPath(); ctx.moveTo(x - 0.35 * s, y); ctx.lineTo(x + 0.35 * s, y); ctx.lineTo(x, y + len); ctx.closePath(); ctx.fill();
  }
  if (side) {  // side thrusters: positive horizontal thrust pushes left, so the jet points right
    const dir = side > 0 ? 1 : -1, len = s * 1.2 * Math.abs(side);
    ctx.fillStyle = "rgba(200,220,255,.85)"; ctx.beginPath(); ctx.moveTo(x + dir * 0.9 * s, y - 1.05 * s); ctx.lineTo(x + dir * (0.9 * s + len), y - 1.25 * s); ctx.lineTo(x + dir * (0.9 * s + len), y - 0.85 * s); ctx.fill();
  }
  ctx.strokeStyle = "#ccc"; ctx.lineWidth = Math.max(1, s / 8);
  ctx.beginPath(); ctx.moveTo(x - 0.6 * s, y - 0.5 * s); ctx.lineTo(x - 1.0 * s, y); ctx.moveTo(x + 0.6 * s, y - 0.5 * s); ctx.lineTo(x + 1.0 * s, y); ctx.stroke();
  ctx.fillStyle = "#c9a227"; ctx.fillRect(x - 0.7 * s, y - 0.9 * s, 1.4 * s, 0.5 * s);
  ctx.fillStyle = "#ddd"; ctx.beginPath(); ctx.moveTo(x - 0.55 * s, y - 0.9 * s); ctx.lineTo(x - 0.4 * s, y - 1.6 * s); ctx.lineTo(x + 0.4 * s, y - 1.6 * s); ctx.lineTo(x + 0.55 * s, y - 0.9 * s); ctx.fill();
  ctx.fillStyle = "#223"; ctx.fillRect(x - 0.18 * s, y - 1.45 * s, 0.36 * s, 0.25 * s);
};

// ---------------------------------------------------------------- fallback: the first two columns
ms.scenes.generic = {
  prepare(payload) { const c = payload.trajectory.columns, ks = Object.keys(c); return { t: payload.trajectory.t, a: c[ks[0]], name: ks[0], r: finiteRange(c[ks[0]]) }; },
  draw(ctx, w, h, s, time) {
    sky(ctx, w, h, "#0d1117", "#161b22");
    const v = ms.lerpAt(s.t, s.a, time) || 0, span = (s.r[1] - s.r[0]) || 1;
    const y = h - 20 - (v - s.r[0]) / span * (h - 40);
    ctx.fillStyle = "#f0b429"; ctx.beginPath(); ctx.arc(w / 2, y, 8, 0, 7); ctx.fill();
    label(ctx, `${s.name} ${ms.fmt(v)}   t ${ms.fmt(time, 2)} s`, 10, 20, 12);
  },
};
ms.scenes.reference = ms.scenes.generic;

// play a scene in real time (speed x), looping if asked; returns a stop function
ms.play = function (canvas, sceneName, payload, opts) {
  opts = opts || {};
  const sc = ms.scenes[sceneName] || ms.scenes.generic;
  let state;
  try { state = sc.prepare(payload); } catch (e) { state = ms.scenes.generic.prepare(payload); }
  const t = state.t || [0], tEnd = t[t.length - 1] || 1, speed = opts.speed || Math.max(1, tEnd / (opts.maxSeconds || 1e9));
  let start = null, stopped = false;
  function frame(now) {
    if (stopped) return;
    if (start === null) start = now;
    let time = (now - start) / 1000 * speed + (t[0] || 0);
    if (time > tEnd) { if (opts.loop) { start = now; time = t[0] || 0; } else time = tEnd; }
    const { w, h } = ms.fitCanvas(canvas), ctx = canvas.getContext("2d");
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    try { (ms.scenes[sceneName] || ms.scenes.generic).draw(ctx, w, h, state, time); } catch (e) { ms.scenes.generic.draw(ctx, w, h, ms.scenes.generic.prepare(payload), time); }
    if (opts.onFrame) opts.onFrame(time);
    if (time < tEnd || opts.loop) requestAnimationFrame(frame); else if (opts.onEnd) opts.onEnd();
  }
  requestAnimationFrame(frame);
  return () => { stopped = true; };
};
