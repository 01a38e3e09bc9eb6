#include "solver/io/road_json.h"

#include <algorithm>
#include <cmath>

namespace gimbal {

namespace {

using json = nlohmann::json;
using models::Obstacle;
using models::ObstacleType;

constexpr int kCoarseAlong = 200;     // uniform samples along the extent
constexpr int kCoarseAcross = 8;      // and across it
constexpr int kPerObstacle = 48;      // samples over each obstacle's smooth parts

const char* type_name(const Obstacle& o) {
  switch (o.type) {
    case ObstacleType::kBump: return "bump";
    case ObstacleType::kPothole: return "pothole";
    case ObstacleType::kRamp: return o.length == 0 ? "step" : "ramp";
  }
  return "";
}

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// Adds n + 1 samples over [a, b].
void add_uniform(std::vector<double>* s, double a, double b, int n) {
  for (int k = 0; k <= n; ++k) s->push_back(a + (b - a) * k / n);
}

void finish(std::vector<double>* s, double a, double b) {
  const double eps = 1e-9 * (b - a);
  std::vector<double> out;
  std::sort(s->begin(), s->end());
  for (double v : *s) {
    if (v < a || v > b) continue;
    if (out.empty() || v - out.back() > eps) out.push_back(v);
  }
  *s = std::move(out);
}

}  // namespace

void road_samples(const models::NamedRoad& r, std::vector<double>* xi, std::vector<double>* eta) {
  const double a0 = r.along[0], a1 = r.along[1], c0 = r.across[0], c1 = r.across[1];
  const double wall = 1e-5 * std::max(a1 - a0, c1 - c0);  // half the width of a drawn wall
  xi->clear();
  eta->clear();
  add_uniform(xi, a0, a1, kCoarseAlong);
  add_uniform(eta, c0, c1, kCoarseAcross);
  const auto add_wall = [&](std::vector<double>* s, double w) {
    if (!std::isfinite(w)) return;
    s->push_back(w - wall);
    s->push_back(w + wall);
  };
  for (const Obstacle& o : r.road->obstacles()) {
    switch (o.type) {
      case ObstacleType::kBump:
        add_uniform(xi, o.at, o.at + o.length, kPerObstacle);
        break;
      case ObstacleType::kPothole:
        if (o.cosine) {
          add_uniform(xi, o.at, o.at + o.length, kPerObstacle);
        } else {
          add_wall(xi, o.at);
          add_wall(xi, o.at + o.length);
        }
        break;
      case ObstacleType::kRamp: {
        const double fall = o.at + o.length + o.top;
        if (o.length == 0) {
          add_wall(xi, o.at);
          add_wall(xi, fall);
        } else {
          for (double c : {o.at, o.at + o.length, fall, fall + o.length})
            if (std::isfinite(c)) xi->push_back(c);
        }
        break;
      }
    }
    add_wall(eta, o.lateral_min);
    add_wall(eta, o.lateral_max);
  }
  // a profile's or grid's own nodes: straight or bilinear between them, a cubic subdivided
  if (r.profile) {
    const auto& x = r.profile->x();
    const int sub = r.profile->interpolation() == models::Interpolation::kLinear ? 1 : 8;
    for (size_t k = 0; k + 1 < x.size(); ++k) add_uniform(xi, x[k], x[k + 1], sub);
  }
  if (r.grid) {
    xi->insert(xi->end(), r.grid->x().begin(), r.grid->x().end());
    eta->insert(eta->end(), r.grid->y().begin(), r.grid->y().end());
  }
  finish(xi, a0, a1);
  finish(eta, c0, c1);
}

nlohmann::json roads_to_json(const std::vector<models::NamedRoad>& roads) {
  json out = json::array();
  for (const auto& r : roads) {
    const models::RoadFrame& f = r.road->frame();
    json j = json::object();
    j["name"] = r.name;
    j["base"] = r.base;
    j["source"] = r.source;
    j["origin"] = {f.origin.x(), f.origin.y(), f.origin.z()};
    j["axes"] = json::array();
    for (int c = 0; c < 3; ++c) j["axes"].push_back({f.A_road(0, c), f.A_road(1, c), f.A_road(2, c)});
    j["along"] = {r.along[0], r.along[1]};
    j["across"] = {r.across[0], r.across[1]};
    j["obstacles"] = json::array();
    for (const Obstacle& o : r.road->obstacles()) {
      json jo = {{"type", type_name(o)}, {"at", o.at}, {"length", o.length}, {"height", o.height},
                 {"top", finite_or_null(o.top)},
                 {"lateral", {finite_or_null(o.lateral_min), finite_or_null(o.lateral_max)}}};
      if (o.type == ObstacleType::kPothole) jo["shape"] = o.cosine ? "cosine" : "box";
      j["obstacles"].push_back(jo);
    }
    std::vector<double> xi, eta;
    road_samples(r, &xi, &eta);
    json heights = json::array();
    for (double x : xi) {
      json row = json::array();
      for (double y : eta) {
        double h = 0;
        r.road->height(x, y, &h, nullptr, nullptr);
        row.push_back(h);
      }
      heights.push_back(row);
    }
    j["surface"] = {{"xi", xi}, {"eta", eta}, {"height", heights}};
    out.push_back(j);
  }
  return out;
}

}  // namespace gimbal
