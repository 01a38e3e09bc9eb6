#pragma once
// Tire force laws as pure functions (docs/method.md §8.4; the reference is method.md §8.4):
// the radial force with the capped damping form, the slip of a wheel, Fiala's longitudinal and
// lateral forces and aligning moment, rolling resistance, and first-order slip relaxation.
//
// Contact frame (ISO-like, from the disc contact): n the road normal towards the wheel,
// x_c = a × n / |a × n| the rolling direction (a the spin axis), y_c = n × x_c. A wheel rolls
// forward along x_c when Ω = ω·a > 0.
namespace gimbal::models {

// F_z = F_zC + min(F_zC, F_zK) when that is > 0, else 0, with F_zC = k δ and F_zK = c δ̇ for
// δ > 0 (and F_z = 0 for δ ≤ 0) [MAPLE]: continuous (0 at δ = 0) and never pulling; the damping
// part is capped at the spring part on compression.
double radial_force(double stiffness, double damping, double delta, double delta_dot);

// Slip from the velocity (V_x, V_y) of the wheel centre in the contact frame, the spin rate Ω
// about the axis and the rolling radius R_e:
//   κ = (Ω R_e − V_x) / max(|V_x|, v_min)           (> 0 when driven, −1 when locked at speed)
//   tan α = V_y / max(|V_x|, v_min)                  (α > 0 when sliding towards +y_c)
// v_min > 0 keeps both finite at standstill (use slip relaxation for low-speed work).
struct Slip {
  double kappa = 0;
  double alpha = 0;      // rad, in (−π/2, π/2)
  double tan_alpha = 0;
};
Slip slip_from_velocity(double vx, double vy, double omega, double rolling_radius, double v_min);

struct FialaParameters {
  double mu_max = 0.9;   // friction coefficient at zero combined slip
  double mu_min = 0.7;   // at full sliding (S = 1)
  double c_slip = 0;     // C_s: longitudinal slip stiffness (N per unit κ)
  double c_alpha = 0;    // C_α: cornering stiffness (N/rad)
  double width = 0;      // w: the length in the aligning moment (m; Chrono uses the tire width)
};

struct FialaForces {
  double fx = 0;       // along x_c (N)
  double fy = 0;       // along y_c (N)
  double mz = 0;       // aligning moment about n (N·m)
  double mu = 0;       // μ = μ_max − (μ_max − μ_min) S
  double kappa_c = 0;  // κ_c = |μ F_z / (2 C_s)|
  double alpha_c = 0;  // α_c = atan(3 μ F_z / C_α)
};

// method.md §8.4 [CHR-FIALA]: S = min(1, sqrt(κ² + tan²α)), μ = μ_max − (μ_max − μ_min) S;
//   F_x = C_s κ for |κ| < κ_c, else sign(κ)(μF_z − (μF_z)²/(4|κ|C_s));
//   |α| ≤ α_c: H = 1 − C_α|tan α|/(3μF_z), F_y = −μF_z(1 − H³) sign α, M_z = μF_z w (1 − H) H³ sign α;
//   else F_y = −μF_z sign α, M_z = 0.
// All zero for F_z ≤ 0. F_x is odd in κ, F_y and M_z odd in α; all are continuous at κ_c, α_c.
FialaForces fiala(const FialaParameters& p, double kappa, double alpha, double fz);

// Rolling resistance about the spin axis: M = −c_rr F_z R_l s(Ω), c_rr dimensionless (the force
// ratio; Chrono's coefficient is c_rr R_l), s the micro-slip sign with velocity omega_s (rad/s).
double rolling_resistance_moment(double c_rr, double fz, double loaded_radius, double omega, double omega_s);

// First-order slip relaxation (Chrono's transient Fiala, relaxation lengths σ_x, σ_y in m):
//   σ_x κ̇ = (Ω R_e − V_x) − |V_x| κ,   σ_y α̇ = V_y − |V_x| tan α.
// Its steady state is slip_from_velocity's slip; the time constant is σ/|V_x|.
struct SlipRates {
  double kappa_dot = 0;
  double alpha_dot = 0;
};
SlipRates slip_relaxation_rates(double vx, double vy, double omega, double rolling_radius, double kappa,
                                double alpha, double sigma_x, double sigma_y);

}  // namespace gimbal::models
