#include "solver/flex/modal_file.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "common/data_file.h"
#include "common/diagnostics.h"
#include "common/errors.h"
#include "solver/flex/modes.h"

namespace gimbal::flex {

namespace {

constexpr double kTwoPi = 6.283185307179586476925;
constexpr double kNormTol = 1e-6;  // mass normalization and Φᵀ K Φ = diag ω² (relative)

struct Token {
  std::string text;
  int col = 0;
};
struct Line {
  int number = 0;
  std::vector<Token> tokens;
};

// A file as its non-empty lines ('#' starts a comment), and the first-error-stops reporting.
class Source {
 public:
  explicit Source(const std::string& path) : path_(path) {
    if (const std::string why = data_file_problem(path); !why.empty() && why != "not found")
      throw input_error_at(SourceLoc{path, 0, 0}, "the modal file " + why);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw input_error_at(SourceLoc{path, 0, 0}, "cannot open the modal file");
    std::string text;
    for (int number = 1; std::getline(in, text); ++number) {
      if (const size_t nul = text.find('\0'); nul != std::string::npos)
        fail(number, static_cast<int>(nul) + 1, "a NUL byte: a modal file is text");
      Line line{number, {}};
      for (size_t i = 0; i < text.size() && text[i] != '#';) {
        if (std::isspace(static_cast<unsigned char>(text[i]))) { ++i; continue; }
        size_t j = i;
        while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '#') ++j;
        line.tokens.push_back({text.substr(i, j - i), static_cast<int>(i) + 1});
        i = j;
      }
      if (!line.tokens.empty()) lines_.push_back(line);
      last_line_ = number;
    }
    if (in.bad()) fail(last_line_ + 1, 1, "read error after line " + std::to_string(last_line_));
  }
  [[noreturn]] void fail(int line, int col, const std::string& msg) const {
    throw input_error_at(SourceLoc{path_, line, col}, msg);
  }
  [[noreturn]] void fail(const Line& l, size_t tok, const std::string& msg) const {
    fail(l.number, tok < l.tokens.size() ? l.tokens[tok].col : 1, msg);
  }
  bool done() const { return pos_ >= lines_.size(); }
  const Line& next() { return lines_[pos_++]; }
  // The next line, which must exist and have `count` tokens, for item `what` of section `from`.
  const Line& row(const Line& from, size_t count, const std::string& what) {
    if (done()) fail(last_line_, 1, "end of file inside '" + from.tokens[0].text + "' (line " +
                                        std::to_string(from.number) + "): expected " + what);
    const Line& l = next();
    if (l.tokens.size() != count)
      fail(l, 0, "expected " + what + " (" + std::to_string(count) + " values), found " +
                     std::to_string(l.tokens.size()) + " values");
    return l;
  }
  double number(const Line& l, size_t tok) const {
    const std::string& s = l.tokens[tok].text;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v)) fail(l, tok, "'" + s + "' is not a number");
    return v;
  }
  long integer(const Line& l, size_t tok) const {
    const std::string& s = l.tokens[tok].text;
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || end != s.c_str() + s.size()) fail(l, tok, "'" + s + "' is not an integer");
    if (errno == ERANGE || v < INT_MIN || v > INT_MAX) fail(l, tok, "'" + s + "' is out of range");
    return v;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<Line> lines_;
  size_t pos_ = 0;
  int last_line_ = 0;
};

// "keyword n": the count, which must be in min .. max.
long section_count(Source& src, const Line& l, long min, long max = INT_MAX) {
  if (l.tokens.size() != 2) src.fail(l, 0, "expected '" + l.tokens[0].text + " <count>'");
  const long n = src.integer(l, 1);
  if (n < min) src.fail(l, 1, "'" + l.tokens[0].text + "' needs a count of at least " + std::to_string(min));
  if (n > max) src.fail(l, 1, "'" + l.tokens[0].text + "' takes at most " + std::to_string(max) + " (docs/scene_format.md, \"Limits\")");
  return n;
}

// The node index in column 0 of a row, which must be `expected`.
void expect_index(Source& src, const Line& l, long expected) {
  if (src.integer(l, 0) != expected) src.fail(l, 0, "expected node " + std::to_string(expected) + " here");
}

void read_matrix(Source& src, const Line& head, int n, SpMat* out) {
  if (n == 0) src.fail(head, 0, "'nodes' must come before '" + head.tokens[0].text + "'");
  const long nnz = section_count(src, head, 1);
  std::vector<Eigen::Triplet<double>> t;
  for (long e = 0; e < nnz; ++e) {
    const Line& l = src.row(head, 3, "'i j value' (0-based DOFs, i <= j)");
    const long i = src.integer(l, 0), j = src.integer(l, 1);
    if (i < 0 || j >= n || i > j)
      src.fail(l, 0, "DOF indices must satisfy 0 <= i <= j < " + std::to_string(n) + " (upper triangle)");
    const double v = src.number(l, 2);
    t.emplace_back(i, j, v);
    if (i != j) t.emplace_back(j, i, v);
  }
  out->resize(n, n);
  out->setFromTriplets(t.begin(), t.end());
}

void read_node_masses(Source& src, const Line& head, int N, ModalFileData* d) {
  for (int k = 0; k < N; ++k) {
    const Line& l = src.row(head, 8, "'k m Jxx Jyy Jzz Jxy Jxz Jyz'");
    expect_index(src, l, k);
    double v[7];
    for (int i = 0; i < 7; ++i) v[i] = src.number(l, i + 1);
    Mat3 J;
    J << v[1], v[4], v[5], v[4], v[2], v[6], v[5], v[6], v[3];
    if (v[0] < 0) src.fail(l, 1, "a node mass must not be negative");
    if (Eigen::SelfAdjointEigenSolver<Mat3>(J).eigenvalues().minCoeff() < -1e-12 * std::max(J.trace(), 1e-300))
      src.fail(l, 2, "the node's rotary inertia must be positive semi-definite");
    d->node_mass.push_back(v[0]);
    d->node_J.push_back(J);
  }
}

// One section, dispatched on its keyword.
void read_section(Source& src, const Line& head, ModalFileData* d) {
  const std::string& key = head.tokens[0].text;
  const int N = static_cast<int>(d->nodes_local.size());
  auto once = [&](bool seen) { if (seen) src.fail(head, 0, "'" + key + "' given twice"); };
  if (key == "nodes") {
    once(N > 0);
    const long n = section_count(src, head, 1, limits::kMaxModalFileNodes);
    for (long k = 0; k < n; ++k) {
      const Line& l = src.row(head, 4, "'k x y z'");
      expect_index(src, l, k);
      d->nodes_local.emplace_back(src.number(l, 1), src.number(l, 2), src.number(l, 3));
    }
  } else if (key == "modes") {
    once(d->line_modes > 0);
    d->modes = static_cast<int>(section_count(src, head, 1, limits::kMaxModalFileModes));
    d->line_modes = head.number;
  } else if (key == "frequencies_hz") {
    once(d->line_frequencies > 0);
    if (d->modes == 0) src.fail(head, 0, "'modes' must come before 'frequencies_hz'");
    if (static_cast<int>(head.tokens.size()) != d->modes + 1)
      src.fail(head, 0, "expected " + std::to_string(d->modes) + " frequencies, found " + std::to_string(head.tokens.size() - 1));
    d->frequencies_hz.resize(d->modes);
    for (int i = 0; i < d->modes; ++i) {
      d->frequencies_hz[i] = src.number(head, i + 1);
      if (!(d->frequencies_hz[i] > 0)) src.fail(head, i + 1, "frequencies must be positive (elastic modes only)");
      if (i > 0 && d->frequencies_hz[i] < d->frequencies_hz[i - 1]) src.fail(head, i + 1, "frequencies must be ascending");
    }
    d->line_frequencies = head.number;
  } else if (key == "mode") {
    if (N == 0 || d->modes == 0) src.fail(head, 0, "'nodes' and 'modes' must come before 'mode'");
    const int j = static_cast<int>(d->line_mode.size());
    if (head.tokens.size() != 2 || src.integer(head, 1) != j + 1)
      src.fail(head, 0, "expected 'mode " + std::to_string(j + 1) + "'");
    if (j >= d->modes) src.fail(head, 0, "more mode blocks than 'modes " + std::to_string(d->modes) + "'");
    if (j == 0) d->Phi = MatX::Zero(6 * N, d->modes);
    for (int k = 0; k < N; ++k) {
      const Line& l = src.row(head, 7, "'k tx ty tz rx ry rz' for node " + std::to_string(k));
      expect_index(src, l, k);
      for (int c = 0; c < 6; ++c) d->Phi(6 * k + c, j) = src.number(l, c + 1);
    }
    d->line_mode.push_back(head.number);
  } else if (key == "node_masses") {
    once(d->line_masses > 0);
    if (N == 0) src.fail(head, 0, "'nodes' must come before 'node_masses'");
    read_node_masses(src, head, N, d);
    d->line_masses = head.number;
  } else if (key == "mass_matrix") {
    once(d->line_masses > 0);
    read_matrix(src, head, 6 * N, &d->M);
    d->line_masses = head.number;
  } else if (key == "stiffness_matrix") {
    once(d->line_stiffness > 0);
    read_matrix(src, head, 6 * N, &d->K);
    d->line_stiffness = head.number;
  } else if (key == "elements") {
    const long E = section_count(src, head, 1);
    for (long e = 0; e < E; ++e) {
      const Line& l = src.row(head, 2, "'a b' (node indices)");
      const long a = src.integer(l, 0), b = src.integer(l, 1);
      if (a < 0 || b < 0 || a >= N || b >= N || a == b) src.fail(l, 0, "element nodes must be two different existing nodes");
      d->elements.push_back({static_cast<int>(a), static_cast<int>(b)});
    }
  } else {
    const std::vector<std::string> known{"nodes", "modes", "frequencies_hz", "mode", "node_masses",
                                         "mass_matrix", "stiffness_matrix", "elements"};
    src.fail(head, 0, "unknown section '" + key + "'" + did_you_mean(key, known));
  }
}

// The mass over the nodes' DOFs: point masses or the matrix.
SpMat node_mass_matrix(const ModalFileData& d) {
  return d.node_mass.empty() ? d.M : point_mass_matrix(d.node_mass, d.node_J);
}

// The checks that need the whole file.
void check_complete(Source& src, const ModalFileData& d) {
  if (d.nodes_local.empty()) src.fail(1, 1, "no 'nodes' section");
  if (d.line_modes == 0) src.fail(1, 1, "no 'modes' section");
  if (d.line_masses == 0)
    src.fail(d.line_modes, 1, "the file needs 'node_masses' or 'mass_matrix' (the inertia of the body)");
  const int m = d.modes;
  if (d.line_mode.empty()) {  // matrices only: the modes are computed
    if (d.line_frequencies > 0) src.fail(d.line_frequencies, 1, "'frequencies_hz' given without mode blocks");
    if (d.line_stiffness == 0) src.fail(d.line_modes, 1, "no mode blocks: the file needs 'stiffness_matrix' too");
    if (static_cast<long>(d.nodes_local.size()) > limits::kMaxComputedModalNodes)  // a dense eigenproblem
      src.fail(d.line_stiffness, 1, std::to_string(d.nodes_local.size()) + " nodes without mode blocks: Gimbal computes the "
               "modes of at most " + std::to_string(limits::kMaxComputedModalNodes) + " nodes (give the mode blocks)");
    return;
  }
  if (static_cast<int>(d.line_mode.size()) != m)
    src.fail(d.line_modes, 1, std::to_string(m) + " modes declared, " + std::to_string(d.line_mode.size()) + " mode blocks given");
  if (d.line_frequencies == 0) src.fail(d.line_modes, 1, "mode blocks need 'frequencies_hz'");
  const SpMat M = node_mass_matrix(d);
  const MatX MPhi = M * d.Phi, G = d.Phi.transpose() * MPhi;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      if (std::abs(G(i, j) - (i == j ? 1.0 : 0.0)) > kNormTol) {
        std::ostringstream msg;
        msg << "mode " << i + 1 << " is not mass-normalized: phi_" << i + 1 << "^T M phi_" << j + 1 << " = " << G(i, j)
            << " (expected " << (i == j ? 1 : 0) << " within " << kNormTol << ")";
        src.fail(d.line_mode[i], 1, msg.str());
      }
  if (d.line_stiffness > 0) {
    const MatX P = d.Phi.transpose() * (d.K * d.Phi);
    const VecX w2 = (kTwoPi * d.frequencies_hz).array().square();
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        if (std::abs(P(i, j) - (i == j ? w2[i] : 0.0)) > kNormTol * w2.maxCoeff()) {
          std::ostringstream msg;
          msg << "mode " << i + 1 << " does not match the stiffness matrix: phi_" << i + 1 << "^T K phi_" << j + 1
              << " = " << P(i, j) << ", expected " << (i == j ? w2[i] : 0.0) << " ((2 pi f)^2, within " << kNormTol
              << " of the largest)";
          src.fail(d.line_mode[i], 1, msg.str());
        }
  }
}

}  // namespace

ModalFileData read_modal_file_data(const std::string& path) {
  Source src(path);
  if (src.done()) src.fail(1, 1, "empty modal file (expected 'gimbal_modal 1')");
  const Line& head = src.next();
  if (head.tokens.size() != 2 || head.tokens[0].text != "gimbal_modal" || head.tokens[1].text != "1")
    src.fail(head, 0, "expected the header 'gimbal_modal 1'");
  ModalFileData d;
  while (!src.done()) read_section(src, src.next(), &d);
  check_complete(src, d);
  return d;
}

ModalBody read_modal_file(const std::string& path, const ModalOptions& opts) {
  const ModalFileData d = read_modal_file_data(path);
  const SourceLoc at_masses{path, d.line_masses, 1}, at_modes{path, d.line_modes, 1};
  if (opts.geometric_stiffening)
    throw input_error_at(opts.loc, "geometric stiffening needs the built-in beam model, not a modal file");
  const SpMat M = node_mass_matrix(d);
  MatX Phi;
  VecX omega2;
  if (!d.line_mode.empty()) {
    const int m = opts.modes > 0 ? opts.modes : d.modes;
    if (m > d.modes) {
      throw input_error_at(opts.loc, "flexible body: " + std::to_string(m) + " modes asked for, but " + path +
                                         " has " + std::to_string(d.modes));
    }
    Phi = d.Phi.leftCols(m);
    omega2 = (kTwoPi * d.frequencies_hz.head(m)).array().square();
  } else {
    const MatX Kd = MatX(d.K), Md = MatX(M);
    const int m = opts.modes > 0 ? opts.modes : d.modes;
    ModeSet ms = opts.craig_bampton
                     ? craig_bampton_modes(Kd, Md, d.nodes_local, opts.boundary_nodes, m, at_modes)
                     : free_free_modes(Kd, Md, d.nodes_local, m, at_modes);
    if (opts.static_correction) {
      const std::vector<int>& at = opts.correction_nodes.empty() ? opts.boundary_nodes : opts.correction_nodes;
      ms = add_static_correction_modes(ms, Kd, Md, d.nodes_local, at, opts.correction_moments);
    }
    Phi = ms.Phi;
    omega2 = ms.omega2;
  }
  ModalBody body = modal_body_from_modes(d.nodes_local, Phi, omega2, M, opts.damping_ratio, at_masses);
  body.source = path;
  body.geometry.elements = d.elements;
  return body;
}

void write_modal_file(const std::string& path, const ModalFileData& d, const std::string& comment) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw input_error_at(SourceLoc{path, 0, 0}, "cannot write the modal file");
  const int N = static_cast<int>(d.nodes_local.size());
  std::fprintf(f, "gimbal_modal 1\n");
  std::istringstream lines(comment);
  for (std::string l; std::getline(lines, l);) std::fprintf(f, "# %s\n", l.c_str());
  std::fprintf(f, "nodes %d\n", N);
  for (int k = 0; k < N; ++k) {
    const Vec3& x = d.nodes_local[k];
    std::fprintf(f, "%d %.17g %.17g %.17g\n", k, x.x(), x.y(), x.z());
  }
  std::fprintf(f, "modes %d\n", d.modes);
  if (d.Phi.size() > 0) {
    std::fprintf(f, "frequencies_hz");
    for (int i = 0; i < d.modes; ++i) std::fprintf(f, " %.17g", d.frequencies_hz[i]);
    std::fprintf(f, "\n");
    for (int j = 0; j < d.modes; ++j) {
      std::fprintf(f, "mode %d\n", j + 1);
      for (int k = 0; k < N; ++k) {
        std::fprintf(f, "%d", k);
        for (int c = 0; c < 6; ++c) std::fprintf(f, " %.17g", d.Phi(6 * k + c, j));
        std::fprintf(f, "\n");
      }
    }
  }
  if (!d.node_mass.empty()) {
    std::fprintf(f, "node_masses\n");
    for (int k = 0; k < N; ++k) {
      const Mat3& J = d.node_J[k];
      std::fprintf(f, "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", k, d.node_mass[k], J(0, 0), J(1, 1), J(2, 2),
                   J(0, 1), J(0, 2), J(1, 2));
    }
  }
  auto matrix = [&](const char* name, const SpMat& A) {
    if (A.rows() == 0) return;
    std::vector<Eigen::Triplet<double>> up;
    for (int c = 0; c < A.outerSize(); ++c)
      for (SpMat::InnerIterator it(A, c); it; ++it)
        if (it.row() <= it.col() && it.value() != 0) up.emplace_back(it.row(), it.col(), it.value());
    std::fprintf(f, "%s %zu\n", name, up.size());
    for (const auto& t : up) std::fprintf(f, "%d %d %.17g\n", t.row(), t.col(), t.value());
  };
  matrix("mass_matrix", d.M);
  matrix("stiffness_matrix", d.K);
  if (!d.elements.empty()) {
    std::fprintf(f, "elements %zu\n", d.elements.size());
    for (const auto& e : d.elements) std::fprintf(f, "%d %d\n", e[0], e[1]);
  }
  std::fclose(f);
}

ModalFileData modal_file_data(const BeamModel& model, const MatX& Phi, const VecX& omega2) {
  ModalFileData d;
  d.nodes_local = model.nodes_local;
  d.modes = static_cast<int>(Phi.cols());
  d.Phi = Phi;
  d.frequencies_hz = omega2.cwiseMax(0).cwiseSqrt() / kTwoPi;
  d.M = model.M.sparseView();
  d.K = model.K.sparseView();
  for (const BeamElement& el : model.elements) d.elements.push_back({el.node1, el.node2});
  return d;
}

}  // namespace gimbal::flex
