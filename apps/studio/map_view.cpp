#include "map_view.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace dc::studio {

MapView::MapView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  setAutoFillBackground(true);
}

void MapView::setFrame(Frame frame) {
  const bool same_size = frame.image.size() == frame_.image.size();
  frame_ = std::move(frame);
  if (!same_size || !fitted_) fit();
  update();
}

void MapView::fit() {
  if (frame_.image.isNull() || width() <= 0 || height() <= 0) return;
  scale_ = std::min(static_cast<double>(width()) / frame_.image.width(),
                    static_cast<double>(height()) / frame_.image.height());
  offset_ = QPointF((width() - scale_ * frame_.image.width()) / 2,
                    (height() - scale_ * frame_.image.height()) / 2);
  fitted_ = true;
  update();
}

QPointF MapView::toPicture(QPointF p) const {
  return (p - offset_) / scale_;
}

void MapView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  if (frame_.image.isNull()) return;
  // Magnified cells stay crisp; reduced pictures are smoothed so thin walls do not vanish.
  p.setRenderHint(QPainter::SmoothPixmapTransform, scale_ < 1.0);
  p.translate(offset_);
  p.scale(scale_, scale_);
  p.drawImage(QPointF(0, 0), frame_.image);
}

void MapView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  const double factor = std::pow(1.25, steps);
  const double next = std::clamp(scale_ * factor, 0.05, 64.0);
  // Keep the picture point under the cursor where it is.
  const QPointF cursor = event->position();
  const QPointF pic = toPicture(cursor);
  scale_ = next;
  offset_ = cursor - pic * scale_;
  update();
  event->accept();
}

void MapView::mousePressEvent(QMouseEvent* event) {
  last_ = event->position();
  press_ = event->position();
  if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && pan_tool_)) {
    panning_ = true;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  editing_ = true;
  const Vec2 w = toWorld(event->position());
  emit pressed(w.x, w.y, event->button(), event->modifiers());
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
  const Vec2 w = toWorld(event->position());
  emit hovered(w.x, w.y, frame_.geometry.containsPoint(w));
  if (panning_) {
    offset_ += event->position() - last_;
    last_ = event->position();
    update();
    return;
  }
  if (editing_) emit dragged(w.x, w.y);
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_) {
    panning_ = false;
    unsetCursor();
    // A click without a drag in the pan tool selects (reported like an edit tool's press).
    if (pan_tool_ && event->button() == Qt::LeftButton &&
        (event->position() - press_).manhattanLength() < 4.0) {
      const Vec2 w = toWorld(event->position());
      emit pressed(w.x, w.y, Qt::LeftButton, event->modifiers());
    }
    return;
  }
  if (editing_) {
    editing_ = false;
    const Vec2 w = toWorld(event->position());
    emit released(w.x, w.y);
  }
}

void MapView::resizeEvent(QResizeEvent*) {
  fit();
}

}  // namespace dc::studio
