#include "fs/edit/key_map.h"

namespace fs::edit {

const std::vector<KeyBinding>& key_map() {
  static const std::vector<KeyBinding> map = {
      {'a', Command::kAdd, "a", "add the snapshot as a new row"},
      {'r', Command::kReplace, "r", "replace the current row"},
      {'d', Command::kDelete, "d", "delete the current row"},
      {'p', Command::kPrev, "p / Left", "previous row"},
      {kLeft, Command::kPrev, "", ""},
      {'n', Command::kNext, "n / Right", "next row"},
      {kRight, Command::kNext, "", ""},
      {'m', Command::kMirror, "m", "mirror (y -> -y, pairs swapped)"},
      {'f', Command::kSnap, "f", "snap to the field (0.5 m grid)"},
      {'u', Command::kUndo, "u", "undo"},
      {'s', Command::kSave, "s", "save"},
      {'S', Command::kForceSave, "S", "save over a file changed on disk"},
      {'v', Command::kTogglePreview, "v", "preview of nets / Delaunay on/off"},
      {'h', Command::kToggleHelp, "h", "this help on/off"},
      {'q', Command::kQuit, "q", "quit (warns about unsaved changes)"},
      {27, Command::kQuit, "Esc", "quit"},
      {kEscape, Command::kQuit, "", ""},
      {'Q', Command::kForceQuit, "Q", "quit without saving (autosave kept)"},
  };
  return map;
}

std::optional<Command> command_for_key(int key) {
  for (const KeyBinding& b : key_map())
    if (b.key == key) return b.command;
  return std::nullopt;
}

std::string command_name(Command c) {
  switch (c) {
    case Command::kAdd: return "add";
    case Command::kReplace: return "replace";
    case Command::kDelete: return "delete";
    case Command::kPrev: return "previous";
    case Command::kNext: return "next";
    case Command::kMirror: return "mirror";
    case Command::kSnap: return "snap";
    case Command::kUndo: return "undo";
    case Command::kSave: return "save";
    case Command::kForceSave: return "force save";
    case Command::kTogglePreview: return "preview";
    case Command::kToggleHelp: return "help";
    case Command::kQuit: return "quit";
    case Command::kForceQuit: return "force quit";
  }
  return "?";
}

}  // namespace fs::edit
