#include "watch.h"

#include <chrono>
#include <optional>

namespace cs::py {

Worker::Worker() {
  thread_ = std::thread([this] {
    for (;;) {
      std::packaged_task<void()> job;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      job();
    }
  });
}

Worker::~Worker() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

std::future<void> Worker::submit(std::function<void()> job) {
  std::packaged_task<void()> task(std::move(job));
  std::future<void> done = task.get_future();
  {
    const std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(task));
  }
  wake_.notify_one();
  return done;
}

void Watch::message(scene::Level level, const std::string& line) {
  const std::lock_guard lock(mutex_);
  messages_.emplace_back(level, line);
}

void Watch::progress(const std::string& what, double fraction) {
  const std::lock_guard lock(mutex_);
  // Worker threads finish out of order: the fraction done only grows within one `what`.
  if (what == what_ && fraction < fraction_) return;
  what_ = what;
  fraction_ = fraction;
}

std::vector<std::pair<scene::Level, std::string>> Watch::take_messages() {
  const std::lock_guard lock(mutex_);
  return std::exchange(messages_, {});
}

std::pair<std::string, double> Watch::latest() const {
  const std::lock_guard lock(mutex_);
  return {what_, fraction_};
}

namespace {

// The library's warnings and notes as Python warnings (a notebook shows them once each);
// status lines are for terminals and are dropped.
void emit(Watch& watch) {
  for (const auto& [level, line] : watch.take_messages()) {
    if (level == scene::Level::Status) continue;
    const py::object category = py::module_::import("builtins").attr("UserWarning");
    if (PyErr_WarnEx(category.ptr(), line.c_str(), 1) != 0) throw py::error_already_set();
  }
}

}  // namespace

void run_watched(Worker& worker, const py::object& progress, const std::function<void(scene::Reporter&)>& job) {
  Watch watch;
  std::future<void> done = worker.submit([&] { job(watch); });
  std::optional<py::error_already_set> interrupted;
  std::pair<std::string, double> shown{"", -1};
  while (!interrupted) {
    {
      py::gil_scoped_release release;
      if (done.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready) break;
    }
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C: KeyboardInterrupt
      emit(watch);
      const auto now = watch.latest();
      if (!progress.is_none() && now != shown && now.second >= 0) {
        shown = now;
        progress(now.first, now.second);
      }
    } catch (py::error_already_set& e) {
      interrupted = std::move(e);
      watch.cancel();
    }
  }
  {
    py::gil_scoped_release release;
    done.wait();  // the worker never touches Python: waiting without the GIL lets other threads run
  }
  if (interrupted) {
    try {
      done.get();
    } catch (...) {  // Cancelled, or whatever the work was doing: the interruption wins
    }
    throw std::move(*interrupted);
  }
  emit(watch);
  done.get();
  const auto last = watch.latest();
  if (!progress.is_none() && last != shown && last.second >= 0) progress(last.first, last.second);
}

}  // namespace cs::py
