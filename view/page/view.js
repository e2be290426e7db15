// yard-view's page: draws the yard of /api/yard and the states of /api/state (replay) or of
// the /api/events stream (live). What it last drew is kept in window.yardView.drawn and, as
// JSON, in <pre id="drawn">, so that a test can compare the picture with the API.
"use strict";

const KIND_COLOR = {
  charging: "#4e79a7", inspection: "#f28e2b", cleaning: "#59a14f", loading: "#b07aa1", parking: "#9d9d9d",
};
const STATUS_COLOR = {
  driving: "#2ca02c", at_gate: "#e6b800", in_station: "#1f5fa8", parked: "#5b5b5b",
  failed_inspection: "#8c1d8c", stranded: "#d62728",
};
const ARROWS = { ">": [1, 0], "<": [-1, 0], "^": [0, -1], "v": [0, 1] };
const SPEEDS = [60, 300, 1000, 3000, 10000];  // times real time

const view = { yard: null, run: null, cell: 16, bayKind: new Map(), drawn: null };
window.yardView = view;

function $(id) { return document.getElementById(id); }

async function getJson(path) {
  const reply = await fetch(path, { cache: "no-store" });
  const body = await reply.json();
  if (!reply.ok) throw new Error(body.error || reply.statusText);
  return body;
}

function showError(text) {
  $("error").hidden = false;
  $("error").textContent = text;
}

function key(cell) { return cell[0] + "," + cell[1]; }

// Cell size so that the whole map fits beside the side panel.
function layout() {
  const map = view.yard.map;
  const width = map[0].length, height = map.length;
  const room = Math.max(300, window.innerWidth - 420);
  view.cell = Math.max(8, Math.min(36, Math.floor(room / width), Math.floor((window.innerHeight - 140) / height)));
  const canvas = $("map");
  canvas.width = width * view.cell;
  canvas.height = height * view.cell;
}

function drawArrow(ctx, x, y, dir) {
  const c = view.cell, cx = x * c + c / 2, cy = y * c + c / 2, r = c * 0.22;
  ctx.beginPath();
  ctx.moveTo(cx + dir[0] * r, cy + dir[1] * r);
  ctx.lineTo(cx - dir[0] * r - dir[1] * r, cy - dir[1] * r + dir[0] * r);
  ctx.lineTo(cx - dir[0] * r + dir[1] * r, cy - dir[1] * r - dir[0] * r);
  ctx.closePath();
  ctx.fill();
}

function drawGround(ctx) {
  const c = view.cell;
  view.yard.map.forEach((row, y) => {
    [...row].forEach((ch, x) => {
      const kind = view.bayKind.get(x + "," + y);
      if (ch === "#") ctx.fillStyle = "#3b3b3b";
      else if (kind) ctx.fillStyle = KIND_COLOR[kind] + "55";
      else if (ch === "E") ctx.fillStyle = "#b8e0b0";
      else if (ch === "X") ctx.fillStyle = "#f5c99b";
      else ctx.fillStyle = "#e9e9e6";
      ctx.fillRect(x * c, y * c, c, c);
      if (kind) {
        ctx.strokeStyle = KIND_COLOR[kind];
        ctx.strokeRect(x * c + 0.5, y * c + 0.5, c - 1, c - 1);
      }
      if (ARROWS[ch]) {
        ctx.fillStyle = "#b0b0aa";
        drawArrow(ctx, x, y, ARROWS[ch]);
      }
    });
  });
  ctx.fillStyle = "#222";
  ctx.font = `bold ${Math.max(9, c * 0.6)}px sans-serif`;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.fillText("E", view.yard.entrance[0] * c + c / 2, view.yard.entrance[1] * c + c / 2);
  ctx.fillText("X", view.yard.exit[0] * c + c / 2, view.yard.exit[1] * c + c / 2);
}

function pathHue(v) { return (v * 137) % 360; }

function drawPath(ctx, vehicle) {
  const c = view.cell;
  ctx.strokeStyle = `hsla(${pathHue(vehicle.v)}, 70%, 40%, 0.55)`;
  ctx.lineWidth = Math.max(1.5, c / 8);
  ctx.beginPath();
  let last = vehicle.cell;
  ctx.moveTo(last[0] * c + c / 2, last[1] * c + c / 2);
  for (const cell of vehicle.path) {
    if (!cell) break;  // inside a station from here on
    if (Math.abs(cell[0] - last[0]) + Math.abs(cell[1] - last[1]) > 1) ctx.moveTo(cell[0] * c + c / 2, cell[1] * c + c / 2);
    else ctx.lineTo(cell[0] * c + c / 2, cell[1] * c + c / 2);
    last = cell;
  }
  ctx.stroke();
}

function drawVehicle(ctx, vehicle) {
  const c = view.cell, cx = vehicle.cell[0] * c + c / 2, cy = vehicle.cell[1] * c + c / 2;
  ctx.fillStyle = STATUS_COLOR[vehicle.status] || "#000";
  ctx.beginPath();
  ctx.arc(cx, cy, c * 0.42, 0, 2 * Math.PI);
  ctx.fill();
  if (c >= 14) {
    ctx.fillStyle = "#fff";
    ctx.font = `${Math.floor(c * (vehicle.v >= 100 ? 0.38 : 0.5))}px sans-serif`;
    ctx.fillText(String(vehicle.v), cx, cy + 0.5);
  }
}

function drawFailure(ctx, failure) {
  const c = view.cell;
  ctx.strokeStyle = "#d62728";
  ctx.lineWidth = Math.max(2, c / 6);
  for (const cell of failure.cells) {
    ctx.beginPath();
    ctx.arc(cell[0] * c + c / 2, cell[1] * c + c / 2, c * 0.75, 0, 2 * Math.PI);
    ctx.stroke();
  }
}

// Draws one state and records what it drew.
function draw(state) {
  const ctx = $("map").getContext("2d");
  drawGround(ctx);
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  const drawn = { t: state.t, vehicles: [], stations: [], arrivals: state.arrivals, exited: state.exited,
                  throughput_per_hour: state.throughput_per_hour, failure: state.failure, paths: 0 };
  for (const vehicle of state.vehicles) {
    if (vehicle.cell && vehicle.path) { drawPath(ctx, vehicle); drawn.paths++; }
  }
  for (const vehicle of state.vehicles) {
    if (vehicle.cell) drawVehicle(ctx, vehicle);
    drawn.vehicles.push({ v: vehicle.v, cell: vehicle.cell, status: vehicle.status, station: vehicle.station });
  }
  if (state.failure) drawFailure(ctx, state.failure);
  drawPanel(state, drawn);
  view.drawn = drawn;
  $("drawn").textContent = JSON.stringify(drawn);
  document.title = `yard-view: ${view.yard.name} at tick ${state.t}`;
}

function drawPanel(state, drawn) {
  const count = status => state.vehicles.filter(v => v.status === status).length;
  $("tick").textContent = state.t;
  $("time").textContent = state.clock;
  $("arrivals").textContent = state.arrivals;
  $("exited").textContent = state.exited;
  $("throughput").textContent = state.throughput_per_hour.toFixed(2) + " / h";
  $("outside").textContent = count("waiting_outside");
  $("in-yard").textContent = state.vehicles.length - count("waiting_outside") - count("exited");
  const failure = $("failure");
  failure.hidden = !state.failure;
  if (state.failure) {
    const f = state.failure;
    failure.textContent = `${f.result.replace("_", " ")} at tick ${f.failure_tick}: ${f.cause}`;
  }
  const table = $("stations");
  table.replaceChildren();
  for (const station of state.stations) {
    const row = table.insertRow();
    const share = station.occupants.length / station.capacity;
    row.insertCell().innerHTML = `<span class="swatch" style="background:${KIND_COLOR[station.kind]}"></span>`;
    row.cells[0].append(station.name);
    row.insertCell().innerHTML = `<div class="bar"><span style="width:${(100 * share).toFixed(0)}%;` +
                                 `background:${KIND_COLOR[station.kind]}"></span></div>`;
    row.insertCell().textContent = `${station.occupants.length}/${station.capacity}`;
    row.title = station.occupants.length ? "vehicles " + station.occupants.join(", ") : "empty";
    drawn.stations.push({ name: station.name, occupants: station.occupants });
  }
}

function drawLegend() {
  $("legend").innerHTML = Object.entries(STATUS_COLOR)
    .map(([status, color]) => `<span class="swatch" style="background:${color}"></span>${status.replace("_", " ")}`)
    .join(" &nbsp; ");
}

// Replay: play, pause, speed and scrub, one state request in flight at a time.
const player = { t: 0, end: 0, playing: false, speed: SPEEDS[1], shown: -1, loading: false, last: 0 };

async function show(t) {
  if (player.loading || t === player.shown) return;
  player.loading = true;
  try {
    draw(await getJson(`/api/state?t=${t}`));
    player.shown = t;
    $("scrub").value = t;
    $("scrub-tick").textContent = `tick ${t} of ${player.end}`;
  } catch (e) {
    showError(e.message);
    player.playing = false;
  } finally {
    player.loading = false;
  }
}

function frame(now) {
  if (player.playing) {
    const ticks = (now - player.last) / 1000 * player.speed / view.run.tick_seconds;
    player.t = Math.min(player.end, player.t + ticks);
    if (player.t >= player.end) setPlaying(false);
  }
  player.last = now;
  show(Math.floor(player.t));
  requestAnimationFrame(frame);
}

function setPlaying(on) {
  player.playing = on;
  $("play").textContent = on ? "pause" : "play";
}

function startReplay(params) {
  player.end = view.run.end_tick;
  player.t = Math.min(player.end, Math.max(0, Number(params.get("t") || 0)));
  $("controls").hidden = false;
  $("scrub").max = player.end;
  if (SPEEDS.includes(Number(params.get("speed")))) player.speed = Number(params.get("speed"));
  for (const s of SPEEDS) $("speed").add(new Option(`${s}x`, s, s === player.speed, s === player.speed));
  $("speed").onchange = e => { player.speed = Number(e.target.value); };
  $("play").onclick = () => setPlaying(!player.playing);
  $("scrub").oninput = e => { player.t = Number(e.target.value); };
  setPlaying(params.get("play") === "1");
  requestAnimationFrame(now => { player.last = now; frame(now); });
}

function startLive(params) {
  if (params.has("t")) {  // one tick, held still
    getJson(`/api/state?t=${Number(params.get("t"))}`).then(draw, e => showError(e.message));
    return;
  }
  const events = new EventSource("/api/events");
  events.onmessage = message => {
    const { run, state } = JSON.parse(message.data);
    view.run = run;
    $("mode").textContent = `live · ${run.policy} · seed ${run.seed} · demand ${run.demand}` +
                            (run.outcome ? ` · over: ${run.outcome.result}` : "");
    draw(state);
  };
}

async function start() {
  try {
    [view.yard, view.run] = await Promise.all([getJson("/api/yard"), getJson("/api/run")]);
  } catch (e) {
    showError("cannot load the yard: " + e.message);
    return;
  }
  for (const station of view.yard.stations) {
    for (const bay of station.bays) view.bayKind.set(key(bay), station.kind);
  }
  const run = view.run;
  $("title").textContent = `yard-view: ${view.yard.name}`;
  $("mode").textContent = `${run.mode} · ${run.policy} · seed ${run.seed} · demand ${run.demand}`;
  layout();
  drawLegend();
  drawGround($("map").getContext("2d"));
  const params = new URLSearchParams(window.location.search);
  if (run.mode === "replay") startReplay(params);
  else startLive(params);
}

start();
