// libFuzzer target: the document reader (parseDocument), the opener of every input kind (openInput) and
// the writer. Invariants: no crash and no exception; refusals are one short line; an accepted document
// validates, serializes and parses back equal, and serializing that gives the same text; an opened input
// (document, fit input or spline) is a valid document the editor could save; an opened document is the
// parsed one with its interpolate curves derived.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/edit.hpp"
#include "core/io/document_io.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace continuum;

void requireSavable(const core::Document& d, const char* what) {
  const core::Status valid = core::validateDocument(d);
  fuzz::require(valid.ok(), what, valid.ok() ? "" : valid.error().message);
  const auto text = core::serializeDocument(d);
  fuzz::require(text.ok(), "serializeDocument refused a valid document", text.ok() ? "" : text.error().message);
  const auto again = core::parseDocument(*text);
  fuzz::require(again.ok(), "a serialized document does not parse", again.ok() ? *text : again.error().message);
  fuzz::require(*again == d, "a serialized document parses back different", *text);
  const auto text2 = core::serializeDocument(*again);
  fuzz::require(text2.ok() && *text2 == *text, "serializing twice gives different text", *text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  return fuzz::run([&] {
    const auto kind = core::detectInputKind(text);
    const auto document = core::parseDocument(text);
    if (document.ok()) {
      fuzz::require(kind == core::InputKind::Document, "a parsed document is not detected as one");
      requireSavable(*document, "parseDocument accepted what validateDocument refuses");
    } else {
      fuzz::requireMessage(document.error().message);
    }
    // openInput is parseDocument with the handles of `interpolate` curves derived; the derivation may refuse
    // (coincident knots, a clamped end without its tangent).
    bool derives = document.ok();
    core::Document derived;
    if (document.ok()) {
      derived = *document;
      for (core::Curve& c : derived.curves)
        if (c.kind == core::CurveKind::Interpolate) derives = derives && core::deriveInterpolation(c).ok();
    }
    const auto opened = core::openInput(text);
    if (opened.ok()) {
      fuzz::require(opened->kind == kind, "openInput's kind differs from detectInputKind");
      fuzz::require(opened->imported == (kind != core::InputKind::Document), "imported flag wrong for its kind");
      if (kind == core::InputKind::Document)
        fuzz::require(derives && opened->document == derived,
                      "openInput of a document differs from parseDocument with derived interpolate curves");
      requireSavable(opened->document, "openInput gave an invalid document");
    } else {
      fuzz::requireMessage(opened.error().message);
      fuzz::require(!derives, "openInput refused a document parseDocument accepts and can derive",
                    opened.error().message);
    }
  });
}
