// SSP 1.0: every example exported and run from the SSP gives the YAML run's
// results bit for bit; a system written by hand from the standard's
// examples runs with the parameter values its sets and mappings give; bad
// SSPs are refused naming the file inside the archive, the line and the
// element.
#include "telecosim/master/ssp.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "master_test_util.hpp"
#include "telecosim/fmu_import/archive.hpp"
#include "telecosim/master/execution.hpp"
#include "telecosim/master/system.hpp"

namespace telecosim::master {
namespace {

namespace fs = std::filesystem;
using test::expect_bit_identical;
using test::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool short_tests() { return std::getenv("TELECOSIM_SHORT_TESTS") != nullptr; }

/// The examples folder copied with this build's FMUs in place of
/// ../build/default/fmus (../../ from the subfolders) (relative gains and trajectory files still
/// resolve).
fs::path examples_copy(const TempDir& dir) {
  const fs::path to = dir.path() / "examples";
  fs::copy(TELECOSIM_EXAMPLES_DIR, to, fs::copy_options::recursive);
  const std::string fmus = fs::path(TELECOSIM_REFERENCE_FMU).parent_path().string();
  for (const auto& e : fs::recursive_directory_iterator(to)) {
    if (e.path().extension() != ".yaml") continue;
    static const std::regex build("(\\.\\./)+build/default/fmus");
    const std::string text = std::regex_replace(slurp(e.path()), build, fmus);
    std::ofstream(e.path()) << text;
  }
  return to;
}

CsvTable run_to_table(const Config& c) {
  Config config = c;
  config.record.file.clear();
  System system(config);
  CsvTable table;
  RunOptions options;
  options.table = &table;
  const RunReport report = run(system, options);
  EXPECT_TRUE(report.ok) << report.error;
  return table;
}

TEST(Ssp, EveryExampleRoundTripsBitIdentically) {
  TempDir dir;
  const fs::path examples = examples_copy(dir);
  const double stop_s = short_tests() ? 0.3 : 1.0;  // the same run either way, only shorter
  int configs = 0;
  for (const auto& e : fs::recursive_directory_iterator(examples)) {
    if (e.path().extension() != ".yaml" ||
        slurp(e.path()).find("\ncomponents:") == std::string::npos)
      continue;
    SCOPED_TRACE(e.path().string());
    ++configs;
    Config yaml = load_config(e.path());
    const fs::path ssp = dir.path() / (e.path().stem().string() + ".ssp");
    write_ssp(yaml, ssp);
    SspPackage package(ssp);
    const Config back = read_ssp(package, stop_s);
    // The system itself, as the YAML gave it: components, expanded
    // connections, typed parameters, experiment and the rest.
    ASSERT_EQ(back.components.size(), yaml.components.size());
    EXPECT_EQ(back.step_size, yaml.step_size);
    EXPECT_EQ(back.start_time, yaml.start_time);
    EXPECT_EQ(back.order, yaml.order);
    EXPECT_EQ(back.events.size(), yaml.events.size());
    EXPECT_EQ(back.metrics.size(), yaml.metrics.size());
    EXPECT_EQ(back.record.variables, yaml.record.variables);
    EXPECT_EQ(back.comparison.paper, yaml.comparison.paper);
    ASSERT_EQ(back.buses.size(), yaml.buses.size());
    for (std::size_t b = 0; b < yaml.buses.size(); ++b)
      EXPECT_EQ(back.buses[b].terminals, yaml.buses[b].terminals);
    EXPECT_EQ(read_ssp(package).stop_time, yaml.stop_time);
    if (e.path().filename() == "hil_step_response.yaml") continue;  // needs a bus and an ECU
    yaml.stop_time = from_seconds(stop_s);
    expect_bit_identical(run_to_table(yaml), run_to_table(back), e.path().filename().string());
  }
  EXPECT_EQ(configs, 15);  // 8 scenarios and 7 identification excitations
}

// ---- Written by hand, from the standard's examples -------------------------

/// An SSP archive of `files` (name inside -> text) plus the lag FMU as
/// resources/lag.fmu.
fs::path pack(const TempDir& dir, const std::string& name,
              const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::pair<std::string, fs::path>> entries;
  for (const auto& [inside, text] : files) {
    const fs::path p = dir.path() / (name + "-" + std::to_string(entries.size()));
    std::ofstream(p) << text;
    entries.push_back({inside, p});
  }
  entries.push_back({"resources/lag.fmu", test::lag()});
  const fs::path ssp = dir.path() / (name + ".ssp");
  fmu_import::write_zip(ssp, entries);
  return ssp;
}

const char* kHandSsd = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="chain"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="chain" description="two first-order lags in series">
    <ssd:ParameterBindings>
      <ssd:ParameterBinding prefix="second.">
        <ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="system">
            <ssv:Parameters>
              <ssv:Parameter name="gain"><ssv:Real value="3"/></ssv:Parameter>
            </ssv:Parameters>
          </ssv:ParameterSet>
        </ssd:ParameterValues>
      </ssd:ParameterBinding>
      <ssd:ParameterBinding source="resources/override.ssv"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="first" source="resources/lag.fmu">
        <ssd:Connectors>
          <ssd:Connector name="y" kind="output"><ssc:Real unit="one"/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="resources/first.ssv">
            <ssd:ParameterMapping source="resources/rename.ssm"/>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="second" source="resources/lag.fmu" implementation="CoSimulation">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="y" kind="output"/>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="second">
                <ssv:Parameters>
                  <ssv:Parameter name="tau_s"><ssv:Real value="0.25"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="second" startConnector="u" endElement="first" endConnector="y"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:Units>
    <ssc:Unit name="one"><ssc:BaseUnit/></ssc:Unit>
  </ssd:Units>
  <ssd:DefaultExperiment startTime="0" stopTime="1.5"/>
</ssd:SystemStructureDescription>
)";

const char* kFirstSsv = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="first lag">
  <ssv:Parameters>
    <ssv:Parameter name="TimeConstant"><ssv:Real value="0.5" unit="s"/></ssv:Parameter>
    <ssv:Parameter name="Gain"><ssv:Real value="2"/></ssv:Parameter>
    <ssv:Parameter name="y0"><ssv:Real value="0.1"/></ssv:Parameter>
  </ssv:Parameters>
  <ssv:Units>
    <ssc:Unit xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" name="s">
      <ssc:BaseUnit s="1"/>
    </ssc:Unit>
  </ssv:Units>
</ssv:ParameterSet>
)";

const char* kRenameSsm = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssm:ParameterMapping xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping"
    version="1.0">
  <ssm:MappingEntry source="TimeConstant" target="tau_s"/>
  <ssm:MappingEntry source="Gain" target="gain"/>
</ssm:ParameterMapping>
)";

const char* kOverrideSsv = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="system override">
  <ssv:Parameters>
    <ssv:Parameter name="first.y0"><ssv:Real value="0.5"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
)";

std::vector<std::pair<std::string, std::string>> hand_files(const std::string& ssd = kHandSsd,
                                                            const std::string& first = kFirstSsv) {
  return {{"SystemStructure.ssd", ssd},
          {"resources/first.ssv", first},
          {"resources/rename.ssm", kRenameSsm},
          {"resources/override.ssv", kOverrideSsv}};
}

TEST(Ssp, IsolatedComponentsKeepTheirIsolationAndTheirResults) {
  // The twin (60 variables) and a controller in host processes give the
  // in-process run's results bit for bit; the SSP keeps the choice.
  TempDir dir;
  const fs::path examples = examples_copy(dir);
  Config in_process = load_config(examples / "step_response.yaml");
  in_process.stop_time = from_seconds(short_tests() ? 0.1 : 0.5);
  Config isolated = in_process;
  for (ComponentConfig& c : isolated.components) {
    if (c.name == "reference") continue;
    c.isolation = fmu_import::Isolation::kProcess;
    c.call_timeout_s = 120;
  }
  expect_bit_identical(run_to_table(in_process), run_to_table(isolated), "isolated");
  const fs::path ssp = dir.path() / "isolated.ssp";
  write_ssp(isolated, ssp);
  SspPackage package(ssp);
  const Config back = read_ssp(package);
  ASSERT_EQ(back.components.size(), isolated.components.size());
  for (std::size_t k = 0; k < back.components.size(); ++k) {
    EXPECT_EQ(back.components[k].isolation, isolated.components[k].isolation) << k;
    EXPECT_EQ(back.components[k].call_timeout_s, isolated.components[k].call_timeout_s) << k;
  }
}

TEST(Ssp, AHandWrittenSystemRunsWithTheParametersItsSetsAndMappingsGive) {
  TempDir dir;
  SspPackage package(pack(dir, "chain", hand_files()));
  Config config = read_ssp(package);
  EXPECT_EQ(config.stop_time, from_seconds(1.5));
  EXPECT_EQ(config.step_size, from_seconds(0.01));  // the FMU's DefaultExperiment
  ASSERT_EQ(config.connections.size(), 1u);
  EXPECT_EQ(config.connections[0].from, "first.y");  // written end to start: direction from kinds
  EXPECT_EQ(config.connections[0].to, "second.u");
  System system(config);
  std::map<std::string, double> seen;
  CsvTable table;
  RunOptions options;
  options.table = &table;
  options.after_initialisation = [&](System& s) {
    for (const Component& c : s.components()) {
      for (const char* p : {"tau_s", "gain", "y0"})
        seen[c.name + "." + p] = c.instance->get_real(p);
    }
  };
  ASSERT_TRUE(run(system, options).ok);
  // first.ssv through rename.ssm (TimeConstant -> tau_s, Gain -> gain), its
  // y0 overridden at the system level; second: its inline set, the
  // system's prefixed binding, the FMU's start for y0.
  EXPECT_EQ(seen["first.tau_s"], 0.5);
  EXPECT_EQ(seen["first.gain"], 2.0);
  EXPECT_EQ(seen["first.y0"], 0.5);
  EXPECT_EQ(seen["second.tau_s"], 0.25);
  EXPECT_EQ(seen["second.gain"], 3.0);
  EXPECT_EQ(seen["second.y0"], 0.0);
  // And they act: first decays from 0.5 with u = 0 (its y = 0.5 e^{-t/0.5}
  // at the step boundaries, the lag's exact ZOH solution), second follows.
  const std::vector<double>& first_y = table.column("first.y");
  EXPECT_NEAR(first_y.back(), 0.5 * std::exp(-1.5 / 0.5), 1e-9);
}

// ---- Malformed systems ------------------------------------------------------

/// The 1-based line of the first occurrence of `marker` in `text`.
std::size_t line_of(const std::string& text, const std::string& marker) {
  const std::size_t at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  return static_cast<std::size_t>(
             std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) +
         1;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

struct BadCase {
  std::string what;
  std::string from, to;     ///< in the SSD (or in first.ssv when `in_ssv`)
  std::string message;      ///< expected in the error after "FILE:LINE: "
  std::string line_marker;  ///< the line the error names: the first line holding this text
  bool in_ssv = false;
};

TEST(Ssp, MalformedSystemsAreRefusedNamingFileLineAndElement) {
  const std::vector<BadCase> cases{
      {"missing required attribute", "<ssd:Component name=\"first\" source=\"resources/lag.fmu\">",
       "<ssd:Component name=\"first\">", "<ssd:Component>: missing required attribute 'source'",
       "<ssd:Component name=\"first\">"},
      {"wrong child order", "    </ssd:Connections>\n",
       "    </ssd:Connections>\n    <ssd:Elements><ssd:Component name=\"x\" "
       "source=\"resources/lag.fmu\"/></ssd:Elements>\n",
       "<ssd:Elements>: not allowed here", "<ssd:Elements><ssd:Component name=\"x\""},
      {"bad version", "version=\"1.0\" name=\"chain\"", "version=\"2.0\" name=\"chain\"",
       "is not an SSP 1.x version", "<ssd:SystemStructureDescription"},
      {"unknown attribute", "<ssd:System name=\"chain\"",
       "<ssd:System name=\"chain\" colour=\"red\"", "<ssd:System>: unknown attribute 'colour'",
       "<ssd:System name="},
      {"bad boolean", "endConnector=\"y\"/>", "endConnector=\"y\" suppressUnitConversion=\"yes\"/>",
       "is not true, false, 1 or 0", "<ssd:Connection "},
      {"unknown component", "endElement=\"first\"", "endElement=\"third\"",
       "<ssd:Connection>: endElement=\"third\" names no element of the system", "<ssd:Connection "},
      {"dangling connector", "startConnector=\"u\"", "startConnector=\"v\"",
       "startConnector=\"v\" is no connector of 'second'", "<ssd:Connection "},
      {"connector type mismatch", "<ssd:Connector name=\"u\" kind=\"input\"><ssc:Real/>",
       "<ssd:Connector name=\"u\" kind=\"input\"><ssc:Integer/>",
       "<ssc:Integer>: connector 'u' is typed Integer but the FMU's variable is Real",
       "<ssd:Connector name=\"u\""},
      {"connector kind mismatch", "<ssd:Connector name=\"y\" kind=\"output\"/>",
       "<ssd:Connector name=\"y\" kind=\"input\"/>", "kind=\"input\" but y is a output of the FMU",
       "<ssd:Connector name=\"y\" kind=\"input\"/>"},
      {"connector naming nothing", "<ssd:Connector name=\"y\" kind=\"output\"/>",
       "<ssd:Connector name=\"z\" kind=\"output\"/>", "connector 'z' is no variable of",
       "<ssd:Connector name=\"z\""},
      {"undefined unit", "<ssc:Real unit=\"one\"/>", "<ssc:Real unit=\"none\"/>",
       "<ssc:Real>: unit 'none' is not defined in the file's Units", "<ssc:Real unit=\"none\"/>"},
      {"two elements with one name", "<ssd:Component name=\"second\"",
       "<ssd:Component name=\"first\"", "a second element named 'first'",
       "<ssd:Component name=\"first\" source=\"resources/lag.fmu\" implementation"},
      {"parameter matching nothing", "<ssv:Parameter name=\"tau_s\">",
       "<ssv:Parameter name=\"tau\">",
       "<ssv:Parameter>: parameter 'tau' matches no variable of 'second'",
       "<ssv:Parameter name=\"tau\">"},
      {"parameter of the wrong type", "<ssv:Parameter name=\"tau_s\"><ssv:Real value=\"0.25\"/>",
       "<ssv:Parameter name=\"tau_s\"><ssv:Integer value=\"1\"/>",
       "<ssv:Integer>: parameter 'tau_s' is Integer but tau_s is Real",
       "<ssv:Integer value=\"1\"/>"},
      {"nested system", "    </ssd:Elements>",
       "      <ssd:System name=\"inner\"/>\n    </ssd:Elements>",
       "<ssd:System>: nested systems are not supported", "<ssd:System name=\"inner\"/>"},
      {"signal dictionaries", "  </ssd:System>",
       "    <ssd:SignalDictionaries><ssd:SignalDictionary name=\"d\"/></ssd:SignalDictionaries>\n  "
       "</ssd:System>",
       "<ssd:SignalDictionaries>: signal dictionaries are not supported",
       "<ssd:SignalDictionaries>"},
      {"transformation", "endConnector=\"y\"/>",
       "endConnector=\"y\"><ssc:LinearTransformation factor=\"2\"/></ssd:Connection>",
       "<ssc:LinearTransformation>: transformations on connections are not supported",
       "<ssc:LinearTransformation"},
      {"source outside the SSP", "source=\"resources/first.ssv\"", "source=\"../first.ssv\"",
       "source=\"../first.ssv\" leaves the SSP", "source=\"../first.ssv\""},
      {"not well-formed", "</ssd:Connections>", "</ssd:Connection>", "not well-formed XML", ""},
      {"ssv parameter matching nothing", "name=\"Gain\"", "name=\"Gian\"",
       "first.ssv:6: <ssv:Parameter>: parameter 'Gian' matches no variable of 'first'", "", true},
      {"ssv missing value", "<ssv:Real value=\"2\"/>", "<ssv:Real/>",
       "first.ssv:6: <ssv:Real>: missing required attribute 'value'", "", true},
  };
  TempDir dir;
  int n = 0;
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string ssd = c.in_ssv ? kHandSsd : replaced(kHandSsd, c.from, c.to);
    const std::string ssv = c.in_ssv ? replaced(kFirstSsv, c.from, c.to) : kFirstSsv;
    SspPackage package(pack(dir, "bad" + std::to_string(n++), hand_files(ssd, ssv)));
    try {
      (void)read_ssp(package);
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(c.message), std::string::npos) << m;
      if (!c.in_ssv) {
        const std::string where =
            "SystemStructure.ssd:" + (c.line_marker.empty()
                                          ? std::string()
                                          : std::to_string(line_of(ssd, c.line_marker)) + ":");
        EXPECT_NE(m.find(where), std::string::npos) << m << " (expected " << where << ")";
      }
      EXPECT_NE(m.find(package.source().string()), std::string::npos) << m;  // the archive
    }
  }
}

TEST(Ssp, AnArchiveWithoutASystemStructureIsNamed) {
  TempDir dir;
  SspPackage package(pack(dir, "empty", {{"resources/readme.txt", "nothing"}}));
  try {
    (void)read_ssp(package);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no SystemStructure.ssd"), std::string::npos) << e.what();
  }
  const fs::path not_zip = dir.write("junk.ssp", "not a zip");
  EXPECT_THROW(SspPackage{not_zip}, ConfigError);
}

}  // namespace
}  // namespace telecosim::master
