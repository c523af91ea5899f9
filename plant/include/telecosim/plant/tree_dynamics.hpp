#pragma once
/// @file
/// Joint-space dynamics of a kinematic tree, M(q) udot + b(q, u) = f, with
/// spatial algebra (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2-6):
/// the composite-rigid-body algorithm for the mass matrix M and the recursive
/// Newton-Euler algorithm for the bias b (Coriolis, centrifugal, gravity).
/// No Simbody inside: MultibodyModel::tree() builds the description from the
/// Simbody system, which stays the model builder and the reference this is
/// tested against (tests/plant/tree_dynamics_test.cpp). It is the twin's hot
/// path: Simbody's realisations cost 15 us per physics step, this 1-2 us.
///
/// Conventions (Simbody's): each body's frame is its mobilizer's outboard
/// frame M; the mobilizer moves M relative to the inboard frame F, fixed on
/// the parent (or ground). Spatial vectors are [angular; linear], expressed
/// in the body's frame, about its origin. Velocities u = qdot for the three
/// kinds used (Simbody's Pin, Slider and Universal).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace telecosim::plant {

enum class MobilizerKind {
  kPin,       ///< rotation q about F's z (= M's z)
  kSlider,    ///< translation q along F's x (= M's x)
  kUniversal  ///< rotation q0 about F's x, then q1 about the new y
};

/// One moving body of the tree, with every body welded to it merged in.
struct TreeBody {
  int parent = -1;  ///< index of the parent body, -1 = ground; parents come first
  MobilizerKind kind = MobilizerKind::kPin;
  int first_mobility = 0;  ///< index of its first q (and u)
  /// The inboard frame F in the parent body's frame (in ground for -1).
  Eigen::Isometry3d X_PF = Eigen::Isometry3d::Identity();
  double mass_kg = 0;
  Eigen::Vector3d p_BoBcm_B = Eigen::Vector3d::Zero();  ///< centre of mass
  Eigen::Matrix3d I_Bcm_B = Eigen::Matrix3d::Zero();    ///< inertia about it
  /// Where the builder's own body frame sits in M (for reporting poses).
  Eigen::Isometry3d X_MB = Eigen::Isometry3d::Identity();
};

class TreeDynamics {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  /// Joint-space matrices have a fixed capacity, so that no step allocates
  /// whatever set of mobilities is locked.
  static constexpr int kMaxMobilities = 16;
  using Matrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMobilities, kMaxMobilities>;
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMobilities, 1>;

  /// @param gravity_G gravity in ground [m/s^2].
  /// @throws std::invalid_argument if a parent does not come before its
  ///         child, the mobilities do not tile [0, n) or there are more
  ///         than kMaxMobilities.
  TreeDynamics(std::vector<TreeBody> bodies, const Eigen::Vector3d& gravity_G);

  [[nodiscard]] int mobilities() const { return n_; }
  [[nodiscard]] const std::vector<TreeBody>& bodies() const { return bodies_; }

  /// Kinematics, mass matrix and bias at (q, u); no allocation.
  void update(const Vector& q, const Vector& u) {
    update_bias(q, u);
    update_mass_matrix();
  }
  /// Kinematics and bias only (RNEA, O(n)): the mass matrix stays what the
  /// last update_mass_matrix() made of an earlier configuration.
  void update_bias(const Vector& q, const Vector& u);
  /// The bodies' transforms alone, for pose_in_ground().
  void update_kinematics(const Vector& q);
  /// Body k's M frame in ground, at the last update's configuration.
  [[nodiscard]] Eigen::Isometry3d pose_in_ground(std::size_t k) const;
  /// The mass matrix (CRBA) at the configuration of the last update_bias().
  void update_mass_matrix();
  [[nodiscard]] const Matrix& mass_matrix() const { return M_; }
  /// b such that M udot + b = f (f the applied mobility forces).
  [[nodiscard]] const Vector& bias() const { return b_; }

  /// Accelerations for the applied mobility forces f with the mobilities
  /// marked in `locked` held (udot = 0 there), after update(). The lock
  /// forces (what each lock applies, 0 on free mobilities) go to
  /// `lock_force`. The factorisation of the free block is reused until the
  /// mass matrix or the lock set changes. No allocation.
  void accelerations(const Vector& f, const std::vector<bool>& locked, Vector& udot,
                     Vector& lock_force);

  /// Inertia seen along the mobility direction e (1 / e^T M_ff^-1 e over the
  /// free mobilities), after accelerations() with the same lock set; e must
  /// be zero on the locked ones. Infinite if nothing free lies along e.
  [[nodiscard]] double effective_inertia(const Vector& e) const;

  /// A rigid body's inertia about a frame's origin, in its axes: mass m,
  /// first moment h = m c, second moment I (about the origin).
  struct Inertia {
    double m = 0;
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  };
  /// Parent -> body: E rotates parent coordinates into the body's, p is the
  /// body's origin in the parent's coordinates.
  struct Transform {
    Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
  };

 private:
  int dofs(std::size_t k) const { return bodies_[k].kind == MobilizerKind::kUniversal ? 2 : 1; }

  std::vector<TreeBody> bodies_;
  Eigen::Vector3d g_G_;
  int n_ = 0;
  // Per body: inertia (constant) and composite inertia, the transform from
  // the parent, the motion subspace (columns beyond dofs() unused), velocity,
  // bias acceleration and force.
  std::vector<Inertia> inertia_, composite_;
  std::vector<Transform> X_;
  std::vector<Eigen::Matrix<double, 6, 2>> S_;
  std::vector<Vector6> v_, a_, f_;
  Matrix M_;
  Vector b_;
  // The reduced system of the free mobilities, kept for effective_inertia.
  std::vector<int> free_;
  std::vector<bool> factored_locks_;
  bool factored_ = false;
  Matrix M_free_;
  Vector rhs_free_;
  Eigen::LLT<Matrix> llt_;
};

}  // namespace telecosim::plant
