#include "edenet_localization/model/batch_forward.hpp"

#include <algorithm>
#include <thread>
#include <vector>

namespace edenet {

void forwardBatch(const EdenetEngine& engine, const float* windows, std::size_t n, float* descriptors,
                  int threads) {
  const EdenetArch& a = engine.arch();
  const std::size_t in = static_cast<std::size_t>(a.channels) * a.depth_bins * a.length;
  const std::size_t out = static_cast<std::size_t>(a.descriptor_dim);
  const std::size_t workers = std::max<std::size_t>(1, std::min<std::size_t>(threads, n));
  auto run = [&](EdenetEngine e, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) e.forward(windows + i * in, descriptors + i * out);
  };
  if (workers == 1) return run(engine, 0, n);
  std::vector<std::thread> pool;
  const std::size_t chunk = (n + workers - 1) / workers;
  for (std::size_t w = 0; w < workers; ++w) {
    const std::size_t begin = w * chunk, end = std::min(n, begin + chunk);
    if (begin < end) pool.emplace_back(run, engine, begin, end);  // a copy per thread
  }
  for (std::thread& t : pool) t.join();
}

}  // namespace edenet
