#pragma once
// Where headless frames go: a PNG sequence today (PngSequence), video later, behind one contract.
//
// Contract: write() is called with frames 0, 1, 2, ... in order, from one thread, then finish()
// once. A sink may do its work later or elsewhere (BackgroundSink): write() may return before the
// frame is stored, and a failure then surfaces as a UserError from a later write() or from
// finish(). A sink destroyed without finish() stops as soon as it can and throws nothing.
#include "cg/image.hpp"

namespace cg::output {

class FrameSink {
 public:
  virtual ~FrameSink() = default;

  // Takes frame `index` (RGBA, top row first). Throws UserError for a failure seen so far.
  virtual void write(int index, Image&& frame) = 0;
  // Waits until every frame written is stored; throws UserError for the first failure.
  virtual void finish() = 0;
  // Storage for the next frame: a frame the sink is done with, or an empty Image. Rendering into
  // it instead of into new memory saves a frame's worth of page faults every frame.
  virtual Image spare() { return {}; }
};

}  // namespace cg::output
