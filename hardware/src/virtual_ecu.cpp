#include "telecosim/hardware/virtual_ecu.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace telecosim::hardware {
namespace {

constexpr std::uint32_t kSyncId = 0x080;
enum Axis : std::size_t { kSlew, kLuff, kExtension, kFork, kBasket, kCrane, kWinch };

std::uint32_t raw_counts(const EncoderConfig& e, double position) {
  const double counts = std::round((position - e.offset) * e.counts_per_unit);
  const double modulus =
      e.single_turn ? static_cast<double>(e.counts_per_turn) : std::ldexp(1.0, e.counter_bits);
  double wrapped = std::fmod(counts, modulus);
  if (wrapped < 0) wrapped += modulus;
  return static_cast<std::uint32_t>(wrapped);
}

}  // namespace

std::unique_ptr<plant::Twin> load_twin(const std::filesystem::path& urdf,
                                       const std::filesystem::path& parameter_file,
                                       const std::array<double, kAxisCount>& pose) {
  plant::RobotDescription robot = plant::load_urdf(urdf);
  const plant::RobotDescription& r = robot;
  plant::TwinParameters p = plant::load_twin_parameters(parameter_file, [&](const std::string& j) {
    const auto joint = r.find_joint(j);
    if (!joint) throw std::runtime_error(urdf.string() + " has no joint '" + j + "'");
    return r.joints[*joint].type != plant::JointType::kPrismatic;
  });
  auto twin = std::make_unique<plant::Twin>(std::move(robot), std::move(p));
  twin->set_configuration(pose, 0.0);
  return twin;
}

VirtualEcuConfig::VirtualEcuConfig()
    : basket(basket_encoder_config()), winch(winch_encoder_config()) {}

VirtualEcu::VirtualEcu(std::unique_ptr<plant::Twin> twin, const VirtualEcuConfig& config)
    : twin_(std::move(twin)), config_(config) {}

std::vector<CanMessage> VirtualEcu::boot() {
  return {CanopenEncoder::heartbeat(config_.basket.node_id, 0x00),
          CanopenEncoder::heartbeat(config_.winch.node_id, 0x00)};
}

void VirtualEcu::apply(const Command& c) {
  if (last_counter_ && *last_counter_ == c.counter) {
    ++stale_;  // a repeated cycle carries no new command
    return;
  }
  last_counter_ = c.counter;
  since_command_s_ = 0;
  const bool at_rest =
      std::all_of(c.drive.begin(), c.drive.end(), [](std::int8_t d) { return d == 0; });
  if (c.stop || !c.enable) {
    enabled_ = false;
  } else if (!enabled_ && at_rest) {
    enabled_ = true;                                   // enabling never starts a motion
    if (!first_enabled_) first_enabled_ = steps_ + 1;  // this cycle's step is still at rest
  }
  drive_ = enabled_ ? c.drive : std::array<std::int8_t, kAxisCount>{};
}

std::vector<CanMessage> VirtualEcu::receive(const CanMessage& m) {
  if (!m.extended) {
    if (m.id == kSyncId) return step();
    if (m.id == 0x000 && m.length >= 2 && m.data[0] == 0x01) {  // NMT start
      if (m.data[1] == config_.basket.node_id || m.data[1] == 0) encoder_operational_[0] = true;
      if (m.data[1] == config_.winch.node_id || m.data[1] == 0) encoder_operational_[1] = true;
      return {};
    }
    for (const EncoderConfig* e : {&config_.basket, &config_.winch}) {
      if (m.id == 0x600u + e->node_id && m.length == 8) {  // SDO download: acknowledge
        CanMessage answer = m;
        answer.id = 0x580u + e->node_id;
        answer.data = {0x60, m.data[1], m.data[2], m.data[3], 0, 0, 0, 0};
        return {answer};
      }
    }
    return {};
  }
  FrameError error{};
  const auto index = decode_command_frame(m, config_.addresses, pending_, &error);
  if (!index) {
    const auto id = J1939Id::unpack(m.id);
    if (id && id->pgn == kPgnCommand) ++rejected_;  // ours, but malformed
    return {};
  }
  have_half_[static_cast<std::size_t>(*index)] = true;
  if (have_half_[0] && have_half_[1]) {
    have_half_ = {false, false};
    apply(pending_);
  }
  return {};
}

std::optional<double> VirtualEcu::time_since_enabled_s() const {
  if (!first_enabled_ || steps_ < *first_enabled_) return std::nullopt;
  return static_cast<double>(steps_ - *first_enabled_) * config_.step_s;
}

std::vector<PayloadChange> parse_payload_schedule(const std::string& text) {
  // The whole of `field` as a finite number, or nothing.
  auto number = [](const std::string& field) -> std::optional<double> {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(field, &used);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (used != field.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  };
  std::vector<PayloadChange> out;
  if (text.empty()) return out;
  for (std::size_t begin = 0; begin <= text.size();) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string entry = text.substr(begin, end - begin);
    begin = end + 1;
    const std::size_t colon = entry.find(':');
    const auto time_s = colon == std::string::npos ? std::nullopt : number(entry.substr(0, colon));
    const auto mass_kg =
        colon == std::string::npos ? std::nullopt : number(entry.substr(colon + 1));
    if (!time_s || !mass_kg) {
      throw std::invalid_argument("--payload entry '" + entry + "': expected TIME_S:MASS_KG");
    }
    if (*time_s < 0 || *mass_kg < 0) {
      throw std::invalid_argument("--payload entry '" + entry + "': time and mass must be >= 0");
    }
    if (!out.empty() && *time_s <= out.back().time_s) {
      throw std::invalid_argument("--payload entry '" + entry + "': times must increase");
    }
    out.push_back({*time_s, *mass_kg});
  }
  return out;
}

std::vector<CanMessage> VirtualEcu::step() {
  since_command_s_ += config_.step_s;
  if (since_command_s_ > config_.command_timeout_s) {
    enabled_ = false;  // watchdog: neutral on silence
    drive_ = {};
  }
  for (std::size_t a = 0; a < kAxisCount; ++a) twin_->set_command(a, drive_fraction(drive_[a]));
  // The crew's payload changes due by this step's start (half a step's
  // tolerance: the times are sums of step_s).
  if (const auto t = time_since_enabled_s()) {
    for (; next_payload_ < config_.payload.size() &&
           config_.payload[next_payload_].time_s <= *t + 0.5 * config_.step_s;
         ++next_payload_) {
      twin_->set_payload(config_.payload[next_payload_].mass_kg);
    }
  }
  twin_->advance(std::lround(config_.step_s / twin_->parameters().physics_step_s));
  ++steps_;

  Status s;
  s.state = twin_->fault() ? MachineState::kFault
            : enabled_     ? MachineState::kEnabled
                           : MachineState::kReady;
  s.echoed_counter = last_counter_.value_or(0);
  for (std::size_t a = 0; a < kAxisCount; ++a) {
    if (twin_->saturated(a)) s.saturated_mask |= static_cast<std::uint8_t>(1u << a);
    if (twin_->stalled(a)) s.stalled_mask |= static_cast<std::uint8_t>(1u << a);
  }
  const Addresses& ad = config_.addresses;
  std::vector<CanMessage> out{
      encode_status(s, ad),
      encode_positions(kPgnPositionsSlewLuff, twin_->measured_position(kSlew),
                       twin_->measured_position(kLuff), sequence_, ad),
      encode_positions(kPgnPositionsExtensionFork, twin_->measured_position(kExtension),
                       twin_->measured_position(kFork), sequence_, ad),
      encode_positions(kPgnPositionsCrane, twin_->measured_position(kCrane), std::nullopt,
                       sequence_, ad)};
  ++sequence_;
  const std::array<std::pair<const EncoderConfig*, Axis>, 2> encoders{
      {{&config_.basket, kBasket}, {&config_.winch, kWinch}}};
  for (std::size_t k = 0; k < 2; ++k) {
    const EncoderConfig& e = *encoders[k].first;
    out.push_back(CanopenEncoder::heartbeat(e.node_id, encoder_operational_[k] ? 0x05 : 0x7F));
    if (encoder_operational_[k]) {
      out.push_back(CanopenEncoder::tpdo_position(
          e.node_id, raw_counts(e, twin_->measured_position(encoders[k].second))));
    }
  }
  return out;
}

}  // namespace telecosim::hardware
