#include "telecosim/hardware/socketcand.hpp"

#include <charconv>
#include <cstdio>
#include <sstream>

namespace telecosim::hardware {
namespace {

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ') ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

bool parse_hex(std::string_view s, std::uint32_t& value) {
  if (s.empty() || s.size() > 8) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value, 16);
  return ec == std::errc() && end == s.data() + s.size();
}

/// The frame's data bytes as two hex digits each, each preceded by `separator`.
std::string data_hex(const CanMessage& m, const char* separator) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string s;
  for (std::uint8_t k = 0; k < m.length && k < 8; ++k) {
    s += separator;
    s += kDigits[m.data[k] >> 4];
    s += kDigits[m.data[k] & 0x0F];
  }
  return s;
}

}  // namespace

std::vector<SocketcandStream::Element> SocketcandStream::feed(std::string_view bytes) {
  std::vector<Element> out;
  pending_.append(bytes);
  auto blank = [](std::string_view t) { return t.find_first_not_of(" \r\n\t") == t.npos; };
  while (true) {
    const std::size_t open = pending_.find('<');
    const std::size_t close = pending_.find('>');
    if (close != std::string::npos && (open == std::string::npos || close < open)) {
      out.push_back({"'>' without '<'", true});
      pending_.erase(0, close + 1);
      continue;
    }
    if (open == std::string::npos) {
      if (!blank(pending_)) out.push_back({"text outside < >", true});
      pending_.clear();
      break;
    }
    if (open > 0) {
      if (!blank(std::string_view(pending_).substr(0, open)))
        out.push_back({"text outside < >", true});
      pending_.erase(0, open);
      continue;
    }
    if (close == std::string::npos) {
      if (pending_.size() > kMaxElement) {
        out.push_back({"command longer than " + std::to_string(kMaxElement) + " characters", true});
        pending_.clear();
      }
      break;
    }
    out.push_back({pending_.substr(1, close - 1), false});
    pending_.erase(0, close + 1);
  }
  return out;
}

std::string socketcand_send(const CanMessage& m) {
  char head[32];
  std::snprintf(head, sizeof head, m.extended ? "< send %08X %u" : "< send %03X %u", m.id,
                static_cast<unsigned>(m.length));
  return head + data_hex(m, " ") + " >";
}

std::optional<CanMessage> parse_socketcand_frame(std::string_view element) {
  const std::vector<std::string_view> w = words(element);
  if (w.size() < 3 || w.size() > 4 || w[0] != "frame") return std::nullopt;
  std::uint32_t id = 0;
  if (!parse_hex(w[1], id)) return std::nullopt;
  CanMessage m;
  m.extended = w[1].size() == 8 || id > 0x7FF;
  if (id > (m.extended ? 0x1FFFFFFFu : 0x7FFu)) return std::nullopt;
  m.id = id;
  const std::string_view data = w.size() == 4 ? w[3] : std::string_view{};
  if (data.size() % 2 != 0 || data.size() > 16) return std::nullopt;
  m.length = static_cast<std::uint8_t>(data.size() / 2);
  for (std::size_t k = 0; k < m.length; ++k) {
    std::uint32_t byte = 0;
    if (!parse_hex(data.substr(2 * k, 2), byte)) return std::nullopt;
    m.data[k] = static_cast<std::uint8_t>(byte);
  }
  return m;
}

SocketcandSession::Output SocketcandSession::receive(std::string_view bytes) {
  Output out;
  for (const SocketcandStream::Element& e : stream_.feed(bytes)) {
    if (e.malformed) {
      error(e.text, out);
    } else {
      command(e.text, out);
    }
  }
  return out;
}

void SocketcandSession::error(const std::string& reason, Output& out) {
  ++errors_;
  out.reply += "< error " + reason + " >";
}

void SocketcandSession::command(std::string_view text, Output& out) {
  const std::vector<std::string_view> w = words(text);
  if (w.empty()) return error("empty command", out);
  if (w[0] == "open") {
    if (w.size() != 2) return error("open expects a bus name", out);
    open_ = true;
    out.reply += "< ok >";
    return;
  }
  if (w[0] == "rawmode") {
    if (!open_) return error("rawmode before open", out);
    raw_mode_ = true;
    out.reply += "< ok >";
    return;
  }
  if (w[0] == "send") {
    if (!raw_mode_) return error("send before rawmode", out);
    std::uint32_t id = 0, length = 0;
    if (w.size() < 3 || !parse_hex(w[1], id) || !parse_hex(w[2], length) || length > 8 ||
        w.size() != 3 + length) {
      return error("send expects ID LEN and LEN bytes (0..8)", out);
    }
    CanMessage m;
    m.extended = w[1].size() == 8 || id > 0x7FF;
    if (id > (m.extended ? 0x1FFFFFFFu : 0x7FFu)) return error("identifier out of range", out);
    m.id = id;
    m.length = static_cast<std::uint8_t>(length);
    for (std::uint32_t k = 0; k < length; ++k) {
      std::uint32_t byte = 0;
      if (w[3 + k].size() > 2 || !parse_hex(w[3 + k], byte)) {
        return error("bad data byte '" + std::string(w[3 + k]) + "'", out);
      }
      m.data[k] = static_cast<std::uint8_t>(byte);
    }
    out.frames.push_back(m);
    return;
  }
  error("unknown command '" + std::string(w[0]) + "'", out);
}

std::string SocketcandSession::frame(const CanMessage& m, double timestamp_s) const {
  if (!raw_mode_) return {};
  char head[48];
  const auto seconds = static_cast<long long>(timestamp_s);
  const auto micros = static_cast<long long>((timestamp_s - static_cast<double>(seconds)) * 1e6);
  std::snprintf(head, sizeof head,
                m.extended ? "< frame %08X %lld.%06lld " : "< frame %03X %lld.%06lld ", m.id,
                seconds, micros);
  return head + data_hex(m, "") + " >";
}

}  // namespace telecosim::hardware
