#include "telecosim/commissioning/identification.hpp"

#include <ceres/ceres.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

#include "telecosim/commissioning/exact_number.hpp"
#include "telecosim/contract/axis_contract.hpp"
#include "telecosim/fmu_import/instance.hpp"
#include "telecosim/master/trial_engine.hpp"

namespace telecosim::commissioning {

using controller::AxisKind;
using controller::kAxes;
using controller::kAxisCount;

namespace {

// The twin's joint.* outputs and the axis each belongs to (the three
// telescope stages sum to the extension): the axis contract's tables.
using fmu::axis_contract::kJointAxis;
using fmu::axis_contract::kJoints;

double position_error(std::size_t axis, double simulated, double logged) {
  return controller::axis_error(kAxes[axis].kind, simulated, logged);
}

fmi2ValueReference vr_of(const fmu_import::Fmu& fmu, const std::string& name) {
  const auto* v = fmu.description().find(name);
  if (v == nullptr) {
    throw std::runtime_error(fmu.description().model_name + " has no variable '" + name +
                             "': identify needs telehandler_twin.fmu");
  }
  return v->value_reference;
}

/// Rows at rest at the start of a log: before any axis is commanded or the
/// payload or an external effort changes (at least one).
std::size_t rows_at_rest(const MachineLog& log) {
  auto changes = [&](const std::vector<double>& v, std::size_t k) {
    return !v.empty() && v[k] != v[0];
  };
  std::size_t n = 1;
  for (; n < log.rows(); ++n) {
    bool moved = changes(log.payload_mass_kg, n);
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      moved =
          moved || (!log.cmd[a].empty() && log.cmd[a][n - 1] != 0.0) || changes(log.tau_ext[a], n);
    }
    if (moved) break;
  }
  return n;
}

/// Mean logged position over the first `n` rows, as q0 + the mean deviation
/// (exactly q0 when the readings agree): one reading's noise does not
/// become an offset of the whole replay.
double initial_position(const MachineLog& log, std::size_t a, std::size_t n) {
  const auto& q = log.q[a];
  double s = 0;
  for (std::size_t k = 0; k < n; ++k) s += position_error(a, q[k], q[0]);
  return q[0] + s / static_cast<double>(n);
}

double range_of(const std::vector<double>& q) {
  const auto [lo, hi] = std::minmax_element(q.begin(), q.end());
  return *hi - *lo;
}

}  // namespace

Replay replay_log(const std::shared_ptr<const fmu_import::Fmu>& twin, const MachineLog& log,
                  const std::filesystem::path& parameter_file, std::size_t rows) {
  const std::size_t n = rows == 0 ? log.rows() : std::min(rows, log.rows());
  fmu_import::Instance instance(twin, "replay");
  instance.setup_experiment(log.time_s.front(), log.time_s.front() + log.step_s * double(n - 1));
  instance.set_string(vr_of(*twin, "parameter_file"), parameter_file.string());
  std::array<fmi2ValueReference, kAxisCount> cmd{}, tau{}, q{};
  const std::size_t rest = rows_at_rest(log);
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    const std::string axis(kAxes[a].name);
    cmd[a] = vr_of(*twin, "cmd." + axis);
    tau[a] = vr_of(*twin, "tau_ext." + axis);
    q[a] = vr_of(*twin, "q." + axis);
    if (!log.q[a].empty())
      instance.set_real(vr_of(*twin, "initial." + axis), initial_position(log, a, rest));
  }
  std::array<fmi2ValueReference, kJoints.size()> joints{};
  for (std::size_t j = 0; j < joints.size(); ++j) {
    joints[j] = vr_of(*twin, std::string("joint.") + kJoints[j]);
  }
  const fmi2ValueReference payload = vr_of(*twin, "payload_mass_kg");
  // Over [t_k, t_k+1]: the command of row k (a controller's output at t_k)
  // and the external effort and payload of row k+1 (set by an event at t_k,
  // which the master records at the end of the step it acts on).
  auto set_inputs = [&](std::size_t k) {
    const std::size_t next = std::min(k + 1, log.rows() - 1);
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      if (!log.cmd[a].empty()) instance.set_real(cmd[a], log.cmd[a][k]);
      if (!log.tau_ext[a].empty()) instance.set_real(tau[a], log.tau_ext[a][next]);
    }
    // Only on a change, as an event would (a new mass rebuilds the twin's system).
    if (!log.payload_mass_kg.empty() &&
        log.payload_mass_kg[next] != log.payload_mass_kg[next - 1]) {
      instance.set_real(payload, log.payload_mass_kg[next]);
    }
  };
  Replay out;
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    out.q[a].reserve(n);
    out.q_encoder[a].reserve(n);
  }
  std::array<double, kJoints.size()> joint_values{};
  std::array<double, kAxisCount> encoder{};
  auto record = [&] {
    instance.get_reals(joints, joint_values);
    instance.get_reals(q, encoder);
    std::array<double, kAxisCount> axis{};
    for (std::size_t j = 0; j < joints.size(); ++j) axis[kJointAxis[j]] += joint_values[j];
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      out.q[a].push_back(axis[a]);
      out.q_encoder[a].push_back(encoder[a]);
    }
  };
  // Before initialisation: the first row's values.
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    if (!log.cmd[a].empty()) instance.set_real(cmd[a], log.cmd[a][0]);
    if (!log.tau_ext[a].empty()) instance.set_real(tau[a], log.tau_ext[a][0]);
  }
  if (!log.payload_mass_kg.empty()) instance.set_real(payload, log.payload_mass_kg[0]);
  instance.enter_initialization_mode();
  instance.exit_initialization_mode();
  record();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    set_inputs(k);
    // The logged times, as the master passed them (a rounding difference
    // in t would move the twin's timers by an ulp).
    if (instance.do_step(log.time_s[k], log.step_s) != fmi2OK) {
      throw std::runtime_error("the twin stopped at t = " + exact_number(log.time_s[k]) + " s (" +
                               log.file.string() + ":" + std::to_string(log.lines[k]) +
                               "): " + instance.last_problem());
    }
    record();
  }
  instance.terminate();
  return out;
}

std::vector<std::size_t> excited_axes(const MachineLog& log) {
  std::vector<std::size_t> out;
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    if (log.q[a].empty() || log.cmd[a].empty()) continue;
    const bool commanded = std::any_of(log.cmd[a].begin(), log.cmd[a].end(),
                                       [](double c) { return std::abs(c) > 0.05; });
    if (commanded) out.push_back(a);
  }
  return out;
}

double nrmse(const MachineLog& log, std::size_t axis, const std::vector<double>& simulated) {
  const auto& q = log.q[axis];
  const std::size_t n = std::min(q.size(), simulated.size());
  double ss = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double e = position_error(axis, simulated[k], q[k]);
    ss += e * e;
  }
  const double range = std::max(range_of(q), 1e-12);
  return std::sqrt(ss / static_cast<double>(n)) / range;
}

// ---------------------------------------------------------------------------

struct Identifier::Group {
  std::string name;                            ///< "luff", "hydraulics", "all"
  std::vector<std::size_t> parameters;         ///< indices into parameters_
  std::vector<std::size_t> free;               ///< those being fitted (a pass's subset)
  std::vector<std::size_t> logs;               ///< fitting logs that excite the group's axes
  std::vector<std::vector<std::size_t>> axes;  ///< per group log: the axes compared
  std::vector<double>* values = nullptr;       ///< every parameter's current value
  std::size_t residual_count = 0;
};

namespace {

/// Values of every parameter with the group's free ones at exp(x) * prior.
std::vector<double> with_group(const std::vector<FreeParameter>& parameters,
                               const Identifier::Group& g, const double* x) {
  std::vector<double> v = *g.values;
  for (std::size_t i = 0; i < g.free.size(); ++i) {
    v[g.free[i]] = parameters[g.free[i]].prior * std::exp(x[i]);
  }
  return v;
}

double huber(double e, double scale) {
  if (scale <= 0 || std::abs(e) <= scale) return e;
  return std::copysign(std::sqrt(2 * scale * std::abs(e) - scale * scale), e);
}

}  // namespace

/// Ceres cost of one group: forward-difference Jacobian in ln(parameter),
/// its p + 1 replays per log run at once on the trial engine.
class ReplayCost : public ceres::CostFunction {
 public:
  ReplayCost(Identifier& identifier, const Identifier::Group& group)
      : identifier_(identifier), group_(group) {
    set_num_residuals(static_cast<int>(group.residual_count));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(group.free.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const std::size_t p = group_.free.size();
    const double* x = parameters[0];
    const bool jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    std::vector<std::vector<double>> points{with_group(identifier_.parameters_, group_, x)};
    if (jacobian) {
      std::vector<double> xs(x, x + p);
      for (std::size_t j = 0; j < p; ++j) {
        xs[j] += identifier_.options_.step;
        points.push_back(with_group(identifier_.parameters_, group_, xs.data()));
        xs[j] = x[j];
      }
    }
    auto r = identifier_.residuals(group_, points);
    if (!r[0]) return false;
    // A forward step the twin refuses (a stiffness too high for its physics
    // step, Coulomb above static friction) is taken backward instead.
    std::vector<double> sign(p, 1.0);
    if (jacobian) {
      std::vector<std::size_t> retry;
      std::vector<std::vector<double>> back;
      for (std::size_t j = 0; j < p; ++j) {
        if (r[j + 1]) continue;
        std::vector<double> xs(x, x + p);
        xs[j] -= identifier_.options_.step;
        retry.push_back(j);
        back.push_back(with_group(identifier_.parameters_, group_, xs.data()));
      }
      if (!retry.empty()) {
        auto rb = identifier_.residuals(group_, back);
        for (std::size_t k = 0; k < retry.size(); ++k) {
          if (!rb[k]) return false;
          r[retry[k] + 1] = std::move(rb[k]);
          sign[retry[k]] = -1.0;
        }
      }
    }
    const std::size_t m = group_.residual_count;
    std::copy(r[0]->begin(), r[0]->end(), residuals);
    if (jacobian) {
      for (std::size_t k = 0; k < m; ++k) {
        for (std::size_t j = 0; j < p; ++j) {
          jacobians[0][k * p + j] =
              sign[j] * ((*r[j + 1])[k] - (*r[0])[k]) / identifier_.options_.step;
        }
      }
    }
    return true;
  }

 private:
  Identifier& identifier_;
  const Identifier::Group& group_;
};

Identifier::Identifier(TwinParameterFile base, std::vector<FreeParameter> parameters,
                       std::vector<MachineLog> fitting, std::vector<MachineLog> held_out,
                       IdentificationOptions options)
    : base_(std::move(base)),
      parameters_(std::move(parameters)),
      fitting_(std::move(fitting)),
      held_out_(std::move(held_out)),
      options_(std::move(options)) {
  if (fitting_.empty()) throw std::invalid_argument("identify needs at least one log");
  if (parameters_.empty()) throw std::invalid_argument("identify needs free parameters");
  if (options_.presearch < 0 || options_.starts < 1 || options_.max_iterations < 1 ||
      options_.sweeps < 1 || !(options_.step > 0) || !(options_.max_relative_error > 0) ||
      options_.robust_scale < 0 || !(options_.horizon_s >= 0)) {
    throw std::invalid_argument(
        "identify: --presearch >= 0, --starts >= 1, --iterations >= 1, --sweeps >= 1, --step > 0, "
        "--max-relative-error > 0 and --horizon >= 0 are required");
  }
  twin_ = fmu_import::Fmu::load(options_.twin_fmu);
  scratch_ =
      std::filesystem::temp_directory_path() / ("telecosim-identify-" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch_);
}

Identifier::~Identifier() {
  std::error_code ignored;
  std::filesystem::remove_all(scratch_, ignored);
}

Replay Identifier::replay(const MachineLog& log, const std::vector<double>& values) const {
  static std::atomic<std::uint64_t> counter{0};
  const std::filesystem::path file = scratch_ / (std::to_string(counter++) + ".yaml");
  {
    std::ofstream out(file);
    out << base_.text_with(parameters_, values);
    if (!out) throw std::runtime_error(file.string() + ": cannot write");
  }
  struct Remove {
    std::filesystem::path f;
    ~Remove() {
      std::error_code ignored;
      std::filesystem::remove(f, ignored);
    }
  } remove{file};
  return replay_log(twin_, log, file);
}

std::vector<std::optional<std::vector<double>>> Identifier::residuals(
    const Group& group, const std::vector<std::vector<double>>& values) {
  const std::size_t logs = group.logs.size();
  const auto outcomes =
      master::distribute(values.size() * logs, options_.jobs, [&](std::size_t task) {
        const std::size_t point = task / logs, g = task % logs;
        const MachineLog& log = fitting_[group.logs[g]];
        const Replay r = replay(log, values[point]);
        master::TrialOutcome o;
        o.ok = true;
        const double scale = 1 / std::sqrt(static_cast<double>(log.rows()));
        // With a horizon: the error's change over the last W rows, so an
        // offset the replay picks up (a stick-slip sequence that ends one
        // slip apart) counts for W rows, not for the rest of the log.
        const std::size_t window =
            options_.horizon_s > 0
                ? std::max<std::size_t>(
                      1, static_cast<std::size_t>(std::lround(options_.horizon_s / log.step_s)))
                : 0;
        std::vector<double> e(log.rows());
        for (std::size_t a : group.axes[g]) {
          const double range = std::max(range_of(log.q[a]), 1e-9);
          for (std::size_t k = 0; k < log.rows(); ++k) {
            e[k] = position_error(a, r.q[a][k], log.q[a][k]) / range;
          }
          for (std::size_t k = 0; k < log.rows(); ++k) {
            const double d = window > 0 ? e[k] - e[k >= window ? k - window : 0] : e[k];
            o.values.push_back(huber(d, options_.robust_scale) * scale);
          }
        }
        return o;
      });
  replays_ += outcomes.size();
  std::vector<std::optional<std::vector<double>>> out(values.size());
  for (std::size_t point = 0; point < values.size(); ++point) {
    std::vector<double> all;
    bool ok = true;
    for (std::size_t g = 0; g < logs && ok; ++g) {
      const auto& o = outcomes[point * logs + g];
      ok = o.ok;
      all.insert(all.end(), o.values.begin(), o.values.end());
    }
    if (ok) out[point] = std::move(all);
  }
  return out;
}

namespace {

double cost_of(const std::vector<double>& r) {
  return 0.5 * std::inner_product(r.begin(), r.end(), r.begin(), 0.0);
}

/// Where the roughness is probed, in units of the probe distance.
constexpr std::array<double, 6> kProbes{1.0, -1.0, 0.5, -0.5, 0.25, -0.25};

/// How far the cost along one parameter's axis departs from a smooth bowl:
/// the rms residual of a least-squares cubic (a bowl steeper on one side)
/// through the cost `c0` at the optimum and the costs at `offsets` from it
/// (a failed replay left out; 0 where fewer than six points remain).
/// Stick-slip makes the replay's cost rough on a scale far below the
/// valley's width: an optimiser stops in any dip of that depth, an
/// uncertainty of the optimum that the residual's statistics do not see.
double cost_roughness(double c0, const std::vector<std::optional<std::vector<double>>>& probes,
                      const std::vector<double>& offsets) {
  std::vector<std::pair<double, double>> points{{0.0, c0}};
  for (std::size_t k = 0; k < probes.size(); ++k) {
    if (probes[k] && offsets[k] != 0) points.emplace_back(offsets[k], cost_of(*probes[k]));
  }
  if (points.size() < 6) return 0;
  const double scale = std::abs(offsets[0]) > 0 ? std::abs(offsets[0]) : 1.0;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(points.size()), 4);
  Eigen::VectorXd c(static_cast<Eigen::Index>(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const double d = points[k].first / scale;
    A.row(kk) << 1.0, d, d * d, d * d * d;
    c(kk) = points[k].second;
  }
  const Eigen::VectorXd fit = A.colPivHouseholderQr().solve(c);
  return std::sqrt((c - A * fit).squaredNorm() / static_cast<double>(points.size() - 4));
}

}  // namespace

IdentificationResult Identifier::run() {
  const auto started = std::chrono::steady_clock::now();
  auto say = [&](const std::string& line) {
    if (options_.progress) options_.progress(line);
  };
  std::vector<double> values(parameters_.size());
  for (std::size_t i = 0; i < parameters_.size(); ++i) values[i] = parameters_[i].prior;

  // Groups: per axis (then the circuit against every axis), or one.
  std::vector<std::vector<std::size_t>> excited(fitting_.size());
  for (std::size_t l = 0; l < fitting_.size(); ++l) excited[l] = excited_axes(fitting_[l]);
  std::vector<Group> groups;
  auto make_group = [&](std::string name, std::vector<std::size_t> free,
                        const std::optional<std::size_t>& axis) {
    Group g;
    g.name = std::move(name);
    g.parameters = g.free = std::move(free);
    g.values = &values;
    for (std::size_t l = 0; l < fitting_.size(); ++l) {
      std::vector<std::size_t> axes;
      for (std::size_t a : excited[l]) {
        if (!axis || a == *axis) axes.push_back(a);
      }
      if (axes.empty()) continue;
      g.logs.push_back(l);
      g.residual_count += axes.size() * fitting_[l].rows();
      g.axes.push_back(std::move(axes));
    }
    groups.push_back(std::move(g));
  };
  if (options_.joint) {
    std::vector<std::size_t> all(parameters_.size());
    std::iota(all.begin(), all.end(), 0);
    make_group("all", all, std::nullopt);
  } else {
    for (std::size_t a = 0; a < kAxisCount; ++a) {
      std::vector<std::size_t> free;
      for (std::size_t i = 0; i < parameters_.size(); ++i) {
        if (parameters_[i].axis == a) free.push_back(i);
      }
      if (!free.empty()) make_group(std::string(kAxes[a].name), free, a);
    }
    std::vector<std::size_t> circuit;
    for (std::size_t i = 0; i < parameters_.size(); ++i) {
      if (!parameters_[i].axis) circuit.push_back(i);
    }
    if (!circuit.empty()) make_group("hydraulics", circuit, std::nullopt);
  }

  IdentificationResult result;
  result.parameters.resize(parameters_.size());
  result.correlation.assign(parameters_.size(), std::vector<double>(parameters_.size(), 0.0));
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    result.parameters[i].parameter = parameters_[i];
    result.parameters[i].value = result.parameters[i].fitted = parameters_[i].prior;
  }

  // Sweeps over the groups (Gauss-Seidel): each group's first fit sees the
  // other axes at their priors, which the twin's couplings (a held
  // telescope's compliance under the luffing boom) turn into a model error;
  // the next sweep refits each group from where it ended, with the others
  // at their identified values, and its judgement is the one reported.
  const int sweeps = groups.size() > 1 ? options_.sweeps : 1;
  std::vector<double> fitted = values;  // each parameter's last fit with its group all free
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    const std::string prefix = sweeps > 1 ? "sweep " + std::to_string(sweep + 1) + ": " : "";
    for (Group& g : groups) {
      if (g.logs.empty()) {
        if (sweep > 0) continue;
        for (std::size_t i : g.free) {
          result.parameters[i].note = "no log commands its axis";
          result.parameters[i].relative_error = INFINITY;
        }
        say(g.name + ": no log excites it; its parameters keep their priors");
        continue;
      }
      // Fit every free parameter; judge each against that best fit; refit the
      // determined ones once with the others back at their priors.
      std::vector<std::size_t> free = g.parameters;
      for (int pass = 0; pass < 2 && !free.empty(); ++pass) {
        g.free = free;
        const std::size_t p = free.size();
        std::vector<double> lower(p), upper(p), start(p);
        for (std::size_t i = 0; i < p; ++i) {
          const FreeParameter& f = parameters_[free[i]];
          lower[i] = std::log(f.lower / f.prior);
          upper[i] = std::log(f.upper / f.prior);
          start[i] = std::log(values[free[i]] / f.prior);
        }
        // Pre-search: the current values and seeded samples of the box (each
        // group and pass its own stream: an axis's result does not depend on
        // how the others went). A later sweep starts from the current values
        // and the group's last fit: the valley is found.
        std::seed_seq seeds{options_.seed, static_cast<std::uint64_t>(&g - groups.data()),
                            static_cast<std::uint64_t>(pass)};
        std::mt19937_64 rng(seeds);
        std::vector<std::vector<double>> samples{start};
        if (sweep > 0 && pass == 0) {
          std::vector<double> x(p);
          for (std::size_t i = 0; i < p; ++i) {
            x[i] = std::log(fitted[free[i]] / parameters_[free[i]].prior);
          }
          if (x != start) samples.push_back(x);
        }
        // The box is searched once; a refit (pass 2) starts where the fit
        // ended, with one local fit; a later sweep from the current values
        // and from the last fit, if they differ.
        const bool search = sweep == 0 && pass == 0;
        for (int s = 0; search && s < options_.presearch; ++s) {
          std::vector<double> x(p);
          for (std::size_t i = 0; i < p; ++i) {
            x[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(rng);
          }
          samples.push_back(x);
        }
        std::vector<std::vector<double>> points;
        for (const auto& x : samples) points.push_back(with_group(parameters_, g, x.data()));
        const auto r = residuals(g, points);
        std::vector<std::pair<double, std::size_t>> ranked;
        for (std::size_t s = 0; s < samples.size(); ++s) {
          ranked.emplace_back(r[s] ? cost_of(*r[s]) : INFINITY, s);
        }
        std::stable_sort(ranked.begin(), ranked.end());
        std::vector<double> best;
        std::vector<std::pair<double, std::vector<double>>> fits;  // every local fit's cost and x
        double best_cost = INFINITY;
        const int starts = pass == 0 ? options_.starts : 1;
        for (int s = 0; s < std::min<int>(starts, static_cast<int>(ranked.size())); ++s) {
          if (!std::isfinite(ranked[s].first)) break;
          std::vector<double> x = samples[ranked[s].second];
          ceres::Problem problem;
          problem.AddResidualBlock(new ReplayCost(*this, g), nullptr, x.data());
          for (std::size_t i = 0; i < p; ++i) {
            problem.SetParameterLowerBound(x.data(), static_cast<int>(i), lower[i]);
            problem.SetParameterUpperBound(x.data(), static_cast<int>(i), upper[i]);
          }
          ceres::Solver::Options o;
          o.max_num_iterations = options_.max_iterations;
          o.linear_solver_type = ceres::DENSE_QR;
          o.num_threads = 1;
          o.logging_type = ceres::SILENT;
          o.function_tolerance = 1e-10;
          o.parameter_tolerance = 1e-8;
          // No projected line search after each step (Ceres's default with
          // bounds): its points each cost a Jacobian, p + 1 replays, for a
          // step the trust region would have found as well.
          o.max_num_line_search_step_size_iterations = 0;
          ceres::Solver::Summary summary;
          const std::size_t replays_before = replays_;
          ceres::Solve(o, &problem, &summary);
          say(prefix + g.name + ": local fit " + std::to_string(s + 1) + " from cost " +
              exact_number(ranked[s].first) + ": " + exact_number(summary.final_cost) + " after " +
              std::to_string(summary.iterations.size()) + " iterations, " +
              std::to_string(replays_ - replays_before) + " replays (" +
              ceres::TerminationTypeToString(summary.termination_type) + ")");
          fits.emplace_back(summary.final_cost, x);
          if (summary.final_cost < best_cost) {
            best_cost = summary.final_cost;
            best = x;
          }
        }
        if (best.empty()) {
          throw std::runtime_error(
              g.name + ": the twin failed on every starting point: " +
              (r[0] ? std::string("no finite cost") : "check the parameter bounds"));
        }
        for (std::size_t i = 0; i < p; ++i)
          values[free[i]] = parameters_[free[i]].prior * std::exp(best[i]);
        if (pass == 1) {
          for (std::size_t i = 0; i < p; ++i) result.parameters[free[i]].fitted = values[free[i]];
          break;  // the refit's values; the judgement stands, no errors needed
        }

        // Jacobian at the optimum: covariance s^2 (J^T J)^-1, s^2 from the
        // residuals with their lag-1 autocorrelation (model error is not white).
        // The Jacobian for the errors is a central secant over +-h_c
        // (covariance_step, wider than the fit's): on a cost that stiction and
        // quantisation make kinked, a narrow secant can be steep where the
        // valley is wide, and call a parameter precise that is not.
        std::vector<std::vector<double>> around{with_group(parameters_, g, best.data())};
        for (std::size_t j = 0; j < p; ++j) {
          for (const double side : {1.0, -1.0}) {
            std::vector<double> xs = best;
            xs[j] = std::clamp(xs[j] + side * options_.covariance_step, lower[j], upper[j]);
            around.push_back(with_group(parameters_, g, xs.data()));
          }
        }
        const auto rs = residuals(g, around);
        if (!rs[0]) throw std::runtime_error(g.name + ": the twin failed at the optimum");
        std::vector<double> res = *rs[0], jac(g.residual_count * p, 0.0);
        for (std::size_t j = 0; j < p; ++j) {
          const double hi = std::min(best[j] + options_.covariance_step, upper[j]);
          const double lo = std::max(best[j] - options_.covariance_step, lower[j]);
          const auto& plus = rs[1 + 2 * j] ? rs[1 + 2 * j] : rs[0];
          const auto& minus = rs[2 + 2 * j] ? rs[2 + 2 * j] : rs[0];
          const double width = (rs[1 + 2 * j] ? hi : best[j]) - (rs[2 + 2 * j] ? lo : best[j]);
          if (!(width > 0)) continue;
          for (std::size_t k = 0; k < g.residual_count; ++k) {
            jac[k * p + j] = ((*plus)[k] - (*minus)[k]) / width;
          }
        }
        const Eigen::Map<
            const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
            J(jac.data(), static_cast<Eigen::Index>(g.residual_count),
              static_cast<Eigen::Index>(p));
        const Eigen::Map<const Eigen::VectorXd> e(res.data(),
                                                  static_cast<Eigen::Index>(res.size()));
        const double n = static_cast<double>(res.size());
        double rho = 0;
        if (res.size() > 2) {
          rho = e.head(e.size() - 1).dot(e.tail(e.size() - 1)) / std::max(e.squaredNorm(), 1e-300);
          rho = std::clamp(rho, 0.0, 0.999);
        }
        const double n_eff = std::max(n * (1 - rho) / (1 + rho), static_cast<double>(p) + 1);
        // Model adequacy: the residual's mean square against its white part
        // (half the mean squared difference of neighbours: quantisation and
        // sensor noise). A fit that leaves structure R times the noise (a
        // model error or a local minimum) has its errors inflated by sqrt(R).
        double white = 0;
        for (Eigen::Index k = 1; k < e.size(); ++k) white += std::pow(e(k) - e(k - 1), 2);
        white /= 2 * std::max(n - 1, 1.0);
        const double adequacy = std::max(e.squaredNorm() / n / std::max(white, 1e-300), 1.0);
        const double s2 = e.squaredNorm() / (n - static_cast<double>(p)) * (n / n_eff) * adequacy;
        const Eigen::MatrixXd JtJ = J.transpose() * J;
        const Eigen::JacobiSVD<Eigen::MatrixXd> svd(JtJ, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Eigen::VectorXd sv = svd.singularValues();
        Eigen::VectorXd inv = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(p));
        for (Eigen::Index i = 0; i < sv.size(); ++i) {
          inv(i) = sv(i) > 1e-14 * std::max(sv(0), 1e-300) ? 1 / sv(i) : INFINITY;
        }
        Eigen::MatrixXd cov =
            Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
        bool singular = false;
        for (Eigen::Index i = 0; i < sv.size(); ++i) {
          if (!std::isfinite(inv(i))) {
            singular = true;
            continue;
          }
          cov += svd.matrixV().col(i) * inv(i) * svd.matrixV().col(i).transpose();
        }
        const Eigen::MatrixXd inverse = cov;  // (J^T J)^-1: the cost's inverse curvature
        cov *= s2;
        // The roughness along each axis, probed at +-d, +-d/2, +-d/4 where d is
        // where the bowl (J^T J) has risen by the optimum's own cost (at most
        // h_c): near enough for the bowl to be a parabola, far enough to see
        // the dips of the optimum's depth.
        const double c0 = cost_of(res);
        std::vector<std::vector<double>> probes;
        std::vector<double> offsets;
        for (std::size_t j = 0; j < p; ++j) {
          const auto jj = static_cast<Eigen::Index>(j);
          const double d = JtJ(jj, jj) > 0
                               ? std::min(options_.covariance_step, std::sqrt(2 * c0 / JtJ(jj, jj)))
                               : options_.covariance_step;
          for (const double side : kProbes) {
            std::vector<double> xs = best;
            xs[j] = std::clamp(xs[j] + side * d, lower[j], upper[j]);
            offsets.push_back(xs[j] - best[j]);
            probes.push_back(with_group(parameters_, g, xs.data()));
          }
        }
        const auto rp = residuals(g, probes);
        std::vector<double> roughness(p);
        for (std::size_t j = 0; j < p; ++j) {
          const auto first = static_cast<std::ptrdiff_t>(kProbes.size() * j);
          const auto last = first + static_cast<std::ptrdiff_t>(kProbes.size());
          roughness[j] = cost_roughness(c0, {rp.begin() + first, rp.begin() + last},
                                        {offsets.begin() + first, offsets.begin() + last});
        }
        std::vector<std::size_t> undetermined;
        for (std::size_t i = 0; i < p; ++i) {
          ParameterEstimate& est = result.parameters[free[i]];
          const auto ii = static_cast<Eigen::Index>(i);
          est.fitted = values[free[i]];
          fitted[free[i]] = est.fitted;
          const double column = J.col(ii).norm();
          // The statistical error and the roughness's: an optimum that can sit
          // in any dip of depth delta lies within sqrt(2 delta (J^T J)^-1_ii)
          // of the bowl's centre, where the smooth cost has risen by delta.
          const double rough = 2 * roughness[i] * inverse(ii, ii);
          est.relative_error = column > 0 && !singular ? std::sqrt(cov(ii, ii) + rough) : INFINITY;
          if (singular && column > 0) {
            // The direction without information: its parameters' share of it.
            est.relative_error = std::sqrt(std::max(cov(ii, ii), 0.0) + rough);
          }
          for (std::size_t j = 0; j < p; ++j) {
            const auto jj = static_cast<Eigen::Index>(j);
            const double d = std::sqrt(cov(ii, ii) * cov(jj, jj));
            result.correlation[free[i]][free[j]] = d > 0 ? cov(ii, jj) / d : (i == j ? 1.0 : 0.0);
          }
          est.identified = column > 0 && est.relative_error <= options_.max_relative_error;
          // Local fits that end as good as the best (within 50 % of its cost)
          // must agree: a cost that friction or backlash makes flat and kinked
          // can show a steep secant where the valley is wide.
          double spread = 0;
          for (const auto& [fit_cost, fit_x] : fits) {
            if (fit_cost <= 1.5 * best_cost)
              spread = std::max(spread, std::abs(fit_x[i] - best[i]));
          }
          const bool disagree =
              spread > std::max(3 * est.relative_error, options_.max_relative_error);
          if (column == 0) {
            est.note = "no effect on the logged positions";
          } else if (est.identified && disagree) {
            est.identified = false;
            est.relative_error = std::max(est.relative_error, spread);
            std::ostringstream why;
            why.precision(2);
            why << "local fits of equal cost disagree by " << 100 * spread << " %";
            est.note = why.str();
          } else if (!est.identified) {
            std::size_t partner = i;
            double strongest = 0;
            for (std::size_t j = 0; j < p; ++j) {
              const double c = std::abs(result.correlation[free[i]][free[j]]);
              if (j != i && c > strongest) {
                strongest = c;
                partner = j;
              }
            }
            std::ostringstream why;
            why.precision(2);
            why << "relative error " << est.relative_error << " > " << options_.max_relative_error;
            if (partner != i && strongest > 0.9) {
              why << "; correlated with " << parameters_[free[partner]].name << " (" << strongest
                  << ")";
            }
            est.note = why.str();
          } else if (best[i] <= lower[i] + 1e-6 || best[i] >= upper[i] - 1e-6) {
            // The optimum is outside the box: the error says nothing about it.
            est.identified = false;
            est.note = "at its bound " + exact_number(est.fitted) + " (widen the bounds)";
          } else {
            est.note.clear();
          }
          if (!est.identified) undetermined.push_back(free[i]);
        }
        say(prefix + g.name + ": residual " + exact_number(std::sqrt(adequacy)) +
            " x its white part; lag-1 correlation " + exact_number(rho));
        if (undetermined.empty()) break;
        // The undetermined go back to their priors; the rest are refitted.
        for (std::size_t i : undetermined) {
          values[i] = parameters_[i].prior;
          say(prefix + g.name + ": " + parameters_[i].name + " is not determined by the logs (" +
              result.parameters[i].note + "); it keeps its prior");
          free.erase(std::find(free.begin(), free.end(), i));
        }
      }
      for (std::size_t i : g.free) result.parameters[i].value = values[i];
      say(prefix + g.name + ": done");
    }
  }
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    ParameterEstimate& est = result.parameters[i];
    if (!est.identified) {
      est.value = parameters_[i].prior;
      for (std::size_t j = 0; j < parameters_.size(); ++j) {
        if (j != i) result.correlation[i][j] = result.correlation[j][i] = 0;
      }
    }
    result.values.push_back(est.value);
  }

  // NRMSE before and after on every excited axis of every log.
  std::vector<double> prior(parameters_.size());
  for (std::size_t i = 0; i < parameters_.size(); ++i) prior[i] = parameters_[i].prior;
  std::vector<std::pair<const MachineLog*, bool>> all;
  for (const auto& l : fitting_) all.emplace_back(&l, false);
  for (const auto& l : held_out_) all.emplace_back(&l, true);
  const auto outcomes = master::distribute(2 * all.size(), options_.jobs, [&](std::size_t task) {
    const auto& [log, held] = all[task / 2];
    const Replay r = replay(*log, task % 2 == 0 ? prior : result.values);
    master::TrialOutcome o;
    o.ok = true;
    for (std::size_t a : excited_axes(*log)) o.values.push_back(nrmse(*log, a, r.q[a]));
    return o;
  });
  replays_ += outcomes.size();
  for (std::size_t l = 0; l < all.size(); ++l) {
    const auto axes = excited_axes(*all[l].first);
    const auto& before = outcomes[2 * l];
    const auto& after = outcomes[2 * l + 1];
    if (!before.ok || !after.ok) {
      throw std::runtime_error(all[l].first->file.string() +
                               ": replay failed: " + (before.ok ? after.error : before.error));
    }
    for (std::size_t k = 0; k < axes.size(); ++k) {
      result.fits.push_back(
          {all[l].first->file, axes[k], all[l].second, before.values[k], after.values[k]});
    }
  }
  result.replays = replays_;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace telecosim::commissioning
