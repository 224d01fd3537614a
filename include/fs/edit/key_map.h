#pragma once
/// @file
/// fs_edit's keys: one table from key code to an editor command, with the text the help overlay shows. Codes
/// are cv::waitKeyEx's: the character for printable keys (Shift gives the upper-case letter), X11 keysyms for
/// the others (Esc 0xff1b, Left 0xff51, Right 0xff53). Not cv::waitKey's masked low byte: that makes Left
/// (0xff51) look like 'Q'.

#include <optional>
#include <string>
#include <vector>

namespace fs::edit {

enum class Command {
  kAdd,          ///< append the current snapshot as a new row
  kReplace,      ///< overwrite the cursor row with the current snapshot
  kDelete,       ///< delete the cursor row
  kPrev,         ///< step to the previous row
  kNext,         ///< step to the next row
  kMirror,       ///< mirror the current snapshot (y -> -y, pairs swapped)
  kSnap,         ///< snap the current snapshot to the field (onto the lines, 0.5 m grid)
  kUndo,
  kSave,         ///< save; refused when the file changed on disk
  kForceSave,    ///< save even over a file changed on disk
  kTogglePreview,
  kToggleHelp,
  kQuit,         ///< quit; refused (with a warning) while there are unsaved changes
  kForceQuit,    ///< quit even with unsaved changes (they stay in the autosave file)
};

inline constexpr int kEscape = 0xff1b, kLeft = 0xff51, kRight = 0xff53;

struct KeyBinding {
  int key;
  Command command;
  std::string keys;  ///< for the help overlay, e.g. "p / Left" (empty: listed with another key)
  std::string help;  ///< what it does, e.g. "previous row"
};

/// Every binding, in help-overlay order.
const std::vector<KeyBinding>& key_map();
/// The command bound to `key` (a cv::waitKeyEx code), if any.
std::optional<Command> command_for_key(int key);
/// Short name of a command ("add", "replace", ...).
std::string command_name(Command c);

}  // namespace fs::edit
