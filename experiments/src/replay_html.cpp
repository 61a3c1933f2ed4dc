#include "replay_html.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "coulomb/core/atomic_write.h"
#include "coulomb/env/replay_log.h"


namespace coulomb {
namespace {

using nlohmann::json;

// The viewer's compact frame of one checked replay record (env/replay_log.h): {t, b: ball
// [x, y, z, vx, vy, vz], s: score, h: half, ref, i: issued, c: calls, r: robots}, each robot
// [x, y, yaw, local, atomic, psi, fm.x, fm.y, fk.x, fk.y, ft.x, ft.y, kick, faults, path,
// fault names].
json viewer_frame(const json& record) {
  json f;
  f["t"] = record["t"];
  f["b"] = record["ball"];
  f["s"] = record["score"];
  f["h"] = record["half"];
  f["ref"] = record["ref"];
  f["i"] = record["issued"];
  f["c"] = record["calls"];
  json robots = json::array();
  for (const json& r : record["robots"]) {
    const json faults = r.contains("fault_list") ? r["fault_list"] : json::array();
    robots.push_back({r["x"], r["y"], r["yaw"], r["l"], r["a"], r["psi"], r["fm"][0], r["fm"][1], r["fk"][0], r["fk"][1],
                      r["ft"][0], r["ft"][1], r["kick"], r["faults"], r["path"], faults});
  }
  f["r"] = std::move(robots);
  return f;
}

// The viewer: canvas field, robots, ball trail, timeline, and a panel for the selected robot
// with its tree path and field vectors. Plain JS, no libraries, no network.
constexpr const char* kPage = R"HTML(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>coulomb replay</title>
<style>
body{margin:0;font:13px/1.4 system-ui,sans-serif;background:#1d2127;color:#e6e6e6;display:flex;height:100vh}
#main{flex:1;display:flex;flex-direction:column;min-width:0}
canvas{flex:1;min-height:0;width:100%;background:#2a7a3a;cursor:crosshair}
#bar{display:flex;gap:8px;align-items:center;padding:6px 10px;background:#111}
#bar input[type=range]{flex:1}
#side{width:330px;padding:10px;overflow:auto;background:#16191e;border-left:1px solid #333}
h2{font-size:14px;margin:8px 0 4px} .k{color:#9aa} code{color:#ffd27f}
.score{font-size:18px;font-weight:600} button,select{background:#333;color:#eee;border:1px solid #555;border-radius:3px}
li{margin:1px 0} .fault{color:#ff8a80}
</style></head><body>
<div id="main"><canvas id="field"></canvas>
<div id="bar"><button id="play">▶</button><select id="speed"><option>0.25</option><option>0.5</option><option selected>1</option><option>2</option><option>4</option><option>8</option></select>
<input id="time" type="range" min="0" value="0" step="1"><span id="clock">0.0 s</span></div></div>
<div id="side"><div class="score" id="score"></div><div id="ref" class="k"></div>
<h2>Selected robot</h2><div id="robot" class="k">click a robot</div>
<h2>Referee calls</h2><ol id="calls" class="k"></ol>
<h2>Legend</h2><div class="k">arrows: <span style="color:#6ab0ff">F_move</span>, <span style="color:#ff6b6b">F_kick</span>, <span style="color:#ffe066">F_T</span> (eq. 2.2, 2.3)</div></div>
<script id="replay-data" type="application/json">@DATA@</script>
<script>
"use strict";
const status = {errors: []};
window.addEventListener('error', e => { status.errors.push(String(e.message)); document.body.dataset.errors = status.errors.join(' | '); });
const D = JSON.parse(document.getElementById('replay-data').textContent);
const H = D.header, F = D.frames, field = H.field;
const canvas = document.getElementById('field'), ctx = canvas.getContext('2d');
const slider = document.getElementById('time'); slider.max = F.length - 1;
let frame = 0, playing = false, selected = 1, last = null, scale = 1, ox = 0, oy = 0, owed = 0;
function resize() { canvas.width = canvas.clientWidth; canvas.height = canvas.clientHeight;
  const L = field.length + 2 * field.border, W = field.width + 2 * field.border;
  scale = Math.min(canvas.width / L, canvas.height / W); ox = canvas.width / 2; oy = canvas.height / 2; draw(); }
const X = x => ox + x * scale, Y = y => oy - y * scale;
function line(x0, y0, x1, y1) { ctx.beginPath(); ctx.moveTo(X(x0), Y(y0)); ctx.lineTo(X(x1), Y(y1)); ctx.stroke(); }
function drawField(half) {
  ctx.fillStyle = '#2a7a3a'; ctx.fillRect(0, 0, canvas.width, canvas.height);
  const L = field.length / 2, W = field.width / 2;
  ctx.strokeStyle = '#fff'; ctx.lineWidth = Math.max(1, 0.1 * scale);
  ctx.strokeRect(X(-L), Y(W), field.length * scale, field.width * scale); line(0, -W, 0, W);
  ctx.beginPath(); ctx.arc(X(0), Y(0), field.center_circle_radius * scale, 0, 2 * Math.PI); ctx.stroke();
  for (const s of [-1, 1]) {
    for (const [w, d] of [[field.penalty_area_width, field.penalty_area_depth], [field.goal_area_width, field.goal_area_depth]])
      ctx.strokeRect(X(s > 0 ? L - d : -L), Y(w / 2), d * scale, w * scale);
    // The goal a team defends: Magenta defends -x in the first half, +x after the change of ends.
    ctx.fillStyle = (s < 0) === (half !== 2) ? '#d81fa5' : '#1fc0d8';
    ctx.fillRect(X(s > 0 ? L : -L - 0.6), Y(field.goal_width / 2), 0.6 * scale, field.goal_width * scale);
  }
}
function arrow(x, y, vx, vy, color) {
  const n = Math.hypot(vx, vy); if (n < 1e-6) return;
  const len = Math.min(3, 0.6 + Math.log1p(n)), ux = vx / n, uy = vy / n, ex = x + ux * len, ey = y + uy * len;
  ctx.strokeStyle = color; ctx.fillStyle = color; ctx.lineWidth = 2; line(x, y, ex, ey);
  ctx.beginPath(); ctx.moveTo(X(ex), Y(ey));
  ctx.lineTo(X(ex - 0.3 * ux + 0.15 * uy), Y(ey - 0.3 * uy - 0.15 * ux)); ctx.lineTo(X(ex - 0.3 * ux - 0.15 * uy), Y(ey - 0.3 * uy + 0.15 * ux)); ctx.fill();
}
function draw() {
  if (!F.length) return;
  const f = F[frame], teams = H.teams; drawField(f.h);
  ctx.fillStyle = 'rgba(255,160,60,0.45)';
  for (let i = Math.max(0, frame - 45); i < frame; i++) { ctx.beginPath(); ctx.arc(X(F[i].b[0]), Y(F[i].b[1]), 0.05 * scale, 0, 7); ctx.fill(); }
  f.r.forEach((r, i) => {
    const team = i < 5 ? 0 : 1;
    ctx.fillStyle = team ? '#1fc0d8' : '#d81fa5'; ctx.strokeStyle = i === selected ? '#ffe066' : '#000'; ctx.lineWidth = i === selected ? 3 : 1;
    ctx.beginPath(); ctx.arc(X(r[0]), Y(r[1]), H.robot_radius * scale, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    ctx.strokeStyle = '#fff'; ctx.lineWidth = 2; line(r[0], r[1], r[0] + Math.cos(r[2]) * H.robot_radius, r[1] + Math.sin(r[2]) * H.robot_radius);
    ctx.fillStyle = '#fff'; ctx.font = Math.max(9, 0.3 * scale) + 'px sans-serif'; ctx.textAlign = 'center';
    ctx.fillText((team ? 'c' : 'm') + (i % 5 + 1), X(r[0]), Y(r[1] + H.robot_radius + 0.12));
    if (i === selected) { arrow(r[0], r[1], r[6], r[7], '#6ab0ff'); arrow(r[0], r[1], r[8], r[9], '#ff6b6b'); arrow(r[0], r[1], r[10], r[11], '#ffe066'); }
  });
  ctx.fillStyle = '#ff7a00'; ctx.beginPath(); ctx.arc(X(f.b[0]), Y(f.b[1]), Math.max(3, H.ball_radius * scale), 0, 2 * Math.PI); ctx.fill();
  document.getElementById('score').textContent = teams[0].name + ' ' + f.s[0] + ' : ' + f.s[1] + ' ' + teams[1].name;
  const called = f.c.map(c => c.foul + ' by ' + robotName(c.offender)).join(', ');
  document.getElementById('ref').textContent = 'half ' + f.h + ' · referee ' + f.ref + (f.i.length ? ' · now: ' + f.i.join(', ') : '') +
    (called ? ' · call: ' + called : '');
  document.getElementById('clock').textContent = f.t.toFixed(1) + ' s';
  slider.value = frame; panel(f);
}
function robotName(i) { return i < 0 ? '-' : (i < 5 ? 'm' : 'c') + (i % 5 + 1); }
// Every call of the match, each a link to its moment (built with DOM text, never markup).
(function listCalls() {
  const list = document.getElementById('calls');
  F.forEach((f, k) => f.c.forEach(c => {
    const li = document.createElement('li'), a = document.createElement('a');
    a.href = '#t=' + f.t.toFixed(2) + '&sel=' + robotName(c.offender);
    a.textContent = f.t.toFixed(1) + ' s ' + c.foul + ' by ' + robotName(c.offender) +
      (c.victim >= 0 ? ' on ' + robotName(c.victim) : '') + (c.restart !== 'None' ? ' → ' + c.restart : ' (moved out of the way)');
    li.appendChild(a); list.appendChild(li);
  }));
  if (!list.children.length) list.textContent = 'none';
})();
// #t=SECONDS&sel=ROBOT (m1..m5, c1..c5 or 0..9) opens the replay at that moment with that robot.
function seek() {
  const q = new URLSearchParams(location.hash.slice(1));
  if (q.has('t')) { const t = +q.get('t'); let k = F.findIndex(f => f.t >= t); frame = k < 0 ? F.length - 1 : k; }
  if (q.has('sel')) {
    const s = q.get('sel'), m = /^([mc])([1-5])$/.exec(s);
    const i = m ? (m[1] === 'c' ? 5 : 0) + (+m[2] - 1) : +s;
    if (Number.isInteger(i) && i >= 0 && i < 10) selected = i;
  }
}
window.addEventListener('hashchange', () => { seek(); draw(); });
seek();
// The panel is built from DOM nodes and text, never markup: team names, tree labels and
// fault names come from files.
function el(tag, text, cls) { const e = document.createElement(tag); if (text !== undefined) e.textContent = text; if (cls) e.className = cls; return e; }
function panel(f) {
  const r = f.r[selected], team = selected < 5 ? 0 : 1, T = H.teams[team];
  const box = document.getElementById('robot');
  box.replaceChildren(el('b', robotName(selected)), document.createTextNode(' (' + T.name + ')'), el('br'),
    document.createTextNode('local '), el('code', String(T.locals[r[3]] ?? r[3])), document.createTextNode(', atomic '),
    el('code', String(r[4])), el('br'), document.createTextNode('ψ: ' + r[5]));
  if (r[12]) box.append(document.createTextNode(' · '), el('b', 'kick'));
  box.append(el('h2', 'Tree path'));
  const path = el('ol');
  r[14].forEach(n => path.append(el('li', String(T.tree[n] ?? n))));
  box.append(path, document.createTextNode('F_move (' + r[6].toFixed(2) + ', ' + r[7].toFixed(2) + ') · F_kick (' +
    r[8].toFixed(2) + ', ' + r[9].toFixed(2) + ')'));
  if (r[15].length) box.append(el('div', 'faults: ' + r[15].join(', '), 'fault'));
}
canvas.addEventListener('click', e => {
  const rect = canvas.getBoundingClientRect(), x = (e.clientX - rect.left - ox) / scale, y = -(e.clientY - rect.top - oy) / scale;
  let best = -1, d = 1e9; F[frame].r.forEach((r, i) => { const di = Math.hypot(r[0] - x, r[1] - y); if (di < d) { d = di; best = i; } });
  if (d < 1.0) { selected = best; draw(); }
});
slider.addEventListener('input', () => { frame = +slider.value; draw(); });
document.getElementById('play').addEventListener('click', () => { playing = !playing; document.getElementById('play').textContent = playing ? '❚❚' : '▶'; last = null; owed = 0; });
function tick(now) {
  if (playing && last !== null) {
    // Simulated time owed at this speed; whole cycles of it advance the frame.
    owed += (now - last) / 1000 * +document.getElementById('speed').value;
    const steps = Math.floor(owed / H.control_period);
    if (steps > 0) { owed -= steps * H.control_period; frame = Math.min(F.length - 1, frame + steps); draw(); }
    if (frame === F.length - 1) playing = false;
  }
  last = now; requestAnimationFrame(tick);
}
window.addEventListener('resize', resize); resize(); requestAnimationFrame(tick);
// For tests: what the page drew, read back from the canvas.
const px = ctx.getImageData(X(field.length / 4) | 0, Y(field.width / 4) | 0, 1, 1).data;
document.body.dataset.drawn = 'frames=' + F.length + ' field-rgb=' + px[0] + ',' + px[1] + ',' + px[2];
document.body.dataset.view = 'time=' + F[frame].t.toFixed(2) + ' sel=' + robotName(selected) + ' calls=' +
  F.reduce((n, f) => n + f.c.length, 0);
</script></body></html>
)HTML";

}  // namespace

namespace {

// Inside <script> no '<' may stand as it is (it could end the block): in JSON it only occurs
// inside strings, where \u003c reads back the same.
void write_script_json(std::ostream& out, const json& value) {
  const std::string text = value.dump();
  std::size_t from = 0;
  for (std::size_t p = text.find('<'); p != std::string::npos; p = text.find('<', from)) {
    out.write(text.data() + from, static_cast<std::streamsize>(p - from));
    out << "\\u003c";
    from = p + 1;
  }
  out.write(text.data() + from, static_cast<std::streamsize>(text.size() - from));
}

}  // namespace

void write_replay_html(const std::string& log_path, const std::string& html_path) {
  const std::string page = kPage;
  const std::size_t data_at = page.find("@DATA@");
  const OutputPath target = resolve_output_path(html_path);
  const std::string written = target.atomic ? target.file + ".partial." + std::to_string(::getpid()) : target.file;
  std::ofstream out(written, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(html_path + ": cannot create");
  try {
    // The log is read a record at a time and each frame written as it comes: memory stays
    // that of one frame however long the match.
    out.write(page.data(), static_cast<std::streamsize>(data_at));
    bool first = true;
    read_replay_file(
        log_path,
        [&](const json& header) {
          out << "{\"header\":";
          write_script_json(out, header);
          out << ",\"frames\":[";
        },
        [&](const PlayFrame&, const json& record) {
          if (!first) out << ',';
          first = false;
          write_script_json(out, viewer_frame(record));
        });
    out << "]}";
    out.write(page.data() + data_at + 6, static_cast<std::streamsize>(page.size() - data_at - 6));
    out.close();
    if (!out) throw std::runtime_error(html_path + ": cannot write");
  } catch (...) {
    out.close();
    if (target.atomic) std::remove(written.c_str());  // nothing half-written is left
    throw;
  }
  if (target.atomic) commit_streamed_file(written, target.file);
}

}  // namespace coulomb
