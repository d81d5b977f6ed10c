// Gamepad API: standard pads map the right trigger (or left stick) to throttle and a stick to side thrust;
// other pads are calibrated once (rest, then each control pushed fully) and remembered by id.
"use strict";
const pad = { index: null, id: "", deadzone: 0.15, source: "trigger", lastTrigger: null, calib: null, wizard: null };
pad.list = () => { try { return [...(navigator.getGamepads ? navigator.getGamepads() : [])].filter(Boolean); } catch (e) { return []; } };
pad.dz = v => { const a = Math.abs(v); return a < pad.deadzone ? 0 : Math.sign(v) * Math.min(1, (a - pad.deadzone) / (1 - pad.deadzone)); };
pad.loadCalib = id => { try { return JSON.parse(localStorage.getItem("motionsim.pad." + id) || "null"); } catch (e) { return null; } };
pad.saveCalib = (id, c) => { try { localStorage.setItem("motionsim.pad." + id, JSON.stringify(c)); } catch (e) { /* private mode */ } };
pad.current = () => { const l = pad.list(); return pad.index === null ? null : l.find(p => p.index === pad.index) || null; };
// returns {connectedNow, anyButton, pauseButton, throttle (null = untouched), horizontal (null = untouched), ramp}
pad.poll = function () {
  const out = { connectedNow: false, anyButton: false, pauseButton: false, throttle: null, horizontal: null, ramp: 0 };
  if (pad.index === null) {
    for (const p of pad.list()) if (p.buttons.some(b => b.pressed || b.value > 0.5)) {
      pad.index = p.index; pad.id = p.id; pad.calib = pad.loadCalib(p.id); out.connectedNow = true; break;
    }
    if (pad.index === null) return out;
  }
  const p = pad.current();
  if (!p) { pad.index = null; return out; }
  out.anyButton = p.buttons.some((b, i) => i !== 6 && i !== 7 && i !== 9 && b.pressed);
  out.pauseButton = !!(p.buttons[9] && p.buttons[9].pressed);   // Start (standard mapping): pause / resume
  const read = (src) => src.type === "axis" ? (p.axes[src.index] || 0) : ((p.buttons[src.index] || {}).value || 0);
  if (pad.calib) {
    const c = pad.calib;
    const th = (read(c.throttle) - c.throttle.rest) / ((c.throttle.full - c.throttle.rest) || 1);
    out.throttle = Math.max(0, Math.min(1, th));
    if (pad.lastTrigger !== null && Math.abs(out.throttle - pad.lastTrigger) < 0.01) out.throttle = null; else pad.lastTrigger = out.throttle;
    const h = pad.dz((read(c.horizontal) - c.horizontal.rest) / ((c.horizontal.left - c.horizontal.rest) || 1));
    out.horizontal = h === 0 ? null : Math.max(-1, Math.min(1, h));
    return out;
  }
  if (pad.source === "trigger") {
    const v = p.buttons[7] ? p.buttons[7].value : 0;
    if (pad.lastTrigger === null || Math.abs(v - pad.lastTrigger) >= 0.01) { out.throttle = v; pad.lastTrigger = v; }
    const hx = pad.dz(p.axes[0] || 0) || pad.dz(p.axes[2] || 0);
    out.horizontal = hx === 0 ? null : -hx;  // stick right = thrust toward the right = negative (positive pushes left)
  } else {
    out.ramp = -pad.dz(p.axes[1] || 0);    // stick up raises the throttle
    const hx = pad.dz(p.axes[2] || 0) || pad.dz(p.axes[0] || 0) * (Math.abs(p.axes[1] || 0) < 0.5 ? 1 : 0);
    out.horizontal = hx === 0 ? null : -hx;
  }
  return out;
};
pad.snapshot = p => ({ axes: [...p.axes], buttons: p.buttons.map(b => b.value) });
pad.biggest = (rest, now) => {
  let best = null;
  now.axes.forEach((v, i) => { const d = Math.abs(v - rest.axes[i]); if (!best || d > best.d) best = { type: "axis", index: i, rest: rest.axes[i], val: v, d }; });
  now.buttons.forEach((v, i) => { const d = Math.abs(v - rest.buttons[i]); if (!best || d > best.d) best = { type: "button", index: i, rest: rest.buttons[i], val: v, d }; });
  return best;
};
