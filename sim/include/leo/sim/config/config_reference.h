#pragma once
// configs/README.md's generated key tables. The file is prose with marked blocks,
//   <!-- keys: detect -->  ...the table...  <!-- end keys -->
// each filled from the options struct of that section (option_table.h); `leosim config-reference`
// rewrites them, and a test fails when the committed file differs from what it would write.
#include <string>
#include <vector>

namespace leo::sim {

// The sections that have a generated table, by the name their marker uses.
std::vector<std::string> configReferenceSections();
// The table of one section; throws std::invalid_argument for a name without one.
std::string configReferenceTable(const std::string& section);
// `text` with every marked block's table regenerated; throws InputError naming the line of a
// marker that is unknown or not closed.
std::string withConfigReferenceTables(const std::string& text, const std::string& file_name);

}  // namespace leo::sim
