#pragma once
// Undo commands of the studio's edits (QUndoStack). Each holds both states of what it changed, so
// undo and redo are exact. Edits made interactively (a brush stroke, a drag) are already applied
// when the command is pushed: the first redo() then does nothing.

#include <QUndoCommand>
#include <vector>

#include "document.hpp"

namespace dc::studio {

/// Cells painted or erased by one brush stroke.
class PaintCommand final : public QUndoCommand {
 public:
  PaintCommand(Document& document, std::vector<CellChange> changes, const QString& text,
               bool applied);
  void undo() override;
  void redo() override;

 private:
  Document& document_;
  std::vector<CellChange> changes_;
  bool skip_redo_;
};

/// Any change of the robots' start poses (place, drag, rotate, delete).
class StartsCommand final : public QUndoCommand {
 public:
  StartsCommand(Document& document, std::vector<StartPose> before, std::vector<StartPose> after,
                const QString& text, bool applied);
  void undo() override;
  void redo() override;

 private:
  Document& document_;
  std::vector<StartPose> before_;
  std::vector<StartPose> after_;
  bool skip_redo_;
};

}  // namespace dc::studio
