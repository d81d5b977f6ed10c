// The lander's sound (Web Audio API): the engine's roar with the throttle, a low-fuel beep, the touchdown's
// thump and the crash; one master gain, muted by the page's button (remembered in localStorage).
"use strict";
ms.landerSound = (function () {
  const KEY = "motionsim.lander.muted", VOLUME = 0.7;
  let ctx = null, master = null, engGain = null, engFilter = null, noise = null, lastBeep = 0;
  let muted = false;
  try { muted = localStorage.getItem(KEY) === "1"; } catch (e) { /* private mode */ }
  const played = [];
  function init() {   // on a user's gesture (browsers start audio only then)
    if (ctx) { if (ctx.state === "suspended") ctx.resume(); return; }
    const AC = window.AudioContext || window.webkitAudioContext; if (!AC) return;
    ctx = new AC(); master = ctx.createGain(); master.gain.value = muted ? 0 : VOLUME; master.connect(ctx.destination);
    noise = ctx.createBuffer(1, ctx.sampleRate * 2, ctx.sampleRate);
    const d = noise.getChannelData(0); for (let i = 0; i < d.length; i++) d[i] = Math.random() * 2 - 1;
    const src = ctx.createBufferSource(); src.buffer = noise; src.loop = true;
    engFilter = ctx.createBiquadFilter(); engFilter.type = "lowpass"; engFilter.frequency.value = 200;
    engGain = ctx.createGain(); engGain.gain.value = 0;
    src.connect(engFilter); engFilter.connect(engGain); engGain.connect(master); src.start();
  }
  function engine(thr) {
    if (!ctx) return;
    const t = ctx.currentTime;
    engGain.gain.setTargetAtTime(0.45 * Math.max(0, Math.min(1, thr)), t, 0.05);
    engFilter.frequency.setTargetAtTime(180 + 1400 * thr, t, 0.05);
  }
  function burst(dur, freq, gain, sweep) {   // a noise burst through a low-pass filter, decaying
    if (!ctx) return;
    const t = ctx.currentTime, src = ctx.createBufferSource(), f = ctx.createBiquadFilter(), g = ctx.createGain();
    src.buffer = noise; f.type = "lowpass"; f.frequency.setValueAtTime(freq, t);
    if (sweep) f.frequency.exponentialRampToValueAtTime(Math.max(40, freq * sweep), t + dur);
    g.gain.setValueAtTime(gain, t); g.gain.exponentialRampToValueAtTime(0.001, t + dur);
    src.connect(f); f.connect(g); g.connect(master); src.start(t); src.stop(t + dur + 0.05);
  }
  function tone(freq, dur, gain, type) {
    if (!ctx) return;
    const t = ctx.currentTime, o = ctx.createOscillator(), g = ctx.createGain();
    o.type = type || "square"; o.frequency.value = freq; g.gain.setValueAtTime(gain, t); g.gain.exponentialRampToValueAtTime(0.001, t + dur);
    o.connect(g); g.connect(master); o.start(t); o.stop(t + dur + 0.02);
  }
  const note = what => { played.push(what); if (played.length > 50) played.shift(); };
  return {
    init, engine,
    lowFuel(on, now) { if (on && now - lastBeep > 900) { lastBeep = now; tone(880, 0.12, 0.25); note("beep"); } },
    touchdown() { burst(0.35, 300, 0.9); tone(70, 0.3, 0.6, "sine"); note("touchdown"); },
    crash() { burst(1.8, 2500, 1.0, 0.04); tone(45, 0.8, 0.8, "sawtooth"); note("crash"); },
    stop() { engine(0); },
    get muted() { return muted; },
    setMuted(m) {
      muted = !!m; try { localStorage.setItem(KEY, muted ? "1" : "0"); } catch (e) { /* private mode */ }
      if (master) { master.gain.cancelScheduledValues(0); master.gain.value = muted ? 0 : VOLUME; }
    },
    state: () => ({ muted, running: ctx ? ctx.state : "none", gain: master ? master.gain.value : null,
      engine: engGain ? engGain.gain.value : 0, played: played.slice() }),
  };
})();
