"use strict";
(async function () {
  const cards = document.getElementById("cards");
  const info = await ms.api("/api/programs");
  const order = ["lander", "jump", "suspension", "rocket", "boat"];
  for (const name of order) {
    const p = info.programs.find(q => q.name === name);
    if (!p) continue;
    const cv = ms.el("canvas", { "data-program": name });
    const card = ms.el("a", { class: "card", href: p.page, id: `card-${name}` }, cv, ms.el("h3", { text: p.title }), ms.el("p", { text: p.blurb }));
    cards.append(card);
    preview(name, cv).catch(e => card.append(ms.el("span", { class: "na", text: "preview: " + e.message })));
  }
  if (ms.build) ms.build.render();  // (the models' build line on each card: status.js)
  async function preview(name, cv) {
    const data = await ms.api(`/api/${name}/preview`);
    const t = (data.trajectory ? data.trajectory.t : (data.history || {}).t) || [0];
    ms.play(cv, name, data, { loop: true, maxSeconds: 8 });
  }
})();
