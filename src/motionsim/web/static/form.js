// A parameter form generated from the model's Params (unit, range, help, choices) as the server describes them.
"use strict";
// Fields marked advanced (constants of nature or of the listing) go in an "Advanced" fold.
ms.buildForm = function (form, params) {
  form.innerHTML = "";
  let fold = null;
  for (const p of params) {
    let input;
    if (p.choices) {
      input = ms.el("select", { name: p.name });
      if (p.default === null) input.append(ms.el("option", { value: "", text: "(none)" }));
      for (const c of p.choices) input.append(ms.el("option", { value: String(c), text: String(c) }));
      input.value = p.default === null ? "" : String(p.default);
    } else if (p.type === "bool") {
      input = ms.el("input", { type: "checkbox", name: p.name, checked: !!p.default });
    } else if (p.type === "float" || p.type === "int") {
      input = ms.el("input", { type: "number", name: p.name, step: p.type === "int" ? "1" : "any", min: p.lo, max: p.hi,
        value: p.default === null ? "" : p.default, placeholder: p.default === null ? "none" : "" });
    } else {
      input = ms.el("input", { type: "text", name: p.name, value: p.default === null ? "" : (Array.isArray(p.default) ? p.default.join(",") : p.default) });
    }
    input.dataset.kind = p.choices ? "choice" : p.type;
    input.title = `${p.help}${p.unit ? " [" + p.unit + "]" : ""}${p.lo !== null || p.hi !== null ? `, ${p.lo ?? "-∞"} … ${p.hi ?? "∞"}` : ""}`;
    const row = ms.el("label", { title: input.title, "data-field": p.name }, ms.el("span", { text: p.label || p.name }), input);
    if (p.advanced) {
      if (!fold) fold = ms.el("details", { class: "advanced" }, ms.el("summary", { text: "Advanced" }));
      fold.append(row);
    } else form.append(row);
  }
  if (fold) form.append(fold);
};
ms.readForm = function (form, params) {
  const out = {};
  for (const p of params) {
    const input = form.elements[p.name];
    if (!input) continue;
    const kind = input.dataset.kind;
    if (kind === "bool") out[p.name] = input.checked;
    else if (kind === "choice" && input.value === "" && p.default === null) out[p.name] = null;
    else if (kind === "choice") { const c = p.choices.find(c => String(c) === input.value); out[p.name] = c === undefined ? input.value : c; }
    else if (kind === "float" || kind === "int") { if (input.value === "") { if (p.default === null) out[p.name] = null; } else out[p.name] = Number(input.value); }
    else if (kind === "list") out[p.name] = input.value.split(",").map(s => s.trim()).filter(Boolean).map(s => isNaN(Number(s)) ? s : Number(s));
    else { if (input.value !== "" || p.default !== null) out[p.name] = input.value; }
  }
  return out;
};
ms.setForm = function (form, values) {
  for (const [k, v] of Object.entries(values || {})) {
    const input = form.elements[k];
    if (!input) continue;
    if (input.type === "checkbox") input.checked = !!v; else input.value = v === null ? "" : (Array.isArray(v) ? v.join(",") : v);
    const fold = input.closest("details");   // a preset that sets an advanced field shows it
    if (fold) fold.open = true;
  }
};
ms.markErrors = function (form, err) {
  for (const el of form.querySelectorAll(".bad")) el.classList.remove("bad");
  for (const f of ms.errorFields(err)) {
    const input = form.elements[f];
    if (input) { input.classList.add("bad"); const fold = input.closest("details"); if (fold) fold.open = true; }
  }
};
ms.fillMethods = function (select) {
  for (const m of ["", "euler", "semi-implicit-euler", "heun", "seed-pc2", "rk4", "seed-abm4", "seed-abm4-rk4start", "dopri5"])
    select.append(ms.el("option", { value: m, text: m || "model's default" }));
};
