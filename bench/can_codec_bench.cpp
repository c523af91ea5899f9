/// @file
/// Command and position frames encoded and decoded per second (target:
/// >= 10^7 frames/s, DESIGN.md section 10).

#include <benchmark/benchmark.h>

#include "telecosim/hardware/telehandler_protocol.hpp"

namespace {

using namespace telecosim::hardware;

void BM_CommandEncodeDecode(benchmark::State& state) {
  Command c;
  c.drive = {10, -20, 30, -40, 50, 0, 127};
  Command out;
  for (auto _ : state) {
    c.counter = static_cast<std::uint8_t>((c.counter + 1) & 0x0F);
    const auto frames = encode_command(c, {});
    benchmark::DoNotOptimize(decode_command_frame(frames[0], {}, out, nullptr));
    benchmark::DoNotOptimize(decode_command_frame(frames[1], {}, out, nullptr));
  }
  state.SetItemsProcessed(2 * state.iterations());  // frames
}
BENCHMARK(BM_CommandEncodeDecode);

void BM_PositionsEncodeDecode(benchmark::State& state) {
  double q = 0.1;
  std::uint8_t sequence = 0;
  for (auto _ : state) {
    q += 1e-5;
    const CanMessage m = encode_positions(kPgnPositionsSlewLuff, q, -q, sequence++, {});
    benchmark::DoNotOptimize(decode_positions(m, {}, nullptr));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PositionsEncodeDecode);

}  // namespace

BENCHMARK_MAIN();
