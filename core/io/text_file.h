#pragma once
// Text files a reader may open at any moment (the field index, monitor.csv, summary.json): written
// to `<path>.tmp` and renamed over `path`, so that a reader, or a run restarted after a kill, sees
// the old file or the new one, never half of one.
#include <filesystem>
#include <string>

namespace parallax {

// std::runtime_error naming the temporary file when the write fails (a full disk fails at close).
void write_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace parallax
