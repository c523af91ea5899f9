#pragma once
/// @file
/// The shared memory between the importer and `telecosim-fmu-host`, the
/// child process that runs one isolated FMU instance.
///
/// One call at a time. The parent writes a request (`call`, arguments,
/// `data`) and bumps `request`; the child runs the fmi2 function, writes the
/// results and the status and bumps `reply`. Each side spins a few tens of
/// microseconds (most calls are answered within that), then sleeps: the child
/// on a futex on `request`, the parent in ppoll() on an eventfd and the
/// child's pidfd, so that a child that dies wakes it as surely as one that
/// answers. A side makes the wake-up system call only when the other said it
/// sleeps (`child_sleeping` / `parent_sleeping`); both the flag and the
/// counter are sequentially consistent, so a wake-up is never lost.
///
/// Messages the FMU logs during a call are appended to `log` and replayed to
/// the parent's logger when the call returns (or the child dies).

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace telecosim::fmu_import::host_channel {

/// The fmi2 function a request stands for.
enum class Call : std::uint32_t {
  kInstantiate = 1,
  kFreeInstance,
  kSetDebugLogging,
  kSetupExperiment,
  kEnterInitializationMode,
  kExitInitializationMode,
  kTerminate,
  kReset,
  kGetReal,
  kGetInteger,
  kGetBoolean,
  kGetString,
  kSetReal,
  kSetInteger,
  kSetBoolean,
  kSetString,
  kDoStep,
  kCancelStep,
  kGetStatus,
  kGetRealStatus,
  kGetIntegerStatus,
  kGetBooleanStatus,
  kGetStringStatus,
  kGetFmuState,
  kSetFmuState,
  kFreeFmuState,
  kSerializedFmuStateSize,
  kSerializeFmuState,
  kDeserializeFmuState,
};

/// Flags of kInstantiate's `integer`.
inline constexpr std::int64_t kVisible = 1, kLoggingOn = 2, kCanGetAndSetState = 4,
                              kCanSerializeState = 8;

inline constexpr std::size_t kLogBytes = std::size_t{256} << 10;
/// Value references, values, strings and serialised states of one call. The
/// pages are touched only as far as a call uses them.
inline constexpr std::size_t kDataBytes = std::size_t{16} << 20;

/// The child's descriptors: the shared memory and the parent's eventfd.
inline constexpr int kChannelFd = 3;
inline constexpr int kWakeFd = 4;

struct Shared {
  std::atomic<std::uint32_t> request{0};
  std::atomic<std::uint32_t> reply{0};
  std::atomic<std::uint32_t> child_sleeping{0};
  std::atomic<std::uint32_t> parent_sleeping{0};
  Call call = Call::kInstantiate;
  std::int32_t status = 0;  ///< fmi2Status of the reply
  std::uint64_t count = 0;  ///< value references, categories or bytes in `data`
  std::uint64_t handle = 0;  ///< an fmi2FMUstate of the child, as a number
  std::int64_t integer = 0;  ///< flags, a status kind, a Boolean or Integer result
  double reals[4] = {};
  /// Bytes of `log` holding complete records (stored after each record, so
  /// that a child killed mid-message leaves the earlier ones readable).
  std::atomic<std::uint32_t> log_used{0};
  std::uint32_t log_dropped = 0;  ///< records that did not fit
  alignas(64) unsigned char log[kLogBytes];
  alignas(64) unsigned char data[kDataBytes];
};
static_assert(std::atomic<std::uint32_t>::is_always_lock_free);
static_assert(std::is_standard_layout_v<Shared>);

/// One log record in `log`: this header, then the category and the message.
struct LogRecordHeader {
  std::int32_t status;
  std::uint32_t category_bytes;
  std::uint32_t message_bytes;
};

/// `data` of a value call: `count` value references, then the values
/// (aligned for doubles).
[[nodiscard]] constexpr std::size_t values_offset(std::uint64_t count) {
  return (count * sizeof(std::uint32_t) + 7) & ~std::size_t{7};
}

}  // namespace telecosim::fmu_import::host_channel
