// Reading and writing whole files: the one place where Continuum touches the file system for its inputs
// and outputs (documents, pictures). Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <string>
#include <string_view>

#include "core/result.hpp"

namespace continuum::core {

/// Read a whole file (error names the path and the system's reason).
Result<std::string> readFile(const std::string& path);

/// Write `text` to `path` atomically: a temporary file "<path>.tmp-<pid>-<n>" in the same folder, written,
/// fsync'ed and closed (every return checked), then renamed over `path`; a replaced file keeps its permission
/// bits. On any failure the old file is untouched, the temporary is removed, and the error names `path` and
/// the system's reason ("cannot save a.json: write failed: File too large").
Status writeFileAtomic(const std::string& path, std::string_view text);

}  // namespace continuum::core
