#pragma once
// Continuing a history CSV after a restart (issue 8 item 3): the rows written after the checkpoint are
// dropped, so the file ends as if the run had never stopped. The first column is the key (a step or a
// time) and increases down the file.

#include <filesystem>
#include <string>
#include <vector>

namespace freeflight::io {

// Rewrites `file` (atomically) with its header and the whole rows whose first column is <= last_key; a
// torn last row (a kill in mid-write) and every row after the first with a larger key are dropped.
// `what` names the history in messages ("loads history"). Throws RunError when the file is missing,
// its header is not `columns` (joined by commas), or no row has a key <= last_key while
// `require_row` is set.
void cut_csv_back(const std::filesystem::path& file, const std::vector<std::string>& columns, double last_key,
                  const std::string& what, bool require_row = true);

}  // namespace freeflight::io
