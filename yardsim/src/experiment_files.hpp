#pragma once
// The experiment's result files: CSV text, atomic writes and the gnuplot figures. Private to
// yard::sim; experiment.cpp writes them, and combine_summaries reads summary.csv back.

#include <filesystem>
#include <string>
#include <vector>

#include "yard/sim/experiment.hpp"

namespace yard::sim::files {

/// A CSV field, quoted when it holds a comma, a quote or a newline.
std::string csv_text(const std::string& s);
/// Writes `path` via `path.partial` and a rename, so a reader never sees half a file.
void write_atomically(const std::filesystem::path& path, const std::string& content);
std::string runs_csv(const std::vector<RunSummary>& runs);
std::string summary_csv(const std::vector<ConfigurationSummary>& rows);
/// throughput.png/.svg and failures.png/.svg in `dir` (gnuplot); throws naming gnuplot's output.
void draw_plots(const std::filesystem::path& dir, const std::vector<ConfigurationSummary>& rows);

}  // namespace yard::sim::files
