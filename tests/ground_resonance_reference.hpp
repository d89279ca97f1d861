// Independent constant-coefficient model of ground resonance in multiblade coordinates, for
// checking colibri's coupled rotor/hub stability: the "independent model written in the test".
// It depends on no colibri source, only on the standard library and Eigen (Dense, Eigenvalues).
//
// Model (classic Coleman & Feingold, NACA TR-1351; Johnson, "Rotorcraft Aeromechanics",
// ground resonance chapter; Bramwell): N >= 3 identical rigid blades, each hinged in lag only,
// on a hub that translates in the plane of the rotor on springs and dampers. No flap, no hub
// tilt, no aerodynamics, no gravity. The rotor speed Omega is prescribed (the shaft supplies
// whatever torque keeps it constant). SI units throughout.
//
// Conventions:
//   x, y        hub displacement in the non-rotating frame [m]; z is the shaft axis and the
//               rotor turns counter-clockwise about +z seen from above (Omega > 0).
//   psi_k       = Omega t + 2 pi k / N, azimuth of the lag hinge of blade k (k = 0..N-1),
//               measured from +x towards +y.
//   zeta_k      lag angle of blade k [rad], POSITIVE LAGGING (opposite to the rotation): the
//               blade axis points along the angle a_k = psi_k - zeta_k.
//   e           hinge offset from the shaft [m]; r distance along the blade from the hinge.
//   S_b = int m(r) r dr,  I_b = int m(r) r^2 dr   first and second moments of the blade mass
//               about the lag hinge [kg m], [kg m^2]. For a uniform rod of mass m_b and length
//               L (hinge to tip), i.e. m(r) = m_b / L: S_b = m_b L / 2, I_b = m_b L^2 / 3.
//   M_x, M_y    hub/airframe masses in x and y [kg], EXCLUDING the blades; the blades' own
//               mass N m_b moves with the hub in both directions and is added by the model.
//   K_x, K_y, C_x, C_y hub springs [N/m] and dampers [N s/m]; K_zeta, C_zeta lag hinge spring
//               [N m/rad] and damper [N m s/rad], the same on every blade.
//
// Derivation (Lagrange). A point at r on blade k is at
//   p = (x + e cos psi_k + r cos a_k,  y + e sin psi_k + r sin a_k),  a_k = psi_k - zeta_k,
//   p' = (x' - e Omega sin psi_k - r (Omega - zeta_k') sin a_k,
//         y' + e Omega cos psi_k + r (Omega - zeta_k') cos a_k).
// Integrating 1/2 m(r) |p'|^2 over the blade (cos(psi_k - a_k) = cos zeta_k):
//   T_k = 1/2 m_b (x'^2 + y'^2) + 1/2 m_b e^2 Omega^2 + 1/2 I_b (Omega - zeta_k')^2
//         + e S_b Omega (Omega - zeta_k') cos zeta_k + m_b e Omega (-x' sin psi_k + y' cos psi_k)
//         + S_b (Omega - zeta_k') (-x' sin a_k + y' cos a_k).
// Hub: T_h = 1/2 M_x x'^2 + 1/2 M_y y'^2. Potential V = 1/2 K_x x^2 + 1/2 K_y y^2
// + sum_k 1/2 K_zeta zeta_k^2; Rayleigh function D = 1/2 C_x x'^2 + 1/2 C_y y'^2
// + sum_k 1/2 C_zeta zeta_k'^2. Lagrange's equations d/dt dT/dq' - dT/dq + dD/dq' + dV/dq = 0
// give, exactly (the terms in x' cos a_k, y' sin a_k and e S_b Omega zeta_k' sin zeta_k cancel;
// sum_k sin psi_k = sum_k cos psi_k = 0 removes the m_b e Omega terms for N >= 2):
//   blade k: I_b zeta_k'' + C_zeta zeta_k' + K_zeta zeta_k + e S_b Omega^2 sin zeta_k
//            + S_b (x'' sin a_k - y'' cos a_k) = 0,
//   x:  (M_x + N m_b) x'' + C_x x' + K_x x + S_b sum_k [zeta_k'' sin a_k - (Omega - zeta_k')^2
//            cos a_k] = 0      (the bracket is d^2/dt^2 cos a_k: Newton for the mass centre),
//   y:  (M_y + N m_b) y'' + C_y y' + K_y y - S_b sum_k [zeta_k'' cos a_k + (Omega - zeta_k')^2
//            sin a_k] = 0.
// Linearised about zeta_k = 0, x = y = 0 (sin a_k ~ sin psi_k - zeta_k cos psi_k, etc.):
//   I_b zeta_k'' + C_zeta zeta_k' + (K_zeta + e S_b Omega^2) zeta_k
//            + S_b (x'' sin psi_k - y'' cos psi_k) = 0,
//   (M_x + N m_b) x'' + C_x x' + K_x x + S_b d^2/dt^2 [sum_k zeta_k sin psi_k] = 0,
//   (M_y + N m_b) y'' + C_y y' + K_y y - S_b d^2/dt^2 [sum_k zeta_k cos psi_k] = 0.
// (Newton-Euler gives the same blade equation: moments about the moving hinge,
// -I_b zeta'' + S_b u_a x a_hinge = K_zeta zeta + C_zeta zeta', a_hinge = (x'', y'') - e Omega^2
// u_psi; the hub equations are Newton's law for the mass centre. The unit test integrates the
// nonlinear equations above in time against the MBC model below.)
// Isolated blade (hub fixed): rotating lag frequency nu Omega with
//   nu^2 = K_zeta / (I_b Omega^2) + e S_b / I_b      (uniform rod: e S_b / I_b = 3 e / (2 L)).
//
// Multiblade coordinates: zeta_k = zeta_0 + sum_n (zeta_nc cos n psi_k + zeta_ns sin n psi_k)
// [+ zeta_d (-1)^k for even N]. For N >= 3, sum_k zeta_k cos psi_k = (N/2) zeta_1c and
// sum_k zeta_k sin psi_k = (N/2) zeta_1s exactly, so only the cyclic pair enters the hub
// equations. Projecting the blade equations with (2/N) sum_k cos psi_k and (2/N) sum_k sin psi_k
// (sum_k cos psi_k sin psi_k = 0, (2/N) sum_k cos^2 psi_k = 1 for N >= 3) and multiplying them by
// N/2 (to make the mass matrix symmetric), with K_z = K_zeta + e S_b Omega^2 and
// q = (x, y, zeta_1c, zeta_1s):
//
//   M = [ M_x+N m_b      0          0        N S_b/2 ]
//       [    0        M_y+N m_b  -N S_b/2       0    ]
//       [    0        -N S_b/2   N I_b/2        0    ]
//       [ N S_b/2        0          0        N I_b/2 ]
//
//   C = [ C_x   0        0                 0          ]
//       [  0   C_y       0                 0          ]
//       [  0    0   N C_zeta/2      N I_b Omega       ]
//       [  0    0  -N I_b Omega     N C_zeta/2        ]
//
//   K = [ K_x   0               0                           0                  ]
//       [  0   K_y              0                           0                  ]
//       [  0    0   N (K_z - I_b Omega^2)/2         N C_zeta Omega/2           ]
//       [  0    0        -N C_zeta Omega/2      N (K_z - I_b Omega^2)/2        ]
//
// M q'' + C q' + K q = 0 has constant coefficients. The skew part of C is the Coriolis
// (gyroscopic) coupling, the skew part of K the lag damper seen from the fixed frame. The
// collective zeta_0, the differential zeta_d (even N) and the cyclic pairs n >= 2 (N > 4) each
// obey decoupled blade-only equations (sum_k cos n psi_k cos psi_k = 0 for them) and are left
// out. The hub enters only through fixed-frame terms, so the transform stays EXACT and the
// system time-invariant with an anisotropic hub (K_x != K_y, C_x != C_y, M_x != M_y) as long as
// the blades are identical; only dissimilar blades or flight make the MBC system periodic.
//
// Hub clamped (x = y = 0): with z = zeta_1c + i zeta_1s = w e^{i Omega t} the pair reduces to
// I_b w'' + C_zeta w' + K_z w = 0, so the fixed-frame cyclic lag roots are lambda = s + i Omega
// and their conjugates, with I_b s^2 + C_zeta s + K_z = 0. Undamped: s = +-i nu Omega, i.e.
// lambda = +-i Omega (1 + nu) (advancing lag) and +-i Omega (1 - nu) (regressing lag; for
// nu < 1 it whirls with the rotor at Omega (1 - nu), the mode that meets the hub modes).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ground_resonance_reference {

struct Params {
  int blades = 0;            // N >= 3, identical blades
  double blade_mass = 0;     // m_b [kg], each blade
  double blade_length = 0;   // L [m], hinge to tip (uniform rod; unused if S_b, I_b given)
  double hinge_offset = 0;   // e [m], lag hinge from the shaft
  double lag_spring = 0;     // K_zeta [N m/rad]
  double lag_damper = 0;     // C_zeta [N m s/rad]
  double hub_mass = 0;       // M_x [kg], hub/airframe WITHOUT the blades (also M_y by default)
  double kx = 0, ky = 0;     // K_x, K_y [N/m]
  double cx = 0, cy = 0;     // C_x, C_y [N s/m]
  double hub_mass_y = -1;    // M_y [kg] if >= 0, else M_y = hub_mass (blades excluded)
  double first_moment = 0;   // S_b [kg m] about the lag hinge if > 0, else m_b L / 2
  double second_moment = 0;  // I_b [kg m^2] about the lag hinge if > 0, else m_b L^2 / 3
};

struct Matrices {
  Eigen::Matrix4d M, C, K;  // q = (x [m], y [m], zeta_1c [rad], zeta_1s [rad])
};

struct Blade {
  double S = 0;  // first moment about the hinge [kg m]
  double I = 0;  // second moment about the hinge [kg m^2]
};

inline void validate(const Params& p) {
  const bool rod = p.first_moment <= 0 || p.second_moment <= 0;
  if (p.blades < 3) throw std::invalid_argument("ground resonance reference: blades must be >= 3");
  if (!(p.blade_mass > 0) || !(p.hinge_offset >= 0) || !(p.hub_mass > 0) || !(p.kx >= 0) ||
      !(p.ky >= 0) || !(p.cx >= 0) || !(p.cy >= 0) || !(p.lag_spring >= 0) ||
      !(p.lag_damper >= 0) || (rod && !(p.blade_length > 0)) ||
      (p.first_moment > 0) != (p.second_moment > 0)) {
    throw std::invalid_argument("ground resonance reference: invalid parameters");
  }
}

// S_b, I_b about the lag hinge: the given values, or those of the uniform rod.
inline Blade blade_moments(const Params& p) {
  validate(p);
  if (p.first_moment > 0) return {p.first_moment, p.second_moment};
  const double L = p.blade_length;
  return {p.blade_mass * L / 2, p.blade_mass * L * L / 3};
}

inline double hub_mass_y(const Params& p) { return p.hub_mass_y >= 0 ? p.hub_mass_y : p.hub_mass; }

// Rotating lag natural frequency of an isolated blade (hub fixed) [rad/s]:
// sqrt(K_zeta / I_b + e S_b Omega^2 / I_b). Defined at Omega = 0 too.
inline double rotating_lag_frequency(const Params& p, double omega) {
  const Blade b = blade_moments(p);
  return std::sqrt((p.lag_spring + p.hinge_offset * b.S * omega * omega) / b.I);
}

// nu = rotating lag frequency / Omega [per rev], Omega != 0.
inline double lag_frequency_ratio(const Params& p, double omega) {
  return rotating_lag_frequency(p, omega) / std::abs(omega);
}

// The fixed-frame 4-dof matrices above.
inline Matrices fixed_frame_matrices(const Params& p, double omega) {
  const Blade b = blade_moments(p);
  const double n2 = p.blades / 2.0;
  const double kz = p.lag_spring + p.hinge_offset * b.S * omega * omega;
  const double nmb = p.blades * p.blade_mass;
  Matrices m;
  m.M.setZero();
  m.C.setZero();
  m.K.setZero();
  m.M(0, 0) = p.hub_mass + nmb;
  m.M(1, 1) = hub_mass_y(p) + nmb;
  m.M(2, 2) = m.M(3, 3) = n2 * b.I;
  m.M(0, 3) = m.M(3, 0) = n2 * b.S;
  m.M(1, 2) = m.M(2, 1) = -n2 * b.S;
  m.C(0, 0) = p.cx;
  m.C(1, 1) = p.cy;
  m.C(2, 2) = m.C(3, 3) = n2 * p.lag_damper;
  m.C(2, 3) = 2 * n2 * b.I * omega;
  m.C(3, 2) = -m.C(2, 3);
  m.K(0, 0) = p.kx;
  m.K(1, 1) = p.ky;
  m.K(2, 2) = m.K(3, 3) = n2 * (kz - b.I * omega * omega);
  m.K(2, 3) = n2 * p.lag_damper * omega;
  m.K(3, 2) = -m.K(2, 3);
  return m;
}

// Sorted by imaginary part, then real part (ascending).
inline void sort_roots(std::vector<std::complex<double>>& r) {
  std::sort(r.begin(), r.end(), [](const std::complex<double>& a, const std::complex<double>& b) {
    return a.imag() != b.imag() ? a.imag() < b.imag() : a.real() < b.real();
  });
}

// The 2n roots of det(M lambda^2 + C lambda + K) = 0 (M invertible), sorted, from the first-order
// form with time scaled by a reference frequency w (state (q, q'/w)) so that the blocks of the
// state matrix are of similar size.
inline std::vector<std::complex<double>> quadratic_eigenvalues(const Eigen::MatrixXd& M,
                                                               const Eigen::MatrixXd& C,
                                                               const Eigen::MatrixXd& K) {
  const Eigen::Index n = M.rows();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  const Eigen::MatrixXd mk = lu.solve(K);
  const Eigen::MatrixXd mc = lu.solve(C);
  double w = std::sqrt(mk.cwiseAbs().rowwise().sum().maxCoeff());
  w = std::max(w, mc.cwiseAbs().rowwise().sum().maxCoeff());
  if (!(w > 0)) w = 1;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -mk / (w * w);
  a.bottomRightCorner(n, n) = -mc / w;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  if (es.info() != Eigen::Success) {
    throw std::runtime_error("ground resonance reference: eigenvalue solver failed");
  }
  std::vector<std::complex<double>> r(static_cast<size_t>(2 * n));
  for (Eigen::Index i = 0; i < 2 * n; ++i) r[static_cast<size_t>(i)] = w * es.eigenvalues()(i);
  sort_roots(r);
  return r;
}

// The 8 roots [1/s] of the coupled 4-dof system, sorted.
inline std::vector<std::complex<double>> eigenvalues(const Params& p, double omega) {
  const Matrices m = fixed_frame_matrices(p, omega);
  return quadratic_eigenvalues(m.M, m.C, m.K);
}

// Hub clamped (x = y = 0): the 4 roots of the cyclic lag pair alone, numerically (the lower
// 2x2 blocks) ...
inline std::vector<std::complex<double>> clamped_hub_eigenvalues(const Params& p, double omega) {
  const Matrices m = fixed_frame_matrices(p, omega);
  return quadratic_eigenvalues(m.M.bottomRightCorner<2, 2>(), m.C.bottomRightCorner<2, 2>(),
                               m.K.bottomRightCorner<2, 2>());
}

// ... and in closed form: s + i Omega and conj(s) - i Omega for both roots s of
// I_b s^2 + C_zeta s + K_z = 0 (undamped: +-i Omega (1 +- nu)), sorted.
inline std::vector<std::complex<double>> clamped_hub_closed_form(const Params& p, double omega) {
  const Blade b = blade_moments(p);
  const double kz = p.lag_spring + p.hinge_offset * b.S * omega * omega;
  const std::complex<double> disc =
      std::sqrt(std::complex<double>(p.lag_damper * p.lag_damper - 4 * b.I * kz, 0.0));
  const std::complex<double> iw(0.0, omega);
  std::vector<std::complex<double>> r;
  for (const std::complex<double> s :
       {(-p.lag_damper + disc) / (2 * b.I), (-p.lag_damper - disc) / (2 * b.I)}) {
    r.push_back(s + iw);
    r.push_back(std::conj(s + iw));
  }
  sort_roots(r);
  return r;
}

// Largest real part of the 8 roots (> 0: ground resonance, growth rate [1/s]).
inline double max_real_part(const Params& p, double omega) {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& l : eigenvalues(p, omega)) m = std::max(m, l.real());
  return m;
}

// Unstable if the largest real part exceeds 1e-9 of the spectral radius: the undamped system is
// conservative (gyroscopic) and its stable roots are imaginary, computed with real parts of
// rounding size (~1e-14 of the radius). Near an undamped band edge the real part grows like
// sqrt(distance), so the threshold moves the edge by ~(1e-9)^2 relative: nothing.
inline bool is_unstable(const Params& p, double omega) {
  double radius = 0, re = -std::numeric_limits<double>::infinity();
  for (const auto& l : eigenvalues(p, omega)) {
    radius = std::max(radius, std::abs(l));
    re = std::max(re, l.real());
  }
  return re > 1e-9 * radius;
}

// All unstable rotor-speed bands in [omega_lo, omega_hi]: scan at scan_points equally spaced
// speeds, then bisect each stable/unstable change to a bracket narrower than tol and return
// the bracket's midpoint. A band open at an end of the range is reported with that end.
inline std::vector<std::pair<double, double>> unstable_bands(const Params& p, double omega_lo,
                                                             double omega_hi, double tol,
                                                             int scan_points = 400) {
  if (!(omega_hi > omega_lo) || !(tol > 0) || scan_points < 2) {
    throw std::invalid_argument("ground resonance reference: invalid scan");
  }
  auto edge = [&](double stable, double unstable) {
    while (std::abs(unstable - stable) > tol) {
      const double mid = 0.5 * (stable + unstable);
      (is_unstable(p, mid) ? unstable : stable) = mid;
    }
    return 0.5 * (stable + unstable);
  };
  std::vector<std::pair<double, double>> bands;
  const double h = (omega_hi - omega_lo) / (scan_points - 1);
  double prev_w = omega_lo, start = omega_lo;
  bool prev = is_unstable(p, omega_lo);
  for (int i = 1; i < scan_points; ++i) {
    const double w = i == scan_points - 1 ? omega_hi : omega_lo + i * h;
    const bool now = is_unstable(p, w);
    if (now && !prev) start = edge(prev_w, w);
    if (!now && prev) bands.emplace_back(start, edge(w, prev_w));
    prev = now;
    prev_w = w;
  }
  if (prev) bands.emplace_back(start, omega_hi);
  return bands;
}

// The isotropic rotor of the rotor issue: 4 blades of 50 kg, uniform rods of 5 m from lag
// hinges at 0.3 m, hub 1800 kg on 3.2e5 N/m; damped: hub 2530 N s/m, lag 1000 N m s/rad.
inline Params issue_isotropic_rotor(bool damped) {
  Params p;
  p.blades = 4;
  p.blade_mass = 50.0;
  p.blade_length = 5.0;
  p.hinge_offset = 0.3;
  p.hub_mass = 1800.0;
  p.kx = p.ky = 3.2e5;
  if (damped) {
    p.cx = p.cy = 2530.0;
    p.lag_damper = 1000.0;
  }
  return p;
}

// The first unstable band in [omega_lo, omega_hi] (see unstable_bands), {NaN, NaN} if none.
inline std::pair<double, double> unstable_band(const Params& p, double omega_lo, double omega_hi,
                                               double tol) {
  const auto bands = unstable_bands(p, omega_lo, omega_hi, tol);
  if (bands.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  return bands.front();
}

}  // namespace ground_resonance_reference
