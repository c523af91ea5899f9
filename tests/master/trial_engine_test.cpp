#include "telecosim/master/trial_engine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "telecosim/master/metrics.hpp"

namespace telecosim::master {
namespace {

Config lag_scenario() {
  const auto file = std::filesystem::temp_directory_path() / "trial_engine_lag.yaml";
  std::ofstream(file) << "simulation: {stop_time_s: 3, step_size_s: 0.01}\n"
                         "components:\n"
                         "  plant:\n"
                         "    fmu: " TELECOSIM_FIRST_ORDER_LAG_FMU
                         "\n"
                         "record: {variables: [plant.y]}\n";
  return load_config(file);
}

/// y(3 s) of a first-order lag held at u from y = 0: gain u (1 - exp(-3/tau)).
std::vector<Trial> trials() {
  std::vector<Trial> list;
  for (int i = 0; i < 9; ++i) {
    list.push_back({0,
                    {"plant.u=" + std::to_string(0.1 * (i + 1)),
                     "plant.tau_s=" + std::to_string(0.5 + 0.25 * i)},
                    {}});
  }
  list.push_back({0, {"plant.no_such=1"}, {}});
  return list;
}

TEST(TrialEngine, OutcomesInTrialOrderWhateverTheThreadsAndFailuresNamed) {
  const TrialReducer final_y = [](std::size_t, const Config&, const CsvTable& t, const RunReport&) {
    return std::vector<double>{t.column("plant.y").back()};
  };
  TrialEngine one({lag_scenario()}, final_y, 1);
  TrialEngine two({lag_scenario()}, final_y, 2);
  const auto a = one.run(trials());
  const auto b = two.run(trials());
  ASSERT_EQ(a.size(), 10u);
  for (int i = 0; i < 9; ++i) {
    ASSERT_TRUE(a[i].ok) << a[i].error;
    const double u = 0.1 * (i + 1), tau = 0.5 + 0.25 * i;
    EXPECT_NEAR(a[i].values.at(0), u * (1 - std::exp(-3 / tau)), 1e-12);
    EXPECT_EQ(a[i].values, b[i].values);  // bit-identical
    EXPECT_DOUBLE_EQ(a[i].end_time_s, 3.0);
  }
  EXPECT_FALSE(a[9].ok);
  EXPECT_NE(a[9].error.find("no_such"), std::string::npos) << a[9].error;
  EXPECT_EQ(two.trials_run(), 10u);
}

}  // namespace
}  // namespace telecosim::master
