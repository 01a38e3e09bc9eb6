#pragma once
// Typed readers of model.json fields for the render stage's readers (run_reader.cc, road_reader.cc):
// each error is a RenderError naming the file and which field of which element is wrong.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/math/types.h"

namespace gimbal::render {

struct JsonReader {
  using json = nlohmann::json;
  std::filesystem::path file;

  [[noreturn]] void bad(const std::string& where, const std::string& what) const {
    throw RenderError(file.string() + ": " + where + ": " + what);
  }
  double number(const json& j, const std::string& where) const {
    if (!j.is_number()) bad(where, "expected a number, found " + std::string(j.type_name()));
    const double v = j.get<double>();
    if (!std::isfinite(v)) bad(where, "not a finite number");
    return v;
  }
  Vec3 vec3(const json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3) bad(where, "expected an array of 3 numbers");
    return Vec3(number(j[0], where), number(j[1], where), number(j[2], where));
  }
  Vec4 vec4(const json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 4) bad(where, "expected an array of 4 numbers");
    return Vec4(number(j[0], where), number(j[1], where), number(j[2], where), number(j[3], where));
  }
  // An RGB or RGBA colour, components 0..1.
  Vec4 color(const json& j, const std::string& where) const {
    if (j.is_array() && j.size() == 3) {
      const Vec3 c = vec3(j, where);
      return Vec4(c.x(), c.y(), c.z(), 1.0);
    }
    return vec4(j, where);
  }
  std::string string(const json& j, const std::string& where) const {
    if (!j.is_string()) bad(where, "expected a string");
    return j.get<std::string>();
  }
  // At least two strictly increasing numbers (a sample grid).
  std::vector<double> increasing(const json& j, const std::string& where) const {
    if (!j.is_array() || j.size() < 2) bad(where, "expected an array of at least 2 numbers");
    std::vector<double> v;
    for (const json& x : j) {
      v.push_back(number(x, where));
      if (v.size() > 1 && !(v.back() > v[v.size() - 2])) bad(where, "values must increase strictly");
    }
    return v;
  }
};

}  // namespace gimbal::render
