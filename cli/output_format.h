#pragma once

#include <string>
#include <vector>

namespace kitchensim::cli {

/// The `--out` rule of every command: a file's name carries the extension of the format written
/// into it (`export --out a.obj` must not write GLB bytes); a target that is not a regular file
/// (a device such as /dev/null, a FIFO) takes the format as the command gives it.
/// @param extensions with the dot, lowercase, the first the preferred one ({".csv"}).
/// @throws InputError (`<command line>`, `option`) naming the format and what was found.
void CheckOutputExtension(const std::string& path, const std::string& option,
                          const std::vector<std::string>& extensions, const std::string& format);

}  // namespace kitchensim::cli
