// Tables in expressions (table(name, x), table(name, x, y)), their compile errors, and the
// purity rule: muparser's assignment (and a top-level ',') rejected at the character's column.
#include "solver/expr/expression.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC (-Wmismatched-new-delete, with inlining) takes the free() below for a free of memory from
// the standard operator new; these replacements pair malloc with free.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace gimbal {
namespace {

using ::testing::HasSubstr;

Expr text(const std::string& s) {
  Expr e;
  e.text = s;
  e.loc = SourceLoc{"scene.yaml", 7, 12};
  e.text_offset = 1;  // as if written in quotes: text[0] is at column 13
  return e;
}

models::NamedTable curve_table(const std::string& name) {
  // cl(α) = 2α on [−0.2, 0.2], linear, held constant outside
  models::NamedTable t;
  t.name = name;
  t.curve = std::make_shared<const models::Curve>(*models::Curve::make(
      {-0.2, 0.0, 0.2}, {-0.4, 0.0, 0.4}, models::Interpolation::kLinear, models::Extrapolation::kConstant, nullptr));
  return t;
}

models::NamedTable grid_table(const std::string& name) {
  // z(x, y) = x + 2y on a 2 x 2 grid (bilinear reproduces it)
  models::NamedTable t;
  t.name = name;
  t.grid = std::make_shared<const models::Grid>(
      *models::Grid::make({0, 1}, {0, 1}, {0, 2, 1, 3}, models::Extrapolation::kLinear, nullptr));
  return t;
}

ExprScope scope() {
  ExprScope s;
  s.parameters = {{"k", 2.0}};
  s.bodies = {"rod"};
  s.joints = {"pivot"};
  s.tables = {curve_table("cl_wing"), grid_table("map"), curve_table("cd-panel")};
  return s;
}

class Measures : public MeasureProvider {
 public:
  double measure(MeasureKind kind, int) const override { return kind == MeasureKind::kJointAngle ? 0.05 : 0.0; }
};

std::string error_of(const std::string& s) {
  ExprContext ctx;
  try {
    CompiledExpr c(text(s), scope(), &ctx);
  } catch (const ExprError& e) {
    return e.loc.str() + ": " + e.message;
  }
  return "(no error)";
}

TEST(ExpressionTables, CurveGridQuotedNamesAndMeasureArguments) {
  Measures m;
  ExprContext ctx;
  ctx.measures = &m;
  CompiledExpr a(text("k * table(cl_wing, 0.1)"), scope(), &ctx);
  EXPECT_DOUBLE_EQ(a.evaluate(), 2 * 0.2);
  CompiledExpr b(text("table(map, t, 2*t) + table( \"cd-panel\" , angle(pivot))"), scope(), &ctx);
  ctx.t = 0.25;
  EXPECT_DOUBLE_EQ(b.evaluate(), (0.25 + 2 * 0.5) + 2 * 0.05);
  CompiledExpr c(text("table('cl_wing', min(t, 1)) + table(cl_wing, sin(t)*0 + 5)"), scope(), &ctx);
  ctx.t = -1;  // both held at the ends: −0.4 and 0.4
  EXPECT_DOUBLE_EQ(c.evaluate(), 0.0);
  CompiledExpr d(text("table(map, 2, -1)"), scope(), &ctx);  // linear extrapolation of the grid
  EXPECT_DOUBLE_EQ(d.evaluate(), 2 - 2);
}

TEST(ExpressionTables, CompiledExpressionKeepsItsTablesAlive) {
  ExprContext ctx;
  std::unique_ptr<CompiledExpr> c;
  {
    ExprScope s = scope();
    c = std::make_unique<CompiledExpr>(text("table(cl_wing, t)"), s, &ctx);
  }  // the scope and its copies of the tables are gone
  ctx.t = 0.1;
  EXPECT_DOUBLE_EQ(c->evaluate(), 0.2);
}

TEST(ExpressionTables, ErrorsPointAtTheName) {
  // text[0] is column 13; "2 + table(cl_wng, t)": the name starts at offset 10 → column 23
  EXPECT_EQ(error_of("2 + table(cl_wng, t)"),
            "scene.yaml:7:23: expression '2 + table(cl_wng, t)': unknown table 'cl_wng' (did you mean 'cl_wing'?)");
  EXPECT_THAT(error_of("table(map, t)"),
              HasSubstr("scene.yaml:7:19: expression 'table(map, t)': table 'map' is a grid: table(map, x, y), "
                        "called with 1 argument after the name"));
  EXPECT_THAT(error_of("table(cl_wing, t, t)"), HasSubstr("table 'cl_wing' is a curve: table(cl_wing, x)"));
  EXPECT_THAT(error_of("table(cl_wing)"), HasSubstr("table() takes a table name and then x"));
  EXPECT_THAT(error_of("table(3, t)"), HasSubstr("scene.yaml:7:19: expression 'table(3, t)': unknown table '3'"));
  ExprContext ctx;
  ExprScope none;
  try {
    CompiledExpr c(text("table(cl, t)"), none, &ctx);
    FAIL();
  } catch (const ExprError& e) {
    EXPECT_THAT(e.message, HasSubstr("unknown table 'cl' (the scene has no tables:)"));
  }
}

TEST(ExpressionPurity, AssignmentIsRejectedAtItsColumn) {
  // issue 15: "t=t+1000" used to compile and move the solver's clock
  EXPECT_EQ(error_of("t=t+1000"),
            "scene.yaml:7:14: expression 't=t+1000': '=' assigns to a variable; expressions must not change "
            "the state they read (compare with '==')");
  EXPECT_THAT(error_of("x(rod) = 3"), HasSubstr("scene.yaml:7:20: "));
  EXPECT_THAT(error_of("sin(k = 1)"), HasSubstr("scene.yaml:7:19: "));
  EXPECT_THAT(error_of("t += 1"), HasSubstr("scene.yaml:7:16: "));
  EXPECT_THAT(error_of("1, t"), HasSubstr("scene.yaml:7:14: expression '1, t': ',' outside a function's arguments"));
  // comparisons and commas inside arguments are fine
  for (const char* ok : {"t == 1", "t <= 1", "t >= 1", "t != 1", "(t < 1) && (t > 0) ? 1 : 2", "min(t, 1)",
                         "table(map, t, 1)"})
    EXPECT_EQ(error_of(ok), "(no error)") << ok;
  // the column is the expression's own when its position in the file is not known
  Expr e = text("t=1");
  e.text_offset = -1;
  ExprContext ctx;
  try {
    CompiledExpr c(e, scope(), &ctx);
    FAIL();
  } catch (const ExprError& err) {
    EXPECT_EQ(err.loc.str(), "scene.yaml:7:12");
  }
}

TEST(ExpressionTables, EvaluationDoesNotAllocate) {
  Measures m;
  ExprContext ctx;
  ctx.measures = &m;
  CompiledExpr c(text("table(cl_wing, angle(pivot) + t) * table(map, t, t) + k"), scope(), &ctx);
  double sum = 0;
  const long before = g_allocations.load();
  for (int i = 0; i < 1000; ++i) {
    ctx.t = 0.001 * i;
    sum += c.evaluate();
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace gimbal
