// Long C++ work called from Python: it runs in a worker thread with the GIL released while the
// calling (main) thread checks for Ctrl-C every 0.1 s, so other Python threads run and Ctrl-C works.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <future>
#include <optional>

namespace pedroute::python {

// work(stop) runs to its end, or, after Ctrl-C has set `stop`, until it throws `Interrupted`; then the
// KeyboardInterrupt is raised. Any other error of work is rethrown as it is.
template <class Interrupted, class Work>
void run_interruptibly(Work&& work) {
  namespace py = pybind11;
  std::atomic<bool> stop{false};
  std::optional<py::error_already_set> interrupted;
  {
    py::gil_scoped_release release;
    std::future<void> done = std::async(std::launch::async, [&] { work(stop); });
    while (done.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
      py::gil_scoped_acquire gil;
      if (!interrupted && PyErr_CheckSignals() != 0) {
        interrupted.emplace();  // takes the KeyboardInterrupt until the work has stopped
        stop = true;
      }
    }
    if (!interrupted) {
      done.get();  // rethrows the work's own error
      return;
    }
    try {
      done.get();
    } catch (const Interrupted&) {
    }
  }
  throw *interrupted;
}

}  // namespace pedroute::python
