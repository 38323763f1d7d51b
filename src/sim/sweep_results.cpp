// A sweep's results.csv (sweep_results.hpp).
#include "crossplan/sim/sweep_results.hpp"

#include <sstream>

#include "crossplan/core/error.hpp"
#include "crossplan/sim/run_output.hpp"

namespace crossplan::sim {
namespace {

std::string one_line(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c == '\n' || c == '\r') {
      c = ' ';
    }
  }
  return out;
}

std::string cell(const nlohmann::json& value) {
  if (value.is_null()) {
    return "";
  }
  if (value.is_string()) {
    return value.get<std::string>();
  }
  return value.dump();
}

// The complete lines of `text` (each without its '\n'); *complete_bytes is their length with
// the '\n's (text.size() unless text ends in a line without '\n').
std::vector<std::string> complete_lines(const std::string& text, std::uintmax_t* complete_bytes) {
  const std::size_t end = text.rfind('\n');
  const std::size_t complete = end == std::string::npos ? 0 : end + 1;
  *complete_bytes = complete;
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < complete) {
    const std::size_t nl = text.find('\n', start);
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw core::Error("sweep: cannot read " + path.string());
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

std::vector<std::string> summary_columns() {
  static const std::vector<std::string> keys = [] {
    const nlohmann::ordered_json example = to_json(RunSummary{});
    std::vector<std::string> out;
    for (auto it = example.begin(); it != example.end(); ++it) {
      if (it.key() != "scenario" && it.key() != "seed" && !it->is_structured()) {
        out.push_back(it.key());
      }
    }
    return out;
  }();
  return keys;
}

std::vector<std::string> results_header(const std::vector<std::string>& key_columns) {
  std::vector<std::string> header = {"id", "scenario"};
  header.insert(header.end(), key_columns.begin(), key_columns.end());
  for (const char* key : {"seed", "exit_code", "error"}) {
    header.emplace_back(key);
  }
  const auto summary = summary_columns();
  header.insert(header.end(), summary.begin(), summary.end());
  return header;
}

ResultsTable read_results_table(const std::filesystem::path& path) {
  ResultsTable table;
  const std::string text = file_text(path);
  const std::vector<std::string> lines = complete_lines(text, &table.complete_bytes);
  table.partial_last_line = table.complete_bytes != text.size();
  if (!lines.empty()) {
    table.header = parse_csv_line(lines.front());
  }
  // Ids never need quoting (run_id), so the id is everything before the first comma.
  for (std::size_t i = 1; i < lines.size(); ++i) {
    table.rows.emplace_back(lines[i].substr(0, lines[i].find(',')), lines[i]);
  }
  return table;
}

SweepResults::SweepResults(std::filesystem::path path, const std::vector<std::string>& key_columns)
    : path_(std::move(path)), header_(results_header(key_columns)) {
  const std::string header_line = csv_row(header_);
  const bool exists = std::filesystem::exists(path_);
  if (exists) {
    const ResultsTable table = read_results_table(path_);
    if (table.partial_last_line) {  // a kill mid-write: cut it off, that run is done again
      std::filesystem::resize_file(path_, table.complete_bytes);
    }
    if (!table.header.empty() && table.header != header_) {
      throw core::Error("sweep: " + path_.string() +
                        " holds another sweep's results (its columns differ); use another --out");
    }
    for (const auto& row : table.rows) {
      done_.insert(row.first);
    }
  }
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) {
    throw core::Error("sweep: cannot write " + path_.string());
  }
  if (!exists || std::filesystem::file_size(path_) == 0) {
    out_ << header_line << std::flush;
  }
}

void SweepResults::append(const SweepRun& run, int exit_code, std::string_view error,
                          const nlohmann::json& summary) {
  std::vector<std::string> row = {run.id, run.scenario};
  if (run.ego_case) {
    row.insert(row.end(), {run.ego_case->sumocfg, run.ego_case->ego, run.ego_case->junctions});
  }
  for (const auto& [key, value] : run.settings) {
    row.push_back(value);
  }
  row.push_back(std::to_string(run.seed));
  row.push_back(std::to_string(exit_code));
  row.push_back(one_line(error));
  for (const auto& key : summary_columns()) {
    row.push_back(summary.is_object() && summary.contains(key) ? cell(summary[key]) : "");
  }
  out_ << csv_row(row) << std::flush;
  if (!out_) {
    throw core::Error("sweep: cannot append to " + path_.string());
  }
  done_.insert(run.id);
}

std::unique_ptr<FileLock> lock_results(const std::filesystem::path& path) {
  std::string lock_name = ".";  // appended piecewise: GCC 12's -Wrestrict misfires on a + chain
  lock_name += path.filename().string();
  lock_name += ".lock";
  std::string what = "sweep results file ";
  what += path.string();
  return std::make_unique<FileLock>(path.parent_path() / lock_name, what, "sweep");
}

}  // namespace crossplan::sim
