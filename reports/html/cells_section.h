// The protocol cells of a result (episode and protocol pages).
#pragma once

#include <string>

#include "reports/html/json_fields.h"

namespace irl::reports::html {

// section#s-cells: table#cells (one column per label, one per scalar value of a cell) and,
// when a label is numeric in every cell ("demos" preferred), svg#plot-cells: the rates in the
// authorised area and of prohibited contact against it, one line per group of the other
// labels. cells: [{labels: {...}, n, grasp_in_authorised_rate, ...}]. Empty when there is none.
std::string CellsSection(const Json& cells);

}  // namespace irl::reports::html
