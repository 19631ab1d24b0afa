#pragma once
// The axes of a figure, shared by figure_axes.cpp (ranges and ticks) and figure.cpp (the drawing).
// Private: not part of the public headers.
#include <string>
#include <vector>

#include "runsafe/figure.hpp"

namespace runsafe::figure::detail {

struct Range {
  double lo = 0, hi = 1;
  bool log = false;
  std::vector<double> ticks, minor;
  double step = 1;
};

// An axis's range and ticks around the data [dlo, dhi], about `target` major ticks.
Range make_range(const Axis& a, double dlo, double dhi, int target);
// Where v lies on the range, 0 at lo and 1 at hi (logarithmic on a log axis).
double to_unit(const Range& r, double v);
// A tick's label.
std::string label_of(const Range& r, double v);
// Widens [xlo, xhi] and [ylo, yhi] to the panel's data of the left (or right) axis.
void data_range(const Panel& p, bool right, double& xlo, double& xhi, double& ylo, double& yhi, bool xlog, bool ylog);

}  // namespace runsafe::figure::detail
