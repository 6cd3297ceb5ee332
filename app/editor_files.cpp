// The editor's files: open (the command line, Ctrl+O's browser, a file dropped on the window, the recent
// files), new, save, save as, export PNG, and the unsaved-changes question that quitting, New and Open ask.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <utility>

#include <imgui.h>

#include "app/editor.hpp"
#include "app/editor_widgets.hpp"
#include "app/export_png.hpp"
#include "app/file_browser.hpp"
#include "app/recent_files.hpp"
#include "core/io/document_io.hpp"
#include "core/io/file.hpp"

namespace continuum::app {

using namespace widgets;

namespace {

constexpr ImGuiWindowFlags kDialogFlags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings;

void centreNextWindow() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
}

// `path` with its last extension replaced by `extension` ("doc.continuum.json" -> "doc.png").
std::string replaceExtension(std::string path, const std::string& extension) {
  const auto slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  auto cut = name.find(".continuum.json");
  if (cut == std::string::npos) cut = name.find_last_of('.');
  if (cut != std::string::npos && cut > 0) path.erase((slash == std::string::npos ? 0 : slash + 1) + cut);
  return path + extension;
}

// What a file begins with, up to `n` bytes ("" when it cannot be read).
std::string head(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return bytes;
}

bool exists(const std::string& path) {
  std::error_code error;
  return std::filesystem::exists(path, error);
}

bool samePath(const std::string& a, const std::string& b) {
  std::error_code error;
  return !a.empty() && !b.empty() && (a == b || std::filesystem::equivalent(a, b, error));
}

// Files Save as and Export never write over: anything but a Continuum document (Save as) or a PNG (Export),
// so that a slip of the name cannot destroy another kind of file.
bool isDocumentFile(const std::string& path) {
  return head(path, 4096).find("\"continuum-document\"") != std::string::npos;
}

bool isPngFile(const std::string& path) {
  return head(path, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

// The input at `path` ("-": standard input) read and opened (a document, or a spline or fit input imported).
core::Result<core::OpenedInput> readInput(const std::string& path, std::istream* standardInput) {
  const core::Result<std::string> text =
      path == "-" && standardInput ? core::readStream(*standardInput, "standard input") : core::readFile(path);
  if (!text) return text.error();
  return core::openInput(*text);
}

std::string folderOf(const std::string& path) {
  if (path.empty()) return std::filesystem::current_path().string();
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(path, error);
  return error ? std::string(".") : absolute.parent_path().string();
}

}  // namespace

std::optional<std::string> Editor::refusedTarget(const std::string& path, bool document) const {
  // Only a regular file is ever replaced (and only a regular file is read to see what it is: opening a FIFO
  // would wait for a writer).
  std::error_code error;
  if (exists(path) && !std::filesystem::is_regular_file(path, error))
    return fileName(path) + " exists and is not a regular file: it is not written over";
  if (document) {
    if (imported_ && samePath(path, importedFrom_))
      return "That is the file this document was imported from: choose another name";
    if (!samePath(path, path_) && exists(path) && !isDocumentFile(path))
      return fileName(path) + " exists and is not a Continuum document: it is not written over";
  } else if (exists(path) && !isPngFile(path)) {
    return fileName(path) + " exists and is not a PNG: it is not written over";
  }
  return std::nullopt;
}

bool Editor::saveTo(const std::string& path) {
  if (const auto refused = refusedTarget(path, true)) {
    post(*refused, Severity::Error);
    return false;
  }
  if (auto saved = core::saveDocument(controller_.document(), path); !saved) {
    post(saved.error().message, Severity::Error);
    return false;
  }
  path_ = path;
  imported_ = false;
  controller_.markSaved();
  rememberFile(path);
  post("Saved " + fileName(path), Severity::Info);
  return true;
}

void Editor::save() {
  if (path_.empty() || imported_) {
    requestSaveAs();
    return;
  }
  saveTo(path_);
}

bool Editor::saveAsTo(const std::string& path) {
  if (!saveTo(path)) return false;
  // The unsaved-changes question answered "Save as…": now that the document is saved, what it asked about.
  if (std::optional<PendingAction> after = std::exchange(afterSaveAs_, std::nullopt)) proceed(*after);
  return true;
}

void Editor::dropSaveAsWhenClosed() {
  // A Save as asked for by the unsaved-changes question that ended without saving (cancelled, or refused and
  // then closed): the pending action is dropped, and the document stays as it is, unsaved.
  const bool saveAsOpen =
      nameDialog_ == NameDialog::SaveAs || (browser_->isOpen() && browserPurpose_ == BrowserPurpose::SaveAs);
  if (afterSaveAs_ && !saveAsOpen) afterSaveAs_.reset();
}

void Editor::requestSaveAs() {
  nameDialog_ = NameDialog::SaveAs;
  // An import is offered beside its input, as a document: "points.json" -> "points.continuum.json".
  std::string suggestion = path_.empty() ? std::string("untitled.continuum.json") : path_;
  if (imported_ && !path_.empty()) suggestion = replaceExtension(suggestion, ".continuum.json");
  // A copy (a bundled example) is offered in the working directory, never over the original.
  if (imported_ && samePath(suggestion, importedFrom_)) {
    std::error_code error;
    suggestion = (std::filesystem::current_path(error) / fileName(suggestion)).string();
  }
  nameField_ = suggestion;
  nameDialogOpened_ = false;
  ++nameDialogSerial_;
}

void Editor::requestExport() {
  nameDialog_ = NameDialog::Export;
  nameField_ = replaceExtension(path_.empty() ? std::string("untitled") : path_, ".png");
  nameDialogOpened_ = false;
  ++nameDialogSerial_;
}

bool Editor::exportPng(const std::string& path) {
  if (const auto refused = refusedTarget(path, false)) {
    post(*refused, Severity::Error);
    return false;
  }
  ExportRequest request;
  request.document = controller_.document();
  request.document.view = toWorldRect(view_.visibleWorld());
  request.size = render::Size{static_cast<int>(std::lround(layout_.canvas.width)),
                              static_cast<int>(std::lround(layout_.canvas.height))};
  request.uiScale = metrics_.scale;
  request.grid = controller_.gridOn();
  if (auto written = app::exportPng(request, path); !written) {
    post("Export failed: " + written.error().message, Severity::Error);
    return false;
  }
  post("Exported " + fileName(path) + " (" + std::to_string(request.size.width) + "\u00d7" +
           std::to_string(request.size.height) + ")",
       Severity::Info);
  return true;
}

void Editor::drawNameDialog() {
  // Save as and Export PNG: a file-name field (a script types into it), Browse… for the folder browser.
  if (nameDialog_ == NameDialog::None) return;
  const char* title = nameDialog_ == NameDialog::SaveAs ? "Save as" : "Export PNG";
  if (!nameDialogOpened_) {
    ImGui::OpenPopup(title);
    nameDialogOpened_ = true;
  }
  centreNextWindow();
  if (!ImGui::BeginPopupModal(title, nullptr, kDialogFlags)) {
    if (!browser_ || !browser_->isOpen()) nameDialog_ = NameDialog::None;
    return;
  }
  ImGui::TextUnformatted(nameDialog_ == NameDialog::SaveAs
                             ? "File name (a .continuum.json document):"
                             : "PNG file (the canvas as `continuum render --editor-style` draws it):");
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  char buffer[4096];
  const std::size_t n = std::min(nameField_.size(), sizeof buffer - 1);
  nameField_.copy(buffer, n);
  buffer[n] = '\0';
  ImGui::SetNextItemWidth(480.0f * metrics_.scale);
  // A new id each time the dialog opens: ImGui keeps a field's cursor and selection for its id, and the field
  // must start with its suggestion selected (typing replaces it), the second time as the first.
  ImGui::PushID(nameDialogSerial_);
  bool entered = ImGui::InputText("##path", buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::PopID();
  // Enter with the field no longer active (it lets go of the keyboard on Enter) answers the question too.
  entered = entered || (!ImGui::IsItemActive() && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false));
  nameField_ = buffer;
  // A file that exists is replaced only when asked twice: the button then says so.
  const bool saveAs = nameDialog_ == NameDialog::SaveAs;
  const bool replacing = !replaceAsked_.empty() && replaceAsked_ == nameField_;
  if (replacing) {
    ImGui::PushStyleColor(ImGuiCol_Text, toImVec4(colours::kWarning));
    ImGui::Text("%s exists. Press Replace (or Enter) to write over it.", fileName(nameField_).c_str());
    ImGui::PopStyleColor();
  }
  const bool clicked = ImGui::Button(replacing ? "Replace" : saveAs ? "Save" : "Export");
  ImGui::SameLine();
  const bool browse = ImGui::Button("Browse\u2026");
  ImGui::SameLine();
  const bool cancelled = ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  bool close = cancelled;
  if ((entered || clicked) && !nameField_.empty()) {
    if (const auto refused = refusedTarget(nameField_, saveAs)) {
      post(*refused, Severity::Error);
    } else if (!replacing && exists(nameField_) && !(saveAs && samePath(nameField_, path_))) {
      replaceAsked_ = nameField_;
    } else {
      close = saveAs ? saveAsTo(nameField_) : exportPng(nameField_);
    }
  } else if (browse) {
    browserPurpose_ = saveAs ? BrowserPurpose::SaveAs : BrowserPurpose::Export;
    FileBrowserRequest request;
    request.mode = BrowseMode::Save;
    request.title = saveAs ? "Save as" : "Export PNG";
    request.folder = folderOf(nameField_);
    request.name = fileName(nameField_);
    request.extension = saveAs ? ".continuum.json" : ".png";
    browser_->open(std::move(request));
    close = true;
  }
  if (close) {
    nameDialog_ = NameDialog::None;
    replaceAsked_.clear();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void Editor::drawFileBrowser() {
  if (!browser_->isOpen()) return;
  const std::optional<std::string> chosen = browser_->draw();
  if (!chosen) return;
  switch (browserPurpose_) {
    case BrowserPurpose::Open:
      requestOpen(*chosen);
      break;
    case BrowserPurpose::SaveAs:
      saveAsTo(*chosen);
      break;
    case BrowserPurpose::Export:
      exportPng(*chosen);
      break;
  }
}

void Editor::requestOpenDialog() {
  browserPurpose_ = BrowserPurpose::Open;
  FileBrowserRequest request;
  request.mode = BrowseMode::Open;
  request.title = "Open";
  request.folder = folderOf(path_.empty() ? importedFrom_ : path_);
  browser_->open(std::move(request));
}

void Editor::requestQuit() {
  if (controller_.dirty()) {
    pending_ = PendingAction{PendingAction::Kind::Quit, {}};
    pendingOpened_ = false;
  } else {
    quit_ = true;
  }
}

void Editor::requestNew() {
  if (controller_.dirty()) {
    pending_ = PendingAction{PendingAction::Kind::New, {}};
    pendingOpened_ = false;
  } else {
    newNow();
  }
}

void Editor::requestOpen(const std::string& path, bool asCopy) {
  if (controller_.dirty()) {
    pending_ = PendingAction{PendingAction::Kind::Open, path, asCopy};
    pendingOpened_ = false;
  } else {
    openNow(path, asCopy);
  }
}

void Editor::dropFiles(const std::vector<std::string>& paths) {
  if (paths.empty()) return;
  // A drop while a dialog is open would close it (ImGui keeps one popup per level) and lose what it was
  // doing: the dialog is finished first.
  if (pending_ || nameDialog_ != NameDialog::None || browser_->isOpen()) {
    post("Close the open dialog first, then drop the file again", Severity::Warning);
    return;
  }
  requestOpen(paths.front());
  if (paths.size() == 1) return;
  // One document at a time: the first file dropped is opened, the others are left alone and the message
  // says so (after what the open said, or before the unsaved-changes question).
  const std::size_t others = paths.size() - 1;
  std::string ignored = others == 1 ? std::string("1 other file") : std::to_string(others) + " other files";
  ignored += " dropped with it not opened (one document at a time)";
  if (pending_) {
    post("Dropped " + std::to_string(paths.size()) + " files: only " + fileName(paths.front()) + " opens; " + ignored,
         Severity::Warning);
  } else {
    post(message_.text + "; " + ignored, std::max(message_.severity, Severity::Warning));
  }
}

void Editor::rememberFile(const std::string& path) {
  if (recent_) (void)recent_->add(path);  // Not kept is not an error.
}

void Editor::newNow() {
  setDocument(core::Document{}, "", false);
  requestView(core::Document{}.view);
  post("New document", Severity::Info);
}

void Editor::openNow(const std::string& path, bool asCopy) {
  // A broken file changes nothing: the document stays as it was, and the message says why.
  core::Result<core::OpenedInput> opened = readInput(path, nullptr);
  if (!opened) {
    post("Could not open " + path + ": " + opened.error().message, Severity::Error);
    return;
  }
  const core::WorldRect view = opened->document.view;
  setDocument(std::move(opened->document), path, opened->imported || asCopy);
  requestView(view);
  if (!asCopy) rememberFile(path);
  post(opened->imported ? "Imported " + fileName(path) + " (Save will ask for a document name)"
       : asCopy         ? "Opened a copy of " + fileName(path) + " (Save will ask for a name)"
                        : "Opened " + fileName(path),
       Severity::Info);
}

void Editor::drawUnsavedQuestion() {
  constexpr const char* kTitle = "Unsaved changes";
  if (!pending_) return;
  if (!pendingOpened_) {
    ImGui::OpenPopup(kTitle);
    pendingOpened_ = true;
  }
  centreNextWindow();
  if (!ImGui::BeginPopupModal(kTitle, nullptr, kDialogFlags)) {
    pending_.reset();
    return;
  }
  const PendingAction action = *pending_;
  ImGui::Text("%s has changes that are not saved.", path_.empty() ? "The document" : fileName(path_).c_str());
  const bool hasFile = !path_.empty() && !imported_;
  const char* verb = action.kind == PendingAction::Kind::Quit  ? "quit"
                     : action.kind == PendingAction::Kind::New ? "start a new document"
                                                               : "open";
  bool close = false, goOn = false;
  if (ImGui::Button(hasFile ? (std::string("Save and ") + verb).c_str() : "Save as\u2026")) {
    close = true;
    if (hasFile) {
      goOn = saveTo(path_);
    } else {
      // The action waits for the Save as dialog: it goes on once that has saved (saveAsTo).
      requestSaveAs();
      afterSaveAs_ = action;
    }
  }
  ImGui::SameLine();
  if (ImGui::Button(action.kind == PendingAction::Kind::Quit ? "Quit without saving" : "Discard changes"))
    close = goOn = true;
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) close = true;
  if (close) {
    pending_.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  if (goOn) proceed(action);
}

void Editor::proceed(const PendingAction& action) {
  switch (action.kind) {
    case PendingAction::Kind::Quit:
      quit_ = true;
      break;
    case PendingAction::Kind::New:
      newNow();
      break;
    case PendingAction::Kind::Open:
      openNow(action.path, action.asCopy);
      break;
  }
}

bool openDocument(Editor& editor, const std::string& path, std::istream& standardInput) {
  const std::string shown = path == "-" ? std::string("standard input") : path;
  core::Result<core::OpenedInput> opened = readInput(path, &standardInput);
  if (!opened) {
    editor.setDocument(core::Document{}, "", false);
    editor.post("Could not open " + shown + ": " + opened.error().message + " \u2014 started with an empty document",
                Severity::Error);
    return false;
  }
  // Standard input has no file to save back to: Save behaves as Save As, as for an import.
  const bool imported = opened->imported || path == "-";
  editor.setDocument(std::move(opened->document), path == "-" ? std::string() : path, imported);
  if (path != "-") editor.rememberFile(path);
  const std::string name = path == "-" ? shown : fileName(path);
  editor.post(opened->imported ? "Imported " + name + " (Save will ask for a document name)" : "Opened " + name,
              Severity::Info);
  return true;
}

void startEditor(Editor& editor, const EditorOptions& options, std::istream& standardInput, std::ostream& err) {
  if (options.document && !openDocument(editor, *options.document, standardInput)) {
    err << "continuum: " << editor.message().text << "\n";
  }
  editor.requestView(options.view.value_or(editor.document().view));
  editor.setPresentation(options.presentation);
}

}  // namespace continuum::app
