#pragma once
// Internal to the batch (kernel/src/report): what the runner (batch.cpp) needs of the output
// lines (batch_lines.cpp).
#include <string>
#include <string_view>

#include "runsafe/batch.hpp"

namespace runsafe {

// Renders the verdict's CSV and JSON fields (BatchVerdict::csv_fields, json_fields, csv_warnings)
// once, for every row that shares it; `row` is the first such row, `precision` batch --precision.
void render_batch_verdict(BatchVerdict& bv, const BatchRow& row, int precision);

// The CSV header's name of carried input column `column`: its own, or "input_" + it when it is
// the name of one of runsafe's own CSV columns (case-insensitively), so the header never names a
// column twice; the reader (batch_csv.cpp) refuses an input whose names would still repeat.
std::string batch_csv_carried_name(std::string_view column);

}  // namespace runsafe
