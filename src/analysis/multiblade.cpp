#include "analysis/multiblade.hpp"

#include "analysis/spurious_damping.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace colibri {

int MultibladeCoordinates::size() const {
  return static_cast<int>(fixed_dofs.size() + blade_dofs.size() * static_cast<size_t>(blades));
}

int MultibladeCoordinates::z_index(int j, int m) const {
  return static_cast<int>(fixed_dofs.size()) + j * blades + m;
}

void MultibladeCoordinates::transform(double psi, Eigen::MatrixXd& T, Eigen::MatrixXd& T1,
                                      Eigen::MatrixXd& T2) const {
  const int n = size();
  T = Eigen::MatrixXd::Zero(n, n);
  T1 = Eigen::MatrixXd::Zero(n, n);
  T2 = Eigen::MatrixXd::Zero(n, n);
  for (size_t i = 0; i < fixed_dofs.size(); ++i) T(fixed_dofs[i], static_cast<int>(i)) = 1.0;
  for (size_t j = 0; j < blade_dofs.size(); ++j) {
    for (int k = 0; k < blades; ++k) {
      const int row = blade_dofs[j][static_cast<size_t>(k)];
      const double psi_k = psi + 2.0 * M_PI * k / blades;
      for (int m = 0; m < blades; ++m) {
        const int col = z_index(static_cast<int>(j), m);
        const int h = harmonic[static_cast<size_t>(m)];
        if (h == 0) {
          T(row, col) = 1.0;
        } else if (h < 0) {
          T(row, col) = (k % 2 == 0) ? 1.0 : -1.0;
        } else {
          const double c = std::cos(h * psi_k), s = std::sin(h * psi_k);
          if (sine[static_cast<size_t>(m)]) {
            T(row, col) = s;
            T1(row, col) = h * c;
            T2(row, col) = -h * h * s;
          } else {
            T(row, col) = c;
            T1(row, col) = -h * s;
            T2(row, col) = -h * h * c;
          }
        }
      }
    }
  }
}

std::string MultibladeCoordinates::label(int z) const {
  const int nf = static_cast<int>(fixed_dofs.size());
  if (z < nf) return "fixed " + std::to_string(z);
  const int j = (z - nf) / blades, m = (z - nf) % blades;
  const int h = harmonic[static_cast<size_t>(m)];
  const std::string& kind = kinds[static_cast<size_t>(j)];
  if (h == 0) return kind + " collective";
  if (h < 0) return kind + " differential";
  return kind + " cyclic " + std::to_string(h) + (sine[static_cast<size_t>(m)] ? "s" : "c");
}

MultibladeCoordinates rigid_rotor_multiblade(const RotorModel& rotor) {
  const Model& model = rotor.model;
  if (!rotor.hub_coordinates.empty() && !rotor.hub_frame_fixed)
    throw std::logic_error("multiblade coordinates need the hub written in the fixed frame");
  MultibladeCoordinates mbc;
  mbc.blades = static_cast<int>(rotor.blades.size());
  std::vector<int> blade_dof;
  for (const BladeNodes& b : rotor.blades) {
    if (b.coordinate < 0)
      throw std::logic_error("multiblade coordinates are built for rigid-blade rotors only");
    blade_dof.push_back(model.scalar_dof(b.coordinate));
  }
  mbc.blade_dofs.push_back(blade_dof);
  const std::string& label = model.scalars()[static_cast<size_t>(rotor.blades[0].coordinate)].label;
  mbc.kinds.push_back(label.substr(label.rfind('.') + 1));
  for (int d = 0; d < model.dof_count(); ++d)
    if (std::find(blade_dof.begin(), blade_dof.end(), d) == blade_dof.end())
      mbc.fixed_dofs.push_back(d);
  // Collective, cosine/sine pairs, differential (even N).
  const int N = mbc.blades;
  mbc.harmonic.push_back(0);
  mbc.sine.push_back(false);
  for (int h = 1; 2 * h < N; ++h) {
    mbc.harmonic.push_back(h);
    mbc.sine.push_back(false);
    mbc.harmonic.push_back(h);
    mbc.sine.push_back(true);
  }
  if (N % 2 == 0 && N > 1) {
    mbc.harmonic.push_back(-1);
    mbc.sine.push_back(false);
  }
  return mbc;
}

LinearizedSystem to_multiblade(const MultibladeCoordinates& mbc, const LinearizedSystem& at_psi,
                               double omega, double psi) {
  Eigen::MatrixXd T, T1, T2;
  mbc.transform(psi, T, T1, T2);
  const Eigen::MatrixXd M(at_psi.M), G(at_psi.G), K(at_psi.K);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(T);
  LinearizedSystem z;
  z.M = lu.solve(M * T).sparseView();
  z.G = lu.solve(G * T + 2.0 * omega * M * T1).sparseView();
  z.K = lu.solve(K * T + omega * G * T1 + omega * omega * M * T2).sparseView();
  if (at_psi.K_spurious.nonZeros() > 0)
    z.K_spurious = lu.solve(Eigen::MatrixXd(at_psi.K_spurious) * T).sparseView();
  else
    z.K_spurious.resize(z.K.rows(), z.K.cols());
  return z;
}

namespace {

// Largest difference between the fixed-frame matrices at two azimuths, each row relative to
// the row's size at the first (K, Omega G, Omega^2 M).
double periodicity(const LinearizedSystem& a, const LinearizedSystem& b, double omega, int& row) {
  const double w = std::max(omega, 1.0);
  const Eigen::MatrixXd Ka(a.K), Ga(a.G), Ma(a.M), Kb(b.K), Gb(b.G), Mb(b.M);
  double worst = 0.0;
  row = -1;
  for (Eigen::Index i = 0; i < Ka.rows(); ++i) {
    const double size = std::max({Ka.row(i).cwiseAbs().maxCoeff(), w * Ga.row(i).cwiseAbs().maxCoeff(),
                                  w * w * Ma.row(i).cwiseAbs().maxCoeff(), 1e-300});
    const double d = std::max({(Ka.row(i) - Kb.row(i)).cwiseAbs().maxCoeff(),
                               w * (Ga.row(i) - Gb.row(i)).cwiseAbs().maxCoeff(),
                               w * w * (Ma.row(i) - Mb.row(i)).cwiseAbs().maxCoeff()}) /
                     size;
    if (d > worst) {
      worst = d;
      row = static_cast<int>(i);
    }
  }
  return worst;
}

void classify(const RotorModel& rotor, const MultibladeCoordinates& mbc,
              const LinearizedSystem& z, double omega, const Eigen::VectorXcd& q, Mode& mode) {
  const Model& model = rotor.model;
  // Kinetic-energy weights |z_i|^2 M_ii, grouped: the fixed dofs (the hub) together, each
  // blade coordinate's collective, differential and each cyclic pair.
  const int nf = static_cast<int>(mbc.fixed_dofs.size());
  double hub = 0.0;
  for (int i = 0; i < nf; ++i) hub += std::norm(q[i]) * std::abs(z.M.coeff(i, i));
  double best = hub;
  mode.label = "hub";
  if (nf > 0 && mbc.fixed_dofs[0] >= model.node_dof_count()) {
    const std::string& l =
        model.scalars()[static_cast<size_t>(mbc.fixed_dofs[0] - model.node_dof_count())].label;
    mode.label = l.substr(0, l.find('.'));
  }
  double blade_energy[4] = {0, 0, 0, 0};
  for (size_t j = 0; j < mbc.blade_dofs.size(); ++j) {
    for (int m = 0; m < mbc.blades; ++m) {
      const int h = mbc.harmonic[static_cast<size_t>(m)];
      if (h > 0 && mbc.sine[static_cast<size_t>(m)]) continue;  // with its cosine
      const int i = mbc.z_index(static_cast<int>(j), m);
      double e = std::norm(q[i]) * std::abs(z.M.coeff(i, i));
      if (h > 0) e += std::norm(q[i + 1]) * std::abs(z.M.coeff(i + 1, i + 1));
      blade_energy[mbc.kinds[j] == "flap" ? 0 : 1] += e;
      if (e <= best) continue;
      best = e;
      const std::string& kind = mbc.kinds[j];
      if (h == 0) {
        mode.label = kind + " collective";
      } else if (h < 0) {
        mode.label = kind + " differential";
      } else {
        // Whirl of the cyclic pair (q_c, q_s) in the fixed frame: counter-clockwise (with
        // the rotor) when Im(conj(q_c) q_s) < 0. The pattern moves ahead of the blades
        // (advancing) when it whirls with the rotor faster than h Omega; otherwise it
        // regresses.
        const bool with_rotor = std::imag(std::conj(q[i]) * q[i + 1]) < 0.0;
        const bool advancing = with_rotor && mode.imag > h * omega;
        mode.label = kind + (advancing ? " advancing" : " regressing") +
                     (h > 1 ? " " + std::to_string(h) : std::string());
      }
    }
  }
  const double total = hub + blade_energy[0] + blade_energy[1];
  if (total > 0.0) {
    mode.share[0] = blade_energy[0] / total;
    mode.share[1] = blade_energy[1] / total;
  }
}

}  // namespace

std::vector<Mode> multiblade_modes(const RotorModel& rotor, Assembler& assembler,
                                   const State& state, double omega, const EigenSpec& options) {
  const MultibladeCoordinates mbc = rigid_rotor_multiblade(rotor);
  State s = state;
  s.frame = hub_motion(s.flight, omega, 0.0);
  const LinearizedSystem z = to_multiblade(mbc, linearize(assembler, s), omega, 0.0);
  // A second azimuth, away from the blades' symmetry angles.
  const double psi = 0.37 + M_PI / mbc.blades;
  s.frame = hub_motion(s.flight, omega, psi);
  const LinearizedSystem z2 = to_multiblade(mbc, linearize(assembler, s), omega, psi);
  int row = -1;
  const double d = periodicity(z, z2, omega, row);
  if (d > 1e-8) {
    std::ostringstream os;
    os << "the rotor is periodic in multiblade coordinates (its fixed-frame equation '"
       << mbc.label(row) << "' changes by " << d
       << " relative between azimuths 0 and " << psi
       << " rad): the blades are not identical, or too few on a moving hub; an eigen analysis "
          "would be wrong here (it needs Floquet analysis)";
    throw std::runtime_error(os.str());
  }
  std::vector<EigenPair> pairs = eigen_pairs(z, options);
  spurious_real_parts(z, pairs);
  std::vector<Mode> modes;
  for (const EigenPair& pair : pairs) {
    Mode mode = mode_of(pair);
    classify(rotor, mbc, z, omega, pair.q, mode);
    modes.push_back(std::move(mode));
  }
  return modes;
}

}  // namespace colibri
