#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace kitchensim {

/// Text from an input file or argument, made safe to print inside an error message: quoted,
/// printable ASCII kept, every other byte written as \xNN (so binary garbage never reaches the
/// terminal raw), and cut after `max_chars` characters with "..." appended.
std::string QuoteInput(std::string_view text, std::size_t max_chars = 60);
/// The same without the quotes, for names inside key paths.
std::string EscapeInput(std::string_view text, std::size_t max_chars = 60);

/// A whole message as the terminal may show it: EscapeInput on each line, with no length limit,
/// the line breaks kept. The CLI prints every error through it, so that a loader which forgot to
/// quote what it read still echoes no raw bytes.
std::string PrintableMessage(std::string_view text);

/// A number as a reader wants it in a message: up to 6 significant digits, exact integers up to
/// 1e15 without an exponent, "1.79769e+308" rather than 309 digits for DBL_MAX; "nan", "inf".
std::string FormatNumber(double value);

/// "[lo, hi] unit" (unit omitted when empty), with FormatNumber's numbers.
std::string FormatRange(double lo, double hi, std::string_view unit);

}  // namespace kitchensim
