// sim: where the frames of a run go (trajectory files, live viewers), so sim stays free of any file
// format.
#pragma once

#include <initializer_list>
#include <vector>

#include "model/agents_view.hpp"

namespace pedroute {

// Receives selected frames of a run (trajectory files, live viewers). The simulation asks wants()
// every step and calls write() when it says yes; keeps sim free of any file format.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual bool wants(long step) const = 0;
  virtual void write(const AgentsView& agents) = 0;
};

// Several sinks on one run: each gets the frames it wants.
class FrameSinks final : public FrameSink {
 public:
  FrameSinks(std::initializer_list<FrameSink*> sinks) : sinks_(sinks) {}
  bool wants(long step) const override {
    for (const FrameSink* s : sinks_)
      if (s->wants(step)) return true;
    return false;
  }
  void write(const AgentsView& agents) override {
    for (FrameSink* s : sinks_)
      if (s->wants(agents.frame)) s->write(agents);
  }

 private:
  std::vector<FrameSink*> sinks_;
};

}  // namespace pedroute
