// motionsim web: shared helpers.  The server computes; these functions only fetch and draw.
"use strict";
const ms = {};
ms.api = async function (path, body, opts) {
  const init = body === undefined ? {} : { method: "POST", headers: { "content-type": "application/json" }, body: JSON.stringify(body) };
  const r = await fetch(path, Object.assign(init, opts || {}));
  const type = r.headers.get("content-type") || "";
  const data = type.includes("json") ? await r.json() : await r.text();
  if (!r.ok) { const e = new Error(ms.errorText(data)); e.status = r.status; e.data = data; throw e; }
  return data;
};
ms.errorText = function (data) {
  if (data && Array.isArray(data.detail)) return data.detail.map(d => d.msg).join("\n");
  if (data && data.detail) return String(data.detail);
  return String(data);
};
ms.errorFields = function (err) {
  const out = [];
  if (err && err.data && Array.isArray(err.data.detail)) for (const d of err.data.detail) if (d.field) out.push(d.field.split(".").pop());
  return out;
};
ms.fmt = function (v, digits) {
  if (v === null || v === undefined) return "–";
  if (typeof v === "number") {
    if (!isFinite(v)) return "–";
    const a = Math.abs(v);
    if (a < 1e-9) v = 0;   // rounding noise is no result: zero is zero (the server tidies figures the same way)
    if (Number.isInteger(v) && digits === undefined && a < 1e15) return String(v);
    let s;
    if (digits !== undefined) s = a >= 1e9 ? v.toExponential(3) : v.toFixed(digits);
    else if (a < 1e-3 || a >= 1e6) s = v.toExponential(3);
    else s = v.toFixed(a >= 100 ? 1 : a >= 10 ? 2 : 3);
    return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s;
  }
  if (typeof v === "boolean") return v ? "yes" : "no";
  if (Array.isArray(v)) return v.map(x => ms.fmt(x)).join(", ");
  if (typeof v === "object") return JSON.stringify(v);
  return String(v);
};
// the words the server made for a name (core/labels.py); the name itself only if it sent none
ms.label = function (key, labels) { return (labels && labels[key]) || key.replace(/_/g, " "); };
ms.el = function (tag, attrs, ...kids) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") e.className = v; else if (k === "text") e.textContent = v;
    else if (k.startsWith("on")) e.addEventListener(k.slice(2), v); else if (v !== null && v !== undefined && v !== false) e.setAttribute(k, v === true ? "" : v);
  }
  for (const k of kids) e.append(k);
  return e;
};
ms.nav = function () {
  const links = [["/", "Home"], ["/lander", "Lander"], ["/evel", "EVEL"], ["/suspension", "Suspension"], ["/rocket", "Rocket"], ["/boat", "Boat"],
    ["/study/suspension", "Compare"], ["/study/rocket", "Best angle"], ["/study/boat", "RAO"], ["/openapi.json", "API"]];
  const nav = document.querySelector("header.top nav");
  if (!nav) return;
  for (const [href, text] of links) nav.append(ms.el("a", { href, text, class: location.pathname === href ? "here" : "" }));
};
ms.figures = function (container, summary, skip, labels) {
  container.innerHTML = "";
  for (const [k, v] of Object.entries(summary || {})) {
    if (skip && skip.includes(k)) continue;
    if (v !== null && typeof v === "object" && !Array.isArray(v)) continue;
    if (Array.isArray(v) && (v.length === 0 || v.some(x => x !== null && typeof x === "object"))) continue;
    container.append(ms.el("div", { class: "figure", "data-key": k }, ms.el("div", { class: "k", text: ms.label(k, labels) }), ms.el("div", { class: "v", text: ms.fmt(v) })));
  }
};
// first column whose name matches one of the candidates (exact, then prefix)
ms.pick = function (cols, cands, fallback) {
  const names = Object.keys(cols || {});
  for (const c of cands) if (names.includes(c)) return c;
  for (const c of cands) { const n = names.find(n => n.toLowerCase().startsWith(c.toLowerCase())); if (n) return n; }
  return fallback === undefined ? null : fallback;
};
ms.fitCanvas = function (cv) {
  const r = cv.getBoundingClientRect(), d = window.devicePixelRatio || 1;
  const w = Math.max(10, Math.round(r.width * d)), h = Math.max(10, Math.round(r.height * d));
  if (cv.width !== w || cv.height !== h) { cv.width = w; cv.height = h; }
  return { w, h, d };
};
ms.plotLayout = function (extra) {
  return Object.assign({ paper_bgcolor: "#161b22", plot_bgcolor: "#0d1117", font: { color: "#e6edf3", size: 12 },
    margin: { l: 60, r: 20, t: 30, b: 45 }, legend: { orientation: "h" } }, extra || {});
};
ms.download = function (name, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type: type || "text/csv" }));
  const a = ms.el("a", { href: url, download: name }); document.body.append(a); a.click(); a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
};
document.addEventListener("DOMContentLoaded", ms.nav);
