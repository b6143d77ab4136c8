#pragma once
/// Small, strict text helpers for the file readers: whole-token number parsing (no leading
/// '+', no trailing junk, no locale) and line splitting that accepts LF and CRLF.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace navbed {

/// The integer spelled by the whole of `text` (optional leading '-'), or nullopt.
std::optional<std::int64_t> ParseInt(std::string_view text);
/// The finite or non-finite double spelled by the whole of `text`, or nullopt.
std::optional<double> ParseDouble(std::string_view text);

/// Splits on '\n', dropping one trailing '\r' from each line. A final newline does not start
/// another line, so "a\nb" and "a\nb\n" both give {"a", "b"}.
std::vector<std::string_view> SplitLines(std::string_view text);

/// Splits on runs of spaces and tabs; no empty fields.
std::vector<std::string_view> SplitWhitespace(std::string_view text);

/// The offset of the first byte that makes `bytes` not text (a NUL, or a malformed UTF-8
/// sequence), or nullopt when it is text.
std::optional<std::size_t> FindBinaryByte(std::string_view bytes);

/// A number for a message: six significant digits, %g style ("0.25", "1e+06", "nan").
std::string FormatNumber(double value);

/// `text` shortened to at most `max_chars` with "..." appended, and control bytes escaped, so
/// that a value quoted in an error message stays on one line.
std::string QuoteForMessage(std::string_view text, std::size_t max_chars = 40);

}  // namespace navbed
