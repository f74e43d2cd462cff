#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "control/skills/skill_library.h"

namespace kitchensim::cli {

/// The memory factors m of a task's skills carried from one episode to the next, for learning
/// studies (`run --memory-in FILE --memory-out FILE`). CSV with the header `skill,memory_factor`
/// and one row per skill; a skill the file does not name starts at its configured initial value.
///
/// @return per skill of the library (library order), the factor to start from; a skill the file
///         lacks gets its configured initial value.
/// @throws InputError (file, line, column) for a malformed row, an unknown skill (listing the
///         known ones), a skill named twice or a factor outside [0, 1].
std::vector<double> ReadMemoryFile(const std::filesystem::path& path,
                                   const control::SkillLibrary& library);

/// Writes the factors (skill name, value), atomically.
void WriteMemoryFile(const std::filesystem::path& path,
                     const std::vector<std::pair<std::string, double>>& memory);

}  // namespace kitchensim::cli
