// sim: where the frames of a run go (trajectory files, live viewers), so sim stays free of any file
// format.
#pragma once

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

}  // namespace pedroute
