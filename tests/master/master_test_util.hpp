#pragma once
// Writes configs into a private temporary directory for master tests, and
// compares two runs' results bit for bit.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "telecosim/master/csv_table.hpp"

namespace telecosim::test {

class TempDir {
 public:
  /// `suffix` tells apart several directories of one test.
  explicit TempDir(const std::string& suffix = "") {
    path_ = std::filesystem::temp_directory_path() /
            ("telecosim-master-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + suffix);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

inline std::string lag() { return TELECOSIM_FIRST_ORDER_LAG_FMU; }

/// Every column of two results tables, the same double to the last bit.
inline void expect_bit_identical(const master::CsvTable& a, const master::CsvTable& b,
                                 const std::string& what) {
  ASSERT_EQ(a.names, b.names) << what;
  ASSERT_EQ(a.columns.size(), b.columns.size()) << what;
  ASSERT_GT(a.rows(), 1u) << what;
  for (std::size_t k = 0; k < a.columns.size(); ++k) {
    ASSERT_EQ(a.columns[k].size(), b.columns[k].size()) << what;
    for (std::size_t r = 0; r < a.columns[k].size(); ++r) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a.columns[k][r]),
                std::bit_cast<std::uint64_t>(b.columns[k][r]))
          << what << " " << a.names[k] << " row " << r;
    }
  }
}

}  // namespace telecosim::test
