#include "app/cli/replay.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include <imgui.h>

#include "app/cli/verbs.hpp"
#include "app/offscreen.hpp"
#include "core/excerpt.hpp"
#include "core/io/document_io.hpp"
#include "core/io/events_io.hpp"

namespace continuum::app {
namespace {

constexpr const char* kReplayUsage =
    "usage: continuum replay DOC EVENTS -o OUT.continuum.json [--shots DIR]\n"
    "\n"
    "Runs the gestures of the event script EVENTS through the editor offscreen, one frame per event, and\n"
    "writes the document as the editor left it to OUT. DOC is any input the editor opens ('-' = stdin).\n"
    "  --shots DIR   where {\"shot\": NAME} events write the window as an RGB PNG (created if missing)\n"
    "The editor's status messages go to stderr, one per line. Once the editor quits (Ctrl+Q) the events\n"
    "after it are not run (stderr says how many). Exit codes: 0 success, 2 usage or input error (nothing\n"
    "written), 1 environment failure.\n";

/// The shortest frame time a `wait` gives (seconds).
constexpr float kShortestWait = 1e-9f;

/// Checks what the script asks for against the window before anything runs: positions inside it, keys the
/// editor knows, and --shots given when there are shots.
core::Status checkScript(const core::EventScript& script, render::Size size, const KeyCodes& keys, bool haveShots) {
  for (std::size_t i = 0; i < script.events.size(); ++i) {
    const core::ScriptEvent& e = script.events[i];
    const std::string where = "event " + std::to_string(i);
    using Kind = core::ScriptEvent::Kind;
    if (e.kind == Kind::Down || e.kind == Kind::Move || e.kind == Kind::Up || e.kind == Kind::Wheel) {
      if (!(e.position.x >= 0.0 && e.position.x < size.width && e.position.y >= 0.0 && e.position.y < size.height)) {
        return core::Error{where + ": position (" + std::to_string(e.position.x) + ", " + std::to_string(e.position.y) +
                           ") is outside the " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                           " window"};
      }
    }
    if (e.kind == Kind::Key) {
      std::string why;
      if (!parseChord(keys, e.text, &why)) return core::Error{where + ": " + why};
    }
    if (e.kind == Kind::Shot && !haveShots) return core::Error{where + ": a shot needs --shots DIR"};
  }
  return core::Ok{};
}

void printStatus(Editor& editor, std::ostream& err) {
  for (const StatusLine& line : editor.takeStatusLog()) err << line.text << "\n";
}

int replay(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  cli::Verb verb("replay", kReplayUsage, in, out, err);
  auto parsed = verb.parse(args, {"o", "output", "shots"}, {});
  if (!parsed) return verb.exitCode();
  if (parsed->positional.size() != 2) return verb.fail("needs DOC and EVENTS (see --help)");
  const std::optional<std::string> output = parsed->value("o") ? parsed->value("o") : parsed->value("output");
  if (!output || output->empty()) return verb.fail("needs -o OUT.continuum.json");
  const std::optional<std::string> shots = parsed->value("shots");

  const std::string& docPath = parsed->positional[0];
  const std::string& eventsPath = parsed->positional[1];
  if (eventsPath == "-") return verb.fail("EVENTS must be a file ('-' is for DOC)");
  auto eventsText = verb.read(eventsPath);
  if (!eventsText) return verb.fail(eventsText.error().message);
  auto script = core::parseEventScript(*eventsText);
  if (!script) return verb.fail(core::excerpt(eventsPath, 120) + ": " + script.error().message);
  auto docText = verb.read(docPath);
  if (!docText) return verb.fail(docText.error().message);
  auto opened = core::openInput(*docText);
  if (!opened)
    return verb.fail((docPath == "-" ? std::string("standard input") : core::excerpt(docPath, 120)) + ": " +
                     opened.error().message);

  EditorOptions defaults;
  const render::Size size{script->width.value_or(defaults.size.width), script->height.value_or(defaults.size.height)};
  const KeyCodes keys = glfwKeyCodes();
  if (auto ok = checkScript(*script, size, keys, shots.has_value()); !ok) return verb.fail(ok.error().message);
  if (shots) {
    std::error_code ec;
    std::filesystem::create_directories(*shots, ec);
    if (ec || !std::filesystem::is_directory(*shots))
      return verb.fail("cannot use --shots " + core::excerpt(*shots, 120) + ": " + (ec ? ec.message() : "not a folder"),
                       1);
  }

  auto offscreen = OffscreenEditor::create(size);
  if (!offscreen) return verb.fail(offscreen.error().message, 1);
  OffscreenEditor& window = **offscreen;
  Editor& editor = window.editor();
  const bool imported = opened->imported || docPath == "-";
  const core::WorldRect storedView = opened->document.view;
  editor.setDocument(std::move(opened->document), docPath == "-" ? std::string() : docPath, imported);
  editor.requestView(script->view.value_or(storedView));
  editor.setPresentation(script->presentation);
  window.frame();  // Lays the window out and applies the view before the first event.
  editor.takeStatusLog();

  int heldKey = -1;
  for (std::size_t i = 0; i < script->events.size(); ++i) {
    const core::ScriptEvent& e = script->events[i];
    using Kind = core::ScriptEvent::Kind;
    // checkScript has parsed every key already: this cannot fail.
    const std::optional<KeyPress> press = e.kind == Kind::Key ? parseChord(keys, e.text) : std::nullopt;
    if (press) editor.keyPressed(*press);
    window.frame([&](ImGuiIO& io) {
      // A key is down for the frame of its event (ImGui's own widgets, such as a text field, read
      // io.KeysDown), and up again from the next one.
      if (heldKey >= 0) io.KeysDown[heldKey] = false;
      heldKey = -1;
      io.KeyShift = e.shift;
      io.KeyCtrl = e.ctrl;
      io.KeyAlt = e.alt;
      io.KeySuper = e.super;
      switch (e.kind) {
        case Kind::Down:
        case Kind::Move:
        case Kind::Up:
        case Kind::Wheel:
          io.MousePos = ImVec2(static_cast<float>(e.position.x), static_cast<float>(e.position.y));
          if (e.kind == Kind::Down) io.MouseDown[e.button] = true;
          if (e.kind == Kind::Up) io.MouseDown[e.button] = false;
          if (e.kind == Kind::Wheel) {
            io.MouseWheel = static_cast<float>(e.dy);
            io.MouseWheelH = static_cast<float>(e.dx);
          }
          break;
        case Kind::Key:
          if (press) {
            if (press->key >= 0 && press->key < static_cast<int>(IM_ARRAYSIZE(io.KeysDown))) {
              io.KeysDown[press->key] = true;
              heldKey = press->key;
            }
            io.KeyShift = io.KeyShift || press->mods.shift;
            io.KeyCtrl = io.KeyCtrl || press->mods.ctrl;
            io.KeyAlt = io.KeyAlt || press->mods.alt;
            io.KeySuper = io.KeySuper || press->mods.super;
          }
          break;
        case Kind::Text:
          io.AddInputCharactersUTF8(e.text.c_str());
          break;
        case Kind::Wait:
          // ImGui needs a positive frame time: a wait too short for a float is a nanosecond.
          io.DeltaTime = std::max(static_cast<float>(e.seconds), kShortestWait);
          break;
        case Kind::Shot:
          break;
      }
    });
    printStatus(editor, err);
    if (e.kind == Kind::Shot) {
      const std::string path = (std::filesystem::path(*shots) / e.text).string();
      if (auto written = render::writePng(window.read(), path); !written)
        return verb.fail("event " + std::to_string(i) + ": " + written.error().message, 1);
    }
    // The editor has quit (Ctrl+Q with nothing unsaved, or the question answered): as in the window, nothing
    // after that reaches it. The document is written as it left it.
    if (editor.quitRequested()) {
      if (const std::size_t left = script->events.size() - i - 1; left > 0)
        err << "replay: the editor quit at event " << i << "; the " << left
            << (left == 1 ? " event after it was not run\n" : " events after it were not run\n");
      break;
    }
  }
  if (auto saved = core::saveDocument(editor.document(), *output); !saved) return verb.fail(saved.error().message, 1);
  return 0;
}

}  // namespace

int runReplayVerb(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  try {
    return replay(args, in, out, err);
  } catch (const std::exception& e) {  // Out of memory and the like.
    err << "replay: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace continuum::app
