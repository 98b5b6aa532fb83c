#include <string>

#include <fmt/format.h>

#include "rhocop/render/render.hpp"

namespace rhocop {
namespace {

// JSON text made safe inside <script>: "</" never closes the element.
std::string script_safe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += '\\';
    }
  }
  return out;
}

std::string hex(std::uint32_t rgb) {
  return fmt::format("#{:06x}", rgb);
}

// The page's script: rebuilds every step from the record, as parse_replay
// does, and draws it. No network, no external code.
constexpr const char* kScript = R"JS(
const run = JSON.parse(document.getElementById('record').textContent);
const truth = document.getElementById('truth').textContent.trim().split('\n');
const W = run.map.width, H = run.map.height, n = run.trajectories.length;
// A team mission (rhocop-run/2): each robot's type, drawn in a shape of
// its own as the pictures draw it, and the tick at which each step ends.
const types = run.team ? run.team.types.map(t => t.name) : [];
const typeOf = run.robots.map(r => Math.max(0, types.indexOf(r.type)));
const tickOf = step => run.team ? (step === 0 ? 0 : run.team.step_end_ticks[step - 1]) : step;
function robotShape(kind, cx, cy, px) {
  ctx.beginPath();
  if (kind % 4 === 0) { ctx.arc(cx, cy, 0.42 * px, 0, 2 * Math.PI); return; }
  const corners = [4, 4, 6][kind % 4 - 1], turn = kind % 4 === 1 ? Math.PI / 4 : 0;
  const r = kind % 4 === 1 ? 0.58 * px : 0.48 * px;  // a square on a side, a diamond on a corner
  for (let i = 0; i < corners; ++i) {
    const a = turn + 2 * Math.PI * i / corners;
    if (i === 0) ctx.moveTo(cx + r * Math.cos(a), cy + r * Math.sin(a)); else ctx.lineTo(cx + r * Math.cos(a), cy + r * Math.sin(a));
  }
  ctx.closePath();
}
const px = Math.max(2, Math.min(24, Math.floor(900 / Math.max(W, H))));
const canvas = document.getElementById('view');
canvas.width = W * px; canvas.height = H * px;
const ctx = canvas.getContext('2d');
// Per step: its horizon, and from which step each horizon starts.
const horizonOf = [], starts = [];
let t = 0;
run.horizons.forEach((h, k) => { starts.push(t); for (let i = 0; i < h.length; ++i) horizonOf[t + i] = k; t += h.length; });
const T = t; horizonOf[T] = run.horizons.length; starts.push(T);
const known = new Uint8Array(W * H), coveredAt = new Int32Array(W * H).fill(-1), knownAt = new Int32Array(W * H).fill(-1);
run.initial_known.forEach(([x, y, o]) => { known[y * W + x] = o ? 2 : 1; knownAt[y * W + x] = 0; });
run.horizons.forEach((h, k) => h.discovered.forEach(([x, y, o]) => { known[y * W + x] = o ? 2 : 1; knownAt[y * W + x] = starts[k + 1]; }));
run.trajectories.forEach(tr => tr.forEach((s, step) => { const c = s[1] * W + s[0]; if (coveredAt[c] < 0 || step < coveredAt[c]) coveredAt[c] = step; }));
const C = COLOURS;
function roleAt(r, k) {
  const h = run.horizons[Math.min(k, run.horizons.length - 1)];
  if (!h) return 'active';
  if ((h.failed || []).includes(r)) return 'failed';
  if (h.dropped.includes(r)) return 'dropped';
  if (k < run.horizons.length && h.clusters.some(c => c.dormant.includes(r))) return 'dormant';
  return 'active';
}
function draw(step) {
  const k = horizonOf[step];
  let covered = 0;
  for (let y = 0; y < H; ++y) for (let x = 0; x < W; ++x) {
    const c = y * W + x;
    let colour;
    if (coveredAt[c] >= 0 && coveredAt[c] <= step) { colour = C.covered; ++covered; }
    else if (knownAt[c] >= 0 && knownAt[c] <= step) colour = known[c] === 2 ? C.obstacle : C.visible;
    else colour = truth[y][x] === '.' ? C.unexplored : C.unexploredObstacle;
    ctx.fillStyle = colour; ctx.fillRect(x * px, y * px, px, px);
  }
  if (k < run.horizons.length) {
    ctx.strokeStyle = C.box; ctx.lineWidth = Math.max(1, px / 8);
    run.horizons[k].clusters.forEach(c => { const [x0, y0, x1, y1] = c.box; ctx.strokeRect(x0 * px + 0.5, y0 * px + 0.5, (x1 - x0 + 1) * px - 1, (y1 - y0 + 1) * px - 1); });
  }
  let active = 0;
  run.trajectories.forEach((tr, r) => {
    const s = tr[step], role = roleAt(r, k);
    if (role === 'active') ++active;
    const cx = (s[0] + 0.5) * px, cy = (s[1] + 0.5) * px;
    ctx.fillStyle = C[role]; robotShape(typeOf[r], cx, cy, px); ctx.fill();
    if (s.length === 3 && px >= 6) {
      const a = { E: 0, S: Math.PI / 2, W: Math.PI, N: -Math.PI / 2 }[s[2]];
      ctx.fillStyle = '#ffffff'; ctx.beginPath();
      ctx.moveTo(cx + 0.4 * px * Math.cos(a), cy + 0.4 * px * Math.sin(a));
      ctx.lineTo(cx + 0.15 * px * Math.cos(a + 2.3), cy + 0.15 * px * Math.sin(a + 2.3));
      ctx.lineTo(cx + 0.15 * px * Math.cos(a - 2.3), cy + 0.15 * px * Math.sin(a - 2.3));
      ctx.closePath(); ctx.fill();
    }
  });
  const h = run.horizons[k];
  document.getElementById('metrics').textContent =
    `step ${step} / ${T}${run.team ? '   tick ' + tickOf(step) : ''}   horizon ${k}${h ? ', L ' + h.length + ', planning ' + (1000 * h.planning_time_s).toFixed(1) + ' ms' : ' (end)'}` +
    `   covered ${covered} / ${run.metrics.reachable_free_cells}   active ${active} of ${n}`;
  slider.value = step;
}
const slider = document.getElementById('slider');
slider.max = T;
let step = 0, timer = null;
function show(s) { step = Math.max(0, Math.min(T, s)); draw(step); }
function pause() { if (timer) { clearInterval(timer); timer = null; } document.getElementById('play').textContent = 'play'; }
function play() {
  if (timer) return pause();
  if (step >= T) show(0);
  document.getElementById('play').textContent = 'pause';
  timer = setInterval(() => { if (step >= T) pause(); else show(step + 1); }, 1000 / Number(document.getElementById('speed').value));
}
document.getElementById('play').onclick = play;
document.getElementById('back').onclick = () => { pause(); show(step - 1); };
document.getElementById('next').onclick = () => { pause(); show(step + 1); };
document.getElementById('speed').onchange = () => { if (timer) { pause(); play(); } };
slider.oninput = () => { pause(); show(Number(slider.value)); };
document.getElementById('summary').textContent =
  `${run.mode}, ${n} robots (${run.motion_model}${types.length ? ', types ' + types.join(', ') : ''}), ${run.map.source} (${W} x ${H}): ${run.metrics.iterations} horizons, ` +
  `total horizon length ${run.metrics.total_horizon_length}, average path length ${run.metrics.avg_path_length.toFixed(2)}, ` +
  `planning ${run.metrics.planning_time_s.toFixed(3)} s, coverage ${(100 * run.metrics.coverage_ratio).toFixed(1)} %`;
show(location.hash === '#frame=last' ? T : 0);
)JS";

}  // namespace

std::string replay_html(std::string_view record_json, const WorkspaceGrid& truth) {
  std::string rows;
  rows.reserve(static_cast<std::size_t>(truth.width() + 1) *
               static_cast<std::size_t>(truth.height()));
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      rows += truth.is_free({x, y}) ? '.' : '@';
    }
    rows += '\n';
  }
  const std::string colours = fmt::format(
      "{{unexplored: '{}', unexploredObstacle: '{}', visible: '{}', obstacle: '{}', covered: '{}', "
      "active: '{}', dormant: '{}', dropped: '{}', failed: '{}', box: '{}'}}",
      hex(palette::kUnexplored), hex(palette::kUnexploredObstacle), hex(palette::kVisible),
      hex(palette::kObstacle), hex(palette::kCovered), hex(palette::kActive),
      hex(palette::kDormant), hex(palette::kDropped), hex(palette::kFailed), hex(palette::kBox));
  std::string script = kScript;
  script.replace(script.find("COLOURS"), 7, colours);
  return fmt::format(R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>rhocop mission replay</title>
<style>
body {{ margin: 0; font: 14px sans-serif; background: #ffffff; }}
canvas {{ display: block; }}
#controls, #metrics, #summary {{ padding: 4px 8px; }}
</style>
</head>
<body>
<canvas id="view"></canvas>
<div id="controls">
<button id="back">step back</button>
<button id="play">play</button>
<button id="next">step</button>
<input id="slider" type="range" min="0" value="0" style="width: 50%">
<label>speed <select id="speed"><option value="2">2</option><option value="8" selected>8</option><option value="30">30</option><option value="120">120</option></select> steps/s</label>
</div>
<div id="metrics"></div>
<div id="summary"></div>
<script type="application/json" id="record">{}</script>
<script type="text/plain" id="truth">
{}</script>
<script>{}</script>
</body>
</html>
)",
                     script_safe(record_json), rows, script);
}

}  // namespace rhocop
