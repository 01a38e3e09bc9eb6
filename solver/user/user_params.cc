#include "solver/user/user_params.h"

#include <cmath>
#include <cstdio>

#include "common/diagnostics.h"

namespace gimbal {

namespace {

using T = user::ParamType;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
  return s.empty() ? "none" : s;
}

// Reads and checks one value that was written; false when it was reported.
class ValueReader {
 public:
  ValueReader(ForceParseContext& ctx, const UserElementType& type, const std::vector<UserValue>& values)
      : ctx_(ctx), r_(ctx.reader()), type_(type), values_(values) {}

  bool read(const UserParam& p, const YAML::Node& n, const std::string& what, UserValue* v) {
    switch (p.type) {
      case T::kNumber: case T::kInteger: return read_number(p, n, what, v);
      case T::kBoolean: {
        const auto b = r_.boolean(n, what);
        v->number = b.value_or(false) ? 1 : 0;
        return b.has_value();
      }
      case T::kString: return read_string(p, n, what, v);
      case T::kVec3: {
        const auto x = r_.vec3(n, what);
        if (!x) return false;
        v->vec = *x;
        if (!p.unit) return true;
        if (x->norm() < 1e-12) return fail(n, what + ": the direction [" + num(x->x()) + ", " + num(x->y()) + ", " +
                                                  num(x->z()) + "] has zero length");
        v->vec.normalize();
        return true;
      }
      case T::kBody: v->index = ctx_.body(n, what); return v->index != -2;
      case T::kPoint: {
        v->index = body_of(p);
        if (v->index == -2) return false;  // its body was reported
        const auto x = ctx_.point(n, v->index, what);
        v->vec = x.value_or(Vec3::Zero());
        return x.has_value();
      }
      case T::kJoint: v->index = ctx_.joint(n, what); return v->index >= 0;
      case T::kTable: v->index = table(p, n, what); return v->index >= 0;
      case T::kExpression: {
        const auto e = r_.expr(n, what);
        v->expr = e.value_or(Expr::constant(0));
        return e.has_value();
      }
    }
    return false;
  }

  // The body index of a point's body parameter (declared before it: UserRegistry checks).
  int body_of(const UserParam& p) const {
    const int b = type_.param_index(p.on_body);
    return b >= 0 && static_cast<size_t>(b) < values_.size() ? values_[static_cast<size_t>(b)].index : -2;
  }

 private:
  bool fail(const YAML::Node& n, const std::string& msg) {
    r_.error(n, msg);
    return false;
  }

  bool read_number(const UserParam& p, const YAML::Node& n, const std::string& what, UserValue* v) {
    const auto x = r_.number(n, what);
    if (!x) return false;
    v->number = *x;
    if (p.type == T::kInteger && (*x != std::floor(*x) || std::abs(*x) > 2e9))
      return fail(n, what + ": expected " + p.expected() + ", got " + num(*x));
    const std::string why = p.range_problem(*x);
    if (!why.empty()) return fail(n, what + ": " + why + ", got " + num(*x));
    return true;
  }

  bool read_string(const UserParam& p, const YAML::Node& n, const std::string& what, UserValue* v) {
    const auto s = r_.string(n, what);
    if (!s) return false;
    v->text = *s;
    if (p.choices.empty()) return true;
    for (const auto& c : p.choices)
      if (c == *s) return true;
    return fail(n, what + ": expected " + p.expected() + ", got '" + *s + "'" + did_you_mean(*s, p.choices));
  }

  int table(const UserParam& p, const YAML::Node& n, const std::string& what) {
    const auto name = r_.string(n, what);
    if (!name) return -1;
    const auto& tables = ctx_.model().tables;
    std::vector<std::string> known;
    for (size_t k = 0; k < tables.size(); ++k) {
      known.push_back(tables[k].name);
      if (tables[k].name != *name) continue;
      if (tables[k].arity() != p.table_args) {
        fail(n, what + ": table '" + *name + "' is a " + (tables[k].arity() == 2 ? "grid" : "curve") +
                    "; expected " + p.expected());
        return -1;
      }
      return static_cast<int>(k);
    }
    r_.error(n, what + ": unknown table '" + *name + "'" + did_you_mean(*name, known) +
                    (known.empty() ? " (the scene has no tables:)" : ""));
    return -1;
  }

  ForceParseContext& ctx_;
  SceneReader& r_;
  const UserElementType& type_;
  const std::vector<UserValue>& values_;
};

}  // namespace

bool read_user_parameters(ForceParseContext& ctx, const YAML::Node& params, const YAML::Node& at,
                          const UserElementType& type, const std::string& what, std::vector<UserValue>* values,
                          std::vector<YAML::Node>* nodes) {
  SceneReader& r = ctx.reader();
  values->assign(type.params.size(), UserValue());
  nodes->assign(type.params.size(), YAML::Node());
  const std::vector<std::string> keys = type.param_keys();
  const bool have = params.IsDefined() && !params.IsNull();
  bool ok = true;
  if (have && !params.IsMap()) {
    r.error(params, what + " parameters: expected a map of parameter: value (" + join(keys) + ")");
    return false;
  }
  if (have) {
    std::vector<std::string> seen;
    for (auto it = params.begin(); it != params.end(); ++it) {
      const std::string key = it->first.Scalar();
      for (const auto& s : seen)
        if (s == key) { r.error(it->first, what + " parameters: '" + key + "' is given twice"); ok = false; }
      seen.push_back(key);
      if (type.param_index(key) >= 0) continue;
      r.error(it->first, what + ": unknown parameter '" + key + "' of element '" + type.name + "'" +
                             did_you_mean(key, keys) + "; its parameters: " + join(keys));
      ok = false;
    }
  }
  ValueReader reader(ctx, type, *values);
  for (size_t k = 0; k < type.params.size(); ++k) {
    const UserParam& p = type.params[k];
    UserValue& v = (*values)[k];
    const YAML::Node n = have ? params[p.key] : YAML::Node();
    if (!n.IsDefined()) {
      if (p.required) {
        r.error(have ? params : at, what + ": missing required parameter '" + p.key + "' (" + p.expected() + ")" +
                                        (p.doc.empty() ? "" : ": " + p.doc));
        ok = false;
        continue;
      }
      v.number = p.default_number;
      v.text = p.default_text;
      v.vec = p.unit ? p.default_vec.normalized() : p.default_vec;
      if (p.type == T::kExpression) v.expr = Expr::constant(p.default_number);
      if (p.type == T::kPoint) v.index = reader.body_of(p);
      if (p.type == T::kBody) {
        v.index = ctx.model().body_index(p.default_text);
        if (v.index == -2) {
          r.error(at, what + ": parameter '" + p.key + "' is not given and its default body '" + p.default_text +
                          "' is not in this scene");
          ok = false;
        }
      }
      continue;
    }
    (*nodes)[k] = n;
    v.given = true;
    ok = reader.read(p, n, what + " parameter '" + p.key + "'", &v) && ok;
  }
  return ok;
}

}  // namespace gimbal
