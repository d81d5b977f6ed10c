// The dispersion page: sends the study, draws the landing points and the ellipses the server computed.
"use strict";
(function () {
  const $ = id => document.getElementById(id);
  const num = id => { const v = $(id).value.trim(); return v === "" ? null : Number(v); };
  const SPREADS = ["wind_sd", "wind_dir_sd_deg", "angle_sd_deg", "thrust_sd", "mass_sd", "cd_sd"];
  const FIGURES = [["mean_landing_x_m", "mean landing x (m)"], ["mean_landing_y_m", "mean landing y (m)"],
    ["mean_landing_distance_m", "mean landing distance (m)"], ["max_distance_from_pad_m", "largest distance (m)"],
    ["distance_95pct_m", "95 % land within (m)"], ["ellipse_1sigma_semi_major_m", "1-sigma semi-major (m)"],
    ["ellipse_1sigma_semi_minor_m", "1-sigma semi-minor (m)"], ["inside_1sigma", "inside 1 sigma"],
    ["ellipse_2sigma_semi_major_m", "2-sigma semi-major (m)"], ["ellipse_2sigma_semi_minor_m", "2-sigma semi-minor (m)"],
    ["inside_2sigma", "inside 2 sigma"], ["ellipse_angle_deg", "major axis from +x (deg)"],
    ["mean_apogee_m", "mean apogee (m)"], ["sd_apogee_m", "apogee sd (m)"], ["landed", "flights landed"]];

  function request() {
    const params = { wind_mps: num("wind_mps"), angle_deg: num("angle_deg"), motor: $("motor").value.trim() };
    if (num("parachute_diameter_m") !== null) params.parachute_diameter_m = num("parachute_diameter_m");
    const spreads = {};
    for (const s of SPREADS) if (num(s) !== null) spreads[s] = num(s);
    return { params, samples: num("samples"), seed: num("seed"), spreads };
  }

  function draw(r) {
    const traces = [{ x: r.x_m, y: r.y_m, mode: "markers", type: "scatter", name: "landings", marker: { size: 4, opacity: 0.6 } }];
    const colors = { 1: "#d62728", 2: "#ff7f0e" };
    for (const e of r.ellipses) traces.push({ x: e.x_m, y: e.y_m, mode: "lines", name: e.sigma + "-sigma ellipse",
      line: { color: colors[e.sigma], width: 2 }, fill: "toself", opacity: 0.5 });
    traces.push({ x: [r.mean[0]], y: [r.mean[1]], mode: "markers", name: "mean landing point", marker: { symbol: "x", size: 11, color: "black" } });
    traces.push({ x: [0], y: [0], mode: "markers", name: "launch pad", marker: { symbol: "triangle-up", size: 12, color: "black" } });
    Plotly.react($("plot"), traces, { title: r.summary.landed + " of " + r.summary.samples + " flights", height: 560,
      xaxis: { title: "x (m) along the mean wind, + upwind (the wind blows toward -x)" },
      yaxis: { title: "y (m) across the wind", scaleanchor: "x" }, margin: { t: 40 } }, { responsive: true });
    const rows = FIGURES.map(([k, w]) => "<tr><th>" + w + "</th><td>" + ms.fmt(r.summary[k]) + "</td></tr>").join("");
    $("figures").innerHTML = "<table>" + rows + "</table><p class='muted'>" + r.frame + "</p>";
  }

  async function go() {
    $("error").textContent = ""; $("status").textContent = "flying…"; $("go").disabled = true;
    try { draw(await ms.api("/api/rocket/dispersion", request())); $("status").textContent = ""; }
    catch (e) { $("error").textContent = e.message; $("status").textContent = ""; }
    finally { $("go").disabled = false; }
  }
  $("go").addEventListener("click", go);
})();
