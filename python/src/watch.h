#pragma once
// Long work (loads, traces, renders) runs with the GIL released on a worker thread while
// the calling thread watches: it calls the user's progress callback, turns the library's
// warnings into Python warnings, and on Ctrl-C (or an exception from the callback)
// cancels the work through the Reporter and re-raises once the worker has stopped, within
// one progress report of the press.
#include <pybind11/pybind11.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <cs/scene/reporter.h>

namespace cs::py {
namespace py = pybind11;

// One thread that runs jobs in order: a GL context lives on the thread that made it, so a
// Renderer's every call runs on its own worker.
class Worker {
 public:
  Worker();
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;
  // Runs `job` on the worker; the future holds its exception, if any.
  std::future<void> submit(std::function<void()> job);

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> jobs_;
  bool stop_ = false;
  std::thread thread_;
};

// The Reporter the worker reports to; read by the watching thread.
class Watch : public scene::Reporter {
 public:
  void message(scene::Level level, const std::string& line) override;
  void progress(const std::string& what, double fraction) override;
  [[nodiscard]] bool cancelled() const override { return cancel_; }

  void cancel() { cancel_ = true; }
  // What arrived since the last call: (level, line) messages, and the latest progress.
  std::vector<std::pair<scene::Level, std::string>> take_messages();
  [[nodiscard]] std::pair<std::string, double> latest() const;

 private:
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  std::vector<std::pair<scene::Level, std::string>> messages_;
  std::string what_;
  double fraction_ = -1;
};

// Runs `job(watch)` on `worker` with the GIL released, watching as above; `progress`
// (None, or a callable taking what and the fraction done) is called on this thread.
// Rethrows the job's exception, or the KeyboardInterrupt / callback's exception that
// cancelled it.
void run_watched(Worker& worker, const py::object& progress, const std::function<void(scene::Reporter&)>& job);

}  // namespace cs::py
