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
  setStatus("done", res.map.storeys ? `Loaded ${file.name}: ${res.building}.`
    : `Loaded ${file.name}: ${res.map.nodes.length} nodes.`);
}

function setMap(m) {
  clearResult();
  state.map = m;
  state.closures = null;
  const storeys = m.drawing.storeys || null;     // a building: one storey drawn at a time
  $("storey-field").hidden = !storeys;
  state.level = null;
  if (storeys) {
    const sel = $("storey-select");
    sel.replaceChildren();
    for (const s of storeys) html("option", {value: String(s.level)}, `${s.name} (level ${s.level})`, sel);
    const on = storeys.find((s) => s.drawing.nodes.some((n) => n.id === state.start));
    state.level = (on || storeys[0]).level;
    sel.value = String(state.level);
  }
  const d = showStorey();
  const ids = d.nodes.map((n) => n.id);
  const start = ids.includes(state.start) ? state.start
    : (d.nodes.find((n) => n.room) || d.nodes[0] || {}).id || null;
  setStart(start);
  fitView(start ? [start] : []);
}

// The drawing on screen: the map's, or on a building the chosen storey's (state.level).
function drawingOf(m) {
  if (!m.drawing.storeys) return m.drawing;
  return (m.drawing.storeys.find((s) => s.level === state.level) || m.drawing.storeys[0]).drawing;
}

// Draw the map, or the building's chosen storey, with its start choices; its drawing.
function showStorey() {
  const d = drawingOf(state.map);
  const storey = state.level === null ? null
    : state.map.drawing.storeys.find((s) => s.level === state.level);
  const name = storey ? `${state.map.drawing.name}, ${storey.name}` : d.name;
  $("map-name").textContent = name ? `: ${name}` : "";
  state.edgeSet = new Set(d.edges.map((e) => `${e.from}|${e.behavior}|${e.to}`));
  const sel = $("start-select");
  sel.replaceChildren();
  for (const n of d.nodes) html("option", {value: n.id}, `${n.id} (${n.kind})`, sel);
  if (state.start) sel.value = state.start;
  drawMap();
  return d;
}

// Another storey of a building: its part of the plan on screen, the plan kept.
function selectStorey(level) {
  state.level = level;
  showStorey();
  paintClosures();
  if (state.result) state.steps = pathSteps(state.result);
  drawPath();
  const on = state.result ? state.result.nodes.flatMap(asList).filter((n, i) => onStorey(i)) : [];
  fitView(on.length ? on : (state.start ? [state.start] : []));
}

// Whether node i of the plan on screen is on the storey drawn (always, on a map of one storey).
function onStorey(i) {
  const r = state.result;
  if (state.level === null || !r) return true;
  return Boolean(r.poses && r.poses[i] && r.poses[i].level === state.level);
}

// What a step does, in words: a behavior's meaning (GET /behaviors), or a building's link step.
function meaning(b) {
  const link = /^(lift|stairs):(-?\d+)$/.exec(b);
  return BEHAVIORS[b] || (link ? `take the ${link[1]} to level ${link[2]}` : "");
}

// Said after a plan across storeys: the page draws one at a time.
function storeysNote(r) {
  return r.behaviors.some((b) => /^(lift|stairs):/.test(b))
    ? " It crosses storeys: choose the storey to see each part." : "";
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

// Sizes in SVG units. A floor plan is drawn at U units a floor-plan unit (a slot is 1.5 of
// them); a bare graph's nodes are circles of radius R. ``state.k`` scales strokes and fonts.
const U = 100;
const TOUCH_PX = 44;                     // the least a room may measure on a narrow screen
const NARROW = window.matchMedia("(max-width: 52rem)");

function drawMap() {
  const d = drawingOf(state.map);
  state.floor = d.floor || null;
  state.k = state.floor ? 2.3 : 1;
  $("map").style.setProperty("--k", state.k);
  state.pos = {};
  state.boxes = {};          // room id -> [x, y] of its drawn centre
  state.obstacles = [];      // what step labels must not cover: {x, y, w, h}
  $("floor").replaceChildren();
  $("edges").replaceChildren();
  $("hall-labels").replaceChildren();
  $("closures").replaceChildren();
  if (state.floor) drawFloor(d); else drawGraph(d);
  drawNodes(d);
  drawLegend(d);
}

function drawFloor(d) {
  const f = state.floor;
  const at = ([x, y]) => [x * U, -y * U];      // the floor's y points north; the screen's down
  for (const n of d.nodes) state.pos[n.id] = at([n.x, n.y]);
  const layer = $("floor");
  const xs = [], ys = [];
  for (const c of f.corridors) {
    const pts = c.band.map(at);
    pts.forEach(([x, y]) => { xs.push(x); ys.push(y); });
    svg("polygon", {points: pts.map((p) => p.join(",")).join(" "), class: "band"}, layer);
  }
  for (const h of f.halls) {
    const [x, y] = at(h.at);
    svg("circle", {cx: x, cy: y, r: h.r * U, class: "hall"}, layer);
    // above the path (which crosses the hall) and the corridor positions' marks there, on
    // a halo of the hall's grey
    const t = svg("text", {x, y, dy: "0.35em", "text-anchor": "middle", class: "hall-label"},
                  $("hall-labels"));
    t.textContent = "hall";
    state.obstacles.push(bbox(t));
  }
  for (const c of f.corridors) {     // the name in the middle of its bar, along it
    const pts = c.band.map(at);
    const cx = pts.reduce((a, p) => a + p[0], 0) / 4, cy = pts.reduce((a, p) => a + p[1], 0) / 4;
    const vertical = Math.abs(pts[0][1] - pts[1][1]) > Math.abs(pts[0][0] - pts[1][0]);
    const t = svg("text", {x: cx, y: cy, dy: "0.35em", "text-anchor": "middle",
                           class: "corridor-label",
                           transform: vertical ? `rotate(-90 ${cx} ${cy})` : ""}, layer);
    t.textContent = c.name;
    const r = bbox(t);       // getBBox is before the rotation: turn the box about its centre
    state.obstacles.push(vertical ? {x: cx - r.h / 2, y: cy - r.w / 2, w: r.h, h: r.w} : r);
  }
  const [bw, bh] = f.box.map((v) => v * U);
  for (const r of f.rooms) {
    const [x, y] = at(r.box);
    state.boxes[r.id] = [x, y];
    xs.push(x - bw / 2, x + bw / 2);
    ys.push(y - bh / 2, y + bh / 2);
    const [a, b] = r.door.map(at);
    svg("line", {x1: a[0], y1: a[1], x2: b[0], y2: b[1], class: "door"}, layer);
  }
  state.target = Math.min(bw, bh);
  const pad = 0.4 * U;
  state.bounds = [Math.min(...xs) - pad, Math.min(...ys) - pad,
                  Math.max(...xs) + pad, Math.max(...ys) + pad];
}

function drawGraph(d) {
  const xs = d.nodes.map((n) => n.x), ys = d.nodes.map((n) => n.y);
  const minX = Math.min(...xs), maxY = Math.max(...ys);
  // neighbours about 5 radii apart (measured in the map's own units, so any node_xy works)
  const near = d.nodes.map((a) => Math.min(...d.nodes.filter((b) => b !== a)
    .map((b) => Math.hypot(a.x - b.x, a.y - b.y)).filter((x) => x > 0), Infinity))
    .filter(Number.isFinite).sort((p, q) => p - q);
  const s = near.length ? (5 * R) / near[Math.floor(near.length / 2)] : 1;
  for (const n of d.nodes) state.pos[n.id] = [(n.x - minX) * s, (maxY - n.y) * s];
  const pad = 3 * R;
  const px = Object.values(state.pos).map((p) => p[0]), py = Object.values(state.pos).map((p) => p[1]);
  state.bounds = [Math.min(...px) - pad, Math.min(...py) - pad,
                  Math.max(...px) + pad, Math.max(...py) + pad];
  state.target = 2 * R;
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
    const line = svg("line", {x1, y1, x2, y2, class: "edge"}, $("edges"));
    svg("title", {}, line).textContent = labels.join("; ");
  }
}

function drawNodes(d) {
  const nodes = $("nodes");
  nodes.replaceChildren();
  const f = state.floor;
  const [bw, bh] = f ? f.box.map((v) => v * U) : [2 * R, 2 * R];
  for (const n of d.nodes) {
    // A corridor position of a layout map ("C-1 nt O-4 K-0 N": a slot and a heading) is a small
    // mark on its corridor, named on hover and chosen in the start list: there are many, too
    // small to tap. Rooms (and a bare graph's corridors and halls) are buttons.
    const position = n.id.includes(" nt ");
    const [x, y] = (f && state.boxes[n.id]) || state.pos[n.id];
    const g = svg("g", {class: `node ${n.room ? "room" : "passage"} kind-${n.kind}`,
                        transform: `translate(${x},${y})`, "data-id": n.id, "data-kind": n.kind},
                  nodes);
    if (position) {
      g.classList.add("position");
      svg("circle", {r: 6}, g);
      svg("title", {}, g).textContent = `${n.kind} ${n.id}`;
      continue;
    }
    g.setAttribute("tabindex", "0");
    g.setAttribute("role", "button");
    g.setAttribute("aria-label", `${n.kind} ${n.id}: start here`);
    if (f) svg("rect", {x: -bw / 2, y: -bh / 2, width: bw, height: bh, rx: 6}, g);
    else if (n.room) svg("circle", {r: R}, g);
    else svg("rect", {x: -R, y: -R, width: 2 * R, height: 2 * R, rx: 6}, g);
    svg("text", {class: "label", "text-anchor": "middle", dy: "0.35em"}, g).textContent = n.id;
    svg("title", {}, g).textContent = `${n.kind} ${n.id}`;
    state.obstacles.push({x: x - bw / 2, y: y - bh / 2, w: bw, h: bh});
    g.addEventListener("click", () => { if (!view.dragged) setStart(n.id); });
    g.addEventListener("keydown", (ev) => {
      if (ev.key === "Enter" || ev.key === " ") { ev.preventDefault(); setStart(n.id); }
    });
  }
}

// Where a node is drawn: a room's box centre on a floor plan, else its position.
const drawnAt = (id) => (state.floor && state.boxes[id]) || state.pos[id];

function drawLegend(d) {
  const ul = $("legend");
  ul.replaceChildren();
  const kinds = [...new Set(d.nodes.filter((n) => !n.id.includes(" nt ")).map((n) => n.kind))];
  for (const kind of kinds.sort()) {
    const li = html("li", {"data-kind": kind}, null, ul);
    html("span", {class: `swatch kind-${kind}`, "aria-hidden": "true"}, null, li);
    li.append(kind);
  }
  if (state.floor) {
    const li = html("li", {}, null, ul);
    html("span", {class: "swatch corridor-swatch", "aria-hidden": "true"}, null, li);
    li.append("corridor");
  }
  for (const [cls, text] of [["plan-swatch", "plan (current step thicker)"],
                             ["start-swatch", "start"], ["ring-swatch", "the robot here"],
                             ["end-swatch", "end"]]) {
    const li = html("li", {}, null, ul);
    html("span", {class: `swatch ${cls}`, "aria-hidden": "true"}, null, li);
    li.append(text);
  }
}

// ------------------------------------------------------------------ pan and zoom

const view = {x: 0, y: 0, z: 1, dragged: false};   // top-left corner in SVG units; px a unit

function applyView() {
  const el = $("map");
  const w = el.clientWidth / view.z, h = el.clientHeight / view.z;
  el.setAttribute("viewBox", `${view.x} ${view.y} ${w} ${h}`);
}

// [x0, y0, x1, y1] round boxes and points ([x, y]).
function union(items) {
  const xs = items.flatMap((b) => (b.length === 4 ? [b[0], b[2]] : [b[0]]));
  const ys = items.flatMap((b) => (b.length === 4 ? [b[1], b[3]] : [b[1]]));
  return [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)];
}

// The boxes of the plan's path and of the start's and the robot's marks: their labels may
// reach past the rooms, and a fitted view shows them whole.
function markBoxes() {
  const gap = 4 * (state.k || 1);
  return [$("path"), $("here")].filter((g) => g.childElementCount).map((g) => {
    const b = g.getBBox();
    return [b.x - gap, b.y - gap, b.x + b.width + gap, b.y + b.height + gap];
  });
}

// The whole map and the plan's labels in the panel. Where that makes rooms smaller than a
// finger on a narrow screen: the nodes ``focus`` (the start, a plan's walk) and the labels
// as large as fits, rooms at least TOUCH_PX (pan and zoom reach the rest).
function fitView(focus = []) {
  const el = $("map");
  const marks = markBoxes();
  const [x0, y0, x1, y1] = union([state.bounds, ...marks]);
  const cw = el.clientWidth || 600, ch = el.clientHeight || 400;
  let z = Math.min(cw / (x1 - x0), ch / (y1 - y0));
  let [cx, cy] = [(x0 + x1) / 2, (y0 + y1) / 2];
  const at = focus.map(drawnAt).filter(Boolean);
  if (NARROW.matches && z * state.target < TOUCH_PX) {
    z = TOUCH_PX / state.target;
    if (at.length) {
      const pad = 2 * state.target;
      const [fx0, fy0, fx1, fy1] = union([...at.map(([x, y]) => [x - pad, y - pad, x + pad, y + pad]),
                                          ...marks]);
      z = Math.max(z, Math.min(cw / (fx1 - fx0), ch / (fy1 - fy0)));
      [cx, cy] = [(fx0 + fx1) / 2, (fy0 + fy1) / 2];
    }
  }
  view.z = z;
  view.x = cx - cw / z / 2;
  view.y = cy - ch / z / 2;
  applyView();
}

function zoomBy(f, px = null, py = null) {
  const el = $("map");
  const r = el.getBoundingClientRect();
  if (px === null) { px = r.width / 2; py = r.height / 2; }
  const ux = view.x + px / view.z, uy = view.y + py / view.z;    // keep this point still
  view.z = Math.max(0.02, Math.min(view.z * f, 20));
  view.x = ux - px / view.z;
  view.y = uy - py / view.z;
  applyView();
}

function wirePanZoom() {
  const el = $("map");
  const down = new Map();      // pointer id -> [x, y] where it is
  let last = null;             // one pointer: where it was; two: their distance and midpoint
  el.addEventListener("pointerdown", (ev) => {
    down.set(ev.pointerId, [ev.clientX, ev.clientY]);
    view.dragged = false;
    last = null;
  });
  el.addEventListener("pointermove", (ev) => {
    if (!down.has(ev.pointerId)) return;
    const before = down.get(ev.pointerId);
    down.set(ev.pointerId, [ev.clientX, ev.clientY]);
    const pts = [...down.values()];
    if (pts.length === 1) {
      const [x0, y0] = last || before;
      const dx = ev.clientX - x0, dy = ev.clientY - y0;
      // a click wobbles a little: a pan starts past 5 px (then no room is chosen)
      if (!view.dragged && Math.hypot(ev.clientX - before[0], ev.clientY - before[1]) < 5 && !last) {
        last = before;
        return;
      }
      if (!view.dragged) { view.dragged = true; el.setPointerCapture(ev.pointerId); }
      view.x -= dx / view.z;
      view.y -= dy / view.z;
      last = [ev.clientX, ev.clientY];
      applyView();
    } else if (pts.length === 2) {
      view.dragged = true;
      const dist = Math.hypot(pts[0][0] - pts[1][0], pts[0][1] - pts[1][1]);
      const r = el.getBoundingClientRect();
      const mx = (pts[0][0] + pts[1][0]) / 2 - r.left, my = (pts[0][1] + pts[1][1]) / 2 - r.top;
      if (last && last.length === 3) zoomBy(dist / last[2], mx, my);
      last = [mx, my, dist];
    }
  });
  const up = (ev) => { down.delete(ev.pointerId); last = null; };
  el.addEventListener("pointerup", up);
  el.addEventListener("pointercancel", up);
  // the wheel zooms with Ctrl (a touchpad's pinch is one): a plain wheel scrolls the page
  el.addEventListener("wheel", (ev) => {
    if (!ev.ctrlKey && !ev.metaKey) return;
    ev.preventDefault();
    const r = el.getBoundingClientRect();
    zoomBy(Math.exp(-ev.deltaY * 0.002), ev.clientX - r.left, ev.clientY - r.top);
  }, {passive: false});
  $("zoom-in").addEventListener("click", () => zoomBy(1.4));
  $("zoom-out").addEventListener("click", () => zoomBy(1 / 1.4));
  $("zoom-fit").addEventListener("click", () => fitView(state.start ? [state.start] : []));
  window.addEventListener("resize", () => { if (state.bounds) applyView(); });
}

// ------------------------------------------------------------------ the path

function pathSteps(result) {
  // every map edge step i may have used: from a node of frontier i-1 to one of frontier i
  const out = [];
  for (let i = 1; i < result.nodes.length; i++) {
    if (!onStorey(i - 1) || !onStorey(i)) continue;     // a step on another storey
    const b = result.behaviors[i - 1];
    for (const u of asList(result.nodes[i - 1])) {
      for (const v of asList(result.nodes[i])) {
        if (state.edgeSet.has(`${u}|${b}|${v}`)) out.push({step: i, from: u, behavior: b, to: v});
      }
    }
  }
  return out;
}

function bbox(el) {
  const b = el.getBBox();
  return {x: b.x, y: b.y, w: b.width, h: b.height};
}

const overlap = (a, b) => Math.max(0, Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x)) *
                          Math.max(0, Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y));

// Put a label at the first of ``spots`` where it covers no room and no other label (else
// where it covers least): the rooms' names and the steps' numbers stay readable.
function placeLabel(text, spots, taken) {
  text.setAttribute("x", 0);
  text.setAttribute("y", 0);
  const b = bbox(text), gap = 3 * state.k;
  let best = null, bestCover = Infinity;
  for (const [x, y] of spots) {
    const r = {x: x + b.x - gap, y: y + b.y - gap, w: b.w + 2 * gap, h: b.h + 2 * gap};
    let cover = 0;
    for (const o of taken) {
      cover += overlap(r, o);
      if (cover >= bestCover) break;
    }
    if (cover < bestCover) { best = [x, y]; bestCover = cover; }
    if (cover === 0) break;
  }
  text.setAttribute("x", best[0]);
  text.setAttribute("y", best[1]);
  taken.push({x: best[0] + b.x, y: best[1] + b.y, w: b.w, h: b.h});
}

// Spots round (x, y), nearest first: on the side (nx, ny) first, then the other, then along.
function spotsAround(x, y, nx, ny, ux, uy, reach) {
  const out = [];
  for (const d of [0.7, 1, 1.4, 1.9, 2.5, 3.2, 4, 5]) {
    for (const t of [0, 0.5, -0.5, 1, -1, 1.6, -1.6]) {
      for (const side of [1, -1]) {
        out.push([x + side * nx * d * reach + ux * t * reach, y + side * ny * d * reach + uy * t * reach]);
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
  const k = state.k || 1;
  const taken = state.obstacles ? [...state.obstacles] : [];
  if (state.start && drawnAt(state.start)) {
    const [x, y] = drawnAt(state.start);
    const t = svg("text", {x, y, class: "start-label", "text-anchor": "middle"}, $("here"));
    t.textContent = "start";
    const r = ringRadius(state.start);
    placeLabel(t, [[x, y - r - 6 * k], [x, y + r + 16 * k], ...spotsAround(x, y, 0, -1, 1, 0, r + 10 * k)],
               taken);
  }
  if (!state.result) return;
  const loopsAt = {}, repeats = {};
  const labels = [];
  for (const s of state.steps) {
    const g = svg("g", {class: "step", "data-step": s.step, "data-from": s.from,
                        "data-to": s.to, "data-behavior": s.behavior}, layer);
    svg("title", {}, g).textContent = `step ${s.step}: ${s.behavior} from ${s.from} to ${s.to}`;
    const [x1, y1] = state.pos[s.from], [x2, y2] = state.pos[s.to];
    let d, spots;
    if (s.from === s.to) {       // a step that stays on its node (cf along one corridor node)
      const n = (loopsAt[s.from] = (loopsAt[s.from] || 0) + 1) - 1;
      const a = -Math.PI / 2 + n * 0.95;     // the n-th loop on a node: turned a bit further
      const pt = (ang, r) => [x1 + r * Math.cos(ang), y1 + r * Math.sin(ang)];
      const [p0, c0, c1, p1] = [pt(a - 0.35, R + 2), pt(a - 0.45, R * 3.4),
                                pt(a + 0.45, R * 3.4), pt(a + 0.35, R + 5)];
      d = `M${p0} C${c0} ${c1} ${p1}`;
      const [lx, ly] = pt(a, R * 3.4);
      spots = spotsAround(lx, ly, Math.cos(a), Math.sin(a), -Math.sin(a), Math.cos(a), 12);
    } else {
      const dx = x2 - x1, dy = y2 - y1, L = Math.hypot(dx, dy);
      // two nodes at one point (the headings of a hall crossing): look for room sideways
      const [ux, uy] = L > 1e-6 ? [dx / L, dy / L] : [0, 1];
      const lane = state.floor ? 0 : 5;        // a bare graph: a side per direction
      const ox = -uy * lane, oy = ux * lane;
      const cut1 = edgeCut(s.from, ux, uy), cut2 = edgeCut(s.to, ux, uy);
      const sx = x1 + ux * cut1 + ox, sy = y1 + uy * cut1 + oy;
      const ex = x2 - ux * (cut2 + 3 * k) + ox, ey = y2 - uy * (cut2 + 3 * k) + oy;
      d = `M${sx},${sy} L${ex},${ey}`;
      // an edge walked again (lt, rt, lt, ...) looks for its label further out
      const key = `${s.from}|${s.to}`;
      const rep = (repeats[key] = (repeats[key] || 0) + 1) - 1;
      spots = spotsAround((x1 + x2) / 2, (y1 + y2) / 2, -uy, ux, ux, uy, (14 + 10 * rep) * k)
        .slice(rep * 2);
    }
    svg("path", {d, class: "step-line", "marker-end": "url(#arrow)"}, g);
    const t = svg("text", {class: "step-label", "text-anchor": "middle", dy: "0.35em"}, g);
    t.textContent = `${s.step}:${s.behavior}`;
    labels.push([t, spots]);
  }
  for (const [t, spots] of labels) placeLabel(t, spots, taken);
  if (state.result.executable) {
    for (const id of state.result.end_nodes) {
      const g = document.querySelector(`#nodes .node[data-id="${CSS.escape(id)}"]`);
      if (g) g.classList.add("end");
    }
  }
  showStep();
}

// How far from a node's point a step's line along (ux, uy) starts or ends: at the edge of a
// room's box or a graph's circle (not over the name), at the point itself on a corridor.
function edgeCut(id, ux, uy) {
  if (!state.floor) return R + 3;
  if (!state.boxes[id]) return 0;
  const [bw, bh] = state.floor.box.map((v) => v * U / 2);
  return Math.min(Math.abs(ux) > 1e-9 ? bw / Math.abs(ux) : Infinity,
                  Math.abs(uy) > 1e-9 ? bh / Math.abs(uy) : Infinity);
}

// the ring round a node where the robot is: round a room's box, a corridor position's point
// or a graph's circle
function ringRadius(id) {
  if (!state.floor) return R + 9;
  return state.boxes[id] ? Math.hypot(...state.floor.box) * U / 2 + 6 : 0.3 * U;
}

// ------------------------------------------------------------------ the plan

const PLAN_EMPTY = "Choose a start, type an instruction and press Translate.";

// No plan on screen: none yet, or (``failure``) the last translation failed, which the Plan
// panel says too, so that no stale plan is read as the answer to the new instruction.
function clearResult(failure = null) {
  state.result = null;
  state.steps = [];
  state.step = 0;
  $("plan").hidden = true;
  $("plan-empty").hidden = false;
  $("plan-empty").textContent = failure ? `No plan: ${failure}` : PLAN_EMPTY;
  $("plan-empty").classList.toggle("failed", Boolean(failure));
  $("attention").hidden = true;
  $("attention-empty").hidden = false;
  $("path").replaceChildren();
}

function translationFailed(message) {
  clearResult(message);
  drawPath();
  setStatus("error", message);
}

async function translate() {
  const instruction = $("instruction").value;
  if (!state.map) { translationFailed("Choose or load a map first."); return; }
  if (!state.start) { translationFailed("Choose a start node first."); return; }
  if (!instruction.trim()) {
    translationFailed("Type an instruction first.");
    $("instruction").focus();
    return;
  }
  const decoder = document.querySelector('input[name="decoder"]:checked').value;
  const body = {instruction, start: state.start, decoder, attention: true, map: requestMap()};
  if (decoder === "beam") {
    const settings = beamSettings();
    if (typeof settings === "string") { translationFailed(settings); return; }
    Object.assign(body, settings);
  }
  const closed = closedTokens();
  if (closed.length) body.closed = closed;
  setStatus("busy", "Translating…");
  $("translate").disabled = true;
  try {
    await drawClosures(closed);
    const result = await api("/translate", body);
    showResult(result);
    const n = result.behaviors.length;
    setStatus("done", `Plan of ${n} behavior(s), confidence ${fmtConfidence(result.confidence)}.` +
              storeysNote(result));
  } catch (e) {
    translationFailed(e.message);
  } finally {
    $("translate").disabled = false;
  }
}

// A route to a named place: the shortest plan from the start, shown as a translation's.
async function routeTo() {
  const to = $("route-to").value;
  if (!state.map) { translationFailed("Choose or load a map first."); return; }
  if (!state.start) { translationFailed("Choose a start node first."); return; }
  if (!to.trim()) {
    translationFailed("Type a place to go to first.");
    $("route-to").focus();
    return;
  }
  const body = {to, start: state.start, map: requestMap()};
  const closed = closedTokens();
  if (closed.length) body.closed = closed;
  setStatus("busy", "Routing…");
  $("route").disabled = true;
  try {
    await drawClosures(closed);
    const result = await api("/route", body);
    clearResult();            // a route reads no words: no attention to keep from before
    showResult(result);
    setStatus("done", `Route of ${result.behaviors.length} behavior(s) to ${result.destination}.` +
              storeysNote(result));
  } catch (e) {
    translationFailed(e.message);
  } finally {
    $("route").disabled = false;
  }
}

// The map a request names: the server's by name, a loaded file's as its document.
function requestMap() {
  return state.map.source === "server" ? state.map.name : state.map.doc;
}

// The closures the page sends: the field's tokens, split at commas.
function closedTokens() {
  return $("closed").value.split(",").map((t) => t.trim()).filter((t) => t);
}

// What the request closes, drawn over the map where the server's pictures draw it (POST
// /maps/closures): a cross on a closed door or hall, a hatched stretch over closed corridor
// slots, a cross on a closed node of a graph map. A token that names nothing is an error.
async function drawClosures(tokens) {
  state.closures = null;
  paintClosures();
  if (!tokens.length) return;
  state.closures = await api("/maps/closures", {map: requestMap(), closed: tokens});
  paintClosures();
}

// The closures fetched last, on the map or storey drawn (a building's are per storey).
function paintClosures() {
  const layer = $("closures");
  layer.replaceChildren();
  $("legend").querySelector(".closed-item")?.remove();
  const all = state.closures;
  if (!all) return;
  const none = {crosses: [], stretches: [], nodes: []};
  const marks = all.storeys ? all.storeys[String(state.level)] || none : all;
  const at = ([x, y]) => [x * U, -y * U];
  for (const corners of marks.stretches) {
    svg("polygon", {points: corners.map(at).map((p) => p.join(",")).join(" "),
                    class: "closed-stretch"}, layer);
  }
  const cross = ([x, y], r) => svg("path", {
    d: `M${x - r},${y - r}L${x + r},${y + r}M${x - r},${y + r}L${x + r},${y - r}`,
    class: "closed-cross"}, layer);
  const r = state.floor ? 0.3 * U : R;
  for (const c of marks.crosses) cross(at(c), r);
  for (const id of marks.nodes) if (state.pos[id]) cross(state.pos[id], r);
  const li = html("li", {class: "closed-item"}, null, $("legend"));
  html("span", {class: "swatch closed-swatch", "aria-hidden": "true"}, null, li);
  li.append("closed: " + all.closures.map((c) => c.what).join("; "));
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
  $("plan-words").textContent = r.in_words;     // worded by the server (navplan.translate.describe)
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
  // the question to ask where the best two plans are close, and the other plans
  $("clarify").hidden = !r.clarify;
  $("clarify").textContent = r.clarify || "";
  const alts = $("alternatives");
  alts.replaceChildren();
  const others = (r.alternatives || []).slice(1);
  if (!others.length) html("li", {class: "none"}, "none", alts);
  for (const a of others) {
    const ends = a.end_room || a.end_nodes.join(", ") || "nowhere";
    html("li", {title: a.in_words},
         `${fmtConfidence(a.probability)}: ${a.behaviors.join(" ")} (ends at ${ends})`, alts);
  }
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
                                "aria-label": `step ${i + 1}: ${b}, ${meaning(b) || b}, to ${to}`},
                     null, li);
    html("code", {}, b, btn);
    html("span", {class: "what"}, ` ${meaning(b)} → ${to}`, btn);
    btn.addEventListener("click", () => { setStep(i + 1); });
  });
  if (state.rawUrl) URL.revokeObjectURL(state.rawUrl);
  state.rawUrl = URL.createObjectURL(new Blob([JSON.stringify(r, null, 2)],
                                              {type: "application/json"}));
  $("raw-json").href = state.rawUrl;
  setupAttention(r);
  drawPath();
  fitView(r.nodes.flatMap(asList));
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
    const [x, y] = drawnAt(id) || [null, null];
    if (x === null || !onStorey(k)) continue;
    svg("circle", {cx: x, cy: y, r: ringRadius(id), class: at.length > 1 ? "ring maybe" : "ring",
                   "data-id": id}, here);
  }
  const n = r.behaviors.length;
  let text;
  if (k === 0) text = `Start (step 0 of ${n}): at ${r.start}.`;
  else if (k < r.nodes.length) {
    const b = r.behaviors[k - 1];
    text = `Step ${k} of ${n}: ${b} (${meaning(b) || b}), now at ${nodeStr(r.nodes[k])}.`;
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
  $("storey-select").addEventListener("change", (ev) => selectStorey(Number(ev.target.value)));
  $("example-select").addEventListener("change", async (ev) => {
    const e = state.examples[Number(ev.target.value)];
    if (!ev.target.value || !e) return;
    try {
      if (e.map && !(state.map && state.map.source === "server" && state.map.name === e.map)) {
        await selectServerMap(e.map);
      }
    } catch (err) { setStatus("error", err.message); }
    $("instruction").value = e.instruction;
    if (state.map && drawingOf(state.map).nodes.some((n) => n.id === e.start)) setStart(e.start);
  });
  $("translate").addEventListener("click", translate);
  $("route").addEventListener("click", routeTo);
  $("route-to").addEventListener("keydown", (e) => { if (e.key === "Enter") routeTo(); });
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
wirePanZoom();
showBeamSettings();
api("/behaviors").then((d) => { BEHAVIORS = d.behaviors; })
  .catch((e) => setStatus("error", `Cannot reach the server: ${e.message}`));
loadBeamDefaults().catch((e) => setStatus("error", `Cannot reach the server: ${e.message}`));
loadServerMaps().catch((e) => setStatus("error", `Cannot reach the server: ${e.message}`));
