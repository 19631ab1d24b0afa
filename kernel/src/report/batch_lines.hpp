#pragma once
// Internal to the batch (kernel/src/report): what the runner (batch.cpp) needs of the output
// lines (batch_lines.cpp).
#include "runsafe/batch.hpp"

namespace runsafe {

// Renders the verdict's CSV and JSON fields (BatchVerdict::csv_fields, json_fields, csv_warnings)
// once, for every row that shares it; `row` is the first such row, `precision` batch --precision.
void render_batch_verdict(BatchVerdict& bv, const BatchRow& row, int precision);

}  // namespace runsafe
