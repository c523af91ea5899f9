#include "telecosim/master/single_fmu.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "telecosim/fmu_import/instance.hpp"
#include "telecosim/master/csv_recorder.hpp"
#include "telecosim/master/csv_table.hpp"
#include "telecosim/master/names.hpp"

namespace telecosim::master {

namespace {

void check_inputs(const CsvTable& table, const std::filesystem::path& file) {
  const auto time = std::find(table.names.begin(), table.names.end(), "time");
  if (time == table.names.end())
    throw std::invalid_argument(file.string() + ":1: no 'time' column" +
                                did_you_mean("time", table.names));
  if (table.rows() == 0)
    throw std::invalid_argument(file.string() + ": no data rows after the header");
  const std::size_t t = static_cast<std::size_t>(time - table.names.begin());
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    for (std::size_t r = 0; r < table.rows(); ++r) {
      if (!std::isfinite(table.columns[c][r])) {
        throw std::invalid_argument(file.string() + ":" + std::to_string(table.lines[r]) +
                                    ": column '" + table.names[c] + "' is not a finite number");
      }
      if (c == t && r > 0 && table.columns[c][r] <= table.columns[c][r - 1]) {
        throw std::invalid_argument(file.string() + ":" + std::to_string(table.lines[r]) +
                                    ": time " + std::to_string(table.columns[c][r]) +
                                    " s does not come after the previous row's " +
                                    std::to_string(table.columns[c][r - 1]) + " s");
      }
    }
  }
}

}  // namespace

CsvTable read_inputs_csv(const std::filesystem::path& file) {
  CsvTable table = read_csv(file);
  check_inputs(table, file);
  return table;
}

std::int64_t simulate_single(const SingleFmuRun& run) {
  using fmu_import::Instance;
  const auto fmu = fmu_import::Fmu::load(run.fmu, {.isolation = run.isolation});
  const auto& md = fmu->description();
  Instance instance(fmu, md.model_name, {.call_timeout_s = run.call_timeout_s});

  std::vector<std::string> input_names;
  for (const auto& v : md.variables) {
    if (v.causality == fmi2::Causality::kInput) input_names.push_back(v.name);
  }
  CsvTable table;
  std::vector<std::pair<fmi2ValueReference, std::size_t>> inputs;  // vr, column
  if (!run.inputs.empty()) {
    table = read_inputs_csv(run.inputs);
    const std::size_t time = table.index("time");
    for (std::size_t c = 0; c < table.names.size(); ++c) {
      if (c == time) continue;
      const auto* v = md.find(table.names[c]);
      if (v == nullptr || v->causality != fmi2::Causality::kInput ||
          v->type != fmi2::VariableType::kReal) {
        throw std::invalid_argument(run.inputs.string() + ": column '" + table.names[c] +
                                    "' is not a Real input of " + md.model_name +
                                    did_you_mean(table.names[c], input_names));
      }
      inputs.emplace_back(v->value_reference, c);
    }
  }
  const std::vector<double>& times =
      inputs.empty() ? std::vector<double>{} : table.columns[table.index("time")];
  auto input_at = [&](std::size_t column, double t) {
    const std::vector<double>& values = table.columns[column];
    if (t <= times.front()) return values.front();
    if (t >= times.back()) return values.back();
    const auto it = std::upper_bound(times.begin(), times.end(), t);
    const std::size_t k = static_cast<std::size_t>(it - times.begin());
    if (run.hold) return values[k - 1];
    const double s = (t - times[k - 1]) / (times[k] - times[k - 1]);
    return values[k - 1] + s * (values[k] - values[k - 1]);
  };

  std::vector<CsvRecorder::Column> columns;
  std::vector<fmi2ValueReference> outputs;
  for (const auto& v : md.variables) {
    if (v.causality == fmi2::Causality::kOutput && v.type == fmi2::VariableType::kReal) {
      columns.push_back({v.name, v.unit});
      outputs.push_back(v.value_reference);
    }
  }
  CsvRecorder recorder(run.output, columns);
  std::vector<double> values(outputs.size());

  instance.setup_experiment(to_seconds(run.start_time), to_seconds(run.stop_time));
  for (const std::string& a : run.assignments) {
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--set expects variable=value: " + a);
    const std::string name = a.substr(0, eq);
    const std::string text = a.substr(eq + 1);
    const auto* v = md.find(name);
    if (v == nullptr) {
      std::vector<std::string> names;
      for (const auto& s : md.variables) names.push_back(s.name);
      throw std::invalid_argument("no variable '" + name + "'" + did_you_mean(name, names));
    }
    switch (v->type) {
      case fmi2::VariableType::kReal:
        instance.set_real(v->value_reference, std::stod(text));
        break;
      case fmi2::VariableType::kInteger:
        instance.set_integer(v->value_reference, std::stoi(text));
        break;
      case fmi2::VariableType::kBoolean:
        instance.set_boolean(v->value_reference, text == "true" || text == "1");
        break;
      case fmi2::VariableType::kString:
        instance.set_string(v->value_reference, text);
        break;
    }
  }
  instance.enter_initialization_mode();
  instance.exit_initialization_mode();
  instance.get_reals(outputs, values);
  recorder.write_row(to_seconds(run.start_time), values);
  const std::int64_t steps = (run.stop_time - run.start_time).count() / run.step_size.count();
  for (std::int64_t n = 0; n < steps; ++n) {
    const SimDuration t = run.start_time + run.step_size * n;
    for (const auto& [vr, column] : inputs) instance.set_real(vr, input_at(column, to_seconds(t)));
    if (instance.do_step(to_seconds(t), to_seconds(run.step_size)) == fmi2Discard) {
      throw std::runtime_error(md.model_name + " discarded the step at t = " +
                               std::to_string(to_seconds(t)) + " s: " + instance.last_problem());
    }
    instance.get_reals(outputs, values);
    recorder.write_row(to_seconds(t + run.step_size), values);
  }
  instance.terminate();
  recorder.close();  // a results file the disk refused is an error, not exit 0
  return steps;
}

}  // namespace telecosim::master
