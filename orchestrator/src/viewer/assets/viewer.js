// The gait viewer: draws the stick figure(s), the plots and the summary of the runs in the
// page's JSON (see orchestrator/src/viewer/mod.rs for its fields), and moves them with the
// time slider, the buttons and the keys. Plain JavaScript, no framework, no network.
(function () {
  "use strict";

  const data = JSON.parse(document.getElementById("data").textContent);
  const runs = data.runs;
  const html = document.documentElement;

  const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];
  const SIDE_COLOR = { l: "#1f77b4", r: "#d62728" };
  const FORCE_COLOR = { l: "#17becf", r: "#e377c2" };
  const TRUNK_COLOR = "#555";
  const WINTER_COLOR = "rgba(90, 90, 90, 0.35)";
  const COM_COLOR = "#2ca02c";
  const PUSH_COLOR = "#ff7f0e";
  // Metres of arrow per body weight of ground force.
  const FORCE_SCALE = 0.5;
  // Metres of the world shown from the floor up in a figure.
  const VIEW_HEIGHT = 2.3;

  const JOINT_TYPES = ["hip", "knee", "ankle"];
  const QUANTITIES = [
    { key: "angle", name: "angle", unit: "°", winter: true },
    { key: "theta_ref", name: "θref", unit: "°", winter: false },
    { key: "stiffness", name: "k", unit: "N·m/rad", winter: false },
    { key: "damping", name: "b", unit: "N·m·s/rad", winter: false },
  ];
  const PANELS = [];
  QUANTITIES.forEach(function (q) {
    JOINT_TYPES.forEach(function (joint) {
      PANELS.push({
        id: joint + "-" + q.key,
        title: joint + " " + q.name + " (" + q.unit + ")",
        lines: [{ key: joint + "_l." + q.key, side: "l" }, { key: joint + "_r." + q.key, side: "r" }],
        winter: q.winter ? "winter." + joint : null,
        references: [],
        wide: false,
      });
    });
  });
  PANELS.push({
    id: "grf",
    title: "vertical ground force (body weights, filtered)",
    lines: [{ key: "grf_l.bw", side: "l" }, { key: "grf_r.bw", side: "r" }],
    winter: null,
    references: [1.0, 1.5],
    wide: true,
  });

  const first = function (a) { return a[0]; };
  const last = function (a) { return a[a.length - 1]; };
  const tStart = Math.min.apply(null, runs.map(function (r) { return first(r.t); }));
  const tEnd = Math.max.apply(null, runs.map(function (r) { return last(r.t); }));
  const frameStep = Math.min.apply(null, runs.map(function (r) { return r.t.length > 1 ? r.t[1] - r.t[0] : 0.01; }));

  const state = { t: tStart, playing: false, speed: 1, window: 0, dirty: true, digest: false };

  // The frame before t and the fraction of the way to the next.
  function locate(run, t) {
    const times = run.t;
    if (t <= times[0]) return { i: 0, j: 0, f: 0 };
    if (t >= last(times)) return { i: times.length - 1, j: times.length - 1, f: 0 };
    let lo = 0;
    let hi = times.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid] <= t) lo = mid; else hi = mid;
    }
    return { i: lo, j: hi, f: (t - times[lo]) / (times[hi] - times[lo]) };
  }

  function mix(a, b, f) {
    return a.map(function (v, k) { return v + (b[k] - v) * f; });
  }

  // A canvas sized to its box at the screen's resolution; returns its context in CSS pixels.
  function prepare(canvas) {
    const ratio = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(canvas.clientWidth * ratio));
    const h = Math.max(1, Math.round(canvas.clientHeight * ratio));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    const ctx = canvas.getContext("2d");
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.clearRect(0, 0, canvas.clientWidth, canvas.clientHeight);
    return { ctx: ctx, w: canvas.clientWidth, h: canvas.clientHeight };
  }

  function arrow(ctx, x0, y0, x1, y1, color, width) {
    const angle = Math.atan2(y1 - y0, x1 - x0);
    const head = Math.min(10, 0.4 * Math.hypot(x1 - x0, y1 - y0));
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = width;
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1, y1);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(x1, y1);
    ctx.lineTo(x1 - head * Math.cos(angle - 0.4), y1 - head * Math.sin(angle - 0.4));
    ctx.lineTo(x1 - head * Math.cos(angle + 0.4), y1 - head * Math.sin(angle + 0.4));
    ctx.closePath();
    ctx.fill();
  }

  // The floor's height at x: its profile, flat beyond its ends.
  function floorAt(floor, x) {
    if (!floor.length) return 0;
    if (x <= floor[0][0]) return floor[0][1];
    for (let k = 1; k < floor.length; k++) {
      const a = floor[k - 1];
      const b = floor[k];
      if (x <= b[0]) return b[0] > a[0] ? a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0]) : b[1];
    }
    return last(floor)[1];
  }

  // ---- the stick figure -------------------------------------------------------------------

  const figures = runs.map(function (run, k) {
    const box = document.createElement("div");
    box.className = "figure";
    const canvas = document.createElement("canvas");
    canvas.id = "figure-" + k;
    canvas.setAttribute("aria-label", "stick figure of " + run.label);
    box.appendChild(canvas);
    document.getElementById("figures").appendChild(box);
    return canvas;
  });

  function drawFigure(k) {
    const run = runs[k];
    const canvas = figures[k];
    const c = prepare(canvas);
    const ctx = c.ctx;
    const at = locate(run, state.t);
    const pose = mix(run.pose[at.i], run.pose[at.j], at.f);
    const centre = pose[2];
    const scale = c.h / VIEW_HEIGHT;
    const floorHere = floorAt(run.floor, centre);
    const X = function (x) { return c.w / 2 + (x - centre) * scale; };
    const Y = function (y) { return c.h - 0.3 * scale - (y - floorHere) * scale; };
    const left = centre - c.w / 2 / scale;
    const right = centre + c.w / 2 / scale;

    // The floor: its profile over the view, filled below, with a tick every 0.5 m.
    const outline = [[left, floorAt(run.floor, left)]];
    run.floor.forEach(function (p) { if (p[0] > left && p[0] < right) outline.push(p); });
    outline.push([right, floorAt(run.floor, right)]);
    ctx.beginPath();
    outline.forEach(function (p, n) { if (n === 0) ctx.moveTo(X(p[0]), Y(p[1])); else ctx.lineTo(X(p[0]), Y(p[1])); });
    ctx.lineTo(c.w, c.h);
    ctx.lineTo(0, c.h);
    ctx.closePath();
    ctx.fillStyle = "#eee";
    ctx.fill();
    ctx.beginPath();
    outline.forEach(function (p, n) { if (n === 0) ctx.moveTo(X(p[0]), Y(p[1])); else ctx.lineTo(X(p[0]), Y(p[1])); });
    ctx.strokeStyle = "#000";
    ctx.lineWidth = 1.5;
    ctx.stroke();
    ctx.fillStyle = "#555";
    ctx.font = "11px sans-serif";
    ctx.textAlign = "center";
    for (let m = Math.ceil(left * 2) / 2; m <= right; m += 0.5) {
      const y = Y(floorAt(run.floor, m));
      ctx.beginPath();
      ctx.moveTo(X(m), y);
      ctx.lineTo(X(m), y + (Number.isInteger(m) ? 10 : 5));
      ctx.stroke();
      if (Number.isInteger(m)) ctx.fillText(m + " m", X(m), y + 22);
    }

    // The centre of mass: its whole path faint, the part walked darker, a dot where it is.
    if (run.com) {
      const path = function (from, to, style) {
        ctx.beginPath();
        for (let n = from; n <= to; n++) {
          const p = run.com[n];
          if (n === from) ctx.moveTo(X(p[0]), Y(p[1])); else ctx.lineTo(X(p[0]), Y(p[1]));
        }
        ctx.strokeStyle = style;
        ctx.lineWidth = 1.5;
        ctx.stroke();
      };
      path(0, run.com.length - 1, "rgba(44, 160, 44, 0.25)");
      path(0, at.i, "rgba(44, 160, 44, 0.8)");
      const com = mix(run.com[at.i], run.com[at.j], at.f);
      ctx.fillStyle = COM_COLOR;
      ctx.beginPath();
      ctx.arc(X(com[0]), Y(com[1]), 5, 0, 2 * Math.PI);
      ctx.fill();
    }

    // The legs (left first, behind), the trunk and the head.
    const P = function (n) { return [X(pose[2 * n]), Y(pose[2 * n + 1])]; };
    ["l", "r"].forEach(function (side, leg) {
      const b = 2 + 4 * leg;
      const chain = [P(1), P(b), P(b + 1), P(b + 2), P(b + 3), P(b + 1)];
      ctx.strokeStyle = SIDE_COLOR[side];
      ctx.lineWidth = 5;
      ctx.lineJoin = "round";
      ctx.lineCap = "round";
      ctx.beginPath();
      chain.forEach(function (p, n) { if (n === 0) ctx.moveTo(p[0], p[1]); else ctx.lineTo(p[0], p[1]); });
      ctx.stroke();
    });
    const head = P(0);
    const hip = P(1);
    ctx.strokeStyle = TRUNK_COLOR;
    ctx.lineWidth = 7;
    ctx.beginPath();
    ctx.moveTo(hip[0], hip[1]);
    ctx.lineTo(head[0], head[1]);
    ctx.stroke();
    const along = Math.hypot(head[0] - hip[0], head[1] - hip[1]) || 1;
    const radius = 0.1 * scale;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(head[0] + (head[0] - hip[0]) / along * 1.3 * radius, head[1] + (head[1] - hip[1]) / along * 1.3 * radius, radius, 0, 2 * Math.PI);
    ctx.stroke();

    // The ground reaction force at each foot, in body weights (the nearer frame's).
    const frame = run.grf[at.f < 0.5 ? at.i : at.j];
    ctx.font = "12px sans-serif";
    ctx.textAlign = "left";
    ["l", "r"].forEach(function (side, leg) {
      const fx = frame[4 * leg];
      const fy = frame[4 * leg + 1];
      const px = frame[4 * leg + 2];
      const py = frame[4 * leg + 3];
      if (px === null || py === null || Math.hypot(fx, fy) < 0.02) return;
      const x1 = X(px + fx * FORCE_SCALE);
      const y1 = Y(py + fy * FORCE_SCALE);
      arrow(ctx, X(px), Y(py), x1, y1, FORCE_COLOR[side], 3);
      ctx.fillStyle = FORCE_COLOR[side];
      ctx.fillText(Math.hypot(fx, fy).toFixed(2) + " BW", x1 + 4, y1 - 4 + 14 * leg);
    });

    // A push while it acts: an arrow into the middle of the trunk.
    let pushing = false;
    run.pushes.forEach(function (push) {
      if (state.t < push.from_s || state.t > push.to_s + frameStep) return;
      pushing = true;
      const size = Math.hypot(push.force_n[0], push.force_n[1]) || 1;
      const tip = [(head[0] + hip[0]) / 2, (head[1] + hip[1]) / 2];
      const length = 0.6 * scale;
      const tail = [tip[0] - push.force_n[0] / size * length, tip[1] + push.force_n[1] / size * length];
      arrow(ctx, tail[0], tail[1], tip[0], tip[1], PUSH_COLOR, 4);
      ctx.fillStyle = PUSH_COLOR;
      ctx.fillText("push " + size.toFixed(0) + " N", Math.min(tail[0], tip[0]), tail[1] - 8);
    });

    // The label, the time, and the scale of the force arrows.
    ctx.fillStyle = "#222";
    ctx.font = "bold 13px sans-serif";
    ctx.fillText(run.label, 8, 18);
    ctx.font = "12px sans-serif";
    const end = last(run.t);
    ctx.fillText("t = " + state.t.toFixed(2) + " s" + (state.t > end + 1e-9 ? "  (the run ended at " + end.toFixed(2) + " s)" : ""), 8, 34);
    ctx.fillStyle = COM_COLOR;
    ctx.fillText("● centre of mass", 8, 50);
    const bar = FORCE_SCALE * scale;
    arrow(ctx, c.w - bar - 12, 20, c.w - 12, 20, "#777", 2);
    ctx.fillStyle = "#777";
    ctx.fillText("1 body weight", c.w - bar - 12, 38);
    canvas.setAttribute("data-hip-x", centre.toFixed(3));
    canvas.setAttribute("data-pushing", String(pushing));
    // What the figure shows, for a test to compare two times by: only for a time the
    // address gave (it costs a read of the canvas).
    if (state.digest) canvas.setAttribute("data-digest", digest(canvas.toDataURL()));
  }

  // FNV-1a of a string, in hex.
  function digest(text) {
    let hash = 0x811c9dc5;
    for (let n = 0; n < text.length; n++) {
      hash ^= text.charCodeAt(n);
      hash = Math.imul(hash, 0x01000193) >>> 0;
    }
    return hash.toString(16);
  }

  // ---- the plots ----------------------------------------------------------------------------

  const plotBox = document.getElementById("plots");
  // Two runs' readouts do not fit beside a panel's title: they go on a line of their own.
  const MARGIN = { left: 46, right: 10, top: runs.length > 1 ? 30 : 18, bottom: 20 };

  function niceStep(span, count) {
    const raw = span / Math.max(1, count);
    const power = Math.pow(10, Math.floor(Math.log10(raw)));
    const unit = raw / power;
    return power * (unit < 1.5 ? 1 : unit < 3 ? 2 : unit < 7 ? 5 : 10);
  }

  PANELS.forEach(function (panel) {
    const values = [];
    let lines = 0;
    runs.forEach(function (run, k) {
      panel.lines.forEach(function (line) {
        const s = run.series[line.key];
        if (s) { lines++; s.forEach(function (v) { if (v !== null) values.push(v); }); }
      });
      if (panel.winter && k === 0 && run.series[panel.winter]) {
        run.series[panel.winter].forEach(function (v) { if (v !== null) values.push(v); });
      }
    });
    panel.references.forEach(function (v) { values.push(v); });
    let lo = values.length ? Math.min.apply(null, values) : 0;
    let hi = values.length ? Math.max.apply(null, values) : 1;
    if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
    const pad = 0.06 * (hi - lo);
    panel.range = [lo - pad, hi + pad];
    const box = document.createElement("div");
    box.className = "plot" + (panel.wide ? " wide" : "");
    const canvas = document.createElement("canvas");
    canvas.setAttribute("data-panel", panel.id);
    canvas.setAttribute("data-lines", String(lines));
    canvas.setAttribute("aria-label", panel.title);
    box.appendChild(canvas);
    plotBox.appendChild(box);
    panel.canvas = canvas;
    attachScrub(panel);
  });

  // The time span the plots show: the whole run, or a window around t.
  function plotSpan() {
    if (!state.window) return [tStart, tEnd];
    const half = state.window / 2;
    const from = Math.max(tStart, Math.min(state.t - half, tEnd - state.window));
    return [from, Math.min(tEnd, from + state.window)];
  }

  function drawPanel(panel) {
    const c = prepare(panel.canvas);
    const ctx = c.ctx;
    const span = panel.frozen || plotSpan();
    const w = c.w - MARGIN.left - MARGIN.right;
    const h = c.h - MARGIN.top - MARGIN.bottom;
    const lo = panel.range[0];
    const hi = panel.range[1];
    const X = function (t) { return MARGIN.left + (t - span[0]) / (span[1] - span[0] || 1) * w; };
    const Y = function (v) { return MARGIN.top + (hi - v) / (hi - lo) * h; };
    panel.span = span;

    ctx.font = "10px sans-serif";
    ctx.strokeStyle = "#e4e4e4";
    ctx.fillStyle = "#666";
    ctx.lineWidth = 1;
    const yStep = niceStep(hi - lo, 4);
    ctx.textAlign = "right";
    for (let v = Math.ceil(lo / yStep) * yStep; v <= hi; v += yStep) {
      ctx.beginPath();
      ctx.moveTo(MARGIN.left, Y(v));
      ctx.lineTo(MARGIN.left + w, Y(v));
      ctx.stroke();
      ctx.fillText(String(Math.round(v / yStep) * yStep).slice(0, 7), MARGIN.left - 4, Y(v) + 3);
    }
    const tStep = niceStep(span[1] - span[0], panel.wide ? 12 : 5);
    ctx.textAlign = "center";
    for (let t = Math.ceil(span[0] / tStep) * tStep; t <= span[1] + 1e-9; t += tStep) {
      ctx.beginPath();
      ctx.moveTo(X(t), MARGIN.top);
      ctx.lineTo(X(t), MARGIN.top + h);
      ctx.stroke();
      ctx.fillText(String(Math.round(t / tStep * 1000) * tStep / 1000) + " s", X(t), c.h - 6);
    }

    const stroke = function (times, values, color, width, dash) {
      let from = 0;
      while (from < times.length - 1 && times[from + 1] < span[0]) from++;
      ctx.strokeStyle = color;
      ctx.lineWidth = width;
      ctx.setLineDash(dash);
      ctx.beginPath();
      let down = false;
      for (let n = from; n < times.length; n++) {
        const v = values[n];
        if (v === null) { down = false; continue; }
        if (down) ctx.lineTo(X(times[n]), Y(v)); else ctx.moveTo(X(times[n]), Y(v));
        down = true;
        if (times[n] > span[1]) break;
      }
      ctx.stroke();
      ctx.setLineDash([]);
    };
    ctx.save();
    ctx.beginPath();
    ctx.rect(MARGIN.left, MARGIN.top, w, h);
    ctx.clip();
    panel.references.forEach(function (v) { stroke([span[0], span[1]], [v, v], "#000", 1, [2, 3]); });
    if (panel.winter && runs[0].series[panel.winter]) stroke(runs[0].t, runs[0].series[panel.winter], WINTER_COLOR, 5, []);
    runs.forEach(function (run, k) {
      panel.lines.forEach(function (line) {
        const s = run.series[line.key];
        if (s) stroke(run.t, s, SIDE_COLOR[line.side], 1.5, k === 0 ? [] : [6, 3]);
      });
    });
    ctx.restore();

    // The cursor and the values under it.
    ctx.strokeStyle = "#000";
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(X(state.t), MARGIN.top);
    ctx.lineTo(X(state.t), MARGIN.top + h);
    ctx.stroke();
    ctx.fillStyle = "#222";
    ctx.font = "bold 11px sans-serif";
    ctx.textAlign = "left";
    ctx.fillText(panel.title, MARGIN.left, 12);
    ctx.font = "11px sans-serif";
    ctx.textAlign = "right";
    const readout = [];
    runs.forEach(function (run, k) {
      const at = locate(run, state.t);
      panel.lines.forEach(function (line) {
        const s = run.series[line.key];
        if (!s || s[at.i] === null) return;
        const v = s[at.i] + ((s[at.j] === null ? s[at.i] : s[at.j]) - s[at.i]) * at.f;
        readout.push((runs.length > 1 ? String.fromCharCode(65 + k) : "") + line.side.toUpperCase() + " " + v.toFixed(Math.abs(v) < 10 ? 2 : 1));
      });
    });
    ctx.fillText(readout.length ? readout.join("  ") : "not recorded", c.w - MARGIN.right, MARGIN.top - 6);
  }

  // Clicking or dragging on a plot sets the time under the pointer (and pauses).
  function attachScrub(panel) {
    const canvas = panel.canvas;
    const timeAt = function (event) {
      const rect = canvas.getBoundingClientRect();
      const span = panel.frozen || panel.span || plotSpan();
      const x = (event.clientX - rect.left - MARGIN.left) / (rect.width - MARGIN.left - MARGIN.right);
      return span[0] + Math.max(0, Math.min(1, x)) * (span[1] - span[0]);
    };
    canvas.addEventListener("pointerdown", function (event) {
      canvas.setPointerCapture(event.pointerId);
      // The window stays put while dragging, else it would slide under the pointer.
      panel.frozen = panel.span;
      setPlaying(false);
      setTime(timeAt(event));
    });
    canvas.addEventListener("pointermove", function (event) {
      if (panel.frozen) setTime(timeAt(event));
    });
    const release = function () { panel.frozen = null; state.dirty = true; };
    canvas.addEventListener("pointerup", release);
    canvas.addEventListener("pointercancel", release);
  }

  // ---- legend and summary ---------------------------------------------------------------------

  function legend() {
    const parts = [
      "<span style=\"color:" + SIDE_COLOR.l + "\">━ left leg</span>",
      "<span style=\"color:" + SIDE_COLOR.r + "\">━ right leg</span>",
      "<span style=\"color:#999\">▬ Winter's normative right leg (aligned on " + escapeHtml(runs[0].label) + "'s steady heel strike)</span>",
      "<span>┄ 1.0 and 1.5 body weights</span>",
    ];
    if (runs.length > 1) {
      parts.push("<span>solid: " + escapeHtml(runs[0].label) + "</span>");
      parts.push("<span>dashed: " + escapeHtml(runs[1].label) + "</span>");
    }
    // Spaces between the items: the legend wraps there.
    document.getElementById("legend").innerHTML = parts.join(" ");
  }

  function escapeHtml(text) {
    return String(text).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
  }

  function summary() {
    const table = document.getElementById("summary");
    const head = document.createElement("tr");
    head.appendChild(document.createElement("th"));
    runs.forEach(function (run) {
      const th = document.createElement("th");
      th.textContent = run.label;
      head.appendChild(th);
    });
    table.appendChild(head);
    runs[0].summary.forEach(function (row, n) {
      const tr = document.createElement("tr");
      const th = document.createElement("th");
      th.textContent = row[0];
      tr.appendChild(th);
      runs.forEach(function (run) {
        const td = document.createElement("td");
        const other = run.summary[n];
        td.textContent = other && other[0] === row[0] ? other[1] : "—";
        tr.appendChild(td);
      });
      table.appendChild(tr);
    });
  }

  // ---- time, playing, keys ------------------------------------------------------------------

  const slider = document.getElementById("slider");
  const playButton = document.getElementById("play");
  const speedSelect = document.getElementById("speed");
  const windowSelect = document.getElementById("window");
  slider.min = String(tStart);
  slider.max = String(tEnd);
  slider.step = String(frameStep);
  SPEEDS.forEach(function (s) {
    const option = document.createElement("option");
    option.value = String(s);
    option.textContent = s + "×";
    if (s === 1) option.selected = true;
    speedSelect.appendChild(option);
  });

  function setTime(t) {
    state.t = Math.max(tStart, Math.min(tEnd, t));
    state.dirty = true;
  }

  function setPlaying(playing) {
    state.playing = playing;
    playButton.textContent = playing ? "pause" : "play";
    state.dirty = true;
  }

  function setSpeed(step) {
    const n = Math.max(0, Math.min(SPEEDS.length - 1, SPEEDS.indexOf(state.speed) + step));
    state.speed = SPEEDS[n];
    speedSelect.value = String(state.speed);
  }

  // One frame forward or back: to the next frame time of the finest run.
  function stepFrame(direction) {
    setPlaying(false);
    setTime(Math.round((state.t - tStart) / frameStep + direction) * frameStep + tStart);
  }

  playButton.addEventListener("click", function () {
    if (!state.playing && state.t >= tEnd) setTime(tStart);
    setPlaying(!state.playing);
    playButton.blur();
  });
  document.getElementById("back").addEventListener("click", function (e) { stepFrame(-1); e.target.blur(); });
  document.getElementById("forward").addEventListener("click", function (e) { stepFrame(1); e.target.blur(); });
  slider.addEventListener("input", function () { setPlaying(false); setTime(Number(slider.value)); });
  speedSelect.addEventListener("change", function () { state.speed = Number(speedSelect.value); speedSelect.blur(); });
  windowSelect.addEventListener("change", function () { state.window = Number(windowSelect.value); state.dirty = true; windowSelect.blur(); });
  window.addEventListener("resize", function () { state.dirty = true; });

  document.addEventListener("keydown", function (event) {
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    const keys = {
      " ": function () { playButton.click(); },
      ArrowRight: function () { if (event.shiftKey) { setPlaying(false); setTime(state.t + 1); } else stepFrame(1); },
      ArrowLeft: function () { if (event.shiftKey) { setPlaying(false); setTime(state.t - 1); } else stepFrame(-1); },
      Home: function () { setTime(tStart); },
      End: function () { setTime(tEnd); },
      "+": function () { setSpeed(1); },
      "=": function () { setSpeed(1); },
      "-": function () { setSpeed(-1); },
    };
    const action = keys[event.key];
    if (action) {
      event.preventDefault();
      action();
    }
  });

  // `#t=2.5` opens the page paused at that time (links, and the headless browser's test);
  // `&window=4` shows the plots 4 s around it, `&speed=0.5` plays at half speed.
  function readHash() {
    const value = function (name) {
      const match = new RegExp("(?:^|[#&])" + name + "=([0-9.eE+-]+)").exec(window.location.hash);
      return match && Number.isFinite(Number(match[1])) ? Number(match[1]) : null;
    };
    const t = value("t");
    if (t !== null) {
      setPlaying(false);
      setTime(t);
      state.digest = true;
    }
    const span = value("window");
    if (span !== null && windowSelect.querySelector("option[value='" + span + "']")) {
      state.window = span;
      windowSelect.value = String(span);
    }
    const speed = value("speed");
    if (speed !== null && SPEEDS.indexOf(speed) >= 0) {
      state.speed = speed;
      speedSelect.value = String(speed);
    }
    state.dirty = true;
  }
  window.addEventListener("hashchange", readHash);

  function draw() {
    runs.forEach(function (run, k) { drawFigure(k); });
    PANELS.forEach(drawPanel);
    slider.value = String(state.t);
    document.getElementById("clock").textContent = "t = " + state.t.toFixed(2) + " s / " + tEnd.toFixed(2) + " s";
    html.setAttribute("data-t", state.t.toFixed(3));
    state.dirty = false;
    state.digest = false;
  }

  let previous = null;
  function tick(now) {
    if (state.playing && previous !== null) {
      const t = state.t + (now - previous) / 1000 * state.speed;
      // Round and round: after the end, from the start again.
      setTime(t > tEnd ? tStart : t);
    }
    previous = now;
    if (state.dirty) draw();
    window.requestAnimationFrame(tick);
  }

  legend();
  summary();
  setPlaying(true);
  readHash();
  draw();
  html.setAttribute("data-ready", "1");
  window.requestAnimationFrame(tick);
})();
