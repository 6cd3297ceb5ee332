// Reading, validating and writing documents (FORMAT.md, version 1), detecting input kinds, and opening
// non-document inputs (a spline in `check` form) as documents. JSON stays inside the .cpp files.
// Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <string>
#include <string_view>

#include "core/document.hpp"
#include "core/result.hpp"

namespace continuum::core {

inline constexpr int kDocumentVersion = 1;

/// Parse and validate a document; refusals name the curve id and knot index (FORMAT.md).
Result<Document> parseDocument(std::string_view json);

/// The document as JSON text (shortest round-trip numbers; parseDocument(serialize(d)) == d).
/// Refuses documents holding a non-finite number instead of writing `null`.
Result<std::string> serializeDocument(const Document& d);

/// Read a whole file (error names the path).
Result<std::string> readFile(const std::string& path);

/// Write `text` to `path` atomically: a temporary file in the same folder, flushed and synced, then renamed
/// over `path`. On any failure the old file is untouched and the temporary is removed.
Status writeFileAtomic(const std::string& path, std::string_view text);

/// Load / save a document file.
Result<Document> loadDocument(const std::string& path);
Status saveDocument(const Document& d, const std::string& path);

enum class InputKind { Document, FitInput, Spline, Unknown };

/// Detect by content (FORMAT.md "Other inputs"): "format": "continuum-document" -> Document; a `points`
/// key -> FitInput; `control_points` or `segments` -> Spline; else Unknown (also for text that is not JSON
/// or not an object).
InputKind detectInputKind(std::string_view json);

/// What opening a file gives the editor or `render`: the document, and whether it was imported (then Save
/// behaves as Save As, so a script's input is never overwritten with another format).
struct OpenedInput {
  Document document;
  InputKind kind = InputKind::Document;
  bool imported = false;
};

/// Open any supported input. Errors: "unknown input kind", or the parser's message.
Result<OpenedInput> openInput(std::string_view json);

}  // namespace continuum::core
