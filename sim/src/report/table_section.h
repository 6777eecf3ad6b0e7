#pragma once
// A CSV shown whole as a table on a page.
#include "leo/sim/report/csv_table.h"
#include "leo/sim/report/html_report.h"

namespace leo::sim {

inline void csvAsTable(HtmlReport& page, const CsvTable& t) { page.table(t.header, t.rows); }

}  // namespace leo::sim
