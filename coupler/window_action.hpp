#pragma once
/// What the solid tells the fluid at the start of each exchange (ARCHITECTURE.md, protocol 2):
/// the solid decides, because the implicit scheme's convergence test is on its side.
namespace urosim::coupler {

enum class WindowAction : int {
  kStep = 1,    ///< the last step stands; take the next window's step with these points
  kRepeat = 2,  ///< implicit: back to the window's start, the step again with these points
  kFinish = 3,  ///< the last step stands and the run is over
};

}  // namespace urosim::coupler
