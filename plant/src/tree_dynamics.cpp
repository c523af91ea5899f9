#include "telecosim/plant/tree_dynamics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace telecosim::plant {
namespace {

using Vector6 = TreeDynamics::Vector6;
using Matrix6 = TreeDynamics::Matrix6;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// Motion transform to a child frame C from its parent P: R_PC the child's
/// orientation, p_PC its origin, in P. [w; v]_C = [E w; E (v - p x w)], E = R_PC^T.
Matrix6 motion_transform(const Eigen::Matrix3d& R_PC, const Eigen::Vector3d& p_PC) {
  const Eigen::Matrix3d E = R_PC.transpose();
  Matrix6 X;
  X.topLeftCorner<3, 3>() = E;
  X.topRightCorner<3, 3>().setZero();
  X.bottomLeftCorner<3, 3>() = -E * skew(p_PC);
  X.bottomRightCorner<3, 3>() = E;
  return X;
}

/// v x m (motion cross product) and v x* f (force cross product).
Vector6 cross_motion(const Vector6& v, const Vector6& m) {
  Vector6 r;
  r.head<3>() = v.head<3>().cross(m.head<3>());
  r.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return r;
}
Vector6 cross_force(const Vector6& v, const Vector6& f) {
  Vector6 r;
  r.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  r.tail<3>() = v.head<3>().cross(f.tail<3>());
  return r;
}

/// Spatial inertia about the body origin: [I_c - m c~ c~, m c~; -m c~, m 1].
Matrix6 spatial_inertia(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_c) {
  const Eigen::Matrix3d C = skew(c);
  Matrix6 I;
  I.topLeftCorner<3, 3>() = I_c - m * C * C;
  I.topRightCorner<3, 3>() = m * C;
  I.bottomLeftCorner<3, 3>() = -m * C;
  I.bottomRightCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  return I;
}

}  // namespace

TreeDynamics::TreeDynamics(std::vector<TreeBody> bodies, const Eigen::Vector3d& gravity_G)
    : bodies_(std::move(bodies)), g_G_(gravity_G) {
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const TreeBody& b = bodies_[k];
    if (b.parent >= static_cast<int>(k)) {
      throw std::invalid_argument("tree body " + std::to_string(k) + " comes before its parent");
    }
    if (b.first_mobility != n_) {
      throw std::invalid_argument("tree body " + std::to_string(k) +
                                  "'s mobilities do not follow its predecessor's");
    }
    n_ += dofs(k);
    inertia_.push_back(spatial_inertia(b.mass_kg, b.p_BoBcm_B, b.I_Bcm_B));
    Eigen::Matrix<double, 6, 2> S = Eigen::Matrix<double, 6, 2>::Zero();
    switch (b.kind) {
      case MobilizerKind::kPin:
        S(2, 0) = 1;
        break;
      case MobilizerKind::kSlider:
        S(3, 0) = 1;
        break;
      case MobilizerKind::kUniversal:
        S(1, 1) = 1;
        break;  // column 0 depends on q
    }
    S_.push_back(S);
  }
  if (n_ > kMaxMobilities) {
    throw std::invalid_argument("the tree has " + std::to_string(n_) +
                                " mobilities; the fast dynamics supports up to " +
                                std::to_string(kMaxMobilities));
  }
  X_.resize(bodies_.size());
  composite_.resize(bodies_.size());
  v_.resize(bodies_.size());
  a_.resize(bodies_.size());
  f_.resize(bodies_.size());
  M_.setZero(n_, n_);
  b_.setZero(n_);
  free_.reserve(static_cast<std::size_t>(n_));
}

void TreeDynamics::update(const Vector& q, const Vector& u) {
  const std::size_t count = bodies_.size();
  // Outward: transforms, velocities, velocity-product accelerations plus
  // gravity (the ground accelerates upwards at -g), body forces.
  for (std::size_t k = 0; k < count; ++k) {
    const TreeBody& body = bodies_[k];
    const int i = body.first_mobility;
    Eigen::Matrix3d R_FM = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p_FM = Eigen::Vector3d::Zero();
    Vector6 vJ = Vector6::Zero(), cJ = Vector6::Zero();
    switch (body.kind) {
      case MobilizerKind::kPin: {
        const double c = std::cos(q[i]), s = std::sin(q[i]);
        R_FM << c, -s, 0, s, c, 0, 0, 0, 1;
        vJ(2) = u[i];
        break;
      }
      case MobilizerKind::kSlider:
        p_FM.x() = q[i];
        vJ(3) = u[i];
        break;
      case MobilizerKind::kUniversal: {
        // R_FM = Rx(q0) Ry(q1); in M the rates turn about (c1, 0, s1) and y.
        const double c0 = std::cos(q[i]), s0 = std::sin(q[i]);
        const double c1 = std::cos(q[i + 1]), s1 = std::sin(q[i + 1]);
        Eigen::Matrix3d Rx, Ry;
        Rx << 1, 0, 0, 0, c0, -s0, 0, s0, c0;
        Ry << c1, 0, s1, 0, 1, 0, -s1, 0, c1;
        R_FM = Rx * Ry;
        S_[k](0, 0) = c1;
        S_[k](2, 0) = s1;
        vJ.head<3>() << c1 * u[i], u[i + 1], s1 * u[i];
        // d/dt of the first column times its rate.
        cJ.head<3>() << -s1 * u[i + 1] * u[i], 0, c1 * u[i + 1] * u[i];
        break;
      }
    }
    const Eigen::Matrix3d R_PC = body.X_PF.linear() * R_FM;
    const Eigen::Vector3d p_PC = body.X_PF.translation() + body.X_PF.linear() * p_FM;
    X_[k] = motion_transform(R_PC, p_PC);
    if (body.parent < 0) {
      Vector6 a0;
      a0 << 0, 0, 0, -g_G_;
      v_[k] = vJ;
      a_[k] = X_[k] * a0 + cJ;
    } else {
      const auto p = static_cast<std::size_t>(body.parent);
      v_[k] = X_[k] * v_[p] + vJ;
      a_[k] = X_[k] * a_[p] + cJ + cross_motion(v_[k], vJ);
    }
    f_[k] = inertia_[k] * a_[k] + cross_force(v_[k], inertia_[k] * v_[k]);
    composite_[k] = inertia_[k];
  }
  // Inward: bias forces and composite inertias.
  for (std::size_t k = count; k-- > 0;) {
    const TreeBody& body = bodies_[k];
    const int d = dofs(k);
    b_.segment(body.first_mobility, d) = S_[k].leftCols(d).transpose() * f_[k];
    if (body.parent >= 0) {
      const auto p = static_cast<std::size_t>(body.parent);
      f_[p] += X_[k].transpose() * f_[k];
      composite_[p] += X_[k].transpose() * composite_[k] * X_[k];
    }
  }
  // Mass matrix, block by block along each body's path to the ground.
  for (std::size_t k = 0; k < count; ++k) {
    const int d = dofs(k);
    const int i = bodies_[k].first_mobility;
    Eigen::Matrix<double, 6, 2> F = Eigen::Matrix<double, 6, 2>::Zero();
    F.leftCols(d) = composite_[k] * S_[k].leftCols(d);
    M_.block(i, i, d, d) = S_[k].leftCols(d).transpose() * F.leftCols(d);
    std::size_t j = k;
    while (bodies_[j].parent >= 0) {
      F.leftCols(d) = X_[j].transpose() * F.leftCols(d);
      j = static_cast<std::size_t>(bodies_[j].parent);
      const int dj = dofs(j);
      const int ij = bodies_[j].first_mobility;
      M_.block(ij, i, dj, d) = S_[j].leftCols(dj).transpose() * F.leftCols(d);
      M_.block(i, ij, d, dj) = M_.block(ij, i, dj, d).transpose();
    }
  }
}

void TreeDynamics::accelerations(const Vector& f, const std::vector<bool>& locked, Vector& udot,
                                 Vector& lock_force) {
  free_.clear();
  for (int i = 0; i < n_; ++i) {
    if (!locked[static_cast<std::size_t>(i)]) free_.push_back(i);
  }
  const auto nf = static_cast<int>(free_.size());
  M_free_.resize(nf, nf);
  rhs_free_.resize(nf);
  for (int r = 0; r < nf; ++r) {
    rhs_free_[r] = f[free_[r]] - b_[free_[r]];
    for (int c = 0; c < nf; ++c) M_free_(r, c) = M_(free_[r], free_[c]);
  }
  udot.setZero(n_);
  if (nf > 0) {
    llt_.compute(M_free_);
    llt_.solveInPlace(rhs_free_);
    for (int r = 0; r < nf; ++r) udot[free_[r]] = rhs_free_[r];
  }
  lock_force.setZero(n_);
  for (int i = 0; i < n_; ++i) {
    if (locked[static_cast<std::size_t>(i)]) lock_force[i] = M_.row(i).dot(udot) + b_[i] - f[i];
  }
}

double TreeDynamics::effective_inertia(const Vector& e) const {
  Vector e_free(static_cast<int>(free_.size()));
  for (std::size_t r = 0; r < free_.size(); ++r) e_free[static_cast<int>(r)] = e[free_[r]];
  return 1.0 / e_free.dot(llt_.solve(e_free));
}

}  // namespace telecosim::plant
