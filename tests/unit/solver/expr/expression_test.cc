// CompiledExpr: arithmetic, parameters, variables bound to the context, system measures through a
// MeasureProvider, compile errors, time derivatives and allocation-free evaluation.
#include "solver/expr/expression.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.h"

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
  return e;
}

ExprScope scope() {
  ExprScope s;
  s.parameters = {{"k", 2.0}, {"omega", 3.0}};
  s.bodies = {"crank", "rod"};
  s.joints = {"pivot", "crank-pivot"};
  s.forces = {"strut"};
  s.states = {"integral"};
  return s;
}

// Encodes kind and index so each measure has a distinct, checkable value.
class FakeMeasures : public MeasureProvider {
 public:
  double measure(MeasureKind kind, int index) const override {
    return 100.0 * static_cast<int>(kind) + index;
  }
};

TEST(CompiledExpr, ConstantNeedsNoParser) {
  ExprContext ctx;
  CompiledExpr c(Expr::constant(4.5), scope(), &ctx);
  EXPECT_TRUE(c.is_constant());
  EXPECT_EQ(c.evaluate(), 4.5);
  CompiledExpr zero;
  EXPECT_EQ(zero.evaluate(), 0.0);
}

TEST(CompiledExpr, ParametersVariablesAndFunctions) {
  ExprContext ctx;
  CompiledExpr c(text("k*l + omega*t + ldot - theta*thetadot + pi"), scope(), &ctx);
  ctx.t = 2;
  ctx.l = 0.5;
  ctx.ldot = 0.25;
  ctx.theta = 3;
  ctx.thetadot = 4;
  EXPECT_DOUBLE_EQ(c.evaluate(), 2 * 0.5 + 3 * 2 + 0.25 - 12 + M_PI);
  CompiledExpr f(text("sqrt(16) + abs(-2) + min(1, 2) + max(1, 2) + sign(-3) + exp(0) + log(exp(2))"), scope(), &ctx);
  EXPECT_DOUBLE_EQ(f.evaluate(), 4 + 2 + 1 + 2 - 1 + 1 + 2);
  CompiledExpr tern(text("t > 1 ? 10 : 20"), scope(), &ctx);
  EXPECT_EQ(tern.evaluate(), 10);
}

TEST(CompiledExpr, StepIsTheAdamsCubic) {
  ExprContext ctx;
  CompiledExpr s(text("step(t, 1, 0, 3, 10)"), scope(), &ctx);
  ctx.t = 0.5;
  EXPECT_EQ(s.evaluate(), 0);
  ctx.t = 2;
  EXPECT_DOUBLE_EQ(s.evaluate(), 5);
  ctx.t = 1.5;  // s = 0.25: 10 s² (3 − 2 s)
  EXPECT_DOUBLE_EQ(s.evaluate(), 10 * 0.0625 * 2.5);
  ctx.t = 4;
  EXPECT_EQ(s.evaluate(), 10);
}

TEST(CompiledExpr, MeasuresByNameAndQuotedName) {
  FakeMeasures fake;
  ExprContext ctx;
  ctx.measures = &fake;
  const auto v = [](MeasureKind k, int i) { return 100.0 * static_cast<int>(k) + i; };
  CompiledExpr a(text("x(rod) + vz(crank)"), scope(), &ctx);
  EXPECT_DOUBLE_EQ(a.evaluate(), v(MeasureKind::kBodyX, 1) + v(MeasureKind::kBodyVZ, 0));
  CompiledExpr b(text("angle(\"crank-pivot\") + rate(pivot) + fy( pivot ) + tz('crank-pivot')"), scope(), &ctx);
  EXPECT_DOUBLE_EQ(b.evaluate(), v(MeasureKind::kJointAngle, 1) + v(MeasureKind::kJointRate, 0) +
                                     v(MeasureKind::kJointFY, 0) + v(MeasureKind::kJointTZ, 1));
  CompiledExpr c(text("length(strut) - lrate(strut) + state(integral) + disp(pivot)*vel(pivot)"), scope(), &ctx);
  EXPECT_DOUBLE_EQ(c.evaluate(), v(MeasureKind::kSpringLength, 0) - v(MeasureKind::kSpringRate, 0) +
                                     v(MeasureKind::kState, 0) +
                                     v(MeasureKind::kJointPosition, 0) * v(MeasureKind::kJointVelocity, 0));
  // the same measure twice shares one value
  CompiledExpr d(text("x(crank) - x(crank)"), scope(), &ctx);
  EXPECT_EQ(d.evaluate(), 0);
}

TEST(CompiledExpr, MeasureWithoutProviderIsNaN) {
  ExprContext ctx;
  CompiledExpr a(text("x(rod)"), scope(), &ctx);
  EXPECT_TRUE(std::isnan(a.evaluate()));
}

TEST(CompiledExpr, CompileErrorsNameTheLocationAndText) {
  ExprContext ctx;
  try {
    CompiledExpr c(text("k*foo"), scope(), &ctx);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scene.yaml:7:12: error: expression 'k*foo': "));
    EXPECT_THAT(e.what(), HasSubstr("foo"));
    EXPECT_THAT(e.what(), HasSubstr("available variables: t, l, ldot, theta, thetadot, pi, k, omega"));
  }
  EXPECT_THROW(CompiledExpr(text("2*(t"), scope(), &ctx), InputError);
  try {
    CompiledExpr c(text("x(crnk)"), scope(), &ctx);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown body 'crnk' (did you mean 'crank'?)"));
  }
  try {
    CompiledExpr c(text("angle(crank)"), scope(), &ctx);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown joint 'crank'"));
  }
}

TEST(CompiledExpr, TimeDerivativesOfSin3t) {
  // Five-point differences: |ḟ error| <= 1e-9, |f̈ error| <= 1e-6 for this f (|f⁽⁵⁾|, |f⁽⁶⁾| <= 729).
  ExprContext ctx;
  CompiledExpr c(text("sin(3*t)"), scope(), &ctx);
  for (double t : {0.0, 0.3, 1.7, 25.0, 400.0}) {
    ctx.t = t;
    double f, fd, fdd;
    c.time_derivatives(&f, &fd, &fdd);
    EXPECT_DOUBLE_EQ(f, std::sin(3 * t));
    EXPECT_NEAR(fd, 3 * std::cos(3 * t), 1e-9 * std::max(1.0, t)) << t;
    EXPECT_NEAR(fdd, -9 * std::sin(3 * t), 1e-6 * std::max(1.0, t)) << t;
    EXPECT_EQ(ctx.t, t);  // restored
  }
  CompiledExpr k(Expr::constant(2), scope(), &ctx);
  double f, fd, fdd;
  k.time_derivatives(&f, &fd, &fdd);
  EXPECT_EQ(f, 2);
  EXPECT_EQ(fd, 0);
  EXPECT_EQ(fdd, 0);
}

TEST(CompiledExpr, EvaluationDoesNotAllocate) {
  FakeMeasures fake;
  ExprContext ctx;
  ctx.measures = &fake;
  CompiledExpr c(text("k*sin(omega*t) + x(rod)*step(t, 0, 0, 1, 1) + (t > 0.5 ? l : ldot)"), scope(), &ctx);
  CompiledExpr moved = std::move(c);
  double sum = 0;
  const long before = g_allocations.load();
  for (int i = 0; i < 1000; ++i) {
    ctx.t = 0.001 * i;
    sum += moved.evaluate();
    double f, fd, fdd;
    moved.time_derivatives(&f, &fd, &fdd);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace gimbal
