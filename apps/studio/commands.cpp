#include "commands.hpp"

#include <utility>

namespace dc::studio {

PaintCommand::PaintCommand(Document& document, std::vector<CellChange> changes, const QString& text,
                           bool applied)
    : QUndoCommand(text), document_(document), changes_(std::move(changes)), skip_redo_(applied) {}

void PaintCommand::undo() {
  document_.applyCells(changes_, false);
}

void PaintCommand::redo() {
  if (skip_redo_) {
    skip_redo_ = false;
    return;
  }
  document_.applyCells(changes_, true);
}

StartsCommand::StartsCommand(Document& document, std::vector<StartPose> before,
                             std::vector<StartPose> after, const QString& text, bool applied)
    : QUndoCommand(text),
      document_(document),
      before_(std::move(before)),
      after_(std::move(after)),
      skip_redo_(applied) {}

void StartsCommand::undo() {
  document_.setStarts(before_);
}

void StartsCommand::redo() {
  if (skip_redo_) {
    skip_redo_ = false;
    return;
  }
  document_.setStarts(after_);
}

}  // namespace dc::studio
