#pragma once
/// Reading input files with the checks every loader needs: the file exists, is a regular
/// file, is readable, and is not larger than a limit (checked before anything is allocated).

#include <cstddef>
#include <string>
#include <string_view>

namespace navbed {

/// Default limit for text inputs (scenarios, maps, .scen files): 256 MiB.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20;

/// Throws InputError naming `path` unless it exists and is a regular file.
void CheckRegularFileOrThrow(const std::string& path);

/// Throws InputError naming `path` when `bytes` hold a NUL or malformed UTF-8: the file is
/// not text, and reading it as a map or scenario would only produce confusing messages.
void CheckTextOrThrow(std::string_view bytes, const std::string& path);

/// Returns the whole file as bytes. Throws InputError naming `path` when it is missing, is a
/// directory or another non-regular file, cannot be read, or is larger than `max_bytes`.
std::string ReadFileOrThrow(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

/// Writes `text` to `path` through a temporary name in the same folder (TemporaryPathFor),
/// flushed to disk and renamed when complete, so that a failed write (a full disk, say) never
/// leaves a file that looks whole. Throws InputError naming `path` and the system's reason.
void WriteFileAtomically(const std::string& path, const std::string& text);

/// The hidden temporary name an output is written under: ".NAME.partial-PID" beside it.
std::string TemporaryPathFor(const std::string& path);

/// For outputs named on the command line, before any work: throws InputError (at `label`,
/// e.g. "--json") unless `path`'s folder exists and a file can be made in it, and `path` is
/// not a directory. Makes and removes a probe file.
void CheckCanWriteOrThrow(const std::string& path, const std::string& label);

}  // namespace navbed
