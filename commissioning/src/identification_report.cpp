#include <cmath>
#include <cstdio>
#include <sstream>

#include "telecosim/commissioning/exact_number.hpp"
#include "telecosim/commissioning/identification.hpp"

namespace telecosim::commissioning {
namespace {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "∞";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

std::string general(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

}  // namespace

std::string identification_report(const Identifier& identifier, const IdentificationResult& result,
                                  const std::string& command) {
  std::ostringstream out;
  out << "# Twin identification\n\n";
  out << "`" << command << "`\n\n";
  out << "Prior twin: `" << identifier.base().file().string() << "`. "
      << identifier.fitting().size() << " fitting log(s), " << identifier.held_out().size()
      << " held-out log(s); " << result.replays << " replays in " << fixed(result.wall_s, 1)
      << " s.\n\n";

  out << "## Fit: NRMSE of the replayed positions\n\n";
  out << "RMS of (replayed − logged) over the logged range, per log and excited axis.\n\n";
  out << "| log | axis | set | prior twin | identified twin | improvement "
         "|\n|---|---|---|---:|---:|---:|\n";
  for (const AxisFit& f : result.fits) {
    out << "| " << f.log.filename().string() << " | " << controller::kAxes[f.axis].name << " | "
        << (f.held_out ? "held out" : "fitting") << " | " << general(f.nrmse_before) << " | "
        << general(f.nrmse_after) << " | "
        << (f.nrmse_after > 0 ? fixed(f.nrmse_before / f.nrmse_after, 1) + "×" : "∞") << " |\n";
  }

  out << "\n## Parameters\n\n";
  out << "Standard errors (1σ, of ln θ: about relative) from the Jacobian at the optimum, the "
         "residual variance inflated for its autocorrelation, plus how far the optimum can sit "
         "from the bowl's bottom in a cost that friction makes rough. A parameter the logs do "
         "not determine keeps its prior.\n\n";
  out << "| parameter | key | prior | identified | ±1σ | bounds | status |\n"
         "|---|---|---:|---:|---:|---|---|\n";
  for (const ParameterEstimate& p : result.parameters) {
    const FreeParameter& f = p.parameter;
    out << "| " << f.name << " | `" << f.key << "` | " << general(f.prior) << " | "
        << (p.identified ? general(p.value) : "(prior)") << " | "
        << (std::isfinite(p.relative_error) ? fixed(100 * p.relative_error, 2) + " %" : "—")
        << " | [" << general(f.lower) << ", " << general(f.upper) << "] | "
        << (p.identified ? "identified" : "**not identified**: fit " + general(p.fitted))
        << (p.note.empty() ? "" : " (" + p.note + ")") << " |\n";
  }

  std::ostringstream pairs;
  for (std::size_t i = 0; i < result.parameters.size(); ++i) {
    for (std::size_t j = i + 1; j < result.parameters.size(); ++j) {
      const double c = result.correlation[i][j];
      if (std::abs(c) >= 0.5) {
        pairs << "| " << result.parameters[i].parameter.name << " | "
              << result.parameters[j].parameter.name << " | " << fixed(c, 3) << " |\n";
      }
    }
  }
  out << "\n## Correlations\n\n";
  if (pairs.str().empty()) {
    out << "No two identified parameters correlate by |r| ≥ 0.5.\n";
  } else {
    out << "Identified pairs with |r| ≥ 0.5 (the logs separate them less well):\n\n"
        << "| parameter | parameter | r |\n|---|---|---:|\n"
        << pairs.str();
  }
  return out.str();
}

}  // namespace telecosim::commissioning
