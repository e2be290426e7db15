#include "experiment_files.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace yard::sim {
namespace files {
namespace fs = std::filesystem;

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

/// Writes `path` via `path.partial` and a rename, so a reader never sees half a file.
void write_atomically(const fs::path& path, const std::string& content) {
  const fs::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + partial.string());
    out << content;
    if (!out.flush()) throw std::runtime_error("cannot write " + partial.string());
  }
  fs::rename(partial, path);
}

std::string runs_csv(const std::vector<RunSummary>& runs) {
  std::ostringstream out;
  out << std::setprecision(10);
  out << "yard,demand,policy,seed,result,failure_tick,arrivals,exited,exited_in_window,throughput_window,"
         "throughput_drain,mean_time_in_yard_s,distance_m,collisions,capacity_violations,illegal_moves,"
         "failed_inspections,waited_outside,replans,cause\n";
  for (const auto& r : runs) {
    out << r.yard << ',' << r.demand << ',' << core::to_string(r.policy) << ',' << r.seed << ',' << to_string(r.result)
        << ',' << r.failure_tick << ',' << r.arrivals << ',' << r.exited << ',' << r.exited_in_window << ','
        << r.throughput_window << ',' << r.throughput_drain << ',' << r.mean_time_in_yard_s << ',' << r.distance_m
        << ',' << r.collisions << ',' << r.capacity_violations << ',' << r.illegal_moves << ',' << r.failed_inspections
        << ',' << r.waited_outside << ',' << r.replans << ',' << csv_text(r.cause) << '\n';
  }
  return out.str();
}

std::string summary_csv(const std::vector<ConfigurationSummary>& rows) {
  std::ostringstream out;
  out << std::setprecision(6);
  out << "yard,demand,policy,runs,failures,gridlocks,throughput_window_mean,throughput_window_ci95,"
         "throughput_drain_mean,throughput_drain_ci95,mean_time_in_yard_s,distance_m,collisions\n";
  for (const auto& r : rows) {
    out << r.yard << ',' << r.demand << ',' << core::to_string(r.policy) << ',' << r.runs << ',' << r.failures << ','
        << r.gridlocks << ',' << r.throughput_window_mean << ',' << r.throughput_window_ci95 << ','
        << r.throughput_drain_mean << ',' << r.throughput_drain_ci95 << ',' << r.time_in_yard_s << ',' << r.distance_m
        << ',' << r.collisions << '\n';
  }
  return out.str();
}

void draw_plots(const fs::path& dir, const std::vector<ConfigurationSummary>& rows) {
  // One data row per yard x demand: label, then mean and interval (throughput) or failure
  // count for isolated and orchestrated.
  std::map<std::pair<std::string, std::uint32_t>, std::map<core::PolicyKind, ConfigurationSummary>> table;
  std::vector<std::pair<std::string, std::uint32_t>> order;
  for (const auto& r : rows) {
    const auto key = std::make_pair(r.yard, r.demand);
    if (table.find(key) == table.end()) order.push_back(key);
    table[key][r.policy] = r;
  }
  std::vector<core::PolicyKind> policies;
  for (const auto& r : rows) {
    if (std::find(policies.begin(), policies.end(), r.policy) == policies.end()) policies.push_back(r.policy);
  }
  std::sort(policies.begin(), policies.end());
  std::ostringstream data;
  for (const auto& key : order) {
    auto& cell = table[key];
    data << '"' << key.first << "\\n" << key.second << '"';
    for (auto policy : policies) {
      const auto& c = cell[policy];
      data << ' ' << c.throughput_window_mean << ' ' << c.throughput_window_ci95 << ' ' << c.failures;
    }
    data << '\n';
  }
  write_atomically(dir / ".plot-data", data.str());
  const std::string data_file = (dir / ".plot-data").string();
  const char* colours[] = {"#c0504d", "#4f81bd", "#9bbb59", "#8064a2"};
  auto series = [&](bool throughput) {
    std::string plot = "plot ";
    for (std::size_t p = 0; p < policies.size(); ++p) {
      const std::size_t column = 2 + 3 * p;
      plot += p == 0 ? "'" + data_file + "'" : std::string(", ''");
      plot += throughput ? " using " + std::to_string(column) + ":" + std::to_string(column + 1)
                         : " using " + std::to_string(column + 2);
      if (p == 0) plot += ":xtic(1)";
      plot += std::string(" title '") + core::to_string(policies[p]) + "' lc rgb '" + colours[p % 4] + "'";
    }
    return plot + "\n";
  };
  std::ostringstream script;
  for (const std::string ext : {"png", "svg"}) {
    script << (ext == "png" ? "set terminal pngcairo size 1000,520 font ',10'\n"
                            : "set terminal svg size 1000,520 dynamic font ',10'\n")
           << "set style data histograms\nset style fill solid 0.8 border -1\nset grid ytics\n"
           << "set key top left\nset xtics nomirror\nset boxwidth 0.9\nset bmargin 4\n";
    script << "set output '" << (dir / ("throughput." + ext + ".partial")).string() << "'\n"
           << "set title 'Vehicle throughput in the 5-hour window (mean over successful runs, 95 % interval)'\n"
           << "set ylabel 'vehicles per hour'\nset style histogram errorbars gap 2 lw 1\nset yrange [0:*]\n"
           << series(true);
    script << "set output '" << (dir / ("failures." + ext + ".partial")).string() << "'\n"
           << "set title 'Facility failures and gridlocks per configuration'\nset ylabel 'failed runs'\n"
           << "set style histogram clustered gap 2\nset yrange [0:*]\n"
           << series(false) << "unset output\n";
  }
  const fs::path script_path = dir / ".plot.gp";
  write_atomically(script_path, script.str());
  const std::string command = "gnuplot '" + script_path.string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot start gnuplot");
  std::string output;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  if (status != 0) {
    throw std::runtime_error("gnuplot failed (is gnuplot-nox installed?): " + output);
  }
  for (const std::string name : {"throughput", "failures"}) {
    for (const std::string ext : {"png", "svg"}) {
      fs::rename(dir / (name + "." + ext + ".partial"), dir / (name + "." + ext));
    }
  }
  fs::remove(script_path);
  fs::remove(dir / ".plot-data");
}

}  // namespace files

using files::draw_plots;
using files::summary_csv;
using files::write_atomically;
namespace fs = std::filesystem;

namespace {

/// The rows of one summary.csv, as summary_csv wrote them.
std::vector<ConfigurationSummary> read_summary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);
  const std::string header = summary_csv({});
  if (line + "\n" != header) throw std::runtime_error(path + ":1: not a summary.csv of yardsim experiment");
  std::vector<ConfigurationSummary> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    const auto policy = f.size() == 13 ? core::policy_from_string(f[2]) : std::nullopt;
    if (!policy) throw std::runtime_error(path + ":" + std::to_string(number) + ": not a summary row");
    ConfigurationSummary r;
    try {
      r.yard = f[0];
      r.demand = static_cast<std::uint32_t>(std::stoul(f[1]));
      r.policy = *policy;
      r.runs = static_cast<std::uint32_t>(std::stoul(f[3]));
      r.failures = static_cast<std::uint32_t>(std::stoul(f[4]));
      r.gridlocks = static_cast<std::uint32_t>(std::stoul(f[5]));
      r.throughput_window_mean = std::stod(f[6]);
      r.throughput_window_ci95 = std::stod(f[7]);
      r.throughput_drain_mean = std::stod(f[8]);
      r.throughput_drain_ci95 = std::stod(f[9]);
      r.time_in_yard_s = std::stod(f[10]);
      r.distance_m = std::stod(f[11]);
      r.collisions = std::stoull(f[12]);
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": not a summary row");
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

void combine_summaries(const std::string& out_dir, const std::vector<std::string>& summary_files, bool plots) {
  std::vector<std::pair<std::string, std::uint32_t>> cells;
  std::map<std::tuple<std::string, std::uint32_t, core::PolicyKind>, std::pair<ConfigurationSummary, std::string>> rows;
  for (const auto& path : summary_files) {
    for (const auto& r : read_summary(path)) {
      const auto cell = std::make_pair(r.yard, r.demand);
      if (std::find(cells.begin(), cells.end(), cell) == cells.end()) cells.push_back(cell);
      const auto [at, fresh] = rows.try_emplace({r.yard, r.demand, r.policy}, r, path);
      if (!fresh) {
        throw std::runtime_error(path + ": " + r.yard + " " + std::to_string(r.demand) + " " +
                                 core::to_string(r.policy) + " is in " + at->second.second + " too");
      }
    }
  }
  std::vector<ConfigurationSummary> ordered;
  for (const auto& [yard, demand] : cells) {
    for (const auto& [key, row] : rows) {
      if (std::get<0>(key) == yard && std::get<1>(key) == demand) ordered.push_back(row.first);
    }
  }
  const fs::path dir(out_dir);
  fs::create_directories(dir);
  write_atomically(dir / "summary.csv", summary_csv(ordered));
  if (plots) draw_plots(dir, ordered);
}

}  // namespace yard::sim
