#pragma once
/// @file
/// The live view of a running co-simulation: an HTTP server on its own
/// threads (cpp-httplib) that serves the viewer's page at "/" and streams
/// the results rows as Server-Sent Events at "/events".
///
/// The run never waits for it: `row` copies the values into memory that is
/// only ever appended to and publishes them with one atomic store; clients
/// read from there at their own pace, in batches every 50 ms. A client that
/// falls more than `max_lag_rows` behind skips ahead (the rows it skipped
/// are counted in its status events), so a slow or vanished browser costs
/// rows on that browser, never steps of the run.

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "telecosim/view/page.hpp"

namespace httplib {
class Server;
}

namespace telecosim::view {

class LiveServer {
 public:
  /// Binds `host`:`port` (port 0: any free port; see port()) and serves.
  /// @throws std::runtime_error naming the address if it cannot bind.
  LiveServer(const std::string& host, int port, Machine machine, std::string title,
             std::size_t max_lag_rows = 20000);
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;
  /// Stops serving (clients are cut off).
  ~LiveServer();

  [[nodiscard]] int port() const { return port_; }

  /// The run's columns, "time" first: before the first row.
  void begin(const std::vector<std::string>& names, const std::vector<std::string>& units);
  /// One results row (the run's thread): never waits.
  void row(double time_s, std::span<const double> values, long deadline_misses);
  /// The run has ended: clients get the rest of the rows and a last status
  /// ("finished", or "failed" with `message`), then their stream ends.
  void finish(bool ok, const std::string& message);
  /// Blocks until a browser has asked for the page or the stream (for runs
  /// that should start only once someone watches).
  /// @return false if `stop` was set first.
  bool wait_for_viewer(const std::atomic<bool>& stop);
  /// Blocks until every client connected now has its last status, or
  /// `timeout_s` has passed (a vanished client is not waited for longer).
  void drain(double timeout_s);

 private:
  struct Client;
  void stream(Client& client, std::string& out);
  /// @return false if the run ended before begin().
  bool wait_for_begin();
  void viewer_arrived();
  [[nodiscard]] const double* row_data(std::size_t row) const;

  static constexpr std::size_t kChunkRows = 4096;
  static constexpr std::size_t kMaxChunks = 1 << 16;

  Machine machine_;
  std::string title_;
  std::size_t max_lag_rows_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;

  // Written before the first row is published (begin), read-only after.
  std::string page_;
  std::atomic<bool> begun_{false};
  std::size_t width_ = 0;
  // Rows: fixed chunks that never move; a slot is filled before the rows
  // in it are published.
  std::unique_ptr<std::atomic<double*>[]> chunks_;
  std::vector<std::unique_ptr<double[]>> owned_;  ///< the run's thread only
  std::atomic<std::size_t> published_{0};
  std::atomic<long> deadline_misses_{0};
  std::atomic<double> last_time_s_{0};
  double wall_start_s_ = 0;

  std::mutex mutex_;  ///< guards the end state and the clients' progress
  std::condition_variable changed_;
  bool finished_ = false;
  bool ok_ = true;
  std::string message_;
  int clients_open_ = 0;
  int viewers_asked_ = 0;  ///< requests for the stream so far
};

}  // namespace telecosim::view
