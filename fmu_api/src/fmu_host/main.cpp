/// @file
/// `telecosim-fmu-host LIBRARY PARENT_PID`: runs one isolated FMU instance
/// for the importer (fmu_import/host_process.cpp), which starts it with the
/// shared memory on descriptor 3 and its eventfd on 4 (host_channel.hpp).
/// Not meant to be started by hand.

#include <dlfcn.h>
#include <linux/futex.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "../fmu_import/host_channel.hpp"
#include "telecosim/fmu_import/fmi2_functions.hpp"

// A crash in the FMU must end this process with its signal, for the parent
// to name it, rather than with a sanitizer's report and exit status 1 (in the
// sanitizer build, where our own FMUs run in the host too).
extern "C" __attribute__((visibility("default"), used)) const char* __asan_default_options() {
  return "handle_segv=0:handle_sigbus=0:handle_sigfpe=0:handle_sigill=0:detect_leaks=0";
}

namespace {

using telecosim::fmu_import::Fmi2Functions;
using namespace telecosim::fmu_import::host_channel;

Shared* channel = nullptr;

/// The FMU's logger: records go to the channel's log, replayed by the parent.
void logger(fmi2ComponentEnvironment, fmi2String, fmi2Status status, fmi2String category,
            fmi2String message, ...) {
  va_list args;
  va_start(args, message);
  va_list copy;
  va_copy(copy, args);
  const int length = std::vsnprintf(nullptr, 0, message != nullptr ? message : "", copy);
  va_end(copy);
  std::string text(length > 0 ? static_cast<std::size_t>(length) : 0, '\0');
  if (length > 0) std::vsnprintf(text.data(), text.size() + 1, message, args);
  va_end(args);
  const std::string_view cat = category != nullptr ? category : "";
  const std::uint32_t used = channel->log_used.load();
  const LogRecordHeader h{status, static_cast<std::uint32_t>(cat.size()),
                          static_cast<std::uint32_t>(text.size())};
  const std::size_t bytes = sizeof h + cat.size() + text.size();
  if (used + bytes > kLogBytes) {
    ++channel->log_dropped;
    return;
  }
  unsigned char* at = channel->log + used;
  std::memcpy(at, &h, sizeof h);
  std::memcpy(at + sizeof h, cat.data(), cat.size());
  std::memcpy(at + sizeof h + cat.size(), text.data(), text.size());
  channel->log_used.store(static_cast<std::uint32_t>(used + bytes));
}

void log_error(const std::string& message) {
  logger(nullptr, nullptr, fmi2Error, "logStatusError", "%s", message.c_str());
}

void cpu_relax() {
#if defined(__x86_64__)
  __builtin_ia32_pause();
#endif
}

/// Wait for the request after `seen`: spin, then sleep on the futex, waking
/// each second to end if the parent is gone.
void wait_for_request(std::uint32_t seen, pid_t parent) {
  const auto spin_end = std::chrono::steady_clock::now() + std::chrono::microseconds(50);
  do {
    for (int i = 0; i < 64; ++i) {
      if (channel->request.load() != seen) return;
      cpu_relax();
    }
  } while (std::chrono::steady_clock::now() < spin_end);
  channel->child_sleeping.store(1);
  while (channel->request.load() == seen) {
    const timespec second{1, 0};
    ::syscall(SYS_futex, &channel->request, FUTEX_WAIT, seen, &second, nullptr, 0);
    if (::getppid() != parent) std::_Exit(0);
  }
  channel->child_sleeping.store(0);
}

void send_reply(std::uint32_t sequence) {
  channel->reply.store(sequence);
  if (channel->parent_sleeping.load() != 0) {
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(kWakeFd, &one, sizeof one);
  }
}

/// `count` NUL-terminated strings in `data` from `offset`.
std::vector<fmi2String> strings_at(std::size_t offset, std::size_t count) {
  std::vector<fmi2String> out;
  const char* at = reinterpret_cast<const char*>(channel->data) + offset;
  for (std::size_t i = 0; i < count; ++i) {
    out.push_back(at);
    at += std::strlen(at) + 1;
  }
  return out;
}

/// Write strings into `data` from `offset`; false if they do not fit.
bool put_strings(std::size_t offset, const fmi2String* strings, std::size_t count) {
  unsigned char* at = channel->data + offset;
  for (std::size_t i = 0; i < count; ++i) {
    const char* s = strings[i] != nullptr ? strings[i] : "";
    const std::size_t len = std::strlen(s) + 1;
    if (static_cast<std::size_t>(at - channel->data) + len > kDataBytes) {
      log_error("fmi2GetString: the strings exceed the isolation channel");
      return false;
    }
    std::memcpy(at, s, len);
    at += len;
  }
  return true;
}

class Runner {
 public:
  explicit Runner(const char* library) : library_path_(library) {}

  /// Serve the request in the channel. @return false after fmi2FreeInstance.
  bool serve() {
    Shared& s = *channel;
    const auto* vr = reinterpret_cast<const fmi2ValueReference*>(s.data);
    unsigned char* values = s.data + values_offset(s.count);
    fmi2Status status = fmi2OK;
    switch (s.call) {
      case Call::kInstantiate:
        status = instantiate();
        break;
      case Call::kFreeInstance:
        if (component_ != nullptr) f_.free_instance(component_);
        s.status = fmi2OK;
        return false;
      case Call::kSetDebugLogging: {
        const auto categories = strings_at(0, s.count);
        status = f_.set_debug_logging(component_, static_cast<fmi2Boolean>(s.integer), s.count,
                                      categories.data());
        break;
      }
      case Call::kSetupExperiment:
        status = f_.setup_experiment(component_, (s.integer & 1) != 0, s.reals[0], s.reals[1],
                                     (s.integer & 2) != 0, s.reals[2]);
        break;
      case Call::kEnterInitializationMode:
        status = f_.enter_initialization_mode(component_);
        break;
      case Call::kExitInitializationMode:
        status = f_.exit_initialization_mode(component_);
        break;
      case Call::kTerminate:
        status = f_.terminate(component_);
        break;
      case Call::kReset:
        status = f_.reset(component_);
        break;
      case Call::kGetReal:
        status = f_.get_real(component_, vr, s.count, reinterpret_cast<fmi2Real*>(values));
        break;
      case Call::kGetInteger:
        status = f_.get_integer(component_, vr, s.count, reinterpret_cast<fmi2Integer*>(values));
        break;
      case Call::kGetBoolean:
        status = f_.get_boolean(component_, vr, s.count, reinterpret_cast<fmi2Boolean*>(values));
        break;
      case Call::kGetString: {
        std::vector<fmi2String> out(s.count, nullptr);
        status = f_.get_string(component_, vr, s.count, out.data());
        if (status <= fmi2Warning && !put_strings(values_offset(s.count), out.data(), s.count)) {
          status = fmi2Error;
        }
        break;
      }
      case Call::kSetReal:
        status = f_.set_real(component_, vr, s.count, reinterpret_cast<const fmi2Real*>(values));
        break;
      case Call::kSetInteger:
        status =
            f_.set_integer(component_, vr, s.count, reinterpret_cast<const fmi2Integer*>(values));
        break;
      case Call::kSetBoolean:
        status =
            f_.set_boolean(component_, vr, s.count, reinterpret_cast<const fmi2Boolean*>(values));
        break;
      case Call::kSetString: {
        const auto in = strings_at(values_offset(s.count), s.count);
        status = f_.set_string(component_, vr, s.count, in.data());
        break;
      }
      case Call::kDoStep:
        status =
            f_.do_step(component_, s.reals[0], s.reals[1], static_cast<fmi2Boolean>(s.integer));
        s.prefetched = 0;
        if (status == fmi2OK) read_ahead(s);
        break;
      case Call::kCancelStep:
        status = f_.cancel_step(component_);
        break;
      case Call::kGetStatus: {
        fmi2Status value = fmi2OK;
        status = f_.get_status(component_, static_cast<fmi2StatusKind>(s.integer), &value);
        s.integer = value;
        break;
      }
      case Call::kGetRealStatus:
        status =
            f_.get_real_status(component_, static_cast<fmi2StatusKind>(s.integer), &s.reals[0]);
        break;
      case Call::kGetIntegerStatus: {
        fmi2Integer value = 0;
        status = f_.get_integer_status(component_, static_cast<fmi2StatusKind>(s.integer), &value);
        s.integer = value;
        break;
      }
      case Call::kGetBooleanStatus: {
        fmi2Boolean value = fmi2False;
        status = f_.get_boolean_status(component_, static_cast<fmi2StatusKind>(s.integer), &value);
        s.integer = value;
        break;
      }
      case Call::kGetStringStatus: {
        fmi2String value = nullptr;
        status = f_.get_string_status(component_, static_cast<fmi2StatusKind>(s.integer), &value);
        if (status == fmi2OK && !put_strings(0, &value, 1)) status = fmi2Error;
        break;
      }
      case Call::kGetFmuState:
      case Call::kSetFmuState:
      case Call::kFreeFmuState:
      case Call::kSerializedFmuStateSize:
      case Call::kSerializeFmuState:
      case Call::kDeserializeFmuState:
        status = state_call(s);
        break;
      default:
        log_error("unknown request " + std::to_string(static_cast<std::uint32_t>(s.call)));
        status = fmi2Error;
    }
    s.status = status;
    return true;
  }

 private:
  fmi2Status instantiate() {
    Shared& s = *channel;
    s.handle = 0;
    const auto strings = strings_at(0, 3);  // instance name, GUID, resource location
    // Static constructors of the FMU run here: a crash in one ends this
    // process during fmi2Instantiate, which the parent reports.
    void* library = ::dlopen(library_path_, RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      const char* why = ::dlerror();
      log_error(std::string(library_path_) + ": cannot load the FMU binary: " + (why ? why : "?"));
      return fmi2Error;
    }
    if (const char* missing = telecosim::fmu_import::resolve_fmi2_functions(
            f_, (s.integer & kCanGetAndSetState) != 0, (s.integer & kCanSerializeState) != 0,
            [&](const char* symbol) { return ::dlsym(library, symbol); })) {
      log_error(std::string(library_path_) +
                ": the FMU binary does not export the required function " + missing);
      return fmi2Error;
    }
    if (const char* v = f_.get_version(); std::string_view(v ? v : "") != "2.0") {
      log_error(std::string(library_path_) + ": fmi2GetVersion returns '" + (v ? v : "NULL") +
                "', expected '2.0'");
      return fmi2Error;
    }
    component_ = f_.instantiate(strings[0], fmi2CoSimulation, strings[1], strings[2], &callbacks_,
                                (s.integer & kVisible) != 0, (s.integer & kLoggingOn) != 0);
    if (component_ == nullptr) return fmi2Error;
    s.handle = 1;
    return fmi2OK;
  }

  /// The gets the parent sent with fmi2DoStep (host_channel.hpp); one that
  /// fails or logs is undone (its messages dropped) for the parent to redo.
  void read_ahead(Shared& s) {
    std::uint64_t lists = 0;
    std::memcpy(&lists, s.data, sizeof lists);
    std::size_t at = sizeof lists;
    for (std::uint64_t i = 0; i < lists && i < kMaxPrefetchLists; ++i) {
      PrefetchList h{};
      std::memcpy(&h, s.data + at, sizeof h);
      at += sizeof h;
      const auto* vr = reinterpret_cast<const fmi2ValueReference*>(s.data + at);
      at = (at + h.count * sizeof(fmi2ValueReference) + 7) & ~std::size_t{7};
      unsigned char* values = s.data + at;
      at += h.count * sizeof(double);
      const std::uint32_t log_mark = s.log_used.load();
      const std::uint32_t dropped_mark = s.log_dropped;
      fmi2Status status = fmi2Error;
      if (h.call == Call::kGetReal) {
        status = f_.get_real(component_, vr, h.count, reinterpret_cast<fmi2Real*>(values));
      } else if (h.call == Call::kGetInteger) {
        status = f_.get_integer(component_, vr, h.count, reinterpret_cast<fmi2Integer*>(values));
      } else if (h.call == Call::kGetBoolean) {
        status = f_.get_boolean(component_, vr, h.count, reinterpret_cast<fmi2Boolean*>(values));
      }
      if (status == fmi2OK && s.log_used.load() == log_mark && s.log_dropped == dropped_mark) {
        s.prefetched |= 1u << i;
      } else {
        s.log_used.store(log_mark);
        s.log_dropped = dropped_mark;
      }
    }
  }

  fmi2Status state_call(Shared& s) {
    auto state = reinterpret_cast<fmi2FMUstate>(static_cast<std::uintptr_t>(s.handle));
    fmi2Status status = fmi2Error;
    switch (s.call) {
      case Call::kGetFmuState:
        status = f_.get_fmu_state(component_, &state);
        break;
      case Call::kSetFmuState:
        return f_.set_fmu_state(component_, state);
      case Call::kFreeFmuState:
        status = f_.free_fmu_state(component_, &state);
        break;
      case Call::kSerializedFmuStateSize: {
        std::size_t size = 0;
        status = f_.serialized_fmu_state_size(component_, state, &size);
        s.count = size;
        return status;
      }
      case Call::kSerializeFmuState:
        if (s.count > kDataBytes) {
          log_error("fmi2SerializeFMUstate: the state exceeds the isolation channel");
          return fmi2Error;
        }
        return f_.serialize_fmu_state(component_, state, reinterpret_cast<fmi2Byte*>(s.data),
                                      s.count);
      case Call::kDeserializeFmuState:
        status = f_.deserialize_fmu_state(component_, reinterpret_cast<const fmi2Byte*>(s.data),
                                          s.count, &state);
        break;
      default:
        break;
    }
    s.handle = reinterpret_cast<std::uintptr_t>(state);
    return status;
  }

  const char* library_path_;
  Fmi2Functions f_;
  const fmi2CallbackFunctions callbacks_{logger, std::calloc, std::free, nullptr, nullptr};
  fmi2Component component_ = nullptr;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr,
                 "usage: telecosim-fmu-host LIBRARY PARENT_PID\n"
                 "(started by telecosim for a component with 'isolation: process')\n");
    return 2;
  }
  void* memory = ::mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED, kChannelFd, 0);
  if (memory == MAP_FAILED) {
    std::perror("telecosim-fmu-host: no channel on descriptor 3");
    return 2;
  }
  channel = static_cast<Shared*>(memory);
  const auto parent = static_cast<pid_t>(std::atol(argv[2]));
  Runner runner(argv[1]);
  std::uint32_t seen = 0;
  for (;;) {
    wait_for_request(seen, parent);
    seen = channel->request.load();
    channel->log_used.store(0);
    channel->log_dropped = 0;
    const bool more = runner.serve();
    send_reply(seen);
    // After fmi2FreeInstance: end without running the FMU's static
    // destructors, which can no longer matter to the run.
    if (!more) std::_Exit(0);
  }
}
