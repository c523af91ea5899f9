#include "telecosim/fmu/resource_uri.hpp"

#include <cctype>
#include <stdexcept>
#include <string>

namespace telecosim::fmu {
namespace {

int hex_value(char ch) {
  if (ch >= '0' && ch <= '9') return ch - '0';
  if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
  if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
  return -1;
}

[[noreturn]] void fail(std::string_view uri, const std::string& why) {
  throw std::invalid_argument("resource location '" + std::string(uri) + "': " + why);
}

}  // namespace

std::filesystem::path file_uri_to_path(std::string_view uri) {
  constexpr std::string_view kScheme = "file:";
  if (uri.size() < kScheme.size() ||
      std::string(uri.substr(0, kScheme.size())) != std::string(kScheme)) {
    fail(uri, "only file: URIs are supported");
  }
  std::string_view rest = uri.substr(kScheme.size());
  if (rest.starts_with("//")) {
    rest.remove_prefix(2);
    const std::size_t slash = rest.find('/');
    const std::string_view host = rest.substr(0, slash);
    if (!host.empty() && host != "localhost") fail(uri, "remote host '" + std::string(host) + "'");
    if (slash == std::string_view::npos) fail(uri, "no path");
    rest.remove_prefix(slash);
  }
  if (!rest.starts_with("/")) fail(uri, "the path is not absolute");
  std::string decoded;
  decoded.reserve(rest.size());
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] != '%') {
      decoded += rest[i];
      continue;
    }
    if (i + 2 >= rest.size()) fail(uri, "truncated %-escape");
    const int hi = hex_value(rest[i + 1]);
    const int lo = hex_value(rest[i + 2]);
    if (hi < 0 || lo < 0) fail(uri, "malformed %-escape at offset " + std::to_string(i));
    decoded += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return std::filesystem::path(decoded);
}

std::string path_to_file_uri(const std::filesystem::path& path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string uri = "file://";
  for (unsigned char ch : path.string()) {
    if (std::isalnum(ch) || ch == '/' || ch == '-' || ch == '.' || ch == '_' || ch == '~') {
      uri += static_cast<char>(ch);
    } else {
      uri += '%';
      uri += kHex[ch >> 4];
      uri += kHex[ch & 15];
    }
  }
  return uri;
}

}  // namespace telecosim::fmu
