#pragma once
// The synthetic session of the journal benchmarks (docs/benchmarks.md
// "Journal"): three users' hmd, pen and pip at 120 Hz, and the commands of a
// construction made and dragged during it.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "c3d/core/journal/records.h"

namespace c3d::bench {

/// v rounded to a float. Not inlined: GCC 12.2's SLP vectorizer (-O2) was
/// seen to drop an inlined (double)(float)v pair, leaving v unrounded.
[[gnu::noinline]] inline double to_float(double v) { return static_cast<float>(v); }

/// Samples of `users` users' hmd, pen and pip at 120 Hz, t = ns / 1e9 with
/// jitter; poses on a hand's smooth path with tracker noise (10 um) in the
/// positions, rounded to floats as float trackers deliver them, or full
/// doubles; `noisy_rotations` puts noise of the same size (1e-5) into the
/// quaternions too, as a real tracker's rotations have (none of them then has
/// a smooth low-order part that prediction could remove).
inline std::vector<journal::Sample> make_samples(std::size_t n, bool float_values, int users = 3,
                                                 bool noisy_rotations = false) {
  std::vector<journal::Sample> out;
  out.reserve(n);
  const char* names[] = {"hmd", "pen", "pip"};
  auto r = [&](double v) { return float_values ? to_float(v) : v; };
  for (int64_t tick = 0; out.size() < n; ++tick) {
    for (int u = 0; u < users && out.size() < n; ++u) {
      for (int d = 0; d < 3 && out.size() < n; ++d) {
        journal::Sample s;
        const int64_t ns = tick * 8333333 + u * 900000 + d * 250000 + (tick * 7919 % 50000);
        s.t = static_cast<double>(ns) / 1e9;
        s.device = names[d];
        s.device += std::to_string(u);
        const double a = 0.7 * s.t + 3 * u + d;
        // A hand's path with tracker noise in the last bits.
        const double noise = 1e-5 * std::sin(1e4 * s.t + d);
        s.pos = Vec3(r(0.5 * u + 0.3 * std::sin(a) + noise), r(1.2 + 0.2 * std::cos(1.3 * a)),
                     r(0.1 * d + 0.05 * std::sin(2.1 * a) - noise));
        const double th = 0.4 * a, c = std::cos(th / 2), sn = std::sin(th / 2);
        const double rn = noisy_rotations ? noise : 0.0;
        const double rm = noisy_rotations ? 1e-5 * std::cos(1.3e4 * s.t + d) : 0.0;
        s.rot = {r(c + rn), r(0.36 * sn - rm), r(0.48 * sn + rm), r(0.8 * sn - rn)};
        s.buttons = d == 1 && tick % 60 < 20 ? 1 : 0;
        out.push_back(std::move(s));
      }
    }
  }
  return out;
}

/// The construction the users build (points, lines, a plane, a circle, a
/// sphere and its intersection with the plane, a midpoint, a distance).
inline const char* const kBenchScene[] = {
    R"({"op":"point","id":"A","at":[0,1,0]})",
    R"({"op":"point","id":"B","at":[0.3,1.2,0.1]})",
    R"({"op":"point","id":"C","at":[0.1,1.4,-0.2]})",
    R"({"op":"point","id":"D","at":[-0.2,1.1,0.3]})",
    R"({"op":"line","id":"ab","through":["A","B"]})",
    R"({"op":"line","id":"cd","through":["C","D"]})",
    R"({"op":"plane","id":"pl","through":["A","B","C"]})",
    R"({"op":"sphere","id":"s","center":"A","point":"D"})",
    R"({"op":"intersect","id":"k","of":["s","pl"]})",
    R"({"op":"midpoint","id":"M","of":["B","C"]})",
    R"({"op":"distance","id":"dAB","of":["A","B"]})",
};

/// The commands of the session, one every 0.25 s from t = 1 s: the scene
/// first, then drags of the free points (moves sharing a drag token, 8 per
/// drag: one undo step each), an undo and a redo every 40 commands.
inline std::vector<journal::CommandRecord> make_commands(double seconds) {
  std::vector<journal::CommandRecord> out;
  const char* const points[] = {"A", "B", "C", "D"};
  int64_t seq = 0;
  std::size_t scene = 0;
  for (double t = 1.0; t < seconds; t += 0.25) {
    journal::CommandRecord c;
    c.t = t;
    c.seq = ++seq;
    if (scene < std::size(kBenchScene)) {
      c.command = nlohmann::ordered_json::parse(kBenchScene[scene++]);
    } else if (seq % 40 == 0) {
      c.command = {{"op", "undo"}};
    } else if (seq % 40 == 1) {
      c.command = {{"op", "redo"}};
    } else {
      const int64_t drag = seq / 8;
      const int p = static_cast<int>(drag % 4);
      const double a = 0.37 * static_cast<double>(seq);
      c.command = {{"op", "move"},
                   {"id", points[p]},
                   {"to", {0.1 * p + 0.05 * std::sin(a), 1.0 + 0.1 * p + 0.05 * std::cos(a), 0.02 * std::sin(2 * a)}},
                   {"drag", "drag" + std::to_string(drag)}};
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace c3d::bench
