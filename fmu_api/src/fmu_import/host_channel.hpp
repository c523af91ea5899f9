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
///
/// Read-ahead: with fmi2DoStep the parent sends the value references of the
/// gets it made since the previous step (`data`: PrefetchList headers, each
/// followed by its references and room for its values). When the step
/// returns fmi2OK the child runs those gets too and keeps the values of each
/// that returned fmi2OK without logging (bit i of `prefetched`); the parent
/// answers the same gets from them until its next call to the child. A get
/// returns the same values whenever it is made between two other calls, so
/// this saves the round trips of the master's pattern (set inputs, step, get
/// outputs) without changing what any call returns.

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

/// Each side's fields on cache lines of their own, so that a side spinning
/// on its counter does not slow the other's writes.
struct Shared {
  // Written by the parent: the request.
  alignas(64) std::atomic<std::uint32_t> request{0};
  Call call = Call::kInstantiate;
  std::uint64_t count = 0;   ///< value references, categories or bytes in `data`
  std::uint64_t handle = 0;  ///< an fmi2FMUstate of the child, as a number
  std::int64_t integer = 0;  ///< flags, a status kind, a Boolean or Integer result
  double reals[4] = {};
  // Written by the child: the reply.
  alignas(64) std::atomic<std::uint32_t> reply{0};
  std::int32_t status = 0;  ///< fmi2Status of the reply
  /// Bytes of `log` holding complete records of this call (stored after each
  /// record, so that a child killed mid-message leaves the earlier ones
  /// readable; the child clears it when a request arrives).
  std::atomic<std::uint32_t> log_used{0};
  std::uint32_t log_dropped = 0;  ///< records of this call that did not fit
  std::uint32_t prefetched = 0;   ///< after fmi2DoStep: bit i, list i read ahead
  alignas(64) std::atomic<std::uint32_t> child_sleeping{0};
  alignas(64) std::atomic<std::uint32_t> parent_sleeping{0};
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

/// One read-ahead get in fmi2DoStep's `data` (after a uint64 count of them):
/// this header, `count` value references, then the values, 8-byte aligned.
struct PrefetchList {
  Call call;  ///< kGetReal, kGetInteger or kGetBoolean
  std::uint32_t count;
};
inline constexpr std::size_t kMaxPrefetchLists = 8;
inline constexpr std::size_t kMaxPrefetchValues = 4096;

/// `data` of a value call: `count` value references, then the values
/// (aligned for doubles).
[[nodiscard]] constexpr std::size_t values_offset(std::uint64_t count) {
  return (count * sizeof(std::uint32_t) + 7) & ~std::size_t{7};
}

}  // namespace telecosim::fmu_import::host_channel
