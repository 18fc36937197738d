#include "python/src/solve_batch.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace srsplan::python {

namespace {
constexpr std::int64_t kBlock = 64;  // poses taken at once from the shared counter
}  // namespace

int SolveBatch(const IkSolver& solver, const IkOptions& options, const BatchInput& input, const BatchOutput& output,
               int threads) {
  const auto& poses = *input.poses;
  const std::int64_t n = static_cast<std::int64_t>(poses.size());
  const int joints = solver.model().num_joints();
  const std::int64_t blocks = (n + kBlock - 1) / kBlock;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::max<std::int64_t>(1, std::min<std::int64_t>(threads, blocks)));

  std::atomic<std::int64_t> next{0};
  bool stopped = false;  // written by the calling thread only
  std::exception_ptr error;
  std::mutex error_mutex;
  using Clock = std::chrono::steady_clock;
  const auto check_interval = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kCheckIntervalS));
  auto work = [&](bool calling) {
    try {
      const auto workspace = solver.MakeWorkspace();
      IkResult result;
      Clock::time_point last_check = Clock::now();
      for (;;) {
        if (calling && input.keep_going && Clock::now() - last_check >= check_interval) {
          last_check = Clock::now();
          if (!input.keep_going()) {
            stopped = true;
            next.store(blocks);  // the others stop at their next block
            break;
          }
        }
        const std::int64_t block = next.fetch_add(1);
        if (block >= blocks) break;
        const std::int64_t end = std::min(n, (block + 1) * kBlock);
        for (std::int64_t i = block * kBlock; i < end; ++i) {
          const double* seed = input.seeds + (input.seed_rows == 1 ? 0 : i * joints);
          solver.Solve(poses[static_cast<std::size_t>(i)], Eigen::Map<const Eigen::VectorXd>(seed, joints), options,
                       *workspace, &result);
          double* q = output.q + i * joints;
          for (int k = 0; k < joints; ++k) q[k] = k < result.q.size() ? result.q[k] : 0.0;
          output.status[i] = static_cast<std::int8_t>(result.status);
          output.position_error_m[i] = result.position_error_m;
          output.rotation_error_rad[i] = result.rotation_error_rad;
          output.iterations[i] = result.iterations;
          output.solve_time_s[i] = result.solve_time_s;
        }
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next.store(blocks);  // the others stop at their next block
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, false);
  work(true);  // the calling thread is one of them
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return stopped ? 0 : threads;
}

}  // namespace srsplan::python
