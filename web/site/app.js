// The QuatViz page: the index of demos, and each demo live. Everything a demo shows comes from
// the WebAssembly module (web/src/web_main.cpp): its parameters' declarations make the controls,
// its DemoSession keeps the parameters, the time and the cameras, and its renderer draws the
// canvas. The page's state is in the URL with the command line's words: demo, set=NAME=VALUE,
// time, camera=SPEC, size=WxH, so a copied link (and the `quatviz render` line shown) draws the
// same picture.
"use strict";

const page = {
  module: null,
  demos: [],
  demo: null,
  width: 1280,
  height: 800,
  playing: false,
  dirty: true,
  frames: 0,       // frames drawn since the page started
  errors: [],      // what the URL asked for that could not be done
};

function call(name, ret, types, args) { return page.module.ccall(name, ret, types, args); }
const qv = {
  error: () => call("qv_error", "string", [], []),
  set: (n, v) => call("qv_set", "number", ["string", "string"], [n, String(v)]),
  values: () => JSON.parse(call("qv_values", "string", [], [])),
  setTime: (t) => call("qv_set_time", "number", ["number"], [t]),
  time: () => call("qv_time", "number", [], []),
  setCamera: (spec) => call("qv_set_camera", "number", ["string"], [spec]),
  cameras: () => call("qv_cameras", "string", [], []).split("\n").filter((s) => s.length),
  pointer: (kind, x, y, dx, dy) => call("qv_pointer", "number", Array(7).fill("number"), [kind, x, y, dx, dy, page.width, page.height]),
  draw: () => call("qv_draw", "number", ["number", "number"], [page.width, page.height]),
  command: () => call("qv_render_command", "string", ["number", "number"], [page.width, page.height]),
  keys: () => JSON.parse(call("qv_keys", "string", [], [])),
  key: (op, i, to) => call("qv_key", "number", ["number", "number", "number"], [op, i, to ?? 0]),
  dragKey: (i, x, y, dx, dy) => call("qv_drag_key", "number", Array(7).fill("number"), [i, x, y, dx, dy, page.width, page.height]),
};

function showMessage(lines) {
  const box = document.getElementById("message");
  box.hidden = lines.length === 0;
  box.textContent = lines.join("\n");
}

function element(tag, props = {}, children = []) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === "class") e.className = v;
    else if (k in e) e[k] = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

// --- the index ------------------------------------------------------------------------------

function showIndex() {
  document.getElementById("index").hidden = false;
  const cards = document.getElementById("cards");
  for (const d of page.demos) {
    cards.append(element("a", { class: "card", href: `?demo=${encodeURIComponent(d.name)}`, "data-demo": d.name }, [
      element("img", { src: `thumbs/${d.name}.png`, alt: d.title, loading: "lazy" }),
      element("h2", { textContent: d.title }),
      element("p", { textContent: d.section }),
      element("p", { textContent: d.caption }),
    ]));
  }
  document.title = "QuatViz: every demo";
}

// --- the URL --------------------------------------------------------------------------------

function writeUrl() {
  const q = new URLSearchParams();
  q.set("demo", page.demo.name);
  const values = qv.values();
  for (const p of page.demo.params) if (values[p.name] !== p.default) q.append("set", `${p.name}=${values[p.name]}`);
  q.set("time", String(qv.time()));
  for (const c of qv.cameras()) q.append("camera", c);
  if (page.width !== 1280 || page.height !== 800) q.set("size", `${page.width}x${page.height}`);
  history.replaceState(null, "", `?${q.toString()}`);
  document.getElementById("command").textContent = qv.command();
}

// Applies the URL's state; what fails is listed for the page's message, and the rest applies.
function applyUrl(q) {
  const size = q.get("size");
  if (size !== null) {
    const m = /^(\d+)x(\d+)$/.exec(size);
    if (m && +m[1] >= 16 && +m[1] <= 4096 && +m[2] >= 16 && +m[2] <= 4096) [page.width, page.height] = [+m[1], +m[2]];
    else page.errors.push(`size=${size}: expected WxH, each side 16 to 4096 pixels`);
  }
  for (const s of q.getAll("set")) {
    const eq = s.indexOf("=");
    if (eq <= 0) { page.errors.push(`set=${s}: expected NAME=VALUE`); continue; }
    if (!qv.set(s.slice(0, eq), s.slice(eq + 1))) page.errors.push(`set=${s}: ${qv.error()}`);
  }
  const time = q.get("time");
  if (time !== null) {
    const t = Number(time);
    if (time.trim() === "" || !Number.isFinite(t) || t < 0) page.errors.push(`time=${time}: not a time in seconds (a number ≥ 0)`);
    else qv.setTime(t);
  }
  for (const c of q.getAll("camera")) if (!qv.setCamera(c)) page.errors.push(`camera=${c}: ${qv.error()}`);
  const known = new Set(["demo", "set", "time", "camera", "size"]);
  for (const k of new Set(q.keys())) if (!known.has(k)) page.errors.push(`${k}: not a parameter of this page (use demo, set, time, camera, size)`);
}

// --- controls -------------------------------------------------------------------------------

function setParam(name, value) {
  if (!qv.set(name, value)) showMessage([`${name}: ${qv.error()}`]);
  else showMessage([]);
  page.dirty = true;
  refreshControls();
  writeUrl();
}

function numberControl(p, value) {
  const step = p.kind === "integer" ? 1 : (p.max - p.min) / 1000;
  const range = element("input", { type: "range", min: p.min, max: p.max, step, value, name: p.name });
  const text = element("input", { type: "number", min: p.min, max: p.max, step, value, "aria-label": p.name });
  range.addEventListener("input", () => { text.value = range.value; setParam(p.name, range.value); });
  text.addEventListener("change", () => { range.value = text.value; setParam(p.name, text.value); });
  return [element("div", { class: "row" }, [range, text]), (v) => { range.value = v; text.value = v; }];
}

function controlFor(p, value) {
  switch (p.kind) {
    case "number": case "integer": return numberControl(p, value);
    case "toggle": {
      const box = element("input", { type: "checkbox", checked: value === "on", name: p.name });
      box.addEventListener("change", () => setParam(p.name, box.checked ? "on" : "off"));
      return [box, (v) => { box.checked = v === "on"; }];
    }
    case "choice": {
      const select = element("select", { name: p.name }, p.choices.map((c) => element("option", { value: c, textContent: c })));
      select.value = value;
      select.addEventListener("change", () => setParam(p.name, select.value));
      return [select, (v) => { select.value = v; }];
    }
    case "colour": {
      // The parameter's text is r,g,b,a in [0, 1]; the colour picker's is #rrggbb.
      const hex = (t) => "#" + t.split(",").slice(0, 3).map((x) => Math.round(Math.min(1, Math.max(0, +x)) * 255).toString(16).padStart(2, "0")).join("");
      const input = element("input", { type: "color", value: hex(value), name: p.name });
      input.addEventListener("input", () => {
        const rgb = [1, 3, 5].map((i) => (parseInt(input.value.slice(i, i + 2), 16) / 255).toFixed(4));
        setParam(p.name, [...rgb, qv.values()[p.name].split(",")[3] ?? "1"].join(","));
      });
      return [input, (v) => { input.value = hex(v); }];
    }
    case "keys": {
      const holder = element("div", { class: "keys" });
      return [holder, () => renderKeys(holder, p)];
    }
    default: return [element("span", { textContent: value }), () => {}];
  }
}

// The keyframe list: each key's time and quaternion editable, select, add, delete, reorder;
// the selected key turns by ctrl-dragging on the canvas (a virtual trackball).
function renderKeys(holder, p) {
  const state = qv.keys();
  holder.replaceChildren();
  if (!state) return;
  const rows = state.keys.map((k, i) => {
    const cells = k.map((v, j) => {
      const input = element("input", { type: "number", step: j === 0 ? 0.1 : 0.01, value: +v.toFixed(4), "aria-label": `key ${i + 1} ${"twxyz"[j]}` });
      input.addEventListener("change", () => {
        const keys = qv.keys().keys;
        keys[i][j] = Number(input.value);
        setParam(p.name, keys.map((r) => `${r[0]}:${r.slice(1).join(",")}`).join(";"));
      });
      return element("td", {}, [input]);
    });
    const button = (label, title, f) => {
      const b = element("button", { type: "button", textContent: label, title });
      b.addEventListener("click", (e) => { e.stopPropagation(); if (!f()) showMessage([qv.error()]); page.dirty = true; refreshControls(); writeUrl(); });
      return element("td", {}, [b]);
    };
    const row = element("tr", { class: i === state.selected ? "selected" : "" }, [
      element("td", { textContent: String(i + 1) }), ...cells,
      button("↑", "move up", () => qv.key(3, i, i - 1)), button("↓", "move down", () => qv.key(3, i, i + 1)),
      button("✕", "delete", () => qv.key(2, i)),
    ]);
    row.addEventListener("click", () => { qv.key(0, i); refreshControls(); });
    return row;
  });
  const head = element("tr", {}, ["#", "t", "w", "x", "y", "z"].map((h) => element("th", { textContent: h })));
  const add = element("button", { type: "button", textContent: "add a key after the selected one" });
  add.addEventListener("click", () => { if (!qv.key(1, 0)) showMessage([qv.error()]); page.dirty = true; refreshControls(); writeUrl(); });
  holder.append(element("table", {}, [head, ...rows]), add,
    element("div", { class: "help", textContent: "ctrl-drag on the picture turns the selected key" }));
}

let updaters = [];
function buildControls() {
  const aside = document.getElementById("controls");
  aside.replaceChildren(element("h2", { textContent: "Parameters" }));
  const values = qv.values();
  updaters = page.demo.params.map((p) => {
    const [widget, update] = controlFor(p, values[p.name]);
    aside.append(element("div", { class: "control", "data-param": p.name }, [
      element("label", { textContent: p.name }), widget, element("div", { class: "help", textContent: p.help }),
    ]));
    return [p.name, update];
  });
  refreshControls();
}

function refreshControls() {
  const values = qv.values();
  for (const [name, update] of updaters) update(values[name]);
  const scrub = document.getElementById("scrub");
  scrub.value = String(qv.time());
  document.getElementById("time-text").textContent = `${qv.time().toFixed(2)} s`;
}

// --- the canvas: orbit, pan, zoom, key dragging; the timeline ---------------------------------

function canvasPoint(canvas, e) {
  const r = canvas.getBoundingClientRect();
  return [(e.clientX - r.left) * (page.width / r.width), (e.clientY - r.top) * (page.height / r.height)];
}

function wireCanvas(canvas) {
  const pointers = new Map();
  let pinch = 0, keyDrag = null;
  canvas.addEventListener("contextmenu", (e) => e.preventDefault());
  canvas.addEventListener("pointerdown", (e) => {
    canvas.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, canvasPoint(canvas, e));
    // A ctrl-drag turns the selected key: read once here, the table refreshed when it ends.
    const keys = e.ctrlKey ? qv.keys() : null;
    keyDrag = keys ? keys.selected : null;
    if (pointers.size === 2) { const [a, b] = [...pointers.values()]; pinch = Math.hypot(a[0] - b[0], a[1] - b[1]); }
  });
  canvas.addEventListener("pointermove", (e) => {
    const last = pointers.get(e.pointerId);
    if (!last) return;
    const now = canvasPoint(canvas, e);
    pointers.set(e.pointerId, now);
    const [dx, dy] = [now[0] - last[0], now[1] - last[1]];
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      const d = Math.hypot(a[0] - b[0], a[1] - b[1]);
      if (pinch > 0) qv.pointer(2, now[0], now[1], 0, Math.log(d / pinch) * 4);
      pinch = d;
    } else if (e.ctrlKey && keyDrag !== null) {
      qv.dragKey(keyDrag, now[0], now[1], dx, dy);
    } else {
      qv.pointer(e.shiftKey || e.buttons === 2 ? 1 : 0, now[0], now[1], dx, dy);
    }
    page.dirty = true;
  });
  const up = (e) => {
    pointers.delete(e.pointerId);
    pinch = 0;
    if (keyDrag !== null) refreshControls();
    keyDrag = null;
    writeUrl();
  };
  canvas.addEventListener("pointerup", up);
  canvas.addEventListener("pointercancel", up);
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    const [x, y] = canvasPoint(canvas, e);
    qv.pointer(2, x, y, 0, -Math.sign(e.deltaY));
    page.dirty = true;
    writeUrl();
  }, { passive: false });
  canvas.addEventListener("keydown", (e) => { if (e.key === " ") { e.preventDefault(); togglePlay(); } });
}

function togglePlay() {
  if (!(page.demo.duration > 0)) return;
  page.playing = !page.playing;
  document.getElementById("play").textContent = page.playing ? "❚❚" : "▶";
  if (!page.playing) writeUrl();
}

function wireTimeline() {
  const scrub = document.getElementById("scrub");
  scrub.max = String(page.demo.duration || 0);
  document.getElementById("timeline").querySelectorAll("#play, #scrub").forEach((e) => { e.disabled = !(page.demo.duration > 0); });
  document.getElementById("play").addEventListener("click", togglePlay);
  scrub.addEventListener("input", () => { qv.setTime(Number(scrub.value)); page.dirty = true; refreshControls(); writeUrl(); });
  document.getElementById("reset-view").addEventListener("click", () => { qv.pointer(3, 0, 0, 0, 0); page.dirty = true; writeUrl(); });
  document.getElementById("screenshot").addEventListener("click", () => {
    document.getElementById("canvas").toBlob((blob) => {
      const a = element("a", { href: URL.createObjectURL(blob), download: `${page.demo.name}.png` });
      a.click();
      URL.revokeObjectURL(a.href);
    }, "image/png");
  });
}

let lastFrame = 0, fpsFrames = 0, fpsSince = 0;
function frame(now) {
  if (page.playing) {
    const dt = lastFrame ? (now - lastFrame) / 1000 : 0;
    let t = qv.time() + dt;
    if (t > page.demo.duration) t -= page.demo.duration;
    qv.setTime(t);
    page.dirty = true;
    document.getElementById("scrub").value = String(t);
    document.getElementById("time-text").textContent = `${t.toFixed(2)} s`;
  }
  lastFrame = now;
  if (page.dirty) {
    if (!qv.draw()) showMessage([qv.error()]);
    page.dirty = false;
    page.frames++;
    fpsFrames++;
  }
  if (now - fpsSince >= 1000) {
    document.getElementById("fps").textContent = page.playing ? `${Math.round((fpsFrames * 1000) / (now - fpsSince))} fps` : "";
    fpsFrames = 0;
    fpsSince = now;
  }
  requestAnimationFrame(frame);
}

// Draws `seconds` of frames as fast as the browser shows them, the scene rebuilt at a moving
// time each frame; returns frames a second (the benchmark in tools/web/bench.mjs).
function measureFps(seconds, still = false) {
  return new Promise((resolve) => {
    const start = performance.now();
    let n = 0;
    const step = (now) => {
      if (!still) qv.setTime((qv.time() + 1 / 60) % Math.max(page.demo.duration, 1e-9));
      qv.draw();
      n++;
      if (now - start < seconds * 1000) requestAnimationFrame(step);
      else resolve((n * 1000) / (now - start));
    };
    requestAnimationFrame(step);
  });
}

// The time one frame takes to draw, its scene rebuilt at a moving time: each of `frames` frames
// is drawn and then waited for (a one-pixel read waits for the GPU process), without the page's
// compositing; returns the median in milliseconds (tools/web/bench.mjs).
function frameTime(frames) {
  const gl = document.getElementById("canvas").getContext("webgl2");
  const pixel = new Uint8Array(4);
  const times = [];
  for (let i = 0; i < frames; i++) {
    const start = performance.now();
    qv.setTime((qv.time() + 1 / 60) % Math.max(page.demo.duration, 1e-9));
    qv.draw();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    times.push(performance.now() - start);
  }
  times.sort((a, b) => a - b);
  return times[Math.floor(times.length / 2)];
}

// The name of the WebGL 2 implementation behind the canvas' context: a software one (SwiftShader,
// llvmpipe) draws without multisampling, which would cost it a third to a half of its frame rate.
function webglRenderer(canvas) {
  const gl = canvas.getContext("webgl2");  // the module's context, not a new one
  if (!gl) return "";
  const info = gl.getExtension("WEBGL_debug_renderer_info");
  return String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
}

// The canvas' WebGL 2 context as the module's qv_start asks for it (web_main.cpp): made by the
// page while the module loads, it is the one the module's emscripten_webgl_create_context gets.
const kContextAttributes = {
  alpha: false, depth: true, stencil: false, antialias: false, premultipliedAlpha: true,
  preserveDrawingBuffer: true, powerPreference: "default", failIfMajorPerformanceCaveat: false,
};

// The WebGL 2 context on the canvas and the renderer, multisampled unless WebGL is software.
function startRenderer() {
  if (!call("qv_start", "number", ["string", "string"], ["#canvas", "/font.qvatlas"])) throw new Error(qv.error());
  page.renderer = webglRenderer(document.getElementById("canvas"));
  page.antialias = !/swiftshader|llvmpipe|software/i.test(page.renderer);
  call("qv_set_samples", null, ["number"], [page.antialias ? 4 : 1]);
}

// The selected demo's first frame, drawn as soon as its scene is known and sent to the GPU
// process at once (a fence and a flush), so that the shaders' first use, which a software WebGL
// turns into compiling, overlaps the page's own work on the controls.
function drawFirstFrame() {
  const canvas = document.getElementById("canvas");
  canvas.width = page.width;
  canvas.height = page.height;
  if (!qv.draw()) return;
  const gl = canvas.getContext("webgl2");
  gl.deleteSync(gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0));
  gl.flush();
  page.dirty = false;
  page.frames++;
}

function showDemo() {
  const canvas = document.getElementById("canvas");
  document.getElementById("demo").hidden = false;  // the canvas is sized by drawFirstFrame
  document.getElementById("title").textContent = page.demo.title;
  document.getElementById("section").textContent = page.demo.section;
  document.getElementById("caption").textContent = page.demo.caption;
  document.title = `QuatViz: ${page.demo.title}`;
  buildControls();
  wireCanvas(canvas);
  wireTimeline();
  showMessage(page.errors);
  writeUrl();
  requestAnimationFrame(frame);
}

async function start() {
  const q = new URLSearchParams(location.search);
  const name = q.get("demo");
  // A demo's context is made while the module compiles (index.html starts both).
  if (name !== null) document.getElementById("canvas").getContext("webgl2", kContextAttributes);
  const boot = window.quatvizBoot;
  const [module, font] = await Promise.all([boot.module, name === null ? null : boot.font.then((r) => {
    if (!r.ok) throw new Error(`assets/font.qvatlas: ${r.status} ${r.statusText}`);
    return r.arrayBuffer();
  })]);
  page.module = module;
  // The renderer and the demo's first frame before anything else: the GPU process compiles and
  // draws while this thread builds the controls. A renderer's failure (no WebGL 2) is reported
  // only for a demo that exists; an unknown one shows the index.
  let rendererError = null;
  if (name !== null) {
    module.FS.writeFile("/font.qvatlas", new Uint8Array(font));
    try {
      startRenderer();
    } catch (e) {
      rendererError = e;
    }
    if (call("qv_select", "number", ["string"], [name])) {
      applyUrl(q);
      if (!rendererError) drawFirstFrame();
    }
  }
  page.demos = JSON.parse(call("qv_demos", "string", [], []));
  if (name === null) return showIndex();
  page.demo = page.demos.find((d) => d.name === name);
  if (!page.demo) {
    showMessage([`demo=${name}: no such demo (use one of ${page.demos.map((d) => d.name).join(", ")})`]);
    return showIndex();
  }
  if (rendererError) throw rendererError;
  showDemo();
}

window.quatviz = {
  page,
  measureFps,
  frameTime,
  ready: start().then(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))).catch((e) => {
    showMessage([String(e.message || e)]);
    throw e;
  }),
};
