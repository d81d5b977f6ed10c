// While the models compile in the background (a fresh install: GET /api/status), one line on a
// program's page and on each home-page card says so, and that runs meanwhile are interpreted;
// when its model is compiled the line says "ready" for a few seconds, then goes.
"use strict";
ms.build = (function () {
  let last = null, timer = null;
  const was = {};
  const busy = s => !!s && (s.state === "compiling" || s.state === "queued");
  const here = () => {
    const path = location.pathname.replace(/\/+$/, "") || "/";
    for (const [name, s] of Object.entries(last.programs)) if (s.page === path || path === `/study/${name}`) return name;
    return null;
  };
  function line(el, s, name, text, cold) {
    if (busy(s) || (cold && s && s.state === "cold")) { el.textContent = text; el.className = `build-status ${s.state}`; el.hidden = false; }
    else if (s && s.state === "ready" && busy({ state: was[name] })) {
      el.textContent = text; el.className = "build-status ready"; el.hidden = false;
      setTimeout(() => { el.hidden = true; }, 5000);
    } else if (!(s && s.state === "ready" && el.classList.contains("ready"))) el.hidden = true;
  }
  function pageLine() {
    let el = document.getElementById("build-status");
    if (!el) {
      const h1 = document.querySelector("main h1");
      if (!h1) return null;
      const lead = h1.nextElementSibling && h1.nextElementSibling.classList.contains("lead") ? h1.nextElementSibling : h1;
      el = ms.el("p", { id: "build-status", class: "build-status", hidden: true });
      lead.after(el);
    }
    return el;
  }
  function render() {
    if (!last) return;
    const name = here();
    if (name) { const el = pageLine(); if (el) line(el, last.programs[name], name, last.programs[name].message, true); }
    for (const [n, s] of Object.entries(last.programs)) {
      const card = document.getElementById(`card-${n}`);
      if (!card) continue;
      let el = card.querySelector(".build-status");
      if (!el) { el = ms.el("span", { class: "build-status", hidden: true }); card.append(el); }
      line(el, s, n, s.short);
    }
  }
  async function poll() {
    clearTimeout(timer);
    try { last = await ms.api("/api/status"); } catch (e) { return; }
    render();
    for (const [n, s] of Object.entries(last.programs)) was[n] = s.state;
    const name = here();  // (a cold model starts building with its first run)
    if (last.building) timer = setTimeout(poll, 1500);
    else if (name && last.programs[name].state === "cold") timer = setTimeout(poll, 4000);
  }
  const first = poll();  // (loaded at the end of the page's body: its elements are there)
  // running(el, name): el says a run is on the server, and that it is interpreted while the model compiles
  function running(el, name) {
    const plain = "running on the server…";
    const text = () => (last && busy(last.programs[name]) ? "running on the server, interpreted while the model compiles…" : plain);
    el.textContent = text();
    first.then(() => { if (el.textContent === plain) el.textContent = text(); });
  }
  return { render, refresh: poll, running, building: name => !!(last && busy(last.programs[name])) };
})();
