// The 3D view of a screwfmu page: decodes the drawing and the keyframes that the page's
// generator (src/view/page.rs) wrote into SCREWFMU_VIEW and paints them on a 2D canvas, with the
// camera, shading and face order of src/view/raster.rs (which renders the FMU's model.png).
// No library, no network: plain Canvas 2D.
"use strict";
(function () {
  const D = window.SCREWFMU_VIEW;
  const canvas = document.getElementById("v3d-canvas");
  const ctx = canvas.getContext("2d");
  const slider = document.getElementById("v3d-time");
  const readout = document.getElementById("v3d-readout");
  const playButton = document.getElementById("v3d-play");
  const speedSelect = document.getElementById("v3d-speed");
  const nk = D.t.length;
  const nb = D.bodies;
  const t0 = D.t[0];
  const t1 = D.t[nk - 1];

  // Keyframes: per keyframe and body px, py, pz, qw, qx, qy, qz, integers stored as their
  // difference from a prediction by the two keyframes before (page.rs's predict, the same
  // operations in the same order).
  const poses = new Float64Array(nk * nb * 7);
  {
    const res = D.poses.split(",").map(Number);
    const v = new Float64Array(nk);
    for (let b = 0; b < nb; b++) {
      for (let c = 0; c < 7; c++) {
        for (let k = 0; k < nk; k++) {
          const i = (k * nb + b) * 7 + c;
          let p = 0;
          if (k === 1) p = v[0];
          else if (k > 1) {
            const r = (D.t[k] - D.t[k - 1]) / (D.t[k - 1] - D.t[k - 2]);
            p = Math.floor(v[k - 1] + (v[k - 1] - v[k - 2]) * r + 0.5);
          }
          v[k] = p + res[i];
          poses[i] = c < 3 ? D.origin[c] + D.pq * v[k] : D.rq * v[k];
        }
      }
    }
  }
  const solids = D.solids.map(function (s) {
    const v = s[2].map(function (x) { return x * D.pq; });
    return { body: s[0], role: s[1], v: v, faces: s[3] };
  });
  const nverts = solids.reduce(function (n, s) { return n + s.v.length / 3; }, 0);
  const world = new Float64Array(3 * nverts);

  const up = D.up;
  const e1 = D.e1;
  const e2 = [up[1] * e1[2] - up[2] * e1[1], up[2] * e1[0] - up[0] * e1[2], up[0] * e1[1] - up[1] * e1[0]];
  const light = norm(D.light);
  const view = { az: D.view[0], el: D.view[1], zoom: 1, target: D.target.slice() };
  let t = t0;
  let playing = !(window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)").matches);
  let speed = 1;
  let last = null;
  let rendered = 0;

  function norm(a) {
    const n = Math.hypot(a[0], a[1], a[2]);
    return [a[0] / n, a[1] / n, a[2] / n];
  }
  function cross(a, b) {
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  }
  function dot(a, b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  // The camera of raster.rs: eye on the sphere around the target, looking at it.
  function camera(width, height) {
    const ca = Math.cos(view.az), sa = Math.sin(view.az);
    const ce = Math.cos(view.el), se = Math.sin(view.el);
    const dir = [0, 1, 2].map(function (i) { return ce * (ca * e1[i] + sa * e2[i]) + se * up[i]; });
    const half = D.fov / 2;
    const dist = D.radius / Math.sin(half);
    const eye = [0, 1, 2].map(function (i) { return view.target[i] + dist * dir[i]; });
    const fwd = [-dir[0], -dir[1], -dir[2]];
    const right = norm(cross(fwd, up));
    const camUp = cross(right, fwd);
    const focal = view.zoom * D.fill * height / 2 / Math.tan(half);
    return { eye: eye, fwd: fwd, right: right, up: camUp, focal: focal, cx: width / 2, cy: height / 2, dist: dist };
  }

  function project(cam, p) {
    const d = [p[0] - cam.eye[0], p[1] - cam.eye[1], p[2] - cam.eye[2]];
    const depth = Math.max(dot(d, cam.fwd), 1e-9);
    return [cam.cx + cam.focal * dot(d, cam.right) / depth, cam.cy - cam.focal * dot(d, cam.up) / depth, depth];
  }

  // The pose of every body at time t: keyframes interpolated, positions linearly, orientations
  // by normalized linear interpolation (the quaternions are stored on one hemisphere).
  function posesAt(time) {
    let lo = 0, hi = nk - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (D.t[mid] <= time) lo = mid; else hi = mid;
    }
    const s = nk === 1 ? 0 : Math.min(1, Math.max(0, (time - D.t[lo]) / (D.t[hi] - D.t[lo])));
    const out = new Float64Array(nb * 12);
    for (let b = 0; b < nb; b++) {
      const a = (lo * nb + b) * 7, c = (hi * nb + b) * 7;
      const f = new Array(7);
      for (let i = 0; i < 7; i++) f[i] = poses[a + i] + s * (poses[c + i] - poses[a + i]);
      const n = Math.hypot(f[3], f[4], f[5], f[6]);
      const w = f[3] / n, x = f[4] / n, y = f[5] / n, z = f[6] / n;
      const o = b * 12;
      out[o] = f[0]; out[o + 1] = f[1]; out[o + 2] = f[2];
      out[o + 3] = 1 - 2 * (y * y + z * z); out[o + 4] = 2 * (x * y - w * z); out[o + 5] = 2 * (x * z + w * y);
      out[o + 6] = 2 * (x * y + w * z); out[o + 7] = 1 - 2 * (x * x + z * z); out[o + 8] = 2 * (y * z - w * x);
      out[o + 9] = 2 * (x * z - w * y); out[o + 10] = 2 * (y * z + w * x); out[o + 11] = 1 - 2 * (x * x + y * y);
    }
    let k = lo, qa = D.q[lo], qb = D.q[hi];
    return { m: out, angle: qa + s * (qb - qa), key: k };
  }

  function rgb(c, s) {
    return "rgb(" + Math.round(Math.min(255, c[0] * s)) + "," + Math.round(Math.min(255, c[1] * s)) + "," +
      Math.round(Math.min(255, c[2] * s)) + ")";
  }

  function drawGrid(cam) {
    if (view.el <= 0) return;
    const n = 10, step = 2 * D.radius / n;
    const c = [0, 1, 2].map(function (i) { return view.target[i] + (D.floor - dot(view.target, up)) * up[i]; });
    ctx.strokeStyle = "#e2e5e9";
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let k = -n / 2; k <= n / 2; k++) {
      for (const [ea, eb] of [[e1, e2], [e2, e1]]) {
        const a = [0, 1, 2].map(function (i) { return c[i] + k * step * ea[i] - D.radius * eb[i]; });
        const b = [0, 1, 2].map(function (i) { return c[i] + k * step * ea[i] + D.radius * eb[i]; });
        const pa = project(cam, a), pb = project(cam, b);
        ctx.moveTo(pa[0], pa[1]);
        ctx.lineTo(pb[0], pb[1]);
      }
    }
    ctx.stroke();
  }

  function drawAxes(cam, height, dpr) {
    const o = [38 * dpr, height - 38 * dpr], len = 24 * dpr;
    const names = ["x", "y", "z"], colors = ["#c0392b", "#27ae60", "#2c6fbb"];
    ctx.lineWidth = 2 * dpr;
    ctx.font = (11 * dpr) + "px sans-serif";
    for (let i = 0; i < 3; i++) {
      const a = [0, 0, 0];
      a[i] = 1;
      const x = o[0] + len * dot(a, cam.right), y = o[1] - len * dot(a, cam.up);
      ctx.strokeStyle = colors[i];
      ctx.fillStyle = colors[i];
      ctx.beginPath();
      ctx.moveTo(o[0], o[1]);
      ctx.lineTo(x, y);
      ctx.stroke();
      ctx.fillText(names[i], x + 3 * dpr, y + 3 * dpr);
    }
  }

  function draw() {
    const dpr = window.devicePixelRatio || 1;
    const width = canvas.width, height = canvas.height;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, width, height);
    const cam = camera(width, height);
    drawGrid(cam);
    const at = posesAt(t);
    const m = at.m;
    let w = 0;
    for (const s of solids) {
      const o = s.body * 12;
      for (let i = 0; i < s.v.length; i += 3) {
        const x = s.v[i], y = s.v[i + 1], z = s.v[i + 2];
        world[w++] = m[o] + m[o + 3] * x + m[o + 4] * y + m[o + 5] * z;
        world[w++] = m[o + 1] + m[o + 6] * x + m[o + 7] * y + m[o + 8] * z;
        world[w++] = m[o + 2] + m[o + 9] * x + m[o + 10] * y + m[o + 11] * z;
      }
    }
    const faces = [];
    let base = 0;
    let pin = null;
    for (const s of solids) {
      const pt = function (k) { const i = 3 * (base + k); return [world[i], world[i + 1], world[i + 2]]; };
      for (const f of s.faces) {
        const p = f.map(pt);
        const n = cross([p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]],
          [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]]);
        const c = [0, 1, 2].map(function (i) { return p.reduce(function (a, q) { return a + q[i]; }, 0) / p.length; });
        if (dot(n, [cam.eye[0] - c[0], cam.eye[1] - c[1], cam.eye[2] - c[2]]) <= 0) continue;
        const nn = norm(n);
        const shade = D.ambient + D.diffuse * Math.max(0, dot([dot(nn, cam.right), dot(nn, cam.up), -dot(nn, cam.fwd)], light));
        const pr = p.map(function (q) { return project(cam, q); });
        const depth = pr.reduce(function (a, q) { return a + q[2]; }, 0) / pr.length;
        faces.push({ pts: pr, depth: depth, color: D.palette[s.role], shade: shade });
        if (s.role === D.driveRole) pin = project(cam, c);
      }
      base += s.v.length / 3;
    }
    faces.sort(function (a, b) { return b.depth - a.depth; });
    ctx.lineJoin = "round";
    ctx.lineWidth = 0.6 * dpr;
    for (const f of faces) {
      ctx.beginPath();
      ctx.moveTo(f.pts[0][0], f.pts[0][1]);
      for (let i = 1; i < f.pts.length; i++) ctx.lineTo(f.pts[i][0], f.pts[i][1]);
      ctx.closePath();
      ctx.fillStyle = rgb(f.color, f.shade);
      ctx.fill();
      ctx.strokeStyle = rgb(f.color, 0.7 * f.shade);
      ctx.stroke();
    }
    if (pin) {
      ctx.font = (12 * dpr) + "px sans-serif";
      ctx.fillStyle = rgb(D.palette[D.driveRole], 0.8);
      ctx.fillText("drive " + D.drive, pin[0] + 10 * dpr, pin[1] - 10 * dpr);
    }
    drawAxes(cam, height, dpr);
    readout.textContent = "t = " + t.toFixed(D.digits) + " s   " + D.symbol + " = " + at.angle.toFixed(4) + " rad";
    slider.value = String(t);
    rendered++;
  }

  function resize() {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(200, canvas.parentElement.clientWidth);
    const h = Math.round(Math.min(560, Math.max(240, 0.62 * w)));
    canvas.style.width = w + "px";
    canvas.style.height = h + "px";
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    draw();
  }

  function setPlaying(p) {
    playing = p;
    playButton.textContent = p ? "Pause" : "Play";
    last = null;
    if (p) requestAnimationFrame(tick);
  }

  function tick(now) {
    if (!playing) return;
    if (last !== null) {
      t += (now - last) / 1000 * D.rate * speed;
      if (t > t1) t = t0 + ((t - t0) % (t1 - t0 || 1));
    }
    last = now;
    draw();
    requestAnimationFrame(tick);
  }

  slider.min = String(t0);
  slider.max = String(t1);
  slider.step = String((t1 - t0) / 1000 || 1);
  slider.addEventListener("input", function () {
    setPlaying(false);
    t = Number(slider.value);
    draw();
  });
  playButton.addEventListener("click", function () {
    if (!playing && t >= t1) t = t0;
    setPlaying(!playing);
  });
  speedSelect.addEventListener("change", function () { speed = Number(speedSelect.value); });
  document.getElementById("v3d-reset").addEventListener("click", function () {
    view.az = D.view[0]; view.el = D.view[1]; view.zoom = 1; view.target = D.target.slice();
    draw();
  });

  // Drag: rotate (with shift or the right button: pan); wheel: zoom.
  let drag = null;
  canvas.addEventListener("contextmenu", function (e) { e.preventDefault(); });
  canvas.addEventListener("pointerdown", function (e) {
    drag = { x: e.clientX, y: e.clientY, pan: e.shiftKey || e.button === 2 };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener("pointermove", function (e) {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX; drag.y = e.clientY;
    if (drag.pan) {
      const dpr = window.devicePixelRatio || 1;
      const cam = camera(canvas.width, canvas.height);
      const k = dpr * cam.dist / cam.focal;
      for (let i = 0; i < 3; i++) view.target[i] += k * (-dx * cam.right[i] + dy * cam.up[i]);
    } else {
      view.az -= dx * 0.01;
      view.el = Math.max(-1.5, Math.min(1.5, view.el + dy * 0.01));
    }
    if (!playing) draw();
  });
  canvas.addEventListener("pointerup", function () { drag = null; });
  canvas.addEventListener("wheel", function (e) {
    e.preventDefault();
    view.zoom = Math.max(0.2, Math.min(20, view.zoom * Math.exp(-e.deltaY * 0.0015)));
    if (!playing) draw();
  }, { passive: false });
  canvas.addEventListener("keydown", function (e) {
    if (e.key === " ") { e.preventDefault(); playButton.click(); }
  });
  window.addEventListener("resize", resize);

  // For tests and scripts: set the time (pauses), read the state.
  window.screwfmuView = {
    t0: t0,
    t1: t1,
    keyframes: nk,
    setTime: function (time) { setPlaying(false); t = Math.min(t1, Math.max(t0, time)); draw(); },
    time: function () { return t; },
    playing: function () { return playing; },
    rendered: function () { return rendered; },
    // The decoded pose of body b at keyframe k: position (m) and quaternion (w, x, y, z).
    keyframeTime: function (k) { return D.t[k]; },
    pose: function (k, b) { return Array.from(poses.slice((k * nb + b) * 7, (k * nb + b + 1) * 7)); },
  };
  resize();
  setPlaying(playing);
})();
