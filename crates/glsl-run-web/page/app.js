// The page's code: editors, presets, the live canvas, diagnostics at their lines, the
// "uniform ← source" list, orbit and sliders. All the work is glsl-run's Rust (glsl_run_web.js and
// the embedded .wasm); this file only moves text and pixels between it and the page.
// `window.glslRun` is the page's state for scripts (the browser test drives the page with it).
"use strict";

(function () {
  const $ = (id) => document.getElementById(id);
  const editors = { vertex: $("vertex"), fragment: $("fragment"), scene: $("scene") };
  const canvas = $("picture");
  const context = canvas.getContext("2d");
  const state = {
    preset: null,
    names: { vertex: "program.vert", fragment: "program.frag", scene: "scene.toml" },
    settings: { orbit: [0, 0], values: {} },
    inFlight: null,
    dirty: false,
    rebuildSliders: true,
    renders: 0,
    lastReport: null,
  };
  const api = { state, firstPictureMs: null };
  window.glslRun = api;

  // --- editors: line numbers, marks at diagnostic lines ---------------------------------
  function lines(text) {
    return text.split("\n").length;
  }
  function refreshGutter(which, marks) {
    const gutter = $(which + "-gutter");
    const n = lines(editors[which].value);
    const mark = marks || {};
    let html = "";
    for (let i = 1; i <= n; i++) {
      const m = mark[i];
      const attrs = m ? ` class="${m.severity}" title="${esc(m.messages.join("\n"))}"` : "";
      html += `<span data-line="${i}"${attrs}>${i}</span>`;
    }
    gutter.innerHTML = html;
    gutter.scrollTop = editors[which].scrollTop;
  }
  for (const which of Object.keys(editors)) {
    const e = editors[which];
    e.addEventListener("scroll", () => ($(which + "-gutter").scrollTop = e.scrollTop));
    e.addEventListener("input", () => {
      refreshGutter(which, state.marks && state.marks[which]);
      if (which === "scene") state.rebuildSliders = true;
      debounced();
    });
    e.addEventListener("keydown", (ev) => {
      if (ev.key === "Tab") {
        ev.preventDefault();
        document.execCommand("insertText", false, "    ");
      }
    });
  }
  function goTo(which, line, column) {
    const e = editors[which];
    if (!e) return;
    const all = e.value.split("\n");
    let offset = 0;
    for (let i = 0; i < line - 1 && i < all.length; i++) offset += all[i].length + 1;
    offset += Math.max(0, (column || 1) - 1);
    e.focus();
    e.setSelectionRange(offset, offset);
    const lineHeight = parseFloat(getComputedStyle(e).lineHeight) || 18;
    e.scrollTop = Math.max(0, (line - 4) * lineHeight);
  }

  // --- rendering: debounced while typing, coalesced while dragging ---------------------
  let timer = null;
  let timerPending = false;
  function debounced() {
    timerPending = true;
    clearTimeout(timer);
    timer = setTimeout(() => {
      timerPending = false;
      requestRender();
    }, 250);
  }
  function requestRender() {
    if (state.inFlight) {
      state.dirty = true;
      return state.inFlight;
    }
    state.inFlight = renderOnce().finally(() => {
      state.inFlight = null;
      if (state.dirty) {
        state.dirty = false;
        requestRender();
      }
    });
    return state.inFlight;
  }
  // Resolves when no render is running or waiting.
  api.idle = async function () {
    while (state.inFlight || state.dirty || timerPending) {
      if (state.inFlight) await state.inFlight.catch(() => {});
      else await new Promise((r) => setTimeout(r, 20));
    }
  };

  async function renderOnce() {
    const started = performance.now();
    const frame = await wasm_bindgen.render(
      state.names.vertex, editors.vertex.value,
      state.names.fragment, editors.fragment.value,
      state.names.scene, editors.scene.value,
      JSON.stringify(state.settings));
    const report = JSON.parse(frame.report());
    if (report.picture) {
      if (canvas.width !== report.width || canvas.height !== report.height) {
        canvas.width = report.width;
        canvas.height = report.height;
      }
      const pixels = new Uint8ClampedArray(frame.pixels());
      context.putImageData(new ImageData(pixels, report.width, report.height), 0, 0);
      if (api.firstPictureMs === null) api.firstPictureMs = performance.now();
    }
    frame.free();
    state.renders++;
    state.lastReport = report;
    show(report, performance.now() - started);
    return report;
  }

  // --- what a render said ----------------------------------------------------------------
  function esc(s) {
    return String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
  }
  function editorOf(file) {
    for (const which of ["vertex", "fragment", "scene"]) if (state.names[which] === file) return which;
    return null;
  }
  function show(report, ms) {
    const t = report.translation;
    const diags = (t && t.diagnostics) || [];
    const marks = { vertex: {}, fragment: {}, scene: {} };
    const list = $("diagnostics");
    list.innerHTML = "";
    for (const d of diags) {
      const which = editorOf(d.file);
      if (which && d.line) {
        const m = (marks[which][d.line] = marks[which][d.line] || { severity: "warning", messages: [] });
        if (d.severity === "error") m.severity = "error";
        m.messages.push(`${d.severity}: ${d.message}`);
      }
      const li = document.createElement("li");
      li.className = d.severity;
      li.dataset.file = d.file || "";
      li.dataset.line = d.line || "";
      li.dataset.column = d.column || "";
      const where = d.file ? `${d.file}:${d.line}:${d.column}: ` : "";
      li.textContent = `${where}${d.severity}: ${d.message}` + (d.notes || []).map((n) => `\n    note: ${n}`).join("");
      li.addEventListener("click", () => goTo(which, d.line, d.column));
      list.appendChild(li);
    }
    if (!diags.length && t && t.ok) list.innerHTML = '<li class="note">no errors, no warnings</li>';
    state.marks = marks;
    for (const which of Object.keys(editors)) refreshGutter(which, marks[which]);
    $("error").textContent = report.error || "";
    const sources = $("sources");
    sources.innerHTML = "";
    for (const s of report.sources || []) {
      const tr = document.createElement("tr");
      tr.innerHTML = `<td>${esc(s.name)}</td><td>← ${esc(s.source)}</td>`;
      sources.appendChild(tr);
    }
    $("notes").innerHTML = (report.unfilled || []).concat(report.notes || []).map((n) => `<li>${esc(n)}</li>`).join("");
    if (state.rebuildSliders && report.controls && (report.controls.length || !report.error)) {
      buildSliders(report.controls);
      state.rebuildSliders = false;
    }
    if (t && t.ok) $("wgsl").textContent = `// vertex\n${t.vertex_wgsl}\n// fragment\n${t.fragment_wgsl}\n// reflection\n${JSON.stringify(t.reflection, null, 2)}`;
    const picture = report.picture ? `${report.width}×${report.height}, ${report.draw_ms.toFixed(0)} ms on the GPU` : "last good picture kept";
    $("status").textContent = `${api.adapter || ""} · translate ${(report.translate_ms || 0).toFixed(1)} ms · ${picture} · ${ms.toFixed(0)} ms in all`;
  }
  function buildSliders(controls) {
    const box = $("sliders");
    box.innerHTML = "";
    for (const c of controls) {
      const label = document.createElement("label");
      label.textContent = c.label;
      const input = document.createElement("input");
      Object.assign(input, { type: "range", min: c.min, max: c.max, step: c.step, value: c.value });
      input.dataset.path = c.path;
      const out = document.createElement("output");
      out.textContent = (+c.value).toFixed(2);
      input.addEventListener("input", () => {
        state.settings.values[c.path] = parseFloat(input.value);
        out.textContent = (+input.value).toFixed(2);
        requestRender();
      });
      box.append(label, input, out);
    }
  }

  // --- orbit -----------------------------------------------------------------------------
  let drag = null;
  canvas.addEventListener("pointerdown", (e) => {
    drag = { x: e.clientX, y: e.clientY };
    canvas.setPointerCapture(e.pointerId);
    canvas.classList.add("dragging");
  });
  canvas.addEventListener("pointermove", (e) => {
    if (!drag) return;
    const [dx, dy] = [e.clientX - drag.x, e.clientY - drag.y];
    drag = { x: e.clientX, y: e.clientY };
    state.settings.orbit[0] -= dx * 0.5;
    state.settings.orbit[1] += dy * 0.5;
    state.settings.orbit[1] = Math.max(-170, Math.min(170, state.settings.orbit[1]));
    requestRender();
  });
  const endDrag = () => {
    drag = null;
    canvas.classList.remove("dragging");
  };
  canvas.addEventListener("pointerup", endDrag);
  canvas.addEventListener("pointercancel", endDrag);
  canvas.addEventListener("dblclick", () => {
    state.settings.orbit = [0, 0];
    requestRender();
  });

  // --- presets ---------------------------------------------------------------------------
  const select = $("preset");
  for (const p of GLSL_RUN_PRESETS) {
    const o = document.createElement("option");
    o.value = p.name;
    o.textContent = `${p.name} (${p.scene_name === "built-in" ? "built-in scene" : p.scene_name})`;
    select.appendChild(o);
  }
  function load(name) {
    const p = GLSL_RUN_PRESETS.find((p) => p.name === name);
    if (!p) throw new Error(`no preset ${name}`);
    state.preset = p;
    state.names = { vertex: p.vertex_name, fragment: p.fragment_name, scene: p.scene_name === "built-in" ? "scene.toml" : p.scene_name };
    state.settings = { orbit: [0, 0], values: {} };
    state.rebuildSliders = true;
    editors.vertex.value = p.vertex;
    editors.fragment.value = p.fragment;
    editors.scene.value = p.scene;
    $("vertex-title").textContent = `vertex shader — ${p.vertex_name}`;
    $("fragment-title").textContent = `fragment shader — ${p.fragment_name}`;
    $("scene-title").textContent = `scene — ${p.scene_name === "built-in" ? "the built-in scene" : p.scene_name}`;
    select.value = name;
    for (const which of Object.keys(editors)) refreshGutter(which);
    if (location.hash.slice(1) !== name) history.replaceState(null, "", "#" + name);
  }
  select.addEventListener("change", () => {
    load(select.value);
    requestRender();
  });

  // Loads a preset, draws it, and gives its report and the canvas's pixels (base64 RGBA).
  api.show = async function (name) {
    await api.idle();
    load(name);
    await requestRender();
    await api.idle();
    return { report: state.lastReport, width: canvas.width, height: canvas.height, pixels: api.canvasPixels() };
  };
  api.canvasPixels = function () {
    const data = context.getImageData(0, 0, canvas.width, canvas.height).data;
    let s = "";
    for (let i = 0; i < data.length; i += 0x8000) s += String.fromCharCode.apply(null, data.subarray(i, i + 0x8000));
    return btoa(s);
  };

  // --- start -----------------------------------------------------------------------------
  api.ready = (async function () {
    try {
      const bytes = Uint8Array.from(atob(GLSL_RUN_WASM), (c) => c.charCodeAt(0));
      await wasm_bindgen({ module_or_path: bytes });
      const info = JSON.parse(await wasm_bindgen.open_device());
      api.adapter = `${info.name || "WebGPU"} (${info.backend})`;
      const wanted = decodeURIComponent(location.hash.slice(1));
      load(GLSL_RUN_PRESETS.some((p) => p.name === wanted) ? wanted : GLSL_RUN_PRESETS.some((p) => p.name === "directional-light") ? "directional-light" : GLSL_RUN_PRESETS[0].name);
      await requestRender();
      return true;
    } catch (e) {
      $("status").textContent = "";
      $("error").textContent = `glsl-run cannot start here: ${e && e.message ? e.message : e}`;
      throw e;
    }
  })();
})();
