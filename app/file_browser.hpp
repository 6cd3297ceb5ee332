// A small modal file browser drawn with ImGui's own widgets (Debian packages no file-dialog library): Open
// picks an existing file; Save picks a folder and a name (Save as, Export PNG) and asks "Replace <name>?"
// inside the dialog before giving back a file that exists. Its model (listing, filter, typed paths) is
// app/file_listing.hpp; this draws it and reads the keys. Only the .cpp includes ImGui.
//
// The dialog, top to bottom: an "Up" button and the folder's path (an editable field: a folder typed there
// and Enter goes to it, a file typed there and Enter picks it; relative to the folder shown, "~" is $HOME);
// the filter and "Show hidden files"; the list, folders first ("name/"), then files; in Save, the name
// field; the "Open"/"Save" and "Cancel" buttons; one message line (what failed, the replace question, or
// how many folders and files are listed). A click selects, a double-click goes into a folder or picks a
// file. Keys, while no text field is being edited: Up/Down, Page Up/Page Down, Home/End move the selection;
// Enter does what the Open/Save button does. Escape, in a field or not, closes the dialog without a choice
// (while the replace question is asked it goes back to the browser instead).
//
// Open's button (and Enter) goes into the selected folder or picks the selected file; with nothing selected it
// takes the path field. Save's goes into a selected folder, else takes the name field (a name, or a path
// relative to the folder shown), adding the request's extension to a name that has none; Save starts with
// that field focused and its text selected, so typing replaces the name offered. Clicking a file in Save puts
// its name in the field.
//
// The layout depends only on the mode, the display size and the font (until someone moves or resizes the
// dialog), never on what is listed or said, so a `continuum replay` script can click fixed places; layout()
// gives them for the last frame. A script clicks the path field (which selects its text), waits a frame
// (ImGui drops what is typed in the frame a field activates), types, and sends "Enter".
//
// One modal at the top level: draw() must be called outside every window and popup. ImGui keeps one popup
// per level, so opening another top-level popup (the quit question) while this one is open closes it; draw()
// then reports no choice and isOpen() turns false. While it is open io.WantCaptureKeyboard and
// io.WantCaptureMouse are true (ImGui sets them for a modal), so the canvas and the tool keys leave it alone.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/file_listing.hpp"
#include "render/view.hpp"

namespace continuum::app {

struct FileBrowserRequest {
  BrowseMode mode = BrowseMode::Open;
  std::string title = "Open";  ///< The dialog's title bar ("Open", "Save as", "Export PNG").
  /// Where it starts: a folder, or a file whose folder is meant (the document's path will do); "" = the
  /// working directory. One that cannot be read starts in its nearest readable ancestor and says so.
  std::string folder;
  std::string name;       ///< Save: the name offered ("untitled.continuum.json").
  std::string extension;  ///< Save: added to a typed name that has none (".continuum.json", ".png").
  /// The filter menu, the first one applied. Empty: openFilters() in Open, saveFilters(extension) in Save.
  std::vector<FileFilter> filters;
};

/// Where the last frame drew the dialog's parts, in ImGui's screen coordinates (pixels, y down). Empty
/// rectangles for parts not drawn.
struct FileBrowserLayout {
  render::ScreenRect window;
  render::ScreenRect upButton;
  render::ScreenRect pathField;  ///< ImGui label "##path".
  render::ScreenRect nameField;  ///< Save only; ImGui label "##name".
  render::ScreenRect list;       ///< The list's frame (a child window "##entries").
  double firstRowTop = 0.0;      ///< The top of entry 0's row (scrolled: may be above the list).
  double rowHeight = 0.0;        ///< Entry i's row starts at firstRowTop + i * rowHeight.
  render::ScreenRect okButton;   ///< "Open" / "Save" ("Replace" while asking).
  render::ScreenRect cancelButton;
};

class FileBrowser {
 public:
  /// The ImGui id of the modal: OpenPopup and BeginPopupModal("<title>###file browser") both use it.
  static constexpr const char* kPopupId = "###file browser";

  /// Shows the dialog from the next draw() on, reading the start folder now. A dialog already open starts
  /// over with the new request.
  void open(FileBrowserRequest request);
  /// Closes the dialog without a choice at the next draw() (isOpen() stays true until then).
  void close() { closeRequested_ = true; }
  /// True from open() until the dialog has closed (a choice, Cancel, Escape, close()).
  bool isOpen() const { return open_; }

  /// Draws the dialog for this frame (nothing when it is not open) and returns the path chosen, absolute and
  /// lexically normal, in the one frame it is chosen; the dialog is closed then. Call once per frame between
  /// ImGui::NewFrame and ImGui::Render, outside every ImGui window and popup (at the top of the ID stack,
  /// where the editor draws its other modals).
  std::optional<std::string> draw();

  const FileBrowserRequest& request() const { return request_; }
  const FileBrowserModel& model() const { return model_; }
  /// The file the dialog asks whether to replace; "" when it is not asking.
  const std::string& replaceQuestion() const { return replace_; }
  const FileBrowserLayout& layout() const { return layout_; }

 private:
  std::optional<std::string> pick(const std::string& path);
  std::optional<std::string> pressOk();
  std::optional<std::string> pickName();
  void drawList(std::optional<std::size_t>& activated);

  FileBrowserRequest request_;
  FileBrowserModel model_;
  bool open_ = false;
  bool openRequested_ = false;
  bool closeRequested_ = false;
  bool focusName_ = false;
  bool scrollToSelection_ = false;
  bool scrollToTop_ = false;
  std::string shownFolder_;  ///< The folder the path field was last set to.
  std::string pathText_;
  std::string nameText_;
  std::string replace_;
  FileBrowserLayout layout_;
  float lastListHeight_ = 0.0f;  ///< The list's height and row height in the last frame (for Page Up/Down).
  float lastRowHeight_ = 0.0f;
};

}  // namespace continuum::app
