#include "telecosim/controller/fractional_operator.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace telecosim::controller {
namespace {

constexpr std::array<std::string_view, 3> kMethodNames{"grunwald_letnikov", "lubich2", "oustaloup"};

}  // namespace

std::string_view to_string(FractionalMethod method) {
  return kMethodNames.at(static_cast<std::size_t>(method));
}

FractionalMethod parse_fractional_method(std::string_view name) {
  for (std::size_t i = 0; i < kMethodNames.size(); ++i) {
    if (name == kMethodNames[i]) return static_cast<FractionalMethod>(i);
  }
  throw std::invalid_argument("unknown fractional method '" + std::string(name) +
                              "' (valid: grunwald_letnikov, lubich2, oustaloup)");
}

FractionalOperator::FractionalOperator(double order, double h, const FractionalSettings& s)
    : order_(order) {
  if (order == 0.0) return;  // identity: no memory at all
  switch (s.method) {
    case FractionalMethod::kGrunwaldLetnikov:
      impl_.emplace<ConvolutionOperator>(order, h, s.memory_length,
                                         ConvolutionOperator::Weights::kGrunwaldLetnikov);
      break;
    case FractionalMethod::kLubich2:
      impl_.emplace<ConvolutionOperator>(order, h, s.memory_length,
                                         ConvolutionOperator::Weights::kLubich2);
      break;
    case FractionalMethod::kOustaloup:
      impl_.emplace<OustaloupFilter>(order, h, s.oustaloup);
      break;
  }
}

void FractionalOperator::reset(double x0) {
  if (auto* c = std::get_if<ConvolutionOperator>(&impl_)) c->reset(x0);
  if (auto* o = std::get_if<OustaloupFilter>(&impl_)) o->reset(x0);
}

double FractionalOperator::update(double x) {
  if (auto* c = std::get_if<ConvolutionOperator>(&impl_)) return c->update(x);
  if (auto* o = std::get_if<OustaloupFilter>(&impl_)) return o->update(x);
  return x;
}

std::complex<double> FractionalOperator::frequency_response(double omega_rad_s) const {
  if (const auto* c = std::get_if<ConvolutionOperator>(&impl_)) {
    return c->frequency_response(omega_rad_s);
  }
  if (const auto* o = std::get_if<OustaloupFilter>(&impl_)) {
    return o->frequency_response(omega_rad_s);
  }
  return 1.0;
}

void FractionalOperator::save_state(std::vector<double>& out) const {
  if (const auto* c = std::get_if<ConvolutionOperator>(&impl_)) {
    out.push_back(static_cast<double>(c->position()));
    out.insert(out.end(), c->buffer().begin(), c->buffer().end());
  }
  if (const auto* o = std::get_if<OustaloupFilter>(&impl_)) {
    const std::vector<double> states = o->states();
    out.insert(out.end(), states.begin(), states.end());
  }
}

std::size_t FractionalOperator::load_state(std::span<const double> in) {
  if (auto* c = std::get_if<ConvolutionOperator>(&impl_)) {
    const std::size_t n = c->buffer().size() + 1;
    if (in.size() < n) throw std::invalid_argument("fractional operator state is truncated");
    c->restore(std::vector<double>(in.begin() + 1, in.begin() + static_cast<std::ptrdiff_t>(n)),
               static_cast<std::size_t>(in[0]));
    return n;
  }
  if (auto* o = std::get_if<OustaloupFilter>(&impl_)) {
    const std::size_t n = o->section_count();
    if (in.size() < n) throw std::invalid_argument("fractional operator state is truncated");
    o->restore(std::vector<double>(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(n)));
    return n;
  }
  return 0;
}

}  // namespace telecosim::controller
