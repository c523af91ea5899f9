#pragma once
/// @file
/// The browser view of runs: one self-contained HTML page (the bundled
/// viewer, the URDF and the run's columns inlined) that shows the machine
/// in 3D with its plots. The live server serves the same page without rows
/// and streams them (live_server.hpp).

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "telecosim/master/csv_table.hpp"

namespace telecosim::view {

/// What the page draws besides the runs.
struct Machine {
  std::filesystem::path urdf;  ///< the robot; its joints are matched to the columns
  double hook_to_panel_centre_m = 0.8;
  std::array<double, 3> panel_size_m{6.0, 1.2, 0.1};
};

/// The machine of the twin's parameter file: its URDF (the file next to
/// it, as the twin FMU loads them) and the panel's size.
[[nodiscard]] Machine machine_from_twin(const std::filesystem::path& urdf,
                                        const std::filesystem::path& twin_parameters);

/// A run to show: its columns and a name for the page.
struct RunTable {
  std::string name;
  std::filesystem::path file;  ///< named in messages
  master::CsvTable table;
};

/// One term of a joint's value: factor x column.
struct PoseTerm {
  std::string column;
  double factor = 1;
};

/// The columns of one axis the page plots.
struct AxisColumns {
  std::string name;       ///< slew, luff, ...
  std::string q;          ///< measured position
  std::string ref;        ///< reference, or ""
  std::string cmd;        ///< drive command, or ""
  std::string saturated;  ///< saturation flag, or ""
  std::string link;       ///< the URDF link the axis moves (drawn red when saturated)
};

/// Where the page finds everything in a run's columns.
struct RunLayout {
  std::map<std::string, std::vector<PoseTerm>> pose;      ///< movable URDF joint -> terms
  std::map<std::string, std::vector<PoseTerm>> ref_pose;  ///< empty: no reference
  std::vector<AxisColumns> axes;
  std::string fault, payload;        ///< or ""
  std::array<std::string, 2> swing;  ///< the payload's sway angles, or ""
};

/// How the page finds the machine's pose in a run's columns: each movable
/// URDF joint from `<component>.joint.<joint>` columns, or else from the
/// axis columns `<component>.q.<axis>` (the telescope's stages share the
/// extension equally, as the twin starts them); the reference pose from
/// `ref.<axis>` the same way.
/// @throws std::runtime_error naming the file and what is missing or
///   foreign: a joint column for a joint the URDF does not have, a URDF
///   joint without a column, or neither joint nor axis columns.
[[nodiscard]] RunLayout layout(const RunTable& run, const Machine& machine);

/// The HTML page for `runs` (two or more are drawn side by side and
/// overlaid in the plots). With `live`, the first run's columns are left
/// out and the page subscribes to `events` on its own origin instead.
[[nodiscard]] std::string page(const std::vector<RunTable>& runs, const Machine& machine,
                               const std::string& title, bool live = false);

/// The viewer's script, bundled at build time (web/build.mjs).
[[nodiscard]] std::string_view bundle();

}  // namespace telecosim::view
