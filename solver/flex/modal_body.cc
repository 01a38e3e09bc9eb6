#include "solver/flex/modal_body.h"

#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "solver/flex/input_error.h"
#include "solver/flex/modes.h"

namespace gimbal::flex {

namespace {

constexpr double kTwoPi = 6.283185307179586476925;

void check_nodes(const std::vector<int>& nodes, int N, const char* what, const SourceLoc& loc) {
  for (int k : nodes)
    if (k < 0 || k >= N) {
      std::ostringstream msg;
      msg << "flexible body: " << what << " node " << k << " does not exist (the model has nodes 0.." << N - 1 << ")";
      fail_at(loc, msg.str());
    }
}

// Split 6N-row FE modes into the translational and rotational rows per node.
void split_rows(const MatX& Phi_fe, ModalBody* body) {
  const int N = static_cast<int>(Phi_fe.rows()) / 6, m = static_cast<int>(Phi_fe.cols());
  body->Phi_t.resize(3 * N, m);
  body->Psi.resize(3 * N, m);
  for (int k = 0; k < N; ++k) {
    body->Phi_t.middleRows<3>(3 * k) = Phi_fe.middleRows<3>(6 * k);
    body->Psi.middleRows<3>(3 * k) = Phi_fe.middleRows<3>(6 * k + 3);
  }
}

// The Gauss-point form of the invariants: sites = mass points, Φ_g = P_g Φ_e.
InertiaInvariants gauss_point_invariants(const BeamModel& model, const MatX& Phi) {
  const int P = static_cast<int>(model.mass_points.size()), m = static_cast<int>(Phi.cols());
  std::vector<Vec3> s(P);
  std::vector<double> mass(P);
  std::vector<Mat3> J(P);
  MatX Phi_sites(6 * P, m), Phi_e(12, m);
  for (int g = 0; g < P; ++g) {
    const MassPoint& mp = model.mass_points[g];
    const std::array<int, 12> d = model.element_dofs(mp.element);
    for (int i = 0; i < 12; ++i) Phi_e.row(i) = Phi.row(d[i]);
    Phi_sites.middleRows<6>(6 * g) = mp.P * Phi_e;
    s[g] = mp.s_local, mass[g] = mp.mass, J[g] = mp.J_local;
  }
  return compute_invariants(s, point_mass_matrix(mass, J), Phi_sites);
}

}  // namespace

VecX ModalBody::frequencies_hz() const { return omega2.cwiseMax(0).cwiseSqrt() / kTwoPi; }
VecX ModalBody::dropped_frequencies_hz() const { return dropped_omega2.cwiseMax(0).cwiseSqrt() / kTwoPi; }

VecX damping_ratios(const std::vector<double>& given, int m, const SourceLoc& loc) {
  VecX z = VecX::Zero(m);
  if (given.size() == 1) z.setConstant(given[0]);
  else if (static_cast<int>(given.size()) == m) for (int i = 0; i < m; ++i) z[i] = given[i];
  else if (!given.empty())
    fail_at(loc, "flexible body: damping_ratio must be one value or one per mode (" + std::to_string(m) + ")");
  for (int i = 0; i < m; ++i)
    if (!(z[i] >= 0) || !std::isfinite(z[i])) fail_at(loc, "flexible body: damping ratios must not be negative");
  return z;
}

ModalBody modal_body_from_modes(const std::vector<Vec3>& nodes_local, const MatX& Phi_fe, const VecX& omega2,
                                const SpMat& M_nodes, const std::vector<double>& damping_ratio,
                                const SourceLoc& loc) {
  ModalBody body;
  body.nodes_local = nodes_local;
  split_rows(Phi_fe, &body);
  body.omega2 = omega2;
  body.damping_ratio = damping_ratios(damping_ratio, static_cast<int>(omega2.size()), loc);
  try {
    body.inertia = compute_invariants(nodes_local, M_nodes, Phi_fe);
  } catch (const InputError& e) {
    if (!e.located.empty()) throw;
    fail_at(loc, e.what());
  }
  return body;
}

ModalBody build_modal_body(const BeamModel& model, const ModalOptions& opts) {
  const int N = model.num_nodes();
  check_nodes(opts.boundary_nodes, N, "boundary", opts.loc);
  check_nodes(opts.correction_nodes, N, "correction", opts.loc);
  check_nodes(opts.stiffening_nodes, N, "attachment", opts.loc);
  ModeSet modes = opts.craig_bampton
                      ? craig_bampton_modes(model.K, model.M, model.nodes_local, opts.boundary_nodes, opts.modes, opts.loc)
                      : free_free_modes(model.K, model.M, model.nodes_local, opts.modes, opts.loc);
  if (opts.static_correction) {
    const std::vector<int>& at = opts.correction_nodes.empty() ? opts.boundary_nodes : opts.correction_nodes;
    if (at.empty()) fail_at(opts.loc, "flexible body: static correction modes need correction (or boundary) nodes");
    modes = add_static_correction_modes(modes, model.K, model.M, model.nodes_local, at, opts.correction_moments);
  }

  ModalBody body;
  body.source = "beam";
  body.nodes_local = model.nodes_local;
  split_rows(modes.Phi, &body);
  body.omega2 = modes.omega2;
  body.dropped_omega2 = modes.dropped_omega2;
  body.damping_ratio = damping_ratios(opts.damping_ratio, body.num_modes(), opts.loc);
  body.inertia = opts.inertia == InertiaForm::kGaussPoints
                     ? gauss_point_invariants(model, modes.Phi)
                     : compute_invariants(model.nodes_local, model.M.sparseView(), modes.Phi);
  if (opts.geometric_stiffening) {
    const std::vector<int>& at = opts.stiffening_nodes.empty() ? opts.boundary_nodes : opts.stiffening_nodes;
    if (opts.stiffening_held_node >= N)
      fail_at(opts.loc, "flexible body: held node " + std::to_string(opts.stiffening_held_node) + " does not exist");
    body.geometric = compute_geometric_stiffness(model, modes.Phi, at, opts.stiffening_held_node);
  }
  for (const BeamElement& el : model.elements) {
    body.geometry.elements.push_back({el.node1, el.node2});
    body.geometry.z_axis_local.push_back(el.lambda.row(2).transpose());
    body.geometry.lambda.push_back(el.lambda);
    body.geometry.props.push_back(el.props);
  }
  body.geometry.section = model.section;
  return body;
}

ModalBody build_modal_body(const BeamSpec& spec, const ModalOptions& opts) {
  return build_modal_body(assemble_beam(spec), opts);
}

ModalBody build_modal_body(const BeamSpec& spec, int modes, bool craig_bampton, const std::vector<int>& boundary_nodes) {
  ModalOptions opts;
  opts.modes = modes;
  opts.craig_bampton = craig_bampton;
  opts.boundary_nodes = boundary_nodes;
  opts.loc = spec.loc;
  return build_modal_body(assemble_beam(spec), opts);
}

}  // namespace gimbal::flex
