#pragma once
// The inertia of one flexible body in q = [r; p; a] (docs/method.md §7.2, docs/flexible.md §3):
// with w = [v'; ω'; ȧ] = L q̇, L = blockdiag(Aᵀ, 2G, I) (ω' = 2Gṗ), the body-frame equations
// 𝕄(a) [Aᵀr̈; ω̇'; ä] = Q_v + Q give M_q = Lᵀ 𝕄 L and g_q = Lᵀ(Q_v + Q) (Ġṗ = 0, so L̇q̇ only
// turns Aᵀr̈ into v̇' + ω̃'v', which 𝕄's unknowns already are). Q holds gravity on the deformed
// body and the modal stiffness and damping −ω² a − 2ζω ȧ; applied loads come through the
// ForceAccumulator. Work buffers are sized once: no allocation per evaluation.
#include "common/math/types.h"
#include "solver/flex/ffrf_terms.h"
#include "solver/flex/modal_body.h"
#include "solver/kinematics/body_kinematics.h"
#include "solver/model/coordinates.h"

namespace gimbal {

class FlexibleInertia {
 public:
  // stiffening: apply K_geo (the body must carry its unit cases, ModalBody::geometric).
  FlexibleInertia(const flex::ModalBody& body, const BodyBlock& block, bool stiffening);

  // g += Lᵀ(Q_v + gravity + elastic) at the body's kinematics.
  void add_forces(const BodyKin& k, const Vec3& gravity, VecX* g);
  // M_q = Lᵀ 𝕄 L, (7 + m)² row-major, into K's values at `slots`.
  void write_mass(const BodyKin& k, const int* slots, double* K_values);
  double kinetic_energy(const BodyKin& k);
  // −m gᵀr − gᵀA S(a) (gravity on the deformed body) + ½ Σ ω_i² a_i² (strain energy).
  double potential(const BodyKin& k, const Vec3& gravity);
  // Geometric stiffening (docs/flexible.md §4): the frame's α = Aᵀ(r̈ − g) and ε = ω̇' = 2Gp̈ from
  // the last acceleration solve (one evaluation behind, as reaction measures are), read by
  // add_forces, which then adds −K_geo(α, ε, ω') a to the modal forces.
  void set_last_accelerations(const BodyKin& k, const VecX& qdd, const Vec3& gravity);

  const flex::ModalBody& modal() const { return body_; }

 private:
  void evaluate(const BodyKin& k);  // the FFRF terms at k (kept while (a, ȧ, v', ω') do not change)
  const flex::ModalBody& body_;
  BodyBlock block_;
  flex::FfrfTerms terms_;
  VecX a_, ad_, Qa_, w_, Mw_;
  bool cached_ = false;        // terms_ hold the evaluation at the inputs below
  VecX a_cached_, ad_cached_;
  Vec3 v_cached_ = Vec3::Zero(), w_cached_ = Vec3::Zero();
  MatX M6_, Mq_;               // 𝕄 (6+m)² (kinetic energy), M_q (7+m)²
  flex::Mat3X AD_;             // A Ct
  MatX GD_;                    // (2G)ᵀ D
  bool stiffening_ = false;
  Vec3 alpha_local_ = Vec3::Zero(), eps_local_ = Vec3::Zero();
  VecX loads_local_;  // attachment loads of the unit cases (not tracked: zero)
  MatX K_geo_;
};

}  // namespace gimbal
