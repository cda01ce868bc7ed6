(function () {
  "use strict";
  var body = document.body, errors = [];
  function note(msg) {
    errors.push(String(msg));
    body.setAttribute("data-errors", String(errors.length));
    document.getElementById("errors").textContent = errors.join("\n");
  }
  window.addEventListener("error", function (e) { note(e.message + " (line " + e.lineno + ")"); });
  document.addEventListener("securitypolicyviolation", function (e) { note("blocked: " + e.blockedURI); });
  try {
    var data = JSON.parse(document.getElementById("motion-data").textContent);
    var canvas = document.getElementById("stage"), ctx = canvas.getContext("2d");
    var play = document.getElementById("play"), slider = document.getElementById("time");
    var clock = document.getElementById("clock"), speed = document.getElementById("speed");
    var frames = data.frames, T = data.duration || 0, animated = frames.length > 1 && T > 0;
    var played = 0, u = 0, playing = false, last = null, hold = 0;
    // The view: every frame, the obstacles, start and goal, 6% margin, equal aspect.
    var x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    function grow(x, y, r) { r = r || 0; x0 = Math.min(x0, x - r); x1 = Math.max(x1, x + r); y0 = Math.min(y0, y - r); y1 = Math.max(y1, y + r); }
    function growFlat(f) { for (var i = 0; i < f.length; i += 2) grow(f[i], f[i + 1]); }
    frames.forEach(growFlat); growFlat(data.start); growFlat(data.goal);
    data.polygons.forEach(function (p) { p.forEach(function (v) { grow(v[0], v[1]); }); });
    data.circles.forEach(function (c) { grow(c[0], c[1], c[2]); });
    var pad = 0.06 * Math.max(x1 - x0, y1 - y0); x0 -= pad; x1 += pad; y0 -= pad; y1 += pad;
    var W = 720, H = Math.round(Math.min(620, Math.max(300, W * (y1 - y0) / (x1 - x0))));
    var dpr = window.devicePixelRatio || 1;
    canvas.width = W * dpr; canvas.height = H * dpr; canvas.style.aspectRatio = W + " / " + H;
    var k = Math.min(W / (x1 - x0), H / (y1 - y0)), ox = (W - k * (x1 - x0)) / 2, oy = (H - k * (y1 - y0)) / 2;
    function px(x) { return ox + (x - x0) * k; }
    function py(y) { return H - oy - (y - y0) * k; }

    function pose(v) {  // the arm at normalised time v, between stored frames
      if (!animated) return v < 0.5 ? data.start : data.goal;
      var s = v * (frames.length - 1), i = Math.min(Math.floor(s), frames.length - 2), w = s - i, a = frames[i], b = frames[i + 1], out = [];
      for (var j = 0; j < a.length; ++j) out.push(a[j] + w * (b[j] - a[j]));
      return out;
    }
    function arm(p, color, width) {
      ctx.strokeStyle = color; ctx.lineCap = "round"; ctx.lineJoin = "round";
      for (var j = 0; j + 3 < p.length; j += 2) {
        ctx.lineWidth = Math.max(width, 2 * data.radius[j / 2] * k);
        ctx.beginPath(); ctx.moveTo(px(p[j]), py(p[j + 1])); ctx.lineTo(px(p[j + 2]), py(p[j + 3])); ctx.stroke();
      }
      ctx.fillStyle = "#fff"; ctx.lineWidth = 1.5;
      for (j = 2; j + 2 < p.length; j += 2) { ctx.beginPath(); ctx.arc(px(p[j]), py(p[j + 1]), width * 0.9, 0, 2 * Math.PI); ctx.fill(); ctx.stroke(); }
    }
    function marker(p, label) {
      var x = px(p[p.length - 2]), y = py(p[p.length - 1]);
      ctx.fillStyle = "#fff"; ctx.strokeStyle = "#222"; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.arc(x, y, 5, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      ctx.fillStyle = "#222"; ctx.font = "bold 15px DejaVu Sans, sans-serif"; ctx.fillText(label, x + 8, y - 8);
    }
    function draw() {
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, W, H);
      ctx.fillStyle = "#c9c9c9"; ctx.strokeStyle = "#808080"; ctx.lineWidth = 1;
      data.polygons.forEach(function (p) {
        ctx.beginPath(); p.forEach(function (v, i) { if (i) ctx.lineTo(px(v[0]), py(v[1])); else ctx.moveTo(px(v[0]), py(v[1])); });
        ctx.closePath(); ctx.fill(); ctx.stroke();
      });
      data.circles.forEach(function (c) { ctx.beginPath(); ctx.arc(px(c[0]), py(c[1]), c[2] * k, 0, 2 * Math.PI); ctx.fill(); ctx.stroke(); });
      arm(data.start, "rgba(11,48,80,0.18)", 2); arm(data.goal, "rgba(11,48,80,0.18)", 2);
      if (animated) {  // the end-effector path: all of it faint, the part travelled so far solid
        var n = frames[0].length, upto = Math.round(u * (frames.length - 1));
        [[frames.length - 1, "rgba(213,94,0,0.3)", 1.5], [upto, "#D55E00", 2.2]].forEach(function (t) {
          ctx.strokeStyle = t[1]; ctx.lineWidth = t[2]; ctx.beginPath();
          for (var i = 0; i <= t[0]; ++i) { var f = frames[i]; if (i) ctx.lineTo(px(f[n - 2]), py(f[n - 1])); else ctx.moveTo(px(f[n - 2]), py(f[n - 1])); }
          ctx.stroke();
        });
      }
      var b = pose(0);
      ctx.fillStyle = "#222"; ctx.beginPath(); ctx.moveTo(px(b[0]), py(b[1])); ctx.lineTo(px(b[0]) - 8, py(b[1]) + 9); ctx.lineTo(px(b[0]) + 8, py(b[1]) + 9); ctx.fill();
      marker(data.start, "A"); marker(data.goal, "B");
      arm(pose(u), "#0b3050", 4);
      var text = animated ? "t = " + (u * T).toFixed(2) + " s of " + T.toFixed(2) + " s" : "no motion: start and goal shown";
      clock.value = clock.textContent = text;
      slider.value = String(Math.round(u * 1000));
      slider.setAttribute("aria-valuetext", text);
      moveCursor();
    }
    // A time cursor over the joints figure, on its first panel's left edge to the last's right.
    var cursor = null, cx0 = 0, cx1 = 0;
    (function () {
      var svg = document.querySelector("#joints-figure svg");
      if (!svg || !animated) return;
      var frames_ = svg.querySelectorAll("g.panel path.frame");
      if (!frames_.length) return;
      function nums(el) { return el.getAttribute("d").match(/-?[0-9.]+/g).map(Number); }
      var a = nums(frames_[0]), z = nums(frames_[frames_.length - 1]);
      cx0 = a[0]; cx1 = z[4];
      cursor = document.createElementNS("http://www.w3.org/2000/svg", "line");
      cursor.setAttribute("id", "cursor"); cursor.setAttribute("y1", String(a[1])); cursor.setAttribute("y2", String(z[3]));
      cursor.setAttribute("stroke", "#222"); cursor.setAttribute("stroke-width", "1"); cursor.setAttribute("stroke-opacity", "0.55");
      svg.appendChild(cursor);
    })();
    function moveCursor() { if (cursor) { var x = String(cx0 + u * (cx1 - cx0)); cursor.setAttribute("x1", x); cursor.setAttribute("x2", x); } }

    function setPlaying(on) {
      playing = on && animated; last = null;
      play.textContent = playing ? "Pause" : "Play";
      play.setAttribute("aria-pressed", String(playing));
      body.setAttribute("data-playing", String(playing));
      if (playing) requestAnimationFrame(tick);
    }
    function tick(now) {
      if (!playing) return;
      if (last !== null) {
        var dt = Math.min(0.1, (now - last) / 1000) * Number(speed.value);
        if (u >= 1) { hold += dt; if (hold > 1) { u = 0; hold = 0; } }  // rest at B for a second, then loop
        else u = Math.min(1, u + dt / T);
      }
      last = now; played += 1;
      body.setAttribute("data-frames-played", String(played));
      draw();
      requestAnimationFrame(tick);
    }
    function seek(v) { u = Math.max(0, Math.min(1, v)); hold = 0; draw(); }
    play.addEventListener("click", function () { setPlaying(!playing); });
    slider.addEventListener("input", function () { setPlaying(false); seek(Number(slider.value) / 1000); });
    document.addEventListener("keydown", function (e) {
      var t = e.target, inControl = t === slider || t === speed;
      if (e.key === " " && t !== play && t.tagName !== "SUMMARY") { e.preventDefault(); setPlaying(!playing); }
      else if (!inControl && (e.key === "ArrowRight" || e.key === "ArrowLeft")) {
        e.preventDefault(); setPlaying(false); seek(u + (e.key === "ArrowRight" ? 1 : -1) * (e.shiftKey ? 0.1 : 0.01));
      } else if (!inControl && (e.key === "Home" || e.key === "End")) { e.preventDefault(); setPlaying(false); seek(e.key === "Home" ? 0 : 1); }
    });
    play.disabled = slider.disabled = !animated;
    draw();
    body.setAttribute("data-ready", "true");
    var still = window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)").matches;
    setPlaying(animated && !still);
    if (location.hash === "#selftest") selftest();
    // The keyboard, driven as a person would (report.html#selftest; the browser test reads the result).
    function selftest() {
      var problems = [];
      function key(k, shift) { body.dispatchEvent(new KeyboardEvent("keydown", { key: k, shiftKey: !!shift, bubbles: true })); }
      function expect(ok, what) { if (!ok) problems.push(what); }
      if (animated) {
        setPlaying(true); key(" "); expect(!playing, "Space pauses");
        key("Home"); expect(u === 0, "Home goes to the start");
        key("ArrowRight"); expect(Math.abs(u - 0.01) < 1e-9, "ArrowRight steps 1%");
        key("ArrowRight", true); expect(Math.abs(u - 0.11) < 1e-9, "Shift+ArrowRight steps 10%");
        key("ArrowLeft"); expect(Math.abs(u - 0.10) < 1e-9, "ArrowLeft steps back");
        expect(slider.value === "100", "the slider follows");
        key("End"); expect(u === 1, "End goes to the end");
        key(" "); expect(playing, "Space plays");
      }
      [play, slider, speed].forEach(function (el) { el.focus(); expect(document.activeElement === el || el.disabled, el.id + " takes the focus"); });
      body.setAttribute("data-selftest", problems.length ? problems.join("; ") : "pass");
    }
  } catch (e) { note(e && e.stack ? e.stack : e); }
})();
