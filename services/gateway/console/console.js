// The smmp console: a live map of the room and the goal, fed by /v1/map, /v1/state and
// /v1/events; every action on the page is the REST call a script would make.
"use strict";

const SVG = "http://www.w3.org/2000/svg";
const POLL_MS = 300;
const PEDESTRIAN_HORIZON = 3.0; // s of constant-velocity prediction drawn (the MPC's model)
const DRAG_SECONDS = 2.0; // a drag of d metres gives a pedestrian d / 2 s of velocity
const MAX_SPEED = 1.5; // m/s
const $ = (id) => document.getElementById(id);

const ui = { map: null, state: null, dragging: null, pedestrianCount: 0, eventCount: 0 };
window.smmpConsole = ui; // for people debugging the page, and for its browser test

// --- REST ---------------------------------------------------------------------------------
function headers(json) {
  const h = {};
  const token = sessionStorage.getItem("smmp-token");
  if (token) h.Authorization = `Bearer ${token}`;
  if (json) h["Content-Type"] = "application/json";
  return h;
}

async function api(method, path, body) {
  const response = await fetch(path, {
    method,
    headers: headers(body !== undefined),
    body: body !== undefined ? JSON.stringify(body) : undefined,
  });
  if (response.status === 401) {
    $("token-box").hidden = false;
    throw new Error("this gateway needs its token");
  }
  const data = await response.json().catch(() => ({}));
  if (!response.ok) throw new Error(data.detail || `${method} ${path}: ${response.status}`);
  return data;
}

function say(text) {
  $("status-line").textContent = text;
}

async function act(what, method, path, body) {
  try {
    const reply = await api(method, path, body);
    say(`${what}: ${reply.message || reply.status || "ok"}`);
    return reply;
  } catch (err) {
    say(`${what} refused: ${err.message}`);
    return null;
  }
}

// --- drawing ------------------------------------------------------------------------------
function el(name, attrs, parent) {
  const node = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (parent) parent.appendChild(node);
  return node;
}

const points = (pts) => pts.map(([x, y]) => `${x},${y}`).join(" ");

function shape(f, parent) {
  const attrs = { class: f.role, "data-owner": f.owner, "data-link": f.link };
  if (f.role === "movable") attrs["data-object"] = f.owner;
  if (f.circle) {
    const [cx, cy, r] = f.circle;
    return el("circle", { ...attrs, cx, cy, r }, parent);
  }
  return el("polygon", { ...attrs, points: points(f.polygon) }, parent);
}

function draw() {
  const map = ui.map;
  const svg = $("map");
  if (!map) return;
  const [x0, y0, x1, y1] = map.bounds;
  svg.setAttribute("viewBox", `${x0} ${-y1} ${x1 - x0} ${y1 - y0}`);
  svg.replaceChildren();
  const world = el("g", { id: "world", transform: "scale(1,-1)" }, svg);
  const labels = el("g", { id: "labels" }, svg);
  const order = ["wall", "furniture", "articulated", "robot", "movable"];
  const footprints = [...map.footprints].sort(
    (a, b) => order.indexOf(a.role) - order.indexOf(b.role) || a.top - b.top,
  );
  const layer = {};
  for (const role of order) layer[role] = el("g", { id: `layer-${role}` }, world);
  for (const s of map.surfaces)
    el("polygon", { class: "surface", points: points(s.polygon), "data-surface": `${s.owner}/${s.name}` }, layer.furniture);
  for (const w of map.swings) el("polyline", { class: "swing", points: points(w.path) }, layer.articulated);
  for (const f of footprints) shape(f, f.role === "robot" ? layer.robot : layer[f.role]);
  layer.robot.setAttribute("id", "robot");
  const named = new Set();
  for (const f of map.footprints) {
    if (f.role === "wall" || f.role === "robot" || named.has(f.owner)) continue;
    named.add(f.owner);
    const [cx, cy] = f.circle ? f.circle : centroid(f.polygon);
    el("text", { x: cx, y: -cy }, labels).textContent = f.owner;
  }
  const state = ui.state;
  if (!state) return;
  if (state.plan_path.length)
    el("polyline", { id: "plan-path", class: "plan", points: points(state.plan_path) }, world);
  if (state.prediction.length)
    el("polyline", { id: "prediction", class: "prediction", points: points(state.prediction) }, world);
  const people = el("g", { id: "people" }, world);
  for (const p of state.pedestrians) {
    const [x, y] = p.position;
    const [vx, vy] = p.velocity;
    el("line", { class: "person-path", x1: x, y1: y, x2: x + vx * PEDESTRIAN_HORIZON, y2: y + vy * PEDESTRIAN_HORIZON }, people);
    el("circle", { class: "person", cx: x, cy: y, r: p.radius, "data-pedestrian": p.id }, people);
  }
  if (ui.dragging && ui.dragging.to) {
    const { from, to } = ui.dragging;
    el("line", { id: "drag", class: "drag", x1: from[0], y1: from[1], x2: to[0], y2: to[1] }, world);
  }
}

function centroid(polygon) {
  const n = polygon.length || 1;
  return [polygon.reduce((s, p) => s + p[0], 0) / n, polygon.reduce((s, p) => s + p[1], 0) / n];
}

function showGoal() {
  const goal = ui.state && ui.state.goal;
  if (!goal) return;
  $("goal-summary").textContent = `${goal.id}: ${goal.status}${goal.reason ? ` (${goal.reason})` : ""} · ${goal.facts.join(" ")}`;
  $("goal-summary").dataset.status = goal.status;
  $("goal-progress").value = goal.progress;
  const plan = goal.plans.length ? goal.plans[goal.plans.length - 1] : null;
  const actions = $("plan-actions");
  actions.replaceChildren();
  if (plan) {
    // the newest plan is for what was left of the goal when it was made
    const current = plan.actions.indexOf(goal.current_action);
    plan.actions.forEach((a, i) => {
      const li = document.createElement("li");
      li.textContent = a;
      if (goal.status === "succeeded" || (current >= 0 && i < current)) li.className = "done";
      else if (i === current) li.className = "current";
      actions.appendChild(li);
    });
  }
  const history = $("plan-history");
  history.replaceChildren();
  for (const p of goal.plans) {
    const li = document.createElement("li");
    li.textContent = `v${p.version} (${(p.planning_time * 1000).toFixed(0)} ms): ${p.reason} → ${p.actions.join(", ") || "nothing to do"}`;
    history.appendChild(li);
  }
}

function showArticulated() {
  const box = $("articulated");
  if (box.childElementCount || !ui.map) return;
  for (const w of ui.map.swings) {
    const row = document.createElement("div");
    row.textContent = `${w.object} `;
    for (const [label, value] of [["open", w.open], ["close", w.closed]]) {
      const b = document.createElement("button");
      b.textContent = label;
      b.dataset.object = w.object;
      b.dataset.action = label;
      b.onclick = () => act(`${label} ${w.object}`, "POST", "/v1/interventions", { kind: "set_joint", object: w.object, value });
      row.appendChild(b);
    }
    box.appendChild(row);
  }
}

// --- the goal form ------------------------------------------------------------------------
const ARGUMENTS = {
  // which scene objects fit each argument of a goal predicate
  on: [["movable"], ["support"]],
  inside: [["movable"], ["container"]],
  open: [["articulated"]],
  closed: [["articulated"]],
  holding: [["movable"]],
};

function choicesFor(predicate, k) {
  const kinds = (ARGUMENTS[predicate] || [])[k];
  return ui.map.objects.filter((o) => !kinds || o.kinds.some((x) => kinds.includes(x))).map((o) => o.name);
}

function addFactRow() {
  if (!ui.map) return;
  const row = document.createElement("div");
  row.className = "fact";
  const predicate = document.createElement("select");
  predicate.className = "predicate";
  for (const p of ui.map.predicates) predicate.add(new Option(p.name, p.name));
  const args = document.createElement("span");
  const remove = document.createElement("button");
  remove.type = "button";
  remove.textContent = "×";
  remove.onclick = () => row.remove();
  const fill = () => {
    args.replaceChildren();
    const arity = ui.map.predicates.find((p) => p.name === predicate.value).arity;
    for (let k = 0; k < arity; k++) {
      const s = document.createElement("select");
      s.className = "argument";
      for (const name of choicesFor(predicate.value, k)) s.add(new Option(name, name));
      args.appendChild(s);
    }
  };
  predicate.onchange = fill;
  fill();
  row.append(predicate, args, remove);
  $("facts").appendChild(row);
}

function facts() {
  return [...document.querySelectorAll("#facts .fact")].map((row) => {
    const words = [row.querySelector(".predicate").value, ...[...row.querySelectorAll(".argument")].map((s) => s.value)];
    return `(${words.join(" ")})`;
  });
}

// --- pointer on the map -------------------------------------------------------------------
function worldPoint(event) {
  const svg = $("map");
  const p = svg.createSVGPoint();
  p.x = event.clientX;
  p.y = event.clientY;
  const q = p.matrixTransform(svg.getScreenCTM().inverse());
  return [q.x, -q.y];
}

function inside([x, y], polygon) {
  let hit = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [xi, yi] = polygon[i];
    const [xj, yj] = polygon[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) hit = !hit;
  }
  return hit;
}

const mode = () => document.querySelector("input[name=mode]:checked").value;

function onDown(event) {
  const at = worldPoint(event);
  const target = event.target;
  if (mode() === "pedestrian") ui.dragging = { kind: "pedestrian", from: at, to: at };
  else if (target.dataset && target.dataset.object) ui.dragging = { kind: "object", object: target.dataset.object, from: at, to: at };
  else if (target.dataset && target.dataset.pedestrian && event.detail > 1)
    act(`remove ${target.dataset.pedestrian}`, "POST", "/v1/interventions", { kind: "remove_pedestrian", id: target.dataset.pedestrian });
  if (ui.dragging) $("map").setPointerCapture(event.pointerId);
}

function onMove(event) {
  if (!ui.dragging) return;
  ui.dragging.to = worldPoint(event);
  draw();
}

async function onUp(event) {
  const drag = ui.dragging;
  ui.dragging = null;
  if (!drag) return;
  const to = worldPoint(event);
  if (drag.kind === "pedestrian") {
    let v = [(to[0] - drag.from[0]) / DRAG_SECONDS, (to[1] - drag.from[1]) / DRAG_SECONDS];
    const speed = Math.hypot(v[0], v[1]);
    if (speed > MAX_SPEED) v = v.map((c) => (c * MAX_SPEED) / speed);
    ui.pedestrianCount += 1;
    const id = `person${ui.pedestrianCount}`;
    await act(`add ${id}`, "POST", "/v1/interventions", { kind: "add_pedestrian", id, position: drag.from, velocity: v });
  } else {
    const surfaces = ui.map.surfaces.filter((s) => inside(to, s.polygon)).sort((a, b) => b.height - a.height);
    const object = ui.map.objects.find((o) => o.name === drag.object);
    if (!surfaces.length) say(`drop ${drag.object} onto a support`);
    else {
      const z = surfaces[0].height + (object.half_height || 0) + 0.01;
      await act(`move ${drag.object}`, "POST", "/v1/interventions", { kind: "move_object", object: drag.object, position: [to[0], to[1], z] });
    }
  }
  draw();
}

// --- events (server-sent, read with fetch so that the token can be sent) -------------------
async function followEvents() {
  let last = null;
  for (;;) {
    try {
      const h = headers(false);
      if (last) h["Last-Event-ID"] = last;
      const response = await fetch("/v1/events", { headers: h });
      if (response.status === 401) $("token-box").hidden = false;
      if (!response.ok) throw new Error(String(response.status));
      const reader = response.body.getReader();
      const decoder = new TextDecoder();
      let buffer = "";
      for (;;) {
        const { value, done } = await reader.read();
        if (done) break;
        buffer += decoder.decode(value, { stream: true });
        let cut;
        while ((cut = buffer.indexOf("\n\n")) >= 0) {
          const block = buffer.slice(0, cut);
          buffer = buffer.slice(cut + 2);
          const fields = {};
          for (const line of block.split("\n")) {
            const i = line.indexOf(":");
            if (i > 0) fields[line.slice(0, i)] = (fields[line.slice(0, i)] || "") + line.slice(i + 1).trim();
          }
          if (fields.id) last = fields.id;
          if (fields.data) showEvent(JSON.parse(fields.data));
        }
      }
    } catch (err) {
      // the gateway restarted or the network blinked: resume after a pause
    }
    await new Promise((r) => setTimeout(r, 1000));
  }
}

function showEvent(event) {
  const li = document.createElement("li");
  li.className = event.kind;
  const stamp = event.stamp !== undefined ? `${event.stamp.toFixed(1)} s ` : "";
  li.textContent = event.kind === "goal_status" ? `${event.goal_id} ${event.status}${event.current_action ? `: ${event.current_action}` : ""}` : `${stamp}${event.kind}: ${event.message}`;
  $("events").prepend(li);
  ui.eventCount += 1;
  while ($("events").childElementCount > 300) $("events").lastChild.remove();
}

// --- the loop -----------------------------------------------------------------------------
async function poll() {
  try {
    const [map, state] = await Promise.all([api("GET", "/v1/map"), api("GET", "/v1/state")]);
    const first = !ui.map;
    ui.map = map;
    ui.state = state;
    if (first) {
      $("scene-name").textContent = map.scene;
      showArticulated();
      if (!$("facts").childElementCount) addFactRow();
    }
    $("sim-time").textContent = state.stamp !== null ? state.stamp.toFixed(2) : "–";
    draw();
    showGoal();
  } catch (err) {
    say(err.message);
  }
  setTimeout(poll, POLL_MS);
}

async function health() {
  try {
    const h = await fetch("/healthz", { headers: headers(false) });
    const view = await h.json();
    $("health").textContent = view.ok ? "all services up" : `down: ${Object.entries(view.states || {}).filter(([, s]) => s !== "up").map(([n]) => n).join(", ")}`;
  } catch (err) {
    $("health").textContent = "gateway unreachable";
  }
  setTimeout(health, 2000);
}

window.addEventListener("DOMContentLoaded", () => {
  $("token").value = sessionStorage.getItem("smmp-token") || "";
  $("token").onchange = () => sessionStorage.setItem("smmp-token", $("token").value);
  $("add-fact").onclick = addFactRow;
  $("goal-form").onsubmit = async (e) => {
    e.preventDefault();
    const reply = await act("goal", "POST", "/v1/goals", { facts: facts() });
    if (reply) say(`goal ${reply.id}: ${reply.status}`);
  };
  const svg = $("map");
  svg.addEventListener("pointerdown", onDown);
  svg.addEventListener("pointermove", onMove);
  svg.addEventListener("pointerup", onUp);
  poll();
  health();
  followEvents();
});
