// The importer on an FMU that is not ours (plain C, hand-written XML) and on
// damaged archives.
#include <zip.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "telecosim/fmu_import/error.hpp"
#include "telecosim/fmu_import/instance.hpp"

namespace telecosim::fmu_import {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(Importer, SimulatesAPlainCFmuToItsAnalyticSolution) {
  Instance osc(Fmu::load(TELECOSIM_C_OSCILLATOR_FMU), "osc");
  EXPECT_EQ(osc.description().model_name, "COscillator");
  osc.setup_experiment(0.0, 10.0);
  osc.enter_initialization_mode();
  osc.exit_initialization_mode();
  // k = 4 N/m, m = 1 kg, x0 = 1 m, v0 = 0: x = cos(2t), v = -2 sin(2t).
  const double h = 0.01;
  double worst = 0;
  for (int n = 0; n < 1000; ++n) {
    ASSERT_EQ(osc.do_step(n * h, h), fmi2OK);
    const double t = (n + 1) * h;
    worst = std::max(worst, std::abs(osc.get_real("x") - std::cos(2 * t)));
    worst = std::max(worst, std::abs(osc.get_real("v") + 2 * std::sin(2 * t)));
  }
  EXPECT_LT(worst, 1e-11);
  // This FMU sums its steps into its clock: 1000 additions of 0.01 below
  // t = 16 round by at most 1000 ulp(16) / 2 = 1.8e-12.
  EXPECT_NEAR(osc.last_successful_time(), 10.0, 2e-12);
}

TEST(Importer, LoadsAnUnpackedDirectoryToo) {
  const auto fmu = Fmu::load(TELECOSIM_C_OSCILLATOR_DIR);
  EXPECT_EQ(fmu->root(), fs::path(TELECOSIM_C_OSCILLATOR_DIR));
  Instance osc(fmu, "osc");
  osc.set_real("k", 9.0);
  osc.setup_experiment(0.0);
  osc.enter_initialization_mode();
  osc.exit_initialization_mode();
  ASSERT_EQ(osc.do_step(0.0, 0.5), fmi2OK);
  EXPECT_NEAR(osc.get_real("x"), std::cos(1.5), 1e-14);
}

TEST(Importer, CallErrorsCarryTheFmusReason) {
  Instance osc(Fmu::load(TELECOSIM_C_OSCILLATOR_FMU), "osc");
  osc.set_real("k", -1.0);
  osc.setup_experiment(0.0);
  osc.enter_initialization_mode();
  try {
    osc.exit_initialization_mode();
    FAIL();
  } catch (const FmiCallError& e) {
    EXPECT_EQ(e.status(), fmi2Error);
    EXPECT_THAT(e.what(), HasSubstr("fmi2ExitInitializationMode of 'osc' (COscillator) returned "
                                    "fmi2Error: k and m must be positive"));
  }
}

TEST(Importer, VariablesAreLookedUpByNameWithTheirType) {
  Instance osc(Fmu::load(TELECOSIM_C_OSCILLATOR_FMU), "osc");
  EXPECT_THROW((void)osc.value_reference("nope", fmi2::VariableType::kReal), FmuError);
  EXPECT_THROW((void)osc.value_reference("x", fmi2::VariableType::kInteger), FmuError);
}

TEST(Importer, InstanceKeepsItsFmuAlive) {
  auto fmu = Fmu::load(TELECOSIM_FIRST_ORDER_LAG_FMU);
  const fs::path root = fmu->root();
  auto instance = std::make_unique<Instance>(fmu, "lag");
  fmu.reset();
  EXPECT_TRUE(fs::exists(root));
  instance->setup_experiment(0.0);
  instance->enter_initialization_mode();
  instance->exit_initialization_mode();
  EXPECT_EQ(instance->do_step(0.0, 0.1), fmi2OK);
  instance.reset();
  EXPECT_FALSE(fs::exists(root));  // unpacked files removed with the last owner
}

/// Builds damaged archives from the parts of the good c_oscillator FMU.
class DamagedFmu : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = fs::temp_directory_path() /
            ("telecosim-damaged-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work_);
    fs::create_directories(work_ / "unpack");
  }
  void TearDown() override { fs::remove_all(work_); }

  /// Zip the given (entry name, file path or inline text) pairs.
  fs::path zip(const std::string& name,
               const std::vector<std::pair<std::string, std::string>>& entries,
               const std::vector<std::pair<std::string, std::string>>& texts = {}) {
    const fs::path path = work_ / name;
    int error = 0;
    zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
    EXPECT_NE(z, nullptr);
    for (const auto& [entry, file] : entries) {
      zip_source_t* src = zip_source_file(z, file.c_str(), 0, -1);
      EXPECT_GE(zip_file_add(z, entry.c_str(), src, ZIP_FL_OVERWRITE), 0);
    }
    for (const auto& [entry, text] : texts) {
      storage_.push_back(text);
      zip_source_t* src = zip_source_buffer(z, storage_.back().data(), storage_.back().size(), 0);
      EXPECT_GE(zip_file_add(z, entry.c_str(), src, ZIP_FL_OVERWRITE), 0);
    }
    EXPECT_EQ(zip_close(z), 0);
    return path;
  }

  void expect_load_error(const fs::path& fmu, const std::string& expected) {
    try {
      (void)Fmu::load(fmu, {.unpack_root = work_ / "unpack"});
      ADD_FAILURE() << "loaded " << fmu;
    } catch (const FmuError& e) {
      EXPECT_THAT(e.what(), HasSubstr(expected));
    }
    EXPECT_TRUE(fs::is_empty(work_ / "unpack")) << "temporary directory left behind";
  }

  const std::string xml_ = std::string(TELECOSIM_C_OSCILLATOR_DIR) + "/modelDescription.xml";
  const std::string so_ =
      std::string(TELECOSIM_C_OSCILLATOR_DIR) + "/binaries/linux64/c_oscillator.so";
  std::deque<std::string> storage_;
  fs::path work_;
};

TEST_F(DamagedFmu, TheGoodOneLoadsAndLeavesNothingBehind) {
  const fs::path good =
      zip("good.fmu", {{"modelDescription.xml", xml_}, {"binaries/linux64/c_oscillator.so", so_}});
  {
    const auto fmu = Fmu::load(good, {.unpack_root = work_ / "unpack"});
    EXPECT_FALSE(fs::is_empty(work_ / "unpack"));
  }
  EXPECT_TRUE(fs::is_empty(work_ / "unpack"));
}

TEST_F(DamagedFmu, MissingModelDescription) {
  expect_load_error(zip("a.fmu", {{"binaries/linux64/c_oscillator.so", so_}}),
                    "the FMU has no modelDescription.xml");
}

TEST_F(DamagedFmu, MissingBinary) {
  expect_load_error(zip("b.fmu", {{"modelDescription.xml", xml_}}),
                    "no binary for this platform (expected binaries/linux64/c_oscillator.so)");
}

TEST_F(DamagedFmu, MissingSymbol) {
  expect_load_error(
      zip("c.fmu", {{"modelDescription.xml", xml_},
                    {"binaries/linux64/c_oscillator.so", TELECOSIM_C_OSCILLATOR_NO_DO_STEP_SO}}),
      "does not export the required function fmi2DoStep");
}

TEST_F(DamagedFmu, MalformedXml) {
  expect_load_error(
      zip("d.fmu", {{"binaries/linux64/c_oscillator.so", so_}},
          {{"modelDescription.xml",
            "<?xml version=\"1.0\"?>\n<fmiModelDescription\n  fmiVersion=\"2.0\"\n<"}}),
      "d.fmu/modelDescription.xml:4: malformed XML");  // the user's file, not our copy
}

TEST_F(DamagedFmu, XmlBreakingTheRules) {
  expect_load_error(zip("e.fmu", {{"binaries/linux64/c_oscillator.so", so_}},
                        {{"modelDescription.xml",
                          R"(<fmiModelDescription fmiVersion="2.0" modelName="x" guid="{1}">
<CoSimulation modelIdentifier="c_oscillator"/><ModelVariables>
<ScalarVariable name="u" valueReference="0" causality="input"><Real/></ScalarVariable>
</ModelVariables><ModelStructure/></fmiModelDescription>)"}}),
                    "'u': a start value is required");
}

TEST_F(DamagedFmu, EntryEscapingTheDirectory) {
  expect_load_error(zip("f.fmu", {{"modelDescription.xml", xml_}}, {{"../../evil.txt", "x"}}),
                    "entry '../../evil.txt' would be written outside the directory it unpacks to");
  EXPECT_FALSE(fs::exists(work_ / "evil.txt"));
}

TEST_F(DamagedFmu, TruncatedOrForeignBinariesAreRefusedBeforeDlopen) {
  std::ifstream in(so_, std::ios::binary);
  const std::string so((std::istreambuf_iterator<char>(in)), {});
  const std::string entry = "binaries/linux64/c_oscillator.so";
  std::string class32 = so;
  class32[4] = 1;  // EI_CLASS = ELFCLASS32
  std::string executable = so;
  executable[16] = 2;  // e_type = ET_EXEC
  const std::vector<std::pair<std::string, std::string>> cases{
      {so.substr(0, so.size() / 2), "truncated: "},  // mapped, this faulted (SIGBUS)
      {so.substr(0, 40), "40 bytes, no ELF header"},
      {"#!/bin/sh\necho not a library\n" + std::string(64, ' '), "no ELF signature"},
      {class32, "not 64-bit little-endian ELF"},
      {executable, "not a shared object"},
  };
  int n = 0;
  for (const auto& [bytes, why] : cases) {
    expect_load_error(zip("bin" + std::to_string(n++) + ".fmu", {{"modelDescription.xml", xml_}},
                          {{entry, bytes}}),
                      entry + " is not a shared library for this platform (" + why);
  }
}

TEST_F(DamagedFmu, AModelIdentifierThatIsNotACIdentifierIsRefused) {
  std::ifstream in(xml_);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "modelIdentifier=\"c_oscillator\"";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "modelIdentifier=\"../../../tmp/evil\"");
  expect_load_error(
      zip("id.fmu", {{"binaries/linux64/c_oscillator.so", so_}}, {{"modelDescription.xml", text}}),
      "CoSimulation modelIdentifier '../../../tmp/evil' is not a C identifier");
}

TEST_F(DamagedFmu, ADirectoryFmuWhoseBinaryLeadsOutsideIsRefused) {
  const fs::path dir = work_ / "linked";
  fs::create_directories(dir / "binaries" / "linux64");
  fs::copy_file(xml_, dir / "modelDescription.xml");
  fs::create_symlink(so_, dir / "binaries" / "linux64" / "c_oscillator.so");
  try {
    (void)Fmu::load(dir);
    ADD_FAILURE() << "loaded";
  } catch (const FmuError& e) {
    EXPECT_THAT(e.what(), HasSubstr("binaries/linux64/c_oscillator.so leads outside the FMU"));
  }
}

TEST_F(DamagedFmu, AnEntryInflatingPastItsDeclaredSizeIsStopped) {
  // 1 MiB of zeros deflates to 1 KiB; the archive then claims 100 bytes.
  const fs::path lie = zip("lie.fmu", {}, {{"modelDescription.xml", std::string(1 << 20, '\0')}});
  std::fstream f(lie, std::ios::in | std::ios::out | std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(f)), {});
  const auto claim = [&](std::size_t at) {
    const std::uint32_t hundred = 100;
    f.seekp(static_cast<std::streamoff>(at));
    f.write(reinterpret_cast<const char*>(&hundred), 4);  // little-endian host
  };
  ASSERT_EQ(bytes.compare(0, 4, "PK\x03\x04"), 0);
  claim(22);                             // local header: uncompressed size
  claim(bytes.find("PK\x01\x02") + 24);  // central directory: the same
  f.close();
  expect_load_error(lie, "entry 'modelDescription.xml' inflates past its declared 100 bytes");
  EXPECT_FALSE(fs::exists(work_ / "unpack" / "modelDescription.xml"));
}

TEST_F(DamagedFmu, TooManyEntriesOrTooDeepAPathIsRefused) {
  std::string deep;
  for (int i = 0; i < 65; ++i) deep += "d/";
  expect_load_error(zip("deep.fmu", {}, {{deep + "x", "x"}}), "folders deep, more than 64");
  std::vector<std::pair<std::string, std::string>> many;
  for (int i = 0; i <= 100'000; ++i) many.push_back({"e" + std::to_string(i), ""});
  expect_load_error(zip("many.fmu", {}, many), "100001 entries, more than 100000");
}

TEST_F(DamagedFmu, NotAZipAtAll) {
  const fs::path junk = work_ / "junk.fmu";
  std::ofstream(junk) << "this is not a zip archive";
  expect_load_error(junk, "not a readable zip archive");
}

TEST_F(DamagedFmu, WrongGuidInTheDescription) {
  std::ifstream in(xml_);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("{5a3c"), 5, "{0000");
  const fs::path fmu =
      zip("g.fmu", {{"binaries/linux64/c_oscillator.so", so_}}, {{"modelDescription.xml", text}});
  const auto loaded = Fmu::load(fmu, {.unpack_root = work_ / "unpack"});
  try {
    Instance i(loaded, "x");
    FAIL();
  } catch (const FmuError& e) {
    EXPECT_THAT(e.what(), HasSubstr("fmi2Instantiate of 'x' failed: bad arguments or GUID"));
  }
}

}  // namespace
}  // namespace telecosim::fmu_import
