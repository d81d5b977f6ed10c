// EVEL's ending, drawn over the jump scene after the server's trajectory has been played: a crash
// (the wreck's parts thrown from the touchdown point the server computed, along its last velocity,
// a flash and a shake) or a clean landing (dust).  The parts are a picture, not the model: they
// fly in screen pixels under a fixed pull and fade; no number of the jump comes from here.
"use strict";
ms.evel = {};
ms.evel.DURATION = 1.6;  // s of wall time the ending lasts

ms.evel.ending = function (canvas, payload, opts) {
  opts = opts || {};
  const sc = ms.scenes.jump, st = sc.prepare(payload), t = st.t, n = t.length;
  const outcome = (payload.summary || {}).outcome, crash = outcome !== "landed";
  const tEnd = t[n - 1], dt = (t[n - 1] - t[n - 2]) || 1;
  const vx = (st.x[n - 1] - st.x[n - 2]) / dt, vz = (st.y[n - 1] - st.y[n - 2]) / dt, v = Math.hypot(vx, vz) || 1;
  let seed = 12345;
  const rand = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
  const colors = ["#b71c1c", "#212121", "#9e9e9e", "#ff8f00", "#5d4037"];
  const parts = [];
  for (let j = 0; j < (crash ? 18 : 10); j++) {
    const a = rand(), b = rand(), c = rand();
    parts.push(crash
      ? { u: (vx / v) * (0.3 + 0.7 * a) + (b - 0.5) * 0.6, w: -(0.4 + 0.8 * b) * Math.abs(vx / v) - 0.3 * c,
        size: 2 + 4 * c, spin: (a - 0.5) * 14, color: colors[j % colors.length] }
      : { u: (a - 0.5) * 0.8, w: -0.15 - 0.25 * b, size: 4 + 6 * c, spin: 0, color: "rgba(141,110,99,.7)" });
  }
  let start = null, stopped = false, frames = 0;
  canvas.dataset.ending = "";
  function frame(now) {
    if (stopped) return;
    if (start === null) start = now;
    const u = Math.min(1, (now - start) / 1000 / ms.evel.DURATION);
    const { w, h } = ms.fitCanvas(canvas), ctx = canvas.getContext("2d");
    const shake = crash ? 9 * (1 - u) * (1 - u) : 0;
    ctx.setTransform(1, 0, 0, 1, shake * Math.sin(now / 23), shake * Math.cos(now / 31));
    sc.draw(ctx, w, h, st, tEnd);
    const view = st.view, px = view.X(st.x[n - 1]), py = view.Y(st.y[n - 1]), reach = Math.min(w, h) * 0.5;
    const big = Math.max(1, w / 400);
    if (crash && u < 0.35) {  // the flash
      const r = reach * 0.25 * (0.3 + u / 0.35), g = ctx.createRadialGradient(px, py, 0, px, py, r);
      g.addColorStop(0, "rgba(255,240,180,.95)"); g.addColorStop(1, "rgba(255,80,0,0)");
      ctx.fillStyle = g; ctx.beginPath(); ctx.arc(px, py, r, 0, 7); ctx.fill();
    }
    ctx.globalAlpha = Math.min(1, 2 * (1 - u));
    for (const p of parts) {
      const s = u * ms.evel.DURATION, x = px + p.u * reach * s, y = py + p.w * reach * s + (crash ? 0.9 : 0.05) * reach * s * s;
      ctx.save(); ctx.translate(x, Math.min(y, h)); ctx.rotate(p.spin * s); ctx.fillStyle = p.color;
      const z = p.size * big;
      if (crash) ctx.fillRect(-z, -z / 2, 2 * z, z);
      else { ctx.beginPath(); ctx.arc(0, 0, z * (1 + 2 * u), 0, 7); ctx.fill(); }
      ctx.restore();
    }
    ctx.globalAlpha = 1;
    if (crash) label(ctx, outcome === "long" || outcome === "hard-landing" ? "OUCH!" : "CRASH!", px - 30, py - reach * 0.3, 22, "#b71c1c");
    else label(ctx, "LANDED!", px - 40, py - reach * 0.3, 22, "#1b5e20");
    frames++;
    if (u < 1) requestAnimationFrame(frame);
    else { ctx.setTransform(1, 0, 0, 1, 0, 0); canvas.dataset.ending = crash ? "crash" : "landing"; if (opts.onEnd) opts.onEnd(frames); }
  }
  requestAnimationFrame(frame);
  return () => { stopped = true; };
};
