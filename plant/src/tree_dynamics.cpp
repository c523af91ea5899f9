#include "telecosim/plant/tree_dynamics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace telecosim::plant {
namespace {

using Vector6 = TreeDynamics::Vector6;
using Inertia = TreeDynamics::Inertia;
using Transform = TreeDynamics::Transform;
using Eigen::Matrix3d;
using Eigen::Vector3d;

/// Motion vector to the body: [w; v] -> [E w; E (v - p x w)].
Vector6 to_body(const Transform& X, const Vector6& m) {
  Vector6 r;
  const Vector3d w = m.head<3>();
  r.head<3>() = X.E * w;
  r.tail<3>() = X.E * (m.tail<3>() - X.p.cross(w));
  return r;
}

/// Force vector to the parent: [n; f] -> [E^T n + p x E^T f; E^T f].
Vector6 to_parent(const Transform& X, const Vector6& f) {
  Vector6 r;
  r.tail<3>() = X.E.transpose() * f.tail<3>();
  r.head<3>() = X.E.transpose() * f.head<3>() + X.p.cross(r.tail<3>());
  return r;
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

/// Momentum of a motion: [I w + h x v; m v - h x w].
Vector6 times(const Inertia& I, const Vector6& m) {
  Vector6 r;
  r.head<3>() = I.I * m.head<3>() + I.h.cross(m.tail<3>());
  r.tail<3>() = I.m * m.tail<3>() - I.h.cross(m.head<3>());
  return r;
}

/// A body's inertia in its parent's frame, added to `sum`: rotate, then
/// move the origin by -p (I' = I + m (|p|^2 1 - p p^T) + 2 (p.h) 1 - h p^T - p h^T).
void add_to_parent(const Transform& X, const Inertia& child, Inertia& sum) {
  const Vector3d h = X.E.transpose() * child.h;
  const Matrix3d I = X.E.transpose() * child.I * X.E;
  const Vector3d& p = X.p;
  sum.m += child.m;
  sum.h += h + child.m * p;
  sum.I += I + (child.m * p.squaredNorm() + 2 * p.dot(h)) * Matrix3d::Identity() -
           child.m * p * p.transpose() - h * p.transpose() - p * h.transpose();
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
    Inertia I;
    I.m = b.mass_kg;
    I.h = b.mass_kg * b.p_BoBcm_B;
    const Vector3d& c = b.p_BoBcm_B;
    I.I = b.I_Bcm_B + b.mass_kg * (c.squaredNorm() * Matrix3d::Identity() - c * c.transpose());
    inertia_.push_back(I);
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
  factored_locks_.reserve(static_cast<std::size_t>(n_));
  // A default LLT leaves its status unset, and copying or moving the
  // dynamics would read it (UBSan): give it one.
  llt_.compute(Matrix::Identity(n_, n_));
}

void TreeDynamics::update_kinematics(const Vector& q) {
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const TreeBody& body = bodies_[k];
    const int i = body.first_mobility;
    Transform& X = X_[k];
    // E = R_FM^T R_PF^T: the rows of R_FM^T combine those of R_PF^T.
    const Matrix3d& R_PF = body.X_PF.linear();
    switch (body.kind) {
      case MobilizerKind::kPin: {
        const double c = std::cos(q[i]), s = std::sin(q[i]);
        X.E.row(0) = c * R_PF.col(0).transpose() + s * R_PF.col(1).transpose();
        X.E.row(1) = -s * R_PF.col(0).transpose() + c * R_PF.col(1).transpose();
        X.E.row(2) = R_PF.col(2).transpose();
        X.p = body.X_PF.translation();
        break;
      }
      case MobilizerKind::kSlider:
        X.E = R_PF.transpose();
        X.p = body.X_PF.translation() + q[i] * R_PF.col(0);
        break;
      case MobilizerKind::kUniversal: {
        // R_FM = Rx(q0) Ry(q1); in M the first rate turns about (c1, 0, s1).
        const double c0 = std::cos(q[i]), s0 = std::sin(q[i]);
        const double c1 = std::cos(q[i + 1]), s1 = std::sin(q[i + 1]);
        Matrix3d R_FM;
        R_FM << c1, 0, s1, s0 * s1, c0, -s0 * c1, -c0 * s1, s0, c0 * c1;
        S_[k](0, 0) = c1;
        S_[k](2, 0) = s1;
        X.E.noalias() = R_FM.transpose() * R_PF.transpose();
        X.p = body.X_PF.translation();
        break;
      }
    }
  }
}

Eigen::Isometry3d TreeDynamics::pose_in_ground(std::size_t k) const {
  Eigen::Isometry3d X_GK = Eigen::Isometry3d::Identity();
  for (int j = static_cast<int>(k); j >= 0; j = bodies_[static_cast<std::size_t>(j)].parent) {
    const Transform& X = X_[static_cast<std::size_t>(j)];
    Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
    X_PJ.linear() = X.E.transpose();
    X_PJ.translation() = X.p;
    X_GK = X_PJ * X_GK;
  }
  return X_GK;
}

void TreeDynamics::update_bias(const Vector& q, const Vector& u) {
  update_kinematics(q);
  const std::size_t count = bodies_.size();
  // Outward: velocities, velocity-product accelerations plus gravity (the
  // ground accelerates upwards at -g), body forces.
  for (std::size_t k = 0; k < count; ++k) {
    const TreeBody& body = bodies_[k];
    const int i = body.first_mobility;
    const Transform& X = X_[k];
    Vector6 vJ = S_[k].col(0) * u[i], cJ = Vector6::Zero();
    if (body.kind == MobilizerKind::kUniversal) {
      vJ += S_[k].col(1) * u[i + 1];
      // d/dt of the first column (c1, 0, s1) times its rate.
      cJ.head<3>() << -S_[k](2, 0) * u[i + 1] * u[i], 0, S_[k](0, 0) * u[i + 1] * u[i];
    }
    if (body.parent < 0) {
      Vector6 a0;
      a0 << 0, 0, 0, -g_G_;
      v_[k] = vJ;
      a_[k] = to_body(X, a0) + cJ;
    } else {
      const auto p = static_cast<std::size_t>(body.parent);
      v_[k] = to_body(X, v_[p]) + vJ;
      a_[k] = to_body(X, a_[p]) + cJ + cross_motion(v_[k], vJ);
    }
    if (inertia_[k].m > 0) {
      f_[k] = times(inertia_[k], a_[k]) + cross_force(v_[k], times(inertia_[k], v_[k]));
    } else {
      f_[k].setZero();  // massless (the cable's swing frame)
    }
  }
  // Inward: bias forces.
  for (std::size_t k = count; k-- > 0;) {
    const TreeBody& body = bodies_[k];
    const int d = dofs(k);
    for (int c = 0; c < d; ++c) b_[body.first_mobility + c] = S_[k].col(c).dot(f_[k]);
    if (body.parent >= 0) f_[static_cast<std::size_t>(body.parent)] += to_parent(X_[k], f_[k]);
  }
}

void TreeDynamics::update_mass_matrix() {
  const std::size_t count = bodies_.size();
  for (std::size_t k = 0; k < count; ++k) composite_[k] = inertia_[k];
  for (std::size_t k = count; k-- > 0;) {
    const int p = bodies_[k].parent;
    if (p >= 0) add_to_parent(X_[k], composite_[k], composite_[static_cast<std::size_t>(p)]);
  }
  // Column by column along each body's path to the ground.
  factored_ = false;
  for (std::size_t k = 0; k < count; ++k) {
    const int d = dofs(k);
    const int i = bodies_[k].first_mobility;
    for (int c = 0; c < d; ++c) {
      Vector6 F = times(composite_[k], S_[k].col(c));
      for (int r = 0; r < d; ++r) M_(i + r, i + c) = S_[k].col(r).dot(F);
      std::size_t j = k;
      while (bodies_[j].parent >= 0) {
        F = to_parent(X_[j], F);
        j = static_cast<std::size_t>(bodies_[j].parent);
        const int ij = bodies_[j].first_mobility;
        for (int r = 0; r < dofs(j); ++r) {
          M_(ij + r, i + c) = M_(i + c, ij + r) = S_[j].col(r).dot(F);
        }
      }
    }
  }
}

void TreeDynamics::accelerations(const Vector& f, const std::vector<bool>& locked, Vector& udot,
                                 Vector& lock_force) {
  if (!factored_ || locked != factored_locks_) {
    free_.clear();
    for (int i = 0; i < n_; ++i) {
      if (!locked[static_cast<std::size_t>(i)]) free_.push_back(i);
    }
    const auto nf = static_cast<int>(free_.size());
    M_free_.resize(nf, nf);
    for (int r = 0; r < nf; ++r) {
      for (int c = 0; c < nf; ++c) M_free_(r, c) = M_(free_[r], free_[c]);
    }
    if (nf > 0) llt_.compute(M_free_);
    factored_locks_ = locked;
    factored_ = true;
  }
  const auto nf = static_cast<int>(free_.size());
  rhs_free_.resize(nf);
  for (int r = 0; r < nf; ++r) rhs_free_[r] = f[free_[r]] - b_[free_[r]];
  udot.setZero(n_);
  if (nf > 0) {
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
  // Nothing free along e: it moves nothing, an infinite inertia.
  if (free_.empty() || e_free.isZero()) return std::numeric_limits<double>::infinity();
  return 1.0 / e_free.dot(llt_.solve(e_free));
}

}  // namespace telecosim::plant
