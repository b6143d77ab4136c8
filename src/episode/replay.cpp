#include "episode/replay.hpp"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "episode/episode_runner.hpp"

namespace navbed::episode {
namespace {

/// Metres as integer centimetres.
long Cm(double m) { return std::lround(m * 100.0); }

void AppendPoints(std::string& out, const std::vector<Vec2>& points) {
  out += '[';
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k) out += ',';
    out += std::to_string(Cm(points[k].x())) + ',' + std::to_string(Cm(points[k].y()));
  }
  out += ']';
}

/// The index of `points` in `store` (appended when it differs from `last`).
int Intern(const std::vector<Vec2>& points, std::vector<Vec2>& last, std::vector<std::string>& store) {
  if (store.empty() || points != last) {
    last = points;
    std::string json;
    AppendPoints(json, points);
    store.push_back(std::move(json));
  }
  return static_cast<int>(store.size()) - 1;
}

/// The lidar's returns (beams that hit), at most `limit` of them, evenly picked.
std::vector<Vec2> Hits(const render::SceneInput& in, std::size_t limit) {
  std::vector<Vec2> hits;
  for (std::size_t b = 0; b < in.beam_ranges_m.size() && b < in.beam_angles_rad.size(); ++b) {
    if (!(in.beam_ranges_m[b] < in.max_range_m)) continue;
    const double angle = in.scan_pose.yaw_rad + in.beam_angles_rad[b];
    hits.push_back(in.scan_pose.p_m + in.beam_ranges_m[b] * Vec2(std::cos(angle), std::sin(angle)));
  }
  if (hits.size() <= limit) return hits;
  std::vector<Vec2> picked;
  for (std::size_t k = 0; k < limit; ++k) picked.push_back(hits[k * hits.size() / limit]);
  return picked;
}

/// Every candidate arc's points and cost (finite costs only), for one frame.
std::string Candidates(const render::SceneInput& in) {
  std::string out = "[";
  bool first = true;
  for (const render::CandidateView& c : in.candidates) {
    if (!std::isfinite(c.total) || c.points_m.size() < 2) continue;
    if (!first) out += ',';
    first = false;
    out += "{\"c\":" + std::to_string(std::lround(c.total * 1000.0)) + ",\"p\":";
    AppendPoints(out, {c.points_m.front(), c.points_m[c.points_m.size() / 2], c.points_m.back()});
    out += '}';
  }
  return out + ']';
}

std::string StaticJson(const render::SceneInput& in) {
  std::string out = "{\"origin\":[" + std::to_string(Cm(in.origin_m.x())) + ',' + std::to_string(Cm(in.origin_m.y())) +
                    "],\"res\":" + std::to_string(Cm(in.resolution_m)) + ",\"w\":" + std::to_string(in.width) +
                    ",\"h\":" + std::to_string(in.height) + ",\"radius\":" + std::to_string(Cm(in.robot_radius_m)) +
                    ",\"start\":[" + std::to_string(Cm(in.start_m.x())) + ',' + std::to_string(Cm(in.start_m.y())) +
                    "],\"goal\":[" + std::to_string(Cm(in.goal_m.x())) + ',' + std::to_string(Cm(in.goal_m.y())) +
                    "],\"rects\":[";
  if (in.static_rects) {
    for (std::size_t k = 0; k < in.static_rects->size(); ++k) {
      const map::CellRect& r = (*in.static_rects)[k];
      out += (k ? ",[" : "[") + std::to_string(r.i0) + ',' + std::to_string(r.j0) + ',' + std::to_string(r.i1) + ',' +
             std::to_string(r.j1) + ']';
    }
  }
  out += "],\"unknown\":[";
  for (std::size_t k = 0; k < in.unknown_cells.size(); ++k) {
    out += (k ? ",[" : "[") + std::to_string(in.unknown_cells[k].i) + ',' + std::to_string(in.unknown_cells[k].j) + ']';
  }
  return out + "]}";
}

const char kReplayPage[] = R"HTML(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>navbed replay</title>
<style>
body{font:14px sans-serif;margin:12px;color:#222}
#view{border:1px solid #bbb;background:#fff}
#bar{position:relative;height:18px;background:#eee;margin:4px 0;width:900px}
#bar .mark{position:absolute;top:0;width:3px;height:18px;cursor:pointer}
#controls{display:flex;gap:8px;align-items:center;width:900px}
#slider{flex:1}
#side{font-family:monospace;white-space:pre;margin-left:12px}
.row{display:flex}
</style></head>
<body data-frame="" data-robot="" data-errors="">
<h2 id="title">navbed replay</h2>
<div class="row"><div>
<canvas id="view" width="900" height="640"></canvas>
<div id="bar" title="events: click to jump"></div>
<div id="controls"><button id="play">play</button><input id="slider" type="range" min="0" value="0">
<span id="clock"></span></div>
</div><div id="side"></div></div>
<script>
const data = /*NAVBED_DATA*/null;
window.onerror = function(message) { document.body.dataset.errors += message + ";"; };
const consoleError = console.error;
console.error = (...args) => { document.body.dataset.errors += args.join(" ") + ";"; consoleError(...args); };
(function() {
  const m = data.map, frames = data.frames, cm = 0.01;
  const canvas = document.getElementById("view"), g = canvas.getContext("2d");
  const slider = document.getElementById("slider"), clock = document.getElementById("clock");
  const side = document.getElementById("side");
  document.getElementById("title").textContent = "navbed replay: " + data.info.scenario + " seed " +
      data.info.seed + ": " + data.info.outcome + " after " + data.info.time_s.toFixed(1) + " s";
  slider.max = Math.max(0, frames.length - 1);
  const res = m.res * cm, ox = m.origin[0] * cm, oy = m.origin[1] * cm;
  const ww = m.w * res, wh = m.h * res;
  const scale = Math.min((canvas.width - 20) / ww, (canvas.height - 20) / wh);
  const X = x => 10 + (x - ox) * scale, Y = y => canvas.height - 10 - (y - oy) * scale;
  function line(points, colour, width, dash) {
    if (points.length < 4) return;
    g.strokeStyle = colour; g.lineWidth = width; g.setLineDash(dash || []);
    g.beginPath(); g.moveTo(X(points[0] * cm), Y(points[1] * cm));
    for (let k = 2; k < points.length; k += 2) g.lineTo(X(points[k] * cm), Y(points[k + 1] * cm));
    g.stroke(); g.setLineDash([]);
  }
  function disc(x, y, r, fill, stroke) {
    g.beginPath(); g.arc(X(x), Y(y), Math.max(1.5, r * scale), 0, 2 * Math.PI);
    if (fill) { g.fillStyle = fill; g.fill(); }
    if (stroke) { g.strokeStyle = stroke; g.lineWidth = 1.5; g.stroke(); }
  }
  function draw(n) {
    const f = frames[n];
    g.fillStyle = "#fff"; g.fillRect(0, 0, canvas.width, canvas.height);
    g.fillStyle = "#555";
    for (const r of m.rects) g.fillRect(X(ox + r[0] * res), Y(oy + r[3] * res), (r[2] - r[0]) * res * scale, (r[3] - r[1]) * res * scale);
    m.unknown.forEach((c, k) => {
      const sensed = f.sensed[k] === "1";
      g.strokeStyle = "#999"; g.fillStyle = "#aaa"; g.lineWidth = 1;
      const args = [X(ox + c[0] * res), Y(oy + (c[1] + 1) * res), res * scale, res * scale];
      if (sensed) g.fillRect(...args); else g.strokeRect(...args);
    });
    g.strokeStyle = "#000"; g.lineWidth = 2; g.strokeRect(X(ox), Y(oy + wh), ww * scale, wh * scale);
    const w = f.win;
    if (w.length === 4 && w[2] > w[0]) {
      g.strokeStyle = "#8a2be2"; g.setLineDash([6, 4]); g.lineWidth = 1.5;
      g.strokeRect(X(w[0] * cm), Y(w[3] * cm), (w[2] - w[0]) * cm * scale, (w[3] - w[1]) * cm * scale); g.setLineDash([]);
    }
    line(data.paths[f.path], "#1f5fd6", 2, [8, 5]);
    const keys = data.keys[f.keys];
    for (let k = 0; k < keys.length; k += 2) disc(keys[k] * cm, keys[k + 1] * cm, 0.12, "#e0a800", "#806000");
    const executed = [];
    for (let k = 0; k <= n; ++k) executed.push(frames[k].r[0], frames[k].r[1]);
    line(executed, "#ff7f0e", 2.5);
    let cand = null;
    for (let k = n; k >= 0 && k > n - 5; --k) if (frames[k].cand) { cand = frames[k].cand; break; }
    if (cand && cand.length) {
      let lo = Infinity, hi = -Infinity;
      for (const c of cand) { lo = Math.min(lo, c.c); hi = Math.max(hi, c.c); }
      for (const c of cand) {
        const t = hi > lo ? (c.c - lo) / (hi - lo) : 0;
        line(c.p, "rgba(" + Math.round(255 * t) + "," + Math.round(200 * (1 - t)) + ",60,0.35)", 1);
      }
    }
    line(f.arc, "#00a000", 3);
    g.fillStyle = "#d62728";
    for (let k = 0; k < f.hits.length; k += 2) g.fillRect(X(f.hits[k] * cm) - 1.5, Y(f.hits[k + 1] * cm) - 1.5, 3, 3);
    // Each moving body's track over the last 10 s, then the body and its velocity.
    const tracks = {};
    for (let k = Math.max(0, n - 100); k <= n; ++k) {
      for (const b of frames[k].bodies) (tracks[b[6]] = tracks[b[6]] || []).push(b[0], b[1]);
    }
    for (const id in tracks) line(tracks[id], "rgba(39,83,122,0.35)", 1.5, [2, 3]);
    for (const b of f.bodies) {
      disc(b[0] * cm, b[1] * cm, b[2] * cm, "rgba(70,130,180,0.6)", "#27537a");
      line([b[0], b[1], b[0] + b[3], b[1] + b[4]], "#27537a", 2);
    }
    disc(m.start[0] * cm, m.start[1] * cm, 0.2, null, "#2ca02c");
    disc(m.goal[0] * cm, m.goal[1] * cm, 0.35, null, "#d62728");
    const x = f.r[0] * cm, y = f.r[1] * cm, yaw = f.r[2] / 1000, r = m.radius * cm;
    disc(x, y, r, "#ffd700", "#806000");
    line([f.r[0], f.r[1], f.r[0] + Math.cos(yaw) * m.radius, f.r[1] + Math.sin(yaw) * m.radius], "#000", 2);
    const t = f.t / 100;
    clock.textContent = "t " + t.toFixed(1) + " s   v " + (f.v / 100).toFixed(2) + " m/s";
    const recent = data.events.filter(e => e.t <= t + 1e-9).slice(-12);
    side.textContent = "frame " + n + " of " + frames.length + "\n\n" + recent.map(e => e.t.toFixed(1) + " " + e.kind + ": " + e.detail).join("\n");
    document.body.dataset.frame = String(n);
    document.body.dataset.robot = x.toFixed(2) + " " + y.toFixed(2);
  }
  const bar = document.getElementById("bar"), end = Math.max(1e-9, frames.length ? frames[frames.length - 1].t / 100 : 1);
  const colours = {plan: "#1f5fd6", replan: "#1f5fd6", recovery: "#e0a800", stuck: "#d62728", collision: "#d62728", arrived: "#2ca02c"};
  for (const e of data.events) {
    if (e.kind === "key_point") continue;
    const mark = document.createElement("div");
    mark.className = "mark"; mark.style.left = (100 * Math.min(1, e.t / end)) + "%";
    mark.style.background = colours[e.kind] || "#777"; mark.title = e.t.toFixed(1) + " s " + e.kind + ": " + e.detail;
    mark.onclick = () => { let k = 0; while (k + 1 < frames.length && frames[k + 1].t / 100 <= e.t) ++k; slider.value = k; draw(k); };
    bar.appendChild(mark);
  }
  let playing = null;
  document.getElementById("play").onclick = function() {
    if (playing) { cancelAnimationFrame(playing); playing = null; this.textContent = "play"; return; }
    this.textContent = "pause";
    let last = performance.now();
    const step = now => {
      const n = Number(slider.value);
      if (now - last >= 100) { last = now; if (n + 1 >= frames.length) { playing = null; document.getElementById("play").textContent = "play"; return; } slider.value = n + 1; draw(n + 1); }
      playing = requestAnimationFrame(step);
    };
    playing = requestAnimationFrame(step);
  };
  slider.oninput = () => draw(Number(slider.value));
  const wanted = /frame=(end|\d+)/.exec(location.hash);
  const start = wanted ? (wanted[1] === "end" ? frames.length - 1 : Math.min(frames.length - 1, Number(wanted[1]))) : 0;
  slider.value = start;
  if (frames.length) draw(start);
})();
</script></body></html>
)HTML";

}  // namespace

void ReplayRecorder::OnFrame(const render::SceneInput& in) {
  if (static_json_.empty()) static_json_ = StaticJson(in);
  std::string f = "{\"t\":" + std::to_string(std::lround(in.time_s * 100.0)) + ",\"r\":[" +
                  std::to_string(Cm(in.robot.p_m.x())) + ',' +
                  std::to_string(Cm(in.robot.p_m.y())) + ',' +
                  std::to_string(std::lround(in.robot.yaw_rad * 1000.0)) +
                  "],\"v\":" + std::to_string(Cm(in.speed_mps)) + ",\"hits\":";
  AppendPoints(f, Hits(in, 120));
  f += ",\"win\":";
  AppendPoints(f, {in.window_lo_m, in.window_hi_m});
  f += ",\"arc\":";
  const bool chosen = in.chosen >= 0 && in.chosen < static_cast<int>(in.candidates.size());
  AppendPoints(f, chosen ? in.candidates[static_cast<std::size_t>(in.chosen)].points_m
                         : std::vector<Vec2>{});
  if (frames_.size() % 5 == 0) f += ",\"cand\":" + Candidates(in);
  f += ",\"bodies\":[";
  for (std::size_t k = 0; k < in.bodies.size(); ++k) {
    const render::BodyView& b = in.bodies[k];
    f += (k ? ",[" : "[") + std::to_string(Cm(b.position_m.x())) + ',' +
         std::to_string(Cm(b.position_m.y())) + ',' + std::to_string(Cm(b.radius_m)) + ',' +
         std::to_string(Cm(b.velocity_mps.x())) + ',' + std::to_string(Cm(b.velocity_mps.y())) +
         ',' + (b.box ? "1" : "0") + ',' + std::to_string(b.id) + ']';
  }
  f += "],\"sensed\":\"";
  for (bool s : in.unknown_sensed) f += s ? '1' : '0';
  f += "\",\"path\":" + std::to_string(Intern(in.global_path_m, last_path_, paths_)) +
       ",\"keys\":" + std::to_string(Intern(in.key_points_m, last_keys_, keys_)) + '}';
  frames_.push_back(std::move(f));
}

std::string ReplayRecorder::Html(const EpisodeResult& result) const {
  nlohmann::json events = nlohmann::json::array();
  for (const EpisodeEvent& e : result.events) {
    events.push_back({{"t", e.t_s}, {"kind", e.kind}, {"detail", e.detail}});
  }
  const nlohmann::json info = {{"scenario", result.scenario},
                               {"seed", result.seed},
                               {"outcome", ToString(result.outcome)},
                               {"time_s", result.time_s},
                               {"run_hash", std::to_string(result.run_hash)}};
  std::string data = "{\"map\":" + (static_json_.empty() ? std::string("null") : static_json_) +
                     ",\"info\":" + info.dump() + ",\"events\":" + events.dump() + ",\"paths\":[";
  for (std::size_t k = 0; k < paths_.size(); ++k) data += (k ? "," : "") + paths_[k];
  data += "],\"keys\":[";
  for (std::size_t k = 0; k < keys_.size(); ++k) data += (k ? "," : "") + keys_[k];
  data += "],\"frames\":[";
  for (std::size_t k = 0; k < frames_.size(); ++k) data += (k ? ",\n" : "\n") + frames_[k];
  data += "]}";
  // "</" cannot appear inside the script element: JSON strings (event details) escape it.
  std::string safe;
  safe.reserve(data.size());
  for (std::size_t k = 0; k < data.size(); ++k) {
    if (data[k] == '<' && k + 1 < data.size() && data[k + 1] == '/') {
      safe += "<\\/";
      ++k;
    } else {
      safe += data[k];
    }
  }
  std::string page = kReplayPage;
  const std::string marker = "/*NAVBED_DATA*/null";
  page.replace(page.find(marker), marker.size(), safe);
  return page;
}

}  // namespace navbed::episode
