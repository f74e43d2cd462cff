#include "cli/memory_file.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "common/input_error.h"

namespace kitchensim::cli {

std::vector<double> ReadMemoryFile(const std::filesystem::path& path,
                                   const control::SkillLibrary& library) {
  const std::string file = path.string();
  std::vector<double> memory;
  for (const control::Skill& s : library.skills()) memory.push_back(s.memory.initial);
  std::vector<bool> seen(memory.size(), false);
  std::istringstream in(ReadFile(path));
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> cells = SplitCsvRow(line);
    if (number == 1) {
      if (cells != std::vector<std::string>{"skill", "memory_factor"}) {
        throw InputError(file, 1, "header", "expected the header 'skill,memory_factor'");
      }
      continue;
    }
    if (line.empty()) continue;
    if (cells.size() != 2) {
      throw InputError(
          file, number, "",
          "expected 2 columns (skill, memory_factor), found " + std::to_string(cells.size()));
    }
    const int skill = library.IndexOf(cells[0]);
    if (skill < 0) {
      std::string known;
      for (const control::Skill& s : library.skills())
        known += (known.empty() ? "" : ", ") + s.name;
      throw InputError(file, number, "skill",
                       "unknown skill '" + cells[0] + "' (the task's skills: " + known + ")");
    }
    if (seen[skill]) throw InputError(file, number, "skill", "'" + cells[0] + "' named twice");
    double value = 0.0;
    const auto [end, ec] =
        std::from_chars(cells[1].data(), cells[1].data() + cells[1].size(), value);
    if (ec != std::errc() || end != cells[1].data() + cells[1].size() || !std::isfinite(value) ||
        value < 0.0 || value > 1.0) {
      throw InputError(file, number, "memory_factor",
                       "expected a number from 0 to 1, found '" + cells[1] + "'");
    }
    seen[skill] = true;
    memory[skill] = value;
  }
  if (number == 0) throw InputError(file, 0, "header", "the file is empty");
  return memory;
}

void WriteMemoryFile(const std::filesystem::path& path,
                     const std::vector<std::pair<std::string, double>>& memory) {
  std::string text = CsvRow({"skill", "memory_factor"});
  for (const auto& [skill, value] : memory) text += CsvRow({skill, FormatDouble(value)});
  WriteFileAtomically(path, text);
}

}  // namespace kitchensim::cli
