#include "telecosim/fmu/slave.hpp"

#include <stdexcept>

namespace telecosim::fmu {

ValueStore ValueStore::at_start(const ModelInfo& info) {
  ValueStore store;
  store.reals.resize(info.count(VariableType::kReal), 0.0);
  store.integers.resize(info.count(VariableType::kInteger), 0);
  store.booleans.resize(info.count(VariableType::kBoolean), 0);
  store.strings.resize(info.count(VariableType::kString));
  const auto& vars = info.variables();
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const Variable& v = vars[i];
    const std::uint32_t slot = info.slot_of(static_cast<std::int32_t>(i));
    if (const auto* d = std::get_if<double>(&v.start)) store.reals[slot] = *d;
    if (const auto* n = std::get_if<int>(&v.start)) store.integers[slot] = *n;
    if (const auto* b = std::get_if<bool>(&v.start)) store.booleans[slot] = *b ? 1 : 0;
    if (const auto* s = std::get_if<std::string>(&v.start)) store.strings[slot] = *s;
  }
  return store;
}

Slave::Slave(const SlaveContext& context)
    : info_(context.info),
      instance_name_(context.instance_name),
      resource_directory_(context.resource_directory),
      values_(ValueStore::at_start(context.info)) {}

void Slave::DoSetupExperiment(const ExperimentSetup&) {}
void Slave::DoEnterInitializationMode() {}
void Slave::DoExitInitializationMode() {}
void Slave::DoTerminate() {}
void Slave::DoSaveState(StateWriter&) const {}
void Slave::DoLoadState(StateReader&) {}
void Slave::DoBusReceive(std::span<const std::uint8_t>) {}

std::filesystem::path Slave::file_or_resource(fmi2ValueReference vr, const char* fallback) const {
  const std::string& given = values_.strings[slot(VariableType::kString, vr)];
  if (!given.empty()) return given;
  if (resource_directory_.empty()) {
    const std::int32_t index = info_.index_of(VariableType::kString, vr);
    throw std::runtime_error("no resource location: set " + info_.variables()[index].name);
  }
  return resource_directory_ / fallback;
}

void Slave::log(fmi2Status status, std::string_view category, std::string_view message) const {
  if (log_sink_ != nullptr) log_sink_->log(status, category, message);
}

std::uint32_t Slave::slot(VariableType type, fmi2ValueReference vr) const {
  const std::int32_t index = info_.index_of(type, vr);
  if (index < 0) {
    throw std::out_of_range("model '" + info_.definition().model_name + "' has no " +
                            std::string(to_string(type)) + " variable with value reference " +
                            std::to_string(vr));
  }
  return info_.slot_of(index);
}

}  // namespace telecosim::fmu
