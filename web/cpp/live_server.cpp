#include "telecosim/view/live_server.hpp"

#include <httplib.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace telecosim::view {
namespace {

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";  // JSON has no NaN; the page shows a gap
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_json_string(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  out += '"';
}

constexpr std::size_t kBatchRows = 500;
constexpr double kStatusPeriodS = 0.5;

}  // namespace

/// One browser's progress through the rows.
struct LiveServer::Client {
  std::size_t next = 0;      ///< the next row to send
  std::size_t dropped = 0;   ///< rows skipped because it fell behind
  double last_status_s = 0;  ///< wall time of its last status event
  bool done = false;         ///< has its last status
};

LiveServer::LiveServer(const std::string& host, int port, Machine machine, std::string title,
                       std::size_t max_lag_rows)
    : machine_(std::move(machine)),
      title_(std::move(title)),
      max_lag_rows_(max_lag_rows),
      server_(std::make_unique<httplib::Server>()),
      chunks_(std::make_unique<std::atomic<double*>[]>(kMaxChunks)) {
  for (std::size_t k = 0; k < kMaxChunks; ++k) chunks_[k].store(nullptr);
  server_->Get("/", [this](const httplib::Request&, httplib::Response& res) {
    viewer_arrived();
    if (!wait_for_begin()) {
      res.status = 503;
      res.set_content("the run ended before it recorded anything", "text/plain");
      return;
    }
    res.set_content(page_, "text/html; charset=utf-8");
  });
  server_->Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    viewer_arrived();
    if (!wait_for_begin()) {
      res.status = 503;
      return;
    }
    auto client = std::make_shared<Client>();
    {
      std::lock_guard lock(mutex_);
      ++clients_open_;
    }
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, client](std::size_t, httplib::DataSink& sink) {
          std::string out;
          stream(*client, out);
          if (!out.empty() && !sink.write(out.data(), out.size())) return false;
          if (client->done) sink.done();
          return true;
        },
        [this, client](bool) {
          std::lock_guard lock(mutex_);
          --clients_open_;
          client->done = true;
          changed_.notify_all();
        });
  });
  const bool bound =
      port == 0 ? (port_ = server_->bind_to_any_port(host)) > 0 : server_->bind_to_port(host, port);
  if (port != 0) port_ = port;
  if (!bound) {
    throw std::runtime_error("--live " + host + ":" + std::to_string(port) +
                             ": cannot listen there (in use, or not an address of this machine)");
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

LiveServer::~LiveServer() {
  {
    std::lock_guard lock(mutex_);
    finished_ = true;
    changed_.notify_all();
  }
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

void LiveServer::begin(const std::vector<std::string>& names,
                       const std::vector<std::string>& units) {
  width_ = names.size();
  RunTable run{title_, title_, {}};
  run.table.names = names;
  run.table.units = units;
  run.table.columns.assign(names.size(), {});
  page_ = page({run}, machine_, title_, /*live=*/true);  // names what is missing, before any row
  wall_start_s_ = wall_s();
  std::lock_guard lock(mutex_);
  begun_.store(true, std::memory_order_release);
  changed_.notify_all();
}

bool LiveServer::wait_for_begin() {
  // A browser may connect as soon as the address is printed, while the run
  // is still initialising: it waits for the columns (on a server thread).
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return begun_.load(std::memory_order_acquire) || finished_; });
  return begun_.load(std::memory_order_acquire);
}

const double* LiveServer::row_data(std::size_t row) const {
  return chunks_[row / kChunkRows].load(std::memory_order_relaxed) + (row % kChunkRows) * width_;
}

void LiveServer::row(double time_s, std::span<const double> values, long deadline_misses) {
  const std::size_t n = published_.load(std::memory_order_relaxed);
  const std::size_t chunk = n / kChunkRows;
  if (chunk >= kMaxChunks) return;  // 268 M rows: beyond what a page can show
  if (n % kChunkRows == 0 && chunks_[chunk].load(std::memory_order_relaxed) == nullptr) {
    owned_.push_back(std::make_unique<double[]>(kChunkRows * width_));
    chunks_[chunk].store(owned_.back().get(), std::memory_order_relaxed);
  }
  double* slot = chunks_[chunk].load(std::memory_order_relaxed) + (n % kChunkRows) * width_;
  slot[0] = time_s;
  for (std::size_t k = 0; k + 1 < width_ && k < values.size(); ++k) slot[k + 1] = values[k];
  deadline_misses_.store(deadline_misses, std::memory_order_relaxed);
  last_time_s_.store(time_s, std::memory_order_relaxed);
  published_.store(n + 1, std::memory_order_release);  // the slot (and its chunk) first
}

void LiveServer::finish(bool ok, const std::string& message) {
  std::lock_guard lock(mutex_);
  finished_ = true;
  ok_ = ok;
  message_ = message;
  changed_.notify_all();
}

void LiveServer::viewer_arrived() {
  std::lock_guard lock(mutex_);
  ++viewers_asked_;
  changed_.notify_all();
}

bool LiveServer::wait_for_viewer(const std::atomic<bool>& stop) {
  std::unique_lock lock(mutex_);
  // Polled every 100 ms for `stop`: a signal handler cannot notify.
  while (!changed_.wait_for(lock, std::chrono::milliseconds(100),
                            [this] { return viewers_asked_ > 0 || finished_; })) {
    if (stop.load()) return false;
  }
  return viewers_asked_ > 0;
}

void LiveServer::drain(double timeout_s) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                    [this] { return clients_open_ == 0; });
}

void LiveServer::stream(Client& client, std::string& out) {
  bool finished = false;
  {
    std::unique_lock lock(mutex_);
    // New rows are picked up every 50 ms: the run never signals (no system
    // call on its thread), the end of the run does.
    changed_.wait_for(lock, std::chrono::milliseconds(50), [this] { return finished_; });
    finished = finished_;
  }
  const std::size_t available = published_.load(std::memory_order_acquire);
  if (available - client.next > max_lag_rows_) {
    const std::size_t skip = available - client.next - max_lag_rows_ / 2;
    client.dropped += skip;
    client.next += skip;
  }
  // Each event carries up to kBatchRows rows; one call sends a few events.
  for (int events = 0; events < 8 && client.next < available; ++events) {
    const std::size_t end = std::min(available, client.next + kBatchRows);
    out += "event: rows\ndata: [";
    for (std::size_t r = client.next; r < end; ++r) {
      if (r > client.next) out += ',';
      out += '[';
      const double* v = row_data(r);
      for (std::size_t k = 0; k < width_; ++k) {
        if (k) out += ',';
        append_number(out, v[k]);
      }
      out += ']';
    }
    out += "]\nid: ";
    out += std::to_string(end);
    out += "\n\n";
    client.next = end;
  }
  const double now = wall_s();
  const bool last = finished && client.next == published_.load(std::memory_order_acquire);
  if (last || now - client.last_status_s >= kStatusPeriodS) {
    client.last_status_s = now;
    const double t = last_time_s_.load(std::memory_order_relaxed);
    const double wall = now - wall_start_s_;
    out += "event: status\ndata: {\"state\":";
    std::string message;
    {
      std::lock_guard lock(mutex_);
      message = message_;
      out += !last ? "\"running\"" : ok_ ? "\"finished\"" : "\"failed\"";
    }
    out += ",\"time\":";
    append_number(out, t);
    out += ",\"real_time_factor\":";
    append_number(out, wall > 0 ? t / wall : 0.0);
    out += ",\"deadline_misses\":";
    out += std::to_string(deadline_misses_.load(std::memory_order_relaxed));
    out += ",\"rows\":";
    out += std::to_string(client.next);
    out += ",\"dropped\":";
    out += std::to_string(client.dropped);
    if (!message.empty()) {
      out += ",\"message\":";
      append_json_string(out, message);
    }
    out += "}\n\n";
    if (last) client.done = true;
  }
}

}  // namespace telecosim::view
