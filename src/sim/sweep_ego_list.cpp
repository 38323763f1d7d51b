// An --ego-list file's cases (sweep_ego_list.hpp).
#include "crossplan/sim/sweep_ego_list.hpp"

#include <fstream>
#include <string>

#include "crossplan/core/error.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) {
    out.append(out.empty() ? "" : ",").append(item);
  }
  return out;
}

// The fields of one line: separated by blanks; a field in double quotes may hold blanks and '#'
// ("my dir/run.sumocfg"); '#' outside quotes starts a comment. core::Error naming `where` for an
// unterminated quote.
std::vector<std::string> fields_of(const std::string& line, const std::string& where) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '#') {
      break;
    } else if (c == '"') {
      const std::size_t end = line.find('"', i + 1);
      if (end == std::string::npos) {
        throw core::Error(where + ": a '\"' without its closing '\"'");
      }
      fields.push_back(line.substr(i + 1, end - i - 1));
      i = end + 1;
    } else {
      const std::size_t end = line.find_first_of(" \t\r#", i);
      fields.push_back(line.substr(i, end == std::string::npos ? std::string::npos : end - i));
      i = end == std::string::npos ? line.size() : end;
    }
  }
  return fields;
}

}  // namespace

std::vector<EgoCase> read_ego_list(const fs::path& file) {
  std::ifstream in(file);
  if (!in || fs::is_directory(file)) {
    throw core::Error("--ego-list " + file.string() + ": cannot read the file");
  }
  const fs::path base = fs::absolute(file).parent_path();
  std::vector<EgoCase> cases;
  std::vector<int> case_lines;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string where = file.string() + ":" + std::to_string(number);
    const std::vector<std::string> fields = fields_of(line, where);
    if (fields.empty()) {
      continue;
    }
    if (fields.size() > 3 || fields.size() < 2) {
      throw core::Error(where + ": expected SUMOCFG EGO [JUNCTIONS], got " +
                        std::to_string(fields.size()) +
                        " fields (blanks separate them; put a path with blanks in double quotes)");
    }
    EgoCase c;
    const fs::path sumocfg =
        fs::path(fields[0]).is_absolute() ? fs::path(fields[0]) : base / fields[0];
    if (!fs::is_regular_file(sumocfg)) {
      throw core::Error(where + ": " + fields[0] + ": no such file (" + sumocfg.string() + ")");
    }
    c.sumocfg = sumocfg.lexically_normal().string();
    c.ego = fields[1];
    if (fields.size() == 3) {
      c.junctions = joined(parse_list(fields[2], where + ": junctions " + fields[2]));
    }
    for (std::size_t k = 0; k < cases.size(); ++k) {
      if (cases[k] == c) {
        throw core::Error(where + ": the same case as line " + std::to_string(case_lines[k]));
      }
    }
    cases.push_back(c);
    case_lines.push_back(number);
  }
  if (in.bad()) {
    throw core::Error("--ego-list " + file.string() + ": cannot read the file");
  }
  if (cases.empty()) {
    throw core::Error("--ego-list " + file.string() + ": no case (lines SUMOCFG EGO [JUNCTIONS])");
  }
  return cases;
}

}  // namespace crossplan::sim
