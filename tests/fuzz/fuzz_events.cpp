// libFuzzer target: the event-script reader of `continuum replay` (parseEventScript). Invariants: no crash
// and no exception; a refusal is one short line; an accepted script holds only finite numbers within the
// limits, plain shot names, and waits in (0, 3600].
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/events_io.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace continuum;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  return fuzz::run([&] {
    const auto script = core::parseEventScript(text);
    if (!script.ok()) {
      fuzz::requireMessage(script.error().message);
      return;
    }
    if (script->width) fuzz::require(*script->width >= 1 && *script->width <= core::kMaxScriptWindowSide, "width");
    if (script->height) fuzz::require(*script->height >= 1 && *script->height <= core::kMaxScriptWindowSide, "height");
    if (script->view) fuzz::require(script->view->x0 < script->view->x1 && script->view->y0 < script->view->y1, "view");
    for (const core::ScriptEvent& e : script->events) {
      fuzz::requireNumber(e.position.x, "event x");
      fuzz::requireNumber(e.position.y, "event y");
      fuzz::requireNumber(e.dx, "wheel dx");
      fuzz::requireNumber(e.dy, "wheel dy");
      fuzz::require(e.button >= 0 && e.button <= 2, "button");
      if (e.kind == core::ScriptEvent::Kind::Wait)
        fuzz::require(e.seconds > 0.0 && e.seconds <= core::kMaxScriptWait, "wait seconds");
      if (e.kind == core::ScriptEvent::Kind::Shot)
        fuzz::require(!e.text.empty() && e.text.find('/') == std::string_view::npos && e.text != "." && e.text != "..",
                      "shot name", e.text);
    }
  });
}
