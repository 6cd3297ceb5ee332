#include "core/io/events_io.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/excerpt.hpp"
#include "core/io/json_util.hpp"

namespace continuum::core {

using nlohmann::json;
using namespace io_detail;

namespace {

constexpr const char* kFormatName = "continuum-events";
constexpr const char* kEventKeys[] = {"down", "move", "up", "key", "text", "wheel", "wait", "shot"};

Vec2 readPosition(const json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 2) fail(where + ": expected [x, y] in window pixels, got " + describe(v));
  return {readNumber(v[0], where + "[0]"), readNumber(v[1], where + "[1]")};
}

void readMods(const json& event, ScriptEvent& e, const std::string& where) {
  const json* mods = member(event, "mods");
  if (mods == nullptr) return;
  const std::string text = readString(*mods, where + ": mods");
  if (text.empty()) return;
  std::size_t from = 0;
  while (true) {
    const std::size_t plus = text.find('+', from);
    const std::string m = text.substr(from, plus == std::string::npos ? std::string::npos : plus - from);
    bool* flag = m == "shift"   ? &e.shift
                 : m == "ctrl"  ? &e.ctrl
                 : m == "alt"   ? &e.alt
                 : m == "super" ? &e.super
                                : nullptr;
    if (flag == nullptr) fail(where + ": unknown modifier '" + excerpt(m) + "' in mods (shift, ctrl, alt, super)");
    if (*flag) fail(where + ": modifier " + m + " given twice in mods");
    *flag = true;
    if (plus == std::string::npos) break;
    from = plus + 1;
  }
}

ScriptEvent readEvent(const json& event, std::size_t index) {
  const std::string where = "event " + std::to_string(index);
  if (!event.is_object()) fail(where + ": expected an object, got " + describe(event));
  const char* kind = nullptr;
  for (const char* key : kEventKeys) {
    if (member(event, key) == nullptr) continue;
    if (kind != nullptr) fail(where + ": both '" + kind + "' and '" + key + "' given; one event per object");
    kind = key;
  }
  if (kind == nullptr) fail(where + ": unknown event (expected one of down, move, up, key, text, wheel, wait, shot)");
  ScriptEvent e;
  const std::string k = kind;
  const json& value = *member(event, kind);
  readMods(event, e, where);
  if (k == "down" || k == "move" || k == "up" || k == "wheel") {
    e.kind = k == "down"   ? ScriptEvent::Kind::Down
             : k == "move" ? ScriptEvent::Kind::Move
             : k == "up"   ? ScriptEvent::Kind::Up
                           : ScriptEvent::Kind::Wheel;
    e.position = readPosition(value, where + ": " + k);
    if (const json* b = member(event, "button"); b != nullptr && (k == "down" || k == "up")) {
      const std::string name = readString(*b, where + ": button");
      if (name == "left") {
        e.button = 0;
      } else if (name == "right") {
        e.button = 1;
      } else if (name == "middle") {
        e.button = 2;
      } else {
        fail(where + ": unknown button '" + excerpt(name) + "' (left, middle, right)");
      }
    }
    if (k == "wheel") {
      if (const json* dy = member(event, "dy")) e.dy = readNumber(*dy, where + ": dy");
      if (const json* dx = member(event, "dx")) e.dx = readNumber(*dx, where + ": dx");
    }
  } else if (k == "key" || k == "text" || k == "shot") {
    e.kind = k == "key" ? ScriptEvent::Kind::Key : k == "text" ? ScriptEvent::Kind::Text : ScriptEvent::Kind::Shot;
    e.text = readString(value, where + ": " + k);
    if (e.text.empty()) fail(where + ": " + k + " is empty");
    const bool control =
        std::any_of(e.text.begin(), e.text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; });
    if (k == "shot" && (control || e.text.find('/') != std::string::npos || e.text == "." || e.text == ".."))
      fail(where + ": shot '" + excerpt(e.text) + "' is not a plain file name");
  } else {
    e.kind = ScriptEvent::Kind::Wait;
    e.seconds = readNumber(value, where + ": wait");
    if (!(e.seconds > 0.0 && e.seconds <= kMaxScriptWait))
      fail(where + ": wait needs seconds in (0, " + formatNumber(kMaxScriptWait) + "], got " + describe(value));
  }
  return e;
}

EventScript readScript(const json& root) {
  if (!root.is_object()) fail("an event script is a JSON object, got " + describe(root));
  const json* format = member(root, "format");
  if (format == nullptr || !format->is_string() || format->get<std::string>() != kFormatName)
    fail(std::string("not an event script: \"format\" must be \"") + kFormatName + "\"");
  const std::int64_t version = readInteger(required(root, "version", "script"), "version", 1, kMaxId);
  if (version > kEventsVersion)
    fail("event script version " + std::to_string(version) + " is newer than this program reads (version " +
         std::to_string(kEventsVersion) + ")");
  EventScript s;
  if (const json* size = member(root, "size")) {
    if (!size->is_array() || size->size() != 2) fail("size: expected [width, height], got " + describe(*size));
    s.width = static_cast<int>(readInteger((*size)[0], "size[0]", 1, kMaxScriptWindowSide));
    s.height = static_cast<int>(readInteger((*size)[1], "size[1]", 1, kMaxScriptWindowSide));
  }
  if (const json* view = member(root, "view")) {
    if (!view->is_array() || view->size() != 4) fail("view: expected [x0, y0, x1, y1], got " + describe(*view));
    WorldRect r{readNumber((*view)[0], "view[0]"), readNumber((*view)[1], "view[1]"), readNumber((*view)[2], "view[2]"),
                readNumber((*view)[3], "view[3]")};
    if (!(r.x0 < r.x1 && r.y0 < r.y1)) fail("view: needs x0 < x1 and y0 < y1");
    s.view = r;
  }
  if (const json* p = member(root, "presentation")) s.presentation = readBool(*p, "presentation");
  const json& events = required(root, "events", "script");
  if (!events.is_array()) fail("events: expected an array, got " + describe(events));
  s.events.reserve(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) s.events.push_back(readEvent(events[i], i));
  return s;
}

}  // namespace

Result<EventScript> parseEventScript(std::string_view text) {
  auto root = parseJson(text);
  if (!root) return root.error();
  try {
    return readScript(*root);
  } catch (const InputError& e) {
    return Error{e.message};
  }
}

}  // namespace continuum::core
