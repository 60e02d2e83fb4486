// The navplan page: draws a map the server laid out, sends POST /translate like any client,
// and draws the answer. No framework and no build step; everything it needs comes from the
// server that served it (GET /maps, /maps/{name}/drawing, /examples, /behaviors, /healthz;
// POST /maps/check, /translate).
"use strict";

// What each behavior means, in words: the server's own (GET /behaviors), read once at start.
let BEHAVIORS = {};
const SVGNS = "http://www.w3.org/2000/svg";
const FILE_OPTION = "__file__";          // the map select's entry for a map loaded from disk
const R = 20;                            // node radius in SVG units

const $ = (id) => document.getElementById(id);
const state = {
  map: null,        // {source: "server" | "file", name, drawing, doc}
  pos: {},          // node id -> [x, y] in SVG units
  edgeSet: new Set(),
  start: null,
  result: null,     // the JSON /translate returned
  steps: [],        // [{step, from, behavior, to}]: the map edges each step may have used
  step: 0,
  examples: [],
  rawUrl: null,
};

function svg(tag, attrs = {}, parent = null) {
  const el = document.createElementNS(SVGNS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  if (parent) parent.appendChild(el);
  return el;
}

function html(tag, attrs = {}, text = null, parent = null) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  if (text !== null) el.textContent = text;
  if (parent) parent.appendChild(el);
  return el;
}

async function api(path, body) {
  const opts = body === undefined ? {} : {
    method: "POST", headers: {"content-type": "application/json"}, body: JSON.stringify(body)};
  const r = await fetch(path, opts);
  let data;
  try { data = await r.json(); } catch (e) { data = {detail: `HTTP ${r.status}`}; }
  if (!r.ok) throw new Error(data.detail || `HTTP ${r.status}`);
  return data;
}

function setStatus(kind, text) {
  $("status").dataset.status = kind;
  $("status").textContent = kind === "error" ? "" : text;
  $("error").textContent = kind === "error" ? text : "";
}

const fmtConfidence = (c) => (c >= 0.001 ? c.toFixed(3) : c.toExponential(2));
const asList = (n) => (Array.isArray(n) ? n : [n]);
const nodeStr = (n) => (Array.isArray(n) ? "{" + n.join("|") + "}" : n);

// ------------------------------------------------------------------ maps

async function loadServerMaps() {
  const [{maps}, {examples}] = await Promise.all([api("/maps"), api("/examples")]);
  const sel = $("map-select");
  sel.replaceChildren();
  for (const m of maps) {
    html("option", {value: m.name}, `${m.name} (${m.nodes} nodes, ${m.triplets} triplets)`, sel);
  }
  state.examples = examples;
  const ex = $("example-select");
  examples.forEach((e, i) => {
    html("option", {value: String(i)}, `from ${e.start}: ${e.instruction}`, ex);
  });
  if (maps.length) {
    await selectServerMap(maps[0].name);
  } else {
    html("option", {value: ""}, "no maps on the server: load a file", sel);
    setStatus("idle", "The server has no maps: load a map file.");
  }
}

async function selectServerMap(name) {
  const drawing = await api(`/maps/${encodeURIComponent(name)}/drawing`);
  $("map-select").value = name;
  $("map-problems").replaceChildren();
  setMap({source: "server", name, drawing, doc: null});
}

function problemText(p) {
  // the same line `navplan map check` prints (navplan.maps.mapfile.Problem.__str__)
  let where = "";
  if (p.file) where = p.file + (p.line ? `:${p.line}` : "") + ": ";
  else if (p.line) where = `line ${p.line}: `;
  const at = p.path ? `${p.path}: ` : "";
  const tok = p.token !== null && p.token !== undefined ? ` (token '${p.token}')` : "";
  return `${where}${p.severity}: ${at}${p.message}${tok}`;
}

function showProblems(res) {
  const box = $("map-problems");
  box.replaceChildren();
  box.className = "";
  box.removeAttribute("role");
  if (!res.problems.length) return;
  box.className = res.errors ? "problems has-errors" : "problems";
  box.setAttribute("role", res.errors ? "alert" : "status");
  const verdict = res.errors
    ? `${res.file}: ${res.errors} error(s), ${res.warnings} warning(s); the map was not loaded`
    : `${res.file}: ${res.warnings} warning(s)`;
  html("p", {class: "verdict"}, verdict, box);
  const ul = html("ul", {}, null, box);
  for (const p of res.problems) html("li", {class: p.severity}, problemText(p), ul);
}

async function loadFile(file) {
  setStatus("busy", `Checking ${file.name}…`);
  let res;
  try {
    res = await api("/maps/check", {filename: file.name, text: await file.text()});
  } catch (e) {
    showProblems({file: file.name, errors: 1, warnings: 0, problems: [
      {severity: "error", message: e.message, file: file.name}]});
    setStatus("error", `${file.name}: ${e.message}`);
    return;
  }
  showProblems(res);
  if (res.errors || !res.map) {    // nothing else changes: the map on screen stays
    setStatus("error", `${file.name} has ${res.errors} error(s); the map was not loaded.`);
    return;
  }
  const sel = $("map-select");
  let opt = sel.querySelector(`option[value="${FILE_OPTION}"]`);
  if (!opt) opt = html("option", {value: FILE_OPTION}, null, sel);
  opt.textContent = `${file.name} (loaded file)`;
  sel.value = FILE_OPTION;
  state.fileMap = {source: "file", name: res.map.name, drawing: res.map, doc: res.doc};
  setMap(state.fileMap);
  setStatus("done", `Loaded ${file.name}: ${res.map.nodes.length} nodes.`);
}

function setMap(m) {
  clearResult();
  state.map = m;
  $("map-name").textContent = m.drawing.name ? `: ${m.drawing.name}` : "";
  state.edgeSet = new Set(m.drawing.edges.map((e) => `${e.from}|${e.behavior}|${e.to}`));
  const ids = m.drawing.nodes.map((n) => n.id);
  const start = ids.includes(state.start) ? state.start
    : (m.drawing.nodes.find((n) => n.room) || m.drawing.nodes[0] || {}).id || null;
  const sel = $("start-select");
  sel.replaceChildren();
  for (const n of m.drawing.nodes) html("option", {value: n.id}, `${n.id} (${n.kind})`, sel);
  drawMap();
  setStart(start);
}

function setStart(id) {
  if (id !== state.start) clearResult();
  state.start = id;
  if (id) $("start-select").value = id;
  for (const g of document.querySelectorAll("#nodes .node")) {
    const on = g.dataset.id === id;
    g.classList.toggle("start", on);
    g.setAttribute("aria-pressed", on ? "true" : "false");
  }
  drawPath();
}

// ------------------------------------------------------------------ drawing

function drawMap() {
  const d = state.map.drawing;
  const W = 1000, H = 700, PAD = 70;
  const xs = d.nodes.map((n) => n.x), ys = d.nodes.map((n) => n.y);
  const minX = Math.min(...xs), maxX = Math.max(...xs);
  const minY = Math.min(...ys), maxY = Math.max(...ys);
  let s = Math.min((W - 2 * PAD) / (maxX - minX || 1), (H - 2 * PAD) / (maxY - minY || 1));
  // a small map would be blown up to the panel: keep neighbours about 5 radii apart at most
  // (measured in the map's own units, so any node_xy works)
  const near = d.nodes.map((a) => Math.min(...d.nodes.filter((b) => b !== a)
    .map((b) => Math.hypot(a.x - b.x, a.y - b.y)).filter((x) => x > 0), Infinity))
    .filter(Number.isFinite).sort((p, q) => p - q);
  if (near.length) s = Math.min(s, (5 * R) / near[Math.floor(near.length / 2)]);
  const w = Math.max((maxX - minX) * s + 2 * PAD, 0.6 * W);
  const h = Math.max((maxY - minY) * s + 2 * PAD, 0.3 * H);
  const ox = (w - (maxX - minX) * s) / 2, oy = (h - (maxY - minY) * s) / 2;   // centred
  state.pos = {};
  for (const n of d.nodes) {   // node_xy's y points north; the screen's points down
    state.pos[n.id] = [ox + (n.x - minX) * s, oy + (maxY - n.y) * s];
  }
  $("map").setAttribute("viewBox", `0 0 ${w} ${h}`);

  const edges = $("edges");
  edges.replaceChildren();
  const pairs = new Map();
  for (const e of d.edges) {
    if (e.from === e.to) continue;
    const key = [e.from, e.to].sort().join("|");
    if (!pairs.has(key)) pairs.set(key, []);
    pairs.get(key).push(`${e.from} ${e.behavior} ${e.to}`);
  }
  for (const [key, labels] of pairs) {
    const [a, b] = key.split("|");
    const [x1, y1] = state.pos[a], [x2, y2] = state.pos[b];
    const line = svg("line", {x1, y1, x2, y2, class: "edge"}, edges);
    svg("title", {}, line).textContent = labels.join("; ");
  }

  const nodes = $("nodes");
  nodes.replaceChildren();
  for (const n of d.nodes) {
    const [x, y] = state.pos[n.id];
    const g = svg("g", {class: `node ${n.room ? "room" : "passage"} kind-${n.kind}`,
                        transform: `translate(${x},${y})`, tabindex: "0", role: "button",
                        "data-id": n.id, "data-kind": n.kind,
                        "aria-label": `${n.kind} ${n.id}: start here`}, nodes);
    // A corridor position of a layout map ("C-1 nt O-4 K-0 N": a slot and a heading) is a small
    // mark on its corridor, named on hover: there are many, and the corridor is what a reader
    // looks for. Other passages (a bare graph's corridors and halls) are boxes with their name.
    const position = n.id.includes(" nt ");
    const r = position ? R / 3 : R;
    if (n.room) svg("circle", {r: R}, g);
    else svg("rect", {x: -r, y: -r, width: 2 * r, height: 2 * r, rx: position ? 2 : 6}, g);
    const label = position ? "" : n.id;
    svg("text", {class: "label", "text-anchor": "middle", dy: "0.35em"}, g).textContent = label;
    svg("title", {}, g).textContent = `${n.kind} ${n.id}`;
    g.addEventListener("click", () => setStart(n.id));
    g.addEventListener("keydown", (ev) => {
      if (ev.key === "Enter" || ev.key === " ") { ev.preventDefault(); setStart(n.id); }
    });
  }
}

function pathSteps(result) {
  // every map edge step i may have used: from a node of frontier i-1 to one of frontier i
  const out = [];
  for (let i = 1; i < result.nodes.length; i++) {
    const b = result.behaviors[i - 1];
    for (const u of asList(result.nodes[i - 1])) {
      for (const v of asList(result.nodes[i])) {
        if (state.edgeSet.has(`${u}|${b}|${v}`)) out.push({step: i, from: u, behavior: b, to: v});
      }
    }
  }
  return out;
}

function drawPath() {
  const layer = $("path");
  layer.replaceChildren();
  $("here").replaceChildren();
  for (const g of document.querySelectorAll("#nodes .node")) g.classList.remove("end");
  if (state.start && state.pos[state.start]) {
    const [x, y] = state.pos[state.start];
    svg("text", {x, y: y - R - 8, class: "start-label", "text-anchor": "middle"}, $("here"))
      .textContent = "start";
  }
  if (!state.result) return;
  const loopsAt = {}, repeats = {};
  for (const s of state.steps) {
    const g = svg("g", {class: "step", "data-step": s.step, "data-from": s.from,
                        "data-to": s.to, "data-behavior": s.behavior}, layer);
    svg("title", {}, g).textContent = `step ${s.step}: ${s.behavior} from ${s.from} to ${s.to}`;
    const [x1, y1] = state.pos[s.from], [x2, y2] = state.pos[s.to];
    let d, lx, ly;
    if (s.from === s.to) {       // a step that stays on its node (cf along one corridor node)
      const k = (loopsAt[s.from] = (loopsAt[s.from] || 0) + 1) - 1;
      const a = -Math.PI / 2 + k * 0.95;     // the k-th loop on a node: turned a bit further
      const pt = (ang, r) => [x1 + r * Math.cos(ang), y1 + r * Math.sin(ang)];
      const [p0, c0, c1, p1] = [pt(a - 0.35, R + 2), pt(a - 0.45, R * 3.4),
                                pt(a + 0.45, R * 3.4), pt(a + 0.35, R + 5)];
      d = `M${p0} C${c0} ${c1} ${p1}`;
      [lx, ly] = pt(a, R * 3.4);
    } else {
      const dx = x2 - x1, dy = y2 - y1, L = Math.hypot(dx, dy) || 1;
      const ux = dx / L, uy = dy / L, ox = -uy * 5, oy = ux * 5;   // a side per direction
      const sx = x1 + ux * (R + 3) + ox, sy = y1 + uy * (R + 3) + oy;
      const ex = x2 - ux * (R + 6) + ox, ey = y2 - uy * (R + 6) + oy;
      d = `M${sx},${sy} L${ex},${ey}`;
      // an edge walked again (lt, rt, lt, ...) stacks its later labels further out
      const key = `${s.from}|${s.to}`;
      const rep = (repeats[key] = (repeats[key] || 0) + 1) - 1;
      lx = (x1 + x2) / 2 + ox * (3.2 + 3.2 * rep);
      ly = (y1 + y2) / 2 + oy * (3.2 + 3.2 * rep);
    }
    svg("path", {d, class: "step-line", "marker-end": "url(#arrow)"}, g);
    svg("text", {x: lx, y: ly, class: "step-label", "text-anchor": "middle", dy: "0.35em"}, g)
      .textContent = `${s.step}:${s.behavior}`;
  }
  if (state.result.executable) {
    for (const id of state.result.end_nodes) {
      const g = document.querySelector(`#nodes .node[data-id="${CSS.escape(id)}"]`);
      if (g) g.classList.add("end");
    }
  }
  showStep();
}

// ------------------------------------------------------------------ the plan

function clearResult() {
  state.result = null;
  state.steps = [];
  state.step = 0;
  $("plan").hidden = true;
  $("plan-empty").hidden = false;
  $("attention").hidden = true;
  $("attention-empty").hidden = false;
  $("path").replaceChildren();
}

async function translate() {
  const instruction = $("instruction").value;
  if (!state.map) { setStatus("error", "Choose or load a map first."); return; }
  if (!state.start) { setStatus("error", "Choose a start node first."); return; }
  if (!instruction.trim()) {
    setStatus("error", "Type an instruction first.");
    $("instruction").focus();
    return;
  }
  const decoder = document.querySelector('input[name="decoder"]:checked').value;
  const body = {instruction, start: state.start, decoder, attention: true,
                map: state.map.source === "server" ? state.map.name : state.map.doc};
  if (decoder === "beam") {
    const settings = beamSettings();
    if (typeof settings === "string") { setStatus("error", settings); return; }
    Object.assign(body, settings);
  }
  setStatus("busy", "Translating…");
  $("translate").disabled = true;
  try {
    const result = await api("/translate", body);
    showResult(result);
    const n = result.behaviors.length;
    setStatus("done", `Plan of ${n} behavior(s), confidence ${fmtConfidence(result.confidence)}.`);
  } catch (e) {
    setStatus("error", e.message);
  } finally {
    $("translate").disabled = false;
  }
}

// The beam settings the page sends: what its fields say, or a message saying what is wrong.
function beamSettings() {
  const beam = Number($("beam-width").value);
  const alpha = Number($("beam-alpha").value);
  if (!Number.isInteger(beam) || beam < 1 || beam > 32) {
    return "The beam width must be a whole number from 1 to 32.";
  }
  if ($("beam-alpha").value === "" || !Number.isFinite(alpha) || alpha < 0) {
    return "Alpha must be a number of 0 or more.";
  }
  return {beam, alpha, require_room: $("beam-require-room").checked};
}

// The model's dev-chosen beam settings (GET /healthz model.decoding) fill the fields.
async function loadBeamDefaults() {
  const {model} = await api("/healthz");
  $("beam-width").value = model.decoding.beam;
  $("beam-alpha").value = model.decoding.alpha;
  $("beam-require-room").checked = model.decoding.require_room;
}

function showBeamSettings() {
  const decoder = document.querySelector('input[name="decoder"]:checked').value;
  $("beam-settings").disabled = decoder !== "beam";
}

function showResult(r) {
  state.result = r;
  state.steps = pathSteps(r);
  state.step = 0;
  $("plan").hidden = false;
  $("plan-empty").hidden = true;
  // the plan line, as `navplan translate` prints it
  const parts = [r.start];
  r.behaviors.forEach((b, i) => parts.push(b, i + 1 < r.nodes.length ? nodeStr(r.nodes[i + 1]) : "?"));
  $("plan-line").textContent = parts.join(" ");
  let end;
  if (!r.executable) {
    const at = r.failed_at;
    end = `Not executable: behavior ${at + 1} (${r.behaviors[at]}) cannot be done from ` +
          `${nodeStr(r.nodes[r.nodes.length - 1])}.`;
  } else if (r.end_nodes.length > 1) {
    end = `Candidates: ${r.end_nodes.join(", ")} (the map cannot tell which).`;
  } else {
    end = `Ends at ${r.end_nodes[0]}.`;
  }
  $("end").textContent = end;
  $("end").dataset.nodes = r.end_nodes.join(" ");
  $("confidence").textContent = fmtConfidence(r.confidence);
  $("decoder-used").textContent = r.decoder;
  const warn = $("warnings");
  warn.replaceChildren();
  if (!r.warnings.length) html("li", {class: "none"}, "none", warn);
  for (const w of r.warnings) html("li", {}, w, warn);
  const ol = $("behaviors");
  ol.replaceChildren();
  r.behaviors.forEach((b, i) => {
    const li = html("li", {"data-behavior": b, "data-step": String(i + 1)}, null, ol);
    const to = i + 1 < r.nodes.length ? nodeStr(r.nodes[i + 1]) : "cannot be executed";
    const btn = html("button", {type: "button", class: "behavior",
                                "aria-label": `step ${i + 1}: ${b}, ${BEHAVIORS[b] || b}, to ${to}`},
                     null, li);
    html("code", {}, b, btn);
    html("span", {class: "what"}, ` ${BEHAVIORS[b] || ""} → ${to}`, btn);
    btn.addEventListener("click", () => { setStep(i + 1); });
  });
  if (state.rawUrl) URL.revokeObjectURL(state.rawUrl);
  state.rawUrl = URL.createObjectURL(new Blob([JSON.stringify(r, null, 2)],
                                              {type: "application/json"}));
  $("raw-json").href = state.rawUrl;
  setupAttention(r);
  drawPath();
}

function setStep(k) {
  if (!state.result) return;
  state.step = Math.max(0, Math.min(k, state.result.behaviors.length));
  showStep();
}

function showStep() {
  const r = state.result;
  if (!r) return;
  const k = state.step;
  for (const g of document.querySelectorAll("#path .step")) {
    const s = Number(g.dataset.step);
    g.classList.toggle("done", s < k);
    g.classList.toggle("current", s === k);
    g.classList.toggle("todo", s > k);
  }
  for (const li of document.querySelectorAll("#behaviors li")) {
    const s = Number(li.dataset.step);
    li.classList.toggle("current", s === k);
    if (s === k) li.setAttribute("aria-current", "step"); else li.removeAttribute("aria-current");
  }
  const here = $("here");
  for (const el of here.querySelectorAll(".ring")) el.remove();
  const at = k < r.nodes.length ? asList(r.nodes[k]) : [];
  for (const id of at) {
    const [x, y] = state.pos[id] || [null, null];
    if (x === null) continue;
    svg("circle", {cx: x, cy: y, r: R + 9, class: at.length > 1 ? "ring maybe" : "ring",
                   "data-id": id}, here);
  }
  const n = r.behaviors.length;
  let text;
  if (k === 0) text = `Start (step 0 of ${n}): at ${r.start}.`;
  else if (k < r.nodes.length) {
    const b = r.behaviors[k - 1];
    text = `Step ${k} of ${n}: ${b} (${BEHAVIORS[b] || b}), now at ${nodeStr(r.nodes[k])}.`;
  } else {
    text = `Step ${k} of ${n}: ${r.behaviors[k - 1]} cannot be executed from ` +
           `${nodeStr(r.nodes[r.nodes.length - 1])}.`;
  }
  $("step-label").textContent = text;
  $("step-first").disabled = $("step-prev").disabled = k === 0;
  $("step-next").disabled = $("step-last").disabled = k === n;
  showStepWords();
}

// ------------------------------------------------------------------ attention

function setupAttention(r) {
  const a = r.attention;
  if (!a) return;
  $("attention").hidden = false;
  $("attention-empty").hidden = true;
  const sel = $("head-select");
  const keep = Number(sel.value) || 0;
  sel.replaceChildren();
  const H = a.heads.length;
  for (let h = 0; h < H; h++) {
    html("option", {value: String(h)}, H > 1 ? `head ${h + 1} of ${H}` : "soft attention (one head)", sel);
  }
  sel.value = String(keep < H ? keep : 0);
  state.tripletIndex = new Map(a.triplets.map((t, i) => [t, i]));
  showTripletTable();
}

function wordSpans(weights, words, parent) {
  const max = Math.max(...weights, 1e-9);
  words.forEach((w, j) => {
    const span = html("span", {class: "word", "data-weight": String(weights[j]),
                               title: weights[j].toFixed(3)}, w, parent);
    span.style.setProperty("--w", String(weights[j] / max));
    span.setAttribute("aria-label", `${w} ${weights[j].toFixed(3)}`);
    parent.append(" ");
  });
}

function showStepWords() {
  const box = $("step-words");
  box.replaceChildren();
  const r = state.result;
  if (!r || !r.attention) return;
  const head = r.attention.heads[Number($("head-select").value) || 0];
  const k = state.step;
  const used = state.steps.filter((s) => s.step === k);
  if (k === 0) {
    html("p", {class: "hint"}, "Step forward to see which words each step's triplet read.", box);
    return;
  }
  if (!used.length) {
    html("p", {class: "hint"}, "This step uses no edge of the map.", box);
    return;
  }
  for (const s of used) {
    const label = `${s.from} ${s.behavior} ${s.to}`;
    const row = html("div", {class: "reads", "data-triplet": label}, null, box);
    html("code", {class: "triplet"}, label, row);
    const words = html("p", {class: "words"}, null, row);
    wordSpans(head[state.tripletIndex.get(label)], r.attention.words, words);
  }
}

function showTripletTable() {
  const r = state.result;
  const tbody = document.querySelector("#triplet-table tbody");
  tbody.replaceChildren();
  if (!r || !r.attention) return;
  const a = r.attention;
  const head = a.heads[Number($("head-select").value) || 0];
  const stepsOf = new Map();
  for (const s of state.steps) {
    const key = `${s.from} ${s.behavior} ${s.to}`;
    if (!stepsOf.has(key)) stepsOf.set(key, []);
    stepsOf.get(key).push(s.step);
  }
  const only = $("only-path").checked;
  let rows = a.triplets.map((t, i) => ({t, i, steps: stepsOf.get(t) || []}));
  if (only) rows = rows.filter((x) => x.steps.length);
  rows.sort((p, q) => (p.steps[0] || 1e9) - (q.steps[0] || 1e9) || p.i - q.i);
  for (const {t, i, steps} of rows) {
    const tr = html("tr", {"data-triplet": t, class: steps.length ? "on-path" : ""}, null, tbody);
    html("td", {}, steps.join(", "), tr);
    html("th", {scope: "row"}, t, tr);
    const td = html("td", {}, null, tr);
    const w = head[i];
    const top = w.map((x, j) => [x, j]).sort((p, q) => q[0] - p[0]).slice(0, 4);
    td.textContent = top.map(([x, j]) => `${a.words[j]} ${x.toFixed(2)}`).join(", ");
  }
}

// ------------------------------------------------------------------ wiring

function wire() {
  $("map-select").addEventListener("change", async (ev) => {
    const v = ev.target.value;
    try {
      if (v === FILE_OPTION) { if (state.fileMap) setMap(state.fileMap); }
      else if (v) await selectServerMap(v);
    } catch (e) { setStatus("error", e.message); }
  });
  $("map-file").addEventListener("change", async (ev) => {
    const f = ev.target.files[0];
    if (f) await loadFile(f);
    ev.target.value = "";     // the same file may be fixed and loaded again
  });
  $("start-select").addEventListener("change", (ev) => setStart(ev.target.value));
  $("example-select").addEventListener("change", async (ev) => {
    const e = state.examples[Number(ev.target.value)];
    if (!ev.target.value || !e) return;
    try {
      if (e.map && !(state.map && state.map.source === "server" && state.map.name === e.map)) {
        await selectServerMap(e.map);
      }
    } catch (err) { setStatus("error", err.message); }
    $("instruction").value = e.instruction;
    if (state.map && state.map.drawing.nodes.some((n) => n.id === e.start)) setStart(e.start);
  });
  $("translate").addEventListener("click", translate);
  for (const radio of document.querySelectorAll('input[name="decoder"]')) {
    radio.addEventListener("change", showBeamSettings);
  }
  $("step-first").addEventListener("click", () => setStep(0));
  $("step-prev").addEventListener("click", () => setStep(state.step - 1));
  $("step-next").addEventListener("click", () => setStep(state.step + 1));
  $("step-last").addEventListener("click", () => setStep(Infinity));
  $("head-select").addEventListener("change", () => { showStepWords(); showTripletTable(); });
  $("only-path").addEventListener("change", showTripletTable);
  document.addEventListener("keydown", (ev) => {
    const t = ev.target;
    if (t.id === "instruction" && ev.key === "Enter" && (ev.ctrlKey || ev.metaKey)) {
      ev.preventDefault();
      translate();
      return;
    }
    if (["INPUT", "TEXTAREA", "SELECT"].includes(t.tagName) || !state.result) return;
    const moves = {ArrowRight: state.step + 1, ArrowLeft: state.step - 1, Home: 0, End: Infinity};
    if (ev.key in moves && !ev.altKey && !ev.ctrlKey && !ev.metaKey) {
      ev.preventDefault();
      setStep(moves[ev.key]);
    }
  });
}

wire();
showBeamSettings();
api("/behaviors").then((d) => { BEHAVIORS = d.behaviors; })
  .catch((e) => setStatus("error", `Cannot reach the server: ${e.message}`));
loadBeamDefaults().catch((e) => setStatus("error", `Cannot reach the server: ${e.message}`));
loadServerMaps().catch((e) => setStatus("error", `Cannot reach the server: ${e.message}`));
