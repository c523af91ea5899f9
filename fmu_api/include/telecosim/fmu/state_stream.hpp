#pragma once
/// @file
/// Byte streams for FMU state: a component writes what fmi2GetFMUstate must
/// capture beyond its variable values, and reads it back in the same order.
/// Native byte order: a serialised state is meant for the same platform
/// (binaries/linux64), which the framework checks through the model GUID.

#include <cstddef>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace telecosim::fmu {

/// Appends trivially copyable values, strings and vectors to a byte buffer.
class StateWriter {
 public:
  explicit StateWriter(std::vector<std::byte>& out) : out_(out) {}

  template <typename T>
  requires std::is_trivially_copyable_v<T>
  void write(const T& value) {
    const auto* p = reinterpret_cast<const std::byte*>(&value);
    out_.insert(out_.end(), p, p + sizeof(T));
  }

  void write_string(const std::string& text) {
    write<std::uint64_t>(text.size());
    const auto* p = reinterpret_cast<const std::byte*>(text.data());
    out_.insert(out_.end(), p, p + text.size());
  }

  template <typename T>
  requires std::is_trivially_copyable_v<T>
  void write_vector(const std::vector<T>& values) {
    write<std::uint64_t>(values.size());
    const auto* p = reinterpret_cast<const std::byte*>(values.data());
    out_.insert(out_.end(), p, p + values.size() * sizeof(T));
  }

 private:
  std::vector<std::byte>& out_;
};

/// Reads back what a StateWriter wrote.
/// @throws std::runtime_error when the data ends early or a length is absurd:
///         a truncated or foreign state never reads out of bounds.
class StateReader {
 public:
  explicit StateReader(std::span<const std::byte> data) : data_(data) {}

  template <typename T>
  requires std::is_trivially_copyable_v<T>
  [[nodiscard]] T read() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }

  [[nodiscard]] std::string read_string() {
    const auto size = read<std::uint64_t>();
    const std::byte* p = take(size);
    return std::string(reinterpret_cast<const char*>(p), size);
  }

  template <typename T>
  requires std::is_trivially_copyable_v<T>
  [[nodiscard]] std::vector<T> read_vector() {
    const auto size = read<std::uint64_t>();
    if (size > remaining() / sizeof(T)) throw std::runtime_error("serialized state is truncated");
    std::vector<T> values(size);
    if (size > 0) std::memcpy(values.data(), take(size * sizeof(T)), size * sizeof(T));
    return values;
  }

  [[nodiscard]] std::size_t remaining() const { return data_.size() - position_; }

 private:
  const std::byte* take(std::size_t n) {
    if (n > remaining()) throw std::runtime_error("serialized state is truncated");
    const std::byte* p = data_.data() + position_;
    position_ += n;
    return p;
  }

  std::span<const std::byte> data_;
  std::size_t position_ = 0;
};

}  // namespace telecosim::fmu
