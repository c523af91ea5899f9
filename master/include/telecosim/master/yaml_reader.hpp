#pragma once
/// @file
/// Reading a YAML config with errors that name file and line: the checks the
/// run config and the sections other commands read from it (`tuning`) share.

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include "telecosim/master/config.hpp"

namespace telecosim::master {

class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[nodiscard]] Origin at(const YAML::Node& node) const {
    return {file_, static_cast<std::size_t>(node.Mark().line) + 1};
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& why) const {
    throw ConfigError(at(node), why);
  }

  void keys(const YAML::Node& map, const std::string& where,
            const std::set<std::string>& valid) const {
    if (!map.IsMap()) fail(map, "'" + where + "' must be a mapping");
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      if (!valid.contains(key)) {
        std::string list;
        for (const std::string& k : valid) list += (list.empty() ? "" : ", ") + k;
        fail(entry.first, "unknown key '" + key + "' in " + where + " (valid: " + list + ")");
      }
    }
  }

  [[nodiscard]] std::string text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, "'" + what + "' must be a scalar");
    return expand(node, node.as<std::string>());
  }

  /// The value of `options` that the scalar names; otherwise an error
  /// "unknown <noun> '<name>' (valid: ...)" (noun: `what` if empty).
  template <class Value>
  [[nodiscard]] Value choice(const YAML::Node& node, const std::string& what,
                             std::initializer_list<std::pair<std::string_view, Value>> options,
                             const std::string& noun = "") const {
    const std::string name = text(node, what);
    std::string valid;
    for (const auto& [option, value] : options) {
      if (option == name) return value;
      valid += (valid.empty() ? "" : ", ") + std::string(option);
    }
    fail(node,
         "unknown " + (noun.empty() ? what : noun) + " '" + name + "' (valid: " + valid + ")");
  }

  [[nodiscard]] double number(const YAML::Node& node, const std::string& what) const {
    const std::string t = text(node, what);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !std::isfinite(v)) {
      fail(node, "'" + what + "' must be a finite number, got '" + t + "'");
    }
    return v;
  }

  [[nodiscard]] SimDuration seconds(const YAML::Node& node, const std::string& what) const {
    try {
      return from_seconds(number(node, what));
    } catch (const std::invalid_argument& e) {
      fail(node, "'" + what + "': " + e.what());
    }
  }

  [[nodiscard]] std::filesystem::path path(const YAML::Node& node, const std::string& what) const {
    std::filesystem::path p = text(node, what);
    if (p.is_relative()) p = file_.parent_path() / p;
    return p.lexically_normal();
  }

  /// ${NAME} and $NAME from the environment.
  [[nodiscard]] std::string expand(const YAML::Node& node, const std::string& in) const {
    std::string out;
    for (std::size_t i = 0; i < in.size(); ++i) {
      if (in[i] != '$') {
        out += in[i];
        continue;
      }
      std::string name;
      std::size_t j = i + 1;
      if (j < in.size() && in[j] == '{') {
        const std::size_t close = in.find('}', j);
        if (close == std::string::npos) fail(node, "unterminated ${ in '" + in + "'");
        name = in.substr(j + 1, close - j - 1);
        j = close + 1;
      } else {
        while (j < in.size() && (std::isalnum(static_cast<unsigned char>(in[j])) || in[j] == '_')) {
          name += in[j++];
        }
      }
      if (name.empty()) {
        out += '$';
        continue;
      }
      const char* value = std::getenv(name.c_str());
      if (value == nullptr) fail(node, "environment variable '" + name + "' is not set");
      out += value;
      i = j - 1;
    }
    return out;
  }

 private:
  std::filesystem::path file_;
};

/// Parse a YAML file: syntax errors become ConfigError with file and line.
[[nodiscard]] inline YAML::Node load_yaml(const std::filesystem::path& file) {
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw ConfigError({file, static_cast<std::size_t>(e.mark.line) + 1}, "YAML syntax: " + e.msg);
  }
}

}  // namespace telecosim::master
