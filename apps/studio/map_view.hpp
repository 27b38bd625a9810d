#pragma once
// The map widget: shows a Frame, zooms with the wheel around the cursor, pans by dragging (middle
// button, or the left one with the pan tool), fits to the window, and reports the mouse in world
// coordinates [m] for the edit tools. It draws nothing of its own: the frame is the picture.

#include <QWidget>

#include "frame.hpp"

namespace dc::studio {

class MapView final : public QWidget {
  Q_OBJECT
 public:
  explicit MapView(QWidget* parent = nullptr);

  /// Shows a new frame; keeps the zoom and pan while the picture keeps its size, else fits.
  void setFrame(Frame frame);
  const Frame& frame() const { return frame_; }
  /// Scales the picture to the widget and centres it.
  void fit();
  /// With the pan tool the left button pans; otherwise it is reported to the edit tools.
  void setPanTool(bool pan) { pan_tool_ = pan; }
  /// Widget position of picture pixel position `px`.
  QPointF toWidget(QPointF px) const { return offset_ + px * scale_; }
  /// Zoom factor [widget px per picture px].
  double zoom() const { return scale_; }

 signals:
  void hovered(double x, double y, bool inside);
  void pressed(double x, double y, Qt::MouseButton button, Qt::KeyboardModifiers modifiers);
  void dragged(double x, double y);
  void released(double x, double y);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  QPointF toPicture(QPointF widget_pos) const;
  Vec2 toWorld(QPointF widget_pos) const { return frame_.toWorld(toPicture(widget_pos)); }

  Frame frame_;
  double scale_ = 1.0;
  QPointF offset_;  // widget position of picture pixel (0, 0)
  bool fitted_ = false;
  bool pan_tool_ = true;
  bool panning_ = false;
  bool editing_ = false;
  QPointF last_;
  QPointF press_;
};

}  // namespace dc::studio
