#pragma once
/// \file demo.hpp  A built-in synthetic motion for demonstrations and smoke tests.
#include "runsafe/motion.hpp"

namespace runsafe {

/// A deterministic synthetic accelerogram (not a record): a sum of five sinusoids of periods
/// 0.2, 0.35, 0.6, 1.0 and 1.7 s under a smooth rise–hold–decay envelope, 40 s at dt = 0.01 s,
/// scaled to a PGA of 100 gal (the paper's normalisation). Its formula is in docs/si-definition.md.
Motion demo_motion();

}  // namespace runsafe
