#include "app/file_browser.hpp"

#include <algorithm>
#include <cfloat>
#include <filesystem>
#include <utility>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/ui_style.hpp"

namespace continuum::app {

namespace {

// The dialog's size as it opens, in font heights (so it follows the UI scale), within the display.
constexpr float kWidthEm = 46.0f;
constexpr float kHeightEm = 30.0f;
constexpr float kDisplayFraction = 0.96f;
constexpr float kButtonEm = 6.0f;  // Both buttons one width, so "Save" and "Replace" sit in one place.

ImVec4 toImVec4(render::Rgb c) {
  return ImVec4(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f);
}

render::ScreenRect lastItemRect() {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  return {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
}

bool pressed(ImGuiKey key, bool repeat) {
  return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), repeat);  // False for a key the platform maps to -1.
}

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

}  // namespace

void FileBrowser::open(FileBrowserRequest request) {
  request_ = std::move(request);
  std::vector<FileFilter> filters = request_.filters;
  if (filters.empty()) filters = request_.mode == BrowseMode::Open ? openFilters() : saveFilters(request_.extension);
  model_.start(request_.mode, request_.folder, std::move(filters));
  open_ = openRequested_ = true;
  closeRequested_ = false;
  focusName_ = request_.mode == BrowseMode::Save;
  scrollToSelection_ = false;
  scrollToTop_ = true;
  pathText_ = shownFolder_ = model_.folder();
  nameText_ = request_.name;
  replace_.clear();
  layout_ = {};
}

std::optional<std::string> FileBrowser::pick(const std::string& path) {
  std::error_code ec;
  if (request_.mode == BrowseMode::Save && std::filesystem::exists(path, ec)) {
    replace_ = path;
    return std::nullopt;
  }
  return path;
}

std::optional<std::string> FileBrowser::pressOk() {
  const bool save = request_.mode == BrowseMode::Save;
  if (const auto selected = model_.selected(); selected && (!save || model_.entries()[*selected].folder)) {
    if (auto file = model_.activate(*selected)) return pick(*file);
    return std::nullopt;
  }
  if (!save) {
    if (auto file = model_.enterTyped(pathText_)) return pick(*file);
    return std::nullopt;
  }
  return pickName();
}

std::optional<std::string> FileBrowser::pickName() {
  const std::string before = model_.folder();
  if (auto file = model_.enterTyped(nameText_, request_.extension)) return pick(*file);
  // A folder typed as the name was gone into: offer the name again rather than keep the folder's.
  if (model_.folder() != before) nameText_ = request_.name;
  return std::nullopt;
}

std::optional<std::string> FileBrowser::draw() {
  if (!open_) return std::nullopt;
  if (openRequested_) {
    ImGui::OpenPopup(kPopupId);
    openRequested_ = false;
  }
  const ImGuiIO& io = ImGui::GetIO();
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(ImVec2(0.5f * io.DisplaySize.x, 0.5f * io.DisplaySize.y), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(kWidthEm * em, kDisplayFraction * io.DisplaySize.x),
                                  std::min(kHeightEm * em, kDisplayFraction * io.DisplaySize.y)),
                           ImGuiCond_Appearing);
  const std::string windowName = request_.title + kPopupId;
  if (!ImGui::BeginPopupModal(windowName.c_str(), nullptr,
                              ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse)) {
    open_ = false;  // ImGui closed it: another top-level popup was opened in its place.
    return std::nullopt;
  }
  {
    const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    layout_ = {};
    layout_.window = {at.x, at.y, size.x, size.y};
  }
  const bool save = request_.mode == BrowseMode::Save;
  auto showFolder = [&] {
    if (model_.folder() == shownFolder_) return;
    pathText_ = shownFolder_ = model_.folder();
    (model_.selected() ? scrollToSelection_ : scrollToTop_) = true;
  };

  // Keys first, before any widget of this frame: a text field active now was being edited in the last frame,
  // and the Enter that ends its edit this frame is its own, not the list's.
  const bool editing = ImGui::IsAnyItemActive();
  const bool enter = pressed(ImGuiKey_Enter, false) || pressed(ImGuiKey_KeyPadEnter, false);
  const bool escape = pressed(ImGuiKey_Escape, false);
  std::optional<std::string> chosen;
  bool cancel = closeRequested_;
  if (!replace_.empty()) {
    if (escape) {
      replace_.clear();
    } else if (enter && !editing) {
      chosen = replace_;
    }
  } else if (escape) {
    cancel = true;
  } else if (!editing) {
    // A page is what the list showed in the last frame, less a row, so that a row stays in sight.
    const long pageRows =
        lastRowHeight_ > 0.0f ? std::max(1L, static_cast<long>(lastListHeight_ / lastRowHeight_) - 1) : 10L;
    long move = 0;
    if (pressed(ImGuiKey_UpArrow, true)) move = -1;
    if (pressed(ImGuiKey_DownArrow, true)) move = 1;
    if (pressed(ImGuiKey_PageUp, true)) move = -pageRows;
    if (pressed(ImGuiKey_PageDown, true)) move = pageRows;
    if (pressed(ImGuiKey_Home, false)) move = -static_cast<long>(model_.entries().size());
    if (pressed(ImGuiKey_End, false)) move = static_cast<long>(model_.entries().size());
    if (move != 0) {
      model_.moveSelection(move);
      scrollToSelection_ = true;
      if (const auto s = model_.selected(); save && s && !model_.entries()[*s].folder)
        nameText_ = model_.entries()[*s].name;
    }
    if (enter) chosen = pressOk();
  }
  showFolder();
  const bool asking = !replace_.empty() && !chosen;

  ImGui::BeginDisabled(asking);
  if (ImGui::Button("Up")) model_.up();
  layout_.upButton = lastItemRect();
  showFolder();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::InputText("##path", &pathText_,
                       ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
    if (auto file = model_.enterTyped(pathText_, save ? request_.extension : std::string_view{})) chosen = pick(*file);
  }
  layout_.pathField = lastItemRect();

  const std::vector<FileFilter>& filters = model_.filters();
  ImGui::SetNextItemWidth(std::min(12.0f * em, 0.4f * ImGui::GetContentRegionAvail().x));
  if (ImGui::BeginCombo("##filter", filters[model_.filter()].label.c_str())) {
    for (std::size_t i = 0; i < filters.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      if (ImGui::Selectable(filters[i].label.c_str(), i == model_.filter())) model_.setFilter(i);
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  bool hidden = model_.showHidden();
  if (ImGui::Checkbox("Show hidden files", &hidden)) model_.setShowHidden(hidden);

  // The list takes what the rows below it leave: the name field (Save), the buttons, the message line.
  const float below =
      static_cast<float>(save ? 2 : 1) * ImGui::GetFrameHeightWithSpacing() + ImGui::GetTextLineHeightWithSpacing();
  std::optional<std::size_t> activated;
  if (ImGui::BeginChild("##entries", ImVec2(0.0f, -below), true)) drawList(activated);
  ImGui::EndChild();
  if (activated && !chosen) {
    if (auto file = model_.activate(*activated)) chosen = pick(*file);
  }

  if (save) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Name");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (focusName_) {
      ImGui::SetKeyboardFocusHere();  // Active from the next frame, its text selected: typing replaces it.
      focusName_ = false;
    }
    if (ImGui::InputText("##name", &nameText_,
                         ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll) &&
        !chosen)
      chosen = pickName();
    layout_.nameField = lastItemRect();
  }
  ImGui::EndDisabled();

  const ImVec2 buttonSize(kButtonEm * em, 0.0f);
  if (asking) {
    if (ImGui::Button("Replace", buttonSize)) chosen = replace_;
    layout_.okButton = lastItemRect();
    ImGui::SameLine();
    if (ImGui::Button("Cancel", buttonSize)) replace_.clear();
    layout_.cancelButton = lastItemRect();
  } else {
    if (ImGui::Button(save ? "Save" : "Open", buttonSize) && !chosen) chosen = pressOk();
    layout_.okButton = lastItemRect();
    ImGui::SameLine();
    if (ImGui::Button("Cancel", buttonSize)) cancel = true;
    layout_.cancelButton = lastItemRect();
  }

  if (!replace_.empty() && !chosen) {
    std::string question = "Replace ";
    question += fileName(replace_);
    question += "?";
    ImGui::TextColored(toImVec4(colours::kWarning), "%s", question.c_str());
  } else if (!model_.message().empty()) {
    ImGui::TextColored(toImVec4(colours::kError), "%s", model_.message().c_str());
  } else {
    const std::size_t folders = model_.folderCount(), files = model_.entries().size() - folders;
    ImGui::TextDisabled("%zu folder%s, %zu file%s", folders, folders == 1 ? "" : "s", files, files == 1 ? "" : "s");
  }

  if (chosen || cancel) {
    ImGui::CloseCurrentPopup();
    open_ = closeRequested_ = false;
    replace_.clear();
  }
  ImGui::EndPopup();
  return chosen;
}

void FileBrowser::drawList(std::optional<std::size_t>& activated) {
  const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  layout_.list = {at.x, at.y, size.x, size.y};
  const float rowHeight = ImGui::GetTextLineHeightWithSpacing();
  layout_.rowHeight = rowHeight;
  layout_.firstRowTop = ImGui::GetCursorScreenPos().y;
  lastRowHeight_ = rowHeight;
  lastListHeight_ = size.y;

  const std::vector<FolderEntry>& entries = model_.entries();
  std::optional<std::size_t> clicked;
  bool doubleClicked = false;
  // Only the rows in sight are submitted: a folder of 10^4 entries costs what a screenful does.
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(entries.size()), rowHeight);
  const ImU32 ink = ImGui::GetColorU32(ImGuiCol_Text);
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const auto index = static_cast<std::size_t>(i);
      const FolderEntry& e = entries[index];
      ImGui::PushID(i);
      const ImVec2 row = ImGui::GetCursorScreenPos();
      // The name is drawn beside an empty label: a file name may hold "##", which a label would take as an id.
      if (ImGui::Selectable("##entry", model_.selected() == index, ImGuiSelectableFlags_AllowDoubleClick)) {
        clicked = index;
        doubleClicked = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
      }
      ImDrawList& list = *ImGui::GetWindowDrawList();
      list.AddText(row, ink, e.name.data(), e.name.data() + e.name.size());
      if (e.folder) {
        const float w = ImGui::CalcTextSize(e.name.data(), e.name.data() + e.name.size()).x;
        list.AddText(ImVec2(row.x + w, row.y), ink, "/");
      }
      ImGui::PopID();
    }
  }
  if (scrollToTop_) {
    ImGui::SetScrollY(0.0f);
    scrollToTop_ = false;
  }
  if (scrollToSelection_) {
    if (const auto s = model_.selected()) {
      const float top = static_cast<float>(*s) * rowHeight;
      const float view = size.y - 2.0f * ImGui::GetStyle().WindowPadding.y;
      const float y = ImGui::GetScrollY();
      if (top < y) {
        ImGui::SetScrollY(top);
      } else if (top + rowHeight > y + view) {
        ImGui::SetScrollY(top + rowHeight - view);
      }
    }
    scrollToSelection_ = false;
  }
  if (clicked) {
    model_.select(clicked);
    if (request_.mode == BrowseMode::Save && !entries[*clicked].folder) nameText_ = entries[*clicked].name;
    if (doubleClicked) activated = clicked;
  }
}

}  // namespace continuum::app
