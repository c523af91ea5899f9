#pragma once
// Writes configs into a private temporary directory for master tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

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

}  // namespace telecosim::test
