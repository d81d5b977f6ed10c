// The words a newcomer does not know (Program.terms, as /api/programs sends them): a "Terms" block
// after `anchor`, and each term's text as the tooltip of the form fields (data-field) and key figures
// (data-key) it names, inside `roots`, kept when the page rebuilds them.
"use strict";
ms.terms = function (prog, anchor, ...roots) {
  const terms = (prog && prog.terms) || [];
  if (!terms.length || !anchor) return null;
  const dl = ms.el("dl");
  for (const t of terms) dl.append(ms.el("dt", { text: t.term }), ms.el("dd", { text: t.text }));
  const block = ms.el("details", { class: "terms", id: "terms" },
    ms.el("summary", {}, "Terms", ms.el("span", { class: "muted", text: `${terms.length} words · or hover a dotted label` })), dl);
  anchor.after(block);
  const byKey = new Map();
  for (const t of terms) for (const k of t.keys || []) byKey.set(k, [...(byKey.get(k) || []), t]);
  const mark = root => {
    for (const el of root.querySelectorAll("[data-field]:not([data-term]), [data-key]:not([data-term])")) {
      const ts = byKey.get(el.dataset.field || el.dataset.key);
      if (!ts) continue;
      const note = ts.map(t => `${t.term}: ${t.text}`).join("\n");
      el.title = el.title ? `${el.title}\n\n${note}` : note;
      el.dataset.term = ts.map(t => t.term).join(", ");
    }
  };
  for (const r of roots) {
    if (!r) continue;
    mark(r);
    new MutationObserver(() => mark(r)).observe(r, { childList: true, subtree: true });
  }
  return block;
};
