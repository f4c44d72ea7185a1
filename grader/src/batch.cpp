#include "c3d/grader/batch.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <thread>

namespace c3d::grader {

namespace fs = std::filesystem;

std::vector<std::string> collect_sessions(const std::vector<std::string>& arguments) {
  std::vector<std::string> out;
  for (const auto& arg : arguments) {
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      std::vector<std::string> files;
      for (const auto& entry : fs::directory_iterator(arg, ec)) {
        const std::string ext = entry.path().extension().string();
        if (entry.is_regular_file() && (ext == ".jsonl" || ext == ".sqlite")) files.push_back(entry.path().string());
      }
      if (ec) throw SessionPathError(arg + ": cannot list the folder (" + ec.message() + ")");
      if (files.empty()) throw SessionPathError(arg + ": the folder holds no .jsonl or .sqlite session");
      std::sort(files.begin(), files.end());
      out.insert(out.end(), files.begin(), files.end());
    } else if (fs::exists(arg, ec)) {
      out.push_back(arg);
    } else {
      throw SessionPathError(arg + ": no such file or folder");
    }
  }
  return out;
}

std::vector<SessionResult> grade_batch(const PreparedExercise& exercise, const std::vector<std::string>& sessions,
                                       const BatchOptions& options,
                                       std::vector<std::shared_ptr<Construction>>* finals) {
  std::vector<SessionResult> results(sessions.size());
  if (finals) finals->assign(sessions.size(), nullptr);
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex progress_mutex;
  auto work = [&] {
    for (std::size_t i = next++; i < sessions.size(); i = next++) {
      results[i] = options.key ? grade_verified_session(exercise, sessions[i], *options.key, options.limits,
                                                        finals ? &(*finals)[i] : nullptr)
                               : grade_session(exercise, sessions[i], options.limits, finals ? &(*finals)[i] : nullptr);
      if (options.progress) {
        std::lock_guard lock(progress_mutex);
        options.progress(++done, sessions.size());
      }
    }
  };
  const int threads = std::clamp(options.threads, 1, 64);
  std::vector<std::thread> pool;
  for (int i = 1; i < threads && static_cast<std::size_t>(i) < sessions.size(); ++i) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return results;
}

}  // namespace c3d::grader
