/// @file
/// The main job until the master exists: load first_order_lag.fmu through
/// the importer (unzip, XML, dlopen), run a unit step, write a CSV and print
/// the response next to the analytic solution.
///
/// Usage: first_order_lag_step [OUTPUT.csv] [FMU]

#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>

#include "telecosim/fmu_import/error.hpp"
#include "telecosim/fmu_import/instance.hpp"

int main(int argc, char** argv) {
  using telecosim::fmu_import::Fmu;
  using telecosim::fmu_import::Instance;
  const std::string csv_path = argc > 1 ? argv[1] : "first_order_lag_step.csv";
  const std::string fmu_path = argc > 2 ? argv[2] : TELECOSIM_FIRST_ORDER_LAG_FMU;
  try {
    const auto fmu = Fmu::load(fmu_path);
    Instance lag(fmu, "lag");
    const double tau_s = 0.5;
    const double gain = 2.0;
    const double step_time_s = 0.5;
    const double h = 0.01;
    const double stop_time_s = 3.0;
    lag.set_real("tau_s", tau_s);
    lag.set_real("gain", gain);
    lag.setup_experiment(0.0, stop_time_s);
    lag.enter_initialization_mode();
    lag.exit_initialization_mode();

    std::ofstream csv(csv_path);
    csv << "time_s,u,y,y_analytic\n";
    std::printf("%s (%s), tau = %.2f s, gain = %.1f, unit step at %.1f s\n",
                fmu->description().model_name.c_str(), fmu_path.c_str(), tau_s, gain, step_time_s);
    std::printf("%8s %10s %12s %10s\n", "t [s]", "y", "analytic", "error");
    double worst = 0;
    const int steps = static_cast<int>(std::lround(stop_time_s / h));
    for (int n = 0; n < steps; ++n) {
      const double t = n * h;  // integer step counting: no drift
      const double u = t + 1e-12 >= step_time_s ? 1.0 : 0.0;
      lag.set_real("u", u);
      lag.do_step(t, h);
      const double t_end = (n + 1) * h;
      const double y = lag.get_real("y");
      const double exact =
          t_end <= step_time_s ? 0.0 : gain * (1 - std::exp(-(t_end - step_time_s) / tau_s));
      worst = std::max(worst, std::abs(y - exact));
      csv << t_end << ',' << u << ',' << y << ',' << exact << '\n';
      if ((n + 1) % 25 == 0)
        std::printf("%8.2f %10.6f %12.6f %10.1e\n", t_end, y, exact, y - exact);
    }
    lag.terminate();
    std::printf("largest deviation from the analytic response: %.2e; wrote %s\n", worst,
                csv_path.c_str());
    return worst < 1e-9 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "first_order_lag_step: " << e.what() << "\n";
    return 1;
  }
}
