#include "host_process.hpp"

#include <fcntl.h>
#include <linux/futex.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/eventfd.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "host_channel.hpp"

extern char** environ;

namespace telecosim::fmu_import::host_process {
namespace {

namespace fs = std::filesystem;
using host_channel::Call;
using host_channel::Shared;
using Clock = std::chrono::steady_clock;

/// How long a side spins before it sleeps: longer than a typical call
/// (a get or set of a few dozen values, a fast step) takes to be answered.
constexpr auto kSpin = std::chrono::microseconds(50);

void cpu_relax() {
#if defined(__x86_64__)
  __builtin_ia32_pause();
#endif
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

std::string signal_text(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  const char* description = sigdescr_np(sig);
  return "signal " + std::to_string(sig) + " (" + (abbrev ? "SIG" + std::string(abbrev) : "?") +
         ": " + (description ? description : "unknown") + ")";
}

/// The parent's handle of one host process: what its fmi2Component points to.
class Host {
 public:
  Host(const fmi2CallbackFunctions* callbacks, std::string name, double timeout_s)
      : callbacks_(callbacks), name_(std::move(name)), timeout_s_(timeout_s) {}
  Host(const Host&) = delete;
  Host& operator=(const Host&) = delete;
  ~Host() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      reap();
    }
    if (shared_ != nullptr) ::munmap(shared_, sizeof(Shared));
    for (int fd : {memory_fd_, wake_fd_, pid_fd_}) {
      if (fd >= 0) ::close(fd);
    }
  }

  /// Create the shared memory and start the child with fmi2Instantiate as its
  /// first request. @return false after logging why.
  bool start(const fs::path& binary, fmi2String guid, fmi2String resource_location,
             std::int64_t flags) {
    // Above the standard descriptors, so that dup2 onto 3 and 4 in the child
    // always makes a copy without close-on-exec.
    memory_fd_ = raise_fd(::memfd_create("telecosim-fmu-host", MFD_CLOEXEC));
    if (memory_fd_ < 0 || ::ftruncate(memory_fd_, sizeof(Shared)) != 0) {
      return system_failed("shared memory");
    }
    void* memory =
        ::mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED, memory_fd_, 0);
    if (memory == MAP_FAILED) return system_failed("mmap");
    shared_ = new (memory) Shared;  // default-initialised: `log` and `data` stay untouched
    wake_fd_ = raise_fd(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK));
    if (wake_fd_ < 0) return system_failed("eventfd");

    std::string strings;
    for (const char* s : {name_.c_str(), guid, resource_location}) {
      strings += s != nullptr ? s : "";
      strings += '\0';
    }
    if (!fits(strings.size(), "fmi2Instantiate")) return false;
    std::memcpy(shared_->data, strings.data(), strings.size());
    shared_->call = Call::kInstantiate;
    shared_->integer = flags;
    shared_->request.store(++sequence_);

    const fs::path exe = host_executable();
    const std::string parent = std::to_string(::getpid());
    const std::string library = binary.string();
    const std::string program = exe.string();
    char* argv[] = {const_cast<char*>(program.c_str()), const_cast<char*>(library.c_str()),
                    const_cast<char*>(parent.c_str()), nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, memory_fd_, host_channel::kChannelFd);
    posix_spawn_file_actions_adddup2(&actions, wake_fd_, host_channel::kWakeFd);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    // Its own process group: Ctrl-C reaches the master, which ends the run
    // and frees this instance, not the child directly. Default dispositions
    // and an empty mask whatever the master's handlers are.
    sigset_t none, all;
    sigemptyset(&none);
    sigfillset(&all);
    posix_spawnattr_setflags(
        &attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    posix_spawnattr_setpgroup(&attributes, 0);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &all);
    const int spawned = ::posix_spawn(&pid_, program.c_str(), &actions, &attributes, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    if (spawned != 0) {
      pid_ = -1;
      log(fmi2Error, "cannot start the FMU host " + program + ": " + std::strerror(spawned));
      return false;
    }
    pid_fd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
    if (pid_fd_ < 0) return system_failed("pidfd_open");
    if (!wait_for_reply("fmi2Instantiate")) return false;
    replay_log();
    return shared_->status == fmi2OK && shared_->handle != 0;
  }

  [[nodiscard]] Shared& shared() { return *shared_; }

  /// Whether `bytes` fit the data area; logs an error naming `function` if not.
  bool fits(std::size_t bytes, const char* function) {
    if (bytes <= host_channel::kDataBytes) return true;
    log(fmi2Error, std::string(function) + " of '" + name_ + "': " + std::to_string(bytes) +
                       " bytes of arguments exceed the isolation channel's " +
                       std::to_string(host_channel::kDataBytes) + " bytes");
    return false;
  }

  /// A get answered from the values the child read ahead with the last
  /// step, if it asks for exactly one of those lists. @return whether it was.
  bool take_prefetched(Call call, const fmi2ValueReference vr[], std::size_t n, void* values,
                       std::size_t value_bytes) {
    if (!prefetched_) return false;
    for (const Ahead& a : offered_) {
      if (a.ready && a.matches(call, vr, n)) {
        std::memcpy(values, shared_->data + a.values_at, n * value_bytes);
        remember(call, vr, n);
        return true;
      }
    }
    return false;
  }

  /// A get made since the last step: read it ahead with the next one.
  void remember(Call call, const fmi2ValueReference vr[], std::size_t n) {
    if (n == 0 || n > host_channel::kMaxPrefetchValues ||
        wanted_.size() == host_channel::kMaxPrefetchLists) {
      return;
    }
    for (const Ahead& a : wanted_) {
      if (a.matches(call, vr, n)) return;
    }
    wanted_.push_back({call, std::vector<fmi2ValueReference>(vr, vr + n)});
  }

  /// Run `call` in the child with the arguments already in shared().
  fmi2Status call(Call call, const char* function) {
    prefetched_ = false;  // the request overwrites `data`, the call may change outputs
    if (call == Call::kDoStep) offer_read_ahead();
    if (dead_) {
      log(fmi2Fatal, std::string(function) + " of '" + name_ + "' not called: " + death_);
      return fmi2Fatal;
    }
    shared_->call = call;
    shared_->request.store(++sequence_);
    if (shared_->child_sleeping.load() != 0) {
      ::syscall(SYS_futex, &shared_->request, FUTEX_WAKE, 1, nullptr, nullptr, 0);
    }
    if (!wait_for_reply(function)) return fmi2Fatal;
    replay_log();
    // The child's memory is the FMU's: never trust what it wrote.
    const std::int32_t status = shared_->status;
    if (call == Call::kDoStep && status == fmi2OK) {
      for (std::size_t i = 0; i < offered_.size(); ++i)
        offered_[i].ready = (shared_->prefetched >> i & 1u) != 0;
      prefetched_ = true;
    }
    return status >= fmi2OK && status <= fmi2Pending ? static_cast<fmi2Status>(status) : fmi2Fatal;
  }

  /// fmi2FreeInstance: the child frees, answers and exits.
  void free_instance() {
    if (!dead_) call(Call::kFreeInstance, "fmi2FreeInstance");
    if (pid_ > 0 && !dead_) {
      pollfd exited{pid_fd_, POLLIN, 0};
      const timespec limit = to_timespec(std::chrono::duration<double>(timeout_s_));
      while (::ppoll(&exited, 1, &limit, nullptr) < 0 && errno == EINTR) {
      }
      if ((exited.revents & POLLIN) == 0) ::kill(pid_, SIGKILL);
      reap();
    }
  }

  /// Pass a message to the parent's logger, as the FMU's own would be.
  void log(fmi2Status status, const std::string& message) const {
    if (callbacks_ != nullptr && callbacks_->logger != nullptr) {
      callbacks_->logger(callbacks_->componentEnvironment, name_.c_str(), status,
                         status >= fmi2Error ? "logStatusError" : "logStatusWarning", "%s",
                         message.c_str());
    }
  }

  /// fmi2GetString results, valid until the next call (FMI 2.0, 2.1.7).
  std::vector<std::string> strings;

 private:
  static int raise_fd(int fd) {
    if (fd < 0) return fd;
    const int high = ::fcntl(fd, F_DUPFD_CLOEXEC, 10);
    ::close(fd);
    return high;
  }

  static timespec to_timespec(std::chrono::duration<double> d) {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(d).count();
    return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  }

  bool system_failed(const char* what) {
    log(fmi2Error,
        "cannot start the host process of '" + name_ + "': " + what + ": " + std::strerror(errno));
    return false;
  }

  /// Put the gets made since the last step into `data` (host_channel.hpp).
  void offer_read_ahead() {
    offered_ = std::move(wanted_);
    wanted_.clear();
    std::size_t at = sizeof(std::uint64_t);
    for (Ahead& a : offered_) {
      const host_channel::PrefetchList h{a.call, static_cast<std::uint32_t>(a.vrs.size())};
      std::memcpy(shared_->data + at, &h, sizeof h);
      at += sizeof h;
      std::memcpy(shared_->data + at, a.vrs.data(), a.vrs.size() * sizeof(fmi2ValueReference));
      at = (at + a.vrs.size() * sizeof(fmi2ValueReference) + 7) & ~std::size_t{7};
      a.values_at = at;
      a.ready = false;
      at += a.vrs.size() * sizeof(double);
    }
    const std::uint64_t lists = offered_.size();
    std::memcpy(shared_->data, &lists, sizeof lists);
  }

  bool answered() const { return shared_->reply.load() == sequence_; }

  /// Spin, then sleep until the reply, the child's end or the timeout.
  bool wait_for_reply(const char* function) {
    const auto spin_end = Clock::now() + kSpin;
    do {
      for (int i = 0; i < 64; ++i) {
        if (answered()) return true;
        cpu_relax();
      }
    } while (Clock::now() < spin_end);
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s_);
    shared_->parent_sleeping.store(1);
    for (;;) {
      if (answered()) break;
      const auto left = deadline - Clock::now();
      if (left <= Clock::duration::zero()) {
        shared_->parent_sleeping.store(0);
        ::kill(pid_, SIGKILL);
        reap();
        end(std::string(function) + " of '" + name_ + "' did not return within " +
            seconds_text(timeout_s_) + " (call_timeout_s): its host process was killed");
        return false;
      }
      const timespec wait = to_timespec(left);
      pollfd fds[2] = {{wake_fd_, POLLIN, 0}, {pid_fd_, POLLIN, 0}};
      if (::ppoll(fds, 2, &wait, nullptr) < 0) continue;  // EINTR: the run decides after the call
      if ((fds[0].revents & POLLIN) != 0) {
        std::uint64_t wakes = 0;
        [[maybe_unused]] const ssize_t n = ::read(wake_fd_, &wakes, sizeof wakes);
      }
      if ((fds[1].revents & POLLIN) != 0 && !answered()) {
        shared_->parent_sleeping.store(0);
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        const std::string how =
            WIFSIGNALED(status) ? "was killed by " + signal_text(WTERMSIG(status))
            : WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                : "ended";
        end("the host process of '" + name_ + "' " + how + " during " + function);
        return false;
      }
    }
    shared_->parent_sleeping.store(0);
    return true;
  }

  /// The child is gone: say what the FMU logged last, then why.
  void end(const std::string& why) {
    replay_log();
    dead_ = true;
    death_ = why;
    log(fmi2Fatal, why);
  }

  void reap() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }

  /// Hand the records the child logged during the call to the parent's logger.
  void replay_log() {
    const std::size_t used =
        std::min<std::size_t>(shared_->log_used.load(), host_channel::kLogBytes);
    std::size_t at = 0;
    while (at + sizeof(host_channel::LogRecordHeader) <= used) {
      host_channel::LogRecordHeader h{};
      std::memcpy(&h, shared_->log + at, sizeof h);
      at += sizeof h;
      if (std::size_t{h.category_bytes} + h.message_bytes > used - at) break;
      const std::string category(reinterpret_cast<const char*>(shared_->log + at),
                                 h.category_bytes);
      const std::string message(reinterpret_cast<const char*>(shared_->log + at + h.category_bytes),
                                h.message_bytes);
      at += std::size_t{h.category_bytes} + h.message_bytes;
      const fmi2Status status = h.status >= fmi2OK && h.status <= fmi2Pending
                                    ? static_cast<fmi2Status>(h.status)
                                    : fmi2Error;
      if (callbacks_ != nullptr && callbacks_->logger != nullptr) {
        callbacks_->logger(callbacks_->componentEnvironment, name_.c_str(), status,
                           category.c_str(), "%s", message.c_str());
      }
    }
    if (shared_->log_dropped > 0) {
      log(fmi2Warning, std::to_string(shared_->log_dropped) +
                           " messages of the FMU did not fit the isolation channel's log");
    }
  }

  /// One get to read ahead: its function, references and, once the child
  /// has read it, where its values are in `data`.
  struct Ahead {
    Call call;
    std::vector<fmi2ValueReference> vrs;
    std::size_t values_at = 0;
    bool ready = false;
    bool matches(Call c, const fmi2ValueReference vr[], std::size_t n) const {
      return c == call && n == vrs.size() && std::equal(vrs.begin(), vrs.end(), vr);
    }
  };

  const fmi2CallbackFunctions* callbacks_;
  std::string name_;
  std::vector<Ahead> wanted_;   ///< gets since the last step
  std::vector<Ahead> offered_;  ///< the gets sent with the last step
  bool prefetched_ = false;     ///< offered_'s ready values are in `data`
  double timeout_s_;
  Shared* shared_ = nullptr;
  int memory_fd_ = -1;
  int wake_fd_ = -1;
  int pid_fd_ = -1;
  pid_t pid_ = -1;
  std::uint32_t sequence_ = 0;
  bool dead_ = false;
  std::string death_;
};

Host& host(fmi2Component c) { return *static_cast<Host*>(c); }

/// `count` value references into `data`, then `values_bytes` after them.
bool put_references(Host& h, const fmi2ValueReference vr[], std::size_t count,
                    std::size_t values_bytes, const char* function) {
  if (!h.fits(host_channel::values_offset(count) + values_bytes, function)) return false;
  if (count > 0) std::memcpy(h.shared().data, vr, count * sizeof(fmi2ValueReference));
  h.shared().count = count;
  return true;
}

template <typename T, Call kCall>
fmi2Status get_values(fmi2Component c, const fmi2ValueReference vr[], std::size_t n, T values[],
                      const char* function) {
  Host& h = host(c);
  if (h.take_prefetched(kCall, vr, n, values, sizeof(T))) return fmi2OK;
  if (!put_references(h, vr, n, n * sizeof(T), function)) return fmi2Error;
  const fmi2Status status = h.call(kCall, function);
  if ((status == fmi2OK || status == fmi2Warning) && n > 0) {
    std::memcpy(values, h.shared().data + host_channel::values_offset(n), n * sizeof(T));
  }
  if (status == fmi2OK) h.remember(kCall, vr, n);
  return status;
}

template <typename T, Call kCall>
fmi2Status set_values(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                      const T values[], const char* function) {
  Host& h = host(c);
  if (!put_references(h, vr, n, n * sizeof(T), function)) return fmi2Error;
  if (n > 0) std::memcpy(h.shared().data + host_channel::values_offset(n), values, n * sizeof(T));
  return h.call(kCall, function);
}

/// NUL-terminated strings into `data` from `offset`; `count` is theirs.
bool put_strings(Host& h, std::size_t offset, const fmi2String strings[], std::size_t n,
                 const char* function) {
  std::size_t bytes = offset;
  for (std::size_t i = 0; i < n; ++i) bytes += std::strlen(strings[i] ? strings[i] : "") + 1;
  if (!h.fits(bytes, function)) return false;
  auto* out = h.shared().data + offset;
  for (std::size_t i = 0; i < n; ++i) {
    const char* s = strings[i] ? strings[i] : "";
    const std::size_t len = std::strlen(s) + 1;
    std::memcpy(out, s, len);
    out += len;
  }
  return true;
}

/// `n` strings the child wrote into `data` from `offset`, kept in h.strings.
bool take_strings(Host& h, std::size_t offset, std::size_t n, fmi2String out[]) {
  h.strings.clear();
  const auto* at = reinterpret_cast<const char*>(h.shared().data) + offset;
  const auto* end = reinterpret_cast<const char*>(h.shared().data) + host_channel::kDataBytes;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t len = ::strnlen(at, static_cast<std::size_t>(end - at));
    if (at + len == end) return false;
    h.strings.emplace_back(at, len);
    at += len + 1;
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = h.strings[i].c_str();
  return true;
}

fmi2Status simple(fmi2Component c, Call call, const char* function) {
  return host(c).call(call, function);
}

const char* types_platform() { return fmi2TypesPlatform; }
const char* version() { return "2.0"; }

fmi2Status set_debug_logging(fmi2Component c, fmi2Boolean on, std::size_t n,
                             const fmi2String categories[]) {
  Host& h = host(c);
  if (!put_strings(h, 0, categories, n, "fmi2SetDebugLogging")) return fmi2Error;
  h.shared().integer = on;
  h.shared().count = n;
  return h.call(Call::kSetDebugLogging, "fmi2SetDebugLogging");
}

void free_instance(fmi2Component c) {
  if (c == nullptr) return;
  std::unique_ptr<Host> h(&host(c));
  h->free_instance();
}

fmi2Status setup_experiment(fmi2Component c, fmi2Boolean tolerance_defined, fmi2Real tolerance,
                            fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop) {
  Shared& s = host(c).shared();
  s.reals[0] = tolerance;
  s.reals[1] = start;
  s.reals[2] = stop;
  s.integer = (tolerance_defined ? 1 : 0) | (stop_defined ? 2 : 0);
  return simple(c, Call::kSetupExperiment, "fmi2SetupExperiment");
}

fmi2Status enter_initialization_mode(fmi2Component c) {
  return simple(c, Call::kEnterInitializationMode, "fmi2EnterInitializationMode");
}
fmi2Status exit_initialization_mode(fmi2Component c) {
  return simple(c, Call::kExitInitializationMode, "fmi2ExitInitializationMode");
}
fmi2Status terminate(fmi2Component c) { return simple(c, Call::kTerminate, "fmi2Terminate"); }
fmi2Status reset(fmi2Component c) { return simple(c, Call::kReset, "fmi2Reset"); }

fmi2Status get_real(fmi2Component c, const fmi2ValueReference vr[], std::size_t n, fmi2Real v[]) {
  return get_values<fmi2Real, Call::kGetReal>(c, vr, n, v, "fmi2GetReal");
}
fmi2Status get_integer(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                       fmi2Integer v[]) {
  return get_values<fmi2Integer, Call::kGetInteger>(c, vr, n, v, "fmi2GetInteger");
}
fmi2Status get_boolean(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                       fmi2Boolean v[]) {
  return get_values<fmi2Boolean, Call::kGetBoolean>(c, vr, n, v, "fmi2GetBoolean");
}
fmi2Status set_real(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                    const fmi2Real v[]) {
  return set_values<fmi2Real, Call::kSetReal>(c, vr, n, v, "fmi2SetReal");
}
fmi2Status set_integer(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                       const fmi2Integer v[]) {
  return set_values<fmi2Integer, Call::kSetInteger>(c, vr, n, v, "fmi2SetInteger");
}
fmi2Status set_boolean(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                       const fmi2Boolean v[]) {
  return set_values<fmi2Boolean, Call::kSetBoolean>(c, vr, n, v, "fmi2SetBoolean");
}

fmi2Status get_string(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                      fmi2String v[]) {
  Host& h = host(c);
  if (!put_references(h, vr, n, 0, "fmi2GetString")) return fmi2Error;
  const fmi2Status status = h.call(Call::kGetString, "fmi2GetString");
  if ((status == fmi2OK || status == fmi2Warning) &&
      !take_strings(h, host_channel::values_offset(n), n, v)) {
    h.log(fmi2Error, "fmi2GetString: the host process returned unterminated strings");
    return fmi2Error;
  }
  return status;
}

fmi2Status set_string(fmi2Component c, const fmi2ValueReference vr[], std::size_t n,
                      const fmi2String v[]) {
  Host& h = host(c);
  if (!put_references(h, vr, n, 0, "fmi2SetString") ||
      !put_strings(h, host_channel::values_offset(n), v, n, "fmi2SetString")) {
    return fmi2Error;
  }
  return h.call(Call::kSetString, "fmi2SetString");
}

fmi2Status do_step(fmi2Component c, fmi2Real t, fmi2Real step, fmi2Boolean no_prior_state) {
  Shared& s = host(c).shared();
  s.reals[0] = t;
  s.reals[1] = step;
  s.integer = no_prior_state;
  return simple(c, Call::kDoStep, "fmi2DoStep");
}

fmi2Status cancel_step(fmi2Component c) { return simple(c, Call::kCancelStep, "fmi2CancelStep"); }

template <Call kCall>
fmi2Status status_query(fmi2Component c, fmi2StatusKind kind, const char* function) {
  host(c).shared().integer = kind;
  return simple(c, kCall, function);
}

fmi2Status get_status(fmi2Component c, const fmi2StatusKind kind, fmi2Status* value) {
  const fmi2Status status = status_query<Call::kGetStatus>(c, kind, "fmi2GetStatus");
  const std::int64_t v = host(c).shared().integer;
  if (status == fmi2OK)
    *value = v >= fmi2OK && v <= fmi2Pending ? static_cast<fmi2Status>(v) : fmi2Fatal;
  return status;
}
fmi2Status get_real_status(fmi2Component c, const fmi2StatusKind kind, fmi2Real* value) {
  const fmi2Status status = status_query<Call::kGetRealStatus>(c, kind, "fmi2GetRealStatus");
  if (status == fmi2OK) *value = host(c).shared().reals[0];
  return status;
}
fmi2Status get_integer_status(fmi2Component c, const fmi2StatusKind kind, fmi2Integer* value) {
  const fmi2Status status = status_query<Call::kGetIntegerStatus>(c, kind, "fmi2GetIntegerStatus");
  if (status == fmi2OK) *value = static_cast<fmi2Integer>(host(c).shared().integer);
  return status;
}
fmi2Status get_boolean_status(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean* value) {
  const fmi2Status status = status_query<Call::kGetBooleanStatus>(c, kind, "fmi2GetBooleanStatus");
  if (status == fmi2OK) *value = host(c).shared().integer != 0 ? fmi2True : fmi2False;
  return status;
}
fmi2Status get_string_status(fmi2Component c, const fmi2StatusKind kind, fmi2String* value) {
  const fmi2Status status = status_query<Call::kGetStringStatus>(c, kind, "fmi2GetStringStatus");
  if (status == fmi2OK && !take_strings(host(c), 0, 1, value)) return fmi2Error;
  return status;
}

// A state is the child's fmi2FMUstate pointer, carried as a number and never
// dereferenced here.
fmi2Status get_fmu_state(fmi2Component c, fmi2FMUstate* state) {
  host(c).shared().handle = reinterpret_cast<std::uintptr_t>(*state);
  const fmi2Status status = simple(c, Call::kGetFmuState, "fmi2GetFMUstate");
  if (status == fmi2OK) *state = reinterpret_cast<fmi2FMUstate>(host(c).shared().handle);
  return status;
}
fmi2Status set_fmu_state(fmi2Component c, fmi2FMUstate state) {
  host(c).shared().handle = reinterpret_cast<std::uintptr_t>(state);
  return simple(c, Call::kSetFmuState, "fmi2SetFMUstate");
}
fmi2Status free_fmu_state(fmi2Component c, fmi2FMUstate* state) {
  host(c).shared().handle = reinterpret_cast<std::uintptr_t>(*state);
  const fmi2Status status = simple(c, Call::kFreeFmuState, "fmi2FreeFMUstate");
  *state = nullptr;
  return status;
}
fmi2Status serialized_fmu_state_size(fmi2Component c, fmi2FMUstate state, std::size_t* size) {
  host(c).shared().handle = reinterpret_cast<std::uintptr_t>(state);
  const fmi2Status status = simple(c, Call::kSerializedFmuStateSize, "fmi2SerializedFMUstateSize");
  if (status == fmi2OK) *size = host(c).shared().count;
  return status;
}
fmi2Status serialize_fmu_state(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[],
                               std::size_t size) {
  Host& h = host(c);
  if (!h.fits(size, "fmi2SerializeFMUstate")) return fmi2Error;
  h.shared().handle = reinterpret_cast<std::uintptr_t>(state);
  h.shared().count = size;
  const fmi2Status status = h.call(Call::kSerializeFmuState, "fmi2SerializeFMUstate");
  if (status == fmi2OK && size > 0) std::memcpy(bytes, h.shared().data, size);
  return status;
}
fmi2Status deserialize_fmu_state(fmi2Component c, const fmi2Byte bytes[], std::size_t size,
                                 fmi2FMUstate* state) {
  Host& h = host(c);
  if (!h.fits(size, "fmi2DeSerializeFMUstate")) return fmi2Error;
  if (size > 0) std::memcpy(h.shared().data, bytes, size);
  h.shared().count = size;
  h.shared().handle = reinterpret_cast<std::uintptr_t>(*state);
  const fmi2Status status = h.call(Call::kDeserializeFmuState, "fmi2DeSerializeFMUstate");
  if (status == fmi2OK) *state = reinterpret_cast<fmi2FMUstate>(h.shared().handle);
  return status;
}

}  // namespace

Fmi2Functions forwarding_functions(const CoSimulationCapabilities& cs) {
  Fmi2Functions f;
  f.get_types_platform = types_platform;
  f.get_version = version;
  f.set_debug_logging = set_debug_logging;
  f.free_instance = free_instance;
  f.setup_experiment = setup_experiment;
  f.enter_initialization_mode = enter_initialization_mode;
  f.exit_initialization_mode = exit_initialization_mode;
  f.terminate = terminate;
  f.reset = reset;
  f.get_real = get_real;
  f.get_integer = get_integer;
  f.get_boolean = get_boolean;
  f.get_string = get_string;
  f.set_real = set_real;
  f.set_integer = set_integer;
  f.set_boolean = set_boolean;
  f.set_string = set_string;
  f.do_step = do_step;
  f.cancel_step = cancel_step;
  f.get_status = get_status;
  f.get_real_status = get_real_status;
  f.get_integer_status = get_integer_status;
  f.get_boolean_status = get_boolean_status;
  f.get_string_status = get_string_status;
  if (cs.can_get_and_set_fmu_state) {
    f.get_fmu_state = get_fmu_state;
    f.set_fmu_state = set_fmu_state;
    f.free_fmu_state = free_fmu_state;
  }
  if (cs.can_serialize_fmu_state) {
    f.serialized_fmu_state_size = serialized_fmu_state_size;
    f.serialize_fmu_state = serialize_fmu_state;
    f.deserialize_fmu_state = deserialize_fmu_state;
  }
  return f;
}

fmi2Component instantiate(const Fmu& fmu, fmi2String instance_name, fmi2String guid,
                          fmi2String resource_location, const fmi2CallbackFunctions* callbacks,
                          bool visible, bool logging_on, double call_timeout_s) {
  auto h = std::make_unique<Host>(callbacks, instance_name ? instance_name : "", call_timeout_s);
  const auto& cs = fmu.description().co_simulation;
  const std::int64_t flags = (visible ? host_channel::kVisible : 0) |
                             (logging_on ? host_channel::kLoggingOn : 0) |
                             (cs.can_get_and_set_fmu_state ? host_channel::kCanGetAndSetState : 0) |
                             (cs.can_serialize_fmu_state ? host_channel::kCanSerializeState : 0);
  if (!h->start(fmu.binary(), guid, resource_location, flags)) return nullptr;
  return h.release();
}

fs::path host_executable() {
  if (const char* chosen = std::getenv("TELECOSIM_FMU_HOST"); chosen != nullptr && *chosen != 0) {
    return chosen;
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = self.parent_path() / "telecosim-fmu-host";
    if (fs::is_regular_file(beside, ec)) return beside;
  }
  return TELECOSIM_FMU_HOST_PATH;
}

}  // namespace telecosim::fmu_import::host_process
