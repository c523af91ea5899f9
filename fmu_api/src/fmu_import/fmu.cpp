#include "telecosim/fmu_import/fmu.hpp"

#include <dlfcn.h>
#include <zip.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <system_error>

#include "telecosim/fmu_import/error.hpp"

namespace telecosim::fmu_import {
namespace {

namespace fs = std::filesystem;

/// Largest total unpacked size accepted (a guard against zip bombs).
constexpr std::uint64_t kMaxUnpackedBytes = 4ull << 30;

fs::path make_private_directory(const fs::path& root) {
  std::string pattern = (root / "telecosim-fmu-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw FmuError("cannot create a temporary directory in " + root.string() + ": " +
                   std::generic_category().message(errno));
  }
  return pattern;
}

/// True if an archive entry name stays inside the extraction directory.
bool is_safe_entry(std::string_view name) {
  if (name.empty() || name.front() == '/' || name.find('\\') != std::string_view::npos) {
    return false;
  }
  for (const fs::path& part : fs::path(name)) {
    if (part == "..") return false;
  }
  return true;
}

void unzip(const fs::path& archive, const fs::path& into) {
  int error = 0;
  zip_t* zip = zip_open(archive.c_str(), ZIP_RDONLY, &error);
  if (zip == nullptr) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, error);
    const std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw FmuError(archive.string() + ": not a readable zip archive (" + why + ")");
  }
  std::unique_ptr<zip_t, decltype(&zip_discard)> guard(zip, &zip_discard);
  const zip_int64_t entries = zip_get_num_entries(zip, 0);
  std::uint64_t total = 0;
  std::vector<char> buffer(1 << 16);
  for (zip_int64_t i = 0; i < entries; ++i) {
    zip_stat_t st;
    if (zip_stat_index(zip, static_cast<zip_uint64_t>(i), 0, &st) != 0) {
      throw FmuError(archive.string() + ": cannot read entry " + std::to_string(i));
    }
    const std::string name = st.name;
    if (!is_safe_entry(name)) {
      throw FmuError(archive.string() + ": entry '" + name + "' would be written outside the FMU");
    }
    total += st.size;
    if (total > kMaxUnpackedBytes)
      throw FmuError(archive.string() + ": unpacks to more than 4 GiB");
    const fs::path target = into / name;
    if (name.back() == '/') {
      fs::create_directories(target);
      continue;
    }
    fs::create_directories(target.parent_path());
    std::unique_ptr<zip_file_t, decltype(&zip_fclose)> file(
        zip_fopen_index(zip, static_cast<zip_uint64_t>(i), 0), &zip_fclose);
    if (!file) throw FmuError(archive.string() + ": cannot open entry '" + name + "'");
    std::ofstream out(target, std::ios::binary);
    zip_int64_t n = 0;
    while ((n = zip_fread(file.get(), buffer.data(), buffer.size())) > 0) {
      out.write(buffer.data(), n);
    }
    if (n < 0 || !out) {
      throw FmuError(archive.string() + ": cannot extract entry '" + name + "' to " +
                     target.string());
    }
  }
}

template <typename F>
void resolve(void* library, const fs::path& binary, const char* symbol, F*& slot) {
  dlerror();
  void* address = dlsym(library, symbol);
  if (address == nullptr) {
    throw FmuError(binary.string() + ": the FMU binary does not export the required function " +
                   symbol);
  }
  slot = reinterpret_cast<F*>(address);
}

}  // namespace

std::shared_ptr<const Fmu> Fmu::load(const fs::path& path, const LoadOptions& options) {
  std::shared_ptr<Fmu> fmu(new Fmu());
  fmu->source_ = path;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    fmu->root_ = path;
  } else if (fs::is_regular_file(path, ec)) {
    const fs::path root =
        options.unpack_root.empty() ? fs::temp_directory_path() : options.unpack_root;
    fmu->unpacked_ = make_private_directory(root);
    fmu->root_ = fmu->unpacked_;
    unzip(path, fmu->root_);
  } else {
    throw FmuError(path.string() + ": no such FMU file or directory");
  }

  const fs::path xml = fmu->root_ / "modelDescription.xml";
  if (!fs::is_regular_file(xml, ec)) {
    throw FmuError(path.string() + ": the FMU has no modelDescription.xml");
  }
  fmu->description_ = read_model_description(xml);
  if (const auto problems = check_model_description(fmu->description_); !problems.empty()) {
    std::string message = path.string() + ": modelDescription.xml breaks the FMI 2.0 rules:";
    for (const std::string& p : problems) message += "\n  - " + p;
    throw FmuError(message);
  }

  const std::string& id = fmu->description_.co_simulation.model_identifier;
  const fs::path binary = fmu->root_ / "binaries" / "linux64" / (id + ".so");
  if (!fs::is_regular_file(binary, ec)) {
    throw FmuError(path.string() + ": the FMU has no binary for this platform (expected " +
                   "binaries/linux64/" + id + ".so)");
  }
  fmu->library_ = dlopen(binary.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (fmu->library_ == nullptr) {
    const char* why = dlerror();
    throw FmuError(binary.string() + ": cannot load the FMU binary: " + (why ? why : "?"));
  }
  void* lib = fmu->library_;
  Fmi2Functions& f = fmu->functions_;
  resolve(lib, binary, "fmi2GetTypesPlatform", f.get_types_platform);
  resolve(lib, binary, "fmi2GetVersion", f.get_version);
  resolve(lib, binary, "fmi2SetDebugLogging", f.set_debug_logging);
  resolve(lib, binary, "fmi2Instantiate", f.instantiate);
  resolve(lib, binary, "fmi2FreeInstance", f.free_instance);
  resolve(lib, binary, "fmi2SetupExperiment", f.setup_experiment);
  resolve(lib, binary, "fmi2EnterInitializationMode", f.enter_initialization_mode);
  resolve(lib, binary, "fmi2ExitInitializationMode", f.exit_initialization_mode);
  resolve(lib, binary, "fmi2Terminate", f.terminate);
  resolve(lib, binary, "fmi2Reset", f.reset);
  resolve(lib, binary, "fmi2GetReal", f.get_real);
  resolve(lib, binary, "fmi2GetInteger", f.get_integer);
  resolve(lib, binary, "fmi2GetBoolean", f.get_boolean);
  resolve(lib, binary, "fmi2GetString", f.get_string);
  resolve(lib, binary, "fmi2SetReal", f.set_real);
  resolve(lib, binary, "fmi2SetInteger", f.set_integer);
  resolve(lib, binary, "fmi2SetBoolean", f.set_boolean);
  resolve(lib, binary, "fmi2SetString", f.set_string);
  resolve(lib, binary, "fmi2DoStep", f.do_step);
  resolve(lib, binary, "fmi2CancelStep", f.cancel_step);
  resolve(lib, binary, "fmi2GetStatus", f.get_status);
  resolve(lib, binary, "fmi2GetRealStatus", f.get_real_status);
  resolve(lib, binary, "fmi2GetIntegerStatus", f.get_integer_status);
  resolve(lib, binary, "fmi2GetBooleanStatus", f.get_boolean_status);
  resolve(lib, binary, "fmi2GetStringStatus", f.get_string_status);
  if (fmu->description_.co_simulation.can_get_and_set_fmu_state) {
    resolve(lib, binary, "fmi2GetFMUstate", f.get_fmu_state);
    resolve(lib, binary, "fmi2SetFMUstate", f.set_fmu_state);
    resolve(lib, binary, "fmi2FreeFMUstate", f.free_fmu_state);
  }
  if (fmu->description_.co_simulation.can_serialize_fmu_state) {
    resolve(lib, binary, "fmi2SerializedFMUstateSize", f.serialized_fmu_state_size);
    resolve(lib, binary, "fmi2SerializeFMUstate", f.serialize_fmu_state);
    resolve(lib, binary, "fmi2DeSerializeFMUstate", f.deserialize_fmu_state);
  }
  if (const char* version = f.get_version(); std::string_view(version ? version : "") != "2.0") {
    throw FmuError(binary.string() + ": fmi2GetVersion returns '" +
                   std::string(version ? version : "NULL") + "', expected '2.0'");
  }
  return fmu;
}

Fmu::~Fmu() {
  if (library_ != nullptr) dlclose(library_);
  if (!unpacked_.empty()) {
    std::error_code ec;
    fs::remove_all(unpacked_, ec);  // best effort; nothing useful to do on failure
  }
}

}  // namespace telecosim::fmu_import
